"""Copy finished (and failed) runs into a results directory to commit: summaries and parameters as they are, time
series gzipped and, for plane shear, coarsened; never states.

    python3 -m campaign.collect RUNS_DIR RESULTS_DIR [--every 10]

A plane-shear series is coarsened to one row per `every` records: strain, time, iter and the running
stress integrals of the last record of the block (so the exact time averages over any span between kept
rows are unchanged), the block's largest max_overlap, the block mean of every other column. The velocity
profiles likewise (block means). Runs already collected and unchanged are skipped; every file is written
atomically, so a collected run is complete or absent (its summary.json is written last).
"""
import argparse
import gzip
import io
import json
import os
import shutil
from pathlib import Path

import numpy as np

from common.run_io import atomic_write_bytes, atomic_write_text, read_csv

LAST = ('strain', 'time', 'iter', 'int_sxx', 'int_syy', 'int_sxy', 'int_syx')
LARGEST = ('max_overlap',)
SKIP = ('state', '.tmp', 'failed')


def coarsen(columns, every):
    """{column: values} with `every` records per row (an incomplete last block is kept as it is)."""
    n = len(next(iter(columns.values())))
    starts = np.arange(0, n, every)
    out = {}
    for c, v in columns.items():
        v = np.asarray(v, dtype=float)
        if c in LAST:
            out[c] = v[np.minimum(starts + every, n) - 1]
        elif c in LARGEST:
            out[c] = np.maximum.reduceat(v, starts) if n else v
        else:
            out[c] = np.add.reduceat(v, starts) / np.diff(np.append(starts, n)) if n else v
    return out


def write_csv_gz(path, columns):
    buf = io.StringIO()
    buf.write(','.join(columns) + '\n')
    rows = np.column_stack([np.asarray(v, dtype=float) for v in columns.values()]) if columns else []
    for row in rows:
        buf.write(','.join(repr(float(x)) for x in row) + '\n')
    atomic_write_bytes(path, gzip.compress(buf.getvalue().encode(), mtime=0))  # mtime 0: the same data, the same bytes


def collect_run(run, target, every):
    """One finished run directory into target; returns True when something was written. A finished run's marker,
    written last, is summary.json; a failed run's (one that blew up: the evidence the report lists) failed.json."""
    target.mkdir(parents=True, exist_ok=True)
    finished = (run / 'summary.json').exists()
    marker = run / ('summary.json' if finished else 'failed.json')
    if (target / marker.name).exists() and (target / marker.name).read_bytes() == marker.read_bytes():
        return False
    if finished and (target / 'failed.json').exists():
        (target / 'failed.json').unlink()  # an earlier failure of a run that was continued and finished
    params = run / 'params.json'
    shear = 'protocol' not in (json.loads(params.read_text()) if params.exists() else json.loads(marker.read_text()).get('params', {}))
    for f in sorted(run.iterdir()):
        if f.name == marker.name or not f.is_file() or any(k in f.name for k in SKIP):
            continue
        if f.suffix == '.csv':
            data = read_csv(f)
            if shear and f.name in ('timeseries.csv', 'velocity_profiles.csv'):
                data = coarsen(data, every)
            write_csv_gz(target / (f.name + '.gz'), data)
        elif f.suffix in ('.json', '.log'):
            atomic_write_text(target / f.name, f.read_text())
    log = run.with_name(run.name + '.log')  # make's log of the run, next to its directory
    if log.exists():
        lines = log.read_text(errors='replace').splitlines()
        atomic_write_text(target.with_name(target.name + '.log'), '\n'.join(lines[-200:]) + '\n')
    shutil.copyfile(marker, target / (marker.name + '.tmp'))
    os.replace(target / (marker.name + '.tmp'), target / marker.name)
    return True


def collect(runs_dir, results_dir, every=10):
    """Every finished and every failed run under runs_dir into results_dir (the same relative paths)."""
    runs_dir, results_dir = Path(runs_dir), Path(results_dir)
    done = []
    markers = set(runs_dir.rglob('summary.json')) | {f for f in runs_dir.rglob('failed.json')
                                                     if not (f.parent / 'summary.json').exists()}
    for marker in sorted(markers):
        run = marker.parent
        if collect_run(run, results_dir / run.relative_to(runs_dir), every):
            done.append(run)
    return done


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('runs', help='directory of finished runs (a campaign RESULTS)')
    ap.add_argument('results', help='where to copy them (e.g. results/campaign)')
    ap.add_argument('--every', type=int, default=10, help='records per row of a coarsened plane-shear series')
    args = ap.parse_args(argv)
    for run in collect(args.runs, args.results, args.every):
        print('collected', run)


if __name__ == '__main__':
    main()
