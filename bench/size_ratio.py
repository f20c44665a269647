# Issue 18's last goal, the cost per disk-step at a large n against a small one, measured in one process: the
# benchmark cell of bench/prepare_cell.py at N_SMALL and N_LARGE disks as two YADE scenes (O.addScene), each warmed
# WARM steps, then SEGMENTS pairs of runs of the same number of disk-steps (N_LARGE * STEPS), one per scene, the first
# of each pair alternating, each timed with the process's CPU time. Two processes in turn see the host's other tenants
# differently (the large cell lives in the shared L3, the small one in a core's L2: from one run to the next the ratio
# went 1.24-1.6); here both sizes share the same minutes. bench/size_ratio_lammps.py does the same for LAMMPS.
# COLLIDERS: 'grid' (PeriodicGridCollider, the scenes'), 'sweep' (YADE's sweep and prune), or 'grid,sweep': both, four
# scenes, the colliders' pairs interleaved segment by segment.
# Usage: bin/yade -j 1 -n -x bench/size_ratio.py [N_SMALL=1000] [N_LARGE=16000] [SEGMENTS=8] [STEPS=1000] [WARM=3000] [COLLIDERS=grid]
# Prints a line per run and one RESULT line per collider: large / small per pair (median, range), 1.0 = a cost linear in n.
import sys

from yade import O

from bench.dense_lattice import load_cell, order_disks
from bench.size_ratio_common import alternate, parse, result_line
from bench.yade_cell import shear_cell

colliders = sys.argv[6].split(',') if len(sys.argv) > 6 else ['grid']
if not colliders or any(c not in ('grid', 'sweep') for c in colliders) or len(set(colliders)) != len(colliders):
    raise SystemExit(f"size_ratio: COLLIDERS = {sys.argv[6]!r}: allowed 'grid', 'sweep' or 'grid,sweep'")
n_small, n_large, segments, steps, warm = parse(sys.argv[1:6], 'size_ratio')
scenes = {}
for collider in colliders:
    for n in (n_small, n_large):
        scenes[collider, n] = 0 if not scenes else O.addScene()
        O.switchToScene(scenes[collider, n])
        cell = load_cell(n)
        order_disks(cell, 'saved')
        shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], grid=collider == 'grid')
        O.run(warm, True)

ns = {collider: {n_small: [], n_large: []} for collider in colliders}
for s in range(segments):  # one pair per collider and segment, the first size alternating with the segment
    for collider in colliders:
        def run(n, count):
            O.switchToScene(scenes[collider, n])
            O.run(count, True)
        for n, values in alternate(run, n_small, n_large, 1, steps, first=s).items():
            ns[collider][n] += values
for collider in colliders:
    print(result_line(f'yade-lean-{collider}', ns[collider], n_small, n_large, segments), flush=True)
