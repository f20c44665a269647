"""A short Markdown report of a campaign: the fitted law with its uncertainties, how it was obtained,
the incline results, the figures and the compute time.

    python3 -m analysis.report --results RESULTS --shear SHEAR_DIR [--incline INCLINE_DIR] --out report.md
"""
import argparse
import json
import math
import os
from pathlib import Path

import numpy as np

from analysis.closed_form import MODELS, evaluate, read as read_closed_form
from analysis.figures import load_incline
from common.homogeneity import read_profiles, windowed_index
from common.incline_profiles import stopped_at
from analysis.law import combine_replicas, kappa, law_table, load_runs, point_row, points_table, provenance_check, read_table
from common.run_io import atomic_write_text, read_csv, series_file

FIGURES = [('fig2a_mu_of_I', 'μ*(I) per η, with the fitted law (paper, Fig. 2a)'),
           ('law_on_x', "the closed form's cohesive excess against x = (η/10)(κ/1e4)^−α: every cohesive point, and the "
                        'form at I = 0.025, 0.1, 0.2 (μ* left, ν right)'),
           ('rigid_limit', 'μ* against (κ/1e4)^−β per η and I, with the saturating fit and μ*∞ (open squares)'),
           ('fig2b_law_params', 'μs*(η) and b(η) (paper, Fig. 2b)'),
           ('fig2cf_mu_of_eta', 'μ*(η) at fixed I: plane-shear law against incline layers (paper, Fig. 2c–f)'),
           ('fig3_incline', 'velocity and I profiles down the incline (paper, Fig. 3)'),
           ('incline_predicted', 'the incline predicted from the law: v(y) and I(y), DEM against the law, per Bo_g'),
           ('spacetime_banded', 'the most banded run: local shear rate across the height against strain (a band, wandering)'),
           ('spacetime_homogeneous', 'a homogeneous run at the same stiffness, the same map'),
           ('state_banded', 'a banded state (η = 70, κ = 1e4, I = 0.05, n = 600, strain 40; make snapshots): disks by their '
                            'velocity fluctuation, contacts by their normal force (red: repulsion, blue: attraction); '
                            'movie: figures/banded.mp4'),
           ('state_homogeneous', 'a homogeneous state (η = 10, the same cell and strain)'),
           ('nu_z_of_I', 'solid fraction and coordination number against I'),
           ('collapse_mu_nu', 'μ* and ν against η, the attraction range 4 Nc/kn, the adhesion energy 8 Nc²/(3 kn) and η/κ^α with the best α, per κ'),
           ('kappa_slopes', 'd ln μ*/d ln κ against η, per pair of stiffnesses and I (one power η/κ^α would put them on one curve)')]


def settings(runs, keys):
    return ', '.join(f"{k} = {'/'.join(sorted({str(r['params'].get(k, '–')) for r in runs}))}" for k in keys)


def shear_section(runs, I_max, law=None):
    table = read_table(law) if law and Path(law).exists() else law_table(runs, I_max)
    cpu = sum(point_row(r)['cpu_s'] for r in runs)
    lines = ['## Plane shear: the law μ*(I, η) = μs*(η) + b(η) I, per stiffness κ = kn/P', '',
             f'{len(runs)} runs: {settings(runs, ["n", "dt_fraction", "gp", "target_rel_error", "target_error", "seed"])}'
             ' (dt_fraction of the binary contact time of the two smallest disks; strains in units of γ̇ t).',
             'Averages over the steady window the data give (MSER on σxy, σyy, ν; at least `transient_strain`); errors by '
             'block averaging (Flyvbjerg–Petersen); μ* = −⟨σxy⟩/⟨σyy⟩ from the exact time averages. A run is steady '
             'when |⟨σyy⟩/P − 1| ≤ max(0.03, 3 err) and μ*, ν do not drift (halves within 3 errors); homogeneous when '
             'its banding index (velocity profile over 1-strain windows against the imposed one) stays below 0.2. '
             f'Weighted least-squares fits over the steady, homogeneous runs with I ≤ {I_max:g} (scipy `curve_fit`, '
             'absolute errors).', '',
             'The last columns: the widest range from the smallest I over which μ*(I) is a straight line within its '
             'errors (χ² p-value ≥ 0.01, at least 3 points) and the fit over it.', '',
             '| κ | η | μs* | b | χ²/dof | ν_max | a | points | I range | linear for I ≤ | μs*, b there (χ²/dof) |',
             '|---|---|---|---|---|---|---|---|---|---|---|']
    for (kap, eta), r in table.items():
        lin = (f"{r['linear_I_max']:g} | {r['linear_mu_s']:.4f} ± {r['linear_mu_s_err']:.4f}, "
               f"{r['linear_b']:.3f} ± {r['linear_b_err']:.3f} ({r['linear_chi2_per_dof']:.2f})"
               if r['linear_I_max'] == r['linear_I_max'] else '– | –')
        lines.append(f"| {kap:g} | {eta:g} | {r['mu_s']:.4f} ± {r['mu_s_err']:.4f} | {r['b']:.3f} ± {r['b_err']:.3f} | "
                     f"{r['mu_chi2_per_dof']:.2f} | {r['nu_max']:.4f} ± {r['nu_max_err']:.4f} | {r['a']:.3f} ± {r['a_err']:.3f} | "
                     f"{r['points']} | {r['I_min']:g}–{r['I_max']:g} | {lin} |")
    lines += ['', '| κ | η | I | μ* | ν | z | ⟨σyy⟩/P | averaged (strain) | stop | steady | banding | CPU (h) |',
              '|---|---|---|---|---|---|---|---|---|---|---|---|']
    for row in points_table(runs):
        lines.append(f"| {row['kappa']:g} | {row['eta']:g} | {row['I']:g} | {row['mu']:.4f} ± {row['mu_err']:.4f} | "
                     f"{row['nu']:.4f} ± {row['nu_err']:.4f} | {row['z']:.2f} | {row['syy_over_P']:.3f} | "
                     f"{row['transient_strain']:.1f}–{row['strain_reached']:.1f} | {row['stop_reason']} | "
                     f"{'yes' if row['steady'] else 'no'} | {row['banding_index']:.2f}{'' if row['homogeneous'] else ' (banded)'} | "
                     f"{row['cpu_s'] / 3600:.2f} |")
    warnings = provenance_check(runs)
    if warnings:
        lines += [''] + [f'- warning: {w}' for w in warnings]
    return lines, cpu


def stopping_angle(summary):
    """The ramp's stopping angle by the current rule (common.incline_profiles.StopRule), recomputed from the
    saved time series so that runs made under an older rule are read alike."""
    if summary['params']['protocol'] != 'ramp' or summary['regime'] != 'stopped' or summary.get('flowed') is False:
        return None
    series_file = Path(summary['dir']) / 'timeseries.csv'
    if not series_file.exists():
        return summary.get('stopping_angle')
    d = np.genfromtxt(series_file, delimiter=',', names=True)
    i = stopped_at(d['time'], d['mean_velocity'], d['kinetic_per_grain'], summary['params']['transient'])
    return float(d['theta'][i]) if i is not None else summary.get('stopping_angle')


def ramp_rate_lines(summaries):
    """Per Bond number, the ramps' stopping angles at each rate, the largest unsteadiness of their windows, and
    the change of the stopping angle between the fastest and the slowest rate (the ramps' rate dependence)."""
    ramps = {}
    for s in summaries:
        if s['params']['protocol'] == 'ramp':
            ramps.setdefault(s['params']['Bo'], []).append(s)
    if not ramps:
        return []
    lines = ['', 'Ramps against their rate (stopping angle; the largest |unsteadiness| of the windows):', '',
             '| Bo_g | rate (°/time) | stopping angle | largest \\|unsteadiness\\| | change to the slower rate |',
             '|---|---|---|---|---|']
    for bo, runs in sorted(ramps.items()):
        runs = sorted(runs, key=lambda s: -abs(s['params']['ramp_rate']))
        angles = [stopping_angle(s) for s in runs]
        for k, (s, angle) in enumerate(zip(runs, angles)):
            worst = max((abs(w.get('bulk_unsteadiness', float('nan'))) for w in s.get('ramp_windows', [])), default=float('nan'))
            change = (f'{angles[k + 1] - angle:+.2f}°' if k + 1 < len(runs) and angle is not None and angles[k + 1] is not None
                      else '–')
            lines.append(f"| {bo:g} | {s['params']['ramp_rate']:g} | {f'{angle:.2f}°' if angle is not None else '–'} | "
                         f"{worst:.3f} | {change} |")
    return lines


def incline_section(incline):
    lines = ['## Incline', '', '| protocol | Bo_g | θ | κ | regime | stopping angle | bulk μ* ± err (tan θ) | unsteadiness | '
             'bulk I | plug (d) | surface v | wall (s) |', '|---|---|---|---|---|---|---|---|---|---|---|---|']
    for s, _ in sorted(incline, key=lambda t: (t[0]['params']['protocol'], t[0]['params']['Bo'], t[0]['params']['theta'],
                                               -t[0]['params']['ramp_rate'])):
        p = s['params']
        protocol = f"ramp {p['ramp_rate']:g}°/t" if p['protocol'] == 'ramp' else p['protocol']
        stop = stopping_angle(s)
        stop = f'{stop:.2f}°' if stop is not None else ('never flowed' if s.get('flowed') is False else '–')
        if 'bulk_mu_star' in s:
            bulk = (f"{s['bulk_mu_star']:.4f} ± {s.get('bulk_mu_star_err', float('nan')):.4f} ({s['tan_theta']:.4f}) | "
                    f"{s.get('bulk_unsteadiness', float('nan')):+.3f} | {s['bulk_I_mean']:.3f} | {s['plug_thickness']:.1f} | "
                    f"{s['surface_velocity']:.2f}")
        else:
            bulk = '– | – | – | – | –'
        lines.append(f"| {protocol} | {p['Bo']:g} | {p['theta']:g}° | {p['kappa']:g} | {s['regime']} | {stop} | {bulk} | {s.get('wall_time_s', 0):.0f} |")
    ramps = [(s, s['ramp_windows']) for s, _ in incline if s.get('ramp_windows')]
    if ramps:
        lines += ['', 'Ramp windows (profiles averaged over each span of slope):', '',
                  '| Bo_g | κ | rate (°/t) | θ window | bulk μ* (tan θ) | unsteadiness | bulk I | plug (d) | surface v |',
                  '|---|---|---|---|---|---|---|---|---|']
        for s, windows in sorted(ramps, key=lambda t: (t[0]['params']['Bo'], -t[0]['params']['ramp_rate'])):
            for w in windows:
                lines.append(f"| {s['params']['Bo']:g} | {s['params']['kappa']:g} | {s['params']['ramp_rate']:g} | {w['theta_from']:.1f}–{w['theta_to']:.1f}° | {w['bulk_mu_star']:.4f} "
                             f"({w['tan_theta']:.4f}) | {w.get('bulk_unsteadiness', float('nan')):+.3f} | {w['bulk_I_mean']:.3f} | "
                             f"{w['plug_thickness']:.1f} | {w['surface_velocity']:.2f} |")
    lines += ramp_rate_lines([s for s, _ in incline])
    if incline:
        p = incline[0][0]['params']
        lines += ['', f"H = {p['H']:g} d, L = {p['L']:g} d, κ = kn/P_base, dt = t_c × {p['dt_fraction']:g}. "
                  'Plug: below the dilute surface skin, the top of the layer sheared at less than 10 % of the largest shear rate. '
                  'Unsteadiness: share of the driving weight that went into accelerating the flow (0 = steady).']
    return lines


def collapse_section(runs, collapse=None):
    """Which combination of eta and kappa mu* depends on (analysis.collapse): per I, each candidate's
    roughness (1: collapses within the errors) and its falsification pairs. collapse: collapse.json, read."""
    from analysis.collapse import CANDIDATES, POWER, analyse, read_results, verdict
    res = read_results(collapse) if collapse and Path(collapse).exists() else analyse(runs)
    if not res:
        return []
    lines = ['## Which combination of η and κ? (analysis.collapse)', '',
             'Candidates: η alone; the range of the attraction 4 Nc/kn = 4 η d/κ; the adhesion energy 8 Nc²/(3 kn) = '
             '8 η² P d²/(3 κ); η/κ^α with α fitted. Roughness: each point against the line through its neighbours in '
             'the candidate, mean square in combined errors (~1: one curve). Falsification pairs: the same candidate '
             'value within 15 %, η differing by 3× or more; z = Δμ*/error, less what the difference of their candidate '
             'values accounts for along the points\' mean slope in its logarithm. The fitted power goes through the same test '
             'at its best α (a pair it fails is the stronger evidence, α being fitted to the same points).', '',
             '| I | points | best α | ' + ' | '.join(f'{n}: roughness, verdict, pairs (z)' for n in CANDIDATES)
             + ' | η/κ^α at the best α: verdict, pairs (z) |',
             '|---|---|---|' + '---|' * (len(CANDIDATES) + 1)]
    for I, r in res.items():
        cells = []
        for n in [*CANDIDATES, POWER]:
            z = ', '.join(f"{q['a']['eta']:g}/{q['a']['kappa']:g}–{q['b']['eta']:g}/{q['b']['kappa']:g}: {q['z']:+.1f}"
                          for q in r[n]['pairs'])
            cells.append(('' if n == POWER else f"{r[n]['roughness']:.1f}, ") + f"{verdict(n, r)}{', ' + z if z else ''}")
        lines.append(f"| {I:g} | {len(r['points'])} | {r['alpha']:.2f} (roughness {r['alpha_roughness']:.1f}) | "
                     + ' | '.join(cells) + ' |')
    lines += ['', 'How fast μ* falls with κ: d ln μ*/d ln κ between successive stiffnesses of each η (at least '
              '2.5× apart). One power η/κ^α makes it −α d ln μ*/d ln η along its curve.', '',
              '| I | η | κ | d ln μ*/d ln κ |', '|---|---|---|---|']
    for I, r in res.items():
        lines += [f"| {I:g} | {q['eta']:g} | {q['from']:g} → {q['to']:g} | {q['slope']:+.3f} ± {q['err']:.3f} |"
                  for q in r['kappa_slopes']]
    return lines + ['']


def grid_section(rows, failed, grids=None):
    """Every point of the grids: mu* (b: banded, s: not steady), failed, or not run; so that none is dropped silently.
    rows: points_table rows; failed: the failed.json paths of runs that were not finished since (their point from the
    params.json beside each). grids: {kappa: (etas, Is, points)}, by default the campaign's (campaign.grid.tables);
    a cell of a kappa's table that is not one of its points is left blank."""
    if grids is None:
        from campaign.grid import tables
        grids = tables()
    done = {(r['kappa'], r['eta'], r['I']): r for r in rows}
    blown = set()
    for path in failed:
        run = {'params': json.loads((Path(path).parent / 'params.json').read_text())}
        blown.add((kappa(run), float(run['params']['eta']), float(run['params']['I'])))
    lines = ['## The grids, point by point', '',
             'μ* of every point the campaign must cover (b: banded, left out of the law; s: not steady; failed: see '
             'Failed runs; –: not run yet).', '']
    missing = []
    for kap, (etas, Is, wanted) in grids.items():
        lines += [f'κ = {kap:g}:', '', '| η | ' + ' | '.join(f'I = {I:g}' for I in Is) + ' |', '|---|' + '---|' * len(Is)]
        for eta in etas:
            cells = []
            for I in Is:
                key = (kap, float(eta), I)
                r = done.get(key)
                if (float(eta), I) not in wanted:
                    cells.append('')
                elif r is not None:
                    flags = ('' if r['homogeneous'] else ' b') + ('' if r['steady'] else ' s')
                    cells.append(f"{r['mu']:.3f}{flags}")
                elif key in blown:
                    cells.append('failed')
                else:
                    cells.append('–')
                    missing.append(f'κ = {kap:g}, η = {eta:g}, I = {I:g}')
            lines.append(f'| {eta:g} | ' + ' | '.join(cells) + ' |')
        lines.append('')
    total = sum(len(p) for _, _, p in grids.values())
    lines.append(f'{total - len(missing)} of {total} points run' + (f'; not yet: {"; ".join(missing)}.' if missing else '.'))
    return lines + ['']


def failed_markers(roots):
    """failed.json of every run under the roots that blew up and was not finished since."""
    return sorted(p for r in roots if Path(r).exists() for p in Path(r).rglob('failed.json')
                  if not (p.parent / 'summary.json').exists())


def before_failure(run_dir):
    """What a failed plane-shear run's records show up to its failure, or None when it is not a plane-shear run with
    a series: {'mean_overlap', 'largest_overlap' (median of the records' largest), 'attraction' (4 eta/kappa: a
    cohesive contact at rest has kn h = sqrt(4 kn Nc h), h = 4 Nc/kn), in d; 'banding_end' (the banding index of the
    last one-strain window), 'kinetic_rise' (the kinetic energy of the last tenth of the records over the median of
    all)}; NaN where the run has too few records."""
    params_file = Path(run_dir) / 'params.json'
    series = series_file(run_dir, 'timeseries.csv')
    if not params_file.exists() or not series.exists():
        return None
    params = json.loads(params_file.read_text())
    s = {k: np.asarray(v) for k, v in read_csv(series).items()}
    if 'eta' not in params or 'max_overlap' not in s:
        return None
    out = {'attraction': 4 * float(params['eta']) / kappa({'params': params}), 'mean_overlap': np.nan,
           'largest_overlap': np.nan, 'banding_end': np.nan, 'kinetic_rise': np.nan}
    if len(s['max_overlap']):
        ke = s['kinetic_energy']
        out.update(mean_overlap=float(np.mean(s['mean_overlap'])), largest_overlap=float(np.median(s['max_overlap'])),
                   kinetic_rise=float(np.mean(ke[-max(1, len(ke) // 10):]) / np.median(ke)))
    profiles = read_profiles(run_dir)
    index = windowed_index(*profiles)[1] if profiles else []
    if len(index):
        out['banding_end'] = float(index[-1])
    return out


def failed_section(roots):
    """The runs that blew up (failed.json, no summary.json), why, and what their records show before it: they are
    not in the tables above."""
    failed = failed_markers(roots)
    if not failed:
        return []
    lines = ['## Failed runs', '',
             'Before the failure (plane shear): the mean overlap, the median of each record\'s largest, and 4η/κ, the '
             'overlap at which the attraction alone holds a contact (kn h = √(4 kn Nc h)); the banding index of the last '
             'strain unit (homogeneous below 0.2); the kinetic energy of the last tenth of the records over its median. '
             'A mean overlap at 4η/κ, a band and a rising kinetic energy say that the flow localised and the soft '
             'contacts met impacts they could not hold: a limit of this κ, which a larger κ moves.', '',
             '| run | cause | setting to change | mean overlap (d) | largest, median (d) | 4η/κ (d) | banding at the end '
             '| kinetic energy at the end ÷ median |', '|---|---|---|---|---|---|---|---|']
    fmt = {'mean_overlap': '{:.4f}', 'largest_overlap': '{:.4f}', 'attraction': '{:.4f}', 'banding_end': '{:.2f}',
           'kinetic_rise': '{:.1f}'}
    for p in failed:
        f = json.loads(p.read_text())
        b = before_failure(p.parent) or {}
        tail = ' | '.join(fmt[k].format(b[k]) if np.isfinite(b.get(k, np.nan)) else '–' for k in fmt)
        lines.append(f"| {p.parent.relative_to(Path(p.parents[2]))} | {f.get('cause', f.get('error', '?'))} at {f.get('where', '?')} "
                     f"(step {f.get('iter', '?')}) | {f.get('setting', '')} | {tail} |")
    return lines + ['']


def cpu_of(run_dir, fallback=0.0):
    """A run's CPU seconds over every session (cost.json, written at each checkpoint), else the fallback."""
    cost = Path(run_dir) / 'cost.json'
    return json.loads(cost.read_text())['cpu_s'] if cost.exists() else fallback


def cost_section(runs, incline, roots, slowest=6):
    """Core-hours per stiffness, failed runs and inclines included, and the dearest points split into the two
    factors of their cost: steps per unit strain (1/(gamma_dot dt): small I, stiff contacts) and the strain it took to
    reach the target (large fluctuations of mu* against its target error)."""
    rows = [point_row(r) for r in runs]
    lines = ['## Cost', '', '| κ | points | core-hours | per point (median) | dearest |', '|---|---|---|---|---|']
    for kap in sorted({r['kappa'] for r in rows}):
        sel = [r for r in rows if r['kappa'] == kap]
        cpu = np.array([r['cpu_s'] for r in sel]) / 3600
        top = max(sel, key=lambda r: r['cpu_s'])
        lines.append(f"| {kap:g} | {len(sel)} | {cpu.sum():.2f} | {np.median(cpu):.2f} | η = {top['eta']:g}, I = {top['I']:g} "
                     f"({top['cpu_s'] / 3600:.2f}) |")
    failed = [p.parent for p in failed_markers(roots)]
    failed_h = sum(cpu_of(d) for d in failed) / 3600
    incline_h = sum(cpu_of(s['dir'], s.get('wall_time_s', 0)) for s, _ in incline) / 3600
    shear_h = sum(r['cpu_s'] for r in rows) / 3600
    lines += ['', f'Total: {shear_h + failed_h + incline_h:.2f} core-hours: {shear_h:.2f} plane shear ({len(rows)} points), '
              f'{failed_h:.2f} failed runs ({len(failed)}), {incline_h:.2f} incline ({len(incline)} runs).', '',
              f'The {slowest} dearest points, their cost as steps per unit strain × strain to the target. The noise is the '
              'relative error of μ* times √(strain averaged): how far one unit of strain pins μ* down.', '',
              '| κ | η | I | core-hours | steps (M) | steps per strain (k) | strain to the target | noise per √strain | '
              'target | banded |', '|---|---|---|---|---|---|---|---|---|---|']
    by_dir = {r['dir']: r for r in runs}
    for row in sorted(rows, key=lambda r: -r['cpu_s'])[:slowest]:
        run = by_dir[row['dir']]
        steps = run.get('steps', float('nan'))
        per_strain = steps / row['strain_reached'] if row['strain_reached'] else float('nan')
        noise = row['mu_err'] / abs(row['mu']) * np.sqrt(row['strain_averaged'])
        lines.append(f"| {row['kappa']:g} | {row['eta']:g} | {row['I']:g} | {row['cpu_s'] / 3600:.2f} | {steps / 1e6:.2f} | "
                     f"{per_strain / 1e3:.1f} | {row['strain_reached']:.0f} | {noise:.3f} | "
                     f"{row['target_err'] / abs(row['mu']):.3f} | {'yes' if not row['homogeneous'] else 'no'} |")
    return lines + ['']


def incline_against_law_lines(runs, incline, I_max, kappa=1e4, law=None, collapse=None):
    """How far the incline's bulk layers lie from the plane-shear law at their own (I, eta): with eta as it is, and
    with the cohesion that has the layer's eta / kappa^alpha at the law's kappa (a layer's stiffness is kn / P(y))."""
    from analysis.figures import collapse_alpha, equivalent_eta, incline_layers, law_at
    table = read_table(law) if law and Path(law).exists() else law_table(runs, I_max)
    # steady runs only: a ramp's windows are not steady flows (their unsteadiness reaches 0.1 and more)
    steady = [t for t in incline if t[0]['params']['kappa'] == kappa and t[0]['params']['protocol'] == 'steady']
    I, eta, mu, kap, local = incline_layers(steady)
    if not len(I):
        return []
    alpha = collapse_alpha(runs, results=collapse if collapse and Path(collapse).exists() else None)
    rows = [('η as it is', eta)] + ([(f'η (κ / (kn/P(y)))^{alpha:.2f}', equivalent_eta(eta, local, kappa, alpha))] if alpha else [])
    lines = ['', f'Bulk layers of the steady runs against the plane-shear law at κ = {kappa:g} at their own I and η (law: μs*, b '
             'interpolated in η between fitted cohesions; layers outside them left out):', '',
             '| cohesion used | layers | mean (μ*_layer − μ*_law) / μ*_law | rms |', '|---|---|---|---|']
    for name, e in rows:
        law = law_at(table, kappa, I, e)
        ok = np.isfinite(law)
        dev = (mu[ok] - law[ok]) / law[ok]
        lines.append(f'| {name} | {int(ok.sum())} | {dev.mean():+.3f} | {np.sqrt(np.mean(dev ** 2)):.3f} |' if ok.any()
                     else f'| {name} | 0 | – | – |')
    return lines


RIGID_KAPPA, RIGID_I = math.inf, (0.025, 0.1, 0.2)  # the closed form's rigid limit (analysis.predict kappa=inf)


def closed_form_section(law_path):
    """The law as one closed form, read from law.json (analysis.closed_form): the form, its parameters, the fit's
    quality and the held-out predictions."""
    try:
        form = read_closed_form(law_path)
    except (OSError, ValueError):
        return []
    if 'mu' not in form:
        return ['## The law, as one closed form (analysis.closed_form)', '', f"Not fitted: {form.get('error', 'no closed form')}.", '']
    lines = ['## The law, as one closed form (analysis.closed_form; `python3 -m analysis.predict eta= kappa= I=`)', '']
    for q, name in (('mu', 'μ*'), ('nu', 'ν')):
        f = form[q]
        err = [math.sqrt(max(f['cov'][k][k], 0)) for k in range(len(f['params']))]
        lower = MODELS[q]['lower']
        params = ', '.join(f'{n} = {v:.4g} (at its bound; ± {e:.2g})' if abs(v - lo) < 1e-9 else f'{n} = {v:.4g} ± {e:.2g}'
                           for n, v, e, lo in zip(f['names'], f['params'], err, lower))
        lines += [f"- {name} = {f['form']}: {params}; {f['points']} points, χ²/dof = {f['chi2_per_dof']:.1f}, "
                  f"leave-one-out error {100 * f['loo_rel_rms']:.1f} % rms ({100 * f['loo_rel_max']:.1f} % at most)."]
    def limit(q, I, eta):
        return '{:.3f} ± {:.3f}'.format(*evaluate(form[q], q, I, eta, RIGID_KAPPA))
    rigid = ['', 'Its rigid limit, κ → ∞ (x → 0): the cohesionless law, plus the step where η > 0 (the same at every η well '
             'above η_J):', '', '| I | μ*∞, η = 0 | μ*∞, η > 0 | ν∞, η = 0 | ν∞, η > 0 |', '|---|---|---|---|---|']
    rigid += [f"| {I:g} | {limit('mu', I, 0.0)} | {limit('mu', I, 10.0)} | {limit('nu', I, 0.0)} | {limit('nu', I, 10.0)} |"
              for I in RIGID_I]
    d = form['domain']
    lines += ['- Each point is fitted and predicted at its measured state: with ⟨σyy⟩ = s P, at I/√s, η/s and κ/s '
              '(`closed_form.measured_state`); the tables show the nominal I, η, κ.']
    lines += [f"- Measured domain: I in [{d['I'][0]:g}, {d['I'][1]:g}], η in [{d['eta'][0]:g}, {d['eta'][1]:g}], κ in "
              f"[{d['kappa'][0]:g}, {d['kappa'][1]:g}]; runs banded at 4η/κ ≥ {d['banded_above_4eta_over_kappa']}."] + rigid + ['']
    stiffest = form.get('stiffest_predicted') or {}
    for title, entries in (('Held out of the fit and predicted:', form.get('held_out')),
                           (f"The form's reach in κ: fitted again without κ = {stiffest.get('kappa', 0):g}, and predicted there:",
                            stiffest.get('points'))):
        if not entries:
            continue
        lines += [title, '', '| κ | η | I | μ* measured | μ* predicted | z | ν measured | ν predicted | z |',
                  '|---|---|---|---|---|---|---|---|---|']
        lines += [f"| {h['kappa']:g} | {h['eta']:g} | {h['I']:g} | {h['mu']:.4f} ± {h['mu_err']:.4f} | {h['mu_predicted']:.4f} ± "
                  f"{h['mu_predicted_err']:.4f} | {h['mu_z']:+.1f} | {h['nu']:.4f} | {h['nu_predicted']:.4f} ± {h['nu_predicted_err']:.4f} | "
                  f"{h['nu_z']:+.1f} |" for h in entries]
        lines.append('')
    return lines


SMALL_ETA = (0.0, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0)  # a column each where any kappa has it


def small_cohesion_section(rows):
    """How mu* and nu start to change with eta (issue 37): per kappa and I, their values at eta = 0, 2, 5, 10, the
    change from eta = 0 in combined errors, and the slope d/d eta from eta = 0 to 2 and to 5 (linear while the two
    agree within their errors)."""
    at = {(r['kappa'], r['eta'], r['I']): r for r in rows if r['steady'] and r['homogeneous']}
    table = []
    shown = [e for e in SMALL_ETA if any(k[1] == e for k in at)]
    for (kap, I) in sorted({(k, i) for k, e, i in at if e in (2.0, 5.0)}):
        base = at.get((kap, 0.0, I))
        if base is None:
            continue
        for q in ('mu', 'nu'):
            cells, slopes, first = [], {}, None
            for eta in shown:
                p = at.get((kap, eta, I))
                if p is None:
                    cells.append('–')
                    continue
                z = (p[q] - base[q]) / math.hypot(p[q + '_err'], base[q + '_err']) if eta else 0.0
                cells.append(f"{p[q]:.4f} ± {p[q + '_err']:.4f}" + (f' ({z:+.1f}σ)' if eta else ''))
                if eta and first is None and abs(z) > 2:
                    first = eta
                if eta in (2.0, 5.0):
                    slopes[eta] = ((p[q] - base[q]) / eta, math.hypot(p[q + '_err'], base[q + '_err']) / eta)
            linear = ''
            if len(slopes) == 2:
                (s2, e2), (s5, e5) = slopes[2.0], slopes[5.0]
                linear = (f'{s2:+.4f} ± {e2:.4f} / {s5:+.4f} ± {e5:.4f}: '
                          + ('linear' if abs(s2 - s5) <= 2 * math.hypot(e2, e5) else 'not linear'))
            table.append(f"| {kap:g} | {I:g} | {'μ*' if q == 'mu' else 'ν'} | " + ' | '.join(cells)
                         + f" | {linear} | {'–' if first is None else format(first, 'g')} |")
    if not table:
        return []
    return ['## Small cohesion: how μ* and ν start to change with η', '',
            f"Per κ and I, the values at η = {', '.join(format(e, 'g') for e in shown)} (in brackets: the change from η = 0 "
            'in combined errors), the slope d/dη from η = 0 to 2 and to 5 (linear when they agree within two combined '
            'errors), and the first η whose change exceeds 2σ.', '',
            '| κ | I | | ' + ' | '.join(f'η = {e:g}' for e in shown) + ' | slope to 2 / to 5 | first η beyond 2σ |',
            '|' + '---|' * (len(shown) + 5)] + table + ['']


def rigid_limit_section(path):
    """The rigid limit, read from rigid_limit.json (analysis.rigid_limit): the verdict, mu_inf per (eta, I), the local
    slopes d ln mu* / d ln kappa."""
    try:
        doc = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return []
    if 'saturating' not in doc:
        return ['## The rigid limit (analysis.rigid_limit)', '', f"Not made: {doc.get('error')}.", '']
    sat = doc['saturating']
    lines = ['## The rigid limit (analysis.rigid_limit)', '',
             f"Each (η, I) measured at three stiffnesses or more, up to κ = {doc['stiffest']:g}: {doc['form']} "
             f"(β = {sat['beta']:.2f} ± {sat['beta_err']:.2f}, χ²/dof = {sat['chi2']:.1f}/{sat['dof']}, p = {sat['p_value']:.2g}) "
             f"against a power law without a limit, μ* = C (κ/1e4)^−α per series (χ²/dof = {doc['power']['chi2']:.1f}/"
             f"{doc['power']['dof']}, p = {doc['power']['p_value']:.2g}). Each μ* is read at its "
             f"{doc.get('read_at', 'measured state')}. Verdict: {doc['verdict']}.", '',
             '| η | I | κ measured | μ* at the stiffest | μ*∞ (β shared) | μ*∞, β (its own: 4 κ or more) | '
             'local slopes d ln μ*/d ln κ (softest first) |', '|---|---|---|---|---|---|---|']
    for r in doc['series']:
        own = r.get('own_beta')
        own = '–' if not own else (f"{own['mu_inf']:.3f} ± {own['mu_inf_err']:.3f}, β = {own['beta']:.2f} ± {own['beta_err']:.2f} "
                                   f"(χ² = {own['chi2']:.1f}/{own['dof']})")
        lines.append(f"| {r['eta']:g} | {r['I']:g} | {', '.join(format(k, 'g') for k in r['kappas'])} | {r['mu'][-1]:.4f} ± "
                     f"{r['mu_err'][-1]:.4f} | {r['mu_inf']:.3f} ± {r['mu_inf_err']:.3f} | {own} | "
                     + ', '.join(f"{q['slope']:+.3f} ± {q['err']:.3f}" for q in r['slopes']) + ' |')
    excess = doc.get('excess_over_plateau') or {}
    if excess:
        lines += ['', 'Strong cohesion against the plateau of weak cohesion (analysis.rigid_limit.excess_over_plateau): per I, '
                  'the plateau is the mean μ*∞ of the series with 0 < η ≤ 5, and for each stronger series the local slope '
                  'of ln(μ* − plateau) against ln κ between stiffnesses a decade or so apart (constant for a power-law '
                  'approach; steepening for one faster than any power).', '',
                  '| I | plateau | η | d ln(μ* − plateau)/d ln κ, softest first | μ* − plateau at the stiffest |', '|---|---|---|---|---|']
        for I, v in sorted(excess.items(), key=lambda kv: float(kv[0])):
            for eta, sl in sorted(v['series'].items(), key=lambda kv: float(kv[0])):
                if sl:
                    lines.append(f"| {float(I):g} | {v['plateau']:.3f} ± {v['plateau_err']:.3f} | {float(eta):g} | "
                                 + ', '.join(f"{q['slope']:+.2f} ± {q['err']:.2f} ({q['from']:g}→{q['to']:g})" for q in sl)
                                 + f" | {sl[-1]['excess_at_stiffest']:.4f} |")
    return lines + ['']


def incline_prediction_section(path):
    """The incline predicted from the law alone, read from incline_prediction.json (analysis.incline_prediction)."""
    from analysis.incline_prediction import fmt
    try:
        doc = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return []
    if 'steady' not in doc:
        return ['## The incline predicted from the law (analysis.incline_prediction)', '', f"Not made: {doc.get('error')}.", '']
    lines = ['## The incline predicted from the law (analysis.incline_prediction)', '', doc['method'], '',
             '| Bo_g | θ | surface v: DEM / law | flow rate: DEM / law | plug (d): DEM / law | I: rms deviation | '
             'DEM off the local law within (d): base / top of the flow | ξ/ν_B (d), base / top | ν_B implied, base / top |',
             '|---|---|---|---|---|---|---|---|---|']
    for r in sorted(doc['steady'], key=lambda r: r['Bo']):
        b = r['boundary_reach_d']
        rms = r['I_rel_rms']
        lines.append(f"| {r['Bo']:g} | {r['theta']:g}° | {fmt(r['surface_velocity']['dem'])} / {fmt(r['surface_velocity']['predicted'])} | "
                     f"{fmt(r['flow_rate']['dem'], 1)} / {fmt(r['flow_rate']['predicted'], 1)} | {fmt(r['plug_thickness']['dem'], 1)} / "
                     f"{fmt(r['plug_thickness']['predicted'], 1)} | {fmt(None if rms is None else 100 * rms, 0)} % | "
                     f"{fmt(b['base'], 1)} / {fmt(b['top'], 1)} | "
                     + ' / '.join(fmt((r.get('nonlocal_xi_over_nu_d') or {}).get(s), 1) for s in ('base', 'top')) + ' | '
                     + ' / '.join(fmt((r.get('nonlocal_nu_implied') or {}).get(s), 2) for s in ('base', 'top')) + ' |')
    if doc.get('stopping_angles'):
        lines += ['', '| Bo_g | ramp rate (°/t) | θ_stop DEM | θ_stop law |', '|---|---|---|---|']
        lines += [f"| {q['Bo']:g} | {q['ramp_rate']:g} | {fmt(q['dem'])} | {fmt(q['predicted'])} |"
                  for q in sorted(doc['stopping_angles'], key=lambda q: (q['Bo'], q['ramp_rate']))]
    return lines + ['']


def report(results, shear_dir, incline_dirs, out, I_max=float('inf'), wanted=None):
    runs = combine_replicas(load_runs(shear_dir))
    incline = load_incline([d for d in incline_dirs if Path(d).exists()])
    law, collapse = Path(results) / 'law.json', Path(results) / 'collapse.json'  # this pass's, read, not refitted
    shear_lines, shear_wall = shear_section(runs, I_max, law) if runs else ([], 0)
    incline_lines = incline_section(incline) if incline else []
    if incline and runs:
        incline_lines += incline_against_law_lines(runs, incline, I_max, law=law, collapse=collapse)
    fig_dir = Path(results) / 'figures'
    incline_cpu = sum(cpu_of(s['dir'], s.get('wall_time_s', 0)) for s, _ in incline)
    lines = [f'# Campaign report: {results}', '',
             f'Compute: {shear_wall / 3600:.2f} core-hours (CPU, every session) for {len(runs)} plane-shear runs, '
             f'{incline_cpu / 3600:.2f} for {len(incline)} incline runs (details under Cost).', '']
    roots = [shear_dir, *incline_dirs]
    from campaign.grid import tables
    grid_lines = grid_section(points_table(runs), failed_markers([shear_dir]), tables(wanted)) if runs else []
    lines += (closed_form_section(law) + rigid_limit_section(Path(results) / 'rigid_limit.json') + shear_lines + [''] + grid_lines
              + (small_cohesion_section(points_table(runs)) if runs else []) + collapse_section(runs, collapse)
              + incline_lines + [''] + incline_prediction_section(Path(results) / 'incline_prediction.json') + failed_section(roots)
              + (cost_section(runs, incline, roots) if runs else []) + ['## Figures', ''])
    for name, caption in FIGURES:
        if (fig_dir / f'{name}.png').exists():
            rel = os.path.relpath(fig_dir / f'{name}.png', Path(out).parent)
            lines += [f'![{caption}]({rel})', '', f'*{caption}* ([PDF]({rel[:-4]}.pdf))', '']
    atomic_write_text(out, '\n'.join(lines) + '\n')
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--results', required=True)
    ap.add_argument('--shear', required=True)
    ap.add_argument('--incline', nargs='*', default=[])
    ap.add_argument('--out', required=True)
    ap.add_argument('--I-max', type=float, default=float('inf'), dest='I_max')
    ap.add_argument('--grid', help='the points asked for, as kappa:eta:I words (default: campaign.grid\'s)')
    args = ap.parse_args(argv)
    wanted = [tuple(w.split(':')) for w in args.grid.split()] if args.grid else None
    print(report(args.results, args.shear, args.incline, args.out, args.I_max, wanted))


if __name__ == '__main__':
    main()
