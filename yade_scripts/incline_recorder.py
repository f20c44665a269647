"""What the incline records: a time series of the flow, and layer sums for the depth profiles.

The stress of each layer comes from the C++ LayerStressIntegrator (integrated every step, so its time
averages are exact); solid fraction, mass and momentum are sampled at each snapshot."""
import math

import numpy as np
from yade import O
from yade.wrapper import LayerStressIntegrator

from run_failure import UnstableRun

COLUMNS = ['time', 'iter', 'theta', 'mean_velocity', 'kinetic_per_grain', 'max_overlap', 'top']
SUM_KEYS = ['disk_area', 'mass', 'mass_above_in_layer', 'momentum_x']
STRESS_KEYS = ['sxx', 'syy', 'sxy']


def layer_stress_engine(base_top, layers, layer=1.0, every=1):
    return LayerStressIntegrator(origin=base_top, thickness=layer, layers=layers, every=every, label='layerStress')


class InclineRecorder:
    def __init__(self, integrator, length):
        self.integrator, self.length = integrator, length
        self.base_top, self.layers, self.layer = integrator.origin, integrator.layers, integrator.thickness
        self.rows = []
        self.reset_sums()

    def integrals(self):
        """(time integrated, {component: integral per layer}) now."""
        e = self.integrator
        if len(e.syyIntegral) != self.layers:  # before the first step
            return e.timeIntegral, {k: np.zeros(self.layers) for k in STRESS_KEYS}
        return e.timeIntegral, {k: np.array(getattr(e, k + 'Integral')) for k in STRESS_KEYS}

    def momentum_above(self):
        """x and y momentum of the grains above a plane, averaged over the planes in each layer (the same
        weighting as the weight above): for the momentum balance of the layers over a window."""
        n = self.layers
        per_layer, share = np.zeros((2, n)), np.zeros((2, n))
        for b, j, below in self.layered_grains():
            p = np.array([b.state.mass * b.state.vel[0], b.state.mass * b.state.vel[1]])
            per_layer[:, j] += p
            share[:, j] += p * below
        return np.cumsum(per_layer[:, ::-1], axis=1)[:, ::-1] - per_layer + share

    def progress(self):
        """What a continued run needs of the recorder (the rows and the averaging window's sums and marks)."""
        return {k: getattr(self, k) for k in ('rows', 'sums', 'snapshots', 'stress_marks', 'momentum_marks')}

    def restore(self, progress):
        for k, v in progress.items():
            setattr(self, k, v)

    def reset_sums(self):
        """Start a new averaging window for the profiles."""
        self.sums = {k: np.zeros(self.layers) for k in SUM_KEYS}
        self.snapshots = 0
        self.stress_marks = [self.integrals()]  # the integrals at the window's start and at each snapshot
        self.momentum_marks = [(O.time, self.momentum_above())]  # at the window's start and its last snapshot

    def stress(self):
        """Time-averaged stress per layer over the window so far (compression positive)."""
        (t0, s0), (t1, s1) = self.stress_marks[0], self.stress_marks[-1]
        area = (t1 - t0) * self.length * self.layer
        return {k: (s1[k] - s0[k]) / area for k in STRESS_KEYS} if t1 > t0 else None

    def momentum_rate_above(self):
        """d/dt of the momentum above each layer's planes over the window, per unit length (x, y)."""
        (t0, p0), (t1, p1) = self.momentum_marks[0], self.momentum_marks[-1]
        return (p1 - p0) / ((t1 - t0) * self.length) if t1 > t0 else np.zeros_like(p0)

    def interval_stress(self):
        """[(syy, sxy) per layer] averaged over each interval between snapshots, for error bars."""
        out = []
        for (t0, s0), (t1, s1) in zip(self.stress_marks[:-1], self.stress_marks[1:]):
            if t1 > t0:
                area = (t1 - t0) * self.length * self.layer
                out.append(((s1['syy'] - s0['syy']) / area, (s1['sxy'] - s0['sxy']) / area))
        return out

    def layered_grains(self):
        """(body, layer, share of the layer's planes below its centre) for each flowing grain in the layers."""
        for b in O.bodies:
            if b.dynamic:
                j = self.layer_of(b.state.pos[1])
                if j is not None:
                    yield b, j, (b.state.pos[1] - self.base_top) / self.layer - j

    def layer_of(self, y):
        j = int(math.floor((y - self.base_top) / self.layer))
        return j if 0 <= j < self.layers else None

    def record(self, theta):
        flowing = [b for b in O.bodies if b.dynamic]
        m = sum(b.state.mass for b in flowing)
        u = sum(b.state.mass * b.state.vel[0] for b in flowing) / m
        kin = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in flowing) / len(flowing)
        overlap = max((i.geom.penetrationDepth for i in O.interactions if i.isReal), default=0.0)
        top = max(b.state.pos[1] for b in flowing) - self.base_top
        self.rows.append([O.time, O.iter, theta, u, kin, overlap, top])
        if not all(math.isfinite(x) for x in (u, kin, overlap)):
            raise UnstableRun(f't = {O.time:.1f}', 'velocities or overlaps are not finite', 'lower dt_fraction')
        if overlap > 0.1:
            raise UnstableRun(f't = {O.time:.1f}', f'overlap {overlap:.3g} d exceeds 0.1 d', 'raise kappa or lower dt_fraction')

    def accumulate(self):
        """Add one snapshot to the layer sums (called in the averaging window)."""
        s = self.sums
        for b, j, below in self.layered_grains():
            s['disk_area'][j] += math.pi * b.shape.radius ** 2
            s['mass_above_in_layer'][j] += b.state.mass * below  # for the layer average of the weight above a plane
            s['mass'][j] += b.state.mass
            s['momentum_x'][j] += b.state.mass * b.state.vel[0]
        self.stress_marks.append(self.integrals())
        self.momentum_marks[1:] = [(O.time, self.momentum_above())]
        self.snapshots += 1
