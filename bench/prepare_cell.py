# A steady sheared cell for the throughput benchmarks (bench/dense_lattice.py): n disks from a lattice,
# sheared at I = 0.05 under P = 1 with our scene for STRAIN strain units, saved for both engines.
# Usage: bin/yade -j 1 -n -x bench/prepare_cell.py N [STRAIN]
import sys

from yade import O

from bench.dense_lattice import SHEAR_RATE, lattice, save_cell
from bench.yade_cell import shear_cell

n = int(sys.argv[1])
strain = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
side, grains = lattice(n)
ctrl = shear_cell(side, side, 0.0, [(x, y, r, SHEAR_RATE * y, 0.0, 0.0) for x, y, r in grains])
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
