"""Continuing a plane-shear run whose files were damaged, or that is not this run: it falls back to the state
before the last, or stops with one line naming the file and what to do; never a silent resume of a damaged
state. Each case damages a copy of one small unfinished run."""
import gzip
import json
import os
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from conftest import REPO, YADE

SCENE = REPO / 'yade_scripts' / 'plane_shear.py'
RUN = dict(I=0.2, n=100, transient_strain=0.5, checkpoint_strain=0.5, state_every=0)


def shear(out, strain, **extra):
    args = [f'{k}={v}' for k, v in {**RUN, 'strain': strain, **extra}.items()] + [f'out={out}']
    return subprocess.run([str(YADE), '-n', '-x', str(SCENE), *args], capture_output=True, text=True, timeout=600)


@pytest.fixture(scope='module')
def unfinished(tmp_path_factory):
    """A run to strain 1.5 whose summary is removed: to be continued to strain 2."""
    out = tmp_path_factory.mktemp('resume') / 'run'
    proc = shear(out, 1.5)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    (out / 'summary.json').unlink()
    return out


@pytest.fixture
def copy(unfinished, tmp_path):
    out = tmp_path / 'run'
    shutil.copytree(unfinished, out)
    return out


def series(out):
    return np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)


def continuous(out, end):
    strain = series(out)['strain']
    return np.all(np.diff(strain) > 0) and np.max(np.diff(strain)) < 0.05 and strain[-1] == pytest.approx(end, abs=0.02)


def error_line(proc):
    return next((l for l in (proc.stderr + proc.stdout).splitlines() if l.startswith('ERROR: ')), '')


def test_truncated_state_falls_back_to_the_previous_one(copy):
    data = (copy / 'state.yade.gz').read_bytes()
    (copy / 'state.yade.gz').write_bytes(data[:len(data) // 2])
    proc = shear(copy, 2)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert 'state.yade.gz is damaged' in proc.stdout and 'continuing from state.prev.yade.gz' in proc.stdout
    assert (copy / 'summary.json').exists() and continuous(copy, 2)


def test_one_flipped_byte_in_the_state_is_found_before_yade_reads_it_and_the_previous_one_is_used(copy):
    data = bytearray((copy / 'state.yade.gz').read_bytes())
    data[len(data) // 2] ^= 0x01  # once a segfault inside boost's deserialiser on every resume
    (copy / 'state.yade.gz').write_bytes(bytes(data))
    proc = shear(copy, 2)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert 'state.yade.gz is damaged' in proc.stdout and 'continuing from state.prev.yade.gz' in proc.stdout
    assert continuous(copy, 2)


def test_a_torn_cost_file_is_said_and_the_run_continues(copy):
    (copy / 'cost.json').write_text('{"cpu_s": 12')
    proc = shear(copy, 2)
    assert proc.returncode == 0 and 'cost.json is damaged' in proc.stdout, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert 'Traceback' not in proc.stdout + proc.stderr and continuous(copy, 2)


def test_a_finished_run_given_a_larger_strain_goes_on_from_its_end_and_then_is_left_alone(copy):
    assert shear(copy, 2).returncode == 0
    longer = shear(copy, 2.5)
    assert longer.returncode == 0 and 'continued for strain 2 -> 2.5' in longer.stdout, longer.stdout[-2000:] + longer.stderr[-2000:]
    summary = json.loads((copy / 'summary.json').read_text())
    assert summary['strain_reached'] == pytest.approx(2.5, abs=0.02) and continuous(copy, 2.5)
    assert (copy / 'summary.prev.json').exists()
    again = shear(copy, 2.5)
    assert again.returncode == 0 and 'finished already' in again.stdout


def test_sigterm_checkpoints_within_seconds_and_the_same_command_continues(tmp_path):
    out = tmp_path / 'run'
    args = [f'{k}={v}' for k, v in {**RUN, 'strain': 50, 'state_every': 1e5}.items()] + [f'out={out}']
    proc = subprocess.Popen([str(YADE), '-n', '-x', str(SCENE), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    deadline = time.time() + 300
    while time.time() < deadline and series_rows(out) < 150:  # past its first checkpoints, between two
        time.sleep(0.1)
    sent = time.time()
    os.killpg(proc.pid, signal.SIGTERM)  # what SLURM sends at a job's time limit, and scancel
    stdout, stderr = proc.communicate(timeout=60)
    took = time.time() - sent
    assert proc.returncode == 128 + signal.SIGTERM and took < 10, (proc.returncode, took, stderr[-2000:])
    assert 'stopped by SIGTERM at step' in stderr and 'checkpointed' in stderr and 'Traceback' not in stderr
    from common.run_io import verify_state
    assert verify_state(out / 'state.yade.gz') is None and not (out / 'summary.json').exists()
    stopped_at = series(out)['strain'][-1]
    done = shear(out, round(stopped_at + 0.6, 1), state_every=1e5)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    resumed = float(done.stdout.split('continuing from strain ')[1].split()[0])
    assert resumed >= stopped_at - 0.011  # nothing done before the signal is lost (the state is at the signal's step)
    assert continuous(out, round(stopped_at + 0.6, 1))


def series_rows(out):
    try:
        return len((out / 'timeseries.csv').read_text().splitlines()) - 1
    except OSError:
        return 0


def test_both_states_damaged_stops_naming_them_and_what_to_do(copy):
    for name in ('state.yade.gz', 'state.prev.yade.gz'):
        (copy / name).write_bytes(gzip.compress(b'<not a yade state>'))
    proc = shear(copy, 2)
    line = error_line(proc)
    assert proc.returncode == 2 and 'state.yade.gz does not load' in line and 'state.prev.yade.gz does not load' in line
    assert f'remove {copy}' in line and 'Traceback' not in proc.stdout + proc.stderr
    assert not (copy / 'summary.json').exists()


def test_series_cut_short_stops_naming_the_file(copy):
    lines = (copy / 'timeseries.csv').read_text().splitlines(keepends=True)
    (copy / 'timeseries.csv').write_text(''.join(lines[:len(lines) // 3]))
    proc = shear(copy, 2)
    line = error_line(proc)
    assert proc.returncode == 2 and 'timeseries.csv ends at step' in line and 'records are missing' in line


def test_torn_last_line_of_the_series_is_dropped_and_the_run_continues_without_a_gap(copy):
    text = (copy / 'timeseries.csv').read_text()
    (copy / 'timeseries.csv').write_text(text + text.splitlines()[-1][:17])  # a kill in the middle of an append
    proc = shear(copy, 2)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert continuous(copy, 2)


def test_garbled_velocity_profiles_stop_naming_the_file(copy):
    (copy / 'velocity_profiles.csv').write_text('garbage\n\x00\x01\n')
    proc = shear(copy, 2)
    assert proc.returncode == 2 and 'velocity_profiles.csv ends at strain' in error_line(proc)


def test_params_that_disagree_with_the_command_stop_naming_the_parameter(copy):
    proc = shear(copy, 2, I=0.3)
    line = error_line(proc)
    assert proc.returncode == 2 and 'was run with I = 0.2, this command has I = 0.3' in line


def test_a_directory_of_another_scene_is_refused(copy):
    (copy / 'params.json').write_text(json.dumps({'protocol': 'steady', 'theta': 22.0}))
    proc = shear(copy, 2)
    assert proc.returncode == 2 and 'holds a run of another scene' in error_line(proc)
    shutil.rmtree(copy)


def test_a_damaged_params_file_is_refused(copy):
    (copy / 'params.json').write_text('{"I": 0.2, ')
    proc = shear(copy, 2)
    assert proc.returncode == 2 and 'params.json is damaged' in error_line(proc)


def test_second_process_on_a_running_directory_stops_naming_the_holder_and_a_killed_holder_leaves_no_lock(tmp_path):
    out = tmp_path / 'run'
    args = [f'{k}={v}' for k, v in {**RUN, 'strain': 50}.items()] + [f'out={out}']
    first = subprocess.Popen([str(YADE), '-n', '-x', str(SCENE), *args], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.time() + 300
        while time.time() < deadline and not (out / 'timeseries.csv').exists():  # it holds the lock, and runs
            time.sleep(0.1)
        before = (out / 'timeseries.csv').read_bytes()
        second = shear(out, 50)
        assert second.returncode == 2, second.stdout[-2000:] + second.stderr[-2000:]
        assert f'is being run by pid {first.pid}' in error_line(second), error_line(second)
        assert first.poll() is None  # the first run goes on, its files untouched by the second
        assert (out / 'timeseries.csv').read_bytes().startswith(before)
    finally:
        os.killpg(first.pid, signal.SIGKILL)
        first.wait()
    reached = series(out)['strain'][-1]
    third = shear(out, round(reached + 0.5, 2))  # SIGKILL drops the lock: the same command continues the run
    assert 'is being run by' not in third.stderr, third.stderr[-2000:]
    assert third.returncode == 0 and (out / 'summary.json').exists(), third.stdout[-2000:] + third.stderr[-2000:]
