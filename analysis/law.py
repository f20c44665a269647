"""The constitutive law from plane-shear runs: mu*(I) = mu_s* + b I and nu(I) = nu_max - a I for each eta
(paper, eq. 4).

    python3 -m analysis.law RUNS_DIR [--out law.json] [--csv law.csv]   prints the table, writes it

Steady-state rule (per run): the first transient_strain strain units are discarded (the scene does it
and states it in summary.json); a run then counts as steady when its time-averaged sigma_yy matches the
imposed pressure, |<sigma_yy>/P - 1| <= max(PRESSURE_TOLERANCE, 3 err), i.e. the height has stopped
drifting on average. Runs that fail it are listed, drawn open in the figures and left out of the fits.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy import stats
from scipy.optimize import curve_fit

from analysis.steady import friction_from_stress, steady_window
from yade_scripts.run_io import atomic_write_csv, atomic_write_text

PRESSURE_TOLERANCE = 0.03


def load_runs(root):
    """Every finished run under root (a directory holding summary.json), with its params.json. mu* and its
    error are recomputed from the run's time series (analysis.steady.friction_from_stress over strain >=
    transient_strain), so that every run is analysed by the same, current rule."""
    runs = []
    for p in sorted(Path(root).rglob('summary.json')):
        s = json.loads(p.read_text())
        series_file = p.parent / 'timeseries.csv'
        if series_file.exists():
            data = np.genfromtxt(series_file, delimiter=',', names=True)
            window = steady_window(data['strain'], s['params']['transient_strain'])
            s['mu_star'] = friction_from_stress(data['time'], data['int_sxy'], data['int_syy'], window)
        params_file = p.parent / 'params.json'
        s['provenance'] = json.loads(params_file.read_text()) if params_file.exists() else {}
        s['dir'] = str(p.parent)
        runs.append(s)
    return runs


load_summaries = load_runs  # the older name


def is_steady(run, tolerance=PRESSURE_TOLERANCE):
    """The pressure balance of the steady-state rule (module docstring)."""
    syy = run['mu_star'].get('syy')
    if not syy:
        return True  # a run without the stress record (synthetic data): nothing to check
    return abs(syy['mean'] - 1.0) <= max(tolerance, 3 * syy['err'])


def provenance_check(runs):
    """Warnings for runs that mix code revisions, come from a modified checkout, or mix settings that the
    law should not depend on (n, kappa, dt_fraction, gp)."""
    warnings = []
    revisions = {r['provenance'].get('git_revision', 'unknown') for r in runs}
    if len(revisions) > 1:
        warnings.append(f'runs from {len(revisions)} code revisions: {sorted(revisions)}')
    if any(rev.endswith('-dirty') for rev in revisions):
        warnings.append('some runs come from a checkout with uncommitted changes')
    for k in ('n', 'kappa', 'dt_fraction', 'gp'):
        values = {r['params'].get(k) for r in runs}
        if len(values) > 1:
            warnings.append(f'runs mix {k} = {sorted(values, key=str)}')
    return warnings


def points(runs, quantity='mu_star', steady=None):
    """{eta: (I, value, err)} sorted by I; quantity 'mu_star' (from the mean stresses) or a steady column.
    steady: None = every run, True/False = only the runs that pass / fail the steady-state rule."""
    by_eta = {}
    for s in runs:
        if steady is not None and is_steady(s) != steady:
            continue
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


def law_table(runs, I_max=np.inf):
    """Per eta, from the steady runs with I <= I_max: mu_s*, b from mu*(I), and nu_max, a from
    nu(I) = nu_max - a I."""
    runs = [r for r in runs if r['params']['I'] <= I_max]
    mu, nu = points(runs, 'mu_star', steady=True), points(runs, 'nu', steady=True)
    table = {}
    for eta in mu:
        if len(mu[eta][0]) < 2:
            continue
        fm, fn = fit_linear(*mu[eta]), fit_linear(*nu[eta])
        table[eta] = {'mu_s': fm['intercept'], 'mu_s_err': fm['intercept_err'], 'b': fm['slope'], 'b_err': fm['slope_err'],
                      'mu_chi2_per_dof': fm['chi2_per_dof'], 'mu_p_value': fm['p_value'],
                      'nu_max': fn['intercept'], 'nu_max_err': fn['intercept_err'], 'a': -fn['slope'], 'a_err': fn['slope_err'],
                      'nu_chi2_per_dof': fn['chi2_per_dof'], 'points': fm['points'],
                      'I_min': float(mu[eta][0].min()), 'I_max': float(mu[eta][0].max())}
    return table


def format_table(table):
    lines = [f"{'eta':>6} {'mu_s*':>16} {'b':>16} {'chi2/dof':>9} {'nu_max':>16} {'a':>14} {'pts':>4}"]
    for eta, r in table.items():
        lines.append(f"{eta:6g} {r['mu_s']:8.4f} ± {r['mu_s_err']:.4f} {r['b']:8.3f} ± {r['b_err']:.3f} "
                     f"{r['mu_chi2_per_dof']:9.2f} {r['nu_max']:8.4f} ± {r['nu_max_err']:.4f} {r['a']:7.3f} ± {r['a_err']:.3f}"
                     f" {r['points']:4d}")
    return '\n'.join(lines)


def write_outputs(table, runs, json_path=None, csv_path=None, I_max=np.inf):
    """The table as JSON (with the runs left out and the provenance warnings) and as CSV, each atomically."""
    if json_path:
        doc = {'law': {str(k): v for k, v in table.items()},
               'not_steady': [r['dir'] for r in runs if not is_steady(r)],
               'steady_rule': f'|<sigma_yy>/P - 1| <= max({PRESSURE_TOLERANCE}, 3 err) after transient_strain',
               'warnings': provenance_check(runs), 'runs': len(runs), 'I_max': I_max if np.isfinite(I_max) else None}
        atomic_write_text(json_path, json.dumps(doc, indent=2) + '\n')
    if csv_path:
        cols = ['mu_s', 'mu_s_err', 'b', 'b_err', 'mu_chi2_per_dof', 'mu_p_value', 'nu_max', 'nu_max_err', 'a', 'a_err',
                'nu_chi2_per_dof', 'points', 'I_min', 'I_max']
        atomic_write_csv(csv_path, ['eta'] + cols, [[eta] + [r[c] for c in cols] for eta, r in table.items()])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('root', help='directory with finished plane-shear runs')
    ap.add_argument('--out', help='write the law table to this JSON file')
    ap.add_argument('--csv', help='write the law table to this CSV file')
    ap.add_argument('--I-max', type=float, default=np.inf, dest='I_max',
                    help='fit only the runs with I <= this (the linear law bends above I ~ 0.2 in 2D)')
    args = ap.parse_args(argv)
    runs = load_runs(args.root)
    if not runs:
        sys.exit(f'no finished run (summary.json) under {args.root}')
    for w in provenance_check(runs):
        print('warning:', w)
    for r in runs:
        if not is_steady(r):
            print(f"not steady, left out of the fits: {r['dir']} (<sigma_yy>/P = {r['mu_star']['syy']['mean']:.3f})")
    table = law_table(runs, args.I_max)
    print(format_table(table))
    write_outputs(table, runs, args.out, args.csv, args.I_max)


if __name__ == '__main__':
    main()
