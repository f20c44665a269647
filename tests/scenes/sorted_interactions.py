# The interactions' order with and without SpatiallyOrderedCollider's sort: a dense cohesive cell sheared under
# pressure control, its disks numbered at random (so that only the container's order can keep neighbours together),
# run twice from the same state, with sortPeriod = 0 (never) and sortPeriod = sort_period. Prints RESULT with, for
# each run, the mean distance between the first disks of consecutive interactions (minimum image, the cell's
# unsheared frame), the sorts, the real contacts and the largest differences of the disks' states between the runs.
import json
import random
import sys

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController, SpatiallyOrderedCollider

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from contact_order import mean_gap
from disks import square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
n, steps, sort_period, shear_rate = p.get('n', 400), p.get('steps', 1500), p.get('sort_period', 100), 0.2
KN = 1e4


def run(period):
    O.reset()
    rng = random.Random(7)
    square_periodic_cell(n)
    O.cell.flipFlippable = True
    mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=5.0))
    disks = staggered_lattice(n, mat, rng)
    random.Random(11).shuffle(disks)  # ids at random in space
    O.bodies.append(disks)
    for b in O.bodies:
        b.state.vel = Vector3(shear_rate * b.state.pos[1] + rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0)
    engines = cohesive_engines(extra=[PlaneShearController(pressure=1.0, gp=100.0, shearRate=shear_rate)], sort_period=period)
    next(e for e in engines if isinstance(e, SpatiallyOrderedCollider)).minInteractions = 0  # sorted although small
    set_engines(engines)
    O.dt = collision_time(KN, 0.1, 0.32) / 50
    O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
    scene_engines()[-1].prevVelGrad = O.cell.velGrad
    O.run(steps, True)
    collider = next(e for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider))
    return {'gap': mean_gap(), 'sorts': collider.sorts, 'contacts': sum(1 for i in O.interactions if i.isReal),
            'interactions': len(O.interactions),
            'states': [(b.state.pos, b.state.vel, b.state.angVel) for b in O.bodies]}


unsorted, ordered = run(0), run(sort_period)
diff = lambda k: max((a[k] - b[k]).norm() for a, b in zip(unsorted['states'], ordered['states']))
print('RESULT ' + json.dumps({'gap': [unsorted['gap'], ordered['gap']], 'sorts': [unsorted['sorts'], ordered['sorts']],
                              'contacts': [unsorted['contacts'], ordered['contacts']],
                              'interactions': [unsorted['interactions'], ordered['interactions']],
                              'side': O.cell.hSize[0, 0], 'dpos': diff(0), 'dvel': diff(1), 'dspin': diff(2),
                              'vmax': max(s[1].norm() for s in unsorted['states'])}))
