// The pairs of bodies whose axis-aligned boxes overlap in a periodic cell, found by binning the boxes on a grid
// (issue 18). YADE's InsertionSortCollider finds them by sweep and prune: each run it walks its three sorted bound
// lists through the bodies' heap objects and looks every bound inversion up in a body's std::map, which at n = 16 000
// costs ~3x per disk what it costs at 1000. Here a run is a few passes over plain arrays, and the heap is touched only
// for the pairs that begin or end (docs/verlet_list.md).
// The overlap test and the periodic image are YADE's (InsertionSortCollider::spatialOverlapPeri), the same arithmetic,
// so that the set of pairs and each pair's image are the ones YADE's collider keeps after a run.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace box_pairs {

// a box in the cell's unsheared frame (Cell::unshearPt), not wrapped into the cell
template <class T> struct Box {
	T min[3], max[3];
};

// Whether box 2 overlaps box 1 through some periodic image, and which (the shift of body 2, in cells, that brings
// it onto body 1: Interaction::cellDist). invSize: 1 / the cell's size along each axis; tol: the tolerance relative to
// the cell size (InsertionSortCollider.overlapTolerance). A box wider than half the cell has no single image: throws.
template <class T> bool overlap_periodic(const Box<T>& b1, const Box<T>& b2, const T invSize[3], T tol, int periods[3])
{
	for (int axis = 0; axis < 3; axis++) {
		// positions relative to body 1's max, in cells, body 1's box then being [shiftedMin, 1] at the end of a period
		const T lmin       = (b2.min[axis] - b1.max[axis]) * invSize[axis];
		const T lmax       = (b2.max[axis] - b1.max[axis]) * invSize[axis];
		const T shiftedMin = (b1.min[axis] - b1.max[axis]) * invSize[axis] + 1.;
		if ((lmax - lmin) > 0.5 || shiftedMin < 0)
			throw std::runtime_error("box_pairs: a body's box spans over half of the cell along axis " + std::to_string(axis)
			                         + " (make the cell larger or the bodies smaller)");
		const int period1 = int(std::floor(lmax));
		if ((lmin - period1) <= tol) { // overlap around 0, on the + side
			periods[axis] = -period1;
			continue;
		}
		if ((lmax - period1 + tol) >= shiftedMin) { // overlap around 1, on the - side
			periods[axis] = -period1 - 1;
			continue;
		}
		return false;
	}
	return true;
}

struct NewPair {
	int id1, id2; // id1 < id2
	int periods[3];
};

// an interaction the container holds: its bodies' ids (-1: no such body), and whether it must stay when its boxes no
// longer overlap (a real contact)
struct Existing {
	int  id1, id2;
	bool keep;
};

struct Plan {
	std::vector<NewPair> add;   // the overlapping pairs the container lacks, in a fixed order (by id1, then the grid)
	std::vector<size_t>  erase; // the indices of the existing pairs to erase: not overlapping and not kept, decreasing
	size_t               overlapping = 0;
};

// The pairs of the boxes of active bodies that overlap (may(i, j) also true), against the existing ones. The grid bins
// the boxes' centres, wrapped into the cell, in the xy plane only (a 2D scene's boxes all overlap along z, which is
// tested as the others); a bin is at least as wide as the widest box, so that only neighbouring bins can overlap.
// size: the cell's size. The outcome depends only on the boxes by id, not on the order of anything else.
template <class T, class May>
Plan plan_pairs(const std::vector<Box<T>>& boxes, const std::vector<char>& active, const T size[3], T tol, May&& may, const std::vector<Existing>& existing)
{
	const size_t n          = boxes.size();
	const T      invSize[3] = { T(1) / size[0], T(1) / size[1], T(1) / size[2] };
	T            widest[2]  = { 0, 0 };
	for (size_t i = 0; i < n; i++)
		if (active[i])
			for (int a = 0; a < 2; a++)
				widest[a] = std::max(widest[a], boxes[i].max[a] - boxes[i].min[a]);
	int bins[2];
	for (int a = 0; a < 2; a++) { // the bin wider than the widest box by a margin for the tolerance and the wrap's round-off
		const T   width = widest[a] + (8 * tol + T(1e-9)) * size[a];
		const T   count = std::floor(size[a] / width);
		const int cap   = int(std::min<size_t>(4096, std::max<size_t>(1, n)));
		bins[a]         = count >= cap ? cap : std::max(1, int(count));
	}
	// no more bins than a few per body (tiny bodies in a large cell): wider bins only cost more candidates
	const double most = 4.0 * double(n) + 16;
	if (double(bins[0]) * double(bins[1]) > most) {
		const double f = std::sqrt(most / (double(bins[0]) * double(bins[1])));
		for (int a = 0; a < 2; a++)
			bins[a] = std::max(1, int(std::floor(bins[a] * f)));
	}
	const auto binOf = [&](size_t i, int a) {
		const T c = T(0.5) * (boxes[i].min[a] + boxes[i].max[a]);
		const T w = c - size[a] * std::floor(c * invSize[a]);
		return std::min(bins[a] - 1, std::max(0, int(w * invSize[a] * bins[a])));
	};
	// the bodies by bin (in id order within a bin)
	const size_t        nBins = size_t(bins[0]) * size_t(bins[1]);
	std::vector<size_t> start(nBins + 1, 0), bin(n, 0);
	for (size_t i = 0; i < n; i++)
		if (active[i]) {
			bin[i] = size_t(binOf(i, 1)) * bins[0] + size_t(binOf(i, 0));
			start[bin[i] + 1]++;
		}
	for (size_t b = 0; b < nBins; b++)
		start[b + 1] += start[b];
	std::vector<int>    inBin(start[nBins]);
	std::vector<size_t> fill(start.begin(), start.end() - 1);
	for (size_t i = 0; i < n; i++)
		if (active[i]) inBin[fill[bin[i]]++] = int(i);
	// the existing pairs by their smaller id, to be matched
	std::vector<size_t> rowStart(n + 1, 0);
	const auto          valid = [n](const Existing& e) { return e.id1 >= 0 && e.id2 >= 0 && size_t(e.id1) < n && size_t(e.id2) < n && e.id1 != e.id2; };
	for (const Existing& e : existing)
		if (valid(e)) rowStart[std::min(e.id1, e.id2) + 1]++;
	for (size_t i = 0; i < n; i++)
		rowStart[i + 1] += rowStart[i];
	std::vector<size_t> row(rowStart[n]);
	std::vector<size_t> rowFill(rowStart.begin(), rowStart.end() - 1);
	for (size_t k = 0; k < existing.size(); k++)
		if (valid(existing[k])) row[rowFill[std::min(existing[k].id1, existing[k].id2)]++] = k;
	std::vector<char> matched(existing.size(), 0);

	Plan plan;
	// the neighbouring bins along an axis: the bin and the two next to it, or every bin where there are fewer than 3
	const auto neighbours = [&](int k, int a, int out[3]) {
		if (bins[a] < 3) {
			for (int b = 0; b < bins[a]; b++)
				out[b] = b;
			return bins[a];
		}
		out[0] = (k + bins[a] - 1) % bins[a];
		out[1] = k;
		out[2] = (k + 1) % bins[a];
		return 3;
	};
	for (size_t i = 0; i < n; i++) {
		if (!active[i]) continue;
		int       nx[3], ny[3];
		const int cx = neighbours(int(bin[i] % bins[0]), 0, nx), cy = neighbours(int(bin[i] / bins[0]), 1, ny);
		for (int y = 0; y < cy; y++)
			for (int x = 0; x < cx; x++) {
				const size_t b = size_t(ny[y]) * bins[0] + size_t(nx[x]);
				for (size_t s = start[b]; s < start[b + 1]; s++) {
					const int j = inBin[s];
					if (size_t(j) <= i || !may(i, size_t(j))) continue;
					NewPair p { int(i), j, { 0, 0, 0 } };
					if (!overlap_periodic(boxes[i], boxes[j], invSize, tol, p.periods)) continue;
					plan.overlapping++;
					bool known = false;
					for (size_t r = rowStart[i]; r < rowStart[i + 1] && !known; r++)
						if (std::max(existing[row[r]].id1, existing[row[r]].id2) == j) {
							matched[row[r]] = 1;
							known           = true;
						}
					if (!known) plan.add.push_back(p);
				}
			}
	}
	for (size_t k = existing.size(); k-- > 0;)
		if (!matched[k] && !existing[k].keep) plan.erase.push_back(k);
	return plan;
}

} // namespace box_pairs
