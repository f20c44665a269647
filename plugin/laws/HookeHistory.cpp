#include "HookeHistory.hpp"
#include "collision_mass.hpp"
#include "reduced_mass.h"
#include "require_range.h"

#include <core/Scene.hpp>
#include <core/State.hpp>

namespace yade {

YADE_PLUGIN((HookeHistoryMat)(HookeHistoryPhys)(Ip2_HookeHistoryMat_HookeHistoryMat_HookeHistoryPhys)(Law2_ScGeom_HookeHistoryPhys_Basic));

void HookeHistoryMat::validate() const
{
	auto require = [](bool ok, const char* name, Real value, const char* range) {
		checks::require_range(ok, "HookeHistoryMat", name, value, range);
	};
	require(kn > 0 && std::isfinite(kn), "kn", kn, "finite and > 0");
	require(kt >= 0 && std::isfinite(kt), "kt", kt, "finite and >= 0");
	require(gammaN >= 0 && std::isfinite(gammaN), "gammaN", gammaN, "finite and >= 0");
	require(gammaT >= 0 && std::isfinite(gammaT), "gammaT", gammaT, "finite and >= 0");
	require(frictionCoeff >= 0 && std::isfinite(frictionCoeff), "frictionCoeff", frictionCoeff, "finite and >= 0");
	require(density > 0 && std::isfinite(density), "density", density, "finite and > 0");
}

HookeHistoryPhys::Constants HookeHistoryPhys::constantsBetween(const HookeHistoryMat& a, const HookeHistoryMat& b, double m1, double m2)
{
	const bool   same = &a == &b;
	const auto   harmonic = [same](double x, double y) { return same ? x : (x + y > 0 ? 2 * x * y / (x + y) : 0.0); };
	const double meff = contact::reduced_mass(m1, m2); // NaN for two fixed bodies: no damping needed
	const double gn = same ? a.gammaN : 0.5 * (a.gammaN + b.gammaN), gt = same ? a.gammaT : 0.5 * (a.gammaT + b.gammaT);
	return Constants { harmonic(a.kn, b.kn), harmonic(a.kt, b.kt), std::isnan(meff) ? 0.0 : hooke_history::damping(meff, gn),
		           std::isnan(meff) ? 0.0 : hooke_history::damping(meff, gt), math::min(a.frictionCoeff, b.frictionCoeff) };
}

shared_ptr<HookeHistoryPhys> HookeHistoryPhys::withConstants(const Constants& k)
{
	auto phys           = shared_ptr<HookeHistoryPhys>(new HookeHistoryPhys);
	phys->kn            = k.kn;
	phys->ks            = k.kt;
	phys->zetaN         = k.zetaN;
	phys->zetaT         = k.zetaT;
	phys->frictionCoeff = k.mu;
	return phys;
}

void Ip2_HookeHistoryMat_HookeHistoryMat_HookeHistoryPhys::go(const shared_ptr<Material>& m1, const shared_ptr<Material>& m2, const shared_ptr<Interaction>& I)
{
	if (I->phys) return;
	I->phys = HookeHistoryPhys::withConstants(HookeHistoryPhys::constantsBetween(
	        static_cast<const HookeHistoryMat&>(*m1), static_cast<const HookeHistoryMat&>(*m2), massForCollision(I->getId1(), scene),
	        massForCollision(I->getId2(), scene)));
}

bool Law2_ScGeom_HookeHistoryPhys_Basic::go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I)
{
	auto*      geom = static_cast<ScGeom*>(ig.get());
	auto*      phys = static_cast<HookeHistoryPhys*>(ip.get());
	const Real h    = geom->penetrationDepth;
	if (!(h > 0)) return false;
	const Body::id_t id1 = I->getId1(), id2 = I->getId2();
	const State*     s1 = Body::byId(id1, scene)->state.get();
	const State*     s2 = Body::byId(id2, scene)->state.get();
	const Vector3r&  n  = geom->normal; // from 1 to 2
	Vector3r         vr = s1->vel - s2->vel; // body 1 relative to body 2's image, whose velocity has the cell's shift
	if (scene->isPeriodic) vr -= scene->cell->intrShiftVel(I->cellDist);
	const Real     hdot = vr.dot(n);
	const Vector3r w    = geom->radius1 * s1->angVel + geom->radius2 * s2->angVel;
	const Vector3r vtr  = vr - hdot * n + w.cross(n);
	const double   nd[3] = { n[0], n[1], n[2] }, vd[3] = { vtr[0], vtr[1], vtr[2] };
	double         E[3]  = { phys->springForce[0], phys->springForce[1], phys->springForce[2] }, T[3];
	const double   N     = hooke_history::contact_step<3>(phys->kn, phys->ks, phys->zetaN, phys->zetaT, phys->frictionCoeff, h, hdot, nd, vd, scene->dt, E, T);
	phys->springForce      = Vector3r(E[0], E[1], E[2]);
	phys->shearForce       = Vector3r(T[0], T[1], T[2]);
	phys->normalForce      = N * n;
	phys->totalNormalForce = N;
	const Vector3r f1      = -N * n - phys->shearForce; // on body 1
	scene->forces.addForce(id1, f1);
	scene->forces.addForce(id2, -f1);
	// LAMMPS's levers: the radii (torque r n x T' with T' the tangential force on body 1, for both bodies)
	scene->forces.addTorque(id1, geom->radius1 * n.cross(f1));
	scene->forces.addTorque(id2, geom->radius2 * n.cross(f1));
	return true;
}

} // namespace yade
