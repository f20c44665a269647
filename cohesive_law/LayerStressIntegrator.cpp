#include "LayerStressIntegrator.hpp"
#include "layer_stress_kernel.h"
#include "require_range.h"

#include <core/Scene.hpp>
#include <core/State.hpp>
#include <pkg/common/NormShearPhys.hpp>

namespace yade {

YADE_PLUGIN((LayerStressIntegrator));

void LayerStressIntegrator::validate() const
{
	cohesive_tensile::require_range(thickness > 0 && std::isfinite(thickness), "LayerStressIntegrator", "thickness", thickness, "finite and > 0");
	cohesive_tensile::require_range(layers >= 1, "LayerStressIntegrator", "layers", layers, ">= 1");
}

void LayerStressIntegrator::action()
{
	const size_t n = static_cast<size_t>(layers);
	for (auto* v : { &sxxIntegral, &syyIntegral, &sxyIntegral })
		if (v->size() != n) v->assign(n, 0);
	auto layerOf = [&](Real y) { return layer_stress::layer_of<Real>((y - origin) / thickness, layers); };

	// kinetic part: velocities relative to each layer's mean velocity
	std::vector<Real> mass(n, 0), momX(n, 0), momY(n, 0);
	for (const auto& b : *scene->bodies) {
		if (!b || !b->isDynamic()) continue;
		const int j = layerOf(b->state->pos[1]);
		if (j < 0) continue;
		mass[j] += b->state->mass;
		momX[j] += b->state->mass * b->state->vel[0];
		momY[j] += b->state->mass * b->state->vel[1];
	}
	const Real dt = scene->dt;
	for (const auto& b : *scene->bodies) {
		if (!b || !b->isDynamic()) continue;
		const int j = layerOf(b->state->pos[1]);
		if (j < 0) continue;
		const Real vx = b->state->vel[0] - momX[j] / mass[j], vy = b->state->vel[1] - momY[j] / mass[j];
		const Real m  = b->state->mass * dt;
		sxxIntegral[j] += m * vx * vx;
		syyIntegral[j] += m * vy * vy;
		sxyIntegral[j] += m * vx * vy;
	}
	// contact part
	const bool periodic = scene->isPeriodic;
	for (const auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		const Vector3r& p1 = Body::byId(I->getId1(), scene)->state->pos;
		Vector3r        l  = Body::byId(I->getId2(), scene)->state->pos - p1;
		if (periodic) l += scene->cell->intrShiftPos(I->cellDist);
		const auto*    phys = static_cast<const NormShearPhys*>(I->phys.get());
		const Vector3r f    = (phys->normalForce + phys->shearForce) * dt; // on body 2
		const Real     lo = (p1[1] - origin) / thickness, hi = lo + l[1] / thickness;
		layer_stress::branch_shares<Real>(lo, hi, layers, [&](int j, Real w) {
			sxxIntegral[j] += w * f[0] * l[0];
			syyIntegral[j] += w * f[1] * l[1];
			sxyIntegral[j] += w * f[0] * l[1];
		});
	}
	timeIntegral += dt;
}

} // namespace yade
