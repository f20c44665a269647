#include "DiskContactLoop.hpp"

#include "require_range.h"

#include <core/Scene.hpp>

namespace yade {

YADE_PLUGIN((DiskContactLoop));

void DiskContactLoop::validate() const
{
	checks::require_range(reorderPeriod >= 0, "DiskContactLoop", "reorderPeriod", double(reorderPeriod), ">= 0 (0: the ids' order)");
}

void DiskContactLoop::action()
{
	// on its own: YADE's objects are the state, read in and written back every step
	state.readBodies(scene, true);
	state.readContacts(scene);
	LeanState::StressSums sums;
	step(state, sums);
	state.writeContacts(scene);
	state.addLoadsToForces(scene);
}

} // namespace yade
