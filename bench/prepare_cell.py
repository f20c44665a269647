# A steady sheared cell for the throughput benchmarks (bench/dense_lattice.py): n disks from a lattice,
# sheared at I = 0.05 under P = 1 with our scene for STRAIN strain units, saved for both engines.
# Usage: bin/yade -j 1 -n -x bench/prepare_cell.py N [STRAIN]
import sys

from yade import O

from bench.dense_lattice import SHEAR_RATE, lattice
from bench.yade_cell import save_steady_cell, shear_cell

n = int(sys.argv[1])
strain = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
side, grains = lattice(n)
ctrl = shear_cell(side, side, 0.0, [(x, y, r, SHEAR_RATE * y, 0.0, 0.0) for x, y, r in grains])
O.run(int(strain / SHEAR_RATE / O.dt), True)
save_steady_cell(n, ctrl, strain)
