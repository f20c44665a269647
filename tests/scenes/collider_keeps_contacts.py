# Whether the boxes the collider made still hold every contact: at every step, between the collider and the contact
# loop, every pair of disks that overlap (through any periodic image of the sheared cell) must have an interaction.
# A dense cohesive cell sheared fast (I ~ 0.5) under pressure control, so that the cell's height changes, its tilt
# grows through a flip, and the disks move fast relative to the mean flow: what DiskNewtonIntegrator's rule for when
# the collider runs (a box holds while a body's displacement relative to the cell's affine motion stays within its
# sweep, less the strain since the boxes were made) must survive. case='gravity': a cell that does not deform, a fixed
# bottom row and a strong gravity down a slope, where the rule is the same with no affine motion. Prints RESULT with the pairs checked, the missed
# ones, the collider's runs, its sorts of the interactions (sort_period) and the flips.
import json
import math
import random
import sys

import numpy as np
from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, InsertionSortCollider, PlaneShearController, PyRunner

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
n, steps, shear_rate, own_arrays = p.get('n', 144), p.get('steps', 6000), p.get('shear_rate', 0.5), p.get('own_arrays', True)
KN = 1e4
G = p.get('gravity', 2.0)  # case='gravity'
found = {'pairs': 0, 'missed': 0, 'steps': 0, 'tilts': []}


def check():
    """Every overlapping pair, through the image nearest in the cell's reduced coordinates and its neighbours."""
    h = np.array([[O.cell.hSize[0, 0], O.cell.hSize[0, 1]], [O.cell.hSize[1, 0], O.cell.hSize[1, 1]]])
    pos = np.array([[b.state.pos[0], b.state.pos[1]] for b in O.bodies])
    r = np.array([b.shape.radius for b in O.bodies])
    f = pos @ np.linalg.inv(h).T
    df = f[None, :, :] - f[:, None, :]
    df -= np.round(df)
    near = np.zeros((n, n), bool)
    for sx in (-1, 0, 1):
        for sy in (-1, 0, 1):
            d = (df + np.array([sx, sy])) @ h.T
            near |= np.hypot(d[..., 0], d[..., 1]) < r[:, None] + r[None, :]
    for i, j in zip(*np.nonzero(np.triu(near, 1))):
        found['pairs'] += 1
        if not O.interactions.has(int(i), int(j)):
            found['missed'] += 1
    found['steps'] += 1
    found['tilts'].append(O.cell.hSize[0, 1])


rng = random.Random(5)
spacing = 0.98
side = square_periodic_cell(n, spacing)
mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=10.0))
O.bodies.append(staggered_lattice(n, mat, rng, spacing))
if p.get('case') == 'gravity':  # a cell that does not deform, its bottom row fixed, the rest falling down a 30 deg slope
    O.cell.hSize = Matrix3(side * spacing, 0, 0, 0, 3 * side * spacing, 0, 0, 0, O.cell.hSize[2, 2])
    low = min(b.state.pos[1] for b in O.bodies)
    for b in O.bodies:
        if b.state.pos[1] < low + 0.5 * spacing:
            b.state.blockedDOFs = 'xyzXYZ'
        else:
            b.state.vel = Vector3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0)
    engines = cohesive_engines(gravity=(G * math.sin(math.radians(30)), -G * math.cos(math.radians(30)), 0),
                               sort_period=p.get('sort_period', 1000))
else:
    O.cell.flipFlippable = True
    for b in O.bodies:
        b.state.vel = Vector3(shear_rate * b.state.pos[1] + rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0)
    engines = cohesive_engines(extra=[PlaneShearController(pressure=1.0, gp=100.0, shearRate=shear_rate)],
                               sort_period=p.get('sort_period', 1000))
at = next(k for k, e in enumerate(engines) if isinstance(e, InsertionSortCollider)) + 1
if 'sort_period' in p:  # sorted although the container is small
    engines[at - 1].minInteractions = 0
set_engines(engines[:at] + [PyRunner(iterPeriod=1, command='check()')] + engines[at:], own_arrays=own_arrays)
O.dt = collision_time(KN, 0.1, 0.32) / 50
if p.get('case') != 'gravity':
    O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
    scene_engines()[-1].prevVelGrad = O.cell.velGrad
O.timingEnabled = True
O.run(steps, True)
collider = next(e for e in scene_engines() if isinstance(e, InsertionSortCollider))
tilts = found.pop('tilts')
flips = sum(1 for a, b in zip(tilts, tilts[1:]) if abs(b - a) > 0.25 * O.cell.hSize[0, 0])
print('RESULT ' + json.dumps({**found, 'collider_runs': collider.execCount, 'flips': flips, 'sorts': collider.sorts,
                              'vmax': max(b.state.vel.norm() for b in O.bodies), 'verlet': collider.verletDist,
                              'sweeps': [min(b.bound.sweepLength for b in O.bodies), max(b.bound.sweepLength for b in O.bodies)],
                              'height_range': [min(O.cell.hSize[1, 1], side * spacing), max(O.cell.hSize[1, 1], side * spacing)]}))
