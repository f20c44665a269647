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
	cohesive_tensile::require_range(sortPeriod >= 0, "SpatiallyOrderedCollider", "sortPeriod", double(sortPeriod), ">= 0 (0: never sort)");
	cohesive_tensile::require_range(minInteractions >= 0, "SpatiallyOrderedCollider", "minInteractions", double(minInteractions), ">= 0");
	cohesive_tensile::require_range(stripHeight >= 0 && std::isfinite(stripHeight), "SpatiallyOrderedCollider", "stripHeight", double(stripHeight),
	                                "finite and >= 0 (0: from the boxes)");
}

void SpatiallyOrderedCollider::action()
{
	checkParameters(); // before the collider changes anything
	InsertionSortCollider::action();
	if (sortPeriod == 0 || long(scene->interactions->size()) <= minInteractions) return;
	if (lastSortIter >= 0 && scene->iter - lastSortIter < sortPeriod) return;
	sortInteractions();
}

void SpatiallyOrderedCollider::sortInteractions()
{
	checkParameters();
	InteractionContainer&                container = *scene->interactions;
	const std::vector<shared_ptr<Body>>& bodies    = scene->bodies->body;
	lastSortIter                                   = scene->iter; // tried now, sorted or not
	Real strip = stripHeight;
	if (strip == 0) {
		for (const auto& b : bodies)
			if (b && b->bound) strip = math::max(strip, b->bound->max[1] - b->bound->min[1]);
		if (strip == 0) return; // no boxes: nothing to order by
	}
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
		const Body*        b1 = Body::byId(std::min(I.getId1(), I.getId2()), scene).get();
		Vector3r           p  = b1 ? b1->state->pos : Vector3r::Zero();
		if (periodic) p = scene->cell->wrapPt(scene->cell->unshearPt(p));
		keys[i] = Key { long(std::floor(p[1] / strip)), p[0], i };
	}
	std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.row != b.row ? a.row < b.row : a.x != b.x ? a.x < b.x : a.index < b.index; });
	std::vector<shared_ptr<Interaction>> sorted(n);
	for (size_t k = 0; k < n; k++)
		sorted[k] = std::move(container[keys[k].index]);
	for (size_t k = 0; k < n; k++) {
		sorted[k]->linIx = int(k); // where the container finds it to erase it
		container[k]     = std::move(sorted[k]);
	}
}

} // namespace yade
