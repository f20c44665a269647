"""The closed form of the law (analysis.closed_form) and its predictor (analysis.predict) on synthetic points drawn
from a known law: the fit finds it back, the held-out points are predicted within their errors, the predictor
names extrapolations and the banded region, and bad arguments get one line."""
import json
import math
import subprocess

import numpy as np
import pytest

from analysis.closed_form import HELD_OUT_KAPPAS, MODELS, closed_form, evaluate, fit, mu_model, nu_model, step
from conftest import REPO

TRUE_MU = [0.27, 1.4, -1.5, 0.004, 0.045, 0.06, 0.5, 0.4, 0.7, 1.0]
TRUE_NU = [0.81, 0.28, 0.09, 0.027, 0.17, 0.46, 0.09, -1.2, 0.6]


def synthetic_rows(rng, rel_err=0.01):
    rows = []
    for kappa in (1e3, 1e4, 1e5, 1e6, *HELD_OUT_KAPPAS):
        for eta in (0, 0.5, 2, 5, 10, 30, 50, 70):
            if kappa in HELD_OUT_KAPPAS and eta != 30:
                continue
            for I in (0.01, 0.025, 0.05, 0.1, 0.2):
                banded = eta > 0 and 4 * eta / kappa >= 0.02
                mu, nu = mu_model(TRUE_MU, I, eta, kappa), nu_model(TRUE_NU, I, eta, kappa)
                rows.append({'I': I, 'eta': eta, 'kappa': kappa, 'steady': 1, 'homogeneous': int(not banded),
                             'mu': mu * (1 + rel_err * rng.normal()), 'mu_err': rel_err * mu,
                             'nu': nu * (1 + 0.1 * rel_err * rng.normal()), 'nu_err': 0.1 * rel_err * nu})
    return rows


@pytest.fixture(scope='module')
def law():
    return closed_form(synthetic_rows(np.random.default_rng(3)))


@pytest.mark.parametrize('q, true', [('mu', TRUE_MU), ('nu', TRUE_NU)])
def test_rigid_grains_keep_the_step_and_lose_the_attractions_own_part(q, true):
    f, names = MODELS[q]['f'], MODELS[q]['names']
    J, eta_J = true[names.index('J')], true[names.index('eta_J')]
    sign = 1 if q == 'mu' else -1
    for I in (0.025, 0.2):
        for eta in (2.0, 70.0):
            rigid = f(true, I, eta, math.inf)
            assert rigid == pytest.approx(f(true, I, 0.0, math.inf) + sign * J * step(eta, eta_J), abs=1e-12)
            assert abs(f(true, I, eta, 1e6) - rigid) > abs(f(true, I, eta, 1e8) - rigid) > 0  # the excess fades with kappa
            assert MODELS[q]['excess'](true, I, eta, 1e4) == pytest.approx(sign * (f(true, I, eta, 1e4) - f(true, I, 0.0, 1e4))
                                                                           - J * step(eta, eta_J), abs=1e-12)


def test_the_fit_finds_a_known_law_back_within_its_errors(law):
    mu = law['mu']
    err = np.sqrt(np.diag(mu['cov']))
    z = (np.array(mu['params']) - TRUE_MU) / err
    assert np.all(np.abs(z) < 4), dict(zip(mu['names'], z.round(1)))
    assert 0.5 < mu['chi2_per_dof'] < 1.6  # the right form: chi2/dof ~ 1 (noise 1 %, ~150 points)
    assert mu['loo_rel_rms'] < 0.02 and law['nu']['loo_rel_rms'] < 0.003


def test_held_out_stiffnesses_are_predicted_within_their_errors(law):
    z = np.array([h['mu_z'] for h in law['held_out']])
    assert len(z) >= 5 and np.sqrt(np.mean(z ** 2)) < 2 and np.all(np.abs(z) < 4), z


def test_the_stiffest_kappa_is_predicted_by_a_fit_without_it(law):
    stiffest = law['stiffest_predicted']
    z = np.array([h['mu_z'] for h in stiffest['points']] + [h['nu_z'] for h in stiffest['points']])
    assert stiffest['kappa'] == 1e6 and len(z) >= 10 and np.all(np.abs(z) < 4) and np.sqrt(np.mean(z ** 2)) < 2, z


def test_each_point_is_fitted_at_its_measured_normal_stress():
    """A cell whose <sigma_yy> is s P flows at I / sqrt(s), eta / s and kappa / s: drawn so (s up to 1.08), the points
    give the true law back only where each is read at its measured stress."""
    rng = np.random.default_rng(5)
    rows = []
    for kappa in (1e3, 1e4, 1e5, 1e6):
        for eta in (0, 0.5, 2, 10, 30, 70):
            for I in (0.025, 0.1, 0.2):
                if eta > 0 and 4 * eta / kappa >= 0.02:
                    continue
                s = 1 + 0.08 * rng.random()
                mu = mu_model(TRUE_MU, I / np.sqrt(s), eta / s, kappa / s)
                rows.append({'I': I, 'eta': eta, 'kappa': kappa, 'syy_over_P': s,  # errors 0.3 %, as at kappa = 1e7
                             'mu': mu * (1 + 0.003 * rng.normal()), 'mu_err': 0.003 * mu})
    at_stress = fit(rows, 'mu')
    z = (np.array(at_stress['params']) - TRUE_MU) / np.sqrt(np.diag(at_stress['cov']))
    assert at_stress['chi2_per_dof'] < 1.6 and np.all(np.abs(z) < 4), z
    nominal = fit([{k: v for k, v in r.items() if k != 'syy_over_P'} for r in rows], 'mu')
    assert nominal['chi2_per_dof'] > 2 * at_stress['chi2_per_dof']  # seeds 0-4: 3.7-7.3 times


def test_the_prediction_error_covers_the_true_law_between_the_points(law):
    misses = []
    for I, eta, kappa in [(0.07, 20, 3e5), (0.15, 40, 2e6 / 3), (0.03, 3, 5e4)]:
        v, e = evaluate(law['mu'], 'mu', I, eta, kappa)
        misses.append(abs(v - mu_model(TRUE_MU, I, eta, kappa)) / e)
    assert max(misses) < 3, misses


def predict(*args, law_path):
    return subprocess.run(['/usr/bin/python3', '-m', 'analysis.predict', *args, f'--law={law_path}'], cwd=REPO,
                          capture_output=True, text=True, timeout=60)


@pytest.fixture(scope='module')
def law_file(law, tmp_path_factory):
    path = tmp_path_factory.mktemp('law') / 'law.json'
    path.write_text(json.dumps({'closed_form': law}))
    return path


def test_predict_gives_one_json_line_and_names_extrapolation_and_the_banded_region(law_file, law):
    out = predict('eta=20', 'kappa=3e5', 'I=0.05', '--json', law_path=law_file)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert set(got) == {'mu', 'mu_err', 'nu', 'nu_err', 'domain'} and got['domain'] == 'inside the measured ranges'
    assert got['mu'] == pytest.approx(evaluate(law['mu'], 'mu', 0.05, 20, 3e5)[0])
    far = json.loads(predict('eta=20', 'kappa=1e8', 'I=0.05', '--json', law_path=law_file).stdout)
    assert 'extrapolated in kappa (above 1e+06)' in far['domain']
    soft = json.loads(predict('eta=60', 'kappa=1e4', 'I=0.05', '--json', law_path=law_file).stdout)
    assert 'banded region' in soft['domain']
    weak = json.loads(predict('eta=0.2', 'kappa=1e5', 'I=0.05', '--json', law_path=law_file).stdout)
    assert 'between eta = 0 and 0.5' in weak['domain']  # the synthetic grid's least cohesion


def test_rigid_grains_are_predicted_as_the_cohesionless_law_plus_the_step(law_file, law):
    rigid = json.loads(predict('eta=30', 'kappa=inf', 'I=0.1', '--json', law_path=law_file).stdout)
    assert rigid['domain'] == "extrapolated in kappa (above 1e+06), at the form's rigid limit (the cohesionless law plus the step)"
    mu, nu = (dict(zip(MODELS[q]['names'], law[q]['params'])) for q in ('mu', 'nu'))
    I = 0.1
    assert rigid['mu'] == pytest.approx(mu['mu0'] + mu['b1'] * I + mu['b2'] * I * I + mu['J'] * step(30, mu['eta_J']), abs=1e-9)
    assert rigid['nu'] == pytest.approx(nu['nu0'] - nu['a1'] * I - nu['a2'] * I * I - nu['J'] * step(30, nu['eta_J']), abs=1e-9)


@pytest.mark.parametrize('args, word', [(['eta=20', 'kappa=10^4', 'I=0.05'], 'kappa'), (['eta=20', 'I=0.05'], 'kappa='),
                                        (['eta=-1', 'kappa=1e4', 'I=0.05'], 'eta'), (['eta=1', 'kappa=1e4', 'I=2'], 'I'),
                                        (['x=1'], "'x=1'"), (['eta=1', 'kappa=-inf', 'I=0.1'], 'inf (rigid')])
def test_bad_arguments_get_one_line_and_exit_2(law_file, args, word):
    out = predict(*args, law_path=law_file)
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2 and len(lines) == 1 and lines[0].startswith('ERROR: predict:') and word in lines[0], out.stderr


def test_a_python_without_numpy_gets_one_line_naming_it(law_file):
    # the python3 that pyenv or a virtualenv puts first on the path may lack the field's packages
    hide_numpy = "import sys; sys.modules['numpy'] = None; from analysis.predict import main; sys.exit(main())"
    out = subprocess.run(['/usr/bin/python3', '-c', hide_numpy, 'eta=20', 'kappa=3e5', 'I=0.05', f'--law={law_file}'],
                         cwd=REPO, capture_output=True, text=True, timeout=60)
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2 and len(lines) == 1 and 'numpy is not installed' in lines[0], out.stderr
