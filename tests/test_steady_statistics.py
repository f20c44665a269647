"""Steady-state statistics on synthetic series with known answers."""
import numpy as np
import pytest

from analysis.steady import mean_and_error, steady_window


def ar1(n, phi, sigma, rng):
    x = np.empty(n)
    x[0] = rng.normal(0, sigma / np.sqrt(1 - phi ** 2))
    noise = rng.normal(0, sigma, n)
    for i in range(1, n):
        x[i] = phi * x[i - 1] + noise[i]
    return x


def test_block_error_matches_ar1_theory():
    # AR(1): var of the mean = var(x)/n * (1 + phi)/(1 - phi); check the estimate to 25 % (one series
    # of 2^16 points with correlation time ~20 gives ~10 % scatter on the error)
    rng = np.random.default_rng(3)
    n, phi, sigma = 2 ** 16, 0.9, 1.0
    x = 5.0 + ar1(n, phi, sigma, rng)
    var_x = sigma ** 2 / (1 - phi ** 2)
    expected = np.sqrt(var_x / n * (1 + phi) / (1 - phi))
    mean, err = mean_and_error(x)
    assert err == pytest.approx(expected, rel=0.25)
    naive = np.std(x, ddof=1) / np.sqrt(n)
    assert err > 3 * naive  # the correlated error is much larger than the naive one


def test_block_error_covers_true_mean_at_expected_rate():
    # over many independent series the true mean lies within one error bar ~68 % of the time
    rng = np.random.default_rng(7)
    inside = 0
    trials = 200
    for _ in range(trials):
        m, e = mean_and_error(ar1(4096, 0.8, 1.0, rng))
        inside += abs(m) < e
    assert 0.55 < inside / trials < 0.85


def test_steady_window_discards_transient_by_strain():
    strain = np.linspace(0, 10, 101)
    w = steady_window(strain, 2.0)
    assert strain[w[0]] == pytest.approx(2.0) and len(w) == 81


def test_blocking_reports_unconverged_error_for_too_short_window():
    from analysis.steady import error_converged
    rng = np.random.default_rng(11)
    assert error_converged(ar1(2 ** 15, 0.5, 1.0, rng))          # correlation time ~3 records
    assert not error_converged(ar1(256, 0.995, 1.0, rng))        # ~400 records: window too short
