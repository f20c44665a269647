"""Flows down a rough incline (yade_scripts/incline.py) on a small layer (H = 10 d, L = 20 d, kn/P_base = 1e3)."""
import json
import os
import subprocess

import numpy as np
import pytest

from conftest import REPO, YADE

SCENE = REPO / 'yade_scripts' / 'incline.py'
SMALL = {'H': 10, 'L': 20, 'kappa': 1e3}


def run_incline(out, **params):
    args = [f'{k}={v}' for k, v in {**SMALL, **params}.items()] + [f'out={out}']
    proc = subprocess.run([str(YADE), '-n', '-x', str(SCENE), *args], capture_output=True, text=True, timeout=1800,
                          env=dict(os.environ, OMP_NUM_THREADS='1'))
    assert proc.returncode == 0 and (out / 'summary.json').exists(), proc.stdout[-3000:] + proc.stderr[-3000:]
    summary = json.loads((out / 'summary.json').read_text())
    prof = np.genfromtxt(out / 'profiles.csv', delimiter=',', names=True) if (out / 'profiles.csv').exists() else None
    return summary, prof


def test_layer_stresses_balance_the_momentum_of_a_short_flow(tmp_path):
    """The stress measurement itself, on 40 time units of a flow that is not yet steady: the layer stresses
    against the weight and the momentum change of the grains above each plane (the balance holds whatever
    the flow does; tolerance as on the 300-time steady run)."""
    summary, _ = run_incline(tmp_path / 'short', theta=21, duration=80, transient=40)
    assert summary['bulk_momentum_balance']['normal'] == pytest.approx(1.0, abs=0.01)
    assert summary['bulk_momentum_balance']['shear'] == pytest.approx(1.0, abs=0.01)


@pytest.mark.slow
def test_layer_stress_sampled_every_ten_steps_matches_the_exact_integral(tmp_path):
    """The stress sampler only watches: with stress_every = 1 and 10 the trajectories are the same, and the
    time-averaged layer stresses differ only by the sampling, within 1 % of the base stress over 20 time units
    (measured 0.1-0.2 % over 4.7 time units of an H = 15 flow)."""
    _, every = run_incline(tmp_path / 'every1', theta=21, duration=40, transient=20, stress_every=1)
    _, sampled = run_incline(tmp_path / 'every10', theta=21, duration=40, transient=20, stress_every=10)
    np.testing.assert_array_equal(every['v'], sampled['v'])  # the same flow
    for c in ('syy', 'sxy'):
        assert np.abs(every[c] - sampled[c]).max() <= 0.01 * np.abs(every['syy']).max()
    assert not np.array_equal(every['syy'], sampled['syy'])  # and the sampling did change what was measured


def test_slope_below_stopping_angle_stops_and_rest_stress_is_exactly_hydrostatic(tmp_path):
    summary, prof = run_incline(tmp_path / 'stop', theta=12, duration=200, transient=40)
    assert summary['regime'] == 'stopped' and summary['time'] < 200
    # at rest the layer stresses balance the weight exactly: a check of the stress measurement itself
    assert summary['bulk_pressure_over_hydrostatic'] == pytest.approx(1.0, abs=1e-3)
    assert summary['bulk_mu_star'] == pytest.approx(summary['tan_theta'], rel=5e-3)  # the last creep included


@pytest.mark.slow
def test_killed_ramp_continues_from_its_state_and_averaging_window(tmp_path):
    """A ramp killed after its transient, while it averages a window of slope, and rerun with the same
    command: the series has no gap, the window averaged before the kill is the uninterrupted ramp's bit for
    bit, and the ramp goes on to a stop. (After the resume the flow is another realisation, the collider's
    order after O.load, see test_kill_and_full_disk.py: measured, it stopped at 11.95 deg against 10.40.)"""
    import signal
    import time
    ramp = dict(protocol='ramp', theta=21, ramp_rate=0.1, transient=30, duration=1e5, state_every=0)
    whole, _ = run_incline(tmp_path / 'whole', **ramp)
    out = tmp_path / 'killed'
    args = [f'{k}={v}' for k, v in {**SMALL, **ramp}.items()] + [f'out={out}']
    proc = subprocess.Popen([str(YADE), '-n', '-x', str(SCENE), *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    deadline = time.time() + 600
    # wait until the series reaches t > 65: the rows are appended at each checkpoint (every 10 time units)
    # just before its state is written, so the state of t = 60 is complete by then (a kill during the state of
    # t = 50 would fall back to t = 40, where the first window may still be open)
    while time.time() < deadline and proc.poll() is None:
        rows = (out / 'timeseries.csv').read_text().splitlines() if (out / 'timeseries.csv').exists() else []
        if len(rows) > 1 and float(rows[-1].split(',')[0] or 0) > 65:
            break
        time.sleep(0.2)
    assert proc.poll() is None, 'the ramp ended before it could be killed'
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    killed, _ = run_incline(out, **ramp)
    t = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)['time']
    assert np.all(np.diff(t) > 0) and np.max(np.diff(t)) < 0.51  # no gap, no repeat
    assert killed['regime'] == 'stopped' and 5 < killed['stopping_angle'] < 21
    first = killed['ramp_windows'][0]  # 21 -> 20 deg, t = 30-40: saved before the kill
    assert first['theta_to'] == whole['ramp_windows'][0]['theta_to'] and first == whole['ramp_windows'][0]


@pytest.mark.slow
def test_ramp_lowers_slope_until_flow_stops_and_reports_stopping_angle(tmp_path):
    out = tmp_path / 'ramp'
    summary, _ = run_incline(out, protocol='ramp', theta=21, ramp_rate=0.05, duration=400, transient=100)
    assert summary['regime'] == 'stopped'
    series = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)
    ramp = series['time'] > 100
    # the slope follows theta(t) = 21 - rate (t - transient) while the flow goes on
    assert np.allclose(series['theta'][ramp], 21 - 0.05 * (series['time'][ramp] - 100), atol=0.05 * 0.6)
    print(f"stopping angle on the 0.05 deg/time ramp, H = 10: {summary['stopping_angle']:.2f} deg")
    assert 5 < summary['stopping_angle'] < 21


@pytest.mark.slow
def test_rising_ramp_runs_until_the_flow_accelerates_and_reports_the_angle(tmp_path):
    out = tmp_path / 'rising'
    summary, _ = run_incline(out, protocol='ramp', theta=22, ramp_rate=-0.01, ramp_window=0.5, duration=1000, transient=40)
    windows = summary['ramp_windows']
    print(f"accelerating from {summary['accelerating_angle']:.2f} deg; unsteadiness per window:",
          [round(w['bulk_unsteadiness'], 3) for w in windows])
    assert summary['regime'] == 'accelerating' and 22 < summary['accelerating_angle'] < 40
    assert min(w['bulk_unsteadiness'] for w in windows[-2:]) > 0.05 and windows[-1]['theta_to'] > windows[0]['theta_from']
    assert windows[0]['bulk_unsteadiness'] < 0.05  # it started from a flow that was not accelerating


def test_a_layer_too_thin_for_the_bagnold_fit_still_finishes_and_says_there_is_no_fit(tmp_path):
    """H = 4: the fit of v(y) has too few bulk layers; the run once crashed in curve_fit after its whole duration,
    and every rerun resumed and crashed again."""
    out = tmp_path / 'thin'
    proc = subprocess.run([str(YADE), '-n', '-x', str(SCENE), 'H=4', 'L=10', 'duration=40', 'transient=20', 'theta=21',
                           'Bo=0', 'kappa=1e3', 'state_every=0', f'out={out}'], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 and 'Traceback' not in proc.stdout + proc.stderr, proc.stderr[-2000:]
    assert json.loads((out / 'summary.json').read_text())['bagnold_exponent'] is None
