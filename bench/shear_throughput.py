# Throughput of the plane shear cell (our law + PlaneShearController + YADE's collider and integrator):
# disk-steps per second on a dense cohesionless 2D cell sheared at I = 0.05 under imposed pressure.
# The same cell as bench/lammps_shear.py (bench/dense_lattice.py). Usage:
#   bin/yade -j THREADS -n -x bench/shear_throughput.py N [STEPS] [WARMUP]   (prints one RESULT line)
import sys
import time

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController

from contact_engines import cohesive_engines
from bench.dense_lattice import GP, KN, KT_OVER_KN, MU, RESTITUTION, SHEAR_RATE, lattice, time_step
from disks import disk

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
warmup = int(sys.argv[3]) if len(sys.argv) > 3 else 20000  # steps to relax the lattice into a steady dense flow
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
O.run(warmup, True)
t0 = time.perf_counter()
O.run(steps, True)
wall = time.perf_counter() - t0
contacts = sum(1 for i in O.interactions if i.isReal)
print(f'RESULT engine=yade n={n} threads={O.numThreads} disk_steps_per_s={n * steps / wall:.0f} '
      f'contacts_per_disk={contacts / n:.2f} height={O.cell.hSize[1, 1]:.2f}')
