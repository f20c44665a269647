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
	checks::require_range(thickness > 0 && std::isfinite(thickness), "LayerStressIntegrator", "thickness", thickness, "finite and > 0");
	checks::require_range(layers >= 1, "LayerStressIntegrator", "layers", layers, ">= 1");
	checks::require_range(every >= 1, "LayerStressIntegrator", "every", every, ">= 1");
}

// One sample: bodies(visit) calls visit(id, x, y, dynamic, mass, vx, vy) for each body, contacts(visit) calls
// visit(id1, id2, cellDist, fx, fy) for each real contact with its force on body 2; the sums are made here, the same
// arithmetic in the same order whether they come from YADE's objects (action) or from LeanStep's arrays.
template <class Bodies, class Contacts> void LayerStressIntegrator::addSample(size_t nBodies, Bodies&& bodies, Contacts&& contacts)
{
	const size_t n = static_cast<size_t>(layers);
	for (auto* v : { &sxxIntegral, &syyIntegral, &sxyIntegral })
		if (v->size() != n) v->assign(n, 0);
	auto layerOf = [&](Real y) { return layer_stress::layer_of<Real>((y - origin) / thickness, layers); };
	// positions of all bodies (for the contacts); mass, velocity and layer of the dynamic ones in the layers
	posX.resize(nBodies);
	posY.resize(nBodies);
	grains.clear();
	std::vector<Real> mass(n, 0), momX(n, 0), momY(n, 0);
	bodies([&](size_t id, Real x, Real y, bool dynamic, Real m, Real vx, Real vy) {
		posX[id] = x;
		posY[id] = y;
		if (!dynamic) return;
		const int j = layerOf(y);
		if (j < 0) return;
		mass[j] += m;
		momX[j] += m * vx;
		momY[j] += m * vy;
		grains.push_back({ m, vx, vy, j });
	});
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
	contacts([&](Body::id_t id1, Body::id_t id2, const Vector3i& c, Real f0, Real f1) {
		const Real p1x = posX[id1], p1y = posY[id1];
		Real       lx = posX[id2] - p1x, ly = posY[id2] - p1y;
		if (periodic) { // Cell::intrShiftPos: hSize * cellDist (z: 0 in the plane)
			const Real c0 = c[0], c1 = c[1], c2 = c[2];
			lx += h(0, 0) * c0 + h(0, 1) * c1 + h(0, 2) * c2;
			ly += h(1, 0) * c0 + h(1, 1) * c1 + h(1, 2) * c2;
		}
		const Real fx = f0 * dt, fy = f1 * dt; // on body 2
		const Real lo = (p1y - origin) / thickness, hi = lo + ly / thickness;
		layer_stress::branch_shares<Real>(lo, hi, layers, [&](int j, Real w) {
			sxxIntegral[j] += w * fx * lx;
			syyIntegral[j] += w * fy * ly;
			sxyIntegral[j] += w * fx * ly;
		});
	});
	timeIntegral += dt;
}

void LayerStressIntegrator::action()
{
	if (!samplesNow()) return;
	// from YADE's objects: the Body and State heap objects read once (State::pos is a reference into se3, a dependent
	// load: se3.position is read instead)
	auto& bodies = *scene->bodies;
	addSample(
	        bodies.size(),
	        [&](auto&& visit) {
		        for (const auto& b : bodies) {
			        if (!b) continue;
			        const State& s = *b->state;
			        visit(size_t(b->getId()), s.se3.position[0], s.se3.position[1], b->isDynamic(), s.mass, s.vel[0], s.vel[1]);
		        }
	        },
	        [&](auto&& visit) {
		        for (const auto& I : *scene->interactions) {
			        if (!I->isReal()) continue;
			        const auto* phys = static_cast<const NormShearPhys*>(I->phys.get());
			        visit(I->getId1(), I->getId2(), I->cellDist, phys->normalForce[0] + phys->shearForce[0], phys->normalForce[1] + phys->shearForce[1]);
		        }
	        });
}

void LayerStressIntegrator::sampleArrays(const LeanState& state)
{
	if (!samplesNow()) return;
	addSample(
	        state.disks.size(),
	        [&](auto&& visit) {
		        for (size_t id = 0; id < state.disks.size(); id++) { // in id order, as from the objects: the same sums
			        const Body::id_t         k = state.slotOf[id];
			        const LeanState::Disk&   d = state.disks[k];
			        const LeanState::Motion& m = state.motion[k];
			        if (d.radius < 0) continue;
			        visit(id, d.x, d.y, m.dynamic, d.mass, d.vx, d.vy);
		        }
	        },
	        [&](auto&& visit) { // this step's contacts, as the contact step left them (N n and the law's T)
		        for (size_t i = 0; i < state.pairs.size(); i++) {
			        const LeanState::Pair& p = state.pairs[i];
			        if (!p.real) continue;
			        const LeanState::Contact& c = state.contacts[i];
			        const Real                N = state.outcomes[i].N;
			        Real                      tx, ty; // the law's tangential force on disk 2
			        state.tangentialForce(i, tx, ty);
			        visit(state.bodyOf[p.slot1], state.bodyOf[p.slot2], c.cellDist, N * c.nx + tx, N * c.ny + ty);
		        }
	        });
}

} // namespace yade
