# Issue 18's last goal, the cost per disk-step at a large n against a small one, measured in one process: the
# benchmark cell of bench/prepare_cell.py at N_SMALL and N_LARGE disks as two YADE scenes (O.addScene), each warmed
# WARM steps, then SEGMENTS pairs of runs of the same number of disk-steps (N_LARGE * STEPS), one per scene, the first
# of each pair alternating, each timed with the process's CPU time. Two processes in turn see the host's other tenants
# differently (the large cell lives in the shared L3, the small one in a core's L2: from one run to the next the ratio
# went 1.24-1.6); here both sizes share the same minutes. bench/size_ratio_lammps.py does the same for LAMMPS.
# Usage: bin/yade -j 1 -n -x bench/size_ratio.py [N_SMALL=1000] [N_LARGE=16000] [SEGMENTS=8] [STEPS=1000] [WARM=3000]
# Prints a line per run and one RESULT line: large / small per pair (median, range), 1.0 = a cost linear in n.
import statistics
import sys
import time

from yade import O

from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell

args = [int(a) for a in sys.argv[1:]]
n_small, n_large, segments, steps, warm = args + [1000, 16000, 8, 1000, 3000][len(args):]
for name, value, ok, allowed in (('N_SMALL', n_small, n_small >= 2, '>= 2'), ('N_LARGE', n_large, n_large >= n_small, f'>= N_SMALL = {n_small}'),
                                 ('SEGMENTS', segments, segments >= 1, '>= 1'), ('STEPS', steps, steps >= 1, '>= 1'),
                                 ('WARM', warm, warm >= 0, '>= 0')):
    if not ok:
        raise SystemExit(f'size_ratio: {name} = {value}: allowed {allowed}')

scenes = {}
for n in (n_small, n_large):
    scenes[n] = 0 if not scenes else O.addScene()
    O.switchToScene(scenes[n])
    cell = load_cell(n)
    order_disks(cell, 'saved')
    shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'])
    O.run(warm, True)
ns = {n_small: [], n_large: []}
for s in range(segments):
    for n in ((n_small, n_large) if s % 2 == 0 else (n_large, n_small)):
        O.switchToScene(scenes[n])
        run = steps * n_large // n  # the same disk-steps for both
        t0 = time.process_time()
        O.run(run, True)
        ns[n].append(1e9 * (time.process_time() - t0) / (n * run))
        print(f'n={n} steps={run} ns_per_disk_step={ns[n][-1]:.2f}', flush=True)
ratios = [a / b for a, b in zip(ns[n_large], ns[n_small])]
print(f'RESULT engine=yade-lean n_small={n_small} n_large={n_large} segments={segments} large_over_small={statistics.median(ratios):.3f} '
      f'range={min(ratios):.3f}-{max(ratios):.3f} ns_small={statistics.median(ns[n_small]):.2f} ns_large={statistics.median(ns[n_large]):.2f}',
      flush=True)
