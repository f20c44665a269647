"""analysis.rigid_limit tells a saturating mu*(kappa) from a power law, and recovers the rigid limit it was made with."""
import csv
import json

import numpy as np
import pytest

from analysis import rigid_limit
from analysis.closed_form import mu_model

KAPPAS = (1e4, 1e5, 1e6, 1e7)


def write_points(path, mu_of, rng, rel_err=0.005):
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, ['eta', 'kappa', 'I', 'mu', 'mu_err', 'steady', 'homogeneous'])
        w.writeheader()
        for eta in (10, 30, 70):
            for I in (0.025, 0.1, 0.2):
                for k in KAPPAS:
                    mu = mu_of(eta, I, k)
                    err = rel_err * mu
                    w.writerow({'eta': eta, 'kappa': k, 'I': I, 'mu': mu + rng.normal(0, err), 'mu_err': err, 'steady': 1, 'homogeneous': 1})


def saturating(eta, I, k):
    return 0.3 + I + 0.002 * eta + 0.02 * eta * (k / 1e4) ** -0.45


def power(eta, I, k):
    return (0.3 + I + 0.02 * eta) * (k / 1e4) ** -(0.002 * eta)


def test_saturating_points_give_back_their_rigid_limit_and_exponent(tmp_path):
    write_points(tmp_path / 'points.csv', saturating, np.random.default_rng(1))
    rigid_limit.main([str(tmp_path / 'points.csv'), '--out', str(tmp_path / 'r.json')])
    r = json.loads((tmp_path / 'r.json').read_text())
    assert r['verdict'].startswith('saturating')
    assert r['saturating']['beta'] == pytest.approx(0.45, abs=4 * r['saturating']['beta_err'])
    z = [(s['mu_inf'] - (0.3 + s['I'] + 0.002 * s['eta'])) / s['mu_inf_err'] for s in r['series']]
    assert np.sqrt(np.mean(np.square(z))) < 2  # within their errors (9 series)
    assert r['falls_with_eta'] == []  # its limits grow with eta
    own = [(s['own_beta']['mu_inf'] - (0.3 + s['I'] + 0.002 * s['eta'])) / s['own_beta']['mu_inf_err'] for s in r['series']]
    assert np.sqrt(np.mean(np.square(own))) < 2.5  # each series alone (4 stiffnesses, 1 dof) finds its limit too


def test_a_limit_that_falls_as_cohesion_grows_is_flagged():
    row = lambda eta, I, m, e: {'eta': eta, 'I': I, 'mu_inf': m, 'mu_inf_err': e}  # noqa: E731
    rows = [row(2, 0.1, 0.437, 0.003), row(5, 0.1, 0.431, 0.003), row(30, 0.1, 0.381, 0.012),  # as measured to 1e6
            row(2, 0.2, 0.529, 0.003), row(30, 0.2, 0.60, 0.02)]
    assert rigid_limit.falls_with_eta(rows) == [(0.1, 5, 30, 0.431, 0.381)]  # 5 -> 30 by 4 errors; 2 -> 5 by 1.4 only


def test_the_excess_over_the_weak_cohesion_plateau_decays_with_its_own_exponent():
    # weak cohesion flat in kappa at 0.43; strong cohesion 0.43 + 0.5 (kappa/1e4)^-0.6
    rows = [{'eta': eta, 'I': 0.1, 'mu_inf': 0.43, 'mu_inf_err': 0.003, 'kappas': list(KAPPAS),
             'mu': [0.43 + (0.5 * (k / 1e4) ** -0.6 if eta > 5 else 0) for k in KAPPAS], 'mu_err': [0.002] * len(KAPPAS)}
            for eta in (2, 5, 30)]
    out = rigid_limit.excess_over_plateau(rows)[0.1]
    assert out['plateau'] == pytest.approx(0.43)
    assert [q['slope'] for q in out['series'][30]] == pytest.approx([-0.6] * 3)
    assert out['series'][30][-1]['err'] > out['series'][30][0]['err']  # the excess shrinks to the plateau's error


def test_power_law_points_are_called_a_power_law(tmp_path):
    write_points(tmp_path / 'points.csv', power, np.random.default_rng(2))
    rigid_limit.main([str(tmp_path / 'points.csv'), '--out', str(tmp_path / 'r.json')])
    assert json.loads((tmp_path / 'r.json').read_text())['verdict'].startswith('power')


def test_too_few_stiffnesses_is_said_not_failed(tmp_path):
    with open(tmp_path / 'points.csv', 'w') as f:
        f.write('eta,kappa,I,mu,mu_err,steady,homogeneous\n10,1e4,0.1,0.6,0.01,1,1\n')
    rigid_limit.main([str(tmp_path / 'points.csv'), '--out', str(tmp_path / 'r.json')])
    assert 'too few' in json.loads((tmp_path / 'r.json').read_text())['error']


def test_points_measured_above_P_are_compared_at_their_nominal_state(tmp_path):
    # a cell whose <syy> sat at s P flowed at I/sqrt(s), eta/s, kappa/s: points drawn there from a known form, the
    # stiffest furthest above P (as the dilating kappa = 1e7 cells), are read back at their nominal state
    p = [0.27, 1.4, -1.5, 0.004, 0.045, 0.06, 0.5, 0.4, 0.7, 1.0]
    over = {1e4: 1.0, 1e5: 1.01, 1e6: 1.02, 1e7: 1.05}
    with open(tmp_path / 'points.csv', 'w', newline='') as f:
        w = csv.DictWriter(f, ['eta', 'kappa', 'I', 'mu', 'mu_err', 'syy_over_P', 'steady', 'homogeneous'])
        w.writeheader()
        for eta in (10, 70):
            for I in (0.025, 0.2):
                for k, s in over.items():
                    w.writerow({'eta': eta, 'kappa': k, 'I': I, 'mu': mu_model(p, I / np.sqrt(s), eta / s, k / s),
                                'mu_err': 0.002, 'syy_over_P': s, 'steady': 1, 'homogeneous': 1})
    (tmp_path / 'law.json').write_text(json.dumps({'closed_form': {'mu': {'params': p}}}))
    for law, read_at in ((['--law', str(tmp_path / 'law.json')], 'nominal'), ([], 'measured')):
        rigid_limit.main([str(tmp_path / 'points.csv'), '--out', str(tmp_path / 'r.json'), *law])
        r = json.loads((tmp_path / 'r.json').read_text())
        assert r['read_at'].startswith(read_at)
        shift = [m - mu_model(p, s['I'], s['eta'], k) for s in r['series'] for k, m in zip(s['kappas'], s['mu'])]
        if law:
            assert np.max(np.abs(shift)) < 1e-12
        else:  # at 1.05 P the stiff strong-cohesion points read up to several errors low
            assert np.min(shift) < -2 * 0.002
