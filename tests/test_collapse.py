"""The collapse test (analysis.collapse) on synthetic points whose mu* depends on one known combination."""
import numpy as np
import pytest

from analysis.collapse import analyse, verdict


def synthetic(alpha, rng, err=0.01):
    runs = []
    for eta, k in [(10, 1e4), (30, 1e4), (50, 1e4), (10, 1e5), (30, 1e5), (50, 1e5), (30, 3e4), (30, 9e4), (10, 1e3)]:
        x = eta / k ** alpha
        mu = 0.3 + 0.5 * np.tanh(x / (30 / 1e4 ** alpha)) + rng.normal(0, err)
        runs.append({'params': {'eta': eta, 'kappa': k, 'I': 0.1}, 'mu_star': {'mean': mu, 'err': err, 'syy': {'mean': 1.0, 'err': 0.01}},
                     'steady': {'nu': {'mean': 0.7, 'err': 0.001, 'err_converged': True}}})
    return runs


def test_the_collapse_finds_the_exponent_and_falsifies_the_wrong_candidate():
    rng = np.random.default_rng(4)
    res = analyse(synthetic(0.5, rng))[0.1]      # mu* a function of eta^2 / kappa: the adhesion energy
    assert abs(res['alpha'] - 0.5) < 0.15
    assert verdict('energy', res) == 'collapses' and verdict('range', res) == 'fails' and verdict('eta', res) == 'untested'
    res = analyse(synthetic(1.0, rng))[0.1]      # a function of eta / kappa: the range of the attraction
    assert abs(res['alpha'] - 1.0) < 0.15 and verdict('range', res) == 'collapses' and verdict('energy', res) == 'fails'


def test_an_incline_layer_stiffer_than_the_law_maps_to_a_smaller_cohesion_and_the_law_interpolates_in_eta():
    from analysis.figures import equivalent_eta, law_at
    # eta / kappa^alpha kept: a layer at 10 x the law's stiffness has the law's cohesion eta 10^-alpha
    assert equivalent_eta([30.0], [1e5], 1e4, 0.39)[0] == pytest.approx(30 * 10 ** -0.39, rel=1e-12)
    assert equivalent_eta([30.0], [1e4], 1e4, 0.39)[0] == 30.0
    table = {(1e4, 0.0): {'mu_s': 0.26, 'b': 1.7}, (1e4, 10.0): {'mu_s': 0.53, 'b': 1.6}, (1e5, 10.0): {'mu_s': 9, 'b': 9}}
    mu = law_at(table, 1e4, np.array([0.1, 0.1, 0.1]), np.array([5.0, 10.0, 11.0]))
    assert mu[0] == pytest.approx(0.395 + 0.165, rel=1e-12) and mu[1] == pytest.approx(0.69) and np.isnan(mu[2])


def test_the_exponent_for_the_incline_comes_from_the_i_with_enough_points_only():
    from analysis.figures import collapse_alpha
    rng = np.random.default_rng(5)
    at_01 = synthetic(0.5, rng)
    other = synthetic(1.0, rng)
    # 3 points at two stiffnesses (10/1e4, 10/1e5, 30/1e4): a curve through them fits any alpha
    at_02 = [dict(r, params=dict(r['params'], I=0.2)) for r in (other[0], other[3], other[1])]
    assert 0.2 in analyse(at_02)
    assert abs(collapse_alpha(at_01 + at_02) - 0.5) < 0.15
    assert collapse_alpha(at_02) is None and collapse_alpha(at_02, min_points=3) is not None


def test_the_fitted_power_is_put_to_the_pair_test_and_fails_where_mu_is_no_function_of_one_power():
    from analysis.collapse import POWER
    rng = np.random.default_rng(5)
    res = analyse(synthetic(0.5, rng))[0.1]  # a function of eta / kappa^0.5: the fitted power passes its pairs
    assert res[POWER]['pairs'] and verdict(POWER, res) == 'collapses'
    # a rise with eta on top of a function of eta / kappa^0.5 (as eta = 70 sits above the collapse of eta <= 50): the
    # fitted power absorbs part of it and a pair with the same eta / kappa^alpha, eta 3x apart, tells (corrected along
    # the local slope, which absorbs some of the rise too: 0.004 per unit eta no longer shows, 0.006 does)
    runs = synthetic(0.5, rng)
    for r in runs:
        r['mu_star']['mean'] += 0.008 * r['params']['eta']
    res = analyse(runs)[0.1]
    assert abs(res['alpha'] - 0.5) > 0.1 and verdict(POWER, res) == 'fails', res[POWER]


def test_kappa_slopes_recover_the_power_of_kappa_and_skip_stiffnesses_too_close():
    """mu* = 0.5 (kappa/1e4)^-0.2 at eta = 30 and ^-0.05 at eta = 10: the slopes between stiffnesses 2.5x or more
    apart are -0.2 and -0.05, with the errors of the two points propagated; 9e4 next to 1e5 is skipped."""
    from analysis.collapse import kappa_slopes
    pts = [(30.0, k, 0.5 * (k / 1e4) ** -0.2, 0.01) for k in (1e4, 9e4, 1e5, 1e6)]
    pts += [(10.0, k, 0.4 * (k / 1e4) ** -0.05, 0.004) for k in (1e4, 1e5)]
    rows = kappa_slopes(pts)
    assert [(r['eta'], r['from'], r['to']) for r in rows] == [(10, 1e4, 1e5), (30, 1e4, 9e4), (30, 9e4, 1e6)]
    assert [round(r['slope'], 12) for r in rows] == [-0.05, -0.2, -0.2]
    m1, m2 = 0.4, 0.4 * 10 ** -0.05
    assert abs(rows[0]['err'] - np.hypot(0.004 / m1, 0.004 / m2) / np.log(10)) < 1e-12


def test_kappa_slopes_figure_draws_the_slopes_of_the_synthetic_points(tmp_path):
    """One panel at I = 0.1 from the synthetic points (three stiffness pairs), written as png and pdf; none without
    two stiffnesses far enough apart."""
    from analysis.collapse import kappa_slopes_figure
    path = kappa_slopes_figure(synthetic(0.5, np.random.default_rng(2)), tmp_path)
    assert path == tmp_path / 'kappa_slopes.png' and path.stat().st_size > 1000 and (tmp_path / 'kappa_slopes.pdf').exists()
    one_kappa = [r for r in synthetic(0.5, np.random.default_rng(2)) if r['params']['kappa'] == 1e4]
    assert kappa_slopes_figure(one_kappa, tmp_path / 'none') is None


def test_the_pair_correction_follows_the_local_slope_of_a_curved_collapse():
    """On mu* = 0.3 + 0.5 tanh(x / x0) the slope d mu*/d ln x at x0 is 0.5 x0 / x0 / cosh^2(1) = 0.21, while the mean
    slope over x0/30 .. 30 x0 is a third of it: a pair's correction must take the local one (issue 37)."""
    from analysis.collapse import local_slope, slope
    x0 = 1e-3
    pts = [(x, 1.0, 0.3 + 0.5 * np.tanh(x / x0), 0.005) for x in x0 * np.logspace(-1.5, 1.5, 13)]
    f = lambda eta, kappa: eta / kappa  # noqa: E731
    true = 0.5 / np.cosh(1.0) ** 2
    assert local_slope(pts, f, x0) == pytest.approx(true, rel=0.2)
    assert slope(pts, f) < 0.7 * true
