"""Progress of a campaign: runs done / total, elapsed, estimated remaining.

    python3 -m campaign.progress [--fail-if-failed] [--just SUMMARY] RESULTS SUMMARY...
                                             (called by make after each run, --just that run's summary, and last)
"""
import json
import os
import re
import sys
import time
from pathlib import Path


def parallel_jobs(makeflags):
    """The -j of the calling make (1 when absent or unlimited)."""
    m = re.search(r'(?:^|\s)-j\s*(\d+)|--jobs=(\d+)', makeflags or '')
    return int(m.group(1) or m.group(2)) if m else 1


def failed_runs(summaries):
    """The run directories of the listed summary.json files that have failed.json and no summary."""
    return [Path(s).parent for s in summaries if not Path(s).exists() and (Path(s).parent / 'failed.json').exists()]


def progress_line(results, summaries, now=None, jobs=1, list_failed=True):
    """The line for a campaign whose runs finish as the listed summary.json files appear. The estimate
    assumes each remaining run costs the mean wall time of the finished ones, `jobs` at a time. list_failed: each
    failed run and why on a line of its own (the campaign's last word; after each run, the count alone)."""
    now = time.time() if now is None else now
    started_file = Path(results) / '.started'
    started = float(started_file.read_text()) if started_file.exists() else now
    done = [Path(s) for s in summaries if Path(s).exists()]
    walls = [json.loads(s.read_text()).get('wall_time_s') for s in done]
    walls = [w for w in walls if w]
    failed = [(run, json.loads((run / 'failed.json').read_text())) for run in failed_runs(summaries)]
    left = len(summaries) - len(done) - len(failed)
    line = f'campaign {results}: {len(done)}/{len(summaries)} runs done, elapsed {(now - started) / 60:.1f} min'
    if failed:
        line += f', {len(failed)} failed'
    if walls and left:
        line += f', remaining ~{sum(walls) / len(walls) * left / jobs / 60:.1f} min (estimate, {jobs} at a time)'
    for run, why in failed if list_failed else ():
        line += f"\n  failed: {run}: {why.get('error', '?')}"
    return line


def run_line(summary):
    """The just finished run's answer and cost, or None: 'done <dir>: mu* = 0.3957 +- 0.0026, nu = 0.7815 (10.0 strain
    averaged, 0.01 core-h)' for plane shear, its regime and bulk mu* for the incline."""
    try:
        s = json.loads(Path(summary).read_text())
    except (OSError, ValueError):
        return None
    cost = f"{s.get('cpu_time_total_s', 0) / 3600:.2f} core-h"
    if 'mu_star' in s:
        averaged = s.get('strain_reached', float('nan')) - s.get('steady_window', {}).get('from_strain', float('nan'))
        return (f"done {Path(summary).parent}: mu* = {s['mu_star']['mean']:.4f} +- {s['mu_star']['err']:.4f}, "
                f"nu = {s['steady']['nu']['mean']:.4f} ({averaged:.1f} strain averaged, {s.get('stop_reason', '?')}, {cost})")
    extra = f", bulk mu* = {s['bulk_mu_star']:.4f}" if 'bulk_mu_star' in s else ''
    return f"done {Path(summary).parent}: regime {s.get('regime', '?')}{extra} ({cost})"


if __name__ == '__main__':
    args = sys.argv[1:]
    fail_if_failed = '--fail-if-failed' in args  # make's last word on a campaign: non-zero when a point failed
    args = [a for a in args if a != '--fail-if-failed']
    if '--just' in args:
        k = args.index('--just')
        just = args[k + 1] if k + 1 < len(args) else ''
        del args[k:k + 2]
        line = run_line(just)
        if line:
            print(line, flush=True)
    if not args:
        sys.exit(__doc__)
    # after each run the count of failures; the campaign's last line lists them (a failed run said why as it failed)
    print(progress_line(args[0], args[1:], jobs=parallel_jobs(os.environ.get('MAKEFLAGS')), list_failed=fail_if_failed),
          flush=True)
    failed = failed_runs(args[1:]) if fail_if_failed else []
    if failed:
        sys.exit(f'{len(failed)} point(s) failed (their failed.json and the report\'s Failed runs say why; '
                 'RETRY_FAILED=1 runs them again)')
