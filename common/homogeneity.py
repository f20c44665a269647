"""Is a sheared cell homogeneous? How far its velocity profile departs from the imposed linear one, in time.

A Lees-Edwards cell imposes the velocity difference gamma_dot H over its height, so the time-averaged
profile is linear even when a shear band wanders through the cell. What shows a band is the profile
averaged over a short strain window: a band that persists over the window makes it a step. The banding
index of one window is the rms deviation of u = v_x/(gamma_dot H) from a line of slope 1 in y/H (offset
fitted), divided by that of a step, 1/sqrt(12): 0 for the imposed profile, 1 for all the shear in one
thin band, wherever it sits (a band across the periodic boundary gives a flat profile: the same 1).
The noise of a window's mean profile (a few tens of disks per layer) adds to it in quadrature; it is
estimated from the difference of the window's two halves, which holds the same noise and no band that
lasts the window, and taken off: the index is then independent of n for a homogeneous flow.
"""
import numpy as np

WINDOW_STRAIN = 1.0   # strain over which profiles are averaged before the index is taken
# Above this mean index (noise taken off) a run is flagged as banded: a band that carries a fifth of the
# shear beyond the imposed rate. All of it in one band gives 1.
BANDED_INDEX = 0.2
STEP_RMS = 1 / np.sqrt(12)


def banding_index(y, u):
    """Index of one profile u(y), y and u in units of H and gamma_dot H (0 = linear at the imposed rate)."""
    y, u = np.asarray(y, dtype=float), np.asarray(u, dtype=float)
    dev = u - y
    dev = dev - np.nanmean(dev)
    return float(np.sqrt(np.nanmean(dev ** 2)) / STEP_RMS)


def windowed_index(strain, profiles, y, window=WINDOW_STRAIN):
    """(window mid-strains, banding index of each window's mean profile with its noise taken off, the
    noise's own index) over consecutive windows. profiles: records x layers of u; the last, incomplete
    window is dropped."""
    strain, profiles = np.asarray(strain, dtype=float), np.asarray(profiles, dtype=float)
    if len(strain) == 0:
        return np.array([]), np.array([]), np.array([])
    edges = np.arange(strain[0], strain[-1] + 1e-9, window)
    mids, index, noise = [], [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        rows = profiles[(strain >= lo) & (strain < hi)]
        if len(rows) >= 4:
            half = len(rows) // 2
            a, b = np.nanmean(rows[:half], axis=0), np.nanmean(rows[half:2 * half], axis=0)
            # (a - b)/2 has the noise of (a + b)/2 and none of a band lasting the window; its index is that
            # of a profile y + (a - b)/2
            n = banding_index(y, np.asarray(y) + 0.5 * (a - b))
            raw = banding_index(y, np.nanmean(rows[:2 * half], axis=0))
            mids.append(0.5 * (lo + hi))
            index.append(np.sqrt(max(raw ** 2 - n ** 2, 0.0)))
            noise.append(n)
    return np.array(mids), np.array(index), np.array(noise)


def homogeneity(strain, profiles, y, from_strain, window=WINDOW_STRAIN):
    """Summary over the records at strain >= from_strain: the mean, largest and last windowed index, its
    change from the first to the second half (a band forming or dissolving), the index of the mean profile
    and whether the run is homogeneous (mean index below BANDED_INDEX)."""
    strain, profiles = np.asarray(strain, dtype=float), np.asarray(profiles, dtype=float)
    sel = strain >= from_strain
    mids, index, noise = windowed_index(strain[sel], profiles[sel], y, window)
    if len(index) == 0:
        return {'windows': 0, 'homogeneous': None}
    half = len(index) // 2
    return {'windows': int(len(index)), 'window_strain': window, 'mean_index': float(np.mean(index)),
            'mean_noise_index': float(np.mean(noise)),
            'max_index': float(np.max(index)), 'last_index': float(index[-1]),
            'index_change': float(np.mean(index[half:]) - np.mean(index[:half])) if half else 0.0,
            'mean_profile_index': banding_index(y, np.nanmean(profiles[sel], axis=0)),
            'banded_above': BANDED_INDEX, 'homogeneous': bool(np.mean(index) < BANDED_INDEX)}


def read_profiles(run_dir):
    """(strain, profiles records x layers, layer mid-heights y/H) of a run's velocity_profiles.csv (or its gzipped
    copy), or None when it has none or no record."""
    from common.run_io import read_csv, series_file
    path = series_file(run_dir, 'velocity_profiles.csv')
    if not path.exists():
        return None
    data = read_csv(path)
    layers = [c for c in data if c.startswith('layer')]
    if not data.get('strain') or not layers:
        return None
    return (np.asarray(data['strain']), np.column_stack([data[c] for c in layers]),
            (np.arange(len(layers)) + 0.5) / len(layers))
