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


def test_adaptive_stop_happens_once_the_error_reaches_the_target_and_the_estimate_is_within_it():
    """Synthetic stresses: sigma_yy = 1 + AR(1) noise, sigma_xy = -(0.3 sigma_yy + AR(1) noise), correlation
    time ~20 records (integrated: 39). Stopping at the first record where target_reached says so: mu* is within 2 targets
    of 0.3 in >= 90 % of runs, and no run stops before the theoretical error of its window is below
    1.5 targets."""
    from analysis.steady import target_reached
    rng = np.random.default_rng(11)
    from scipy.signal import lfilter
    phi, sigma, target = 0.95, 0.02, 0.005
    inside, too_early, stops = 0, 0, []
    trials = 40
    for _ in range(trials):
        n = 40000
        a, b = (lfilter([1.0], [1.0, -phi], rng.normal(0, sigma, n)) for _ in range(2))  # AR(1)
        syy = 1 + a
        sxy = -(0.3 * syy + b)
        time = np.arange(n + 1, dtype=float)
        int_syy, int_sxy = np.concatenate([[0], np.cumsum(syy)]), np.concatenate([[0], np.cumsum(sxy)])
        for end in range(1000, n + 1, 500):  # a check every 500 records, like a check at each checkpoint
            ok, f = target_reached(time[:end + 1], int_sxy[:end + 1], int_syy[:end + 1], np.arange(end + 1), target)
            if ok:
                break
        assert ok, 'never reached the target'
        stops.append(end)
        inside += abs(f['mean'] - 0.3) < 2 * target
        # theoretical error of mu* over `end` records: the xy noise b dominates (AR(1) variance of the mean)
        var_b = sigma ** 2 / (1 - phi ** 2)
        true_err = np.sqrt(var_b / end * (1 + phi) / (1 - phi))
        too_early += true_err > 1.5 * target
    assert inside / trials >= 0.9
    assert too_early == 0
    # and not wastefully late: the theoretical window for the target is 6400 records
    assert np.median(stops) < 2 * 6400
