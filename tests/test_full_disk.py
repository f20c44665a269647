"""A run on a filesystem that fills up (a small tmpfs, as a cluster's scratch or quota): it stops at once with one line
naming the file and the free space, exit 4, no summary, and both checkpoints still good; the same command continues
it once there is space. (Once the state's save retried its failing write ~20 000 times a second, forever.)"""
import shutil
import subprocess
import time

import pytest

from conftest import REPO, YADE
from common.run_io import verify_state

SCENE = REPO / 'yade_scripts' / 'plane_shear.py'
ARGS = ['I=0.2', 'n=100', 'strain=4', 'transient_strain=0.5', 'checkpoint_strain=0.25', 'state_every=0']


@pytest.fixture
def small_filesystem(tmp_path):
    where = tmp_path / 'small'
    where.mkdir()
    # room for the parameters, two states of 100 disks (~30 kB each) and a new one, and the series to strain ~1
    if subprocess.run(['mount', '-t', 'tmpfs', '-o', 'size=140k', 'tmpfs', str(where)], capture_output=True).returncode:
        pytest.skip('cannot mount a tmpfs here (needs root): the file-size limit of test_kill_and_full_disk stands in')
    yield where
    subprocess.run(['umount', '-l', str(where)], capture_output=True)


def test_a_full_filesystem_stops_the_run_with_one_line_and_keeps_both_checkpoints(small_filesystem, tmp_path):
    out = small_filesystem / 'run'
    start = time.time()
    proc = subprocess.run([str(YADE), '-n', '-x', str(SCENE), *ARGS, f'out={out}'], capture_output=True, text=True,
                          timeout=300)
    errors = [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith('ERROR: ')]
    assert proc.returncode == 4, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert len(errors) == 1 and 'cannot write' in errors[0] and 'No space left on device' in errors[0], errors
    assert 'free there' in errors[0] and 'rerun the same command' in errors[0]
    assert 'Traceback' not in proc.stdout + proc.stderr and time.time() - start < 240
    assert not (out / 'summary.json').exists() and not list(out.glob('*.tmp*'))
    states = [s for s in (out / 'state.yade.gz', out / 'state.prev.yade.gz') if s.exists()]
    assert states and all(verify_state(s) is None for s in states)
    # space again (the run moved to a larger disk): the same command continues it from its last good state
    moved = tmp_path / 'run'
    shutil.copytree(out, moved)
    done = subprocess.run([str(YADE), '-n', '-x', str(SCENE), *ARGS, f'out={moved}'], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0 and 'continuing from strain' in done.stdout, done.stdout[-2000:] + done.stderr[-2000:]
    assert (moved / 'summary.json').exists()
