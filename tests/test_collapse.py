"""The collapse test (analysis.collapse) on synthetic points whose mu* depends on one known combination."""
import numpy as np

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
