#include "CohesiveTensile.hpp"
#include "collision_mass.hpp"
#include "cohesive_tensile_kernel.h"
#include "require_range.h"

#include <core/Scene.hpp>
#include <core/State.hpp>
#include <lib/high-precision/Constants.hpp>


namespace yade {

YADE_PLUGIN((CohesiveTensileMat)(CohesiveTensilePhys)(Ip2_CohesiveTensileMat_CohesiveTensileMat_CohesiveTensilePhys)(
        Law2_ScGeom_CohesiveTensilePhys_Basic));

void CohesiveTensileMat::validate() const
{
	auto require = [](bool ok, const char* name, Real value, const char* range) {
		checks::require_range(ok, "CohesiveTensileMat", name, value, range);
	};
	// Written as !(x <op> bound) where NaN must fail too.
	require(kn > 0 && std::isfinite(kn), "kn", kn, "finite and > 0");
	require(ktOverKn >= 0 && std::isfinite(ktOverKn), "ktOverKn", ktOverKn, ">= 0");
	require(frictionCoeff >= 0 && std::isfinite(frictionCoeff), "frictionCoeff", frictionCoeff, ">= 0");
	require(restitution > 0 && restitution <= 1, "restitution", restitution, "in (0, 1]");
	require(pullOff >= 0 && std::isfinite(pullOff), "pullOff", pullOff, ">= 0");
	require(density > 0 && std::isfinite(density), "density", density, "finite and > 0");
}

CohesiveTensilePhys::Constants CohesiveTensilePhys::constantsBetween(const CohesiveTensileMat& a, const CohesiveTensileMat& b, double m1, double m2)
{
	Constants k;
	k.kn              = (&a == &b) ? a.kn : 2 * a.kn * b.kn / (a.kn + b.kn);
	k.ks              = math::min(a.ktOverKn, b.ktOverKn) * k.kn;
	k.frictionCoeff   = math::min(a.frictionCoeff, b.frictionCoeff);
	k.pullOff         = math::min(a.pullOff, b.pullOff);
	const double mstar = cohesive_tensile::reduced_mass(m1, m2);
	// Two fixed bodies never move relative to each other: no damping is needed (and m* is undefined).
	k.zeta = std::isnan(mstar) ? 0.0 : cohesive_tensile::damping_from_restitution(math::min(a.restitution, b.restitution), k.kn, mstar);
	return k;
}

shared_ptr<CohesiveTensilePhys> CohesiveTensilePhys::withConstants(const Constants& k)
{
	auto phys           = shared_ptr<CohesiveTensilePhys>(new CohesiveTensilePhys);
	phys->kn            = k.kn;
	phys->ks            = k.ks;
	phys->frictionCoeff = k.frictionCoeff;
	phys->pullOff       = k.pullOff;
	phys->zeta          = k.zeta;
	return phys;
}

void Ip2_CohesiveTensileMat_CohesiveTensileMat_CohesiveTensilePhys::go(
        const shared_ptr<Material>& m1, const shared_ptr<Material>& m2, const shared_ptr<Interaction>& I)
{
	if (I->phys) return;
	I->phys = CohesiveTensilePhys::between(
	        static_cast<const CohesiveTensileMat&>(*m1),
	        static_cast<const CohesiveTensileMat&>(*m2),
	        massForCollision(I->getId1(), scene),
	        massForCollision(I->getId2(), scene));
}

bool Law2_ScGeom_CohesiveTensilePhys_Basic::go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I)
{
	auto*      geom = static_cast<ScGeom*>(ig.get());
	auto*      phys = static_cast<CohesiveTensilePhys*>(ip.get());
	const Real h    = geom->penetrationDepth;
	if (!(h > 0)) return false; // the contact ends: no force at a distance

	const Body::id_t id1 = I->getId1(), id2 = I->getId2();
	const State*     s1  = Body::byId(id1, scene)->state.get();
	const State*     s2  = Body::byId(id2, scene)->state.get();
	const Vector3r&  n   = geom->normal; // from 1 to 2
	// Normal relative velocity; rotations add nothing along n for spheres. Across a periodic boundary the
	// image of body 2 moves with the cell's shift velocity (nonzero in a sheared cell).
	Vector3r relVel = s2->vel - s1->vel;
	if (scene->isPeriodic) relVel += scene->cell->intrShiftVel(I->cellDist);
	geom->rotate(phys->shearForce); // keep T in the contact plane as it turns
	const Vector3r inc = geom->shearIncrement();
	const double   nd[3] = { n[0], n[1], n[2] }, incd[3] = { inc[0], inc[1], inc[2] };
	double         T[3]  = { phys->shearForce[0], phys->shearForce[1], phys->shearForce[2] };
	const double   N     = phys->step<3>(h, nd, -relVel.dot(n), incd, T, extrapolateRate);
	const Vector3r f1    = -N * n - phys->shearForce; // on body 1
	scene->forces.addForce(id1, f1);
	scene->forces.addForce(id2, -f1);
	scene->forces.addTorque(id1, (geom->radius1 - 0.5 * h) * n.cross(f1));
	scene->forces.addTorque(id2, (geom->radius2 - 0.5 * h) * n.cross(f1));
	return true;
}

} // namespace yade
