"""Accuracy against cost of plane shear: one setting varied at a time around the scripts' defaults, at
three points of the law (cohesionless I = 0.2 and 0.05, cohesive I = 0.1 at eta = 30). Each run is one
plane_shear.py process (one core) in its own directory under RUNS_DIR, so the sweep is resumable: a
finished run is read, not rerun. The charts and tables come from analysis/accuracy_cost.py.

    /usr/bin/python3 bench/accuracy_cost.py RUNS_DIR [JOBS]        (make accuracy-cost)
"""
import itertools
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# The scripts' defaults, around which one setting at a time is varied.
BASE = {'n': 1000, 'dt_fraction': 1 / 50, 'kappa': 1e4, 'verlet': 0.1, 'record_strain': 0.01, 'seed': 1}
# (I, eta) points, with the strain each run lasts and the transient it leaves out (cohesive runs need more).
POINTS = {
    'I0.2_eta0': {'I': 0.2, 'eta': 0, 'strain': 22, 'transient_strain': 2},
    'I0.05_eta0': {'I': 0.05, 'eta': 0, 'strain': 12, 'transient_strain': 2},
    'I0.1_eta30': {'I': 0.1, 'eta': 30, 'strain': 16, 'transient_strain': 4},
}
SWEEPS = {
    'dt_fraction': [1 / 10, 1 / 20, 1 / 50, 1 / 100, 1 / 200],
    'kappa': [1e3, 1e4, 1e5],
    'n': [250, 500, 1000, 2000, 4000],
    'verlet': [0.02, 0.05, 0.1, 0.3, 0.5],
    'record_strain': [0.002, 0.01, 0.05],
    'seed': [1, 2, 3, 4, 5, 6],  # replicas: the scatter of independent packings checks the error bars
}
# Settings a point sweeps further: at eta = 30 mu* still moves between kappa = 1e4 and 1e5.
EXTRA = {'I0.1_eta30': {'kappa': [1e6]}}


def values(point, setting):
    return SWEEPS[setting] + EXTRA.get(point, {}).get(setting, [])


def reference(point, setting):
    """The value that stands for the converged limit (the reference of its sweep): the smallest time step,
    the stiffest grains, the largest system. The Verlet distance (how often the collider runs) and the
    recording period (the stresses are integrated at every step whatever it is) change the cost, not the
    physics, and the replicas are the base run's: their reference is the default."""
    v = values(point, setting)
    return {'dt_fraction': min(v), 'kappa': max(v), 'n': max(v)}.get(setting, BASE[setting])


COST_ONLY = {'verlet', 'record_strain'}
COST_ONLY_POINTS = ('I0.2_eta0',)  # for the cost-only settings one point is enough


def run_dir(runs, point, setting, value):
    return Path(runs) / point / ('base' if value == BASE[setting] else f'{setting}{value:g}')


def runs_to_make(runs):
    """(directory, parameters) of every run of the sweep, the shared base run once per point."""
    todo = {}
    for (point, p), setting in itertools.product(POINTS.items(), SWEEPS):
        if setting in COST_ONLY and point not in COST_ONLY_POINTS:
            continue
        for v in values(point, setting):
            todo[run_dir(runs, point, setting, v)] = {**p, **BASE, setting: v}
    return todo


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
