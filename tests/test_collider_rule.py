"""When the collider must run again (DiskNewtonIntegrator, docs/lean_state.md): a box holds while its body's
displacement relative to the cell's affine motion, less a drift common to all, stays within its sweep, less the
strain of the cell since the boxes were made times the boxes' size. The mean flow alone never uses the sweep up, so
the collider runs about as often in a tall cell as in a short one (bench: every ~100 steps at n = 1000 and 16 000). What must never happen: a pair of disks that overlap without an interaction, which
the contact loop would then not see. Checked at every step of a fast, dense, cohesive shear through a flip of the
cell and a change of its height, in the lean path's own arrays and with the engines at the top level."""
import pytest


@pytest.mark.parametrize('own_arrays', [True, pytest.param(False, marks=pytest.mark.slow)])  # the scenes' path in make test
def test_every_overlapping_pair_of_disks_has_an_interaction_at_every_step_of_a_fast_shear(scene, own_arrays):
    r = scene('collider_keeps_contacts.py', {'steps': 3000, 'own_arrays': own_arrays})
    print(r)
    assert r['steps'] >= 2999 and r['pairs'] > 100 * r['steps']  # about two overlapping pairs per disk, every step
    assert r['flips'] == 1 and r['height_range'][1] - r['height_range'][0] > 1  # the tilt flipped, the height changed
    assert r['missed'] == 0
    # and the boxes still live long: the collider ran on 77 of the 2999 steps (a margin 30x too wide ran it 13 times
    # and missed 40 295 pairs; judging each body apart, without the common drift, ran it about twice as often)
    assert r['collider_runs'] < 0.04 * r['steps']

