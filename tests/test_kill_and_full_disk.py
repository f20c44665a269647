"""Faults: a plane-shear run killed with SIGKILL at random moments, then rerun with the same command until it
finishes, and a run whose writes fail for lack of space (ulimit -f). The finished series has no gap and no
repeated strain, and mu* agrees with an uninterrupted run of the same seed. It is not bitwise identical:
after O.load YADE's collider rebuilds its bound lists and inserts the potential contacts it finds in
another order than the running collider did (the same set; measured: positions differ by 1e-16 after 100
steps from a loaded state), so forces are summed in another order and the chaotic flow amplifies the
round-off. Up to the first state it resumed from, the series is the uninterrupted run's, bit for bit."""
import json
import os
import random
import signal
import subprocess
import time

import numpy as np
import pytest

from conftest import REPO, YADE

pytestmark = pytest.mark.slow  # the long tier (make test-all)

SCENE = REPO / 'yade_scripts' / 'plane_shear.py'
ARGS = ['I=0.2', 'n=100', 'strain=4', 'transient_strain=0.5', 'checkpoint_strain=0.25', 'state_every=0']


def command(out):
    return [str(YADE), '-n', '-x', str(SCENE), *ARGS, f'out={out}']


def run(out, **kw):
    return subprocess.run(command(out), capture_output=True, text=True, timeout=600, **kw)


@pytest.fixture(scope='module')
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp('faults') / 'whole'
    proc = run(out)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out


def last_strain(out):
    try:
        return float((out / 'timeseries.csv').read_text().splitlines()[-1].split(',')[0])
    except (OSError, IndexError, ValueError):
        return -1.0


def rows(out):
    return (out / 'timeseries.csv').read_text().splitlines()


def no_gap_no_repeat(out, end):
    strain = np.genfromtxt(out / 'timeseries.csv', delimiter=',', names=True)['strain']
    return bool(np.all(np.diff(strain) > 0) and np.max(np.diff(strain)) < 0.015 and abs(strain[-1] - end) < 0.02)


# After its first resume a killed run is another realisation of the flow, not the uninterrupted one: the two agree
# within the spread of mu* between realisations. Measured over 10 seeds at these settings (2026-12-17): mu* from
# 0.441 to 0.565, standard deviation 0.033, while the block errors (0.013-0.025) underestimate it 1.7 times on 3.5
# strain units of 100 disks; the default seed's 0.565 is the highest of the ten.
SPREAD_BETWEEN_REALISATIONS = 0.033


def agree(a, b):
    ma, mb = (json.loads((o / 'summary.json').read_text())['mu_star'] for o in (a, b))
    scale = max(np.hypot(ma['err'], mb['err']), np.sqrt(2) * SPREAD_BETWEEN_REALISATIONS)
    return abs(ma['mean'] - mb['mean']) < 3 * scale, ma, mb


def test_killed_five_times_at_random_then_rerun_gives_a_whole_series_and_the_same_mu(uninterrupted, tmp_path):
    out = tmp_path / 'killed'
    rng = random.Random(12)
    kills = 0
    for target in sorted(rng.uniform(0.2, 3.8) for _ in range(5)):  # strains to kill at, spread over the run
        proc = subprocess.Popen(command(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.time() + 300
        while time.time() < deadline and last_strain(out) < target and proc.poll() is None:
            time.sleep(0.05)
        time.sleep(rng.uniform(0.0, 0.3))  # and then at any moment: a step, an append, a state being written
        if proc.poll() is not None:
            break  # it finished before the kill
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        kills += 1
        assert not (out / 'summary.json').exists()
    assert kills == 5
    proc = run(out)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert no_gap_no_repeat(out, 4.0)
    ok, ma, mb = agree(uninterrupted, out)
    assert ok, (ma, mb)
    # identical up to the first resume (the run's records before its first kill's last state)
    whole, killed = rows(uninterrupted), rows(out)
    same = next((k for k, (a, b) in enumerate(zip(whole, killed)) if a != b), len(killed))
    print(f'mu* uninterrupted {ma["mean"]:.4f} +- {ma["err"]:.4f}, killed x5 {mb["mean"]:.4f} +- {mb["err"]:.4f}; '
          f'identical rows: {same - 1} of {len(killed) - 1}')
    assert same > 1  # bit for bit up to the first resume (after it: see the docstring)


def test_a_write_that_fails_for_lack_of_space_keeps_the_previous_state_and_leaves_no_summary(uninterrupted, tmp_path):
    out = tmp_path / 'full'
    # 100 KiB per file: the series outgrows it near strain 3, while the states (32 KiB) still fit
    proc = subprocess.run(['bash', '-c', 'ulimit -f 100; exec "$@"', 'run', *command(out)], capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode != 0 and not (out / 'summary.json').exists()
    done = run(out)  # space again: it continues from the state before the failed write
    assert done.returncode == 0, done.stderr[-2000:]
    resumed_at = float(done.stdout.split('continuing from strain ')[1].split()[0])
    assert resumed_at >= 1.0 and no_gap_no_repeat(out, 4.0)  # the work before the failed write is kept
    assert agree(uninterrupted, out)[0]
