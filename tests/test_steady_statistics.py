"""Steady-state statistics on synthetic series with known answers."""
import numpy as np
import pytest

from common.steady import mean_and_error, steady_window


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
    from common.steady import error_converged
    rng = np.random.default_rng(11)
    assert error_converged(ar1(2 ** 15, 0.5, 1.0, rng))          # correlation time ~3 records
    assert not error_converged(ar1(256, 0.995, 1.0, rng))        # ~400 records: window too short


def test_adaptive_stop_happens_once_the_error_reaches_the_target_and_the_estimate_is_within_it():
    """Synthetic stresses: sigma_yy = 1 + AR(1) noise, sigma_xy = -(0.3 sigma_yy + AR(1) noise), correlation
    time ~20 records (integrated: 39). Stopping at the first record where target_reached says so: mu* is within 2 targets
    of 0.3 in >= 90 % of runs, and no run stops before the theoretical error of its window is below
    1.5 targets."""
    from common.steady import target_reached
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


def test_mser_finds_the_end_of_an_exponential_transient_and_keeps_a_stationary_series():
    """A decay exp(-i/tau) of 5 noise amplitudes on AR(1) noise: MSER cuts within a few tau of where the
    bias falls below the noise of the mean; a stationary series loses under 10 % of its records (median)."""
    from common.steady import mser_truncation
    rng = np.random.default_rng(5)
    cuts, stationary = [], []
    for _ in range(40):
        x = ar1(20000, 0.9, 1.0, rng)
        sd = 1 / np.sqrt(1 - 0.9 ** 2)
        tau = 1000
        cuts.append(mser_truncation(x + 5 * sd * np.exp(-np.arange(len(x)) / tau)))
        stationary.append(mser_truncation(x))
    # bias at the cut, in noise amplitudes: the cut is neither too early (bias left) nor far too late
    assert 1 * 1000 < np.median(cuts) < 6 * 1000, np.median(cuts)
    assert np.median(stationary) < 0.1 * 20000, np.median(stationary)


def test_transient_end_is_the_latest_signal_and_at_least_the_minimum():
    from common.steady import transient_end
    rng = np.random.default_rng(2)
    strain = np.arange(10000) * 0.01
    flat = rng.normal(0, 1, 10000)
    slow = rng.normal(0, 1, 10000) + 10 * np.exp(-strain / 5)  # nu dilating over ~5 strain units
    start, each = transient_end(strain, {'flat': flat, 'slow': slow}, min_strain=1.0)
    assert each['slow'] > 10 and start == each['slow'] and start >= 1.0
    start, _ = transient_end(strain, {'flat': flat}, min_strain=3.0)
    assert start >= 3.0


def test_drift_flags_a_trend_and_not_stationary_noise():
    from common.steady import drift
    rng = np.random.default_rng(4)
    z = [drift(ar1(8192, 0.8, 1.0, rng)) for _ in range(100)]
    assert np.mean(np.abs(z) > 3) < 0.05  # false alarms, at most a few per cent
    trend = ar1(8192, 0.8, 1.0, rng) + np.linspace(0, 2, 8192)  # 2 noise sd of trend over the window
    assert drift(trend) > 3


def test_relative_target_stops_later_for_a_tighter_target_and_never_inside_the_transient():
    """The plane-shear stop over the data's window: a transient in sigma_yy (the dilation of a cohesive
    sample) is cut off, down to the order of the error of the mean, and a 1 % target takes about 4 times the
    records of 2 %."""
    from common.steady import shear_target_reached
    from scipy.signal import lfilter
    rng = np.random.default_rng(8)
    n = 60000
    strain = np.arange(n + 1) * 0.01
    a, b, c = (lfilter([1.0], [1.0, -0.9], rng.normal(0, sd, n + 1)) for sd in (0.03, 0.1, 0.03))
    syy = 1 + a + 0.5 * np.exp(-strain / 3)
    sxy = -(1.0 * syy + b)  # mu* = 1
    t = strain / 0.1
    series = {'strain': strain, 'time': t, 'nu': 0.6 + c,
              'int_syy': np.concatenate([[0], np.cumsum(syy[1:] * np.diff(t))]),
              'int_sxy': np.concatenate([[0], np.cumsum(sxy[1:] * np.diff(t))])}
    stops = {}
    for rel in (0.02, 0.01):
        for end in range(500, n + 1, 100):
            ok, f, start = shear_target_reached({k: v[:end + 1] for k, v in series.items()}, 1.0, 0.0, rel,
                                                 min_window=2.0)
            if ok:
                stops[rel] = end
                break
        # what is left of the transient in the window's mean sigma_yy is of the order of that mean's error:
        # MSER trades bias for variance (measured here: 1.7 errors at the 2 % stop)
        left = np.mean(0.5 * np.exp(-strain[(strain >= start) & (strain <= strain[end])] / 3))
        assert ok and left < 2 * f['syy']['err'], (rel, start, left, f['syy']['err'])
        assert abs(f['mean'] - 1.0) < 3 * rel
    assert 2.5 < stops[0.01] / stops[0.02] < 6, stops


def test_independent_samples_match_ar1_inefficiency():
    """AR(1) with phi = 0.9 holds n (1 - phi)/(1 + phi) independent samples: 1/19 of its length (the block error's
    25 % scatter, squared, bounds the estimate to a factor ~1.6)."""
    from common.steady import independent_samples
    rng = np.random.default_rng(11)
    n = 2 ** 16
    assert independent_samples(ar1(n, 0.9, 1.0, rng)) == pytest.approx(n / 19, rel=0.4)
    assert independent_samples(rng.normal(0, 1, n)) == pytest.approx(n, rel=0.3)


def test_adaptive_stop_averages_over_at_least_the_minimum_window():
    """A loose target that 2 strain units of noise already meet: the stop waits for min_window strain units of
    steady window (10 by default), and stops as soon as it has them."""
    from common.steady import MIN_WINDOW_STRAIN, shear_target_reached
    rng = np.random.default_rng(5)
    n = 3000
    strain = np.arange(n + 1) * 0.01
    syy = 1 + 0.01 * rng.normal(0, 1, n + 1)
    sxy = -(0.5 * syy + 0.01 * rng.normal(0, 1, n + 1))
    t = strain / 0.1
    series = {'strain': strain, 'time': t, 'nu': 0.8 + 0.001 * rng.normal(0, 1, n + 1),
              'int_syy': np.concatenate([[0], np.cumsum(syy[1:] * np.diff(t))]),
              'int_sxy': np.concatenate([[0], np.cumsum(sxy[1:] * np.diff(t))])}

    def first_stop(**kw):
        for end in range(100, n + 1, 50):
            ok, f, start = shear_target_reached({k: v[:end + 1] for k, v in series.items()}, 1.0, 0.05, **kw)
            if ok:
                return strain[end] - start
        return None

    assert MIN_WINDOW_STRAIN == 10.0
    assert 10.0 <= first_stop() < 10.6
    assert 2.0 <= first_stop(min_window=2.0) < 2.6


def test_adaptive_stop_waits_while_the_normal_stress_is_off_the_imposed_pressure():
    """A window steady in every signal but with sigma_yy 6 % above P (a height rule still dilating the cell, seen at
    kappa = 1e7): the law would call it not steady, so the stop does not end the run there; the same noise at P
    stops it."""
    from common.steady import shear_target_reached
    rng = np.random.default_rng(5)
    n = 3000
    strain = np.arange(n + 1) * 0.01
    t = strain / 0.1
    noise_yy, noise_xy, noise_nu = (rng.normal(0, 1, n + 1) for _ in range(3))

    def series(level):  # the same fluctuations, scaled to the level
        syy = level * (1 + 0.01 * noise_yy)
        sxy = -level * (0.5 * (1 + 0.01 * noise_yy) + 0.01 * noise_xy)
        return {'strain': strain, 'time': t, 'nu': 0.8 + 0.001 * noise_nu,
                'int_syy': np.concatenate([[0], np.cumsum(syy[1:] * np.diff(t))]),
                'int_sxy': np.concatenate([[0], np.cumsum(sxy[1:] * np.diff(t))])}
    assert shear_target_reached(series(1.0), 1.0, 0.05)[0]
    reached, f, _ = shear_target_reached(series(1.06), 1.0, 0.05)
    assert not reached and abs(f['mean'] - 0.5) < 0.01 and abs(f['syy']['mean'] - 1.06) < 0.005
