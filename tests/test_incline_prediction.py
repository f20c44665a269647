"""The incline predicted from the shear law (analysis.incline_prediction) on a layer made from a known law: a layer
whose every depth obeys mu*(I, eta, kappa) = tan(theta) is predicted exactly (I, v, plug), and the stopping angle is
where the base's static friction equals the slope."""
import math

import numpy as np
import pytest

from analysis.closed_form import mu_model
from analysis.incline_prediction import boundary_reach, local_I, predicted_profile, stopping_angle

LAW = {'mu': {'params': [0.27, 1.4, -1.5, 0.004, 0.045, 0.06, 0.5, 0.4, 0.7, 1.0]}}


def layer(bo, theta, H=30, kn=2.8e5):
    y = np.arange(0.5, H, 1.0)
    P = 0.8 * 4 / math.pi * (H - y) * math.cos(math.radians(theta))
    I = np.array([local_I(LAW['mu'], math.tan(math.radians(theta)), bo / p, kn / p) for p in P])
    rate = I * np.sqrt(P)
    v = np.cumsum(rate) - 0.5 * rate
    return {'y': y, 'P': P, 'nu': np.full_like(y, 0.75), 'v': v, 'I': I}, kn


@pytest.mark.parametrize('bo, theta', [(0, 21), (50, 25), (200, 32)])
def test_a_layer_that_obeys_the_law_is_predicted_exactly(bo, theta):
    prof, kn = layer(bo, theta)
    pr = predicted_profile(LAW, prof, bo, kn, theta)
    assert np.allclose(pr['I'], prof['I'], atol=1e-12) and np.allclose(pr['v'], prof['v'], rtol=1e-9)
    flowing = pr['I'] > 0
    tan = math.tan(math.radians(theta))
    assert np.allclose([mu_model(LAW['mu']['params'], i, e, k) for i, e, k in
                        zip(pr['I'][flowing], pr['eta'][flowing], pr['kappa'][flowing])], tan, atol=1e-9)
    # the plug: where the static friction exceeds the slope; cohesion grows towards the surface (eta = Bo / P)
    static = np.array([mu_model(LAW['mu']['params'], 0.0, e, k) for e, k in zip(pr['eta'], pr['kappa'])])
    assert np.array_equal(~flowing, static >= tan)
    assert boundary_reach(pr['y'], pr['I'], prof['I']) == (0.0, 0.0)


def test_the_stopping_angle_is_where_the_base_stops_flowing():
    for bo in (0, 50, 200):
        theta = stopping_angle(LAW, bo, 2.8e5, 30)
        P = 0.8 * 4 / math.pi * 30 * math.cos(math.radians(theta))
        assert math.tan(math.radians(theta)) == pytest.approx(mu_model(LAW['mu']['params'], 0, bo / P, 2.8e5 / P), abs=1e-9)
    assert stopping_angle(LAW, 0, 2.8e5, 30) < stopping_angle(LAW, 50, 2.8e5, 30) < stopping_angle(LAW, 200, 2.8e5, 30)


def test_nonlocal_length_diverges_as_the_inverse_square_root_of_the_distance_to_yield():
    from analysis.incline_prediction import nonlocal_length
    mu_s = mu_model(LAW['mu']['params'], 0.0, 10, 1e5)
    assert nonlocal_length(LAW, mu_s + 0.25, 10, 1e5) == pytest.approx(2.0, rel=1e-12)
    assert nonlocal_length(LAW, mu_s + 0.01, 10, 1e5) == pytest.approx(10.0, rel=1e-12)
    assert nonlocal_length(LAW, mu_s - 0.04, 10, 1e5) == pytest.approx(5.0, rel=1e-12)  # below yield too
