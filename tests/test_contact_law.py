"""The contact law inside YADE, checked against theory (tolerances stated in each test)."""
import math

import pytest

KN = 1e4
EQUAL = (0.5, 0.5)
UNEQUAL = (0.4, 0.6)  # a 0.8 d / 1.2 d pair
# YADE's leapfrog gives the viscous force a velocity half a step old: e converges as O(dt) and is 4 %
# low at the scenes' dt = t_c/50 for e = 0.1 (see README); the law is checked where it has converged.
RESTITUTION_DT = 1 / 4000


def theory_duration(e, mstar, kn=KN):
    zeta = 2 * math.sqrt(mstar * kn) * (-math.log(e)) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)
    return math.pi / math.sqrt(kn / mstar - (zeta / (2 * mstar)) ** 2)


@pytest.mark.parametrize('radii', [EQUAL, UNEQUAL], ids=['equal', 'unequal'])
@pytest.mark.parametrize('e', [0.1, 0.5, 0.9])
def test_restitution_matches_e_for_equal_and_unequal_disks(scene, e, radii):
    r = scene('collision.py', {'r1': radii[0], 'r2': radii[1], 'e': e, 'dt_frac': RESTITUTION_DT})
    assert r['restitution'] == pytest.approx(e, rel=5e-3)
    # zeta is per pair: the reduced mass of these two disks
    assert r['mstar'] == pytest.approx(r['m1'] * r['m2'] / (r['m1'] + r['m2']), rel=1e-12)
    assert r['duration'] == pytest.approx(theory_duration(e, r['mstar']), rel=1e-2)


@pytest.mark.parametrize('e', [0.1, 0.5, 0.9])
def test_extrapolated_overlap_rate_gives_e_at_default_step(scene, e):
    r = scene('collision.py', {'r1': 0.4, 'r2': 0.6, 'e': e, 'dt_frac': 1 / 50, 'extrapolate': True})
    assert r['restitution'] == pytest.approx(e, rel=5e-3)


def test_half_step_rate_restitution_error_is_first_order(scene):
    err = [abs(scene('collision.py', {'r1': 0.5, 'r2': 0.5, 'e': 0.5, 'dt_frac': f})['restitution'] - 0.5)
           for f in (1 / 100, 1 / 200)]
    print(f'e = 0.5: error {err[0]:.2e} at t_c/100, {err[1]:.2e} at t_c/200')
    assert 1.5 < err[0] / err[1] < 2.5


def test_elastic_collision_conserves_energy_at_default_step(scene):
    r = scene('collision.py', {'r1': 0.4, 'r2': 0.6, 'e': 1.0, 'dt_frac': 1 / 50})
    assert r['zeta'] == 0
    print(f"energy after / before at dt = t_c/50: {r['energy_ratio']:.8f}")
    assert abs(r['energy_ratio'] - 1) < 1e-3


def test_cohesive_pair_pulls_off_at_nc_at_h_nc_over_kn(scene):
    kn, nc = KN, 20.0
    r = scene('pull_apart.py', {'kn': kn, 'pullOff': nc, 'steps': 6000})
    h, n = r['h'], r['N']
    k = min(range(len(n)), key=n.__getitem__)
    assert n[k] == pytest.approx(-nc, rel=5e-3)          # largest attraction is Nc to 0.5 %
    assert h[k] == pytest.approx(nc / kn, rel=2e-2)       # reached at h = Nc/kn (curve flat there)
    # zero force at h = 4 Nc/kn: the sign change of N brackets it
    cross = [j for j in range(1, len(n)) if n[j - 1] > 0 >= n[j]]
    assert len(cross) == 1
    assert 4 * nc / kn == pytest.approx(h[cross[0]], abs=2 * (h[0] - h[1]))
    # the force on the bodies is the contact's: N along the normal on body 2
    assert r['force_on_2'][k] == pytest.approx(n[k], rel=1e-9)
    # no force once h <= 0: the contact is gone and the bodies feel nothing
    last = max(j for j, c in enumerate(r['n_real']) if c)
    assert h[-1] > 0
    assert all(c == 0 for c in r['n_real'][last + 1:]) and last < len(r['n_real']) - 10
    assert all(f == 0 for f in r['force_on_2'][last + 1:])


@pytest.mark.parametrize('nc,h', [(0.0, 1e-3), (2.0, 4 * 2.0 / KN)], ids=['cohesionless', 'at-zero-total-N'])
def test_sliding_contact_saturates_at_mu_kn_h(scene, nc, h):
    mu = 0.4
    r = scene('sliding.py', {'kn': KN, 'pullOff': nc, 'mu': mu, 'h': h})
    assert r['kt'] == pytest.approx(0.5 * KN) and r['ks'] == r['kt']
    assert r['T'] == pytest.approx(mu * KN * r['h'], rel=1e-9)
    assert r['elastic'] == pytest.approx(KN * r['h'], rel=1e-12)
    if nc:
        assert abs(r['N']) < 1e-3 * nc * 4   # total normal force ~ 0 ...
        assert r['T'] == pytest.approx(4 * mu * nc, rel=2e-3)  # ... yet |T| = 4 mu Nc
    # torque from T on body 1 about its centre: lever (r - h/2)
    assert abs(r['torque_z']) == pytest.approx((0.5 - r['h'] / 2) * r['T'], rel=1e-6)


def test_disk_stays_in_plane_and_spins_with_disk_inertia(scene):
    rad, rho = 0.6, 4 / math.pi
    r = scene('disk_motion.py', {'r': rad, 'density': rho})
    m = rho * math.pi * rad ** 2
    assert r['mass'] == pytest.approx(m, rel=1e-12)
    assert r['inertia'][2] == pytest.approx(0.5 * m * rad ** 2, rel=1e-12)
    assert r['pos'][2] == 0 and r['vel'][2] == 0
    assert r['angVel'][0] == 0 and r['angVel'][1] == 0
    assert r['angVel'][2] == pytest.approx(0.7 * r['time'] / (0.5 * m * rad ** 2), rel=1e-9)
    assert r['vel'][0] == pytest.approx(0.3 * r['time'] / m, rel=1e-9)


@pytest.mark.parametrize('homo', [1, 2])
@pytest.mark.parametrize('nc', [0.0, 5.0], ids=['cohesionless', 'cohesive'])
def test_contact_across_sheared_periodic_boundary_feels_same_forces_as_in_bulk(scene, nc, homo):
    steps = scene('sheared_boundary.py', {'shear_rate': 0.5, 'pullOff': nc, 'homoDeform': homo, 'steps': 100})
    for bulk, edge in steps:
        assert bulk['cellDist'] == [0, 0, 0] and edge['cellDist'] != [0, 0, 0]
        assert edge['h'] == pytest.approx(bulk['h'], rel=1e-6)
        assert edge['N'] == pytest.approx(bulk['N'], rel=1e-6, abs=1e-9)
        for a, b in zip(edge['f1'] + edge['t1'] + edge['T'], bulk['f1'] + bulk['t1'] + bulk['T']):
            assert a == pytest.approx(b, rel=1e-6, abs=1e-6 * max(1.0, abs(bulk['N'])))


BAD = [('kn', 0.0), ('kn', -1.0), ('kn', float('nan')), ('restitution', 0.0), ('restitution', 1.5),
       ('restitution', -0.1), ('pullOff', -1.0), ('frictionCoeff', -0.1), ('ktOverKn', -0.5), ('density', 0.0)]
RANGES = {'kn': '> 0', 'restitution': '(0, 1]', 'pullOff': '>= 0', 'frictionCoeff': '>= 0', 'ktOverKn': '>= 0',
          'density': '> 0'}


def test_bad_parameters_raise_clear_errors(scene):
    out = scene('bad_parameters.py', BAD)
    for name, value, messages in out:
        for msg in messages:  # at construction, then on assignment
            assert msg is not None, f'{name}={value} was accepted'
            assert f'CohesiveTensileMat.{name}' in msg and RANGES[name] in msg, msg
