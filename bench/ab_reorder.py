# The disks' arrays in the contacts' order against the ids' order, in one process (issue 18): the benchmark cell of
# bench/prepare_cell.py on the lean path, WARM steps, then SEGMENTS pairs of STEPS-step runs, one with
# DiskContactLoop.reorderPeriod = 1000 and one with 0 (the ids' order), the first of each pair alternating, each timed
# with the process's CPU time. Both variants share the host's load and the flow's age, which two processes in turn do
# not. WARM and STEPS are multiples of 1000, so that a run with the reordering starts with one.
# Usage: bin/yade -j 1 -n -x bench/ab_reorder.py N [SEGMENTS=6] [STEPS=2000] [WARM=3000]
# (BENCH_DISK_ORDER=strips|random numbers the disks anew first, as bench/shear_throughput.py; random stands for a run
# aged long enough that the ids no longer follow space). Prints a line per run and one RESULT line: the ratio
# (ids' order) / (contacts' order) per pair, > 1: the reordering is faster.
import os
import statistics
import sys
import time

from yade import O
from yade.wrapper import DiskContactLoop

from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell, warm_up
from contact_engines import scene_engines

n = int(sys.argv[1])
segments = int(sys.argv[2]) if len(sys.argv) > 2 else 6
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
warm = int(sys.argv[4]) if len(sys.argv) > 4 else 3000
for name, value, ok, allowed in (('SEGMENTS', segments, segments >= 1, '>= 1'),
                                 ('STEPS', steps, steps >= 1000 and steps % 1000 == 0, 'a multiple of 1000'),
                                 ('WARM', warm, warm >= 0 and warm % 1000 == 0, 'a multiple of 1000, >= 0')):
    if not ok:
        raise SystemExit(f'{name} = {value}: allowed {allowed}')
cell = load_cell(n)
order_disks(cell, os.environ.get('BENCH_DISK_ORDER', 'saved'))
shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], lean=True, own_arrays=True)
loop = next(e for e in scene_engines() if isinstance(e, DiskContactLoop))
warm_up(warm)
ns = {1000: [], 0: []}
for s in range(segments):
    for period in ((1000, 0) if s % 2 == 0 else (0, 1000)):
        loop.reorderPeriod = period
        t0 = time.process_time()
        O.run(steps, True)
        ns[period].append(1e9 * (time.process_time() - t0) / (n * steps))
        print(f'n={n} reorderPeriod={period} ns_per_disk_step={ns[period][-1]:.2f} slots_moved={loop.slotsMoved}', flush=True)
ratios = [a / b for a, b in zip(ns[0], ns[1000])]
print(f'RESULT n={n} segments={segments} steps={steps} ids_over_contacts={statistics.median(ratios):.3f} '
      f'range={min(ratios):.3f}-{max(ratios):.3f} ns_contacts={statistics.median(ns[1000]):.2f} ns_ids={statistics.median(ns[0]):.2f}',
      flush=True)
