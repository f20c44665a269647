# A large benchmark cell from a smaller one: the steady cell of n disks (bench/prepare_cell.py) repeated 2 x 2
# along its periodic vectors (a periodic packing tiles exactly), then sheared STRAIN strain units with our scene
# so that the copies lose step with one another. Saves the cell of 4 n disks: preparing 64 000 disks from a
# lattice takes hours on a loaded host, this some minutes.
# Usage: bin/yade -j 1 -n -x bench/tile_cell.py N [STRAIN]
import sys

from yade import O

from bench.dense_lattice import SHEAR_RATE, load_cell
from bench.yade_cell import save_steady_cell, shear_cell

n = int(sys.argv[1])
strain = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
small = load_cell(n)
L, H, xy = small['L'], small['H'], small['xy']
disks = []
for j in (0, 1):  # the copy one period up moves with the mean flow's velocity jump across the cell (Lees-Edwards)
    for i in (0, 1):
        disks += [[x + i * L + j * xy, y + j * H, r, vx + j * SHEAR_RATE * H, vy, wz] for x, y, r, vx, vy, wz in small['disks']]
ctrl = shear_cell(2 * L, 2 * H, 2 * xy, disks)
O.run(int(strain / SHEAR_RATE / O.dt), True)
save_steady_cell(4 * n, ctrl, small['strain'] + strain, tiled_from=n)
