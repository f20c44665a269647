"""The cost of a step per disk and per engine against n, at steady state (bench/step_breakdown.py), one process per
run, the sizes in turn within each repeat so that the host's load falls on all alike. Prints each run's line and a
table of medians (ns per disk-step, and each size against n = 1000); writes every run to a CSV.
    python3 bench/step_breakdown_vs_n.py [--n 1000 4000 16000] [--repeats 5] [--steps 4000] [--warm 4000] [--csv F]
"""
import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
from bench.throughput_vs_n import prepare  # noqa: E402
from common.run_io import atomic_write_csv  # noqa: E402

ENGINES = ['PeriodicGridCollider', 'DiskContactLoop', 'PlaneShearController', 'DiskNewtonIntegrator']


def run(n, steps, warm):
    env = {**os.environ, 'OMP_NUM_THREADS': '1'}
    out = subprocess.run([str(REPO / 'bin' / 'yade'), '-j', '1', '-n', '-x', 'bench/step_breakdown.py', str(n), str(steps), str(warm)],
                         cwd=REPO, env=env, capture_output=True, text=True)
    lines = [l for l in out.stdout.splitlines() if l.startswith('RESULT')]
    if out.returncode or not lines:
        raise SystemExit(f'n={n} failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}')
    return dict(kv.split('=') for kv in lines[-1].split()[1:])


def table(rows, ns):
    cols = ['ns_per_disk_step'] + ENGINES
    med = {n: {c: statistics.median(float(r[c]) for r in rows if int(r['n']) == n) for c in cols} for n in ns}
    lines = ['| n | ' + ' | '.join(cols) + ' | whole step ÷ n = 1000 |', '|' + '---|' * (len(cols) + 2)]
    for n in ns:
        ratio = f"{med[n]['ns_per_disk_step'] / med[1000]['ns_per_disk_step']:.2f}" if 1000 in med else '–'
        lines.append(f'| {n} | ' + ' | '.join(f'{med[n][c]:.1f}' for c in cols) + f' | {ratio} |')
    return '\n'.join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--n', type=int, nargs='+', default=[1000, 4000, 16000])
    ap.add_argument('--repeats', type=int, default=5)
    ap.add_argument('--steps', type=int, default=4000)
    ap.add_argument('--warm', type=int, default=4000)
    ap.add_argument('--csv', default='results/step_breakdown_vs_n.csv')
    a = ap.parse_args()
    for name, v, low in (('--repeats', a.repeats, 1), ('--steps', a.steps, 100), ('--warm', a.warm, 0)):
        if v < low:
            raise SystemExit(f'{name} = {v}: allowed >= {low}')
    for n in a.n:
        prepare(n)
    rows = []
    for rep in range(a.repeats):
        for n in a.n:
            rows.append({**run(n, a.steps, a.warm), 'repeat': rep})
            print(' '.join(f'{k}={v}' for k, v in rows[-1].items()), flush=True)
            cols = sorted({k for r in rows for k in r})
            atomic_write_csv(a.csv, cols, [[r.get(c, '') for c in cols] for r in rows])
    print('\nmedians, ns per disk-step (CPU time of the whole step; the engines by YADE\'s timing)')
    print(table(rows, a.n))


if __name__ == '__main__':
    main()
