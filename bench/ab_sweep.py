# The collider's sweep (verletDist, in units of the smallest radius) at two values, in one process: the benchmark cell
# of bench/prepare_cell.py as two YADE scenes, one per sweep, each warmed WARM steps, then SEGMENTS pairs of STEPS-step
# runs, the first of each pair alternating, timed with the process's CPU time and YADE's timing of the engines.
# Usage: bin/yade -j 1 -n -x bench/ab_sweep.py N SEGMENTS STEPS WARM A,B
# Prints per sweep the medians of ns per disk-step (whole step and per engine) and the entries per disk, and one
# RESULT line: A / B per pair (> 1: B is faster).
import statistics
import sys
import time

from yade import O

from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell
from contact_engines import scene_engines

if len(sys.argv) != 6:
    raise SystemExit('usage: bench/ab_sweep.py N SEGMENTS STEPS WARM A,B')
n, segments, steps, warm = (int(a) for a in sys.argv[1:5])
sweeps = [float(v) for v in sys.argv[5].split(',')]
for name, value, ok, allowed in (('N', n, n >= 2, '>= 2'), ('SEGMENTS', segments, segments >= 1, '>= 1'),
                                 ('STEPS', steps, steps >= 1, '>= 1'), ('WARM', warm, warm >= 0, '>= 0'),
                                 ('A,B', sys.argv[5], len(sweeps) == 2 and min(sweeps) > 0 and sweeps[0] != sweeps[1], 'two different sweeps > 0')):
    if not ok:
        raise SystemExit(f'ab_sweep: {name} = {value}: allowed {allowed}')
scenes = {}
for v in sweeps:
    scenes[v] = 0 if not scenes else O.addScene()
    O.switchToScene(scenes[v])
    cell = load_cell(n); order_disks(cell, 'saved')
    shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], verlet=v)
    O.timingEnabled = True
    O.run(warm, True)
ns = {v: [] for v in sweeps}; parts = {v: {} for v in sweeps}
for s in range(segments):
    for v in (sweeps if s % 2 == 0 else sweeps[::-1]):
        O.switchToScene(scenes[v])
        before = {type(e).__name__: e.execTime for e in scene_engines()}
        t0 = time.process_time(); O.run(steps, True)
        ns[v].append(1e9 * (time.process_time() - t0) / (n * steps))
        for e in scene_engines():
            parts[v].setdefault(type(e).__name__, []).append((e.execTime - before[type(e).__name__]) / (n * steps))
for v in sweeps:
    O.switchToScene(scenes[v])
    print(f'sweep={v} ns={statistics.median(ns[v]):.2f} entries={len(O.interactions)/n:.2f} ' + ' '.join(f'{k}={statistics.median(x):.2f}' for k, x in parts[v].items()))
r = [a / b for a, b in zip(ns[sweeps[0]], ns[sweeps[1]])]
print(f'RESULT n={n} first_over_second median={statistics.median(r):.3f} range={min(r):.3f}-{max(r):.3f}', flush=True)
