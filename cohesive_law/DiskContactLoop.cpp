#include "DiskContactLoop.hpp"
#include "CohesiveTensile.hpp"

#include <core/Scene.hpp>
#include <core/State.hpp>
#include <pkg/common/Sphere.hpp>
#include <pkg/dem/ScGeom.hpp>

#include <stdexcept>
#include <string>

namespace yade {

YADE_PLUGIN((DiskContactLoop));

namespace {
	void checkDisk(const Body& b)
	{
		if (!dynamic_cast<const Sphere*>(b.shape.get()) || !dynamic_cast<const CohesiveTensileMat*>(b.material.get()))
			throw std::runtime_error("DiskContactLoop: body #" + std::to_string(b.getId())
			                         + " is not a Sphere of CohesiveTensileMat; use InteractionLoop for other bodies.");
		if (b.state->pos[2] != 0)
			throw std::runtime_error("DiskContactLoop: body #" + std::to_string(b.getId()) + " is out of the plane z = 0.");
	}
	Real radius(const Body& b) { return static_cast<const Sphere*>(b.shape.get())->radius; }
}

void DiskContactLoop::action()
{
	const bool     periodic = scene->isPeriodic;
	const Matrix3r hSize    = periodic ? scene->cell->hSize : Matrix3r::Identity();
	const Real     dt       = scene->dt;
	Matrix3r       sigma    = Matrix3r::Zero();
	if (scene->bodies->size() != checkedBodies) { // every body once (the casts below are static), then each new contact
		for (const auto& b : *scene->bodies)
			if (b) checkDisk(*b);
		checkedBodies = scene->bodies->size();
	}
	// the disks' state in one contiguous array, and the forces summed per body before they go to
	// scene->forces once: far fewer pointer chases than through Body and State for every contact
	const size_t nBodies = scene->bodies->size();
	disks.resize(nBodies);
	bodyForces.assign(nBodies, Vector3r::Zero());
	bodyTorques.assign(nBodies, Vector3r::Zero());
	// on the way, the kinetic stress relative to the mean flow about the centre of mass (see
	// PlaneShearController): with u = v - velGrad x, sum m v' v'^T = sum m u u^T - M u_cm u_cm^T
	const Matrix3r& velGrad = scene->cell->velGrad;
	Real            mass    = 0;
	Vector3r        mu      = Vector3r::Zero();
	Matrix3r        muu     = Matrix3r::Zero();
	for (size_t id = 0; id < nBodies; id++) {
		const Body* b = (*scene->bodies)[id].get();
		if (!b) {
			disks[id] = Disk { Vector3r::Zero(), Vector3r::Zero(), Vector3r::Zero(), -1 };
			continue;
		}
		const State& st = *b->state;
		disks[id]       = Disk { st.pos, st.vel, st.angVel, radius(*b) };
		if (sumStress && periodic && b->isDynamic()) {
			const Vector3r u = st.vel - velGrad * st.pos;
			mass += st.mass;
			mu += st.mass * u;
			muu += st.mass * u * u.transpose();
		}
	}
	for (const auto& I : *scene->interactions) {
		const Body::id_t id1 = I->getId1(), id2 = I->getId2();
		if (size_t(id1) >= nBodies || size_t(id2) >= nBodies || disks[id1].radius < 0 || disks[id2].radius < 0) {
			scene->interactions->requestErase(I);
			continue;
		}
		const Disk &s1 = disks[id1], &s2 = disks[id2];
		const Vector3i& cd      = I->cellDist;
		const bool      across  = periodic && (cd[0] || cd[1] || cd[2]); // most contacts are inside the cell
		const Vector3r shift2   = across ? Vector3r(hSize * cd.cast<Real>()) : Vector3r::Zero();
		const Vector3r branch   = s2.pos + shift2 - s1.pos;
		const bool     wasReal  = I->isReal();
		auto*          geom     = static_cast<ScGeom*>(I->geom.get());
		const Real     r1       = s1.radius;
		const Real     r2       = s2.radius;
		const Real     distSq   = branch.squaredNorm();
		if (!wasReal && distSq > (r1 + r2) * (r1 + r2)) continue; // still apart: a potential contact
		const Real     dist     = std::sqrt(distSq);
		const Vector3r n        = branch / dist;
		const Real     h        = r1 + r2 - dist;
		if (!(h > 0)) { // the contact ends: no force at a distance
			if (wasReal) scene->interactions->requestErase(I);
			continue;
		}
		if (!wasReal) {
			const Body* b1 = Body::byId(id1, scene).get();
			const Body* b2 = Body::byId(id2, scene).get();
			checkDisk(*b1);
			checkDisk(*b2);
			auto g = shared_ptr<ScGeom>(new ScGeom);
			g->radius1 = r1;
			g->radius2 = r2;
			g->normal  = n;
			I->geom    = g;
			geom       = g.get();
			I->phys    = CohesiveTensilePhys::between(
                                static_cast<const CohesiveTensileMat&>(*b1->material),
                                static_cast<const CohesiveTensileMat&>(*b2->material),
                                massForCollision(id1, scene),
                                massForCollision(id2, scene));
			I->iterMadeReal = scene->iter;
		}
		auto* phys = static_cast<CohesiveTensilePhys*>(I->phys.get());
		// geometry, as Ig2_Sphere_Sphere_ScGeom and ScGeom::precompute (a disk's spin is along z, normal to n,
		// so the twist about n is zero)
		const Vector3r rotationAxis = wasReal ? Vector3r(geom->normal.cross(n)) : Vector3r::Zero();
		geom->normal                = n;
		geom->penetrationDepth      = h;
		geom->contactPoint          = s1.pos + (r1 - 0.5 * h) * n;
		const Vector3r shiftVel     = across ? scene->cell->intrShiftVel(cd) : Vector3r::Zero();
		const Real     alpha        = (r1 + r2) / (r1 + r2 - h); // YADE's anti-ratcheting branch lengths
		Vector3r       relVel       = alpha * (s2.vel - s1.vel + shiftVel) + s2.angVel.cross(-r2 * n) - s1.angVel.cross(r1 * n);
		geom->shearInc              = (relVel - n.dot(relVel) * n) * dt;

		phys->shearForce -= phys->shearForce.cross(rotationAxis); // keep T in the contact plane as it turns
		const Vector3r f1 = phys->updateForces(h, n, -(s2.vel - s1.vel + shiftVel).dot(n), geom->shearInc, extrapolateRate); // on body 1
		bodyForces[id1] += f1;
		bodyForces[id2] -= f1;
		bodyTorques[id1] += (r1 - 0.5 * h) * n.cross(f1);
		bodyTorques[id2] += (r2 - 0.5 * h) * n.cross(f1);
		if (sumStress) sigma -= f1 * branch.transpose();
	}
	for (size_t id = 0; id < nBodies; id++) {
		if (bodyForces[id] != Vector3r::Zero()) scene->forces.addForce(id, bodyForces[id]);
		if (bodyTorques[id] != Vector3r::Zero()) scene->forces.addTorque(id, bodyTorques[id]);
	}
	if (sumStress) {
		contactStressSum = sigma;
		kineticStressSum = mass > 0 ? Matrix3r(muu - mu * mu.transpose() / mass) : Matrix3r::Zero();
		stressIter       = scene->iter;
	}
}

} // namespace yade
