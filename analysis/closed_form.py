"""One closed form for mu*(I, eta, kappa) and nu(I, eta, kappa), fitted to every steady, homogeneous plane-shear
point at once (issue 37). Three parts: the cohesionless law, a step at small cohesion that stays for rigid grains,
and an excess that depends on the cohesion and the stiffness through one number x only:

    s = 1 - exp(-sqrt(eta / eta_J))                  the step, the same at every stiffness
    x = (eta / 10) (kappa / 1e4)^-alpha              the cohesion's strength at this stiffness

    mu*(I, eta, kappa) = mu0 + b1 I + b2 I^2 - a (kappa / 1e4)^-1/2 + J s + C x^2 / (1 + x / x_s) (1 + d I)
    nu(I, eta, kappa)  = nu0 - a1 I - a2 I^2 - J s - G x^q (1 + h I)          (its own J, eta_J, alpha)

Why the step: Coulomb acts on the elastic part kn h of the normal force, and at a normal force N the elastic part is
(sqrt(Nc) + sqrt(Nc + N))^2 whatever kn, so a little cohesion raises each contact's friction bound by about
2 sqrt(Nc / N) at once, and for rigid grains too; the bulk friction then saturates as contacts stop sliding (measured
at kappa = 1e5, I = 0.1: 60 % of the ~0.047 step by eta = 0.2, all of it by 0.5; cohesionless grains of contact
friction 4 give 85 % of it: results/campaign.md). The square root is the contact's.

Why x: a bond's energy is the depth of its well, ~ Nc^2 / kn, and against the confinement's P d^2 that is
eta^2 / kappa, so x would go as eta / sqrt(kappa) (alpha = 1/2); the fit leaves alpha free and finds 0.40 for mu*.
The excess over the step grows as x^2 while bonds are rare and as x once they percolate (x_s); the points collapse on
it from kappa = 1e4 to 1e7 (results/campaign.md). So the rigid limit (x -> 0 at fixed eta) is the cohesionless law
plus the step, which is what the kappa = 1e7 points say; the form has no separate rigid-limit cohesion.

Each point is placed at its measured state: I, eta and kappa from the window's <sigma_yy> rather than the imposed P
(measured_state). The height rule leaves <sigma_yy> off P by up to 5 % (20 of 89 steady points beyond 1 %, most at
large kappa, where the flow still dilates slowly), and such a cell flows at other I, eta and kappa than the nominal
ones. On the 82 points of 2026-12-22: chi2/dof 6.42 -> 6.13 for mu*, 95 -> 92 for nu.

Weighted least squares on the points' errors; eta_J is bounded at ETA_J_MIN (below the smallest eta measured the
step's width is not known), alpha, x_s and q above 0. The parameters' covariance is scaled by chi2/dof where that
exceeds 1 (the form misses the points by more than their errors); the prediction's error adds, in quadrature, the
model's own error: the relative rms of the leave-one-out predictions. Points held out of the fit (HELD_OUT: the
stiffnesses between the grid's) are predicted and reported. Written into law.json ('closed_form') by analysis.law;
analysis.predict reads it from there.
"""
import json
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from analysis.weighted_fit import scaled_covariance

KAPPA_REF = 1e4
# held out of the fit and predicted: the points at the stiffnesses between the grid's decades
HELD_OUT_KAPPAS = (3e4, 9e4, 1.4e5, 2e5)
MIN_DOF = 6  # points beyond the parameters, at least, for a fit and its leave-one-out error to mean something
ETA_J_MIN = 0.01


def strength(eta, kappa, alpha):
    return np.asarray(eta, dtype=float) / 10 * (np.asarray(kappa, dtype=float) / KAPPA_REF) ** (-alpha)


def step(eta, eta_J):
    return 1 - np.exp(-np.sqrt(np.asarray(eta, dtype=float) / eta_J))


def mu_excess(p, I, eta, kappa):
    """mu*'s cohesive excess over the cohesionless law and the step: its term in x."""
    mu0, b1, b2, a, J, eta_J, C, alpha, x_s, d = p
    x = strength(eta, kappa, alpha)
    return C * x * x / (1 + x / x_s) * (1 + d * I)


def mu_model(p, I, eta, kappa):
    mu0, b1, b2, a, J, eta_J, C, alpha, x_s, d = p
    softness = a * (np.asarray(kappa, dtype=float) / KAPPA_REF) ** -0.5
    return mu0 + b1 * I + b2 * I * I - softness + J * step(eta, eta_J) + mu_excess(p, I, eta, kappa)


def nu_excess(p, I, eta, kappa):
    """nu's fall below the cohesionless law and the step: its term in x."""
    nu0, a1, a2, J, eta_J, alpha, G, h, q = p
    return G * strength(eta, kappa, alpha) ** q * (1 + h * I)


def nu_model(p, I, eta, kappa):
    nu0, a1, a2, J, eta_J, alpha, G, h, q = p
    return nu0 - a1 * I - a2 * I * I - J * step(eta, eta_J) - nu_excess(p, I, eta, kappa)


TINY = 1e-3
MODELS = {
    'mu': {'f': mu_model, 'excess': mu_excess, 'names': ['mu0', 'b1', 'b2', 'a', 'J', 'eta_J', 'C', 'alpha', 'x_s', 'd'],
           'start': [0.27, 1.4, -1.6, 0.004, 0.045, 0.06, 0.5, 0.4, 0.7, 1.0],
           'lower': [-np.inf, -np.inf, -np.inf, -np.inf, -np.inf, ETA_J_MIN, -np.inf, 0, TINY, -np.inf],
           'form': 'mu0 + b1 I + b2 I^2 - a (kappa/1e4)^-1/2 + J s + C x^2 / (1 + x/x_s) (1 + d I), '
                   's = 1 - exp(-sqrt(eta/eta_J)), x = (eta/10) (kappa/1e4)^-alpha'},
    'nu': {'f': nu_model, 'excess': nu_excess, 'names': ['nu0', 'a1', 'a2', 'J', 'eta_J', 'alpha', 'G', 'h', 'q'],
           'start': [0.81, 0.28, 0.09, 0.027, 0.17, 0.46, 0.09, -1.2, 0.6],
           'lower': [-np.inf, -np.inf, -np.inf, -np.inf, ETA_J_MIN, 0, -np.inf, -np.inf, TINY],
           'form': 'nu0 - a1 I - a2 I^2 - J s - G x^q (1 + h I), s = 1 - exp(-sqrt(eta/eta_J)), '
                   'x = (eta/10) (kappa/1e4)^-alpha'},
}


def _fit(model, I, eta, kappa, y, err, start=None):
    m = MODELS[model]
    p0 = np.clip(start if start is not None else m['start'], np.array(m['lower']) + 1e-12, np.inf)
    res = least_squares(lambda p: (m['f'](p, I, eta, kappa) - y) / err, p0, bounds=(m['lower'], np.inf), x_scale='jac')
    return res


def measured_state(row):
    """(I, eta, kappa) of a points.csv row at its measured normal stress s P (s = syy_over_P; 1 where not recorded):
    I = gamma_dot sqrt(m / sigma_yy), eta = Nc / (sigma_yy d), kappa = kn / sigma_yy."""
    s = float(row.get('syy_over_P') or 1.0)
    s = s if np.isfinite(s) and s > 0 else 1.0
    return float(row['I']) / np.sqrt(s), float(row['eta']) / s, float(row['kappa']) / s


def read(law_path):
    """law.json's closed form: {} where it holds none, {'error': ...} where the fit was not made."""
    return json.loads(Path(law_path).read_text()).get('closed_form') or {}


def at_nominal_state(law, model, row):
    """The row's value moved from its measured state to its nominal (I, eta, kappa) along the fitted form (law:
    closed_form[model]): y + f(nominal) - f(measured). For an analysis that compares points at the same nominal state
    (the rigid limit's series in kappa); the shift is the form's local slope times a few % of state, well inside the
    form's accuracy."""
    f, p = MODELS[model]['f'], np.array(law['params'])
    nominal = (float(row['I']), float(row['eta']), float(row['kappa']))
    return float(row[model]) + float(f(p, *nominal) - f(p, *measured_state(row)))


def fit(points, model):
    """points: [{'I', 'eta', 'kappa', 'mu', 'mu_err', 'nu', 'nu_err'}, optionally 'syy_over_P'] (the fitted ones),
    each placed at its measured_state; model 'mu' or 'nu'.
    Returns {'form', 'names', 'params', 'cov', 'chi2_per_dof', 'dof', 'loo_rel_rms', 'loo_rel_max', 'points'}."""
    I, eta, kappa = (np.array(c) for c in zip(*(measured_state(p) for p in points)))
    y, err = np.array([float(p[model]) for p in points]), np.array([float(p[model + '_err']) for p in points])
    m = MODELS[model]
    starts = []
    for eta_J in (0.1, 0.5, 2.0):  # the step's width has more than one local minimum when no point lies below it
        p0 = list(m['start'])
        p0[m['names'].index('eta_J')] = eta_J
        starts.append(p0)
    res = min((_fit(model, I, eta, kappa, y, err, start=p0) for p0 in starts), key=lambda r: r.cost)
    dof = len(y) - len(res.x)
    chi2 = float(np.sum(res.fun ** 2))
    cov = scaled_covariance(res)
    loo = []
    for j in range(len(y)):  # leave one out, refit from the full fit's parameters, predict it
        keep = np.arange(len(y)) != j
        r = _fit(model, I[keep], eta[keep], kappa[keep], y[keep], err[keep], start=res.x)
        loo.append((m['f'](r.x, I[j], eta[j], kappa[j]) - y[j]) / y[j])
    loo = np.array(loo)
    return {'form': m['form'], 'names': m['names'], 'params': res.x.tolist(), 'cov': cov.tolist(),
            'chi2_per_dof': chi2 / dof if dof > 0 else float('nan'), 'dof': int(dof),
            'loo_rel_rms': float(np.sqrt(np.mean(loo ** 2))), 'loo_rel_max': float(np.max(np.abs(loo))),
            'points': int(len(y))}


def evaluate(law, model, I, eta, kappa):
    """(value, error) of the fitted closed form (law: closed_form[model] of law.json) at (I, eta, kappa): the
    parameters' error propagated (numerical gradient) and the model's leave-one-out error, in quadrature."""
    f = MODELS[model]['f']
    p, cov = np.array(law['params']), np.array(law['cov'])
    value = float(f(p, I, eta, kappa))
    grad = np.empty(len(p))
    for k in range(len(p)):
        h = 1e-6 * max(1.0, abs(p[k]))
        up, down = p.copy(), p.copy()
        up[k] += h
        down[k] -= h
        grad[k] = (f(up, I, eta, kappa) - f(down, I, eta, kappa)) / (2 * h)
    param_err = float(np.sqrt(max(grad @ cov @ grad, 0.0)))
    return value, float(np.hypot(param_err, law['loo_rel_rms'] * abs(value)))


def domain_of(points):
    """The measured domain: the ranges of I, eta and kappa of the fitted points, the least cohesion measured above 0
    (below it the step's width is a guess), and the softness beyond which runs banded (the smallest 4 eta/kappa of a
    banded point) or failed."""
    I, eta, kappa = (np.array([float(p[k]) for p in points]) for k in ('I', 'eta', 'kappa'))
    return {'I': [float(I.min()), float(I.max())], 'eta': [float(eta.min()), float(eta.max())],
            'kappa': [float(kappa.min()), float(kappa.max())],
            'eta_least_cohesive': float(eta[eta > 0].min()) if np.any(eta > 0) else None}


def predictions(form, rows):
    """The fitted forms' predictions of rows (points.csv rows) at their measured_state, with each one's z in combined
    errors; each entry keeps the row's nominal I, eta and kappa."""
    out = []
    for r in rows:
        entry = {'I': float(r['I']), 'eta': float(r['eta']), 'kappa': float(r['kappa'])}
        for q in ('mu', 'nu'):
            v, e = evaluate(form[q], q, *measured_state(r))
            entry.update({q: float(r[q]), q + '_err': float(r[q + '_err']), q + '_predicted': v, q + '_predicted_err': e,
                          q + '_z': (v - float(r[q])) / float(np.hypot(e, float(r[q + '_err'])))})
        out.append(entry)
    return out


def closed_form(rows):
    """From points.csv rows (steady and homogeneous ones fitted; HELD_OUT_KAPPAS held out): the closed forms of mu*
    and nu, their domain, the banding limit, the held-out predictions, and the test of the form's reach in kappa:
    fitted again without the stiffest kappa, its predictions there ('stiffest_predicted')."""
    usable = [r for r in rows if int(r['steady']) and int(r['homogeneous'])]
    held = [r for r in usable if any(abs(float(r['kappa']) / k - 1) < 1e-6 for k in HELD_OUT_KAPPAS)]
    fitted = [r for r in usable if r not in held]
    least = max(len(m['names']) for m in MODELS.values()) + MIN_DOF
    if len(fitted) < least:
        raise ValueError(f'{len(fitted)} steady homogeneous points: the closed form needs {least} at least')
    out = {'mu': fit(fitted, 'mu'), 'nu': fit(fitted, 'nu'), 'domain': domain_of(fitted)}
    banded = [4 * float(r['eta']) / float(r['kappa']) for r in rows if not int(r['homogeneous'])]
    out['domain']['banded_above_4eta_over_kappa'] = min(banded) if banded else None
    out['held_out'] = predictions(out, held)
    stiffest = max(float(r['kappa']) for r in fitted)
    softer = [r for r in fitted if float(r['kappa']) < stiffest]
    if len(softer) >= least and len({float(r['kappa']) for r in softer}) >= 3:
        without = {'mu': fit(softer, 'mu'), 'nu': fit(softer, 'nu')}
        out['stiffest_predicted'] = {'kappa': stiffest,
                                     'points': predictions(without, [r for r in fitted if float(r['kappa']) == stiffest])}
    return out
