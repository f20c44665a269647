#include "DiskNewtonIntegrator.hpp"


#include <core/Scene.hpp>
#include <core/State.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace yade {

YADE_PLUGIN((DiskNewtonIntegrator));

Real DiskNewtonIntegrator::skewGrowthSinceBoxes(const Cell& cell, bool boxesMadeNow)
{
	// the boxes are made for all bodies at once, by the collider before this engine (LeanState::firstBoxIter tells when)
	const Vector3r& cos = cell.getCos();
	if (boxesMadeNow) cosAtBoxes = cos;
	if (std::isnan(cosAtBoxes[0])) return std::numeric_limits<Real>::infinity(); // boxes of unknown age: run the collider
	Real growth = 0;
	for (int axis = 0; axis < 3; axis++) { // an axis gets 0.5 (1/cos - 1) from each of the two skew cosines not its own
		const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
		growth       = math::max(growth, Real(0.5 * (1 / cos[i1] - 1 / cosAtBoxes[i1] + 1 / cos[i2] - 1 / cosAtBoxes[i2])));
	}
	return growth;
}

void DiskNewtonIntegrator::action()
{
	// on its own: the bodies are read in and written back every step; the contact forces are in scene->forces
	state.readBodies(scene, false);
	state.integrate(scene, *this);
	state.writeBodies(scene);
}

} // namespace yade
