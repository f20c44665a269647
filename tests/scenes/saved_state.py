# States saved by one revision must load in the next (a campaign resumes from its checkpoints, a warm start from
# another run's state). 'save': a small cohesive shear cell on the lean path (LeanStep with the contact loop, the
# integrator, the sorting collider and the controller inside) run 200 steps and saved to `path`; this is how
# tests/data/lean_shear_state_<rev>.yade.gz was made, from the tree at <rev>. 'load': the state loaded and run
# 200 steps more. Prints RESULT with the step, the real contacts, the height and the contact loop's reorderPeriod.
import json
import random
import sys

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, DiskContactLoop, PlaneShearController

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
if p['case'] == 'save':
    rng = random.Random(5)
    n, spacing, kn = 64, 0.98, 1e4
    square_periodic_cell(n, spacing)
    mat = O.materials.append(CohesiveTensileMat(kn=kn, restitution=0.1, frictionCoeff=0.4, pullOff=5.0))
    O.bodies.append(staggered_lattice(n, mat, rng, spacing))
    for b in O.bodies:
        b.state.vel = Vector3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0)
    set_engines(cohesive_engines(extra=[PlaneShearController(pressure=1.0, gp=100.0, shearRate=0.05)]), own_arrays=True)
    O.dt = collision_time(kn, 0.1, 0.32) / 50
    O.cell.velGrad = Matrix3(0, 0.05, 0, 0, 0, 0, 0, 0, 0)
    O.run(200, True)
    O.save(p['path'])
else:
    O.load(p['path'])
    O.run(200, True)
loop = next(e for e in scene_engines() if isinstance(e, DiskContactLoop))
print('RESULT ' + json.dumps({'iter': O.iter, 'contacts': sum(1 for i in O.interactions if i.isReal), 'height': O.cell.hSize[1, 1],
                              'engines': [type(e).__name__ for e in O.engines], 'reorder_period': getattr(loop, 'reorderPeriod', None)}))
