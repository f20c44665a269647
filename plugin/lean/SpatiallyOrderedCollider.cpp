#include "SpatiallyOrderedCollider.hpp"
#include "require_range.h"

#include <core/Scene.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace yade {

YADE_PLUGIN((SpatiallyOrderedCollider));

void SpatiallyOrderedCollider::checkParameters() const
{
	checks::require_range(sortPeriod >= 0, "SpatiallyOrderedCollider", "sortPeriod", double(sortPeriod), ">= 0 (0: never sort)");
	checks::require_range(minInteractions >= 0, "SpatiallyOrderedCollider", "minInteractions", double(minInteractions), ">= 0");
	checks::require_range(stripHeight >= 0 && std::isfinite(stripHeight), "SpatiallyOrderedCollider", "stripHeight", double(stripHeight),
	                                "finite and >= 0 (0: from the boxes)");
}

void SpatiallyOrderedCollider::action()
{
	checkParameters(); // before the collider changes anything
	InsertionSortCollider::action();
	if (sortDue()) sortInteractions();
}

bool SpatiallyOrderedCollider::sortDue() const
{
	if (sortPeriod == 0 || long(scene->interactions->size()) <= minInteractions) return false;
	return lastSortIter < 0 || scene->iter - lastSortIter >= sortPeriod;
}

void SpatiallyOrderedCollider::sortInteractions()
{
	checkParameters();
	const std::vector<shared_ptr<Body>>& bodies = scene->bodies->body;
	std::vector<Vector3r>                positions(bodies.size(), Vector3r::Zero());
	Real                                 tallest = 0;
	for (size_t id = 0; id < bodies.size(); id++) {
		if (!bodies[id]) continue;
		positions[id] = bodies[id]->state->pos;
		if (bodies[id]->bound) tallest = math::max(tallest, bodies[id]->bound->max[1] - bodies[id]->bound->min[1]);
	}
	sortInteractionsBy(positions, tallest);
}

std::vector<size_t> SpatiallyOrderedCollider::sortInteractionsBy(const std::vector<Vector3r>& positionById, Real tallestBox)
{
	checkParameters();
	InteractionContainer& container = *scene->interactions;
	lastSortIter                    = scene->iter; // tried now, sorted or not
	const Real strip                = stripHeight != 0 ? stripHeight : tallestBox;
	if (strip == 0) return {}; // no boxes: nothing to order by
	sorts++;
	// the first body's position, wrapped into the cell and unsheared (a sheared cell's strips are its rows)
	const bool periodic = scene->isPeriodic;
	struct Key {
		long   row;
		Real   x;
		size_t index;
	};
	const size_t     n = container.size();
	std::vector<Key> keys(n);
	for (size_t i = 0; i < n; i++) {
		const Interaction& I  = *container[i];
		const size_t       id = size_t(std::min(I.getId1(), I.getId2()));
		Vector3r           p  = id < positionById.size() ? positionById[id] : Vector3r::Zero();
		if (periodic) p = scene->cell->wrapPt(scene->cell->unshearPt(p));
		keys[i] = Key { long(std::floor(p[1] / strip)), p[0], i };
	}
	std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.row != b.row ? a.row < b.row : a.x != b.x ? a.x < b.x : a.index < b.index; });
	std::vector<shared_ptr<Interaction>> sorted(n);
	std::vector<size_t>                  from(n);
	for (size_t k = 0; k < n; k++) {
		sorted[k] = std::move(container[keys[k].index]);
		from[k]   = keys[k].index;
	}
	for (size_t k = 0; k < n; k++) {
		sorted[k]->linIx = int(k); // where the container finds it to erase it
		container[k]     = std::move(sorted[k]);
	}
	return from;
}

} // namespace yade
