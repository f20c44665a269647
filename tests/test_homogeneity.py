"""The banding index of a sheared cell's velocity profiles (common.homogeneity), on profiles of known shape."""
import numpy as np
import pytest

from common.homogeneity import BANDED_INDEX, banding_index, homogeneity

Y = (np.arange(8) + 0.5) / 8


def test_imposed_linear_profile_has_index_zero_and_a_thin_band_index_near_one():
    assert banding_index(Y, Y - 0.3) == pytest.approx(0.0, abs=1e-12)
    step = np.where(Y < 0.5, 0.0, 1.0)                  # all of the shear between two layers
    assert banding_index(Y, step) == pytest.approx(1.0, abs=0.05)
    flat = np.zeros(8)                                   # the band sits on the periodic boundary
    assert banding_index(Y, flat) == pytest.approx(1.0, abs=0.05)


def test_noisy_homogeneous_run_passes_and_a_persistent_band_is_flagged_even_when_it_wanders():
    rng = np.random.default_rng(1)
    strain = np.arange(4000) * 0.01
    noisy = Y + rng.normal(0, 0.05, (4000, 8))           # per-record noise of 5 % of gamma_dot H
    h = homogeneity(strain, noisy, Y, from_strain=5)
    assert h['homogeneous'] and h['mean_index'] < 0.05
    # a band that moves by one layer every 5 strain units: its time average is nearly linear
    centre = ((strain // 5) % 8).astype(int)
    band = np.array([np.where(np.arange(8) <= c, 0.0, 1.0) for c in centre]) + rng.normal(0, 0.05, (4000, 8))
    h = homogeneity(strain, band, Y, from_strain=5)
    assert not h['homogeneous'] and h['mean_index'] > 3 * BANDED_INDEX
    assert h['mean_profile_index'] < h['mean_index'] / 2  # the time-averaged profile hides it
