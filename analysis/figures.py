"""The paper's figures from saved runs (PNG and PDF):

    python3 -m analysis.figures --shear SHEAR_DIR [--incline INCLINE_DIR] --out FIG_DIR

fig2a_mu_of_I       mu*(I) per eta, with the fitted law (open: runs not steady; light: beyond the fitted I range)
fig2b_law_params    mu_s*(eta) and b(eta) with their standard errors
fig2cf_mu_of_eta    mu* against eta at I = 0.01, 0.025, 0.05, 0.1: the plane-shear law against the incline layers
fig3_incline        velocity v(y) and inertial number I(y) profiles for each Bo_g and slope
nu_z_of_I           solid fraction and coordination number against I, per eta
law_on_x            the closed form's cohesive excess (mu* and nu less the cohesionless law and the step) against
                    x = (eta/10)(kappa/1e4)^-alpha, the points with the form's curve at three I
"""
import argparse
import itertools
import json
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from common.incline_profiles import bulk_mask  # noqa: E402
from common.run_io import series_file  # noqa: E402
from analysis.law import (combine_replicas, fit_linear, law_table, load_runs, points, read_point_rows, read_points,  # noqa: E402
                          read_table)
from analysis.plotting import save  # noqa: E402

FIG2CF_I = (0.01, 0.025, 0.05, 0.1)
I_BAND = 0.25  # incline layers within +-25 % of the target I are compared with the law at that I


def colours(keys):
    cmap = plt.get_cmap('viridis')
    keys = list(keys)
    return {k: cmap(i / max(1, len(keys) - 1) * 0.9) for i, k in enumerate(keys)}


def kappa_panels(keys):
    """The stiffness levels among (kappa, eta) keys, sorted."""
    return sorted({k for k, _ in keys})


def fig2a(pick, out_dir, I_max=np.inf):
    """mu*(I) per eta, one panel per kappa; open: not steady or banded (left out of the fits)."""
    good, bad = pick('mu_star', 'usable'), pick('mu_star', 'rejected')
    kappas = kappa_panels(set(good) | set(bad))
    fig, axes = plt.subplots(1, len(kappas), figsize=(4.6 * len(kappas), 4), squeeze=False, sharey=True)
    col = colours(sorted({eta for _, eta in set(good) | set(bad)}))
    for ax, kap in zip(axes[0], kappas):
        for eta, c in col.items():
            k = (kap, eta)
            if k in good:
                I, mu, err = good[k]
                fitted = I <= I_max
                ax.errorbar(I[fitted], mu[fitted], yerr=err[fitted], fmt='o', color=c, capsize=2, label=f'η = {eta:g}')
                if np.any(~fitted):  # usable but beyond the fitted range: lighter
                    ax.errorbar(I[~fitted], mu[~fitted], yerr=err[~fitted], fmt='o', color=c, alpha=0.4, capsize=2)
                if np.count_nonzero(fitted) >= 2:
                    f = fit_linear(I[fitted], mu[fitted], err[fitted])
                    x = np.linspace(0, I[fitted].max() * 1.05, 50)
                    ax.plot(x, f['intercept'] + f['slope'] * x, '-', color=c, lw=1)
            if k in bad:
                I, mu, err = bad[k]
                ax.errorbar(I, mu, yerr=err, fmt='o', mfc='none', color=c, capsize=2,
                            label=None if k in good else f'η = {eta:g} (not steady or banded)')
        ax.set_title(f'κ = kn/P = {kap:g}', fontsize=9)
        ax.set_xlabel('inertial number I = γ̇ √(m/P)')
        ax.set_xlim(left=0)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel('effective friction μ* = τ/P (open: not steady or banded)')
    return save(fig, out_dir, 'fig2a_mu_of_I')


def fig2b(table, out_dir):
    """mu_s*(eta) and b(eta), one series per kappa."""
    fig, (ax_mu, ax_b) = plt.subplots(1, 2, figsize=(9, 3.8))
    for marker, kap in zip(itertools.cycle('sodv^p'), kappa_panels(table)):
        keys = [k for k in table if k[0] == kap]
        eta = np.array([e for _, e in keys])
        ax_mu.errorbar(eta, [table[k]['mu_s'] for k in keys], yerr=[table[k]['mu_s_err'] for k in keys], fmt=marker + '-',
                       capsize=2, label=f'κ = {kap:g}')
        ax_b.errorbar(eta, [table[k]['b'] for k in keys], yerr=[table[k]['b_err'] for k in keys], fmt=marker + '-',
                      capsize=2, label=f'κ = {kap:g}')
    for ax, label in ((ax_mu, 'μs* (quasi-static friction)'), (ax_b, 'b (slope in I)')):
        ax.set_xlabel('cohesion number η = Nc/(P d)')
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    return save(fig, out_dir, 'fig2b_law_params')


def nu_z(pick, out_dir):
    fig, (ax_nu, ax_z) = plt.subplots(1, 2, figsize=(9, 3.8))
    nu, z = pick('nu'), pick('z')
    col = colours(sorted({eta for _, eta in nu}))
    styles = dict(zip(kappa_panels(nu), itertools.cycle(['o-', 's--', 'd:', 'v-.', '^-', 'p--'])))  # any number of κ
    for k in nu:
        kap, eta = k
        label = f'η = {eta:g}, κ = {kap:g}'
        ax_nu.errorbar(*nu[k][:2], yerr=nu[k][2], fmt=styles[kap], color=col[eta], capsize=2, label=label)
        ax_z.errorbar(*z[k][:2], yerr=z[k][2], fmt=styles[kap], color=col[eta], capsize=2, label=label)
    for ax, label in ((ax_nu, 'solid fraction ν'), (ax_z, 'coordination number z (all disks)')):
        ax.set_xlabel('inertial number I')
        ax.set_ylabel(label)
        ax.set_xlim(left=0)
    ax_nu.legend(fontsize=6, ncol=2)
    return save(fig, out_dir, 'nu_z_of_I')


def load_incline(roots):
    """[(summary, {window label: profiles dict})] for every finished incline run under the root(s)."""
    out = []
    roots = [roots] if isinstance(roots, (str, Path)) else list(roots or [])
    for s_path in sorted(p for root in roots for p in Path(root).rglob('summary.json')):
        s = json.loads(s_path.read_text())
        if 'protocol' not in s.get('params', {}):
            continue  # not an incline run
        s['dir'] = str(s_path.parent)
        profs = {}
        # a run's own files, or their gzipped copies in a collected results directory (campaign.collect)
        steady_file, ramp_file = series_file(s_path.parent, 'profiles.csv'), series_file(s_path.parent, 'profiles_ramp.csv')
        if steady_file.exists():
            data = np.genfromtxt(steady_file, delimiter=',', names=True)
            profs[s['params']['theta']] = {k: data[k] for k in data.dtype.names}
        if ramp_file.exists():
            data = np.genfromtxt(ramp_file, delimiter=',', names=True)
            for lo in np.unique(data['theta_from'])[::-1]:
                rows = data['theta_from'] == lo
                mid = 0.5 * (lo + data['theta_to'][rows][0])
                profs[round(float(mid), 2)] = {k: data[k][rows] for k in data.dtype.names}
        out.append((s, profs))
    return out


def surface_of(prof):
    from common.incline_profiles import surface_height
    return surface_height(prof['y'], prof['nu'])


def incline_layers(incline):
    """Bulk layers of every flowing incline profile: arrays I, eta, mu* (= tau/P, tan theta when steady), the run's
    kappa (kn / P at the base) and the layer's own kn / P(y), which grows towards the surface as eta does."""
    I, eta, mu, kappa, local = [], [], [], [], []
    for s, profs in incline:
        for prof in profs.values():
            mask = bulk_mask(prof['y'], surface_of(prof)) & (prof['I'] > 1e-3)
            I.extend(prof['I'][mask])
            eta.extend(prof['eta'][mask])
            mu.extend(prof['mu_star'][mask])
            kappa.extend([s['params']['kappa']] * int(np.count_nonzero(mask)))
            local.extend(s['kn'] / prof['P'][mask] if 'kn' in s and 'P' in prof else [np.nan] * int(np.count_nonzero(mask)))
    return np.array(I), np.array(eta), np.array(mu), np.array(kappa), np.array(local)


def law_at(table, kappa, I, eta):
    """mu* of the plane-shear law at stiffness kappa for each (I, eta): mu_s* and b interpolated linearly in eta
    between the fitted cohesions (NaN outside them)."""
    keys = sorted(k for k in table if k[0] == kappa)
    if len(keys) < 2:
        return np.full(np.shape(eta), np.nan)
    e = np.array([k[1] for k in keys], dtype=float)
    mu_s = np.interp(eta, e, [table[k]['mu_s'] for k in keys], left=np.nan, right=np.nan)
    b = np.interp(eta, e, [table[k]['b'] for k in keys], left=np.nan, right=np.nan)
    return mu_s + b * np.asarray(I)


def equivalent_eta(eta, local_kappa, kappa, alpha):
    """The cohesion at stiffness kappa with the same eta / kappa^alpha (the collapse of analysis.collapse) as eta at
    the layer's own stiffness."""
    return np.asarray(eta) * (kappa / np.asarray(local_kappa)) ** alpha


def fig2cf(table, incline, out_dir, kappa=1e4, alpha=None):
    """The plane-shear law at `kappa` against the bulk layers of the incline runs at the same kappa (and, as
    light crosses, at any other). With alpha, the same layers also at the cohesion that has their eta / kappa^alpha
    at the law's kappa (open circles): a layer at depth y has the stiffness kn / P(y), not the base's."""
    fig, axes = plt.subplots(1, len(FIG2CF_I), figsize=(3.2 * len(FIG2CF_I), 3.4), sharey=True)
    keys = [k for k in table if k[0] == kappa]
    eta = np.array([e for _, e in keys], dtype=float)
    layer_I, layer_eta, layer_mu, layer_kappa, layer_local = incline_layers(incline)
    for ax, I in zip(axes, FIG2CF_I):
        law = np.array([table[k]['mu_s'] + table[k]['b'] * I for k in keys])
        # errors of mu_s and b combined as if independent (they are anti-correlated: an overestimate)
        err = np.array([np.hypot(table[k]['mu_s_err'], I * table[k]['b_err']) for k in keys])
        if len(keys):
            ax.errorbar(eta, law, yerr=err, fmt='s-', capsize=2, label=f'plane shear law, κ = {kappa:g}')
        for kap in sorted(set(layer_kappa)):
            near = (np.abs(layer_I / I - 1) < I_BAND) & (layer_kappa == kap)
            if np.any(near):
                same = kap == kappa
                ax.plot(layer_eta[near], layer_mu[near], '.' if same else 'x', alpha=0.6 if same else 0.25,
                        label=f'incline layers, κ = {kap:g}')
                if same and alpha is not None:
                    ax.plot(equivalent_eta(layer_eta[near], layer_local[near], kappa, alpha), layer_mu[near], 'o',
                            mfc='none', alpha=0.6, label=f'the same at η (κ/kn·P(y))^{alpha:.2f}')
        ax.set_title(f'I = {I:g} (incline: ±{I_BAND:.0%})', fontsize=9)
        ax.set_xlabel('cohesion number η')
    axes[0].set_ylabel('effective friction μ*')
    axes[0].legend(fontsize=7)
    if len(axes) > 1 and axes[-1].get_legend_handles_labels()[0]:
        axes[-1].legend(fontsize=7, loc='upper left')
    return save(fig, out_dir, 'fig2cf_mu_of_eta')


def fig3(incline, out_dir, ramp_slopes=2):
    """One column per Bond number: v(y) above, I(y) below; steady runs solid, and for each ramp `ramp_slopes`
    of its windows spread over the ramp (broken)."""
    bonds = sorted({s['params']['Bo'] for s, _ in incline})
    fig, axes = plt.subplots(2, len(bonds), figsize=(3.4 * len(bonds), 6.4), squeeze=False, sharey='col')
    styles = ['-', '--', ':', '-.']
    kappas = {s['params']['kappa'] for s, _ in incline}  # named in the legend when runs differ in stiffness
    for s, profs in sorted(incline, key=lambda t: (t[0]['params']['Bo'], t[0]['params']['protocol'] == 'ramp')):
        column = bonds.index(s['params']['Bo'])
        ax_v, ax_i = axes[0, column], axes[1, column]
        flowing = [(th, p) for th, p in sorted(profs.items(), reverse=True) if np.nanmax(np.abs(p['v'])) > 1e-2]
        ramp = s['params']['protocol'] == 'ramp'
        if ramp:  # the first and the last flowing windows (and between, if asked)
            flowing = [flowing[int(round(j))] for j in np.linspace(0, len(flowing) - 1, ramp_slopes)] if flowing else []
        for k, (th, prof) in enumerate(flowing):
            inside = prof['y'] < surface_of(prof)
            label = (f"θ = {th:g}°" + (f" (ramp {s['params']['ramp_rate']:g}°/t)" if ramp else ' (steady)')
                     + (f", κ = {s['params']['kappa']:g}" if len(kappas) > 1 else ''))
            style = styles[1 + k % 3] if ramp else styles[0]
            width = 1.5 if s['params']['kappa'] == min(kappas) else 2.5  # thick: the stiffer runs
            line, = ax_v.plot(prof['v'][inside], prof['y'][inside], style, lw=width, label=label)
            ax_i.plot(prof['I'][inside], prof['y'][inside], style, lw=width, color=line.get_color())
    for column, bo in enumerate(bonds):
        axes[0, column].set_title(f'Bo_g = {bo:g}' + (f', κ = {min(kappas):g}' if len(kappas) == 1 else ''))
        axes[0, column].set_xlabel('v(y) / √(g d)')
        axes[1, column].set_xlabel('I(y)')
        axes[1, column].set_xlim(0, 0.5)
        axes[0, column].legend(fontsize=7)
    for row in axes:
        row[0].set_ylabel('height above the base y / d')
    return save(fig, out_dir, 'fig3_incline')


LAW_ON_X_I = (0.025, 0.1, 0.2)


def law_on_x(points_csv, law_path, out_dir):
    """The measured excess of every cohesive point (steady, homogeneous) over the closed form's cohesionless part and
    step, against the form's x, beside the form's excess at LAW_ON_X_I; mu* and nu (analysis.closed_form). Each point
    at its measured state, as the form is fitted (closed_form.measured_state); coloured by its nominal kappa and I."""
    from analysis.closed_form import MODELS, measured_state, read, strength
    form = read(law_path)
    if 'mu' not in form:
        return None
    rows = sorted((r for r in read_point_rows(points_csv, 'usable') if float(r['eta']) > 0),
                  key=lambda r: (float(r['kappa']), float(r['eta']), float(r['I'])))
    kappas = sorted({float(r['kappa']) for r in rows})
    col = dict(zip(kappas, plt.get_cmap('viridis')(np.linspace(0, 0.9, len(kappas)))))
    marks = dict(zip(sorted({float(r['I']) for r in rows}), 'vs<o^D>p'))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, q in zip(axes, ('mu', 'nu')):
        p, f, excess = form[q]['params'], MODELS[q]['f'], MODELS[q]['excess']
        alpha = p[MODELS[q]['names'].index('alpha')]
        sign = 1 if q == 'mu' else -1  # nu falls with cohesion
        for r in rows:
            I, eta, kappa = measured_state(r)
            measured = sign * (float(r[q]) - f(p, I, eta, kappa)) + excess(p, I, eta, kappa)
            ax.errorbar(float(strength(eta, kappa, alpha)), measured, float(r[q + '_err']), ls='', marker=marks[float(r['I'])],
                        ms=4, color=col[float(r['kappa'])])
        xs = np.logspace(-2.5, 1, 100)
        for I, ls in zip(LAW_ON_X_I, (':', '-', '--')):
            ax.plot(xs, excess(p, I, 10 * xs, 1e4), 'k', ls=ls, lw=1, label=f'form, I = {I:g}')
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_ylim(1e-3, 3)
        ax.set_xlabel(f'x = (η/10)(κ/1e4)^−α  (α = {alpha:.2f})')
        ax.set_ylabel('μ* − cohesionless − step' if q == 'mu' else 'cohesionless − step − ν')
    for k in kappas:
        axes[0].plot([], [], 'o', color=col[k], label=f'κ = {k:g}')
    axes[0].legend(fontsize=7, ncol=2)
    return save(fig, out_dir, 'law_on_x')


def all_figures(shear_dir, incline_dirs, out_dir, I_max=np.inf, law=None, collapse=None, points_csv=None):
    """law, collapse, points_csv: law.json, collapse.json and points.csv of the same runs, read rather than fitted again
    (with all three the runs' series are not read at all)."""
    runs = None if law and collapse and points_csv else combine_replicas(load_runs(shear_dir))
    table = read_table(law) if law else law_table(runs, I_max)

    def pick(quantity, select=None):
        return read_points(points_csv, quantity, select) if points_csv else points(runs, quantity, select)
    made = [fig2a(pick, out_dir, I_max), nu_z(pick, out_dir)]
    if law and points_csv and law_on_x(points_csv, law, out_dir):
        made.append(Path(out_dir) / 'law_on_x.png')
    if table:
        made.append(fig2b(table, out_dir))
    incline = load_incline([d for d in incline_dirs if Path(d).exists()])
    if incline:
        made.append(fig3(incline, out_dir))
        if table:
            made.append(fig2cf(table, incline, out_dir, alpha=collapse_alpha(runs, results=collapse)))
    return made


def collapse_alpha(runs, min_points=5, results=None):
    """The exponent of eta / kappa^alpha that collapses the plane-shear points best: the mean over the I where
    analysis.collapse has at least min_points points, weighted by points - 2 (a curve through 3 points fits any
    alpha), or None where no I has them. results: collapse.json (analysis.collapse's), read instead of analysing."""
    from analysis.collapse import analyse, read_results
    res = read_results(results) if results else analyse(runs)
    fits = [(r['alpha'], len(r['points']) - 2) for r in res.values()
            if np.isfinite(r['alpha']) and len(r['points']) >= min_points]
    return float(np.average([a for a, _ in fits], weights=[w for _, w in fits])) if fits else None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--shear', required=True, help='directory with finished plane-shear runs')
    ap.add_argument('--incline', nargs='*', default=[], help='directories with finished incline runs')
    ap.add_argument('--out', required=True, help='directory for the figures')
    ap.add_argument('--I-max', type=float, default=np.inf, dest='I_max', help='fit the law up to this I')
    ap.add_argument('--law', help="law.json of these runs (analysis.law's): its fits, not fitted again")
    ap.add_argument('--collapse', help="collapse.json of these runs (analysis.collapse's)")
    ap.add_argument('--points', help="points.csv of these runs (analysis.law's)")
    args = ap.parse_args(argv)
    for path in all_figures(args.shear, args.incline, args.out, args.I_max, args.law, args.collapse, args.points):
        print(path)


if __name__ == '__main__':
    main()
