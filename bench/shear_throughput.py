# Throughput of the plane shear cell (our law + PlaneShearController + YADE's collider, on the lean 2D
# path or YADE's stock engines): disk-steps per second of CPU in a steady cohesionless 2D cell sheared
# at I = 0.05 under P = 1, started from the cell of bench/prepare_cell.py (the same as bench/lammps_shear.py).
# Usage: bin/yade -j 1 -n -x bench/shear_throughput.py N [STEPS] [stock]
import sys
import time

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController

from bench.dense_lattice import GP, KN, KT_OVER_KN, MU, RESTITUTION, SHEAR_RATE, load_cell, time_step
from contact_engines import cohesive_engines
from disks import disk

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 5000
lean = not (len(sys.argv) > 3 and sys.argv[3] == 'stock')
cell = load_cell(n)
O.periodic = True
O.cell.hSize = Matrix3(cell['L'], cell['xy'], 0, 0, cell['H'], 0, 0, 0, 3.0)
O.cell.homoDeform = 1
O.cell.flipFlippable = True
mat = O.materials.append(CohesiveTensileMat(kn=KN, ktOverKn=KT_OVER_KN, restitution=RESTITUTION, frictionCoeff=MU))
O.bodies.append([disk((x, y), r, mat) for x, y, r, *_ in cell['disks']])
for b, (*_, vx, vy, wz) in zip(O.bodies, cell['disks']):
    b.state.vel = Vector3(vx, vy, 0)
    b.state.angVel = Vector3(0, 0, wz)
ctrl = PlaneShearController(pressure=1.0, gp=GP, shearRate=SHEAR_RATE)
O.engines = cohesive_engines(extra=[ctrl], lean=lean)
O.dt = time_step()
shear = Matrix3(0, SHEAR_RATE, 0, 0, 0, 0, 0, 0, 0)
O.cell.velGrad = shear
O.engines[-1].prevVelGrad = shear
O.run(1000, True)  # the contacts' tangential springs build up again
t0, w0 = time.process_time(), time.perf_counter()  # CPU time of this process: a loaded machine distorts it less than wall time
O.run(steps, True)
cpu, wall = time.process_time() - t0, time.perf_counter() - w0
contacts = sum(1 for i in O.interactions if i.isReal)
print(f'RESULT engine={"yade" if lean else "yade-stock"} n={n} threads={O.numThreads} disk_steps_per_s={n * steps / cpu:.0f} disk_steps_per_wall_s={n * steps / wall:.0f} '
      f'contacts_per_disk={contacts / n:.2f} height={O.cell.hSize[1, 1]:.2f} syy={ctrl.stress[1, 1]:.3f}')
