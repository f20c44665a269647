"""The incline predicted from the plane-shear law alone (issue 37): each layer's pressure P(y) (the DEM's, time
averaged; with m = g = d = 1), hence its cohesion eta(y) = Bo_g / P(y) and stiffness kappa(y) = kn / P(y), gives its
inertial number by mu*(I(y), eta(y), kappa(y)) = tan(theta) (law.json's closed form), its shear rate
I(y) sqrt(P(y)/m), and, integrated from the base (no slip there), the velocity profile v(y), the surface velocity and
the flow rate Q = integral of nu v dy. A layer where mu*(0, eta, kappa) >= tan(theta) does not flow: the plug, from
the surface down to the first layer that flows. The stopping angle of a layer at rest is where the base, the layer of
least cohesion, stops flowing: tan(theta_stop) = mu*(0, eta_base, kappa_base), P_base = nu_0 (4/pi) H g cos(theta).
Where the DEM leaves the local law near a boundary, the reach is set against the relaxation length of the non-local
rheology of Bouzid et al. (PRL 111, 238301, 2013), xi = nu d / sqrt(|mu - mu_s|), which diverges at the yield point:
xi / nu from the law at the base's and the top flowing layer's (mu = tan(theta), mu_s = mu*(0, eta, kappa)), and the
nu = reach / (xi / nu) each boundary implies (a non-local picture holds if one nu fits all).

    python3 -m analysis.incline_prediction --law law.json --incline INCLINE_DIR [--out prediction.json] [--figure DIR]
"""
import argparse
import json
import math
from pathlib import Path

import numpy as np

from analysis.closed_form import mu_model, read as read_closed_form
from common.run_io import atomic_write_text, read_csv, series_file

I_MAX = 0.6  # above it no steady flow is sought (the law is measured to I = 0.3; mu* bends over above)


def local_I(law_mu, tan_theta, eta, kappa):
    """I with mu*(I, eta, kappa) = tan(theta): 0 where the law's static friction already exceeds tan(theta) (no flow),
    NaN where even I_MAX does not reach it (no steady flow: the layer accelerates). Bisection: mu* grows with I."""
    p = law_mu['params']
    f = lambda I: mu_model(p, I, eta, kappa) - tan_theta  # noqa: E731
    if f(0.0) >= 0:
        return 0.0
    if f(I_MAX) < 0:
        return float('nan')
    lo, hi = 0.0, I_MAX
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def predicted_profile(law, prof, bo, kn, theta_deg):
    """{'y', 'I', 'shear_rate', 'v', 'eta', 'kappa'} of the layers below the surface (where the DEM has grains)."""
    tan_theta = math.tan(math.radians(theta_deg))
    inside = (np.asarray(prof['nu']) > 0.3) & (np.asarray(prof['P']) > 0)
    y, P = np.asarray(prof['y'])[inside], np.asarray(prof['P'])[inside]
    eta, kappa = bo / P, kn / P
    I = np.array([local_I(law['mu'], tan_theta, e, k) for e, k in zip(eta, kappa)])
    rate = I * np.sqrt(P)
    dy = np.diff(np.concatenate([[y[0] - (y[1] - y[0]) / 2], (y[1:] + y[:-1]) / 2, [y[-1] + (y[-1] - y[-2]) / 2]]))
    v = np.cumsum(rate * dy) - 0.5 * rate * dy  # at the layers' centres, v = 0 at the base's top
    return {'y': y, 'I': I, 'shear_rate': rate, 'v': v, 'eta': eta, 'kappa': kappa, 'dy': dy,
            'nu': np.asarray(prof['nu'])[inside], 'v_dem': np.asarray(prof['v'])[inside],
            'I_dem': np.asarray(prof['I'])[inside]}


def plug(y, I):
    """Thickness of the layer at the top that does not flow (I = 0) in the prediction."""
    flowing = np.nonzero(I > 0)[0]
    if len(flowing) == 0:
        return float(y[-1] - y[0] + (y[1] - y[0]))
    return float(y[-1] - y[flowing[-1]])


def stopping_angle(law, bo, kappa_base_ratio, H, nu0=0.8):
    """theta_stop (degrees) from the law: the base stops flowing when tan(theta) <= mu*(0, eta_base, kappa_base);
    P_base = nu0 (4/pi) H cos(theta) depends on theta, so the condition is solved by fixed-point iteration.
    kappa_base_ratio: kn (the run's), so that kappa_base = kn / P_base."""
    theta = 25.0
    for _ in range(100):
        P = nu0 * 4 / math.pi * H * math.cos(math.radians(theta))
        new = math.degrees(math.atan(mu_model(law['mu']['params'], 0.0, bo / P, kappa_base_ratio / P)))
        if abs(new - theta) < 1e-9:
            break
        theta = new
    return theta


BOUNDARY_DEVIATION = 0.15  # a layer's I is the law's where it is within 15 % of it (the bulk's scatter is ~5 %)


def boundary_reach(y, I_law, I_dem):
    """How far (in d) the DEM's I departs from the local law's by more than BOUNDARY_DEVIATION from the base up, and
    from the top of the flowing layer (the surface, or the plug's edge) down: (base, top), None where it never
    comes within it."""
    flowing = np.nonzero((I_law > 0) & np.isfinite(I_dem))[0]
    if len(flowing) == 0:
        return None, None
    close = np.abs(I_dem[flowing] / I_law[flowing] - 1) <= BOUNDARY_DEVIATION
    if not close.any():
        return None, None
    first, last = flowing[np.argmax(close)], flowing[len(close) - 1 - np.argmax(close[::-1])]
    return float(y[first] - y[0]), float(y[flowing[-1]] - y[last])


def nonlocal_length(law, tan_theta, eta, kappa):
    """xi / nu (in d) of Bouzid et al.'s gradient expansion at a layer: 1 / sqrt(|tan(theta) - mu_s(eta, kappa)|)."""
    return 1 / math.sqrt(abs(tan_theta - mu_model(law['mu']['params'], 0.0, eta, kappa)))


def nanmax(x):
    x = np.asarray(x, dtype=float)
    return float(np.max(x[np.isfinite(x)])) if np.isfinite(x).any() else float('nan')


def compare(law, runs):
    """Per steady incline run: predicted against measured surface velocity, flow rate, plug; the profiles."""
    out = []
    for s, prof in runs:
        p = s['params']
        pr = predicted_profile(law, prof, p['Bo'], s['kn'], p['theta'])
        flux = lambda v: float(np.nansum(pr['nu'] * v * pr['dy']))  # noqa: E731
        ok = np.isfinite(pr['I']) & (pr['I'] > 0) & np.isfinite(pr['I_dem'])
        reach = dict(zip(('base', 'top'), boundary_reach(pr['y'], pr['I'], pr['I_dem'])))
        flowing = np.nonzero(pr['I'] > 0)[0]
        ends = {'base': flowing[0], 'top': flowing[-1]} if len(flowing) else {}
        tan_theta = math.tan(math.radians(p['theta']))
        xi = {side: nonlocal_length(law, tan_theta, pr['eta'][j], pr['kappa'][j]) for side, j in ends.items()}
        implied = {side: reach[side] / xi[side] if reach[side] is not None and side in xi else None for side in reach}
        out.append({'Bo': p['Bo'], 'theta': p['theta'], 'kappa': p['kappa'],
                    'surface_velocity': {'dem': nanmax(pr['v_dem']), 'predicted': nanmax(pr['v'])},
                    'flow_rate': {'dem': flux(pr['v_dem']), 'predicted': flux(pr['v'])},
                    'plug_thickness': {'dem': s.get('plug_thickness'), 'predicted': plug(pr['y'], pr['I'])},
                    'I_rel_rms': float(np.sqrt(np.mean(((pr['I'][ok] - pr['I_dem'][ok]) / pr['I_dem'][ok]) ** 2))) if ok.any() else None,
                    'boundary_reach_d': reach, 'nonlocal_xi_over_nu_d': xi, 'nonlocal_nu_implied': implied,
                    'profile': {k: [float(x) for x in pr[k]] for k in ('y', 'I', 'v', 'I_dem', 'v_dem', 'eta', 'kappa')}})
    return out


def load_runs(incline_dir, protocol):
    runs = []
    for f in sorted(Path(incline_dir).rglob('summary.json')):
        s = json.loads(f.read_text())
        if s['params']['protocol'] != protocol:
            continue
        path = series_file(f.parent, 'profiles.csv')
        runs.append((s, read_csv(path) if path.exists() else None))
    return runs


def figure(rows, out_dir):
    from analysis.plotting import save
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, len(rows), figsize=(3.2 * len(rows), 6), squeeze=False)
    for j, r in enumerate(sorted(rows, key=lambda r: r['Bo'])):
        q = r['profile']
        ax = axes[0][j]
        ax.plot(q['v_dem'], q['y'], 'o', ms=3, label='DEM')
        ax.plot(q['v'], q['y'], '-', label='law')
        ax.set_title(f"Bo_g = {r['Bo']:g}, θ = {r['theta']:g}°")
        ax.set_xlabel('v / √(g d)')
        ax = axes[1][j]
        ax.plot(q['I_dem'], q['y'], 'o', ms=3, label='DEM')
        ax.plot(q['I'], q['y'], '-', label='law')
        ax.set_xlabel('I')
        if j == 0:
            axes[0][0].set_ylabel('y / d')
            axes[1][0].set_ylabel('y / d')
            axes[0][0].legend(fontsize=8)
    return save(fig, out_dir, 'incline_predicted')


def fmt(x, digits=2):
    """x to `digits` decimals, or '–' where there is none (None, NaN: a layer with no flowing bulk, a run with no fit)."""
    return '–' if x is None or (isinstance(x, float) and not math.isfinite(x)) else f'{x:.{digits}f}'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--law', required=True)
    ap.add_argument('--incline', required=True)
    ap.add_argument('--out')
    ap.add_argument('--figure')
    args = ap.parse_args(argv)
    law = read_closed_form(args.law)
    if 'mu' not in law:
        print(f"no closed form in {args.law} ({law.get('error', 'made before it')}): no incline prediction")
        if args.out:
            atomic_write_text(args.out, json.dumps({'law': args.law, 'error': law.get('error', 'no closed form')}) + '\n')
        return
    steady = [(s, prof) for s, prof in load_runs(args.incline, 'steady') if prof is not None and s.get('regime') == 'steady']
    rows = compare(law, steady)
    ramps = load_runs(args.incline, 'ramp')
    stops = []
    for s, _ in ramps:
        p = s['params']
        stops.append({'Bo': p['Bo'], 'ramp_rate': p['ramp_rate'], 'dem': s.get('stopping_angle'),
                      'predicted': stopping_angle(law, p['Bo'], s['kn'], p['H'])})
    doc = {'law': args.law, 'steady': rows, 'stopping_angles': stops,
           'method': __doc__.split('\n\n')[0].replace('\n', ' ')}
    for r in rows:
        print(f"Bo_g = {r['Bo']:g}, theta = {r['theta']:g}: surface velocity DEM {fmt(r['surface_velocity']['dem'])}, law "
              f"{fmt(r['surface_velocity']['predicted'])}; flow rate {fmt(r['flow_rate']['dem'], 1)} / "
              f"{fmt(r['flow_rate']['predicted'], 1)}; plug {fmt(r['plug_thickness']['dem'], 1)} / "
              f"{fmt(r['plug_thickness']['predicted'], 1)} d; I rel. rms {fmt(r['I_rel_rms'], 3)}; the DEM leaves the local "
              f"law within {fmt(r['boundary_reach_d']['base'], 1)} d of the base, {fmt(r['boundary_reach_d']['top'], 1)} d "
              "of the top of the flow")
    for q in stops:
        print(f"Bo_g = {q['Bo']:g}, ramp {q['ramp_rate']:g} deg/t: theta_stop DEM {fmt(q['dem'])}, law {fmt(q['predicted'])}")
    if args.out:
        atomic_write_text(args.out, json.dumps(doc, indent=1) + '\n')
    if args.figure and rows:
        print(figure(rows, args.figure))


if __name__ == '__main__':
    main()
