"""The lean 2D path (DiskContactLoop, DiskNewtonIntegrator) against YADE's stock engines.

Both paths compute the same thing with the floating-point operations in another order, so from the same
state they must stay together to round-off: measured 4e-10 in velocity and 1e-11 in position after
2000 steps of a dense cohesive sheared cell (vmax 1.7). The bounds below leave a factor of 100 to 1000
for another compiler or machine, and are still 7 orders of magnitude below any physical difference.
"""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

STEPS = 2000


@pytest.mark.parametrize('convert', [False, True], ids=['fresh', 'converted_after_reload'])
@pytest.mark.parametrize('case', ['shear', 'incline'])
def test_lean_path_follows_stock_engines_step_by_step(scene, case, convert):
    # converted: a saved state's collider keeps the integrator it asks for displacements; left pointing at the
    # replaced stock one, it never ran again and the contacts faded (measured: 268 left of 997 in 5000 steps)
    r = scene('lean_vs_stock.py', {'case': case, 'pullOff': 10, 'steps': STEPS, 'convert': convert})
    print(r)
    assert r['contacts'][0] == r['contacts'][1] > 100
    assert r['dpos'] < 1e-8
    assert r['dvel'] < 1e-7 * r['vmax']
    assert r['dspin'] < 1e-6
    assert r['dori'] < 1e-8 and r['tilted'] >= 10  # orientations too, of disks turned about z and of disks tilted off it
    assert r['height'][0] == pytest.approx(r['height'][1], rel=1e-10)
    # the contacts' objects, which the lean path makes only at a write-back: begun at the same step as on the stock
    # path (but where the two paths' last bits put a first touch one step apart), the same constants and radii to
    # rounding, the overlap and normal force as close as the positions
    assert r['contacts_in_both'] >= 0.99 * r['contacts'][0]
    assert r['made_real_differs'] <= 0.01 * r['contacts_in_both']
    assert r['dconstants'] < 1e-12
    assert r['doverlap'] < 1e-8 and r['dnormal'] < 1e-6
    if case == 'shear':  # the controller's stress, summed by the contact loop on the lean path
        assert r['dstress'] < 1e-8 * r['stress_yy']


def test_lean_path_follows_a_cell_flip_and_a_cohesion_change_from_python(scene):
    # the lean loop keeps a copy of the contacts: a flip of the cell changes every interaction's periodic image,
    # and plane_shear.py changes the contacts' pullOff from Python; both must reach the law (measured before the
    # fix: the flip made the lean run diverge from the stock one, and a cached pullOff stayed 0)
    r = scene('lean_vs_stock.py', {'case': 'shear_flip', 'pullOff': 5, 'steps': 2400})
    print(r)
    assert r['tilt'][0] < 0 and r['tilt'][1] == pytest.approx(r['tilt'][0], rel=1e-12)  # it flipped, in both
    # the lean arrays hold the disks out of id order (put in the contacts' order at steps 0, 1000 and 2000, with
    # contacts under way): the forces still reach the right bodies
    assert r['slots_moved'] > 100
    assert r['contacts'][0] == r['contacts'][1] > 100
    assert r['dpos'] < 1e-8
    assert r['dvel'] < 1e-7 * r['vmax']
    assert r['dstress'] < 1e-8 * r['stress_yy']


def test_lean_path_adds_its_contact_forces_to_other_engines_and_permanent_forces(scene):
    # the lean loop puts its forces straight into YADE's summed force arrays: an engine's forces (ForceEngine, before
    # it in the step) and permanent forces and torques (O.forces.setPermF/setPermT) must still count, as on the stock path
    r = scene('lean_vs_stock.py', {'case': 'incline', 'pullOff': 10, 'steps': STEPS, 'forces': True})
    print(r)
    assert r['contacts'][0] == r['contacts'][1] > 100
    assert r['dpos'] < 1e-8
    assert r['dvel'] < 1e-7 * r['vmax']
    assert r['dspin'] < 1e-6


def test_lean_path_refuses_what_it_does_not_integrate(scene):
    r = scene('lean_refuses.py', {})
    assert "blockedDOFs 'zXY'" in r['free_in_z']
    assert 'out of the plane z = 0' in r['off_plane']
    assert 'damping must be 0' in r['damping']
    assert 'not a Sphere' in r['clump'] or 'clumps are not supported' in r['clump']  # the clump's own body, or its members
    assert 'body #1 is not a Sphere of CohesiveTensileMat' in r['material_swapped']  # at its new contact with #2
    assert r['reorder_period'] == "DiskContactLoop.reorderPeriod = -1 is out of range: must be >= 0 (0: the ids' order)"
    assert r['reorder_period_built'] == "DiskContactLoop.reorderPeriod = -3 is out of range: must be >= 0 (0: the ids' order)"
    assert r['disks'] is None


@pytest.mark.parametrize('action, least', [('DiskContactLoop', 8), ('DiskNewtonIntegrator', 4)])
def test_lean_loops_prefetch_the_bodies_in_the_built_plugin(action, least):
    # not physics, but it was lost once without a trace: GCC found the prefetch helper "pure" and deleted its calls,
    # and only the machine code showed it. Counted today: 10 in the contact loop, 4 in the integrator.
    plugin = Path(__file__).resolve().parent.parent / 'build' / 'plugin' / 'libcohesive_law.so'
    if not shutil.which('objdump'):
        pytest.skip('objdump (binutils) is not installed')
    assert plugin.exists(), f'{plugin} is missing: run `make plugin`'
    code = subprocess.run(['objdump', '-d', '-C', str(plugin)], capture_output=True, text=True, check=True).stdout
    body = re.search(rf'<yade::{action}::action\(\)>:\n(.*?)\n\n', code, re.S)
    assert body, f'{action}::action is not in {plugin}'
    assert len(re.findall(r'\bprefetcht0\b', body.group(1))) >= least


def test_collider_in_a_tilted_cell_runs_far_less_and_misses_no_contact(scene):
    """Where shear rate x tilt >= 1 (NewtonIntegrator's rule ran the collider every step there), the lean
    integrator asks for it only when a body's displacement plus the growth of its box's skew enlargement
    reaches its sweep length. Against the collider run every step (no Verlet distance), over 3000 steps of a
    cell sheared at 0.3 with a tilt of 0.4 to 1.2 L: the same contacts (the pairs found overlapping by brute
    force but not in contact are the same few, those that touch during the step's motion) and the same
    trajectory to round-off, which a missed contact would change at once."""
    lean = scene('tilted_collider.py', {'steps': 3000})
    reference = scene('tilted_collider.py', {'steps': 3000, 'every_step': True})
    assert reference['collider_runs'] == 3000 and lean['min_rate_tilt'] >= 0.9
    assert lean['collider_runs'] < 0.2 * 3000
    assert lean['missing'] == reference['missing'] and lean['mean_contacts'] == reference['mean_contacts']
    # the two runs sum the contacts in another order; the round-off grows in the dense flow, to 0.9e-8 and 1.3e-8 d here
    # with two builds of the same code. A contact missed for one step moves its disks by ~kn h dt^2 / m ~ 1e-5 d.
    assert np.abs(np.array(lean['positions']) - np.array(reference['positions'])).max() < 1e-7
