"""Accuracy against cost of plane shear: one setting varied at a time around the scripts' defaults, at
three points of the law (cohesionless I = 0.2 and 0.05, cohesive I = 0.1 at eta = 30). Each run is one
plane_shear.py process (one core) in its own directory under RUNS_DIR, so the sweep is resumable: a
finished run is read, not rerun. The sweep is defined in common/accuracy_sweep.py; the charts and tables come
from analysis/accuracy_cost.py.

    /usr/bin/python3 bench/accuracy_cost_sweep.py RUNS_DIR [JOBS]        (make accuracy-cost)
"""
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
from common.accuracy_sweep import runs_to_make  # noqa: E402


def run(out, params):
    if (out / 'summary.json').exists():
        return out, 0
    out.mkdir(parents=True, exist_ok=True)
    args = [f'{k}={v!r}' if isinstance(v, float) else f'{k}={v}' for k, v in params.items()] + [f'out={out}']
    with open(out / 'log.txt', 'a') as log:
        rc = subprocess.call([str(REPO / 'bin' / 'yade'), '-j', '1', '-n', '-x', str(REPO / 'yade_scripts' / 'plane_shear.py'), *args],
                             stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, OMP_NUM_THREADS='1'))
    return out, rc


def main(runs, jobs):
    todo = runs_to_make(runs)
    # the cheapest first, so that a stopped sweep has as many points as possible
    order = sorted(todo, key=lambda d: todo[d]['n'] * todo[d]['strain'] / (todo[d]['I'] * todo[d]['dt_fraction'] * todo[d]['kappa'] ** -0.5))
    with ThreadPoolExecutor(jobs) as pool:
        for f in as_completed([pool.submit(run, d, todo[d]) for d in order]):
            out, rc = f.result()
            print(f"{'ok' if rc == 0 else f'FAILED (exit {rc}, see log.txt)'}  {out}", flush=True)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else REPO / 'runs' / 'accuracy_cost', int(sys.argv[2]) if len(sys.argv) > 2 else 2)
