"""Steady-state statistics of a time series: discard the transient, mean +- error by block averaging.

The error is Flyvbjerg & Petersen's (J. Chem. Phys. 91, 461, 1989): average neighbouring pairs
repeatedly; the naive standard error of the blocked series grows with the block size until blocks
are longer than the correlation time, then levels off. We take the largest value over the levels that
keep at least MIN_BLOCKS blocks, which is the plateau (or a slight overestimate of it).
"""
import numpy as np

MIN_BLOCKS = 16
# The adaptive stop averages over at least MIN_WINDOW_STRAIN and over at least MIN_INDEPENDENT independent samples
# (independent_samples). With 2 strain units, the error of a few blocks is itself uncertain by ~20 %, and a stop
# on the first estimate below the target favours low fluctuations (issue 37: eta = 0, I = 0.05 stopped after 2.7
# strain units, 3 sigma from LAMMPS). The committed runs' correlation strain of mu* is 0.05-0.2 (0.5 at eta = 70,
# I = 0.01): 10 strain units hold >= 10 independent samples everywhere (docs/averaging_rule.md).
MIN_WINDOW_STRAIN = 10.0
MIN_INDEPENDENT = 8


def steady_window(strain, transient_strain):
    """Indices of the records at strain >= transient_strain (the transient is discarded by strain)."""
    strain = np.asarray(strain)
    return np.nonzero(strain >= transient_strain)[0]


def blocking_levels(x):
    """(block length, standard error of the mean) at each pairwise blocking level."""
    x = np.asarray(x, dtype=float)
    out, length = [], 1
    while len(x) >= MIN_BLOCKS:
        out.append((length, float(np.std(x, ddof=1) / np.sqrt(len(x)))))
        n = len(x) // 2
        x = 0.5 * (x[0:2 * n:2] + x[1:2 * n:2])
        length *= 2
    return out


def mean_and_error(x):
    """Mean of x and its error (block averaging). NaN error when x has fewer than MIN_BLOCKS points."""
    x = np.asarray(x, dtype=float)
    if len(x) == 0:
        return float('nan'), float('nan')
    levels = blocking_levels(x)
    err = max(e for _, e in levels) if levels else float('nan')
    return float(np.mean(x)), err


def error_converged(x):
    """Whether the blocking error has levelled off: the last level's error exceeds the one at 16 times
    shorter blocks by less than twice its own statistical uncertainty, 1/sqrt(2 (blocks - 1)). If not,
    the window is shorter than a few correlation times and the error is a lower bound."""
    levels = blocking_levels(x)
    if len(levels) < 5:
        return False
    blocks = len(x) // levels[-1][0]
    return levels[-1][1] <= levels[-5][1] * (1 + 2 / np.sqrt(2 * (blocks - 1)))


def summarize(series, window, columns):
    """{column: {'mean', 'err', 'err_converged'}} over the records in window."""
    out = {}
    for c in columns:
        x = np.asarray(series[c])[window]
        m, e = mean_and_error(x)
        out[c] = {'mean': m, 'err': e, 'err_converged': bool(error_converged(x))}
    return out


def interval_means(time, integral):
    """Exact mean of a quantity over each interval between records, from its running time integral."""
    time, integral = np.asarray(time, dtype=float), np.asarray(integral, dtype=float)
    return np.diff(integral) / np.diff(time)


def friction_from_stress(time, int_sxy, int_syy, window):
    """mu* = -<sigma_xy>/<sigma_yy> over the window, from the exactly time-averaged stresses, with its error:
    block averaging of the ratio's linearisation -sigma_xy - mu* sigma_yy over the intervals between
    records, divided by <sigma_yy> (the delta method with the strong positive correlation of the two
    stresses kept; ignoring it overestimates the error 1.2-2.5 times on our runs)."""
    w = np.asarray(window)
    sxy = interval_means(np.asarray(time)[w], np.asarray(int_sxy)[w])
    syy = interval_means(np.asarray(time)[w], np.asarray(int_syy)[w])
    (mxy, exy), (myy, eyy) = mean_and_error(sxy), mean_and_error(syy)
    mu = -mxy / myy
    _, err = mean_and_error(-sxy - mu * syy)
    return {'mean': float(mu), 'err': float(err / abs(myy)),
            'sxy': {'mean': mxy, 'err': exy}, 'syy': {'mean': myy, 'err': eyy}}


def independent_samples(x):
    """How many independent samples x holds: its length times (naive error / block-averaging error)^2, the
    length over the statistical inefficiency. NaN for a series too short to block."""
    levels = blocking_levels(x)
    if not levels or levels[0][1] == 0:
        return float('nan')
    return len(x) * (levels[0][1] / max(e for _, e in levels)) ** 2


def error_plateau(x, growth=1.1):
    """Whether the blocking error has stopped growing: the last level's error is at most `growth` times
    the previous level's (blocks twice shorter). Looser than error_converged, and the stopping rule's test."""
    levels = blocking_levels(x)
    return len(levels) >= 3 and levels[-1][1] <= growth * levels[-2][1]


def mser_truncation(x, batch=10):
    """Where the initial transient of x ends: MSER (White, Simulation 69, 323, 1997; Hoad et al., J. Oper.
    Res. Soc. 61, 1389, 2010) on means of `batch` records: the truncation d minimising the squared standard
    error of the remaining mean, sum_(i>=d) (y_i - mean_d)^2 / (n - d)^2, over d in the first half. A
    transient raises the variance of what it is left in more than it lowers the number of points.
    Returns the index of the first record kept (0 for a series too short to judge)."""
    x = np.asarray(x, dtype=float)
    n = len(x) // batch
    if n < 4:
        return 0
    y = x[:n * batch].reshape(n, batch).mean(axis=1)
    s1, s2 = np.cumsum(y[::-1])[::-1], np.cumsum((y * y)[::-1])[::-1]  # suffix sums
    m = np.arange(n, 0, -1, dtype=float)
    stat = (s2 - s1 * s1 / m) / (m * m)
    return int(np.argmin(stat[:n // 2 + 1])) * batch


def transient_end(strain, signals, min_strain=0.0, batch=10):
    """Strain where the steady state starts: the latest MSER truncation over the signals (e.g. sigma_xy,
    sigma_yy, nu per record), and at least min_strain. Returns (strain, {signal: its own truncation strain})."""
    strain = np.asarray(strain, dtype=float)
    start = np.nonzero(strain >= min_strain)[0]
    if len(start) == 0:
        return float(min_strain), {}
    i0 = start[0]
    each = {k: float(strain[i0 + mser_truncation(np.asarray(v)[i0:], batch)]) for k, v in signals.items()}
    return max([float(min_strain), *each.values()]), each


def drift(x):
    """Difference of the means of the second and first halves of x in units of its combined block error
    (|z| > 3: x drifts over the window). NaN for a series too short to block."""
    x = np.asarray(x, dtype=float)
    (m1, e1), (m2, e2) = mean_and_error(x[:len(x) // 2]), mean_and_error(x[len(x) // 2:])
    return float((m2 - m1) / np.hypot(e1, e2)) if np.isfinite(e1 + e2) and e1 + e2 > 0 else float('nan')


def target_reached(time, int_sxy, int_syy, window, target):
    """Adaptive run length: whether mu* over the window is known to +-target. The run may stop when the
    error of mu* (friction_from_stress) is at most target and the blocking errors of both stresses have
    stopped growing with the block length (error_plateau), so that the error is not an underestimate
    from a window shorter than the correlation time. On AR(1) stresses (tests) it stops at 1.3 times
    the theoretical shortest window, with mu* within 2 targets in 39 of 40 runs.
    Returns (reached, friction_from_stress result or None)."""
    w = np.asarray(window)
    if len(w) < 4 * MIN_BLOCKS + 1:
        return False, None
    f = friction_from_stress(time, int_sxy, int_syy, w)
    sxy = interval_means(np.asarray(time)[w], np.asarray(int_sxy)[w])
    syy = interval_means(np.asarray(time)[w], np.asarray(int_syy)[w])
    return bool(f['err'] <= target and error_plateau(sxy) and error_plateau(syy)), f


def shear_steady_window(series, min_strain):
    """The steady window of a plane-shear series (dict of arrays): the records after the data's transient
    (transient_end over the interval means of sigma_xy and sigma_yy and the record's nu), at least min_strain.
    Returns (indices, transient strain, {signal: its own truncation strain})."""
    t, strain = np.asarray(series['time']), np.asarray(series['strain'])
    signals = {'sxy': np.concatenate([[np.nan], interval_means(t, series['int_sxy'])]),
               'syy': np.concatenate([[np.nan], interval_means(t, series['int_syy'])]),
               'nu': np.asarray(series['nu'])}
    first = 1 if len(strain) > 1 else 0  # record 0 has no interval before it
    signals = {k: v[first:] for k, v in signals.items()}
    start, each = transient_end(strain[first:], signals, min_strain)
    return steady_window(strain, start), start, each


STOP_DRIFT_Z = 2.0  # the adaptive stop waits while the halves of the window differ by more (window_drift)
PRESSURE_TOLERANCE = 0.03  # steady: |<sigma_yy>/P - 1| within this or 3 errors (analysis.law's rule; the stop waits)


def pressure_balanced(syy_over_P, err, tolerance=PRESSURE_TOLERANCE):
    """Whether the window's mean sigma_yy (in units of P, with its error) matches the imposed pressure: the height
    has stopped moving on average."""
    return abs(syy_over_P - 1.0) <= max(tolerance, 3 * err)


def window_drift(series, window, mu=None):
    """drift (z) over the window of the linearised mu* (-sigma_xy - mu* sigma_yy, interval means), of sigma_yy
    (interval means) and of nu (records): what MSER leaves of a transient shows as a difference of the halves."""
    w = np.asarray(window)
    t = np.asarray(series['time'])[w]
    sxy, syy = interval_means(t, np.asarray(series['int_sxy'])[w]), interval_means(t, np.asarray(series['int_syy'])[w])
    mu = -np.mean(sxy) / np.mean(syy) if mu is None else mu
    return {'mu_star': drift(-sxy - mu * syy), 'syy': drift(syy), 'nu': drift(np.asarray(series['nu'])[w])}


def shear_target_reached(series, min_strain, target, rel_target=0.0, min_window=MIN_WINDOW_STRAIN,
                         min_independent=MIN_INDEPENDENT):
    """The adaptive stop of plane shear: over the data's steady window (shear_steady_window), spanning at
    least min_window strain units and min_independent independent samples of the linearised mu*
    (independent_samples), mu* is known to +-max(target, rel_target |mu*|) (target_reached) and no signal
    drifts over the window by more than STOP_DRIFT_Z (MSER trades bias for variance: it leaves a bias of
    the order of the error, which the drift bounds) and the window's sigma_yy is balanced (pressure_balanced:
    series in units of P), the steady rule the law applies. Returns (reached, friction_from_stress result or None,
    transient strain)."""
    w, start, _ = shear_steady_window(series, min_strain)
    if len(w) < 2 or series['strain'][w[-1]] - series['strain'][w[0]] < min_window - 1e-9:
        return False, None, start
    _, f = target_reached(series['time'], series['int_sxy'], series['int_syy'], w, target)
    if f is None:
        return False, None, start
    reached, f = target_reached(series['time'], series['int_sxy'], series['int_syy'], w,
                                max(target, rel_target * abs(f['mean'])))
    if reached:
        reached = pressure_balanced(f['syy']['mean'], f['syy']['err'])
    if reached:
        z = window_drift(series, w, f['mean'])
        reached = all(abs(v) <= STOP_DRIFT_Z for v in z.values() if np.isfinite(v))
    if reached and min_independent > 0:
        t = np.asarray(series['time'])[w]
        sxy = interval_means(t, np.asarray(series['int_sxy'])[w])
        syy = interval_means(t, np.asarray(series['int_syy'])[w])
        reached = independent_samples(-sxy - f['mean'] * syy) >= min_independent
    return reached, f, start
