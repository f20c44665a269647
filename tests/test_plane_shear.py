"""Plane shear cell (yade_scripts/plane_shear.py) on small systems: pressure control, Lees-Edwards
kinematics, the trends of the paper's Fig. 2, resumable outputs, batch mode."""
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO, YADE

SCENE = REPO / 'yade_scripts' / 'plane_shear.py'


def run_shear(out, timeout=900, **params):
    args = [f'{k}={v}' for k, v in params.items()] + [f'out={out}']
    proc = subprocess.run([str(YADE), '-n', '-x', str(SCENE), *args], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ, OMP_NUM_THREADS='1'))
    return proc


def finished(out, **params):
    proc = run_shear(out, **params)
    assert proc.returncode == 0 and (out / 'summary.json').exists(), proc.stdout[-3000:] + proc.stderr[-3000:]
    series = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)
    return json.loads((out / 'summary.json').read_text()), series


@pytest.fixture(scope='module')
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp('shear')
    cache = {}

    def get(I, eta, strain, transient, n=200):
        key = (I, eta, strain, transient, n)
        if key not in cache:
            cache[key] = finished(base / f'I{I}_eta{eta}_s{strain}_n{n}', I=I, eta=eta, n=n, strain=strain,
                                  transient_strain=transient)
        return cache[key]
    return get


def test_sheared_cell_holds_pressure_and_stress_is_symmetric(runs):
    summary, series = runs(0.1, 0, 15, 3)
    s = summary['stress_time_mean']
    # the controller, dH/dt = (sigma_yy - P) L / gp, integrated over the steady window: <sigma_yy> - P is exactly
    # gp (H_end - H_start) / (L T), the height's net change (measured: equal to 1.6e-6; a wrong sign or factor in the
    # controller, or a stress it does not use, breaks it)
    window = np.nonzero(series['strain'] >= summary['steady_window']['from_strain'])[0]
    i, j = window[0], window[-1]
    gp = summary['params']['gp'] * np.sqrt(summary['params']['kappa'])  # gp / sqrt(m kn), with m = P = d = 1
    T = series['time'][j] - series['time'][i]
    assert s['syy'] - 1.0 == pytest.approx(gp * (series['H'][j] - series['H'][i]) / (series['L'][i] * T), abs=1e-4)
    # and that change is small: <sigma_yy> = P to 3 % at n = 200 over 12 strain units (measured 0.988 and 0.99x: the
    # cell still compacts by ~1 % of H over the window, which is all the deviation)
    assert s['syy'] == pytest.approx(1.0, abs=0.03)
    assert s['sxy'] == pytest.approx(s['syx'], rel=1e-2)   # no net torque on average


def test_mean_velocity_profile_is_linear_at_imposed_rate(runs):
    summary, _ = runs(0.1, 0, 15, 3)
    prof = summary['velocity_profile']
    # the slope of each recorded profile, block-averaged: v_x = gamma_dot y. At n = 200 the profile wanders by a few
    # per cent over longer than this window resolves: 12 realizations (seeds 1-6, each with the grid collider and the
    # sweep and prune, whose contacts sum in another order) gave 0.954-1.026, a scatter of 0.02-0.03 from seed to seed
    # while the block error was 0.010-0.017 (measured at n = 1000: 0.95-1.07 over 6 strain units). So the bound is
    # that scatter's 2-3 sd; a wrong mean flow (Lees-Edwards image velocity, the kick of the cell) is off by O(1)
    slope, err = profile_slope(summary)
    print(f'velocity profile slope {slope:.4f} +- {err:.4f}')
    assert abs(slope - 1.0) < max(0.06, 3 * err)
    assert prof['max_residual'] < 0.05


def test_height_stays_bounded_and_controller_does_not_oscillate(runs):
    summary, series = runs(0.1, 0, 15, 3)
    steady = series[series['strain'] >= 3]
    H = steady['H']
    assert np.ptp(H) < 0.05 * H.mean()
    # an oscillating controller flips the sign of dH from record to record: successive heights would be
    # uncorrelated or anti-correlated; a material-driven height wanders smoothly
    dH = H - H.mean()
    assert np.corrcoef(dH[:-1], dH[1:])[0, 1] > 0.5


def profile_slope(summary):
    """Mean and block-averaged error of the slope of each recorded velocity profile (v_x/(rate H) against y/H)."""
    from common.steady import mean_and_error
    data = np.genfromtxt(Path(summary['params']['out']) / 'velocity_profiles.csv', delimiter=',', names=True)
    layers = [c for c in data.dtype.names if c.startswith('layer')]
    y = (np.arange(len(layers)) + 0.5) / len(layers)
    return mean_and_error([np.polyfit(y, [row[c] for c in layers], 1)[0] for row in data])


def halves_agree(series, column, transient, resolution=0.0):
    """The means of the two halves of the window agree within 3 combined errors, or within `resolution`."""
    from common.steady import mean_and_error
    x = series[column][series['strain'] >= transient]
    (m1, e1), (m2, e2) = mean_and_error(x[:len(x) // 2]), mean_and_error(x[len(x) // 2:])
    return abs(m1 - m2) < max(3 * np.hypot(e1, e2), resolution) + 1e-12


@pytest.mark.slow
def test_cohesionless_friction_and_packing_fraction_steady_and_friction_grows_with_I(runs):
    # steady: checked where the window spans many correlation times (at I = 0.025 and n = 200, mu* and nu
    # wander over about a strain unit and 3 strain units are not enough to estimate their error)
    slow, _ = runs(0.025, 0, 6, 3)
    fast, fast_series = runs(0.2, 0, 8, 2)
    _, mid_series = runs(0.1, 0, 15, 3)
    # nu: at n = 200 and I = 0.2 it wanders slowly: over 20 strain units its 2-strain means ranged over
    # 0.7486-0.7600 with no trend (measured), longer than the halves of this window can resolve, so their
    # block errors (5e-4) understate it; steady is checked to that measured wander, 0.01 (the law's nu
    # changes by 0.03 between I = 0.1 and 0.2).
    for series, transient in ((mid_series, 3), (fast_series, 2)):
        assert halves_agree(series, 'mu_star', transient) and halves_agree(series, 'nu', transient, resolution=0.01)
    lo, hi = slow['mu_star'], fast['mu_star']
    assert hi['mean'] - lo['mean'] > 2 * np.hypot(lo['err'], hi['err'])
    assert fast['steady']['nu']['mean'] < slow['steady']['nu']['mean']   # dilatancy with I


@pytest.mark.slow
def test_cohesion_raises_friction_and_lowers_packing_fraction(runs):
    dry, _ = runs(0.1, 0, 15, 3)
    wet, _ = runs(0.1, 50, 5, 2)
    assert wet['mu_star']['mean'] - dry['mu_star']['mean'] > 2 * np.hypot(wet['mu_star']['err'], dry['mu_star']['err'])
    nu_dry, nu_wet = dry['steady']['nu'], wet['steady']['nu']
    assert nu_dry['mean'] - nu_wet['mean'] > 2 * np.hypot(nu_dry['err'], nu_wet['err'])


def test_killed_run_leaves_no_summary_and_continues_from_saved_state(tmp_path):
    out = tmp_path / 'killed'
    args = [str(YADE), '-n', '-x', str(SCENE), 'I=0.2', 'n=100', 'strain=4', 'transient_strain=1',
            'checkpoint_strain=0.5', 'state_every=0', f'out={out}']
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 300
    # wait for a checkpoint past strain 1, then kill the run mid-way (the checkpoint appends the series first and
    # saves the state after: waiting for the series alone, a loaded host once killed the run between the two; and
    # the state's replacement once left no state.yade.gz for a moment, until atomic_save_state linked the old one)
    while time.time() < deadline:
        if (out / 'timeseries.csv').exists() and (out / 'state.yade.gz').exists():
            data = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)
            if data.size > 1 and data['strain'][-1] >= 1.0:
                break
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert (out / 'state.yade.gz').exists()
    assert not (out / 'summary.json').exists()
    killed_at = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)['strain'][-1]
    assert killed_at < 4

    summary, series = finished(out, I=0.2, n=100, strain=4, transient_strain=1, checkpoint_strain=0.5, state_every=0)
    strain = series['strain']
    assert np.all(np.diff(strain) > 0)                  # one continuous record, no repeated rows
    assert strain[-1] == pytest.approx(4, abs=0.02)
    assert np.max(np.diff(strain)) < 0.05               # no gap where the run was killed
    rerun = run_shear(out, I=0.2, n=100, strain=4, transient_strain=1, checkpoint_strain=0.5)
    assert rerun.returncode == 0 and 'finished already' in rerun.stdout


@pytest.mark.slow
def test_batch_mode_runs_each_table_line(tmp_path):
    table = tmp_path / 'shear.table'
    table.write_text('I eta n strain transient_strain out\n'
                     f"0.2 0 64 0.5 0.1 '{tmp_path / 'a'}'\n"
                     f"0.2 10 64 0.5 0.1 '{tmp_path / 'b'}'\n")
    proc = subprocess.run([str(REPO / 'bin' / 'yade-batch'), '-j', '2', '--log', str(tmp_path / '%.log'), str(table),
                           str(SCENE)], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    for name, eta in (('a', 0), ('b', 10)):
        summary = json.loads((tmp_path / name / 'summary.json').read_text())
        assert summary['params']['eta'] == eta and summary['params']['n'] == 64
        assert 'mu* = ' in (tmp_path / name / 'run.log').read_text()  # what the job printed, in its run directory


@pytest.mark.slow
def test_warm_start_from_another_rate_reaches_the_fresh_steady_state(runs, tmp_path):
    source, _ = runs(0.1, 0, 15, 3)
    fresh, _ = runs(0.2, 0, 16, 2)
    warm, _ = finished(tmp_path / 'warm', I=0.2, eta=0, n=200, strain=16, transient_strain=2,
                       start_from=source['params']['out'])
    # the new rate is imposed: the old one would give a slope of 0.5. At n = 200 over 14 strain units the slope
    # wanders by several per cent on a strain unit or more, longer than its blocks resolve (1.029 +- 0.006 in
    # a CI run; 0.95-1.07 measured at n = 1000), hence a resolution of 0.06 rather than the block error alone
    slope, err = profile_slope(warm)
    assert abs(slope - 1.0) < max(0.06, 3 * err)
    assert warm['stress_time_mean']['syy'] == pytest.approx(1.0, abs=0.03)  # the law's steady rule; fresh runs at I = 0.2 show +2-3 %
    a, b = warm['mu_star'], fresh['mu_star']
    assert abs(a['mean'] - b['mean']) < 3 * np.hypot(a['err'], b['err'])
    # nu at n = 200 wanders by ~0.007 over a few strain units, longer than its blocks resolve (0.750-0.764 within one
    # 8-strain run), hence 0.005 on top of the block errors and 16 strain units; the source's nu (I = 0.1), which a
    # warm start that kept its old state would show, lies further off than that
    nu_warm, nu_fresh, nu_source = (r['steady']['nu'] for r in (warm, fresh, source))
    tolerance = 3 * np.hypot(nu_warm['err'], nu_fresh['err']) + 0.005
    print(nu_warm, nu_fresh, nu_source, tolerance)
    assert abs(nu_warm['mean'] - nu_fresh['mean']) < tolerance < abs(nu_source['mean'] - nu_fresh['mean'])


@pytest.mark.slow
def test_warm_start_from_a_different_system_is_refused_before_anything_runs(runs, tmp_path):
    source, _ = runs(0.1, 0, 15, 3)
    proc = run_shear(tmp_path / 'bad_warm', I=0.2, n=300, start_from=source['params']['out'])
    assert proc.returncode != 0 and 'start_from run has n = 200, this run n = 300' in proc.stdout + proc.stderr
    assert not (tmp_path / 'bad_warm').exists()


@pytest.mark.slow
def test_adaptive_run_stops_once_friction_is_known_to_the_target(tmp_path):
    summary, _ = finished(tmp_path / 'adaptive', I=0.2, eta=0, n=200, strain=60, transient_strain=2, target_error=0.01)
    assert summary['stopped_at_target'] and summary['strain_reached'] < 60
    assert summary['mu_star']['err'] <= 0.01
    print(f"mu* known to +-0.01 after {summary['strain_reached']:.0f} strain units")
