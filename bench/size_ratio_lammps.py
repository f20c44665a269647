# bench/size_ratio.py for LAMMPS: the benchmark cell at N_SMALL and N_LARGE disks as two LAMMPS instances in one
# process (bench/lammps_shear.py's set-up, STYLE granular or hooke), each warmed WARM steps, then SEGMENTS pairs of runs
# of N_LARGE * STEPS disk-steps each, the first of each pair alternating, timed with the process's CPU time.
# Usage (the wheel's Python and MPICH, as bench/vs_lammps.py sets them):
#   LD_LIBRARY_PATH=$BENCH_VENV/lib $BENCH_VENV/bin/python bench/size_ratio_lammps.py [STYLE=hooke] [N_SMALL=1000] [N_LARGE=16000] [SEGMENTS=8] [STEPS=1000] [WARM=3000]
# Prints a line per run and one RESULT line: large / small per pair (median, range), 1.0 = a cost linear in n.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from bench.lammps_shear import start  # noqa: E402
from bench.size_ratio_common import alternate, parse, result_line  # noqa: E402

style = sys.argv[1] if len(sys.argv) > 1 else 'hooke'
n_small, n_large, segments, steps, warm = parse(sys.argv[2:], 'size_ratio_lammps')
engines = {n: start(n, style, warm) for n in (n_small, n_large)}
ns = alternate(lambda n, count: engines[n].command(f'run {count}'), n_small, n_large, segments, steps)
print(result_line('lammps' if style == 'granular' else 'lammps-hooke', ns, n_small, n_large, segments), flush=True)
