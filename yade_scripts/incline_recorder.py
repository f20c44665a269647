"""What the incline records: a time series of the flow, and layer sums for the depth profiles."""
import math

import numpy as np
from yade import O

COLUMNS = ['time', 'iter', 'theta', 'mean_velocity', 'kinetic_per_grain', 'max_overlap', 'top']
SUM_KEYS = ['disk_area', 'mass', 'mass_above_in_layer', 'momentum_x', 'sxx', 'syy', 'sxy']


class InclineRecorder:
    def __init__(self, base_top, length, layers, layer=1.0):
        self.base_top, self.length, self.layers, self.layer = base_top, length, layers, layer
        self.rows = []
        self.reset_sums()

    def reset_sums(self):
        """Start a new averaging window for the profiles."""
        self.sums = {k: np.zeros(self.layers) for k in SUM_KEYS}
        self.snapshots = 0
        self.snapshot_stress = []  # per snapshot: (syy, sxy) per layer, unnormalised, for error bars

    def layer_of(self, y):
        j = int(math.floor((y - self.base_top) / self.layer))
        return j if 0 <= j < self.layers else None

    def branch_shares(self, ya, yb):
        """(layer, fraction of the branch from height ya to yb inside it) for the layers it crosses."""
        lo, hi = sorted(((ya - self.base_top) / self.layer, (yb - self.base_top) / self.layer))
        if hi - lo < 1e-12:
            j = int(math.floor(lo))
            return [(j, 1.0)] if 0 <= j < self.layers else []
        out = []
        for j in range(max(0, int(math.floor(lo))), min(self.layers, int(math.floor(hi)) + 1)):
            inside = min(hi, j + 1) - max(lo, j)
            if inside > 0:
                out.append((j, inside / (hi - lo)))
        return out

    def record(self, theta):
        flowing = [b for b in O.bodies if b.dynamic]
        m = sum(b.state.mass for b in flowing)
        u = sum(b.state.mass * b.state.vel[0] for b in flowing) / m
        kin = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in flowing) / len(flowing)
        overlap = max((i.geom.penetrationDepth for i in O.interactions if i.isReal), default=0.0)
        top = max(b.state.pos[1] for b in flowing) - self.base_top
        self.rows.append([O.time, O.iter, theta, u, kin, overlap, top])
        if not all(math.isfinite(x) for x in (u, kin, overlap)) or overlap > 0.1:
            raise RuntimeError(f'unstable incline run at t = {O.time:.1f}: overlap {overlap:.3g} d or non-finite '
                               'velocities; raise kappa or lower dt_fraction')

    def accumulate(self):
        """Add one snapshot to the layer sums (called in the steady window)."""
        s, n = self.sums, self.layers
        before_syy, before_sxy = s['syy'].copy(), s['sxy'].copy()
        mass, mom = np.zeros(n), np.zeros(n)
        kin = []
        for b in O.bodies:
            if not b.dynamic:
                continue
            j = self.layer_of(b.state.pos[1])
            if j is None:
                continue
            s['disk_area'][j] += math.pi * b.shape.radius ** 2
            # for the layer average of the weight above a plane: the share of the layer lying below this centre
            s['mass_above_in_layer'][j] += b.state.mass * ((b.state.pos[1] - self.base_top) / self.layer - j)
            mass[j] += b.state.mass
            mom[j] += b.state.mass * b.state.vel[0]
            kin.append((j, b.state.mass, b.state.vel[0], b.state.vel[1]))
        v_layer = np.divide(mom, mass, out=np.zeros(n), where=mass > 0)
        for j, mb, vx, vy in kin:  # kinetic stress, relative to the layer's mean velocity
            dvx = vx - v_layer[j]
            s['sxx'][j] += mb * dvx * dvx
            s['syy'][j] += mb * vy * vy
            s['sxy'][j] += mb * dvx * vy
        # contact stress: each contact's f (x) l shared among the layers its branch crosses, in proportion
        # to the length of branch inside each (Irving-Kirkwood with a uniform weight along the branch)
        hs = O.cell.hSize
        for i in O.interactions:
            if not i.isReal:
                continue
            p1 = O.bodies[i.id1].state.pos
            l = O.bodies[i.id2].state.pos + hs * i.cellDist - p1
            f = i.phys.normalForce + i.phys.shearForce  # on body 2
            for j, w in self.branch_shares(p1[1], p1[1] + l[1]):
                s['sxx'][j] += w * f[0] * l[0]
                s['syy'][j] += w * f[1] * l[1]
                s['sxy'][j] += w * f[0] * l[1]
        s['mass'] += mass
        s['momentum_x'] += mom
        self.snapshot_stress.append((s['syy'] - before_syy, s['sxy'] - before_sxy))
        self.snapshots += 1
