# The same contact twice in a sheared periodic (Lees-Edwards) cell: once in the bulk and once across
# the top/bottom boundary. With the mean shear flow plus the same perturbation, forces must agree.
import json
import sys

from yade import O
from yade.wrapper import CohesiveTensileMat
from yade.minieigenHP import Matrix3, Vector3

from contact_engines import cohesive_engines
from disks import disk

p = json.loads(sys.argv[1])
L, H, rate = 10.0, 10.0, p['shear_rate']
O.periodic = True
O.cell.hSize = Matrix3(L, 0, 0, 0, H, 0, 0, 0, 3.0)  # z: over twice the largest disk
O.cell.velGrad = Matrix3(0, rate, 0, 0, 0, 0, 0, 0, 0)  # v_x = rate * y
mat = O.materials.append(CohesiveTensileMat(kn=1e4, pullOff=p['pullOff'], restitution=0.3))
r1, r2 = 0.45, 0.55
branch = Vector3(0.6, 0.75, 0).normalized() * (r1 + r2 - 0.01)  # from disk 1 to disk 2
w1, w2 = Vector3(0.02, -0.05, 0), Vector3(-0.03, 0.04, 0)       # same perturbation in both pairs
bulk1 = Vector3(2.0, 4.0, 0)
edge1 = Vector3(7.0, H - 0.2, 0)                                  # partner wraps to the bottom
edge2 = edge1 + branch - Vector3(0, H, 0)
ids = []
for c1, c2 in ((bulk1, bulk1 + branch), (edge1, edge2)):
    a, b = O.bodies.append(disk(c1, r1, mat)), O.bodies.append(disk(c2, r2, mat))
    # Total velocity = mean shear flow at the image position seen by the partner + perturbation.
    O.bodies[a].state.vel = Vector3(rate * c1[1], 0, 0) + w1
    O.bodies[b].state.vel = Vector3(rate * (c1 + branch)[1], 0, 0) + w2
    ids.append((a, b))
engines = cohesive_engines(lean=p["homoDeform"] <= 1)  # the lean integrator knows homoDeform 1 only (our scenes)
O.engines = engines
engines[-1].prevVelGrad = O.cell.velGrad  # the velocities above already hold the mean flow
O.cell.homoDeform = p['homoDeform']
O.dt = 1e-4
out = []
for step in range(p['steps']):
    O.step()
    row = []
    for a, b in ids:
        inter = O.interactions[a, b]
        row.append({'f1': list(O.forces.f(a)), 't1': list(O.forces.t(a)), 'N': inter.phys.totalNormalForce,
                    'T': list(inter.phys.shearForce), 'h': inter.geom.penetrationDepth,
                    'cellDist': list(inter.cellDist)})
    out.append(row)
print('RESULT ' + json.dumps(out))
