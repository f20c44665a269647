"""The accuracy-against-cost sweep of plane shear: the base settings, the (I, eta) points, the settings varied one at
a time and the run directory of each. One definition, read by the runner (bench/accuracy_cost_sweep.py) and the
analysis (analysis/accuracy_cost.py)."""
import itertools
from pathlib import Path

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
