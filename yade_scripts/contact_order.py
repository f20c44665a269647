"""How near each other the interaction container keeps its neighbours (SpatiallyOrderedCollider's purpose)."""
import math

from yade import O


def mean_gap():
    """Mean distance between the first bodies of consecutive interactions of the container, in the cell's unsheared
    frame and through the nearest periodic image: about a disk diameter when the container is in spatial order, a
    fraction of the cell's side when not."""
    u = O.cell.unshearPt if O.periodic else (lambda p: p)
    sides = [O.cell.hSize[0, 0], O.cell.hSize[1, 1]] if O.periodic else [math.inf, math.inf]
    pts = [u(O.bodies[min(i.id1, i.id2)].state.pos) for i in O.interactions.all()]
    total = 0.0
    for a, b in zip(pts, pts[1:]):
        d = [a[k] - b[k] for k in (0, 1)]
        d = [x - s * round(x / s) if math.isfinite(s) else x for x, s in zip(d, sides)]
        total += math.hypot(*d)
    return total / max(1, len(pts) - 1)
