"""What each run of a results tree is doing now: finished, failed, running (and by whom), or stopped where it can
be continued; with how far it got and its CPU so far. For a campaign spread over sessions, cores or cluster nodes.

    python3 -m campaign.status RESULTS        (make status RESULTS=...)
"""
import argparse
import json
import time
from pathlib import Path

from common.run_io import run_lock_holder


def last_record(directory):
    """(name, value) of the first column of the last whole line of the run's time series (strain for plane shear,
    time for the incline), or None."""
    path = Path(directory) / 'timeseries.csv'
    try:
        with open(path, 'rb') as f:
            header = f.readline().decode().strip().split(',')
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 8192))
            lines = f.read().decode(errors='replace').splitlines()
    except OSError:
        return None
    for line in reversed(lines):
        cells = line.split(',')
        if len(cells) != len(header):
            continue
        try:
            values = [float(c) for c in cells]  # as common.run_io.read_csv: a torn line is not a record
        except ValueError:
            continue
        return header[0], values[0]
    return None


def run_status(directory):
    """{'run', 'state': finished | failed | running | stopped | new, 'detail', 'cpu_h'} of one run directory."""
    d = Path(directory)
    cost = d / 'cost.json'
    cpu_h = json.loads(cost.read_text())['cpu_s'] / 3600 if cost.exists() else 0.0
    holder = run_lock_holder(d)
    record = last_record(d)
    where = f'{record[0]} {record[1]:.4g}' if record else 'no record yet'
    if (d / 'summary.json').exists():
        state, detail = 'finished', where
    elif holder:
        state, detail = 'running', f'{where}, {holder}'
    elif (d / 'failed.json').exists():
        failed = json.loads((d / 'failed.json').read_text())
        state, detail = 'failed', f"{failed.get('cause', '?')} at {failed.get('where', '?')}"
    elif record or (d / 'state.yade.gz').exists():
        written = max(f.stat().st_mtime for f in d.iterdir() if f.is_file())
        state, detail = 'stopped', f'{where}, last written {(time.time() - written) / 60:.0f} min ago: the same command continues it'
    else:
        state, detail = 'new', where
    return {'run': str(d), 'state': state, 'detail': detail, 'cpu_h': cpu_h}


def status(results):
    """run_status of every run directory (one holding params.json) below results, in path order."""
    return [run_status(p.parent) for p in sorted(Path(results).rglob('params.json'))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('results', help='the results tree (RESULTS of the Makefile)')
    args = ap.parse_args()
    rows = status(args.results)
    for r in rows:
        print(f"{r['state']:9s} {Path(r['run']).relative_to(args.results)}  ({r['detail']}; {r['cpu_h']:.2f} core-h)")
    counts = {s: sum(r['state'] == s for r in rows) for s in ('finished', 'running', 'stopped', 'failed', 'new')}
    print(', '.join(f'{n} {s}' for s, n in counts.items() if n) or f'no runs under {args.results}')


if __name__ == '__main__':
    main()
