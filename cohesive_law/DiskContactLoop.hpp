// The lean 2D path of the contact loop: for disks of CohesiveTensileMat, it does in one pass what
// InteractionLoop([Ig2_Sphere_Sphere_ScGeom], [Ip2_CohesiveTensileMat_...], [Law2_ScGeom_CohesiveTensilePhys_Basic])
// does through three dispatchers: the same geometry (ScGeom, with YADE's anti-ratcheting relative velocity),
// the same physics and the same forces (the law is in cohesive_tensile_kernel.h), and it sums the contact
// stress (contact and kinetic) on the way, which the shear cell would otherwise compute in second loops.
#pragma once

#include "CohesiveTensile.hpp"

#include <core/GlobalEngine.hpp>
#include <core/Interaction.hpp>
#include <pkg/dem/ScGeom.hpp>
#include <lib/base/Math.hpp>

namespace yade {

class DiskContactLoop : public GlobalEngine {
public:
	void action() override;

private:
	size_t checkedBodies = 0; // bodies checked to be disks of CohesiveTensileMat (again when the count changes)
	// The loop works in the plane (x, y; spin about z) on compact arrays: YADE's Vector3r operations do not inline
	// in this build, and the per-interaction heap objects no longer fit in the cache at a few thousand disks.
	struct Disk {
		Real x, y, vx, vy, spin;
		Real radius; // < 0: no body with this id
	};
	std::vector<Disk> disks; // this step's state of every body, by id
	struct Load {
		Real fx, fy, torque;
	};
	std::vector<Load> loads; // this step's contact forces and torques (about z), by id
	// Every interaction of the container, in its order, with pointers to its parts and its last normal, read in
	// sequence, so that the heap objects can be fetched ahead. The interaction (ids; its periodic image, which a
	// flip of the cell changes) and the physics (which Python may change between steps) are read in place every
	// step; the ScGeom is written, never read.
	struct Contact {
		shared_ptr<Interaction> I; // held, so that its address is never reused by a new interaction in the cache
		ScGeom*                 geom; // null: a potential contact
		CohesiveTensilePhys*    phys;
		Real                    nx, ny;       // the normal at the last step (ScGeom's, which is written, not read)
	};
	std::vector<Contact> contacts;
	void                 load(Contact& c, const shared_ptr<Interaction>& I);
	void                 makeReal(Contact& c, Real r1, Real r2, Real nx, Real ny);
	void                 endContact(Contact& c);

public:
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(DiskContactLoop, GlobalEngine,
		"Contacts of 2D disks (spheres moving in the xy plane) with :yref:`CohesiveTensileMat`, in one loop: geometry, "
		"physics and the law of Rognon et al. (CFM 2007), identical to InteractionLoop with Ig2_Sphere_Sphere_ScGeom, "
		"Ip2_CohesiveTensileMat_CohesiveTensileMat_CohesiveTensilePhys and Law2_ScGeom_CohesiveTensilePhys_Basic (tested "
		"step by step against it), without the dispatch. Fills the same ``ScGeom`` and ``CohesiveTensilePhys`` so that "
		"everything reading the contacts works unchanged. Every body must be a Sphere with a CohesiveTensileMat, in the "
		"plane z = 0 (checked on each new contact).",
		((bool, extrapolateRate, false, , "As :yref:`Law2_ScGeom_CohesiveTensilePhys_Basic.extrapolateRate`."))
		((bool, sumStress, false, , "Sum the cell's contact and kinetic stress this step (for :yref:`PlaneShearController`, which takes them instead of looping again; cohesive_engines sets it when the scene has one)."))
		((Matrix3r, contactStressSum, Matrix3r::Zero(), Attr::readonly, "$\\sum_c f_2 \\otimes \\ell_{12}$ over this step's contacts (force on body 2, branch from 1 to 2 across the periodic cell), not divided by the area."))
		((Matrix3r, kineticStressSum, Matrix3r::Zero(), Attr::readonly, "$\\sum_i m_i v'_i \\otimes v'_i$ over the dynamic bodies, $v'$ relative to the mean flow about the centre of mass (as :yref:`PlaneShearController`), periodic cells only; not divided by the area."))
		((long, stressIter, -1, Attr::readonly, "The step at which the stress sums were last made (with ``sumStress``)."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(DiskContactLoop);

} // namespace yade
