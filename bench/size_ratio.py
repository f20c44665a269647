# Issue 18's last goal, the cost per disk-step at a large n against a small one, measured in one process: the
# benchmark cell of bench/prepare_cell.py at N_SMALL and N_LARGE disks as two YADE scenes (O.addScene), each warmed
# WARM steps, then SEGMENTS pairs of runs of the same number of disk-steps (N_LARGE * STEPS), one per scene, the first
# of each pair alternating, each timed with the process's CPU time. Two processes in turn see the host's other tenants
# differently (the large cell lives in the shared L3, the small one in a core's L2: from one run to the next the ratio
# went 1.24-1.6); here both sizes share the same minutes. bench/size_ratio_lammps.py does the same for LAMMPS.
# WAYS: one or more ways to run the cell (bench/engine_ways.py: 'grid', the scenes' collider, or 'sweep', YADE's sweep
# and prune, with engines' attributes set or not), separated by ';' (or ',' between bare names: 'grid,sweep'); two
# scenes per way, the ways' pairs interleaved segment by segment.
# Usage: bin/yade -j 1 -n -x bench/size_ratio.py [N_SMALL=1000] [N_LARGE=16000] [SEGMENTS=8] [STEPS=1000] [WARM=3000] [WAYS=grid]
# Prints a line per run and one RESULT line per way: large / small per pair (median, range), 1.0 = a cost linear in n.
import sys

from yade import O

from bench.engine_ways import parse_way, shear_scene
from bench.size_ratio_common import alternate, parse, result_line
from bench.yade_cell import warm_up

spec = sys.argv[6] if len(sys.argv) > 6 else 'grid'
names = spec.split(';') if ';' in spec or ':' in spec else spec.split(',')
if len(set(names)) != len(names):
    raise SystemExit(f'size_ratio: WAYS = {spec!r}: allowed different ways')
ways = {name: parse_way(name, 'size_ratio') for name in names}
n_small, n_large, segments, steps, warm = parse(sys.argv[1:6], 'size_ratio')
scenes = {}
for name in names:  # every scene built (and its attributes checked) before any runs
    for n in (n_small, n_large):
        scenes[name, n] = 0 if not scenes else O.addScene()
        O.switchToScene(scenes[name, n])
        shear_scene(n, ways[name], 'size_ratio')
for key in scenes:
    O.switchToScene(scenes[key])
    warm_up(warm)

ns = {name: {n_small: [], n_large: []} for name in names}
for s in range(segments):  # one pair per way and segment, the first size alternating with the segment
    for name in names:
        def run(n, count):
            O.switchToScene(scenes[name, n])
            O.run(count, True)
        for n, values in alternate(run, n_small, n_large, 1, steps, first=s).items():
            ns[name][n] += values
for name in names:
    print(result_line(f'yade-lean-{name}', ns[name], n_small, n_large, segments), flush=True)
