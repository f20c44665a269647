# Throughput of our contact law against YADE's stock linear law (Ip2_FrictMat_FrictMat_FrictPhys +
# Law2_ScGeom_FrictPhys_CundallStrack) on the same dense, sheared, periodic packing of 2D disks.
# Runs are interleaved (A B A B ...) so that machine noise hits both alike; prints disk-steps/s and
# the ratio of median times. Usage: bin/yade -n -x bench/law_vs_stock.py [n_disks] [steps] [repeats]
import math
import random
import statistics
import sys
import time

from yade import O
from yade.minieigenHP import Matrix3
from yade.wrapper import (Bo1_Sphere_Aabb, CohesiveTensileMat, ForceResetter, FrictMat, Ig2_Sphere_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator)

from contact_engines import cohesive_engines
from disks import disk

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
KN = 1e4


def build(law):
    """n polydisperse disks on a lattice at contact spacing in a periodic cell, sheared at rate 0.05."""
    O.reset()
    rng = random.Random(1)
    side = int(math.ceil(math.sqrt(n)))
    O.periodic = True
    O.cell.hSize = Matrix3(side * 0.95, 0, 0, 0, side * 0.95, 0, 0, 0, 3.0)
    if law == 'ours':
        mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4))
        O.engines = cohesive_engines()
    else:
        # kn = young * r for equal r (harmonic mean of young*D): young = 2 KN / d gives kn = KN at d = 1
        mat = O.materials.append(FrictMat(young=2 * KN, poisson=0.5, frictionAngle=math.atan(0.4), density=4 / math.pi))
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=-0.1),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                                     [Law2_ScGeom_FrictPhys_CundallStrack()]),
                     NewtonIntegrator(damping=0)]
    for k in range(n):
        x, y = (k % side + 0.5) * 0.95, (k // side + 0.5) * 0.95
        O.bodies.append(disk((x, y), 0.5 * rng.uniform(0.8, 1.2), O.materials[mat]))
    O.cell.velGrad = Matrix3(0, 0.05, 0, 0, 0, 0, 0, 0, 0)
    O.dt = 0.02 * math.pi * math.sqrt(0.5 * 0.64 / KN)
    O.run(200, True)  # settle the collider and the contact list before timing


def timed(law):
    build(law)
    t0 = time.perf_counter()
    O.run(steps, True)
    return time.perf_counter() - t0, sum(1 for i in O.interactions if i.isReal)


times = {'ours': [], 'stock': []}
contacts = {}
for _ in range(repeats):
    for law in times:
        t, c = timed(law)
        times[law].append(t)
        contacts[law] = c
for law, ts in times.items():
    med = statistics.median(ts)
    print(f'{law:5s}: {n * steps / med:12.0f} disk-steps/s  (median of {repeats}, {contacts[law]} contacts at end)')
ratio = statistics.median(times['ours']) / statistics.median(times['stock'])
print(f'time ours / stock = {ratio:.3f}  (goal <= 1.1)')
