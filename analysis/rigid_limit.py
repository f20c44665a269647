"""The rigid limit (issue 37): does mu*(kappa) at fixed (eta, I) saturate as the grains stiffen, and to what?

From points.csv (one pass: analysis.law), each (eta, I) series measured at three stiffnesses or more, the stiffest at
least STIFFEST, is fitted two ways, by weighted least squares on the points' errors:

    saturating   mu* = mu_inf + A (kappa / 1e4)^-beta        beta shared by every series, mu_inf and A each its own
    power        mu* = C (kappa / 1e4)^-alpha                each series its own C and alpha (no rigid limit)

The verdict compares the two chi^2/dof (2 parameters per series, plus the shared beta, against 2 per series) and reads
each mu_inf against its error and against the cohesionless value. The local slopes d ln mu* / d ln kappa between
neighbouring stiffnesses show the same without a model: a saturating series has slopes falling towards zero.
A series measured at four stiffnesses or more is also fitted with a beta of its own (one beta for all need not hold:
strong cohesion may approach its limit at another rate). Writes rigid_limit.json and the figure rigid_limit (mu* against (kappa/1e4)^-beta, one panel per I).
Each mu* is read at its nominal (I, eta, kappa) when law.json's closed form is given (series_of).
Usage: python3 -m analysis.rigid_limit POINTS.csv --out rigid_limit.json [--law law.json] [--figure DIR]
"""
import argparse
import json
import math

import numpy as np
from scipy import stats
from scipy.optimize import least_squares

from analysis.closed_form import at_nominal_state, read as read_closed_form
from analysis.law import read_point_rows
from analysis.weighted_fit import scaled_covariance
from common.run_io import atomic_write_text

KAPPA_REF = 1e4
STIFFEST = 1e6  # a series must reach at least this stiffness
MIN_KAPPAS = 3


def series_of(path, form=None):
    """{(eta, I): [(kappa, mu, mu_err), ...] sorted by kappa} of points.csv's steady, homogeneous points, for the
    (eta, I) measured at MIN_KAPPAS stiffnesses up to STIFFEST at least. With the closed form (law.json's
    closed_form['mu']), each mu* is read at its nominal state (closed_form.at_nominal_state): a cell whose <syy> sat
    a few % above P flowed at a smaller I, eta and kappa, and the stiff cells, still dilating, sit above P most."""
    series = {}
    for r in read_point_rows(path, 'usable'):
        mu = at_nominal_state(form, 'mu', r) if form else float(r['mu'])
        series.setdefault((float(r['eta']), float(r['I'])), []).append((float(r['kappa']), mu, float(r['mu_err'])))
    return {k: sorted(v) for k, v in series.items()
            if len({p[0] for p in v}) >= MIN_KAPPAS and max(p[0] for p in v) >= STIFFEST}


def local_slopes(points, offset=0.0, offset_err=0.0, min_ratio=1.0):
    """d ln(mu* - offset) / d ln kappa between neighbouring points (kappa, mu*, err), with its error (the offset's
    error enters both ends); only neighbours at least min_ratio apart in kappa and both above the offset."""
    out = []
    for (k1, m1, e1), (k2, m2, e2) in zip(points, points[1:]):
        x1, x2 = m1 - offset, m2 - offset
        if k2 / k1 < min_ratio or x1 <= 0 or x2 <= 0:
            continue
        d = math.log(k2 / k1)
        out.append({'from': k1, 'to': k2, 'slope': math.log(x2 / x1) / d,
                    'err': math.hypot(e1 / x1, e2 / x2, offset_err * (1 / x2 - 1 / x1)) / d})
    return out


def fit_saturating(series):
    keys = list(series)
    x = [np.array([p[0] for p in series[k]]) / KAPPA_REF for k in keys]
    y = [np.array([p[1] for p in series[k]]) for k in keys]
    e = [np.array([p[2] for p in series[k]]) for k in keys]

    def residuals(q):
        beta = q[0]
        return np.concatenate([(q[1 + 2 * j] + q[2 + 2 * j] * x[j] ** -beta - y[j]) / e[j] for j in range(len(keys))])
    start = [0.5] + [v for j in range(len(keys)) for v in (y[j][-1] * 0.9, y[j][0] - y[j][-1] * 0.9)]
    res = least_squares(residuals, start, bounds=([0.01] + [-np.inf] * (2 * len(keys)), np.inf), x_scale='jac')
    dof = len(res.fun) - len(res.x)
    chi2 = float(res.fun @ res.fun)
    cov = scaled_covariance(res)
    err = np.sqrt(np.diag(cov))
    per = {k: {'mu_inf': float(res.x[1 + 2 * j]), 'mu_inf_err': float(err[1 + 2 * j]), 'A': float(res.x[2 + 2 * j]),
               'A_err': float(err[2 + 2 * j])} for j, k in enumerate(keys)}
    return {'beta': float(res.x[0]), 'beta_err': float(err[0]), 'chi2': chi2, 'dof': dof,
            'p_value': float(stats.chi2.sf(chi2, dof)) if dof > 0 else float('nan'), 'series': per}


def fit_own_beta(pts):
    """mu_inf + A (kappa/1e4)^-beta for one series with a beta of its own (4 stiffnesses or more: one dof at least),
    or None."""
    if len(pts) < 4:
        return None
    x = np.array([p[0] for p in pts]) / KAPPA_REF
    y, e = np.array([p[1] for p in pts]), np.array([p[2] for p in pts])
    res = least_squares(lambda q: (q[0] + q[1] * x ** -q[2] - y) / e, [y[-1] * 0.95, y[0] - y[-1] * 0.95, 0.5],
                        bounds=([-np.inf, -np.inf, 0.01], np.inf), x_scale='jac')
    dof = len(y) - 3
    chi2 = float(res.fun @ res.fun)
    err = np.sqrt(np.diag(scaled_covariance(res)))
    return {'mu_inf': float(res.x[0]), 'mu_inf_err': float(err[0]), 'beta': float(res.x[2]), 'beta_err': float(err[2]),
            'chi2': chi2, 'dof': dof}


def fit_power(series):
    chi2, dof, per = 0.0, 0, {}
    for k, pts in series.items():
        lx = np.log(np.array([p[0] for p in pts]) / KAPPA_REF)
        y, e = np.array([p[1] for p in pts]), np.array([p[2] for p in pts])
        res = least_squares(lambda q: (q[0] * np.exp(-q[1] * lx) - y) / e, [y[0], 0.1], x_scale='jac')
        chi2 += float(res.fun @ res.fun)
        dof += len(y) - 2
        per[k] = {'C': float(res.x[0]), 'alpha': float(res.x[1])}
    return {'chi2': chi2, 'dof': dof, 'p_value': float(stats.chi2.sf(chi2, dof)) if dof > 0 else float('nan'), 'series': per}


def falls_with_eta(rows, sigmas=2.0):
    """Where mu_inf is lower at a larger eta (same I) by more than `sigmas` combined errors. At every stiffness
    measured mu* grows with eta (each contact's force bounds grow with Nc), so a limit that falls says the series is
    not yet near it at the stiffest kappa measured, or that beta is not the same for all. [(I, eta_low, eta_high, mu_inf_low, mu_inf_high)]"""
    out = []
    for I in sorted({r['I'] for r in rows}):
        at = sorted((r for r in rows if r['I'] == I), key=lambda r: r['eta'])
        for a, b in zip(at, at[1:]):
            if b['mu_inf'] < a['mu_inf'] - sigmas * math.hypot(a['mu_inf_err'], b['mu_inf_err']):
                out.append((I, a['eta'], b['eta'], a['mu_inf'], b['mu_inf']))
    return out


PLATEAU_ETA = 5.0  # series of eta up to this are past the step and nearly flat in kappa: their limits give the plateau


def excess_over_plateau(rows):
    """Per I, the plateau of weak cohesion (the mean mu_inf of the series with 0 < eta <= PLATEAU_ETA, shared beta) and,
    for each stronger series, the local slopes of ln(mu* - plateau) against ln kappa: a power approach keeps them
    constant, an approach faster than any power makes them steepen, and where mu* reaches the plateau the rigid
    limit is the plateau's. {I: {'plateau', 'plateau_err', 'series': {eta: [slopes]}}}"""
    out = {}
    for I in sorted({r['I'] for r in rows}):
        weak = [r for r in rows if r['I'] == I and 0 < r['eta'] <= PLATEAU_ETA]
        if not weak:
            continue
        w = np.array([1 / r['mu_inf_err'] ** 2 for r in weak])
        plateau = float(np.sum(w * [r['mu_inf'] for r in weak]) / np.sum(w))
        spread = float(np.std([r['mu_inf'] for r in weak])) if len(weak) > 1 else 0.0
        err = float(math.hypot(1 / math.sqrt(np.sum(w)), spread))
        strong = {}
        for r in (r for r in rows if r['I'] == I and r['eta'] > PLATEAU_ETA):
            mu_at = dict(zip(r['kappas'], r['mu']))
            # neighbours a decade or so apart, above the plateau
            slopes = local_slopes(list(zip(r['kappas'], r['mu'], r['mu_err'])), plateau, err, min_ratio=3)
            strong[r['eta']] = [{**sl, 'excess_at_stiffest': mu_at[sl['to']] - plateau} for sl in slopes]
        out[I] = {'plateau': plateau, 'plateau_err': err, 'series': strong}
    return out


def analyse(series):
    sat, power = fit_saturating(series), fit_power(series)
    rows = []
    for (eta, I), pts in series.items():
        s = sat['series'][(eta, I)]
        rows.append({'eta': eta, 'I': I, 'kappas': [p[0] for p in pts], 'mu': [p[1] for p in pts], 'mu_err': [p[2] for p in pts],
                     'mu_inf': s['mu_inf'], 'mu_inf_err': s['mu_inf_err'], 'A': s['A'], 'slopes': local_slopes(pts),
                     'own_beta': fit_own_beta(pts),
                     'alpha_power': power['series'][(eta, I)]['alpha']})
    rows.sort(key=lambda r: (r['eta'], r['I']))
    stiffest = max(max(r['kappas']) for r in rows)
    better = 'saturating' if sat['chi2'] / max(sat['dof'], 1) < power['chi2'] / max(power['dof'], 1) else 'power'
    verdict = (f"{better} form fits better (chi2/dof {sat['chi2']:.1f}/{sat['dof']} saturating, {power['chi2']:.1f}/{power['dof']} "
               f"power); beta = {sat['beta']:.2f} +- {sat['beta_err']:.2f}; measured up to kappa = {stiffest:.0e}")
    falls = falls_with_eta(rows)
    if falls:
        verdict += ('; but mu_inf falls as eta grows (' + ', '.join(f'I = {I:g}: eta {a:g} -> {b:g}, {ma:.3f} -> {mb:.3f}'
                                                             for I, a, b, ma, mb in falls)
                    + '), where mu* grows with eta at every stiffness measured: those series are not near their limit '
                    'at the stiffest kappa, and their mu_inf says little')
    return {'form': 'mu* = mu_inf + A (kappa/1e4)^-beta, beta shared', 'saturating': {k: v for k, v in sat.items() if k != 'series'},
            'power': {k: v for k, v in power.items() if k != 'series'}, 'verdict': verdict, 'stiffest': stiffest,
            'falls_with_eta': [dict(zip(('I', 'eta_low', 'eta_high', 'mu_inf_low', 'mu_inf_high'), f)) for f in falls],
            'excess_over_plateau': {str(I): v for I, v in excess_over_plateau(rows).items()},
            'series': rows}


def figure(result, out_dir):
    from analysis.plotting import plt, save
    Is = sorted({r['I'] for r in result['series']})
    beta = result['saturating']['beta']
    colour = {eta: f'C{j}' for j, eta in enumerate(sorted({r['eta'] for r in result['series']}))}
    fig, axes = plt.subplots(1, len(Is), figsize=(4 * len(Is), 3.6), squeeze=False)
    for ax, I in zip(axes[0], Is):
        for r in (r for r in result['series'] if r['I'] == I):
            x = (np.array(r['kappas']) / KAPPA_REF) ** -beta
            c = colour[r['eta']]
            ax.errorbar(x, r['mu'], yerr=r['mu_err'], fmt='o', ms=4, color=c, label=f"η = {r['eta']:g}")
            xx = np.linspace(0, max(1.0, x.max()), 50)
            ax.plot(xx, r['mu_inf'] + r['A'] * xx, '-', lw=0.8, color=c)
            ax.errorbar([0], [r['mu_inf']], yerr=[r['mu_inf_err']], fmt='s', mfc='none', color=c)
        ax.set_xlabel(f'(κ / 1e4)$^{{-{beta:.2f}}}$  (κ → ∞ at 0)')
        ax.set_title(f'I = {I:g}')
        ax.set_xlim(left=-0.03)
    axes[0][0].set_ylabel('μ*')
    for ax in axes[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, 'rigid_limit')


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('points')
    ap.add_argument('--out', required=True)
    ap.add_argument('--figure', default=None, help='a directory for the figure')
    ap.add_argument('--law', default=None, help="law.json: its closed form reads each point at its nominal state")
    a = ap.parse_args(argv)
    form = read_closed_form(a.law).get('mu') if a.law else None
    series = series_of(a.points, form)
    if len(series) < 2:  # a small campaign (make quick): said, not failed
        error = f'{len(series)} series of {MIN_KAPPAS} stiffnesses or more up to {STIFFEST:g} in {a.points}: too few'
        atomic_write_text(a.out, json.dumps({'error': error}) + '\n')
        print(f'rigid_limit: {error}')
        return
    result = {**analyse(series), 'read_at': 'nominal state (each mu* moved from its measured <syy> along the closed form)'
              if form else 'measured state (no closed form given)'}
    atomic_write_text(a.out, json.dumps(result, indent=1) + '\n')
    print(result['verdict'])
    for r in result['series']:
        print(f"  eta = {r['eta']:g}, I = {r['I']:g}: mu_inf = {r['mu_inf']:.3f} +- {r['mu_inf_err']:.3f}; local slopes "
              + ', '.join(f"{s['slope']:+.3f}" for s in r['slopes']))
    if a.figure:
        figure(result, a.figure)


if __name__ == '__main__':
    main()
