# The pairs found on a grid (PeriodicGridCollider) against YADE's sweep and prune (SpatiallyOrderedCollider), in one
# process: the benchmark cell of bench/prepare_cell.py as two YADE scenes, one per collider, each warmed WARM steps, then
# SEGMENTS pairs of STEPS-step runs, the first of each pair alternating, timed with the process's CPU time and YADE's
# timing of the engines (the collider under either name).
# Usage: bin/yade -j 1 -n -x bench/ab_collider.py N SEGMENTS STEPS WARM [A B]
# A, B: two ways (bench/engine_ways.py: 'sweep' or 'grid', with engines' attributes set or not), by default sweep and
# grid. Prints per way the medians of ns per disk-step (whole step and per engine), and one RESULT line: A / B per pair
# (> 1: B is faster).
import statistics
import sys
import time

from yade import O

from bench.engine_ways import parse_way, shear_scene
from bench.yade_cell import warm_up
from contact_engines import scene_engines

if len(sys.argv) not in (5, 7):
    raise SystemExit('usage: bench/ab_collider.py N SEGMENTS STEPS WARM [A B]')
n, segments, steps, warm = (int(a) for a in sys.argv[1:5])
for name, value, least in (('N', n, 2), ('SEGMENTS', segments, 1), ('STEPS', steps, 1), ('WARM', warm, 0)):
    if value < least:
        raise SystemExit(f'ab_collider: {name} = {value}: allowed >= {least}')
names = sys.argv[5:7] if len(sys.argv) == 7 else ['sweep', 'grid']


if names[0] == names[1]:
    raise SystemExit(f'ab_collider: A = B = {names[0]!r}: allowed two different ways')
ways = {name: parse_way(name, 'ab_collider') for name in names}
scenes = {}
for way in ways:  # both scenes built (and their attributes checked) before either runs
    scenes[way] = 0 if not scenes else O.addScene()
    O.switchToScene(scenes[way])
    shear_scene(n, ways[way], 'ab_collider')
for way in ways:
    O.switchToScene(scenes[way])
    O.timingEnabled = True
    warm_up(warm)


def engine_name(e):
    return 'collider' if e.label == 'collider' else type(e).__name__


ns = {way: [] for way in ways}
parts = {way: {} for way in ways}
for s in range(segments):
    for way in (list(ways) if s % 2 == 0 else list(ways)[::-1]):
        O.switchToScene(scenes[way])
        before = {engine_name(e): e.execTime for e in scene_engines()}
        t0 = time.process_time()
        O.run(steps, True)
        ns[way].append(1e9 * (time.process_time() - t0) / (n * steps))
        for e in scene_engines():
            parts[way].setdefault(engine_name(e), []).append((e.execTime - before[engine_name(e)]) / (n * steps))
for way in ways:
    O.switchToScene(scenes[way])
    print(f'collider={way} ns={statistics.median(ns[way]):.2f} entries={len(O.interactions) / n:.2f} '
          + ' '.join(f'{k}={statistics.median(x):.2f}' for k, x in parts[way].items()))
r = [a / b for a, b in zip(ns[names[0]], ns[names[1]])]
print(f'RESULT n={n} a={names[0]} b={names[1]} a_over_b median={statistics.median(r):.3f} range={min(r):.3f}-{max(r):.3f}', flush=True)
