# A steady sheared cell for the throughput benchmarks (bench/dense_lattice.py): n disks from a lattice,
# sheared at I = 0.05 under P = 1 with our scene for STRAIN strain units, saved for both engines.
# Usage: bin/yade -j 1 -n -x bench/prepare_cell.py N [STRAIN]
import sys

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController

from bench.dense_lattice import GP, KN, KT_OVER_KN, MU, RESTITUTION, SHEAR_RATE, lattice, save_cell, time_step
from contact_engines import cohesive_engines
from disks import disk

n = int(sys.argv[1])
strain = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
side, grains = lattice(n)
O.periodic = True
O.cell.hSize = Matrix3(side, 0, 0, 0, side, 0, 0, 0, 3.0)
O.cell.homoDeform = 1
O.cell.flipFlippable = True
mat = O.materials.append(CohesiveTensileMat(kn=KN, ktOverKn=KT_OVER_KN, restitution=RESTITUTION, frictionCoeff=MU))
O.bodies.append([disk((x, y), r, mat) for x, y, r in grains])
ctrl = PlaneShearController(pressure=1.0, gp=GP, shearRate=SHEAR_RATE)
O.engines = cohesive_engines(extra=[ctrl])
O.dt = time_step()
shear = Matrix3(0, SHEAR_RATE, 0, 0, 0, 0, 0, 0, 0)
O.cell.velGrad = shear
O.engines[-1].prevVelGrad = shear
for b in O.bodies:
    b.state.vel = Vector3(SHEAR_RATE * b.state.pos[1], 0, 0)
O.run(int(strain / SHEAR_RATE / O.dt), True)
O.cell.flipCell()  # the tilt back into [-L/2, L/2], as LAMMPS keeps it
h = O.cell.hSize
disks = []
for b in O.bodies:
    x = O.cell.wrap(b.state.pos)
    v = b.state.vel + O.cell.velGrad * (x - b.state.pos)  # the image's velocity (Lees-Edwards)
    disks.append([x[0], x[1], b.shape.radius, v[0], v[1], b.state.angVel[2]])
save_cell(n, {'L': h[0, 0], 'H': h[1, 1], 'xy': h[0, 1], 'strain': strain, 'syy': ctrl.stress[1, 1], 'disks': disks})
print(f'RESULT cell n={n} L={h[0, 0]:.3f} H={h[1, 1]:.3f} xy={h[0, 1]:.3f} syy={ctrl.stress[1, 1]:.3f}')
