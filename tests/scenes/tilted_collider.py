# A dense sheared cell tilted far enough that shear rate x tilt >= 1 (where NewtonIntegrator's rule would run
# the collider every step), on the lean path. Every `check` steps, every overlapping pair of disks (brute force
# over all pairs and periodic images, in numpy) must be a real interaction, with the same overlap. Prints
# RESULT with the collider's runs, the checks and the worst mismatch.
import json
import math
import random
import sys

import numpy as np
from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
n, steps, check, rate = p.get('n', 400), p.get('steps', 3000), p.get('check', 20), p.get('rate', 0.3)
KN = 1e4
rng = random.Random(5)
spacing = 0.98
tilt = p.get('tilt', 0.4) * math.ceil(math.sqrt(n)) * spacing  # xy: rate * tilt >= 1 from the start, below the flip at L/2
square_periodic_cell(n, spacing, tilt)
O.cell.flipFlippable = True
mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=0.0))
O.bodies.append(staggered_lattice(n, mat, rng, spacing, tilt=tilt))
for b in O.bodies:
    b.state.vel = Vector3(rate * b.state.pos[1] + rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0)
ctrl = PlaneShearController(pressure=1.0, gp=100.0, shearRate=rate, label='ctrl')
set_engines(cohesive_engines(extra=[ctrl], lean=True), own_arrays=p.get('own_arrays', True))
O.dt = collision_time(KN, 0.1, 0.32) / 50
O.cell.velGrad = Matrix3(0, rate, 0, 0, 0, 0, 0, 0, 0)
scene_engines()[-1].prevVelGrad = O.cell.velGrad
radii = np.array([b.shape.radius for b in O.bodies])
collider = next(e for e in scene_engines() if 'Collider' in type(e).__name__)
if p.get('every_step'):  # the reference: no Verlet distance, the collider runs every step
    collider.verletDist = 0


def mismatch():
    """The overlapping pairs without a real interaction, and the largest overlap difference of the others."""
    h = np.array([[O.cell.hSize[i, j] for j in range(2)] for i in range(2)])
    pos = np.array([[b.state.pos[0], b.state.pos[1]] for b in O.bodies])
    d = pos[None, :, :] - pos[:, None, :]
    s = d @ np.linalg.inv(h).T
    d = (s - np.round(s)) @ h.T  # the nearest image (the tilt stays below half the cell)
    overlap = radii[:, None] + radii[None, :] - np.sqrt((d ** 2).sum(-1))
    i, j = np.nonzero(np.triu(overlap > 0, 1))
    real = {(min(x.id1, x.id2), max(x.id1, x.id2)): x.geom.penetrationDepth for x in O.interactions if x.isReal}
    # a pair may have come into contact in this step's motion, after the contacts were computed: not missing
    missing = [(a, b) for a, b in zip(i, j) if (a, b) not in real and overlap[a, b] > p.get('fresh', 0.0)]
    diff = max((abs(real[(a, b)] - overlap[a, b]) for a, b in zip(i, j) if (a, b) in real), default=0.0)
    return len(missing), float(diff), len(i)


O.timingEnabled = True
O.run(200, True)
worst_missing, worst_diff, checks, pairs, tilts = 0, 0.0, 0, 0, []
runs0 = collider.execCount
for _ in range(steps // check):
    O.run(check, True)
    m, dd, k = mismatch()
    worst_missing, worst_diff, checks, pairs = max(worst_missing, m), max(worst_diff, dd), checks + 1, pairs + k
    tilts.append(abs(rate * O.cell.hSize[0, 1]))
print('RESULT ' + json.dumps({'collider_runs': collider.execCount - runs0, 'steps': checks * check, 'checks': checks,
                              'missing': worst_missing, 'overlap_diff': worst_diff, 'mean_contacts': pairs / checks,
                              'min_rate_tilt': min(tilts), 'max_rate_tilt': max(tilts),
                              'positions': [[b.state.pos[0], b.state.pos[1]] for b in O.bodies]}))
