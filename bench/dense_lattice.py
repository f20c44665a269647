"""The benchmark packing shared by the YADE and LAMMPS throughput scripts (plain Python, no YADE).

n polydisperse disks (d uniform in [0.8, 1.2]) on a square lattice at slight overlap in a periodic
square cell, so that both engines start from the very same dense state.
"""
import math
import random

SPACING = 0.93  # a lattice at slight overlap: dense from the first step
KN = 1e4        # kn / P with P = 1
GP = 100.0      # gp / sqrt(m kn) = 1 for m = 1
SHEAR_RATE = 0.05  # I = 0.05 at P = 1, m = 1, d = 1
RESTITUTION, MU, KT_OVER_KN = 0.1, 0.4, 0.5
DENSITY = 4 / math.pi  # a disk of diameter 1 has mass 1


def lattice(n, seed=1):
    """(side length of the cell, [(x, y, radius), ...])"""
    rng = random.Random(seed)
    side = int(math.ceil(math.sqrt(n)))
    return side * SPACING, [((k % side + 0.5) * SPACING, (k // side + 0.5) * SPACING, 0.5 * rng.uniform(0.8, 1.2))
                            for k in range(n)]


def time_step():
    """t_c / 50 for the two smallest disks (m* = 0.32), as the scenes take it."""
    ln_e = math.log(RESTITUTION)
    ratio = -ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
    return math.pi * math.sqrt(0.32 / KN) / math.sqrt(1 - ratio ** 2) / 50
