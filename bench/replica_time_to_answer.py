"""When k seed replicas of one plane-shear point, run side by side, first know mu* to +-TARGET together.

    python3 bench/replica_time_to_answer.py TARGET RUN_DIR [RUN_DIR ...] [--from STRAIN]   (scan from STRAIN on)

At each strain s that every replica's series reaches (one row per record), each replica gives mu* and its
block error over its own steady window up to s (the adaptive stop's rule, common.steady); the replicas
combine as the analysis combines them (analysis.law.combine: the inverse-variance mean, and the larger of
the block error and the scatter between replicas); a replica that stopped earlier (at its own target)
counts with its final value. Prints the first s at which the
combined error is at most TARGET, the steps per replica to get there and their CPU time (the run's CPU
time per step, from cost.json, times those steps): run side by side, one core each, the wall time is
the largest of them. With one RUN_DIR, the same for a single run.
"""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from analysis.law import combine  # noqa: E402
from common.steady import shear_target_reached  # noqa: E402

COLUMNS = ('strain', 'time', 'iter', 'int_sxy', 'int_syy', 'nu')


def load(run):
    data = np.genfromtxt(Path(run) / 'timeseries.csv', delimiter=',', names=True)
    cost = json.loads((Path(run) / 'cost.json').read_text())
    return {c: data[c] for c in COLUMNS}, cost['cpu_s'] / cost['steps']


def error_at(series, strain, min_strain=1.0):
    """(mu*, err) from the rows up to `strain`, over the steady window the stop rule finds there."""
    keep = series['strain'] <= strain
    part = {c: v[keep] for c, v in series.items()}
    _, f, _ = shear_target_reached(part, min_strain, np.inf, min_window=0, min_independent=0)  # the error at any strain
    return (f['mean'], f['err']) if f else (np.nan, np.inf)


def main():
    args = sys.argv[2:]
    start = float(args[args.index('--from') + 1]) if '--from' in args else 0.0
    runs = [a for k, a in enumerate(args) if a != '--from' and (k == 0 or args[k - 1] != '--from')]
    target = float(sys.argv[1])
    loaded = [load(r) for r in runs]
    end = max(s['strain'][-1] for s, _ in loaded)  # a replica that stopped at its own target counts as it ended
    longest = max(loaded, key=lambda r: r[0]['strain'][-1])[0]['strain']
    grid = [s for s in longest if start <= s <= end][::10]  # every 10th record: errors change slowly
    for s in grid:
        values = [error_at(series, s) for series, _ in loaded]
        if any(not np.isfinite(e) for _, e in values):
            continue  # a replica has no steady window yet
        mu, err = combine([m for m, _ in values], [e for _, e in values])[:2] if len(values) > 1 else values[0]
        if err <= target:
            steps = [int(np.interp(min(s, series['strain'][-1]), series['strain'], series['iter'])) for series, _ in loaded]
            cpu = [n * per_step for n, (_, per_step) in zip(steps, loaded)]
            print(f'RESULT replicas={len(runs)} target={target} reached_at_strain={s:.1f} mu={mu:.4f} err={err:.5f} '
                  f"steps={','.join(map(str, steps))} cpu_s={','.join(f'{c:.0f}' for c in cpu)} wall_s={max(cpu):.0f}")
            return
    print(f'RESULT replicas={len(runs)} target={target} not_reached by strain {end:.1f}')

if __name__ == '__main__':
    main()
