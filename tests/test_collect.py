"""Collecting runs into results/: coarsened plane-shear series keep the exact time averages."""
import json

import numpy as np
import pytest

from campaign.collect import coarsen, collect
from common.run_io import atomic_write_csv, read_csv
from common.steady import friction_from_stress, steady_window


def synthetic_run(path, n=2000, seed=3):
    rng = np.random.default_rng(seed)
    t = np.arange(1, n + 1) * 0.2
    sxy, syy = -0.5 + 0.05 * rng.normal(size=n), 1 + 0.05 * rng.normal(size=n)
    cols = {'strain': t * 0.05, 'time': t, 'iter': np.arange(1, n + 1) * 100, 'nu': 0.8 + 0.01 * rng.normal(size=n),
            'max_overlap': rng.uniform(0, 0.01, n), 'int_sxy': np.cumsum(sxy * 0.2), 'int_syy': np.cumsum(syy * 0.2)}
    path.mkdir(parents=True)
    atomic_write_csv(path / 'timeseries.csv', list(cols), np.column_stack(list(cols.values())).tolist())
    (path / 'params.json').write_text(json.dumps({'I': 0.05}))
    (path / 'state.yade.gz').write_bytes(b'not for results')
    (path / 'summary.json').write_text(json.dumps({'params': {'I': 0.05}}))
    return cols


def test_coarsened_series_gives_the_same_friction_over_the_same_window_and_the_same_mean_nu():
    rng = np.random.default_rng(1)
    n = 4000
    t = np.arange(1, n + 1) * 0.2
    full = {'strain': t * 0.05, 'time': t, 'nu': 0.8 + 0.01 * rng.normal(size=n), 'max_overlap': rng.uniform(0, 1, n),
            'int_sxy': np.cumsum((-0.5 + 0.05 * rng.normal(size=n)) * 0.2), 'int_syy': np.cumsum((1 + 0.05 * rng.normal(size=n)) * 0.2)}
    coarse = coarsen(full, 10)
    assert len(coarse['time']) == n // 10 and coarse['max_overlap'].max() == full['max_overlap'].max()
    w_full, w_coarse = steady_window(full['strain'], 10.0), steady_window(coarse['strain'], 10.0)
    # the window of the coarse series starts at a block's end: compare over the same span
    start = coarse['strain'][w_coarse[0]]
    w_full = steady_window(full['strain'], start - 1e-9)
    a = friction_from_stress(full['time'], full['int_sxy'], full['int_syy'], w_full)
    b = friction_from_stress(coarse['time'], coarse['int_sxy'], coarse['int_syy'], w_coarse)
    assert b['mean'] == pytest.approx(a['mean'], rel=1e-12)
    assert b['err'] == pytest.approx(a['err'], rel=0.5)  # white noise: blocking of 10-record means, same plateau
    assert np.mean(coarse['nu']) == pytest.approx(np.mean(full['nu']), rel=1e-12)


def test_collect_copies_summaries_and_gzipped_coarse_series_but_never_states(tmp_path):
    runs, results = tmp_path / 'runs', tmp_path / 'results'
    synthetic_run(runs / 'k1e4' / 'I0.05_eta0')
    done = collect(runs, results, every=10)
    target = results / 'k1e4' / 'I0.05_eta0'
    assert len(done) == 1 and (target / 'summary.json').exists() and not list(target.glob('state*'))
    data = read_csv(target / 'timeseries.csv.gz')
    assert len(data['time']) == 200
    assert collect(runs, results, every=10) == []  # unchanged: nothing to do


def test_collect_publishes_a_failed_run_with_its_cause_and_replaces_it_once_it_finishes(tmp_path):
    runs, results = tmp_path / 'runs', tmp_path / 'results'
    run = runs / 'k1e3' / 'I0.1_eta10'
    synthetic_run(run)
    (run / 'summary.json').unlink()
    (run / 'failed.json').write_text(json.dumps({'cause': 'overlap 0.101 d exceeds 0.1 d', 'iter': 19054}))
    target = results / 'k1e3' / 'I0.1_eta10'
    assert collect(runs, results, every=10) == [run]
    assert json.loads((target / 'failed.json').read_text())['iter'] == 19054 and not (target / 'summary.json').exists()
    assert len(read_csv(target / 'timeseries.csv.gz')['time']) == 200 and not list(target.glob('state*'))
    assert collect(runs, results, every=10) == []
    (run / 'summary.json').write_text(json.dumps({'params': {'I': 0.1}}))  # continued with a fix, finished
    assert collect(runs, results, every=10) == [run]
    assert (target / 'summary.json').exists() and not (target / 'failed.json').exists()


def test_figures_read_the_incline_profiles_of_a_collected_run(tmp_path):
    # a collected run holds profiles.csv.gz, not profiles.csv: the incline figures (Fig. 2c-f, Fig. 3) must read it
    # (measured before the fix: the collected steady run at Bo = 0 gave an empty Fig. 3)
    import gzip
    import json
    from analysis.figures import load_incline
    run = tmp_path / 'incline' / 'steady_Bo0_theta21'
    run.mkdir(parents=True)
    (run / 'summary.json').write_text(json.dumps({'params': {'protocol': 'steady', 'theta': 21.0, 'Bo': 0.0, 'kappa': 1e4}}))
    rows = 'y,v,I,eta,mu_star\n' + ''.join(f'{y + 0.5},{0.1 * y},0.1,0,0.38\n' for y in range(30))
    (run / 'profiles.csv.gz').write_bytes(gzip.compress(rows.encode()))
    [(summary, profs)] = load_incline([tmp_path / 'incline'])
    assert list(profs) == [21.0] and len(profs[21.0]['y']) == 30 and profs[21.0]['v'][-1] == pytest.approx(2.9)
