"""On which combination of eta and kappa does mu* depend? The law's candidates, tested on the plane-shear
points at fixed I:

- eta alone (the paper's premise: kappa large enough not to matter),
- the range of the attraction, 4 Nc / kn = 4 eta d / kappa (in d),
- the adhesion energy, the work to pull a contact apart from rest, 8 Nc^2 / (3 kn) = 8 eta^2 P d^2 / (3 kappa),
- and eta / kappa^alpha with alpha fitted (alpha = 0: eta; 1: the range; 1/2: the energy).

A candidate collapses the data when points with the same value of it have the same mu*, whatever eta and
kappa are. The test of each: pairs of points with (nearly) the same candidate value and eta differing by a
factor of 3 or more; their difference in units of the combined error, less what the difference of their
candidate values (up to 15 %) accounts for along the points' mean slope. And the collapse quality over all
points: each point against the line through its neighbours in the candidate (roughness). The fitted power
eta / kappa^alpha is put to the same pair test at its best alpha ('power').

    python3 -m analysis.collapse RUNS_DIR [--out collapse.json] [--figure DIR]
"""
import argparse
import json
from pathlib import Path
import sys

import numpy as np

from analysis.law import combine_replicas, kappa, load_runs, usable

CANDIDATES = {  # name: (exponent alpha of eta / kappa^alpha, the variable's value from eta and kappa, label)
    'eta': (0.0, lambda eta, k: eta, 'η = Nc/(P d)'),
    'range': (1.0, lambda eta, k: 4 * eta / k, 'attraction range 4 Nc/kn (d)'),
    'energy': (0.5, lambda eta, k: 8 * eta ** 2 / (3 * k), 'adhesion energy 8 Nc²/(3 kn) (P d²)'),
}
POWER = 'power'  # eta / kappa^alpha with the best alpha at each I, tested as the candidates above
SAME = 0.15      # candidate values within 15 % count as the same
ETA_FACTOR = 3   # ... for a pair whose eta differ by at least this factor


def points_at(runs, I, quantity='mu_star'):
    """[(eta, kappa, value, err)] of the usable cohesive runs at this I (eta > 0: at eta = 0 every candidate
    is 0)."""
    out = []
    for r in runs:
        if abs(r['params']['I'] - I) > 1e-9 or not usable(r) or r['params']['eta'] <= 0:
            continue
        q = r['mu_star'] if quantity == 'mu_star' else r['steady'][quantity]
        out.append((float(r['params']['eta']), kappa(r), q['mean'], q['err']))
    return out


def roughness(x, value, err):
    """The collapse quality (after Houdayer and Hartmann, Phys. Rev. B 70, 014418, 2004): each point against
    the straight line (in log x) through its two neighbours in x, in units of the combined error; the mean
    of the squares. ~1 when mu* is a smooth function of x within its errors, >> 1 when points of the same
    x disagree. (A global fit would also count a curve it cannot follow.)"""
    order = np.argsort(x)
    t = np.log(np.asarray(x, dtype=float))[order]
    v, e = np.asarray(value, dtype=float)[order], np.asarray(err, dtype=float)[order]
    if len(v) < 3:
        return float('nan')
    terms = []
    for i in range(1, len(v) - 1):
        span = t[i + 1] - t[i - 1]
        w = 0.5 if span == 0 else (t[i + 1] - t[i]) / span  # weight of the left neighbour
        line = w * v[i - 1] + (1 - w) * v[i + 1]
        terms.append((v[i] - line) ** 2 / (e[i] ** 2 + (w * e[i - 1]) ** 2 + ((1 - w) * e[i + 1]) ** 2))
    return float(np.mean(terms))


def best_alpha(pts, alphas=np.linspace(0, 1.5, 151)):
    """The exponent alpha of eta / kappa^alpha with the smoothest mu* (least roughness), and the roughness
    profile over alphas."""
    eta, k, v, e = (np.array(c) for c in zip(*pts))
    r = np.array([roughness(eta / k ** a, v, e) for a in alphas])
    return float(alphas[np.nanargmin(r)]), alphas, r


def slope(pts, f):
    """d mu* / d ln(candidate) of the weighted straight line through all the points: what a difference of up to
    SAME in the candidate alone moves mu* by, where the points lie on one curve."""
    x = np.log([f(p[0], p[1]) for p in pts])
    v, e = np.array([p[2] for p in pts]), np.array([p[3] for p in pts])
    return float(np.polyfit(x, v, 1, w=1 / e)[0]) if len(pts) >= 2 and np.ptp(x) > 0 else 0.0


LOCAL_WINDOW = np.log(3.0)  # local_slope: the points within a factor 3 of the pair's candidate value


def local_slope(pts, f, centre, exclude=()):
    """d mu* / d ln(candidate) near the candidate value `centre`: the weighted line through the points (other than
    `exclude`) within LOCAL_WINDOW of it in ln(candidate), or the mean slope of all the points where fewer than two
    distinct values lie there. The curve is not straight in ln(candidate): near 4 eta/kappa ~ 3e-3 its local slope
    is 2-3 times the mean one, which a pair's correction must follow (issue 37)."""
    near = [p for p in pts if p not in exclude and abs(np.log(f(p[0], p[1]) / centre)) <= LOCAL_WINDOW]
    x = np.log([f(p[0], p[1]) for p in near]) if near else np.array([])
    if len(near) < 2 or np.ptp(x) == 0:
        return slope(pts, f)
    return float(np.polyfit(x, [p[2] for p in near], 1, w=[1 / p[3] for p in near])[0])


def pairs(pts, f):
    """Pairs of points whose candidate values f(eta, kappa) agree within SAME and whose eta differ by ETA_FACTOR or
    more: [(point a, point b, candidate a, candidate b, z)], z the difference of their mu* in units of the combined
    error, less what the candidate's own difference accounts for along the local slope of the other points there
    (local_slope)."""
    out = []
    for i, a in enumerate(pts):
        for b in pts[i + 1:]:
            ca, cb = f(a[0], a[1]), f(b[0], b[1])
            if abs(ca / cb - 1) <= SAME and max(a[0], b[0]) / min(a[0], b[0]) >= ETA_FACTOR:
                s = local_slope(pts, f, np.sqrt(ca * cb), exclude=(a, b))
                out.append((a, b, ca, cb, (a[2] - b[2] - s * np.log(ca / cb)) / np.hypot(a[3], b[3])))
    return out


KAPPA_STEP = 2.5  # kappa_slopes: stiffnesses at least this far apart, so that a slope is not a difference of noise


def kappa_slopes(pts, step=KAPPA_STEP):
    """How fast mu* falls with kappa at each eta: [{'eta', 'from', 'to', 'slope', 'err'}], slope = d ln mu*/d ln kappa
    between successive stiffnesses of that eta (each at least `step` times the one before). A single power
    eta / kappa^alpha implies slope = -alpha d ln mu*/d ln eta along the collapse curve, so its sign and size tell how
    the kappa dependence changes with eta and with kappa."""
    out = []
    for eta in sorted({p[0] for p in pts}):
        chain = []
        for p in sorted((p for p in pts if p[0] == eta), key=lambda p: p[1]):
            if not chain or p[1] >= step * chain[-1][1]:
                chain.append(p)
        for (_, k1, m1, e1), (_, k2, m2, e2) in zip(chain, chain[1:]):
            span = np.log(k2 / k1)
            out.append({'eta': eta, 'from': k1, 'to': k2, 'slope': float(np.log(m2 / m1) / span),
                        'err': float(np.hypot(e1 / m1, e2 / m2) / span)})
    return out


def analyse(runs, I_values=(0.025, 0.1, 0.2)):
    """{I: {'points', per candidate: roughness and its pairs, 'alpha': best alpha}} for the I with data."""
    out = {}
    for I in I_values:
        pts = points_at(runs, I)
        if len({p[1] for p in pts}) < 2 or len(pts) < 3:
            continue  # one stiffness only: nothing to collapse
        res = {'points': [dict(zip(('eta', 'kappa', 'mu', 'mu_err'), p)) for p in pts]}
        eta, k, v, e = (np.array(c) for c in zip(*pts))
        def tested(f):
            return {'roughness': roughness(f(eta, k), v, e),
                    'pairs': [{'a': dict(zip(('eta', 'kappa', 'mu', 'mu_err'), a)),
                               'b': dict(zip(('eta', 'kappa', 'mu', 'mu_err'), b)), 'z': float(z)}
                              for a, b, _, _, z in pairs(pts, f)]}
        for name, (_, f, _) in CANDIDATES.items():
            res[name] = tested(f)
        res['alpha'] = best_alpha(pts)[0]
        # the fitted power, put to the same test: pairs with the same eta / kappa^alpha and eta 3x apart (its alpha
        # comes from these points, so a pair it fails is the stronger evidence)
        power = tested(lambda eta_, k_, a=res['alpha']: eta_ / k_ ** a)
        res['alpha_roughness'], res[POWER] = power['roughness'], power  # the least roughness over the alphas tried
        res['kappa_slopes'] = kappa_slopes(pts)
        out[I] = res
    return out


def verdict(name, res):
    """'collapses', 'fails' or 'untested' for a candidate at one I, from its falsification pairs (|z| <= 3
    for every pair: collapses)."""
    p = res[name]['pairs']
    if not p:
        return 'untested'
    return 'collapses' if all(abs(q['z']) <= 3 for q in p) else 'fails'


def figure(runs, out_dir, I_values=(0.025, 0.1)):
    """mu* and nu against eta, the range, the energy and eta / kappa^alpha with the alpha that collapses best at
    that I, coloured by kappa."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from analysis.plotting import save
    rows = [I for I in I_values if points_at(runs, I)]
    if not rows:
        return None
    fig, axes = plt.subplots(2 * len(rows), len(CANDIDATES) + 1, figsize=(16, 3.3 * 2 * len(rows)), squeeze=False)
    fitted = analyse(runs, rows)
    kappas = sorted({kappa(r) for r in runs})
    cmap = plt.get_cmap('plasma')
    col = {k: cmap(i / max(1, len(kappas) - 1) * 0.85) for i, k in enumerate(kappas)}
    for row, I in enumerate(rows):
        for q, quantity, label in ((0, 'mu_star', 'μ*'), (1, 'nu', 'ν')):
            pts = points_at(runs, I, quantity)
            columns = list(CANDIDATES.values())
            alpha = fitted.get(I, {}).get('alpha')
            if alpha is not None and np.isfinite(alpha):
                columns.append((alpha, lambda eta, k, a=alpha: eta / k ** a,
                                f'η / κ^{alpha:.2f} (best, roughness {fitted[I]["alpha_roughness"]:.1f})'))
            for c, (_, f, xlabel) in enumerate(columns):
                ax = axes[2 * row + q][c]
                for k in kappas:
                    sel = [p for p in pts if p[1] == k]
                    if sel:
                        eta, _, v, e = zip(*sel)
                        ax.errorbar([f(x, k) for x in eta], v, yerr=e, fmt='o', color=col[k], capsize=2, label=f'κ = {k:g}')
                ax.set_xscale('log')
                ax.set_xlabel(xlabel)
                ax.set_ylabel(f'{label} at I = {I:g}')
        axes[2 * row][0].legend(fontsize=7)
    return save(fig, out_dir, 'collapse_mu_nu')


def kappa_slopes_figure(runs, out_dir, I_values=(0.025, 0.1, 0.2)):
    """d ln mu*/d ln kappa against eta (kappa_slopes), one panel per I with data, a marker per pair of stiffnesses:
    a single power eta / kappa^alpha would put them on one curve, -alpha d ln mu*/d ln eta."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from analysis.plotting import save
    slopes = {I: kappa_slopes(points_at(runs, I)) for I in I_values}
    slopes = {I: rows for I, rows in slopes.items() if rows}
    if not slopes:
        return None
    fig, axes = plt.subplots(1, len(slopes), figsize=(4.5 * len(slopes), 3.6), squeeze=False, sharey=True)
    spans = sorted({(r['from'], r['to']) for rows in slopes.values() for r in rows})
    markers = dict(zip(spans, 'osD^v<>ph*'))
    colours = {span: plt.get_cmap('tab10')(i % 10) for i, span in enumerate(spans)}  # the same pair alike in every panel
    for ax, (I, rows) in zip(axes[0], slopes.items()):
        for span in spans:
            sel = [r for r in rows if (r['from'], r['to']) == span]
            if sel:
                ax.errorbar([r['eta'] for r in sel], [r['slope'] for r in sel], yerr=[r['err'] for r in sel],
                            fmt=markers.get(span, 'o'), color=colours[span], capsize=2, label=f'κ = {span[0]:g} → {span[1]:g}')
        ax.axhline(0, color='grey', lw=0.5)
        ax.set(xlabel='η', title=f'I = {I:g}')
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel('d ln μ* / d ln κ')
    return save(fig, out_dir, 'kappa_slopes')


def read_results(path):
    """What main wrote to collapse.json, {I: analyse's result}: what the figures and the report read."""
    return {float(k): v for k, v in json.loads(Path(path).read_text()).items()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('root')
    ap.add_argument('--out')
    ap.add_argument('--figure', help='directory for collapse_mu_nu.png/pdf and kappa_slopes.png/pdf')
    args = ap.parse_args(argv)
    runs = combine_replicas(load_runs(args.root))
    if not runs:
        sys.exit(f'no finished run under {args.root}')
    res = analyse(runs)
    for I, r in res.items():
        print(f"I = {I:g}: {len(r['points'])} points; best alpha (eta / kappa^alpha) = {r['alpha']:.2f} "
              f"(roughness {r['alpha_roughness']:.2f})")
        for name in [*CANDIDATES, POWER]:
            zs = ', '.join(f"{q['a']['eta']:g}/{q['a']['kappa']:g} vs {q['b']['eta']:g}/{q['b']['kappa']:g}: z = {q['z']:+.1f}"
                           for q in r[name]['pairs'])
            print(f"  {name:7s} roughness {r[name]['roughness']:7.2f}  {verdict(name, r):10s} {zs}")
    if args.out:
        from common.run_io import atomic_write_text
        atomic_write_text(args.out, json.dumps({str(k): v for k, v in res.items()}, indent=2) + '\n')
    if args.figure:
        for made in (figure(runs, args.figure), kappa_slopes_figure(runs, args.figure)):
            if made:  # None: too few points for it
                print(made)


if __name__ == '__main__':
    main()
