"""Disk-steps per CPU second against n for our lean path, YADE's stock engines and LAMMPS's two granular
styles (pair granular, gran/hooke/history), on the benchmark cell (bench/prepare_cell.py) at each n.

The engines of a repeat run in turn (lean, stock, granular, hooke, lean, ...), so that the host's load
hits them alike; each run does about DISK_STEPS disk-steps. A cell is prepared once per n (kept in BENCH_CELLS):
from the lattice, sheared for 3 strain units, up to n = 4000; above, 2 x 2 copies of the cell of n / 4 sheared for
0.5 strain units (bench/tile_cell.py).
Writes a CSV (every run) and a figure (medians, and the cost per disk-step relative to n = 1000).
    python3 bench/throughput_vs_n.py [--n 250 1000 4000 16000 64000] [--repeats 2] [--csv results/throughput_vs_n.csv]
    python3 bench/throughput_vs_n.py --from-log LOG [--csv ...]   (the CSV and figure from a run's printed lines)
"""
import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
from bench.dense_lattice import CELLS  # noqa: E402
from bench.vs_lammps import ENGINES, run  # noqa: E402
from common.run_io import atomic_write_csv  # noqa: E402

DISK_STEPS = 2e7
LABELS = {'yade': 'ours (lean 2D path, LeanStep)', 'yade-flat': 'ours, lean engines at the top level (before LeanStep)', 'yade-stock': 'YADE stock engines', 'lammps': 'LAMMPS pair granular',
          'lammps-hooke': 'LAMMPS gran/hooke/history'}


def prepare(n):
    """The cell of n disks: from the lattice up to n = 4000 (3 strain units), above by tiling the cell of n / 4
    (bench/tile_cell.py: 2 x 2 copies sheared 0.5 strain units, minutes where the lattice would take hours)."""
    if (CELLS / f'cell_n{n}.json').exists():
        return
    tiled = n > 4000 and n % 4 == 0
    if tiled:
        prepare(n // 4)
    args = ['bench/tile_cell.py', str(n // 4), '0.5'] if tiled else ['bench/prepare_cell.py', str(n), '3']
    env = {**os.environ, 'OMP_NUM_THREADS': '1'}
    out = subprocess.run([str(REPO / 'bin' / 'yade'), '-j', '1', '-n', '-x', *args], cwd=REPO, env=env, capture_output=True, text=True)
    if out.returncode or not (CELLS / f'cell_n{n}.json').exists():
        raise SystemExit(f'{args[0]} for n={n} failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}')


def figure(rows, ns, engines, path):
    """Medians per engine and n, and the cost per disk-step relative to n = 1000; written atomically."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for e in engines:
        med = [statistics.median(float(r['disk_steps_per_s']) for r in rows if r['engine'] == e and int(r['n']) == n)
               for n in ns]
        a.plot(ns, [m / 1e6 for m in med], 'o-', label=LABELS[e])
        if 1000 in ns:
            ref = med[ns.index(1000)]
            b.plot(ns, [ref / m for m in med], 'o-', label=LABELS[e])
    a.set(xscale='log', xlabel='n (disks)', ylabel='M disk-steps per CPU second', title='throughput, one core')
    b.axhline(1.15, color='grey', ls=':', lw=1)
    b.set(xscale='log', xlabel='n (disks)', ylabel='cost per disk-step / cost at n = 1000', title='linearity in n')
    a.legend(fontsize=8)
    fig.tight_layout()
    tmp = path.with_name(path.stem + '.tmp.png')
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)


def write(rows, ns, engines, csv_path):
    """The CSV of every run and the figure of the sizes ns, each atomically."""
    cols = sorted({k for r in rows for k in r})
    atomic_write_csv(csv_path, cols, [[r.get(c, '') for c in cols] for r in rows])
    figure(rows, ns, engines, Path(csv_path).with_suffix('.png'))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--n', type=int, nargs='+', default=[250, 1000, 4000, 16000, 64000])
    ap.add_argument('--repeats', type=int, default=2)
    ap.add_argument('--engines', nargs='+', choices=ENGINES, default=list(ENGINES))
    ap.add_argument('--csv', default='results/throughput_vs_n.csv')
    ap.add_argument('--from-log', help='rebuild the CSV and the figure from the lines a run printed')
    ap.add_argument('--verlet', type=float, default=0.1,
                    help="our collider's sweep distance in units of the smallest radius (0.5: LAMMPS's skin of 0.2 d)")
    a = ap.parse_args()
    if a.from_log:
        rows = [dict(kv.split('=', 1) for kv in line.split()) for line in Path(a.from_log).read_text().splitlines()
                if line.startswith('engine=')]
        for r in rows:
            r['n'] = int(r['n'])
        ns = sorted({r['n'] for r in rows if all(any(q['n'] == r['n'] and q['engine'] == e for q in rows) for e in a.engines)})
        write([r for r in rows if r['n'] in ns], ns, a.engines, a.csv)
        return
    rows, done = [], []
    for n in a.n:
        prepare(n)
        steps = max(200, int(DISK_STEPS / n))
        for rep in range(a.repeats):
            for e in a.engines:
                r = run(e, n, steps, a.verlet)
                rows.append({**r, 'engine': e, 'n': n, 'steps': steps, 'repeat': rep})
                print(' '.join(f'{k}={v}' for k, v in rows[-1].items()), flush=True)
        done.append(n)  # the CSV and the figure after each n: a long sweep stopped keeps what it measured
        write(rows, done, a.engines, a.csv)
    print('\nmedian M disk-steps per CPU second')
    print('n      ' + ' '.join(f'{e:>13}' for e in a.engines))
    for n in a.n:
        print(f'{n:<6} ' + ' '.join(f"{statistics.median(float(r['disk_steps_per_s']) for r in rows if r['engine'] == e and r['n'] == n) / 1e6:>13.3f}"
                                    for e in a.engines))


if __name__ == '__main__':
    main()
