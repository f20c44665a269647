# One disk under a constant force and torque with out-of-plane components: it must stay in the plane
# and spin up at torque / (m r^2 / 2), with m = rho pi r^2.
import json
import sys

from yade import O
from yade.wrapper import CohesiveTensileMat
from yade.minieigenHP import Vector3

from contact_engines import cohesive_engines
from disks import disk

p = json.loads(sys.argv[1])
r = p['r']
mat = O.materials.append(CohesiveTensileMat(density=p['density']))
b = O.bodies.append(disk((0, 0), r, mat))
O.engines = cohesive_engines()
O.forces.setPermF(b, Vector3(0.3, -0.2, 5.0))
O.forces.setPermT(b, Vector3(2.0, -1.0, 0.7))
O.dt = 1e-3
O.run(1000, True)
s = O.bodies[b].state
print('RESULT ' + json.dumps({
    'mass': s.mass, 'inertia': list(s.inertia), 'pos': list(s.pos), 'vel': list(s.vel),
    'angVel': list(s.angVel), 'time': O.time}))
