# PeriodicGridCollider against YADE's sweep and prune on the same state: a dense cohesive cell sheared fast (I ~ 0.5)
# under pressure control for STEPS steps (its tilt through a flip with flip=True, the disks far out of the cell's first
# period), then one run of a fresh collider on that state, the cell held still, three ways: YADE's
# SpatiallyOrderedCollider (sweep and prune, its initial full sort), PeriodicGridCollider on YADE's objects, and the
# same inside a LeanStep on its arrays. Prints RESULT with each way's interactions (ids, image, real) in container order,
# every body's box, and the grid's runs during the shear (none with target_interv > 0: YADE's adaptive sweep, which
# the grid leaves to the sweep and prune).
import json
import random
import sys

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import (CohesiveTensileMat, DiskNewtonIntegrator, LeanStep, PeriodicGridCollider, PlaneShearController,
                          SpatiallyOrderedCollider, Bo1_Sphere_Aabb)

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
n, steps, shear_rate = p.get('n', 400), p.get('steps', 1500), p.get('shear_rate', 0.5)
KN = 1e4
rng = random.Random(3)
spacing = 0.98
side = square_periodic_cell(n, spacing)
mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=10.0))
O.bodies.append(staggered_lattice(n, mat, rng, spacing))
O.cell.flipFlippable = p.get('flip', True)
for b in O.bodies:
    b.state.vel = Vector3(shear_rate * b.state.pos[1] + rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0)
set_engines(cohesive_engines(extra=[PlaneShearController(pressure=1.0, gp=100.0, shearRate=shear_rate)]))
next(e for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider)).targetInterv = p.get('target_interv', -1)
O.dt = collision_time(KN, 0.1, 0.32) / 50
O.cell.velGrad = Matrix3(0, shear_rate, 0, 0, 0, 0, 0, 0, 0)
scene_engines()[-1].prevVelGrad = O.cell.velGrad
O.run(steps, True)
shear_collider = next(e for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider))
verlet = shear_collider.verletDist
O.saveTmp('sheared')


def one_run(way):
    """The saved state, the cell held still, one step of a fresh collider only."""
    O.loadTmp('sheared')
    O.cell.flipFlippable = False
    O.cell.velGrad = Matrix3.Zero
    kind = SpatiallyOrderedCollider if way == 'sweep' else PeriodicGridCollider
    collider = kind([Bo1_Sphere_Aabb()], verletDist=verlet, targetInterv=-1, sortPeriod=0, newton=DiskNewtonIntegrator())
    O.engines = [LeanStep(engines=[collider])] if way == 'lean' else [collider]
    O.step()
    return {'interactions': [[i.id1, i.id2, list(i.cellDist), i.isReal] for i in O.interactions.all(False)],
            'boxes': [[list(b.bound.min), list(b.bound.max), list(b.bound.refPos), b.bound.sweepLength, b.bound.lastUpdateIter]
                      for b in O.bodies],
            'grid_runs': getattr(collider, 'gridRuns', 0), 'potential': sum(1 for i in O.interactions.all(False) if not i.isReal)}


ways = {way: one_run(way) for way in ('sweep', 'grid', 'lean')}
print('RESULT ' + json.dumps({'ways': ways, 'shear_grid_runs': shear_collider.gridRuns, 'shear_runs': shear_collider.execCount,
                              'tilt': O.cell.hSize[0, 1] / O.cell.hSize[0, 0], 'added': shear_collider.pairsAdded,
                              'erased': shear_collider.pairsErased,
                              'x_range': [min(b.state.pos[0] for b in O.bodies), max(b.state.pos[0] for b in O.bodies)],
                              'width': O.cell.hSize[0, 0]}))
