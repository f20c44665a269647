"""The incline profile analysis on synthetic profiles with known answers."""
import numpy as np

from common.incline_profiles import bagnold_exponent, bulk_mask, plug_thickness, regime

Y = np.arange(30) + 0.5  # layer middles, surface at 25
SURFACE = 25.0
NU = np.where(Y < SURFACE - 1, 0.7, np.where(Y < SURFACE, 0.5, 0.0))  # a dilute skin in the top layer


def test_bagnold_profile_fits_exponent_three_halves_and_has_no_plug():
    v = np.where(Y < SURFACE, 4.0 - 0.03 * np.clip(SURFACE - Y, 0, None) ** 1.5, 4.0)
    rate = np.gradient(v, 1.0)
    assert abs(bagnold_exponent(Y, v, SURFACE, (Y > 3) & (Y < SURFACE)) - 1.5) < 1e-3
    assert plug_thickness(Y, rate, NU, SURFACE) == 0.0


def test_rigid_top_of_the_layer_is_measured_as_plug():
    # sheared below y = 18, a rigid block from 18 to the top of the dense layer (24): plug 6 d
    rate = np.where(Y < 18, 0.5 - 0.01 * Y, 0.0)
    rate[Y > SURFACE - 1] = 0.3  # the skin's meaningless shear rate is ignored
    assert plug_thickness(Y, rate, NU, SURFACE) == 6.0


def test_regime_from_the_mean_acceleration():
    t = np.linspace(0, 100, 201)
    g_sin = 0.5
    rest = np.full_like(t, 1.0)
    assert regime(t, 3 + 0.1 * np.sin(t), rest, g_sin) == 'steady'
    assert regime(t, 3 + 0.03 * g_sin * t, rest, g_sin) == 'accelerating'
    assert regime(t, 3 - 0.03 * g_sin * t, rest, g_sin) == 'decelerating'
    assert regime(t, np.zeros_like(t), np.full_like(t, 1e-8), g_sin) == 'stopped'
    assert bulk_mask(Y, SURFACE).sum() == 19  # 3 d away from the base and from the surface


def test_stop_rule_counts_a_slow_creep_after_arrest_as_stopped():
    from common.incline_profiles import STOP_RECORDS, stopped_at
    t = np.arange(400) * 0.5
    u = np.where(t < 100, 5.0, 5.0 * np.exp(-(t - 100)))  # arrest at t = 100 ...
    u = np.maximum(u, 0.02 * np.exp(-(t - 100) / 200))    # ... then a creep at 0.4 % of the flow, decaying slowly
    k = 0.5 * u ** 2                                      # above the rest energy throughout the creep
    i = stopped_at(t, u, k, transient=10)
    assert i is not None and 100 < t[i] <= 100 + 0.5 * (STOP_RECORDS + 12)
    assert stopped_at(t, np.full_like(t, 3.0), np.full_like(t, 4.5), transient=10) is None  # a steady flow
