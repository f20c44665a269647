// The cohesive law of Rognon et al. as the lean path's contact-law policy: everything the lean engine (LeanState)
// needs of a law, in one place, on plain numbers. The engine keeps each contact's geometry (normal, periodic image),
// its elastic tangential force and the outcome it writes back; the law keeps its own record:
//
//   Material, Phys                the law's YADE classes (the stock path's: Ip2 and Law2 use the same functions)
//   Record                        per contact: its constants and its history, besides the tangential force
//   between(m1, m2, mass1, mass2) the record of a new contact of two materials (the mixing, as the Ip2's)
//   read(phys) / write(record, h, N, phys) / make(record)   to and from the law's IPhys, for write-backs
//   step(record, h, hdotHalf, extrapolate, T, inc) -> N     one step in the plane (the kernel's contact_step)
//   normalForce(record, h, hdot)  the normal force alone, to recompute an outcome
//
// A second law is another such policy; the lean engine names the one it takes in LeanState::Law.
#pragma once

#include "CohesiveTensile.hpp"
#include "cohesive_tensile_kernel.h"

namespace yade {

struct CohesiveTensileLaw {
	using Material = CohesiveTensileMat;
	using Phys     = CohesiveTensilePhys;
	static constexpr const char* materialName = "CohesiveTensileMat";
	struct Record {
		Real kn, ks, zeta, pullOff, mu, prevHdot;
	};

	static void between(const Material& a, const Material& b, double m1, double m2, Record& r)
	{
		const Phys::Constants k = Phys::constantsBetween(a, b, m1, m2);
		// what read() would find in a new CohesiveTensilePhys (between's, and its defaults)
		r = Record { k.kn, k.ks, k.zeta, k.pullOff, k.frictionCoeff, NaN };
	}
	static void read(const Phys& p, Record& r) { r = Record { p.kn, p.ks, p.zeta, p.pullOff, p.frictionCoeff, p.prevHdot }; }
	static void write(const Record& r, Real h, Real N, Phys& p)
	{
		p.prevHdot           = r.prevHdot;
		p.elasticNormalForce = cohesive_tensile::elastic_normal_force(r.kn, h);
		p.totalNormalForce   = N;
		p.isAttractive       = N < 0;
	}
	static shared_ptr<Phys> make(const Record& r) { return Phys::withConstants({ r.kn, r.ks, r.mu, r.pullOff, r.zeta }); }
	static Real step(Record& r, Real h, Real hdotHalf, bool extrapolate, double (&T)[2], const double (&inc)[2])
	{
		double     prev = r.prevHdot;
		const Real N    = cohesive_tensile::contact_step<2>(r.kn, r.ks, r.zeta, r.pullOff, r.mu, h, hdotHalf, prev, extrapolate, T, inc);
		r.prevHdot      = prev;
		return N;
	}
	static Real normalForce(const Record& r, Real h, Real hdot) { return cohesive_tensile::normal_force(r.kn, r.zeta, r.pullOff, h, hdot); }
};

} // namespace yade
