"""The constitutive law from plane-shear runs: mu*(I) = mu_s* + b I and nu(I) = nu_max - a I for each eta
(paper, eq. 4).

    python3 -m analysis.law RUNS_DIR [--out law.json] [--csv law.csv]   prints the table, writes it

Steady-state rule (per run): the transient is discarded as the data say (the scene's window: MSER on
sigma_xy, sigma_yy and nu, at least transient_strain; summary.json states it); a run then counts as steady
when its time-averaged sigma_yy matches the imposed pressure, |<sigma_yy>/P - 1| <= max(PRESSURE_TOLERANCE,
3 err), i.e. the height has stopped drifting on average, and mu* and nu do not drift over the window (the
halves agree within DRIFT_Z errors). A run is homogeneous when its velocity profiles over 1-strain windows
stay close to the imposed linear one (common.homogeneity). Runs that are not steady or not homogeneous are
listed, drawn apart in the figures and left out of the fits. A point is (kappa, eta); each is fitted alone.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np
from scipy import stats
from scipy.optimize import curve_fit

from common.homogeneity import homogeneity, read_profiles
from common.run_io import atomic_write_csv, atomic_write_text, series_file
from common.steady import PRESSURE_TOLERANCE, friction_from_stress, pressure_balanced, shear_steady_window, steady_window


def load_runs(root):
    """Every finished run under root (a directory holding summary.json), with its params.json. mu* and its
    error are recomputed from the run's time series (common.steady.friction_from_stress over the steady window
    the run chose from its full series, or that shear_steady_window finds for a run that did not), so that
    every run is analysed by the same, current rule, from a full or a coarsened (results/) series alike."""
    runs = []
    for p in sorted(Path(root).rglob('summary.json')):
        s = json.loads(p.read_text())
        path = series_file(p.parent, 'timeseries.csv')
        if path.exists():
            data = np.genfromtxt(path, delimiter=',', names=True)
            data = {k: data[k] for k in data.dtype.names}
            start = s.get('steady_window', {}).get('transient')  # the scene chose the window from the data
            if start:
                window = steady_window(data['strain'], s['steady_window']['from_strain'])
            else:
                window, _, _ = shear_steady_window(data, s['params']['transient_strain'])
            s['mu_star'] = friction_from_stress(data['time'], data['int_sxy'], data['int_syy'], window)
            profiles = read_profiles(p.parent) if s.get('homogeneity') is not None else None
            if profiles:  # by the current rule, from the profiles
                s['homogeneity'] = homogeneity(*profiles, s['steady_window']['from_strain'])
        params_file = p.parent / 'params.json'
        s['provenance'] = json.loads(params_file.read_text()) if params_file.exists() else {}
        s['dir'] = str(p.parent)
        runs.append(s)
    return runs


load_summaries = load_runs  # the older name


DRIFT_Z = 3.0  # a run whose window's halves differ by more (mu*, nu; common.steady.window_drift) still drifts
DEFAULT_KAPPA = 1e4  # runs made before kappa was a parameter had this


def kappa(run):
    return float(run['params'].get('kappa', DEFAULT_KAPPA))


def key(run):
    """The point of the law a run measures: (kappa, eta)."""
    return kappa(run), float(run['params']['eta'])


def run_pressure_balanced(run, tolerance=PRESSURE_TOLERANCE):
    syy = run['mu_star'].get('syy')
    if not syy:
        return True  # a run without the stress record (synthetic data): nothing to check
    return pressure_balanced(syy['mean'], syy['err'], tolerance)


def drifting(run):
    """Whether mu* or nu still drifts over the steady window (runs that recorded it). A drift counts only
    where the quantity's block error converged over the window: in a window of a few correlation times the
    halves' errors are underestimated and |z| means nothing (seen: |z| = 5-14 on nu in 1-2 strain units
    at n = 200)."""
    z = run.get('steady_window', {}).get('drift_z') or {}
    converged = {k: run['steady'].get(k, {}).get('err_converged', False) for k in ('mu_star', 'nu')}
    return any(abs(z[k]) > DRIFT_Z for k in ('mu_star', 'nu')
               if converged[k] and z.get(k) is not None and np.isfinite(z[k]))


def is_steady(run, tolerance=PRESSURE_TOLERANCE):
    """The steady-state rule (module docstring): the pressure balance, and no drift over the window (for
    replicas combined: every replica)."""
    if 'members' in run:
        return all(is_steady(m, tolerance) for m in run['members'])
    return run_pressure_balanced(run, tolerance) and not drifting(run)


def is_homogeneous(run):
    """The run's own verdict (common.homogeneity: mean banding index below its threshold); runs that did not
    record profiles over time count as homogeneous (for replicas combined: every replica)."""
    if 'members' in run:
        return all(is_homogeneous(m) for m in run['members'])
    h = run.get('homogeneity') or {}
    return h.get('homogeneous') is not False


def combine(values, errors):
    """Replicas' means and block errors: the inverse-variance mean, and the larger of two errors, the one
    the block errors give, 1/sqrt(sum w), and the one the scatter between replicas gives (k - 1 degrees of
    freedom); returns (mean, error, scatter error / block error)."""
    v, e = np.asarray(values, dtype=float), np.asarray(errors, dtype=float)
    w = 1 / e ** 2
    mean = float(np.sum(w * v) / np.sum(w))
    block = float(1 / np.sqrt(np.sum(w)))
    scatter = float(np.sqrt(np.sum(w * (v - mean) ** 2) / ((len(v) - 1) * np.sum(w))))
    return mean, max(block, scatter), scatter / block


def combine_replicas(runs):
    """One entry per (kappa, eta, I): a single run as it is, replicas (other seeds) combined (combine) into
    a run-like dict with 'replicas', 'members' and 'replica_factor' (the scatter error over the block error of
    mu*: near 1 when the block errors are right)."""
    groups = {}
    for r in runs:
        groups.setdefault((*key(r), float(r['params']['I'])), []).append(r)
    out = []
    for k, members in sorted(groups.items()):
        if len(members) == 1:
            out.append({**members[0], 'replicas': 1})
            continue
        mu, mu_err, factor = combine([m['mu_star']['mean'] for m in members], [m['mu_star']['err'] for m in members])
        syy = combine([m['mu_star']['syy']['mean'] for m in members], [m['mu_star']['syy']['err'] for m in members])
        steady = {}
        for q in members[0]['steady']:
            mean, err, _ = combine([m['steady'][q]['mean'] for m in members], [m['steady'][q]['err'] for m in members])
            steady[q] = {'mean': mean, 'err': err, 'err_converged': all(m['steady'][q]['err_converged'] for m in members)}
        first = min(members, key=lambda m: m['params'].get('seed', 1))
        out.append({**first, 'members': members, 'replicas': len(members), 'replica_factor': factor,
                    'mu_star': {'mean': mu, 'err': mu_err, 'syy': {'mean': syy[0], 'err': syy[1]}}, 'steady': steady,
                    'cpu_time_total_s': sum(m.get('cpu_time_total_s', 0.0) for m in members),
                    'strain_averaged_total': sum(m.get('strain_reached', 0) - m['steady_window']['from_strain'] for m in members),
                    'dir': ' '.join(m['dir'] for m in members)})
    return out


def usable(run):
    return is_steady(run) and is_homogeneous(run)


def provenance_check(runs):
    """Warnings for runs that mix code (source hashes, or git revisions for runs without one), come from a
    modified checkout, or mix settings that the law should not depend on (n, dt_fraction, gp)."""
    warnings = []
    sources = {r['provenance'].get('source_hash') or r['provenance'].get('git_revision', 'unknown') for r in runs}
    if len(sources) > 1:
        warnings.append(f'runs from {len(sources)} versions of the code: {sorted(sources)}')
    if any(src.endswith('-dirty') for src in sources):
        warnings.append('some runs come from a checkout with uncommitted changes')
    for k in ('n', 'dt_fraction', 'gp'):
        values = {r['params'].get(k) for r in runs}
        if len(values) > 1:
            warnings.append(f'runs mix {k} = {sorted(values, key=str)}')
    return warnings


def points(runs, quantity='mu_star', select=None):
    """{(kappa, eta): (I, value, err)} sorted by I; quantity 'mu_star' (from the mean stresses) or a steady
    column. select: None = every run, 'usable' = steady and homogeneous, 'rejected' = the others."""
    by_key = {}
    for s in runs:
        if select is not None and usable(s) != (select == 'usable'):
            continue
        q = s['mu_star'] if quantity == 'mu_star' else s['steady'][quantity]
        by_key.setdefault(key(s), []).append((s['params']['I'], q['mean'], q['err']))
    return {k: tuple(np.array(c) for c in zip(*sorted(rows))) for k, rows in sorted(by_key.items())}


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


LINEAR_P = 0.01  # a straight line is kept over the widest range of I whose fit has p >= LINEAR_P


def linear_range(I, mu, err):
    """The widest range I <= I_lin (from the smallest I, at least 3 points) over which mu*(I) is a straight line
    within its errors (chi2 p-value >= LINEAR_P), and that fit; None when even the first 3 points are not."""
    best = None
    for m in range(3, len(I) + 1):
        f = fit_linear(I[:m], mu[:m], err[:m])
        if f['p_value'] >= LINEAR_P:
            best = {**f, 'I_lin': float(I[m - 1])}
    return best


def law_table(runs, I_max=np.inf):
    """Per (kappa, eta), from the usable runs (steady and homogeneous) with I <= I_max: mu_s*, b from
    mu*(I), and nu_max, a from nu(I) = nu_max - a I."""
    runs = [r for r in runs if r['params']['I'] <= I_max]
    mu, nu = points(runs, 'mu_star', 'usable'), points(runs, 'nu', 'usable')
    table = {}
    for k in mu:
        if len(mu[k][0]) < 2:
            continue
        fm, fn = fit_linear(*mu[k]), fit_linear(*nu[k])
        table[k] = {'mu_s': fm['intercept'], 'mu_s_err': fm['intercept_err'], 'b': fm['slope'], 'b_err': fm['slope_err'],
                    'mu_chi2_per_dof': fm['chi2_per_dof'], 'mu_p_value': fm['p_value'],
                    'nu_max': fn['intercept'], 'nu_max_err': fn['intercept_err'], 'a': -fn['slope'], 'a_err': fn['slope_err'],
                    'nu_chi2_per_dof': fn['chi2_per_dof'], 'points': fm['points'],
                    'I_min': float(mu[k][0].min()), 'I_max': float(mu[k][0].max())}
        lin = linear_range(*mu[k])
        table[k].update({'linear_I_max': lin['I_lin'] if lin else float('nan'),
                         'linear_mu_s': lin['intercept'] if lin else float('nan'),
                         'linear_mu_s_err': lin['intercept_err'] if lin else float('nan'),
                         'linear_b': lin['slope'] if lin else float('nan'),
                         'linear_b_err': lin['slope_err'] if lin else float('nan'),
                         'linear_chi2_per_dof': lin['chi2_per_dof'] if lin else float('nan')})
    return table


def format_table(table):
    lines = [f"{'kappa':>7} {'eta':>5} {'mu_s*':>16} {'b':>16} {'chi2/dof':>9} {'nu_max':>16} {'a':>14} {'pts':>4}"]
    for (k, eta), r in table.items():
        lines.append(f"{k:7g} {eta:5g} {r['mu_s']:8.4f} ± {r['mu_s_err']:.4f} {r['b']:8.3f} ± {r['b_err']:.3f} "
                     f"{r['mu_chi2_per_dof']:9.2f} {r['nu_max']:8.4f} ± {r['nu_max_err']:.4f} {r['a']:7.3f} ± {r['a_err']:.3f}"
                     f" {r['points']:4d}")
    return '\n'.join(lines)


POINT_COLUMNS = ['eta', 'kappa', 'I', 'n', 'mu', 'mu_err', 'nu', 'nu_err', 'z', 'z_err', 'syy_over_P', 'strain_averaged',
                 'steady', 'homogeneous', 'cpu_s', 'transient_strain', 'strain_reached', 'stop_reason', 'target_err',
                 'banding_index', 'drift_mu', 'drift_nu', 'replicas', 'replica_factor', 'dir']


def point_row(run):
    """One run as a row of points.csv (POINT_COLUMNS)."""
    p, st, mu = run['params'], run['steady'], run['mu_star']
    w = run.get('steady_window', {})
    z = w.get('drift_z') or {}
    h = run.get('homogeneity') or {}
    start = w.get('from_strain', p.get('transient_strain'))
    reached = run.get('strain_reached', p.get('strain'))
    averaged = run.get('strain_averaged_total', reached - start)  # replicas: over all of them
    target = max(p.get('target_error', 0), p.get('target_rel_error', 0) * abs(mu['mean']))
    return {'eta': p['eta'], 'kappa': kappa(run), 'I': p['I'], 'n': run.get('n', p.get('n')), 'mu': mu['mean'],
            'mu_err': mu['err'], 'nu': st['nu']['mean'], 'nu_err': st['nu']['err'], 'z': st['z']['mean'], 'z_err': st['z']['err'],
            'syy_over_P': mu.get('syy', {}).get('mean', float('nan')), 'strain_averaged': averaged,
            'steady': int(is_steady(run)), 'homogeneous': int(is_homogeneous(run)),
            'cpu_s': run.get('cpu_time_total_s', run.get('cpu_time_s', float('nan'))), 'transient_strain': start,
            'strain_reached': reached, 'stop_reason': run.get('stop_reason', 'strain'), 'target_err': target,
            'banding_index': h.get('mean_index', float('nan')), 'drift_mu': z.get('mu_star', float('nan')),
            'drift_nu': z.get('nu', float('nan')), 'replicas': run.get('replicas', 1),
            'replica_factor': run.get('replica_factor', float('nan')), 'dir': run['dir']}


def points_table(runs):
    return [point_row(r) for r in sorted(runs, key=lambda r: (kappa(r), r['params']['eta'], r['params']['I']))]


def read_point_rows(path, select=None):
    """points.csv's rows (point_row's columns, as text); select 'usable': the steady, homogeneous ones; any other
    value: the others."""
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    if select is None:
        return rows
    return [r for r in rows if (r['steady'] == '1' and r['homogeneous'] == '1') == (select == 'usable')]


def read_points(path, quantity='mu_star', select=None):
    """points()'s answer from points.csv (point_row's columns) instead of the runs: what the figures read"""
    column = {'mu_star': 'mu'}.get(quantity, quantity)
    by_key = {}
    for r in read_point_rows(path, select):
        by_key.setdefault((float(r['kappa']), float(r['eta'])), []).append(
            (float(r['I']), float(r[column]), float(r.get(column + '_err') or 'nan')))
    return {k: tuple(np.array(c) for c in zip(*sorted(rows))) for k, rows in sorted(by_key.items())}


def read_table(path):
    """The per-kappa, per-eta fits that law.json holds (law_table's, written by write_outputs), keyed (kappa, eta):
    what the figures and the report read instead of fitting again."""
    doc = json.loads(Path(path).read_text())
    return {(float(v['kappa']), float(v['eta'])): {k: x for k, x in v.items() if k not in ('kappa', 'eta')}
            for v in doc['law'].values()}


def write_outputs(table, runs, json_path=None, csv_path=None, I_max=np.inf, points_path=None):
    """The table as JSON (with the runs left out and the provenance warnings) and as CSV, and the per-point
    table, each atomically."""
    if json_path:
        doc = {'law': {f'kappa={k:g},eta={eta:g}': {'kappa': k, 'eta': eta, **v} for (k, eta), v in table.items()},
               'not_steady': [r['dir'] for r in runs if not is_steady(r)],
               'not_homogeneous': [r['dir'] for r in runs if not is_homogeneous(r)],
               'steady_rule': f'|<sigma_yy>/P - 1| <= max({PRESSURE_TOLERANCE}, 3 err) and |drift z| <= {DRIFT_Z} '
                              '(mu*, nu) over the window the data give',
               'warnings': provenance_check(runs), 'runs': len(runs), 'I_max': I_max if np.isfinite(I_max) else None}
        try:  # one law for every point (analysis.closed_form), what analysis.predict reads
            from analysis.closed_form import closed_form
            doc['closed_form'] = closed_form(points_table(runs))
        except (ValueError, np.linalg.LinAlgError) as err:  # too few points for its 8 parameters
            doc['closed_form'] = {'error': str(err)}
        atomic_write_text(json_path, json.dumps(doc, indent=2) + '\n')
    if csv_path:
        cols = ['mu_s', 'mu_s_err', 'b', 'b_err', 'mu_chi2_per_dof', 'mu_p_value', 'nu_max', 'nu_max_err', 'a', 'a_err',
                'nu_chi2_per_dof', 'points', 'I_min', 'I_max', 'linear_I_max', 'linear_mu_s', 'linear_mu_s_err', 'linear_b',
                'linear_b_err', 'linear_chi2_per_dof']
        atomic_write_csv(csv_path, ['kappa', 'eta'] + cols, [[k, eta] + [r[c] for c in cols] for (k, eta), r in table.items()])
    if points_path:
        atomic_write_csv(points_path, POINT_COLUMNS, [[row[c] for c in POINT_COLUMNS] for row in points_table(runs)])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('root', help='directory with finished plane-shear runs')
    ap.add_argument('--out', help='write the law table to this JSON file')
    ap.add_argument('--csv', help='write the law table to this CSV file')
    ap.add_argument('--points', help='write the per-point table (every run) to this CSV file')
    ap.add_argument('--I-max', type=float, default=np.inf, dest='I_max',
                    help='fit only the runs with I <= this (the linear law bends above I ~ 0.2 in 2D)')
    args = ap.parse_args(argv)
    runs = combine_replicas(load_runs(args.root))
    if not runs:
        sys.exit(f'no finished run (summary.json) under {args.root}')
    for w in provenance_check(runs):
        print('warning:', w)
    for r in runs:
        if not usable(r):
            why = ', '.join(w for w, bad in (('not steady', not is_steady(r)), ('banded', not is_homogeneous(r))) if bad)
            print(f"{why}, left out of the fits: {r['dir']}")
    table = law_table(runs, args.I_max)
    print(format_table(table))
    write_outputs(table, runs, args.out, args.csv, args.I_max, args.points)


if __name__ == '__main__':
    main()
