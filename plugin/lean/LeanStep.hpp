// The step of the lean 2D path on its own arrays (docs/lean_state.md): one engine that holds the scene's engines
// and runs them in turn, so that it knows when an engine outside the lean path runs. DiskContactLoop,
// DiskNewtonIntegrator, ForceResetter and any LeanStepClient (PlaneShearController, LayerStressIntegrator) work on (or beside) LeanState's arrays; before any
// other engine that is activated, the arrays are written back to YADE's objects, and after it they are read again.
// At the end of the last step of a run they are written back, and the next step reads everything anew, so edits
// from Python between runs, O.save and O.load all see and give exact objects.
#pragma once

#include "LeanState.hpp"
#include "LeanStepClient.hpp"

#include <pkg/common/Collider.hpp>

#include <boost/weak_ptr.hpp>

#include <vector>

namespace yade {

class DiskContactLoop;

// It is a Collider only so that Cell::flipCell, which looks among O.engines for colliders to invalidate after a flip,
// reaches the collider inside it (and this engine, whose contacts' periodic images the flip changed).
class LeanStep : public Collider {
	// what each of engines is to the step, found once for a list of engines (dynamic_cast and typeid compare type
	// names across the plugins' libraries: ~30 casts a step were 1.5 % of a step at n = 1000, perf)
	enum class Kind { contactLoop, newton, collider, forceReset, client, pyRunner, foreign }; // client: a LeanStepClient
	std::vector<Kind>                kinds;       // by index of engines
	std::vector<LeanStepClient*>     clients;     // by index of engines: the engine as a LeanStepClient, or null
	const DiskContactLoop*           sceneLoop = nullptr; // findContactLoop(*scene) for these engines
	std::vector<boost::weak_ptr<Engine>> seenEngines; // the engines kinds are of
	void                             classify();
	// the controller needs no write-back: the contact loop sums the stress it reads
	bool controllerKnown() const;
	LeanState state;
	bool      current = false; // whether the arrays hold the state (else YADE's objects do, and are read first)
	bool      forcesResetDue = false; // ForceResetter's reset of scene->forces, left to the next write-back
	void      readAll();
	void      writeAll();
	bool      lastStepOfRun() const;
	bool      outcomesMayBeRead(size_t loop) const;
	bool      runForeign(Engine& e); // false: it was not activated
	// YADE's InsertionSortCollider changes the boxes and the container only: the bodies are written for it, and after it
	// the boxes read and the contacts' entries moved with their interactions, without reading the objects back
	bool runCollider(Collider& collider);

public:
	void action() override;
	// from Cell::flipCell (in the scene's prologue, or from Python): the colliders inside are invalidated, and the
	// arrays written back so that the next step reads the interactions' new periodic images
	void invalidatePersistentData() override;
	// the contact loop among the scene's engines, at the top level or inside a LeanStep (null: none)
	static const DiskContactLoop* findContactLoop(const Scene& scene);
	// Whether the scene's engines, those inside its LeanSteps and `own` are still the ones `seen` holds, in order (an
	// engine added, removed or replaced: false, and `seen` is refreshed). A caller that keeps what it found among them
	// finds it again only then.
	// (Weak: holding them would hold the LeanStep that holds the caller. An engine freed, whose address a new one may
	// take, has expired.)
	static bool sameEngines(const Scene& scene, const std::vector<shared_ptr<Engine>>* own, std::vector<boost::weak_ptr<Engine>>& seen);
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(LeanStep, Collider,
		"Runs ``engines`` in turn, as the scene would, keeping the disks' and contacts' hot state in compact arrays of its own "
		"between steps (docs/lean_state.md): :yref:`DiskContactLoop` and :yref:`DiskNewtonIntegrator` work on the arrays, "
		"ForceResetter and :yref:`PlaneShearController` need no body or contact, and before any other engine that is activated "
		"(PyRunner, recorders, the collider when it runs) the arrays are written back to YADE's objects and read again after it. "
		"The objects are also written back at the end of the last step of every run (``O.run(n)``, ``O.step()``; every step "
		"of a run without a bound), and read anew at the start of the next, so that changes made from Python between runs, "
		"``O.save`` and ``O.load`` see exact objects. Not promised: changing a State from another Python thread while "
		"``O.run()`` runs in the background. The trajectory is the same, bit for bit, as with the same engines at the top level. It is a Collider only so that a flip of the cell (Cell.flipCell) reaches the collider inside it; it finds no contacts itself.",
		((std::vector<shared_ptr<Engine>>, engines, , , "The engines of the step, in order (as :yref:`Omega.engines` would hold them)."))
		((long, syncs, 0, Attr::readonly, "How many times the arrays were written back (diagnostics)."))
		((bool, forecastWriteBacks, true, Attr::noSave, "Store each contact's outcome only at the steps after which a write-back or the layer stress's sample may come (foreseen from the engines after the contact loop; one nobody foresaw recomputes them). False: at every step, as before (for comparisons; the trajectory is the same either way). Not saved."))
		((long, outcomeStores, 0, (Attr::readonly | Attr::noSave), "How many contact steps stored each contact's outcome (overlap, normal force, contact point, shear increment) for YADE's objects: only those after which a write-back or the layer stress's sample may come (diagnostics; not saved)."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(LeanStep);

} // namespace yade
