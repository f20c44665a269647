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
	cohesive_tensile::require_range(every >= 1, "LayerStressIntegrator", "every", every, ">= 1");
}

void LayerStressIntegrator::action()
{
	if (scene->iter % every) return;
	const size_t n = static_cast<size_t>(layers);
	for (auto* v : { &sxxIntegral, &syyIntegral, &sxyIntegral })
		if (v->size() != n) v->assign(n, 0);
	auto layerOf = [&](Real y) { return layer_stress::layer_of<Real>((y - origin) / thickness, layers); };

	// One pass over the bodies into compact arrays (positions of all, for the contacts; mass, velocity and layer of
	// the dynamic ones in the layers), read again from there: the Body and State heap objects are read once per
	// step, not three times (this engine took as long as the contact loop, measured). State::pos is a reference
	// into se3 (a dependent load): se3.position is read instead. Same arithmetic, in the same order, as before.
	auto& bodies = *scene->bodies;
	posX.resize(bodies.size());
	posY.resize(bodies.size());
	grains.clear();
	std::vector<Real> mass(n, 0), momX(n, 0), momY(n, 0);
	for (const auto& b : bodies) {
		if (!b) continue;
		const State& s = *b->state;
		const Real   y = s.se3.position[1];
		posX[b->getId()] = s.se3.position[0];
		posY[b->getId()] = y;
		if (!b->isDynamic()) continue;
		const int j = layerOf(y);
		if (j < 0) continue;
		const Real m = s.mass, vx = s.vel[0], vy = s.vel[1];
		mass[j] += m;
		momX[j] += m * vx;
		momY[j] += m * vy;
		grains.push_back({ m, vx, vy, j });
	}
	// kinetic part: velocities relative to each layer's mean velocity
	const Real dt = scene->dt * every; // the weight of this sample
	for (const Grain& g : grains) {
		const int  j  = g.layer;
		const Real vx = g.vx - momX[j] / mass[j], vy = g.vy - momY[j] / mass[j];
		const Real m  = g.mass * dt;
		sxxIntegral[j] += m * vx * vx;
		syyIntegral[j] += m * vy * vy;
		sxyIntegral[j] += m * vx * vy;
	}
	// contact part
	const bool     periodic = scene->isPeriodic;
	const Matrix3r h        = periodic ? scene->cell->hSize : Matrix3r::Zero();
	for (const auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		const Body::id_t id1 = I->getId1(), id2 = I->getId2();
		const Real       p1x = posX[id1], p1y = posY[id1];
		Real             lx = posX[id2] - p1x, ly = posY[id2] - p1y;
		if (periodic) { // Cell::intrShiftPos: hSize * cellDist (z: 0 in the plane)
			const Vector3i& c  = I->cellDist;
			const Real      c0 = c[0], c1 = c[1], c2 = c[2];
			lx += h(0, 0) * c0 + h(0, 1) * c1 + h(0, 2) * c2;
			ly += h(1, 0) * c0 + h(1, 1) * c1 + h(1, 2) * c2;
		}
		const auto* phys = static_cast<const NormShearPhys*>(I->phys.get());
		const Real  fx   = (phys->normalForce[0] + phys->shearForce[0]) * dt; // on body 2
		const Real  fy   = (phys->normalForce[1] + phys->shearForce[1]) * dt;
		const Real  lo = (p1y - origin) / thickness, hi = lo + ly / thickness;
		layer_stress::branch_shares<Real>(lo, hi, layers, [&](int j, Real w) {
			sxxIntegral[j] += w * fx * lx;
			syyIntegral[j] += w * fy * ly;
			sxyIntegral[j] += w * fx * ly;
		});
	}
	timeIntegral += dt;
}

} // namespace yade
