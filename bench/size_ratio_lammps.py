# bench/size_ratio.py for LAMMPS: the benchmark cell at N_SMALL and N_LARGE disks as two LAMMPS instances in one
# process (bench/lammps_shear.py's set-up, STYLE granular or hooke), each warmed WARM steps, then SEGMENTS pairs of runs
# of N_LARGE * STEPS disk-steps each, the first of each pair alternating, timed with the process's CPU time.
# Usage (the wheel's Python and MPICH, as bench/vs_lammps.py sets them):
#   LD_LIBRARY_PATH=$BENCH_VENV/lib $BENCH_VENV/bin/python bench/size_ratio_lammps.py [STYLE=hooke] [N_SMALL=1000] [N_LARGE=16000] [SEGMENTS=8] [STEPS=1000] [WARM=3000]
# Prints a line per run and one RESULT line: large / small per pair (median, range), 1.0 = a cost linear in n.
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from bench.lammps_shear import start

style = sys.argv[1] if len(sys.argv) > 1 else 'hooke'
args = [int(a) for a in sys.argv[2:]]
n_small, n_large, segments, steps, warm = args + [1000, 16000, 8, 1000, 3000][len(args):]
for name, value, ok, allowed in (('N_SMALL', n_small, n_small >= 2, '>= 2'), ('N_LARGE', n_large, n_large >= n_small, f'>= N_SMALL = {n_small}'),
                                 ('SEGMENTS', segments, segments >= 1, '>= 1'), ('STEPS', steps, steps >= 1, '>= 1'),
                                 ('WARM', warm, warm >= 0, '>= 0')):
    if not ok:
        raise SystemExit(f'size_ratio_lammps: {name} = {value}: allowed {allowed}')
engines = {n: start(n, style, warm) for n in (n_small, n_large)}
ns = {n_small: [], n_large: []}
for s in range(segments):
    for n in ((n_small, n_large) if s % 2 == 0 else (n_large, n_small)):
        run = steps * n_large // n  # the same disk-steps for both
        t0 = time.process_time()
        engines[n].command(f'run {run}')
        ns[n].append(1e9 * (time.process_time() - t0) / (n * run))
        print(f'n={n} steps={run} ns_per_disk_step={ns[n][-1]:.2f}', flush=True)
ratios = [a / b for a, b in zip(ns[n_large], ns[n_small])]
print(f'RESULT engine={"lammps" if style == "granular" else "lammps-hooke"} n_small={n_small} n_large={n_large} segments={segments} '
      f'large_over_small={statistics.median(ratios):.3f} range={min(ratios):.3f}-{max(ratios):.3f} '
      f'ns_small={statistics.median(ns[n_small]):.2f} ns_large={statistics.median(ns[n_large]):.2f}', flush=True)
