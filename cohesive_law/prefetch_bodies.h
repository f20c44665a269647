// Software prefetch of the objects a loop over bodies reads (Body, then its State, Shape and Bound): they are
// separate heap objects, and at a few thousand disks they are no longer in the cache when the loop gets there
// (measured: two thirds of the integrator's time went to the first reads of each Body and State).
#pragma once

#include <core/Body.hpp>
#include <core/Bound.hpp>
#include <core/State.hpp>

namespace yade {

// Call at body `id` of a loop in increasing id over BodyContainer::body: fetches Body id + 16, and the parts of
// Body id + 8 (its Body was fetched eight bodies ago, so reading its pointers does not wait). A body takes some
// 20 ns in these loops, a read from memory some 100 ns.
inline void prefetchBodies(const std::vector<shared_ptr<Body>>& bodies, size_t id)
{
	constexpr size_t ahead = 16;
	if (id + ahead < bodies.size()) {
		if (const Body* b = bodies[id + ahead].get()) {
			__builtin_prefetch(&b->state);
			__builtin_prefetch(&b->clumpId);
		}
	}
	if (id + ahead / 2 < bodies.size()) {
		if (const Body* b = bodies[id + ahead / 2].get()) {
			const State* s = b->state.get();
			__builtin_prefetch(&s->pos);
			__builtin_prefetch(&s->angVel);
			__builtin_prefetch(&s->blockedDOFs);
			__builtin_prefetch(b->shape.get());
			if (const Bound* bound = b->bound.get()) {
				__builtin_prefetch(&bound->refPos);
				__builtin_prefetch(&bound->sweepLength);
			}
		}
	}
}

} // namespace yade
