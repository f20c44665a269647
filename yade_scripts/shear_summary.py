"""A plane-shear run's summary from its records: the steady window, mu* from the time-averaged stresses, the steady
means of the other signals, the velocity profile and its homogeneity."""
import math

import numpy as np

from common.homogeneity import homogeneity
from common.steady import friction_from_stress, shear_steady_window, summarize, window_drift
from shear_recorder import COLUMNS

STEADY_COLUMNS = ['mu_star', 'nu', 'sxx', 'syy', 'sxy', 'syx', 'I_measured', 'z', 'z_no_rattlers', 'rattler_fraction',
                  'attractive_fraction', 'H', 'kinetic_energy', 'mean_overlap', 'max_overlap']


def profile_summary(profiles):
    """Mean normalised profile v_x/(gamma_dot H) against y/H and its fitted slope (1 = the imposed rate)."""
    if not profiles:
        return None
    y = np.array(profiles[0][1][0])
    v = np.nanmean(np.array([pv for _, (_, pv) in profiles]), axis=0)
    slope, intercept = np.polyfit(y, v, 1)
    return {'y_over_H': y.tolist(), 'vx_over_rate_H': v.tolist(), 'slope': float(slope),
            'max_residual': float(np.max(np.abs(v - (slope * y + intercept))))}


def time_mean_stress(series, window):
    """Exact time averages over the steady window from the stress integrated at every step."""
    if len(window) < 2:
        return None
    i, j = window[0], window[-1]
    dt = series['time'][j] - series['time'][i]
    return {k: float((series['int_' + k][j] - series['int_' + k][i]) / dt) for k in ('sxx', 'syy', 'sxy', 'syx')}


def steady_summary(rows, profiles, layers, transient_strain, rate, m=1.0):
    """The summary's physics: {'steady', 'steady_window', 'velocity_profile', 'homogeneity', 'stress_time_mean',
    'mu_star', 'I_from_mean_stress'} from the records (rows) and the velocity profiles (strain, (y/H, v))."""
    series = {c: np.array([r[k] for r in rows]) for k, c in enumerate(COLUMNS)}
    window, transient, transients = shear_steady_window(series, transient_strain)
    mu_star = friction_from_stress(series['time'], series['int_sxy'], series['int_syy'], window)
    profile_strain = np.array([s for s, _ in profiles])
    profile_values = np.array([v for _, (_, v) in profiles])
    heights = [(j + 0.5) / layers for j in range(layers)]
    out = {
        'steady': summarize(series, window, STEADY_COLUMNS),
        'steady_window': {'from_strain': transient, 'records': int(len(window)),
                          'transient': {'rule': 'MSER on 10-record means of sigma_xy, sigma_yy (interval means) and nu, '
                                                'the latest of the three, at least transient_strain',
                                        'min_strain': transient_strain, 'per_signal': transients},
                          # second half against first half of the window, in combined block errors (|z| > 3: a drift)
                          'drift_z': window_drift(series, window, mu_star['mean']),
                          'error': 'block averaging (Flyvbjerg-Petersen), largest level with >= 16 blocks'},
        'velocity_profile': profile_summary(profiles[np.searchsorted(profile_strain, transient):]),
        'homogeneity': homogeneity(profile_strain, profile_values, heights, transient) if len(profile_strain) else None,
        'stress_time_mean': time_mean_stress(series, window),
        # the law's mu*: ratio of the time-averaged stresses (the mean of the instantaneous ratio is biased,
        # and blows up with cohesion, where sigma_yy can come close to zero)
        'mu_star': mu_star,
    }
    # I from the mean pressure (the instantaneous sigma_yy of a cohesive sample can reach zero)
    if out['stress_time_mean']:
        out['I_from_mean_stress'] = rate * math.sqrt(m / out['stress_time_mean']['syy'])
    return out, transient
