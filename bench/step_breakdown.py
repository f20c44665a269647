# Where a step's time goes at steady state, per engine, in ns per disk-step: the benchmark cell of
# bench/prepare_cell.py on the lean path, WARM steps run first (the start's transients: the collider's first sweeps,
# the tangential springs), then STEPS timed with YADE's timing of the engines inside the LeanStep. The same number of
# steps at every n, so that each n is timed over the same stretch of its flow (bench/shear_throughput.py times the
# same number of disk-steps: 1250 steps at n = 16 000).
# Usage: bin/yade -j 1 -n -x bench/step_breakdown.py N [STEPS] [WARM] [VERLET]   (VERLET: the collider's sweep in units of
# the smallest radius, default 0.1 as the scenes'; prints one RESULT line;
#        bench/step_breakdown_vs_n.py runs it for several n in turn)
import os
import sys
import time

from yade import O

from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell, warm_up
from contact_engines import scene_engines

n = int(sys.argv[1])
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
warm = int(sys.argv[3]) if len(sys.argv) > 3 else 4000
verlet = float(sys.argv[4]) if len(sys.argv) > 4 else 0.1
for name, value, ok, allowed in (('STEPS', steps, steps >= 1, '>= 1'), ('WARM', warm, warm >= 0, '>= 0'),
                                 ('VERLET', verlet, verlet > 0, '> 0')):
    if not ok:
        raise SystemExit(f'{name} = {value}: allowed {allowed}')
cell = load_cell(n)
order_disks(cell, os.environ.get('BENCH_DISK_ORDER', 'saved'))  # as bench/shear_throughput.py
shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], lean=True, own_arrays=True, verlet=verlet)
O.timingEnabled = True
warm_up(warm)
before = {type(e).__name__: (e.execTime, e.execCount) for e in scene_engines()}
t0 = time.process_time()
O.run(steps, True)
cpu = time.process_time() - t0
parts = []
for e in scene_engines():
    t, c = before[type(e).__name__]
    parts.append(f'{type(e).__name__}={(e.execTime - t) / (n * steps):.2f} {type(e).__name__}_runs={e.execCount - c}')
print(f'RESULT n={n} steps={steps} warm={warm} verlet={verlet} ns_per_disk_step={1e9 * cpu / (n * steps):.2f} '
      f'entries_per_disk={len(O.interactions) / n:.3f} contacts_per_disk={sum(1 for i in O.interactions if i.isReal) / n:.3f} '
      + ' '.join(parts), flush=True)
