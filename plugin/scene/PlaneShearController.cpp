#include "PlaneShearController.hpp"
#include "DiskContactLoop.hpp"
#include "LeanStep.hpp"
#include "plane_shear_kernel.h"
#include "require_range.h"

#include <core/Scene.hpp>
#include <core/State.hpp>
#include <pkg/common/NormShearPhys.hpp>

#include <stdexcept>

namespace yade {

YADE_PLUGIN((PlaneShearController));

void PlaneShearController::validate() const
{
	auto require = [](bool ok, const char* name, Real value, const char* range) {
		checks::require_range(ok, "PlaneShearController", name, value, range);
	};
	require(shearRate >= 0 && std::isfinite(shearRate), "shearRate", shearRate, "finite and >= 0");
	require(pressure > 0 && std::isfinite(pressure), "pressure", pressure, "finite and > 0");
	require(gp > 0 && std::isfinite(gp), "gp", gp, "finite and > 0");
	require(maxStrainRate > 0, "maxStrainRate", maxStrainRate, "> 0");
}

Real PlaneShearController::getEffectiveFriction() const { return stress(1, 1) != 0 ? -stress(0, 1) / stress(1, 1) : NaN; }

void PlaneShearController::measureStress()
{
	const Cell&     cell = *scene->cell;
	const Matrix3r& hs   = cell.hSize;
	const Real      area = hs(0, 0) * hs(1, 1) - hs(0, 1) * hs(1, 0); // the cell's area in the xy plane
	Matrix3r        c    = Matrix3r::Zero();
	if (!LeanStep::sameEngines(*scene, nullptr, seenEngines)) loop = LeanStep::findContactLoop(*scene); // it sums the contact stress of this step already
	if (loop && loop->stressIter == scene->iter) { // summed by the contact loop this step
		contactStress = loop->contactStressSum / area;
		kineticStress = loop->kineticStressSum / area;
		stress        = contactStress + kineticStress;
		return;
	}
	for (const auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		const auto*    phys = static_cast<const NormShearPhys*>(I->phys.get());
		const Vector3r branch
		        = Body::byId(I->getId2(), scene)->state->pos + cell.intrShiftPos(I->cellDist) - Body::byId(I->getId1(), scene)->state->pos;
		c += (phys->normalForce + phys->shearForce) * branch.transpose(); // force on 2, branch 1 -> 2
	}
	// kinetic part relative to the mean flow about the centre of mass: v' = v - v_cm - velGrad (x - x_cm).
	// Relative to velGrad x alone, a drift of the centre of mass (the height rule's velocity kicks do not
	// conserve momentum) shows up as a uniform velocity offset and biases sigma_xx and sigma_xy.
	// One pass (the bodies are far apart in memory): with u = v - velGrad x, v' = u - u_cm and
	// sum m v' v'^T = sum m u u^T - M u_cm u_cm^T.
	Real     mass = 0;
	Vector3r mu   = Vector3r::Zero();
	Matrix3r muu  = Matrix3r::Zero();
	for (const auto& b : *scene->bodies) {
		if (!b || !b->isDynamic()) continue;
		const State&   s = *b->state;
		const Vector3r u = s.vel - cell.velGrad * s.pos;
		mass += s.mass;
		mu += s.mass * u;
		muu += s.mass * u * u.transpose();
	}
	const Matrix3r k = mass > 0 ? Matrix3r(muu - mu * mu.transpose() / mass) : Matrix3r::Zero();
	contactStress = c / area;
	kineticStress = k / area;
	stress        = contactStress + kineticStress;
}

void PlaneShearController::action()
{
	if (!scene->isPeriodic) throw std::runtime_error("PlaneShearController needs a periodic cell (O.periodic = True).");
	measureStress();
	stressTimeIntegral += stress * scene->dt;
	const Matrix3r& hs = scene->cell->hSize;
	const Real      L = hs(0, 0), H = hs(1, 1);
	Matrix3r        vg = Matrix3r::Zero();
	heightRate         = plane_shear::height_rate(stress(1, 1), pressure, L, gp);
	vg(1, 1)           = plane_shear::strain_rate(heightRate, H, maxStrainRate);
	heightRate         = vg(1, 1) * H;
	if (isotropic) vg(0, 0) = plane_shear::strain_rate(plane_shear::height_rate(stress(0, 0), pressure, H, gp), L, maxStrainRate);
	else
		vg(0, 1) = shearRate;
	scene->cell->setVelGrad(vg);
	strain += vg(0, 1) * scene->dt;
}

} // namespace yade
