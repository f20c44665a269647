"""Accuracy against cost of plane shear, from the runs of bench/accuracy_cost_sweep.py: per point of the law and
per setting, mu* and its deviation from the converged reference in units of the error bar, against the
CPU time; the averaging strain and the transient from the base runs' time series; the Pareto front of
error against cost. Writes OUT/accuracy_cost.{csv,md} and OUT/accuracy_cost_{settings,pareto}.png.

    /usr/bin/python3 -m analysis.accuracy_cost RUNS_DIR OUT_DIR

The converged mu* of a point: the base run corrected by each setting's reference run (errors assumed
additive, one setting at a time): mu_conv = mu_base + sum_s (mu_ref_s - mu_base), its variance the sum of
the references' variances plus (1 - k)^2 that of the base, k = the number of settings with a reference.
The error of a run: sqrt(err^2 + (mu - mu_conv)^2), its statistical and its systematic part.

The statistical errors are the block-averaging errors scaled by each point's replica factor: the scatter
of the seed replicas (independent packings, otherwise the base run) over their block errors,
f = sqrt(sum ((mu_i - mean)/err_i)^2 / (k - 1)), when it is above 1 (block averaging misses
correlations longer than its blocks).
"""
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

from common.steady import friction_from_stress, steady_window
from common.run_io import atomic_write_csv, atomic_write_text

from common.accuracy_sweep import BASE, POINTS, SWEEPS, reference, run_dir, values

LABELS = {'dt_fraction': 'dt / t_c', 'kappa': 'κ = k_n / P', 'n': 'disks n', 'verlet': 'Verlet distance / r_min',
          'record_strain': 'strain between records', 'strain': 'averaging strain'}


def load(out):
    """A run's summary as a flat record, or None if it did not finish."""
    f = Path(out) / 'summary.json'
    if not f.exists():
        return None
    s = json.loads(f.read_text())
    return {'mu': s['mu_star']['mean'], 'err': s['mu_star']['err'], 'nu': s['steady']['nu']['mean'],
            'nu_err': s['steady']['nu']['err'], 'cpu_s': s['cpu_time_s'], 'cpu_shear_s': s['cpu_time_shear_s'],
            'disk_steps_per_s': s['disk_steps_per_s'], 'steps': s['steps'], 'n': s['n'],
            'max_overlap': s['steady']['max_overlap']['mean'], 'strain': s['strain_reached'],
            'transient': s['params']['transient_strain']}


def failures(runs):
    """(point, setting, value, message) of the runs that stopped without a summary: the guard's message."""
    out = []
    for point in POINTS:
        for setting in SWEEPS:
            for v in values(point, setting):
                d = run_dir(runs, point, setting, v)
                log = d / 'log.txt'
                if not (d / 'summary.json').exists() and log.exists():
                    lines = [l for l in log.read_text().splitlines() if 'unstable' in l.lower() or 'Error' in l]
                    if lines:
                        out.append((point, setting, v, lines[-1].strip()[-200:]))
    return out


def series(out):
    """A run's time series, column name -> array."""
    with open(Path(out) / 'timeseries.csv') as f:
        rows = list(csv.reader(f))
    return {c: np.array([float(r[k]) for r in rows[1:]]) for k, c in enumerate(rows[0])}


def sweep_rows(runs):
    """One row per finished run: point, setting, value and its record."""
    rows = []
    for point in POINTS:
        for setting in SWEEPS:
            for v in values(point, setting):
                r = load(run_dir(runs, point, setting, v))
                if r is not None:
                    rows.append({'point': point, 'setting': setting, 'value': v, **r})
    return rows


def converged(rows, point):
    """mu_conv and its error for a point (see the module doc), or None without a base run."""
    base = next((r for r in rows if r['point'] == point and r['value'] == BASE[r['setting']]), None)
    if base is None:
        return None
    refs = [next((r for r in rows if r['point'] == point and r['setting'] == s and r['value'] == v), None)
            for s, v in ((s, reference(point, s)) for s in SWEEPS) if v != BASE[s]]
    refs = [r for r in refs if r is not None]
    mu = base['mu'] + sum(r['mu'] - base['mu'] for r in refs)
    var = sum(r['err'] ** 2 for r in refs) + (1 - len(refs)) ** 2 * base['err'] ** 2
    return mu, math.sqrt(var), base


def replica_factor(rows, point):
    """(f, number of replicas): the scatter of the seed replicas in units of their block errors."""
    reps = [r for r in rows if r['point'] == point and r['setting'] == 'seed']
    if len(reps) < 3:
        return float('nan'), len(reps)
    mu = np.array([r['mu'] for r in reps])
    err = np.array([r.get('err_block', r['err']) for r in reps])
    return float(np.sqrt(np.sum(((mu - mu.mean()) / err) ** 2) / (len(reps) - 1))), len(reps)


def with_deviations(rows):
    """Each row gains: err_block (the block-averaging error), err (scaled by the point's replica factor
    when above 1), dev (from its sweep's reference), z (dev in units of the combined error bar),
    total_err (statistical and systematic, against the point's converged mu*)."""
    factors = {p: replica_factor(rows, p)[0] for p in {r['point'] for r in rows}}
    for r in rows:
        r['err_block'] = r.get('err_block', r['err'])
        f = factors[r['point']]
        r['err'] = r['err_block'] * (f if f > 1 else 1.0)
    conv = {p: converged(rows, p) for p in factors}  # once per point, from the scaled errors
    for r in rows:
        ref = next((q for q in rows if q['point'] == r['point'] and q['setting'] == r['setting']
                    and q['value'] == reference(r['point'], r['setting'])), None)
        if ref is not None:
            r['dev'] = r['mu'] - ref['mu']
            both = math.hypot(r['err'], ref['err']) if ref is not r else r['err']
            r['z'] = r['dev'] / both if ref is not r else 0.0
        if conv[r['point']] is not None:
            r['total_err'] = math.hypot(r['err'], r['mu'] - conv[r['point']][0])
    return rows


def averaging_strain_rows(runs, point, lengths=(0.5, 1, 2, 4, 8, 16, 32)):
    """The base run cut to shorter averaging windows: mu* +- err and the CPU time a run of that length
    would have taken (preparation plus shear time in proportion to the strain)."""
    out = run_dir(runs, point, 'n', BASE['n'])
    base = load(out)
    if base is None:
        return []
    s = series(out)
    prep = base['cpu_s'] - base['cpu_shear_s']
    rows = []
    for length in lengths:
        end = base['transient'] + length
        if end > s['strain'][-1] + 1e-9:
            break
        window = [i for i in steady_window(s['strain'], base['transient']) if s['strain'][i] <= end + 1e-9]
        if len(window) < 32:
            continue
        f = friction_from_stress(s['time'], s['int_sxy'], s['int_syy'], window)
        rows.append({'point': point, 'setting': 'strain', 'value': length, 'mu': f['mean'], 'err': f['err'],
                     'cpu_s': prep + base['cpu_shear_s'] * end / base['strain']})
    return rows


def mu_from_strains(out, starts):
    """{start strain: mu* averaged from it to the end of the run}: what the transient still changes
    (a start that leaves fewer than 32 records is left out)."""
    s = series(out)
    res = {}
    for t0 in starts:
        window = steady_window(s['strain'], t0)
        if len(window) >= 32:
            res[t0] = friction_from_stress(s['time'], s['int_sxy'], s['int_syy'], window)
    return res


def transient_rows(runs, point, starts=(0, 0.25, 0.5, 1, 2, 4, 6)):
    """mu* of the base run averaged from each start strain to its end: how long the transient is."""
    out = run_dir(runs, point, 'n', BASE['n'])
    if load(out) is None:
        return []
    return [{'point': point, 'from_strain': t0, 'mu': f['mean'], 'err': f['err']}
            for t0, f in mu_from_strains(out, starts).items()]


def find(rows, point, setting, value):
    return next((r for r in rows if r['point'] == point and r['setting'] == setting and r['value'] == value), None)


def bias(rows, point, setting, value):
    """The systematic error of one setting's value against its reference, corrected for the noise of the
    difference of two runs: sqrt(max(dev^2 - err^2 - err_ref^2, 0)); None if either run is missing."""
    r, ref = find(rows, point, setting, value), find(rows, point, setting, reference(point, setting))
    if r is None or ref is None:
        return None
    if r is ref:
        return 0.0
    return math.sqrt(max((r['mu'] - ref['mu']) ** 2 - r['err'] ** 2 - ref['err'] ** 2, 0.0))


def combinations(rows, point, strains=tuple(2.0 ** np.arange(-1, 11))):
    """Modelled (cost, error, dt, kappa, n, S) of the combinations of the swept dt, kappa and n with an
    averaging strain S. Error: the base run's statistical error, times the ratio of the dt and kappa runs'
    errors to it, scaled as 1/sqrt(n S), combined with the biases of the three settings (errors taken as independent and additive). Cost: the base run's
    preparation and shear CPU per strain, times the ratios measured for each setting on its own."""
    base = find(rows, point, 'n', BASE['n'])
    if base is None:
        return []
    prep0, shear0 = base['cpu_s'] - base['cpu_shear_s'], base['cpu_shear_s'] / base['strain']
    nS0 = base['n'] * (base['strain'] - base['transient'])
    out = []
    for dt in values(point, 'dt_fraction'):
        for kappa in values(point, 'kappa'):
            for n in values(point, 'n'):
                runs = [find(rows, point, s, v) for s, v in (('dt_fraction', dt), ('kappa', kappa), ('n', n))]
                biases = [bias(rows, point, s, v) for s, v in (('dt_fraction', dt), ('kappa', kappa), ('n', n))]
                if None in runs or None in biases:
                    continue
                prep = prep0 * np.prod([(r['cpu_s'] - r['cpu_shear_s']) / prep0 for r in runs])
                shear = shear0 * np.prod([r['cpu_shear_s'] / r['strain'] / shear0 for r in runs])
                # the noise itself depends on dt and kappa (at eta = 30, kappa = 1e5 is 4 times quieter):
                # the base error times the measured ratio of each of those runs, then 1/sqrt(n S)
                noise = base['err'] * np.prod([r['err'] / base['err'] for r in runs[:2]])
                for S in strains:
                    err = math.sqrt(noise ** 2 * nS0 / (n * S) + sum(b ** 2 for b in biases))
                    out.append((prep + shear * (base['transient'] + S), err, dt, kappa, n, S))
    return out


def cheapest(combos, target):
    """The least costly combination whose error is at most target, or None."""
    ok = [c for c in combos if c[1] <= target]
    return min(ok) if ok else None


def pareto(points):
    """The (cost, error) pairs that no other pair beats in both."""
    front, best = [], math.inf
    for c, e, *rest in sorted(points):
        if e < best:
            front.append((c, e, *rest))
            best = e
    return front


def figures(rows, strain_rows, out):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    settings = [s for s in SWEEPS if s != 'seed'] + ['strain']  # replicas calibrate the errors, not a setting
    colors = dict(zip(POINTS, ['C0', 'C1', 'C3']))
    fig, axes = plt.subplots(2, len(settings), figsize=(3.2 * len(settings), 6))
    for col, setting in enumerate(settings):
        for point in POINTS:
            sel = sorted((r for r in rows + strain_rows if r['point'] == point and r['setting'] == setting),
                         key=lambda r: r['value'])
            if not sel:
                continue
            # each setting against its own reference (the averaging strain against the whole base run)
            base = find(rows, point, 'n', BASE['n'])
            if base is None:
                continue
            ref = [r['mu'] - r['dev'] if 'dev' in r else base['mu'] for r in sel]
            x = [r['value'] for r in sel]
            axes[0, col].errorbar(x, [(r['mu'] - m) / m * 100 for r, m in zip(sel, ref)],
                                  yerr=[r['err'] / m * 100 for r, m in zip(sel, ref)], fmt='o-', color=colors[point],
                                  capsize=2, ms=4, label=point.replace('_', ', ').replace('eta', 'η = ').replace('I', 'I = '))
            axes[1, col].plot(x, [r['cpu_s'] for r in sel], 'o-', color=colors[point], ms=4)
        base_value = BASE.get(setting)
        for ax in axes[:, col]:
            ax.set_xscale('log')
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            if base_value is not None:
                ax.axvline(base_value, color='0.6', lw=0.8, ls=':')
        axes[0, col].axhline(0, color='k', lw=0.6)
        axes[1, col].set_xlabel(LABELS[setting])
        axes[1, col].set_yscale('log')
    axes[0, 0].set_ylabel('(μ* − μ*_ref) / μ*_ref  (%)\nref: the sweep\'s converged end')
    axes[1, 0].set_ylabel('CPU time of the run (s)')
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / 'accuracy_cost_settings.png', dpi=130)
    plt.close(fig)

    fig, axes = plt.subplots(1, len(POINTS), figsize=(4.2 * len(POINTS), 3.8))
    markers = dict(zip(settings, 'osD^vx'))
    for ax, point in zip(axes, POINTS):
        conv = converged(rows, point)
        combos = combinations(rows, point)
        if conv is None or not combos:
            continue
        scale = 100 / abs(conv[0])
        ax.plot([c[0] for c in combos], [c[1] * scale for c in combos], '.', color='0.8', ms=3,
                label='combinations (model)')
        front = pareto(combos)
        ax.plot([c[0] for c in front], [c[1] * scale for c in front], 'k-', lw=1, label='Pareto front')
        for setting in settings[:-1]:  # each measured run: its statistical error and its setting's bias
            sel = [(r['cpu_s'], math.hypot(r['err'], bias(rows, point, setting, r['value']) or 0.0))
                   for r in rows if r['point'] == point and r['setting'] == setting]
            ax.plot([p[0] for p in sel], [p[1] * scale for p in sel], markers[setting], mfc='none', label=LABELS[setting])
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_xlabel('CPU time (s)')
        ax.set_title(point.replace('_', ', ').replace('eta', 'η = ').replace('I', 'I = '), fontsize=10)
    axes[0].set_ylabel('error of μ*: statistical ⊕ systematic (%)')
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / 'accuracy_cost_pareto.png', dpi=130)
    plt.close(fig)


def table(rows, strain_rows, transients):
    lines = ['| point | setting | value | μ* | err | dev from sweep ref | z | total err (%) | ν | CPU s | disk-steps/s |',
             '|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        lines.append(f"| {r['point']} | {r['setting']} | {r['value']:g} | {r['mu']:.4f} | {r['err']:.4f} | "
                     f"{r.get('dev', float('nan')):+.4f} | {r.get('z', float('nan')):+.1f} | "
                     f"{100 * r.get('total_err', float('nan')) / abs(r['mu']):.2f} | {r['nu']:.4f} | {r['cpu_s']:.0f} | "
                     f"{r['disk_steps_per_s'] / 1e6:.2f} M |")
    lines += ['', '| point | averaging strain | μ* | err | CPU s (estimated) |', '|---|---|---|---|---|']
    lines += [f"| {r['point']} | {r['value']:g} | {r['mu']:.4f} | {r['err']:.4f} | {r['cpu_s']:.0f} |" for r in strain_rows]
    lines += ['', '| point | averaged from strain | μ* | err |', '|---|---|---|---|']
    lines += [f"| {r['point']} | {r['from_strain']:g} | {r['mu']:.4f} | {r['err']:.4f} |" for r in transients]
    return '\n'.join(lines) + '\n'


def main(runs, out):
    runs, out = Path(runs), Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = with_deviations(sweep_rows(runs))
    strain_rows = [r for p in POINTS for r in averaging_strain_rows(runs, p)]
    transients = [r for p in POINTS for r in transient_rows(runs, p)]
    cols = ['point', 'setting', 'value', 'mu', 'err', 'err_block', 'dev', 'z', 'total_err', 'nu', 'nu_err', 'cpu_s', 'cpu_shear_s',
            'disk_steps_per_s', 'steps', 'n', 'max_overlap', 'strain']
    atomic_write_csv(out / 'accuracy_cost.csv', cols, [[r.get(c, '') for c in cols] for r in rows])
    conv = {p: converged(rows, p) for p in POINTS}
    head = ['| point | μ*_conv | ± | replica factor (replicas) |', '|---|---|---|---|']
    head += [f'| {p} | {c[0]:.4f} | {c[1]:.4f} | {replica_factor(rows, p)[0]:.2f} ({replica_factor(rows, p)[1]}) |'
             for p, c in conv.items() if c]
    head += ['', '| point | target error | cheapest: dt/t_c | κ | n | averaging strain | CPU s (model) |', '|---|---|---|---|---|---|---|']
    for p, c in conv.items():
        for rel in (0.02, 0.01, 0.005):
            best = c and cheapest(combinations(rows, p), rel * abs(c[0]))
            head.append(f'| {p} | {100 * rel:g} % | ' + (' | '.join(f'{x:g}' for x in best[2:]) + f' | {best[0]:.0f} |'
                                                        if best else 'not reached | | | | |'))
    failed = failures(runs)
    if failed:
        head += ['', '| point | setting | value | stopped by |', '|---|---|---|---|']
        head += [f'| {p} | {s} | {v:g} | {m} |' for p, s, v, m in failed]
    atomic_write_text(out / 'accuracy_cost_tables.md', '\n'.join(head) + '\n\n' + table(rows, strain_rows, transients))
    figures(rows, strain_rows, out)
    print((out / 'accuracy_cost_tables.md').read_text())


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else 'results')
