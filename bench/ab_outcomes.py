# LeanStep.forecastWriteBacks (each contact's outcome stored only where a write-back may follow) against False (stored
# at every step), alternating in one process: the benchmark cell of bench/prepare_cell.py, WARM steps, then SEGMENTS
# pairs of STEPS-step runs, the first of each pair alternating, each timed with the process's CPU time.
# Usage: bin/yade -j 1 -n -x bench/ab_outcomes.py N [SEGMENTS=10] [STEPS=1000] [WARM=3000]
# Prints one RESULT line: (stored every step) / (forecast) per pair, > 1: the forecast is faster.
import statistics
import sys
import time

from yade import O

from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell, warm_up

args = [int(a) for a in sys.argv[1:]]
if not args:
    raise SystemExit('usage: bench/ab_outcomes.py N [SEGMENTS] [STEPS] [WARM]')
n, segments, steps, warm = args + [10, 1000, 3000][len(args) - 1:]
for name, value, least in (('N', n, 2), ('SEGMENTS', segments, 1), ('STEPS', steps, 1), ('WARM', warm, 0)):
    if value < least:
        raise SystemExit(f'ab_outcomes: {name} = {value}: allowed >= {least}')
cell = load_cell(n)
order_disks(cell, 'saved')
shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'])
step = O.engines[0]
warm_up(warm)
ns = {True: [], False: []}
for s in range(segments):
    for forecast in ((True, False) if s % 2 == 0 else (False, True)):
        step.forecastWriteBacks = forecast
        t0 = time.process_time()
        O.run(steps, True)
        ns[forecast].append(1e9 * (time.process_time() - t0) / (n * steps))
ratios = [a / b for a, b in zip(ns[False], ns[True])]
print(f'RESULT n={n} segments={segments} steps={steps} every_over_forecast={statistics.median(ratios):.3f} '
      f'range={min(ratios):.3f}-{max(ratios):.3f} ns_forecast={statistics.median(ns[True]):.2f} ns_every={statistics.median(ns[False]):.2f} '
      f'stores={step.outcomeStores}', flush=True)
