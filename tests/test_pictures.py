"""Pictures of the flow (yade_scripts/export_state.py, analysis/snapshots.py): a saved state exported with its disks
wrapped into the periodic cell and read back by VTK's own reader, its picture, a movie, and the space-time map of
the local shear rate (1 everywhere in a homogeneous flow, a peak in a band)."""
import json
import subprocess

import numpy as np
import pytest

from conftest import REPO, YADE

SHEAR = REPO / 'yade_scripts' / 'plane_shear.py'
EXPORT = REPO / 'yade_scripts' / 'export_state.py'


@pytest.fixture(scope='module')
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp('pictures')
    run = root / 'run'
    proc = subprocess.run([str(YADE), '-n', '-x', str(SHEAR), 'I=0.2', 'eta=10', 'n=100', 'strain=2', 'transient_strain=0.5',
                           'state_every=0', f'out={run}'], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = root / 'export'
    proc = subprocess.run([str(YADE), '-n', '-x', str(EXPORT), str(run), str(out), 'frames=5', 'every=50'],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 and 'RESULT' in proc.stdout, proc.stdout[-2000:] + proc.stderr[-2000:]
    return run, out


READ_VTK = """
import json, sys, vtk
def read(path):
    r = vtk.vtkPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()
d, c = read(sys.argv[1]), read(sys.argv[2])
radius = d.GetPointData().GetArray('radius')
print(json.dumps({'points': [d.GetPoint(k) for k in range(d.GetNumberOfPoints())],
                  'radius': [radius.GetValue(k) for k in range(d.GetNumberOfPoints())], 'lines': c.GetNumberOfLines()}))
"""


def test_vtk_files_read_back_with_every_disk_inside_the_cell_and_every_contact(exported):
    # VTK's reader sets the process's locale to "C", which would make later tests decode their output as ASCII:
    # it reads in a process of its own
    _, out = exported
    proc = subprocess.run(['/usr/bin/python3', '-c', READ_VTK, str(out / 'disks.vtk'), str(out / 'contacts.vtk')],
                          capture_output=True, text=True, timeout=120)
    if proc.returncode and 'No module named' in proc.stderr:
        pytest.skip("Debian's python3-vtk9 is missing (make setup installs it)")
    assert proc.returncode == 0, proc.stderr[-2000:]
    got = json.loads(proc.stdout)
    snap = dict(np.load(out / 'state.npz'))
    pts = np.array(got['points'])
    assert len(pts) == 100 == len(snap['x'])
    assert np.all((pts[:, 0] >= 0) & (pts[:, 0] < snap['L']) & (pts[:, 1] >= 0) & (pts[:, 1] < snap['H']))
    assert np.allclose(got['radius'], snap['r']) and 0.4 <= snap['r'].min() <= snap['r'].max() <= 0.6
    assert got['lines'] == len(snap['force']) > 50
    # a contact's line joins overlapping disks: its length is below the sum of their radii
    lengths = np.linalg.norm(snap['seg'][:, 1] - snap['seg'][:, 0], axis=1)
    assert np.all(lengths < 2 * 0.6) and np.all(lengths > 2 * 0.4 * 0.9)


def test_the_state_picture_and_the_movie_are_made(exported, tmp_path):
    import shutil
    _, out = exported
    png = subprocess.run(['/usr/bin/python3', '-m', 'analysis.snapshots', 'state', str(out), str(tmp_path / 's.png')],
                         cwd=REPO, capture_output=True, text=True, timeout=120)
    assert png.returncode == 0 and (tmp_path / 's.png').stat().st_size > 10000, png.stderr
    if not shutil.which('ffmpeg'):
        pytest.skip('ffmpeg missing (make setup installs it)')
    mp4 = subprocess.run(['/usr/bin/python3', '-m', 'analysis.snapshots', 'movie', str(out), str(tmp_path / 'm.mp4')],
                         cwd=REPO, capture_output=True, text=True, timeout=300)
    assert mp4.returncode == 0, mp4.stderr
    frames = subprocess.run(['ffprobe', '-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries',
                             'stream=nb_read_frames', '-of', 'csv=p=0', str(tmp_path / 'm.mp4')], capture_output=True, text=True)
    assert frames.stdout.strip() == '5'


def test_local_shear_rate_is_one_in_a_homogeneous_flow_and_peaks_in_a_band():
    from analysis.snapshots import local_shear_rate
    layers = 8
    y = (np.arange(layers) + 0.5) / layers
    strain = np.arange(100) * 0.1
    linear = np.tile(y, (100, 1))
    _, _, rate = local_shear_rate(strain, linear)
    assert np.allclose(rate, 1.0)
    band = np.tile(np.clip((y - 0.4) / 0.25, 0, 1), (100, 1))  # all the shear between y = 0.4 and 0.65
    _, _, rate = local_shear_rate(strain, band)
    assert rate[0].argmax() in (3, 4) and rate[0].max() > 3 and rate[0][0] == 0
