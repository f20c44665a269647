# Quasi-static separation of a cohesive pair: two kinematic disks (no damping between fixed bodies),
# pulled apart slowly from a compressed contact. Prints RESULT with the force-overlap curve.
import json
import sys

from yade import O
from yade.wrapper import CohesiveTensileMat
from yade.minieigenHP import Vector3

from contact_engines import cohesive_engines
from disks import disk

p = json.loads(sys.argv[1])
kn, Nc = p['kn'], p['pullOff']
mat = O.materials.append(CohesiveTensileMat(kn=kn, pullOff=Nc))
r = 0.5
h0 = 6 * Nc / kn
b1 = O.bodies.append(disk((0, 0), r, mat, fixed=True))
b2 = O.bodies.append(disk((2 * r - h0, 0), r, mat, fixed=True))
steps = p.get('steps', 6000)
O.dt = 1e-4
speed = 1.2 * h0 / (steps * O.dt)  # ends past separation
O.bodies[b2].state.vel = Vector3(speed, 0, 0)
O.engines = cohesive_engines()
h, N, F, n_inter = [], [], [], []
for _ in range(steps):
    O.step()
    reals = [i for i in O.interactions if i.isReal]
    n_inter.append(len(reals))
    F.append(O.forces.f(b2)[0])  # force on body 2 along the normal (+x)
    if reals:
        h.append(reals[0].geom.penetrationDepth)
        N.append(reals[0].phys.totalNormalForce)
print('RESULT ' + json.dumps({'h': h, 'N': N, 'force_on_2': F, 'n_real': n_inter}))
