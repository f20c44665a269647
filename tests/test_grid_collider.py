"""PeriodicGridCollider: the overlapping boxes of a periodic cell found on a grid, the same pairs and periodic images as
YADE's sweep and prune, and the same container and boxes from a LeanStep's arrays as from YADE's objects."""
import pytest


def pairs(interactions):
    return {(min(a, b), max(a, b)): (tuple(image), real) for a, b, image, real in interactions}


@pytest.fixture(scope='module')
def sheared(request):
    from conftest import run_scene
    return run_scene('grid_collider.py', {'steps': 1500})


def test_grid_finds_the_pairs_and_periodic_images_sweep_and_prune_finds_in_a_sheared_cell(sheared):
    ways, grid = sheared['ways'], sheared['ways']['grid']
    assert sheared['shear_grid_runs'] > 20  # the shear itself ran on the grid
    assert sheared['x_range'][1] - sheared['x_range'][0] > 1.1 * sheared['width']  # disks beyond the first period
    assert abs(sheared['tilt']) > 0.1  # boxes enlarged for a sheared cell
    assert grid['grid_runs'] == 1 and ways['sweep']['grid_runs'] == 0
    assert grid['potential'] > 300  # pairs whose boxes overlap without contact, besides the contacts
    assert pairs(grid['interactions']) == pairs(ways['sweep']['interactions'])
    assert len(grid['interactions']) == len(ways['sweep']['interactions'])
    assert grid['boxes'] == ways['sweep']['boxes']  # YADE's dispatcher made both


def test_grid_on_lean_arrays_makes_the_container_and_boxes_of_the_grid_on_objects_bit_for_bit(sheared):
    lean, grid = sheared['ways']['lean'], sheared['ways']['grid']
    assert lean['grid_runs'] == 1
    assert lean['interactions'] == grid['interactions']  # the same order too
    assert lean['boxes'] == grid['boxes']  # min, max, refPos, sweepLength, lastUpdateIter, from LeanState::gridRun


def test_adaptive_sweep_is_left_to_sweep_and_prune():
    from conftest import run_scene
    r = run_scene('grid_collider.py', {'steps': 300, 'target_interv': 100})
    assert r['shear_grid_runs'] == 0 and r['added'] == 0
    assert pairs(r['ways']['grid']['interactions']) == pairs(r['ways']['sweep']['interactions'])
