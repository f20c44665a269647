#include "DiskContactLoop.hpp"

#include <core/Scene.hpp>

namespace yade {

YADE_PLUGIN((DiskContactLoop));

void DiskContactLoop::action()
{
	// on its own: YADE's objects are the state, read in and written back every step
	state.readBodies(scene, true);
	state.readContacts(scene);
	LeanState::StressSums sums;
	state.contactStep(scene, extrapolateRate, sumStress, sums);
	state.writeContacts();
	state.addLoadsToForces(scene);
	if (sumStress) setStressSums(sums, scene->iter);
}

} // namespace yade
