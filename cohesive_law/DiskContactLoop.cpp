#include "DiskContactLoop.hpp"
#include "CohesiveTensile.hpp"
#include "prefetch_bodies.h"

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

void DiskContactLoop::load(Contact& c, const shared_ptr<Interaction>& I)
{
	c.I    = I;
	c.geom = nullptr;
	c.phys = nullptr;
	if (!I->isReal()) return;
	c.geom = dynamic_cast<ScGeom*>(I->geom.get());
	c.phys = dynamic_cast<CohesiveTensilePhys*>(I->phys.get());
	if (!c.geom || !c.phys)
		throw std::runtime_error("DiskContactLoop: interaction #" + std::to_string(I->getId1()) + "+#" + std::to_string(I->getId2())
		                         + " has no ScGeom and CohesiveTensilePhys; use InteractionLoop for other contacts.");
	c.nx = c.geom->normal[0];
	c.ny = c.geom->normal[1];
}

void DiskContactLoop::makeReal(Contact& c, Real r1, Real r2, Real nx, Real ny)
{
	const Body::id_t id1 = c.I->getId1(), id2 = c.I->getId2();
	const Body*      b1  = Body::byId(id1, scene).get();
	const Body*      b2  = Body::byId(id2, scene).get();
	checkDisk(*b1);
	checkDisk(*b2);
	auto g     = shared_ptr<ScGeom>(new ScGeom);
	g->radius1 = r1;
	g->radius2 = r2;
	g->normal  = Vector3r(nx, ny, 0);
	c.I->geom  = g;
	c.I->phys  = CohesiveTensilePhys::between(
                static_cast<const CohesiveTensileMat&>(*b1->material),
                static_cast<const CohesiveTensileMat&>(*b2->material),
                massForCollision(id1, scene),
                massForCollision(id2, scene));
	c.I->iterMadeReal = scene->iter;
	load(c, c.I);
}

void DiskContactLoop::endContact(Contact& c)
{
	scene->interactions->requestErase(c.I);
	c.geom = nullptr;
	c.phys = nullptr;
}

void DiskContactLoop::action()
{
	const bool     periodic = scene->isPeriodic;
	const Matrix3r hSize    = periodic ? scene->cell->hSize : Matrix3r::Identity();
	const Real     dt       = scene->dt;
	if (scene->bodies->size() != checkedBodies) { // every body once (the casts below are static), then each new contact
		for (const auto& b : *scene->bodies)
			if (b) checkDisk(*b);
		checkedBodies = scene->bodies->size();
	}
	// the disks' state in one contiguous array, and the forces summed per body before they go to
	// scene->forces once: far fewer pointer chases than through Body and State for every contact
	const size_t nBodies = scene->bodies->size();
	disks.resize(nBodies);
	loads.assign(nBodies, Load { 0, 0, 0 });
	// on the way, the kinetic stress relative to the mean flow about the centre of mass (see
	// PlaneShearController): with u = v - velGrad x, sum m v' v'^T = sum m u u^T - M u_cm u_cm^T
	const Matrix3r& L    = scene->cell->velGrad;
	Real            mass = 0, mux = 0, muy = 0, muxx = 0, muxy = 0, muyy = 0;
	const bool      kinetic = sumStress && periodic;
	const std::vector<shared_ptr<Body>>& bodies = scene->bodies->body;
	for (size_t id = 0; id < nBodies; id++) {
		prefetchForContacts(bodies, id);
		const Body* b = bodies[id].get();
		if (!b) {
			disks[id] = Disk { 0, 0, 0, 0, 0, -1 };
			continue;
		}
		const State&    st  = *b->state;
		const Vector3r& pos = st.se3.position; // st.pos, without the load of the reference (prefetch_bodies.h)
		disks[id]           = Disk { pos[0], pos[1], st.vel[0], st.vel[1], st.angVel[2], radius(*b) };
		if (kinetic && b->isDynamic()) {
			const Real m = st.mass, ux = st.vel[0] - L(0, 0) * pos[0] - L(0, 1) * pos[1],
			           uy = st.vel[1] - L(1, 0) * pos[0] - L(1, 1) * pos[1];
			mass += m;
			mux += m * ux;
			muy += m * uy;
			muxx += m * ux * ux;
			muxy += m * ux * uy;
			muyy += m * uy * uy;
		}
	}
	Real sxx = 0, sxy = 0, syx = 0, syy = 0; // the contact stress sum
	// the compact copy follows the container: an entry is (re)loaded where the container holds another
	// interaction at its index (the collider adds at the end; an erase moves the last one into the gap)
	InteractionContainer& container = *scene->interactions;
	const size_t          nContacts = container.size();
	contacts.resize(nContacts);
	for (size_t i = 0; i < nContacts; i++) {
		Contact&                       c = contacts[i];
		const shared_ptr<Interaction>& I = container[i];
		if (c.I != I) load(c, I);
		if (i + 8 < nContacts) { // what is read below, eight contacts ahead: the ids and periodic image of the
			const Contact& ahead = contacts[i + 8]; // interaction (a flip of the cell changes it), the physics,
			if (ahead.I) {                         // and the geometry, which is written
				__builtin_prefetch(&ahead.I->getId1());
				__builtin_prefetch(&ahead.I->cellDist);
			}
			if (const CohesiveTensilePhys* p = ahead.phys) {
				__builtin_prefetch(&p->kn);
				__builtin_prefetch(&p->shearForce);
				__builtin_prefetch(&p->frictionCoeff);
			}
			if (const ScGeom* g = ahead.geom) {
				__builtin_prefetch(&g->normal, 1);
				__builtin_prefetch(&g->shearInc, 1);
			}
		}
		const Body::id_t id1 = I->getId1(), id2 = I->getId2();
		if (size_t(id1) >= nBodies || size_t(id2) >= nBodies || disks[id1].radius < 0 || disks[id2].radius < 0) {
			endContact(c);
			continue;
		}
		const Disk &s1 = disks[id1], &s2 = disks[id2];
		const Vector3i& cd     = I->cellDist;
		const bool      across = periodic && (cd[0] || cd[1] || cd[2]); // most contacts are inside the cell
		Real            bx = s2.x - s1.x, by = s2.y - s1.y;               // branch from 1 to 2
		Real            dvx = s2.vx - s1.vx, dvy = s2.vy - s1.vy;         // velocity of 2's image relative to 1
		if (across) {
			const Vector3r shift = hSize * cd.cast<Real>(), shiftVel = scene->cell->intrShiftVel(cd);
			bx += shift[0];
			by += shift[1];
			dvx += shiftVel[0];
			dvy += shiftVel[1];
		}
		const bool wasReal = c.phys;
		const Real r1 = s1.radius, r2 = s2.radius;
		const Real distSq = bx * bx + by * by;
		if (!wasReal && distSq > (r1 + r2) * (r1 + r2)) continue; // still apart: a potential contact
		const Real dist = std::sqrt(distSq);
		const Real nx = bx / dist, ny = by / dist;
		const Real h  = r1 + r2 - dist;
		if (!(h > 0)) { // the contact ends: no force at a distance
			if (wasReal) endContact(c);
			continue;
		}
		if (!wasReal) makeReal(c, r1, r2, nx, ny);
		// geometry, as Ig2_Sphere_Sphere_ScGeom and ScGeom::precompute in the plane: the rotation of the normal is
		// about z, and T (in the plane) turns with it; a disk's spin is normal to n, so the twist about n is zero
		const Real turn = wasReal ? c.nx * ny - c.ny * nx : 0; // z of old normal x new normal
		CohesiveTensilePhys& p  = *c.phys; // its constants and state are read here: Python may have changed them
		const Real           tx = p.shearForce[0], ty = p.shearForce[1];
		double               T[2] = { tx - ty * turn, ty + tx * turn };
		c.nx                      = nx;
		c.ny                      = ny;
		// relative velocity at the contact, with YADE's anti-ratcheting branch lengths; spin x (-r2 n) - spin x (r1 n)
		const Real   alpha = (r1 + r2) / (r1 + r2 - h);
		const Real   spin  = r1 * s1.spin + r2 * s2.spin;
		const Real   rvx = alpha * dvx + spin * ny, rvy = alpha * dvy - spin * nx;
		const Real   rvn = rvx * nx + rvy * ny;
		const double n2[2] = { nx, ny }, inc[2] = { (rvx - rvn * nx) * dt, (rvy - rvn * ny) * dt };
		// the law, as in Law2_ScGeom_CohesiveTensilePhys_Basic (the same function, in the plane)
		const Real N   = p.step<2>(h, n2, -(dvx * nx + dvy * ny), inc, T, extrapolateRate);
		const Real fx  = -N * nx - T[0], fy = -N * ny - T[1]; // on body 1
		const Real nxf = nx * fy - ny * fx;                   // z of n x f
		loads[id1].fx += fx;
		loads[id1].fy += fy;
		loads[id1].torque += (r1 - 0.5 * h) * nxf;
		loads[id2].fx -= fx;
		loads[id2].fy -= fy;
		loads[id2].torque += (r2 - 0.5 * h) * nxf;
		if (sumStress) {
			sxx -= fx * bx;
			sxy -= fx * by;
			syx -= fy * bx;
			syy -= fy * by;
		}
		// for everyone who reads the contacts (recorders, other engines, saved states)
		ScGeom& g             = *c.geom;
		g.normal              = Vector3r(nx, ny, 0);
		g.penetrationDepth    = h;
		g.contactPoint        = Vector3r(s1.x + (r1 - 0.5 * h) * nx, s1.y + (r1 - 0.5 * h) * ny, 0);
		g.shearInc            = Vector3r(inc[0], inc[1], 0);
	}
	// to scene->forces, once per body. With OpenMP, ForceContainer::addForce looks up the thread and checks the size
	// of its array on every call (~6 % of a step at n = 4000); after sync() (a no-op unless another engine has added
	// forces this step) the loads go straight into the summed arrays, which is what sync() would do with them.
	ForceContainer& forces = scene->forces;
#ifdef YADE_OPENMP
	if (nBodies) forces.addMaxId(Body::id_t(nBodies - 1)); // so that sync() sizes the summed arrays for every body
	forces.sync();
	for (size_t id = 0; id < nBodies; id++) {
		const Load& l = loads[id];
		if (l.fx != 0 || l.fy != 0) forces.addForceUnsynced(id, Vector3r(l.fx, l.fy, 0));
		if (l.torque != 0) forces.addTorqueUnsynced(id, Vector3r(0, 0, l.torque));
	}
#else
	for (size_t id = 0; id < nBodies; id++) {
		const Load& l = loads[id];
		if (l.fx != 0 || l.fy != 0) forces.addForce(id, Vector3r(l.fx, l.fy, 0));
		if (l.torque != 0) forces.addTorque(id, Vector3r(0, 0, l.torque));
	}
#endif
	if (sumStress) {
		contactStressSum << sxx, sxy, 0, syx, syy, 0, 0, 0, 0;
		kineticStressSum = Matrix3r::Zero();
		if (mass > 0) {
			kineticStressSum(0, 0) = muxx - mux * mux / mass;
			kineticStressSum(0, 1) = kineticStressSum(1, 0) = muxy - mux * muy / mass;
			kineticStressSum(1, 1) = muyy - muy * muy / mass;
		}
		stressIter = scene->iter;
	}
}

} // namespace yade
