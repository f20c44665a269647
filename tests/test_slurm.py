"""Campaigns through a real SLURM: a single-node cluster started on this machine from Debian's slurm-wlm and
munge (setup/local_slurm.sh, as root, its own ports and directories), `make quick LAUNCH=slurm` through it
against the same campaign run locally, one job cancelled in the middle (scancel) and redone alone by the next
make, and the daemons stopped by their process ids. It installs the packages (make cluster-deps) rather
than skip."""
import json
import os
import socket
import subprocess
import time

import pytest

from conftest import REPO

pytestmark = pytest.mark.slow


def free_port_pair():
    for port in range(16817, 17800, 2):
        with socket.socket() as a, socket.socket() as b:
            try:
                a.bind(('127.0.0.1', port))
                b.bind(('127.0.0.1', port + 1))
                return port
            except OSError:
                continue
    raise RuntimeError('no two free ports')


@pytest.fixture(scope='module')
def cluster(tmp_path_factory):
    subprocess.run(['make', '--no-print-directory', 'cluster-deps'], cwd=REPO, check=True, capture_output=True, timeout=1800)
    d = tmp_path_factory.mktemp('slurm')
    env = dict(os.environ, SLURM_LOCAL_PORT=str(free_port_pair()))
    start = subprocess.run(['bash', str(REPO / 'setup' / 'local_slurm.sh'), 'start', str(d)], capture_output=True,
                           text=True, timeout=120, env=env)
    assert start.returncode == 0, start.stdout + start.stderr
    pids = {n: int((d / f'{n}.pid').read_text()) for n in ('munged', 'slurmctld', 'slurmd')}
    yield d, dict(os.environ, SLURM_CONF=str(d / 'slurm.conf'), SLURM_POLL='1'), pids
    subprocess.run(['bash', str(REPO / 'setup' / 'local_slurm.sh'), 'stop', str(d)], check=True, timeout=60)
    for name, pid in pids.items():  # stopped: the daemons it started, by their process ids
        assert not os.path.exists(f'/proc/{pid}') or open(f'/proc/{pid}/stat').read().split()[2] == 'Z', name


def make_quick(results, env, launch=None):
    args = ['make', '-k', '-j', '2', '--no-print-directory', 'quick', f'QUICK_RESULTS={results}']
    if launch:
        args.append(f'LAUNCH={launch}')
    start = time.time()
    proc = subprocess.Popen(args, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, encoding='utf-8',
                            errors='replace', env=env)  # the law table prints ±, whatever the locale
    return proc, start


def summaries(results):
    return {p.relative_to(results): p for p in results.rglob('summary.json')}


def squeue(env, name=None):
    args = ['squeue', '-h', '-o', '%i %j %T'] + (['-n', name] if name else [])
    return subprocess.run(args, capture_output=True, text=True, env=env).stdout.split('\n')


def test_quick_through_slurm_equals_local_and_a_cancelled_job_is_redone_alone(cluster, tmp_path):
    d, env, _ = cluster
    local, slurm = tmp_path / 'local', tmp_path / 'slurm'
    proc, t0 = make_quick(local, dict(os.environ, OMP_NUM_THREADS='1'))
    out_local = proc.communicate(timeout=1800)[0]
    wall_local = time.time() - t0
    assert proc.returncode == 0, out_local[-3000:]

    # through SLURM; the cohesive shear point at I = 0.1 is cancelled while it runs
    victim = 'cf-shear-k1e4-I0.1_eta30'
    proc, t0 = make_quick(slurm, env, launch='slurm')
    deadline = time.time() + 900
    cancelled = False
    while time.time() < deadline and proc.poll() is None and not cancelled:
        line = next((l for l in squeue(env, victim) if 'RUNNING' in l), None)
        series = slurm.glob('shear_*/k1e4/I0.1_eta30/timeseries.csv')
        if line and any(len(p.read_text().splitlines()) > 50 for p in series):  # well into the shear
            subprocess.run(['scancel', line.split()[0]], env=env, check=True)
            cancelled = True
        time.sleep(0.5)
    out_first = proc.communicate(timeout=1800)[0]
    wall_slurm = time.time() - t0
    assert cancelled, 'the job to cancel never ran'
    assert proc.returncode != 0 and 'run failed' in out_first  # make -k went on with the others
    done = summaries(slurm)
    assert not any('I0.1_eta30' in str(k) for k in done)
    # scancel sends SIGTERM: the run checkpointed at that step and said so in its job's log
    log = next(slurm.glob('shear_*/k1e4/I0.1_eta30.log')).read_text()
    assert 'stopped by SIGTERM at step' in log and 'checkpointed' in log, log[-2000:]
    kept = {k: p.stat().st_mtime_ns for k, p in done.items()}

    # the next make submits that run alone; it continues from its state
    proc, _ = make_quick(slurm, env, launch='slurm')
    out_second = proc.communicate(timeout=1800)[0]
    assert proc.returncode == 0, out_second[-3000:]
    assert out_second.count('submitted') == 1 and victim in out_second
    after = summaries(slurm)
    assert {k: p.stat().st_mtime_ns for k, p in after.items() if k in kept} == kept
    assert set(after) == set(summaries(local))

    # same seeds, same code: every run not interrupted is the local run's, bit for bit
    for rel, path in summaries(local).items():
        if 'I0.1_eta30' in str(rel):
            continue
        for name in ('timeseries.csv', 'velocity_profiles.csv', 'profiles.csv', 'profiles_ramp.csv'):
            a, b = path.parent / name, slurm / rel.parent / name
            if a.exists():
                assert a.read_bytes() == b.read_bytes(), (rel, name)
    resumed = json.loads((slurm / next(k for k in after if 'I0.1_eta30' in str(k))).read_text())
    ref = json.loads(summaries(local)[next(k for k in after if 'I0.1_eta30' in str(k))].read_text())
    assert abs(resumed['mu_star']['mean'] - ref['mu_star']['mean']) < 3 * (resumed['mu_star']['err'] ** 2 + ref['mu_star']['err'] ** 2) ** 0.5
    print(f'make quick: {wall_local:.0f} s locally, {wall_slurm:.0f} s through SLURM (with the cancel), '
          f'{len(summaries(local))} runs')
