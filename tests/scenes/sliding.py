# A contact at fixed overlap h slid tangentially: the tangential force must saturate at mu kn h.
import json
import sys

from yade import O
from yade.wrapper import CohesiveTensileMat
from yade.minieigenHP import Vector3

from contact_engines import cohesive_engines
from disks import disk

p = json.loads(sys.argv[1])
kn, Nc, mu, h = p['kn'], p['pullOff'], p['mu'], p['h']
mat = O.materials.append(CohesiveTensileMat(kn=kn, pullOff=Nc, frictionCoeff=mu, ktOverKn=0.5))
r = 0.5
slide = 3 * mu * h / 0.5  # three times the elastic displacement at the Coulomb limit
# Body 2 moves along y from -slide/2 to +slide/2: the slide ends at exactly overlap h.
b1 = O.bodies.append(disk((0, 0), r, mat, fixed=True))
b2 = O.bodies.append(disk((((2 * r - h) ** 2 - (slide / 2) ** 2) ** 0.5, -slide / 2), r, mat, fixed=True))
O.dt = 1e-4
steps = 3000
O.bodies[b2].state.vel = Vector3(0, slide / (steps * O.dt), 0)
O.engines = cohesive_engines()
O.run(steps, True)
i = [i for i in O.interactions if i.isReal][0]
print('RESULT ' + json.dumps({
    'T': i.phys.shearForce.norm(), 'N': i.phys.totalNormalForce, 'elastic': i.phys.elasticNormalForce,
    'h': i.geom.penetrationDepth, 'kt': i.phys.kt, 'ks': i.phys.ks,
    'torque_z': O.forces.t(b1)[2], 'force_y_on_1': O.forces.f(b1)[1]}))
