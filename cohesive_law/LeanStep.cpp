#include "LeanStep.hpp"
#include "DiskContactLoop.hpp"
#include "DiskNewtonIntegrator.hpp"
#include "LayerStressIntegrator.hpp"
#include "PlaneShearController.hpp"

#include <core/Omega.hpp>
#include <core/Scene.hpp>
#include <core/Timing.hpp>
#include <pkg/common/ForceResetter.hpp>
#include <pkg/common/InsertionSortCollider.hpp>

#include <cmath>

namespace yade {

YADE_PLUGIN((LeanStep));

const DiskContactLoop* LeanStep::findContactLoop(const Scene& scene)
{
	for (const auto& e : scene.engines) {
		if (const auto* loop = dynamic_cast<const DiskContactLoop*>(e.get())) return loop;
		if (const auto* step = dynamic_cast<const LeanStep*>(e.get()))
			for (const auto& inner : step->engines)
				if (const auto* loop = dynamic_cast<const DiskContactLoop*>(inner.get())) return loop;
	}
	return nullptr;
}

void LeanStep::readAll()
{
	bool disks = false; // the contact loop's check of the bodies, when there is one
	for (const auto& e : engines)
		disks = disks || dynamic_cast<const DiskContactLoop*>(e.get());
	state.readBodies(scene, disks);
	state.readContacts(scene);
	current  = true;
}

void LeanStep::writeAll()
{
	state.writeBodies(scene);
	state.writeContacts();
	if (forcesResetDue) { // the reset ForceResetter left to this point (below)
		scene->forces.reset(scene->iter);
		forcesResetDue = false;
	}
	state.addLoadsToForces(scene); // this step's contact forces, for whoever reads O.forces
	syncs++;
}

// The step after which the runner stops: O.run(n)'s last (SimulationFlow stops when iter, incremented after the
// engines, reaches stopAtIter), O.run() to a time, a step outside a run (O.step(), or a run paused during this step),
// and every step of a run without a bound (a pause from another thread may come at any step).
bool LeanStep::lastStepOfRun() const
{
	if (!Omega::instance().isRunning()) return true;
	if (scene->stopAtIter <= scene->iter) return true;
	if (scene->iter + 1 == scene->stopAtIter) return true;
	return scene->stopAtTime > 0 && scene->time + scene->dt >= scene->stopAtTime * (1 - 1e-12);
}

bool LeanStep::runForeign(Engine& e)
{
	if (!e.isActivated()) return false;
	state.forcesZeroIter = -1; // it may add forces
	writeAll();
	current = false;
	e.action();
	readAll(); // it may have changed anything: bodies, velocities, contacts, their physics
	return true;
}

bool LeanStep::runCollider(Collider& collider)
{
	if (!collider.isActivated()) return false;
	state.writeBodies(scene); // it boxes the bodies where they are; their contacts' objects it does not read
	collider.action();
	state.readBoxes(scene);
	state.followContainer(scene);
	return true;
}

void LeanStep::invalidatePersistentData()
{
	for (const auto& e : engines)
		if (auto* collider = dynamic_cast<Collider*>(e.get())) collider->invalidatePersistentData();
	if (current) { // a flip in the prologue of a step: the arrays hold the state, the interactions the new images
		writeAll();
		current = false;
	}
}

void LeanStep::action()
{
	if (!current) readAll();
	const bool            timing = TimingInfo::enabled;
	TimingInfo::delta     last   = TimingInfo::getNow();
	LeanState::StressSums sums;
	try {
		for (const auto& e : engines) {
			e->scene = scene;
			if (e->dead) continue;
			bool ran = true;
			if (auto* loop = dynamic_cast<DiskContactLoop*>(e.get())) {
				loop->step(state, sums);
			} else if (auto* newton = dynamic_cast<DiskNewtonIntegrator*>(e.get())) {
				state.integrate(scene, *newton);
			} else if (auto* collider = dynamic_cast<InsertionSortCollider*>(e.get())) {
				ran = runCollider(*collider);
			} else if (dynamic_cast<ForceResetter*>(e.get())) { // the force container only
				// Only a write-back lets anyone read the container, and the lean engines do not while it is due to
				// hold zeros: the reset (a memset of 48 bytes a body) is left to the next write-back, unless the
				// container holds what a reset keeps or must take now (permanent forces, forces added unsynced)
				ForceContainer& forces = scene->forces;
				if (forces.synced && !forces.getPermForceUsed()) forcesResetDue = true;
				else {
					e->action();
					forcesResetDue = false;
				}
				state.forcesZeroIter = forces.synced ? scene->iter : -1; // not synced after a reset: permanent forces
			} else if (dynamic_cast<PlaneShearController*>(e.get()) && findContactLoop(*scene) && findContactLoop(*scene)->sumStress) {
				ran = e->isActivated();
				if (ran) e->action(); // the cell and the contact loop's stress sums only
			} else if (auto* layers = dynamic_cast<LayerStressIntegrator*>(e.get())) {
				// from the arrays after this step's contact step (else from the objects); nothing at the other steps
				if (!layers->samplesNow()) ran = false;
				else if (state.outcomesIter == scene->iter) layers->sampleArrays(state);
				else
					ran = runForeign(*e);
			} else
				ran = runForeign(*e);
			if (timing && ran) {
				const TimingInfo::delta now = TimingInfo::getNow();
				e->timingInfo.nsec += now - last;
				e->timingInfo.nExec += 1;
				last = now;
			}
		}
	} catch (...) { // the objects are what the step had made of them so far, for whoever looks after the error
		writeAll();
		current = false;
		throw;
	}
	if (lastStepOfRun()) {
		writeAll();
		current = false;
	}
}

} // namespace yade
