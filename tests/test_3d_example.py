"""The law in one's own 3D scene (examples/hanging_sphere_3d.py, on YADE's stock engines with boxes and walls): a
sphere hangs under a fixed one by cohesion if and only if the pull-off force exceeds its weight, Bo_g = Nc/(m g) > 1
(the contact's largest attraction is Nc), and a sphere dropped on a box floor rests on it instead of passing through."""
import json
import subprocess

import pytest

from conftest import REPO, YADE


def example(name, bo):
    """The RESULT line of examples/<name>.py at Bo_g = bo."""
    proc = subprocess.run([str(YADE), '-n', '-x', str(REPO / 'examples' / f'{name}.py'), f'Bo={bo}'],
                          capture_output=True, text=True, timeout=600)
    line = next((l for l in proc.stdout.splitlines() if l.startswith('RESULT ')), None)
    assert proc.returncode == 0 and line, proc.stdout[-2000:] + proc.stderr[-2000:]
    return json.loads(line[len('RESULT '):])


@pytest.mark.parametrize('bo', [0.9, 0.98, 1.02, 1.1])
def test_a_sphere_hangs_by_cohesion_if_and_only_if_the_bond_number_exceeds_one(bo):
    r = example('hanging_sphere_3d', bo)
    assert r['held'] == (bo > 1), r
    if r['held']:
        assert -0.01 < r['gap'] < 0  # still in contact, a small overlap
    else:
        assert r['gap'] > 10  # gone: it fell
    assert 0.49 < r['floor_rest_height'] < 0.5  # on the box floor: overlapping it by a little, not through it


def test_a_cohesionless_column_collapses_and_a_strongly_cohesive_one_stands():
    """A 4 x 4 x 8 column of spheres on a floor: cohesionless, it spreads to one layer (spheres roll away: no rolling
    friction); at Bo_g = 100 it keeps most of its height and its footprint (measured: 6.6 of 8 d, after its gaps
    closed)."""
    loose, bonded = example('column_collapse_3d', 0), example('column_collapse_3d', 100)
    assert loose['height'] < 1.5 and loose['spread'] > 5 * loose['spread0']
    assert bonded['height'] > 0.7 * bonded['height0'] and bonded['spread'] < 2 * bonded['spread0']
