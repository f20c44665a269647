"""Depth profiles of a flow down an incline, from layer sums accumulated over the steady window.

Layers of thickness `layer` above the top of the rough base; y is the height of a layer's middle.
Stress per layer (compression positive), time-averaged exactly (integrated every step by the C++
LayerStressIntegrator): each contact's f_2 (x) l_12 shared among the layers its branch crosses, plus
the kinetic part sum m v' (x) v' (v' relative to the layer's mean velocity), per unit area L * layer.
"""
import numpy as np


def profiles(sums, snapshots, stress, length, layer, theta_deg, bond, grain_mass=1.0, g=1.0, d=1.0,
             momentum_rate=None):
    """Time-averaged profiles: y, nu, v, sigma (xx, yy, xy), P, tau, mu*, shear rate, I, eta, the
    hydrostatic pressure from the weight above, and the stresses the momentum balance of the grains
    above each plane requires (P_balance, tau_balance), as a dict of arrays. sums: snapshot sums of disk
    area, mass, momentum; stress: time-averaged sxx, syy, sxy per layer; momentum_rate: d/dt of the
    (x, y) momentum above each layer's planes per unit length over the window (zero if None)."""
    area = length * layer * snapshots
    nu = sums['disk_area'] / area
    with np.errstate(invalid='ignore', divide='ignore'):
        v = sums['momentum_x'] / sums['mass']
        sxx, syy, sxy = (np.asarray(stress[k]) for k in ('sxx', 'syy', 'sxy'))
        P, tau = syy, -sxy  # flow along +x: tau > 0
        mu = tau / P
        rate = np.gradient(v, layer)
        I = rate * np.sqrt(grain_mass / P)
        eta = bond * grain_mass * g / (P * d)
    y = (np.arange(len(nu)) + 0.5) * layer
    # the weight (projected on the normal, per unit length) of the grains whose centre lies above a
    # plane, averaged over the planes in the layer: the layers above, plus the in-layer share
    mass_per_layer = sums['mass'] / snapshots
    above = np.cumsum(mass_per_layer[::-1])[::-1] - mass_per_layer + sums['mass_above_in_layer'] / snapshots
    hydro = above * g * np.cos(np.radians(theta_deg)) / length
    # the grains above a plane: d(p_x)/dt = W sin(theta) - tau L, d(p_y)/dt = P L - W cos(theta)
    rate_x, rate_y = (np.zeros(len(nu)), np.zeros(len(nu))) if momentum_rate is None else momentum_rate
    tau_balance = above * g * np.sin(np.radians(theta_deg)) / length - rate_x
    return {'y': y, 'nu': nu, 'v': v, 'sxx': sxx, 'syy': syy, 'sxy': sxy, 'P': P, 'tau': tau, 'mu_star': mu,
            'shear_rate': rate, 'I': I, 'eta': eta, 'P_hydrostatic': hydro, 'P_balance': hydro + rate_y,
            'tau_balance': tau_balance}


def bulk_friction(interval_stress, mask):
    """mu* = sum tau / sum P over the masked layers with its error, from the bulk sums averaged over each
    interval between snapshots: block averaging (Flyvbjerg-Petersen) of tau_i - mu* P_i, the ratio's
    linearisation, which keeps the strong correlation of tau and P. interval_stress: [(syy, sxy) per layer]."""
    from common.steady import mean_and_error
    P = np.array([np.sum(np.asarray(p)[mask]) for p, _ in interval_stress])
    tau = np.array([-np.sum(np.asarray(t)[mask]) for _, t in interval_stress])
    mu = np.mean(tau) / np.mean(P)
    _, err = mean_and_error(tau - mu * P)
    return float(mu), float(err / np.mean(P))


def surface_height(y, nu, fraction=0.5):
    """Height where the solid fraction falls below `fraction` of its bulk (median of the filled layers)."""
    filled = nu[nu > 0.05]
    bulk = np.median(filled) if len(filled) else 0.0
    above = np.nonzero(nu < fraction * bulk)[0]
    above = above[above > len(nu) // 4] if len(above) else above
    return float(y[above[0]] - 0.5 * (y[1] - y[0])) if len(above) else float(y[-1])


def bulk_mask(y, surface, base_margin=3.0, surface_margin=3.0):
    """Layers away from the base and from the free surface."""
    return (y > base_margin) & (y < surface - surface_margin)


def plug_thickness(y, rate, nu, surface, fraction=0.1, skin=0.9):
    """Thickness of the top of the dense layer sheared at less than `fraction` of the largest shear rate.
    The dense layer ends below the dilute skin at the free surface (layers under `skin` times the bulk solid
    fraction), whose shear rate is meaningless; from its top down to the first layer sheared faster."""
    inside = np.nonzero(y < surface)[0]
    if len(inside) == 0:
        return 0.0
    half = (y[1] - y[0]) / 2
    bulk_nu = np.median(nu[inside])
    top = inside[-1]
    while top > 0 and nu[top] < skin * bulk_nu:
        top -= 1
    top_rate = np.nanmax(rate[:top + 1])
    for j in range(top, -1, -1):
        if rate[j] >= fraction * top_rate:
            return float((y[top] + half) - (y[j] + half))
    return float(y[top] + half)


def bagnold_exponent(y, v, surface, mask):
    """Fit v_s - v(y) = C (h - y)^alpha over the masked layers, h the surface height and v_s the surface
    velocity (also fitted); Bagnold's profile has alpha = 3/2."""
    from scipy.optimize import curve_fit
    yy, vv = y[mask], v[mask]
    (vs, c, alpha), _ = curve_fit(lambda t, vs, c, a: vs - c * np.clip(surface - t, 1e-9, None) ** a, yy, vv,
                                  p0=(vv.max(), vv.max() / surface ** 1.5, 1.5), maxfev=20000)
    return float(alpha)


STOP_FRACTION = 0.01  # the flow has stopped below this fraction of its largest mean velocity after the transient
STOP_RECORDS = 20     # ... for this many records in a row
REST_ENERGY = 1e-6    # or at rest: kinetic energy per grain below this (m g d)
FLOW_VELOCITY = 0.1   # a layer whose mean velocity never exceeds this (sqrt(g d)) after the transient never flowed


class StopRule:
    """Whether the flow has stopped, record by record after `transient`: STOP_RECORDS records in a row where
    the grains are at rest (kinetic energy per grain < REST_ENERGY) or the mean velocity is below
    STOP_FRACTION of its largest value since `transient`. A cohesive layer can go on creeping slowly after
    its arrest (seen: U falling from 0.4 to 0.03 within one degree of a ramp, then decaying over six
    degrees); the creep is not counted as flow."""

    def __init__(self, transient):
        self.transient, self.u_max, self.run = transient, 0.0, 0

    def update(self, time, mean_velocity, kinetic_per_grain):
        if time <= self.transient:
            return False
        self.u_max = max(self.u_max, abs(mean_velocity))
        still = kinetic_per_grain < REST_ENERGY or abs(mean_velocity) < STOP_FRACTION * self.u_max
        self.run = self.run + 1 if still else 0
        return self.run >= STOP_RECORDS


def stopped_at(time, mean_velocity, kinetic_per_grain, transient):
    """Index of the record where StopRule first says stopped (None if never): for saved time series."""
    rule = StopRule(transient)
    for i, (t, u, k) in enumerate(zip(time, mean_velocity, kinetic_per_grain)):
        if rule.update(t, u, k):
            return i
    return None


def regime(time, mean_velocity, kinetic_per_grain, g_sin_theta, rest=1e-6, threshold=0.02):
    """'stopped' when the grains are at rest at the end (kinetic energy per grain below `rest` m g d);
    else from the mean acceleration a of the flow over the second half of the run (slope of a line fitted
    to the mean velocity): 'accelerating' if a > threshold g sin(theta), 'decelerating' if a < -threshold
    g sin(theta), else 'steady'. (A steady flow's weight is all taken by friction: a = 0.)"""
    time, u, k = (np.asarray(a, dtype=float) for a in (time, mean_velocity, kinetic_per_grain))
    tail = max(1, len(k) // 10)
    if np.all(k[-tail:] < rest):
        return 'stopped'
    late = time >= time[0] + 0.5 * (time[-1] - time[0])
    if np.count_nonzero(late) < 3 or g_sin_theta <= 0:
        return 'steady'
    a = np.polyfit(time[late], u[late], 1)[0]
    return 'accelerating' if a > threshold * g_sin_theta else 'decelerating' if a < -threshold * g_sin_theta else 'steady'
