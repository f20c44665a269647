"""The constitutive law from plane-shear runs: mu*(I) = mu_s* + b I for each eta (paper, eq. 4).

    python3 -m analysis.law runs/shear [--out law.json]   prints the table and writes it as JSON
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy import stats
from scipy.optimize import curve_fit


def load_summaries(root):
    """Every finished run under root (a directory holding summary.json), as a list of dicts."""
    return [json.loads(p.read_text()) for p in sorted(Path(root).rglob('summary.json'))]


def points(summaries, quantity='mu_star'):
    """{eta: (I, value, err)} sorted by I; quantity 'mu_star' (from the mean stresses) or a steady column."""
    by_eta = {}
    for s in summaries:
        q = s['mu_star'] if quantity == 'mu_star' else s['steady'][quantity]
        by_eta.setdefault(s['params']['eta'], []).append((s['params']['I'], q['mean'], q['err']))
    return {eta: tuple(np.array(c) for c in zip(*sorted(rows))) for eta, rows in sorted(by_eta.items())}


def fit_linear(x, y, err):
    """Weighted least squares y = a + b x; returns a, b, their standard errors, chi2 per degree of freedom
    and its p-value. With two points the fit is exact and the goodness of fit undefined (NaN)."""
    x, y, err = (np.asarray(v, dtype=float) for v in (x, y, err))
    (a, b), cov = curve_fit(lambda t, a, b: a + b * t, x, y, sigma=err, absolute_sigma=True)
    dof = len(x) - 2
    chi2 = float(np.sum(((y - a - b * x) / err) ** 2))
    return {'intercept': float(a), 'intercept_err': float(np.sqrt(cov[0, 0])), 'slope': float(b),
            'slope_err': float(np.sqrt(cov[1, 1])), 'chi2_per_dof': chi2 / dof if dof > 0 else float('nan'),
            'p_value': float(stats.chi2.sf(chi2, dof)) if dof > 0 else float('nan'), 'points': int(len(x))}


def law_table(summaries):
    """Per eta: mu_s*, b from mu*(I), and nu_max, a from nu(I) = nu_max - a I."""
    mu, nu = points(summaries, 'mu_star'), points(summaries, 'nu')
    table = {}
    for eta in mu:
        if len(mu[eta][0]) < 2:
            continue
        fm, fn = fit_linear(*mu[eta]), fit_linear(*nu[eta])
        table[eta] = {'mu_s': fm['intercept'], 'mu_s_err': fm['intercept_err'], 'b': fm['slope'], 'b_err': fm['slope_err'],
                      'mu_chi2_per_dof': fm['chi2_per_dof'], 'nu_max': fn['intercept'], 'nu_max_err': fn['intercept_err'],
                      'a': -fn['slope'], 'a_err': fn['slope_err'], 'points': fm['points']}
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('root', help='directory with finished plane-shear runs')
    ap.add_argument('--out', help='write the law table to this JSON file')
    args = ap.parse_args(argv)
    summaries = load_summaries(args.root)
    if not summaries:
        sys.exit(f'no finished run (summary.json) under {args.root}')
    table = law_table(summaries)
    print(f"{'eta':>6} {'mu_s*':>16} {'b':>16} {'chi2/dof':>9} {'nu_max':>16} {'a':>14} {'pts':>4}")
    for eta, r in table.items():
        print(f"{eta:6g} {r['mu_s']:8.4f} ± {r['mu_s_err']:.4f} {r['b']:8.3f} ± {r['b_err']:.3f} {r['mu_chi2_per_dof']:9.2f}"
              f" {r['nu_max']:8.4f} ± {r['nu_max_err']:.4f} {r['a']:7.3f} ± {r['a_err']:.3f} {r['points']:4d}")
    if args.out:
        Path(args.out).write_text(json.dumps({str(k): v for k, v in table.items()}, indent=2) + '\n')


if __name__ == '__main__':
    main()
