# Throughput of the plane shear cell (our law + PlaneShearController + YADE's collider and integrator):
# disk-steps per second on a dense cohesionless 2D cell sheared at I = 0.05 under imposed pressure.
# Usage: bin/yade -j THREADS -n -x bench/shear_throughput.py N [STEPS]   (prints one line)
import math
import random
import sys
import time

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController

from contact_engines import cohesive_engines, collision_time
from disks import disk

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
rng = random.Random(1)
side = int(math.ceil(math.sqrt(n)))
spacing = 0.93  # a lattice at slight overlap: dense from the first step
O.periodic = True
O.cell.hSize = Matrix3(side * spacing, 0, 0, 0, side * spacing, 0, 0, 0, 3.0)
O.cell.homoDeform = 1
O.cell.flipFlippable = True
mat = O.materials.append(CohesiveTensileMat(kn=1e4, restitution=0.1, frictionCoeff=0.4))
O.bodies.append([disk(((k % side + 0.5) * spacing, (k // side + 0.5) * spacing), 0.5 * rng.uniform(0.8, 1.2), mat)
                 for k in range(n)])
ctrl = PlaneShearController(pressure=1.0, gp=100.0, shearRate=0.05)
O.engines = cohesive_engines(extra=[ctrl])
O.dt = collision_time(1e4, 0.1, 0.32) / 50
shear = Matrix3(0, 0.05, 0, 0, 0, 0, 0, 0, 0)
O.cell.velGrad = shear
O.engines[-1].prevVelGrad = shear
for b in O.bodies:
    b.state.vel = Vector3(0.05 * b.state.pos[1], 0, 0)
O.run(1000, True)  # let the lattice relax into a disordered dense flow
t0 = time.perf_counter()
O.run(steps, True)
wall = time.perf_counter() - t0
contacts = sum(1 for i in O.interactions if i.isReal)
print(f'RESULT n={n} threads={O.numThreads} disk_steps_per_s={n * steps / wall:.0f} contacts_per_disk={contacts / n:.2f}')
