"""When the collider must run again (DiskNewtonIntegrator, docs/lean_state.md): a box holds while its body's
displacement relative to the cell's affine motion, less a drift common to all, stays within its sweep, less the
strain of the cell since the boxes were made times the boxes' size. The mean flow alone never uses the sweep up, so
the collider runs about as often in a tall cell as in a short one (bench, every box swept by 0.1 r_min: every ~300
steps at n = 1000 and ~210 at 16 000). What must never happen: a pair of disks that overlap without an interaction, which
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
    # every box swept by the full verletDist (contact_engines.COLLIDER_TARGET_INTERV): with YADE's default targetInterv
    # a body slow in the lab frame got a smaller sweep (0.31-1 of it in the benchmark cell at n = 16 000), and its box
    # ran the collider sooner whatever verletDist
    assert r['sweeps'] == pytest.approx([r['verlet'], r['verlet']], rel=1e-12)



def test_every_overlapping_pair_has_an_interaction_in_a_gravity_flow_on_fixed_disks_in_an_affine_cell(scene):
    # a cell with homoDeform = 1 that does not deform, its bottom row fixed (boxes without sweep), the rest flowing
    # down a 30 deg slope under g = 2: the fixed disks pin the common shift to zero. With a strict test of the shift
    # they ran the collider on 2978 of the 2999 steps, on 187 with boxes of no sweep for the fixed disks (YADE's
    # targetInterv sizes a sweep by the body's own motion); with every box swept alike it runs on 113, and no pair is
    # missed
    r = scene('collider_keeps_contacts.py', {'case': 'gravity', 'steps': 3000})
    print(r)
    assert r['steps'] >= 2999 and r['pairs'] > 100 * r['steps'] and r['vmax'] > 2
    assert r['missed'] == 0
    assert r['sweeps'] == pytest.approx([r['verlet'], r['verlet']], rel=1e-12)  # the fixed disks' too
    assert r['collider_runs'] < 0.05 * r['steps']
