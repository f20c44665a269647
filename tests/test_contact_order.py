"""SpatiallyOrderedCollider: the interaction container sorted by where each interaction's first disk is, so that the
contact loop, which follows the container, reads neighbouring disks one after the other however the disks are
numbered. Sorting changes the order of the contact forces' sums and nothing else: the flow is the same to round-off
(as the lean path against YADE's stock engines, tests/test_lean_path.py; bit for bit between a LeanStep and the same
engines at the top level, tests/test_lean_step.py), and the collider still finds every contact."""
import pytest


def test_sorting_puts_consecutive_contacts_next_to_each_other_and_moves_the_flow_by_round_off_only(scene):
    # 400 disks numbered at random, sheared 1500 steps under pressure, sorted every 100 steps or never. Measured: the
    # mean distance between consecutive interactions' first disks 6.3 unsorted (the collider's first sweep along x
    # leaves them in order of x, each at any height: about a third of the side 19.6) and 0.42 sorted; the runs apart
    # by 1e-11 in position, 7e-10 in velocity (vmax 6.4) and 3e-9 in spin
    r = scene('sorted_interactions.py', {'n': 400, 'steps': 1500, 'sort_period': 100})
    print(r)
    assert r['sorts'][0] == 0 and r['sorts'][1] >= 5
    assert r['gap'][1] < 1.0 < 0.2 * r['side'] < r['gap'][0]
    assert r['contacts'][0] == r['contacts'][1] > 400 and r['interactions'][0] == r['interactions'][1]
    assert r['dpos'] < 1e-8
    assert r['dvel'] < 1e-7 * r['vmax']
    assert r['dspin'] < 1e-6


def test_the_collider_misses_no_contact_with_the_interactions_sorted_every_few_steps(scene):
    # the erase of an interaction finds it by its index in the container (Interaction.linIx), which the sort must
    # set anew. sortPeriod = 7, shorter than the collider's interval: sorted at each of its runs, through a fast shear
    # and a flip of the cell, every overlapping pair checked at every step
    r = scene('collider_keeps_contacts.py', {'steps': 3000, 'sort_period': 7})
    print(r)
    assert r['steps'] >= 2999 and r['pairs'] > 100 * r['steps'] and r['flips'] == 1
    assert r['sorts'] == r['collider_runs'] > 20
    assert r['missed'] == 0


@pytest.mark.parametrize('bad', [-1, 2.5])
def test_a_bad_sort_period_stops_before_the_first_step_naming_it(scene, bad):
    with pytest.raises(AssertionError, match=r'sort_period = .* is out of range: must be an integer >= 0'):
        scene('sorted_interactions.py', {'n': 100, 'steps': 10, 'sort_period': bad})
