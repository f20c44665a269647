"""The accuracy-cost analysis on synthetic sweeps with known answers (no YADE)."""
import math

import numpy as np

import pytest

from common.accuracy_sweep import reference

from analysis.accuracy_cost import BASE, SWEEPS, converged, pareto, replica_factor, with_deviations


REFERENCE = {s: reference('p', s) for s in SWEEPS}  # a point without extra values


def row(setting, value, mu, err, cpu=1.0, point='p'):
    return {'point': point, 'setting': setting, 'value': value, 'mu': mu, 'err': err, 'cpu_s': cpu}


def synthetic_sweeps(bias):
    """A point whose mu* moves by bias[setting] between the base value and the reference value."""
    rows = [row(s, BASE[s], 0.40, 0.004) for s in REFERENCE]
    rows += [row(s, REFERENCE[s], 0.40 + bias[s], 0.003) for s in REFERENCE if REFERENCE[s] != BASE[s]]
    return rows


def test_converged_mu_adds_the_reference_corrections_of_each_setting():
    bias = {'dt_fraction': -0.006, 'kappa': 0.010, 'n': -0.002, 'verlet': 0.0}
    mu, err, base = converged(synthetic_sweeps(bias), 'p')
    assert mu == pytest.approx(0.40 + sum(bias.values()), abs=1e-12)
    # three references (3 x 0.003^2) and the base counted (1 - 3)^2 times
    assert err == pytest.approx(math.sqrt(3 * 0.003 ** 2 + 4 * 0.004 ** 2), rel=1e-12)
    assert base['mu'] == 0.40


def test_deviation_in_error_bars_and_total_error_of_each_run():
    bias = {'dt_fraction': -0.006, 'kappa': 0.010, 'n': -0.002, 'verlet': 0.0}
    rows = with_deviations(synthetic_sweeps(bias))
    base_kappa = next(r for r in rows if r['setting'] == 'kappa' and r['value'] == BASE['kappa'])
    assert base_kappa['dev'] == pytest.approx(-0.010)
    assert base_kappa['z'] == pytest.approx(-0.010 / math.hypot(0.004, 0.003))
    ref_kappa = next(r for r in rows if r['setting'] == 'kappa' and r['value'] == REFERENCE['kappa'])
    assert ref_kappa['z'] == 0.0
    # the base run is off the converged mu* by the sum of the biases, beside its statistical error
    assert base_kappa['total_err'] == pytest.approx(math.hypot(0.004, 0.002), rel=1e-9)


def test_pareto_front_keeps_only_undominated_settings():
    pts = [(10, 0.05, 'a'), (20, 0.02, 'b'), (30, 0.03, 'c'), (40, 0.01, 'd'), (5, 0.2, 'e')]
    assert [p[2] for p in pareto(pts)] == ['e', 'a', 'b', 'd']


def test_replica_factor_is_one_for_replicas_scattered_as_their_errors_and_scales_them():
    rng = np.random.default_rng(5)
    mus = 0.40 + 0.004 * rng.standard_normal(400)
    rows = [row('seed', k + 1, m, 0.004) for k, m in enumerate(mus)]
    f, k = replica_factor(rows, 'p')
    assert k == 400 and f == pytest.approx(1.0, abs=0.1)
    # replicas scattered 2.5 times their block errors: every error bar of the point is scaled by 2.5
    rows = [row('seed', k + 1, 0.40 + 2.5 * (m - 0.40), 0.004) for k, m in enumerate(mus)]
    rows.append(row('kappa', BASE['kappa'], 0.40, 0.004))
    assert replica_factor(rows, 'p')[0] == pytest.approx(2.5, abs=0.25)
    kappa = next(r for r in with_deviations(rows) if r['setting'] == 'kappa')
    assert kappa['err_block'] == 0.004 and kappa['err'] == pytest.approx(0.004 * replica_factor(rows, 'p')[0])


def test_cheapest_combination_buys_the_target_with_the_cheapest_unbiased_settings():
    from analysis.accuracy_cost import SWEEPS, cheapest, combinations
    # every run: mu* = 0.4 +- 0.004 over 10 strain units after 2 (n = 1000), cost in proportion to
    # n / dt_fraction * sqrt(kappa) per strain; no setting biases mu*
    rows = []
    for setting in ('dt_fraction', 'kappa', 'n'):
        for v in SWEEPS[setting]:
            p = {**BASE, setting: v}
            per_strain = 1e-3 * p['n'] / p['dt_fraction'] * math.sqrt(p['kappa'] / 1e4) / 1e3
            rows.append({**row(setting, v, 0.40, 0.004 * math.sqrt(1000 / p['n'])), 'strain': 12.0, 'transient': 2.0,
                         'n': p['n'], 'cpu_shear_s': 12 * per_strain, 'cpu_s': 12 * per_strain + 5.0})
    best = cheapest(combinations(rows, 'p'), 0.002)
    cost, err, dt, kappa, n, S = best
    assert dt == max(SWEEPS['dt_fraction']) and kappa == min(SWEEPS['kappa'])
    # the error 0.004 at n S = 1000 x 10 halves at n S = 40000: the smallest power of two of S that gets there
    assert err <= 0.002 and n * S >= 40000 and n * S / 2 < 40000
