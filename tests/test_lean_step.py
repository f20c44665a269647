"""LeanStep keeps the disks and contacts in arrays of its own between steps (docs/lean_state.md). Against the same
lean engines at the top level, which read and write YADE's objects every step, the trajectory must be the same bit
for bit (the same floating-point operations in the same order) through everything that reads or changes YADE's
objects while the arrays hold the state: a PyRunner in the middle of a run, edits between runs, O.step(),
O.saveTmp/O.loadTmp, a body added. A missed write-back shows at once (the PyRunner sees stale positions, a change is
lost); a missed read-back too (an edit has no effect). tests/test_lean_path.py checks the same path against YADE's
stock engines."""
from pathlib import Path

import pytest


def assert_bit_for_bit(r):
    assert r['bodies'][0] == r['bodies'][1] and r['iter'][0] == r['iter'][1]
    for k in ('dpos', 'dvel', 'dspin', 'dori', 'dforce', 'dtorque', 'dstress'):
        assert r[k] == 0, (k, r[k])
    assert r['contacts_same'] and r['contacts'] > 100


def test_pyrunner_that_reads_positions_and_changes_velocities_and_cohesion_mid_run_sees_and_sets_exact_state(scene):
    r = scene('lean_step_sync.py', {'case': 'pyrunner'})
    print(r)
    assert r['seen'] == 1200 // 37 and r['seen_same']  # what it read: the exact positions, every time
    assert_bit_for_bit(r)
    assert r['syncs'] < 0.3 * 1200  # the arrays are written back around the PyRunner and the collider, not every step
    # what it read of the contacts (overlap, contact point, normal force) was exact too (seen_same), though the contact
    # step stores those outcomes only at its 32 steps, its first (unforeseeable: nDone = 0) and the run's last
    assert r['stores'] == 1200 // 37 + 2


def test_a_pyrunner_on_the_wall_clock_cannot_be_foreseen_so_every_step_stores_the_outcomes_it_reads(scene):
    r = scene('lean_step_sync.py', {'case': 'realperiod'})
    print(r)
    assert r['seen'] == 1200 and r['seen_same'] and r['stores'] == 1200
    assert_bit_for_bit(r)


def test_an_error_after_a_step_that_skipped_the_outcomes_leaves_contacts_recomputed_exactly(scene):
    # the integrator refuses damping after the contact step; the write-back of the error recomputes the outcomes from
    # the arrays, which the integrator had not moved yet: the same overlaps, contact points and forces as stored ones
    r = scene('lean_step_sync.py', {'case': 'exception'})
    print(r)
    assert r['said'] == ['DiskNewtonIntegrator: damping must be 0 (use NewtonIntegrator for numerical damping).']
    assert r['stores'] == 1  # the first run's last step only: the erring step skipped the store
    assert_bit_for_bit(r)


def test_changes_between_two_runs_and_single_steps_reach_the_next_step(scene):
    r = scene('lean_step_sync.py', {'case': 'between_runs'})
    print(r)
    assert r['seen'] == 5 and r['seen_same']
    assert_bit_for_bit(r)


def test_engines_inserted_and_removed_between_runs_are_run_as_the_flat_engines_run_them(scene):
    # LeanStep finds what each of its engines is once per list of engines; the list changed in place must be found anew
    r = scene('lean_step_sync.py', {'case': 'engines_changed'})
    print(r)
    assert r['seen'] == 1200 // 3 // 5 and r['seen_same']
    assert_bit_for_bit(r)


def test_save_and_load_between_runs_continue_the_same_trajectory(scene):
    r = scene('lean_step_sync.py', {'case': 'save_load'})
    print(r)
    assert_bit_for_bit(r)


def test_a_disk_added_between_runs_is_moved_and_touched(scene):
    r = scene('lean_step_sync.py', {'case': 'add_body'})
    print(r)
    assert r['bodies'][0] == 226
    assert_bit_for_bit(r)


def test_deferred_force_reset_keeps_a_force_engines_forces_bit_for_bit(scene):
    # without permanent forces the LeanStep leaves ForceResetter's reset to the next write-back; a ForceEngine (a
    # foreign engine, after ForceResetter, before the contact loop) makes it happen there and adds its forces after it
    a = scene('lean_vs_stock.py', {'case': 'incline', 'pullOff': 10, 'steps': 1000, 'forces': 'engine', 'compare': 'flat'})
    print(a)
    assert a['dpos'] == 0 and a['dvel'] == 0 and a['dspin'] == 0
    assert a['contacts'][0] == a['contacts'][1] > 100


@pytest.mark.parametrize('case', ['shear', 'shear_flip', 'incline'])
def test_lean_step_follows_the_top_level_lean_engines_bit_for_bit(scene, case):
    # the scenes of tests/test_lean_path.py (shear cell with its controller; the same cell flipping, which changes
    # every interaction's periodic image in the scene's prologue and must reach the collider inside the LeanStep;
    # incline with a fixed base, gravity, a ForceEngine, permanent forces and the layer stress every 3 steps), run by a LeanStep and by the same
    # engines at the top level (measured before the LeanStep was a Collider for Cell.flipCell: 5e-13 after the flip);
    # the collider sorts the interactions every 97 steps, which moves every entry of the LeanStep's arrays; it finds the
    # pairs on a grid, on YADE's objects at the top level and on the arrays in the LeanStep (PeriodicGridCollider)
    a = scene('lean_vs_stock.py', {'case': case, 'pullOff': 5 if case == 'shear_flip' else 10, 'sort_period': 97,
                                   'steps': 2400 if case == 'shear_flip' else 1000, 'forces': case == 'incline', 'compare': 'flat'})
    print(a)
    assert a['dpos'] == 0 and a['dvel'] == 0 and a['dspin'] == 0 and a['dstress'] == 0 and a['dori'] == 0
    assert a['contacts'][0] == a['contacts'][1] > 100
    assert a['sorts'][0] == a['sorts'][1] >= 3
    assert a['grid_runs'][0] == a['grid_runs'][1] >= 5
    assert a['slots_moved'] > 100  # the LeanStep's arrays out of id order: the same sums all the same
    if case == 'incline':  # the layer stress integrals, from the arrays inside the LeanStep
        assert a['dlayers'] == 0 and a['layers_max'] > 0
    if case == 'shear_flip':
        assert a['tilt'][0] < 0 and a['tilt'][1] == a['tilt'][0]  # it flipped


def test_a_state_saved_by_the_previous_revision_continues_as_it_would_there(scene):
    # tests/data/lean_shear_state_f0b43e7.yade.gz: a cohesive shear cell on the lean path, 200 steps, saved at f0b43e7
    # (tests/scenes/saved_state.py, case 'save', run from that tree), before DiskContactLoop had reorderPeriod. Attributes
    # added since are not saved (Attr::noSave), so the state loads; 200 steps on it (no reordering before step 1000)
    # give what f0b43e7's own build gave from it: 102 real contacts, height 7.979066419725412
    r = scene('saved_state.py', {'case': 'load', 'path': str(Path(__file__).parent / 'data' / 'lean_shear_state_f0b43e7.yade.gz')})
    assert r['iter'] == 400 and r['engines'] == ['LeanStep']
    assert r['reorder_period'] == 1000  # the default again after a load
    assert r['contacts'] == 102
    assert r['height'] == pytest.approx(7.979066419725412, rel=1e-9)
