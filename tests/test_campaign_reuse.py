"""A run found in REUSE (a committed campaign such as results/campaign) is copied, not run: no YADE starts for it,
its series stay the committed bytes, and the campaign's progress counts it done."""
import subprocess

from conftest import REPO

POINT = ['N=64', 'SHEAR_POINTS=1e4:0:0.2', 'STRAIN=1', 'TRANSIENT=0.5', 'TOL_REL=0', 'TOL_ABS=0']
MAKE = ['make', '-k', '-j', '1', '--no-print-directory', 'shear']


def test_a_run_restored_from_reuse_starts_no_yade(tmp_path):
    committed, fresh = tmp_path / 'committed', tmp_path / 'fresh'
    first = subprocess.run(MAKE + [f'RESULTS={committed}', 'REUSE='] + POINT, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout[-2000:] + first.stderr[-2000:]
    run = next(committed.rglob('I0.2_eta0/summary.json')).parent
    again = subprocess.run(MAKE + [f'RESULTS={fresh}', f'REUSE={committed}'] + POINT, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0 and 'restored' in again.stdout, again.stdout[-2000:] + again.stderr[-2000:]
    assert 'bin/yade' not in again.stdout  # the run's command is echoed only when it starts
    assert '1/1 runs done' in again.stdout
    restored = fresh / run.relative_to(committed)
    assert not restored.with_suffix('.log').exists()  # a started run appends to its log
    for f in ('summary.json', 'timeseries.csv'):
        assert (restored / f).read_bytes() == (run / f).read_bytes()
