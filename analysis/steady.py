"""Steady-state statistics of a time series: discard the transient, mean +- error by block averaging.

The error is Flyvbjerg & Petersen's (J. Chem. Phys. 91, 461, 1989): average neighbouring pairs
repeatedly; the naive standard error of the blocked series grows with the block size until blocks
are longer than the correlation time, then levels off. We take the largest value over the levels that
keep at least MIN_BLOCKS blocks, which is the plateau (or a slight overestimate of it).
"""
import numpy as np

MIN_BLOCKS = 16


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


def error_plateau(x, growth=1.1):
    """Whether the blocking error has stopped growing: the last level's error is at most `growth` times
    the previous level's (blocks twice shorter). Looser than error_converged, and the stopping rule's test."""
    levels = blocking_levels(x)
    return len(levels) >= 3 and levels[-1][1] <= growth * levels[-2][1]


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
