// The lean 2D path of the integrator: YADE's leapfrog (NewtonIntegrator) restricted to what a scene of
// disks in the xy plane needs: x, y and the spin about z; no damping, clumps or energy tracking.
// It is a NewtonIntegrator, so the collider finds it and its Verlet bookkeeping is unchanged.
#pragma once

#include "LeanState.hpp"

#include <pkg/dem/NewtonIntegrator.hpp>

namespace yade {

class DiskNewtonIntegrator : public NewtonIntegrator {
	// Cell::getCos() when the collider last made the bodies' boxes (NaN: not known, e.g. after a load; not saved)
	Vector3r  cosAtBoxes = Vector3r::Constant(std::numeric_limits<Real>::quiet_NaN());
	LeanState state; // on its own, the bodies are read in and written back every step (LeanState.hpp)

public:
	// the largest growth, per unit half-width, of a box's enlargement for the cell's skew since the boxes were made
	// (boxesMadeNow: the collider made them this step)
	Real skewGrowthSinceBoxes(const Cell& cell, bool boxesMadeNow);
	void action() override;
	// clang-format off
	YADE_CLASS_BASE_DOC(DiskNewtonIntegrator, NewtonIntegrator,
		"NewtonIntegrator for 2D disks: the same leapfrog steps as NewtonIntegrator (velocity kick of a changing "
		"``Cell.velGrad`` with ``homoDeform = 1``, gravity, spin of the mean flow) for bodies whose blocked DOFs are "
		"'zXY' (free disks) or all (fixed bodies), tested step by step against it. Refuses damping, clumps, energy "
		"tracking and a deforming cell with homoDeform > 1 with an error, rather than integrating them wrongly. In a "
		"periodic cell with homoDeform = 1 it asks the collider to run when a body's displacement, plus the growth of its "
		"box's enlargement for the cell's skew since the boxes were made, reaches its sweep length; NewtonIntegrator's "
		"rule (the rate of change of the cell's column lengths, compared with 1) ran the collider every step once "
		"|shear rate x tilt| >= 1."
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(DiskNewtonIntegrator);

} // namespace yade
