# Plane shear of cohesive disks without gravity at imposed shear rate and pressure (Rognon et al.,
# CFM 2007, section 2 and Fig. 1a). Units: d = 1, m = 1 (disk of diameter d), P = 1, so gamma_dot = I.
#
#   bin/yade -n -x yade_scripts/plane_shear.py I=0.1 eta=50 n=1000
#   bin/yade-batch shear.table yade_scripts/plane_shear.py        (columns named as the parameters)
#
# Outputs in runs/shear/<name>/ (or out=...): params.json, timeseries.csv, state.yade.gz, summary.json
# (written last: a run without it is unfinished). Rerunning the same command continues an unfinished run
# from its last checkpoint and leaves a finished one alone.
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController, PyRunner

from analysis.steady import friction_from_stress, steady_window, summarize, target_reached
from contact_engines import cohesive_engines, collision_time, lean_engines
from disks import disk
from packing import polydisperse_radii, random_loose_packing
from scene_params import read_params
from run_io import REPO, atomic_save_state, atomic_write_csv, atomic_write_json, provenance, read_csv
from shear_params import PARAMETERS, check, run_name
from shear_recorder import COLUMNS, ShearRecorder

# --- parameters: command line key=value, or a yade-batch table line --------------------------------
p = read_params(PARAMETERS, check)
out = Path(p['out']) if p['out'] else REPO / 'runs' / 'shear' / run_name(p)
out.mkdir(parents=True, exist_ok=True)
state_file, series_file, summary_file = out / 'state.yade.gz', out / 'timeseries.csv', out / 'summary.json'
profile_file = out / 'velocity_profiles.csv'  # v_x/(gamma_dot H) in layers of y/H, per record in the steady window
LAYERS = 8
if summary_file.exists():
    print(f'{out}: finished already ({summary_file.name} exists)')
    sys.exit(0)

P, m, d = 1.0, 1.0, 1.0
kn = p['kappa'] * P
gp = p['gp'] * math.sqrt(m * kn)
wall_start = time.time()


def controller():
    return next(e for e in O.engines if isinstance(e, PlaneShearController))


def checkpoint(recorder):
    """Time series and state together, each atomically: a resumed run restarts from here."""
    atomic_write_csv(series_file, COLUMNS, recorder.rows)
    atomic_write_csv(profile_file, ['strain'] + [f'layer{j}' for j in range(LAYERS)],
                     [[strain] + v for strain, (_, v) in recorder.profiles])
    atomic_save_state(state_file)


def load_state(path):
    """A saved scene, on the engines asked for (a state saved before the lean path has YADE's)."""
    O.load(str(path))
    if p['engines'] == 'lean':
        O.engines = lean_engines(O.engines)


def set_cohesion(pull_off):
    """Nc in the material and in every existing contact."""
    for mat in O.materials:
        mat.pullOff = pull_off
    for i in O.interactions:
        if i.isReal:
            i.phys.pullOff = pull_off


def start_shear(ctrl, rate, added_rate):
    """Switch the imposed shear rate to `rate`, giving the grains `added_rate` y more mean flow.
    Convention (homoDeform=1): velocities are total velocities, Newton adds dVelGrad.x when the velocity
    gradient changes. A new Cell.velGrad takes effect in Newton, after this step's contacts, so: one step
    that switches the gradient on without kicking the grains (prevVelGrad = the new gradient), then the
    grains get the added mean flow themselves, once."""
    O.engines = [e for e in O.engines if e.label != 'recording']  # a loaded state's recorder is replaced
    shear = Matrix3(0, rate, 0, 0, 0, 0, 0, 0, 0)
    ctrl.isotropic, ctrl.shearRate = False, rate
    O.cell.velGrad = shear
    O.engines[-1].prevVelGrad = shear
    O.step()
    for b in O.bodies:
        b.state.vel = b.state.vel + Vector3(added_rate * b.state.pos[1], 0, 0)
    ctrl.strain = 0.0
    O.tags['phase'] = 'shear'
    record_steps = max(1, int(round(p['record_strain'] / (rate * O.dt))))
    O.engines = O.engines[:-1] + [PyRunner(iterPeriod=record_steps, command='recorder.record()', label='recording'),
                                  O.engines[-1]]


if state_file.exists():  # --- continue an unfinished run ------------------------------------------
    load_state(state_file)
    rows = []
    if series_file.exists():
        data = read_csv(series_file)
        rows = [list(r) for r in zip(*(data[c] for c in COLUMNS)) if r[COLUMNS.index('iter')] <= O.iter]
    disk_area = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)
    recorder = ShearRecorder(controller(), disk_area, rows=rows, profile_from_strain=p['transient_strain'], layers=LAYERS)
    if profile_file.exists():
        prof = read_csv(profile_file)
        heights = [(j + 0.5) / LAYERS for j in range(LAYERS)]
        recorder.profiles = [(s, (heights, list(v))) for s, *v in zip(prof['strain'], *(prof[f'layer{j}'] for j in range(LAYERS)))
                             if s <= controller().strain]
    print(f'{out}: continuing from strain {controller().strain:.3f}')
elif p['start_from']:  # --- a warm start from another run's state: new eta and shear rate, then on ---
    source = json.loads((Path(p['start_from']) / 'params.json').read_text())  # checked by shear_params.check
    atomic_write_json(out / 'params.json', {**p, 'out': str(out), **provenance()})
    load_state(Path(p['start_from']) / 'state.yade.gz')
    ctrl = controller()
    set_cohesion(p['eta'] * P * d)
    rate = p['I'] * math.sqrt(P / m)
    start_shear(ctrl, rate, added_rate=rate - ctrl.shearRate)
    disk_area = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)
    recorder = ShearRecorder(ctrl, disk_area, profile_from_strain=p['transient_strain'], layers=LAYERS)
    checkpoint(recorder)
    print(f"{out}: warm start from {p['start_from']} (I = {source['I']:g}, eta = {source['eta']:g})")
else:  # --- a new run: disks, isotropic compression without cohesion, cohesion on, shear -------------
    atomic_write_json(out / 'params.json', {**p, 'out': str(out), **provenance()})
    rng = np.random.default_rng(p['seed'])
    radii = polydisperse_radii(p['n'], rng)
    centres, L, H = random_loose_packing(radii, 0.45, rng, aspect=p['aspect'])
    O.periodic = True
    O.cell.hSize = Matrix3(L, 0, 0, 0, H, 0, 0, 0, 3 * float(radii.max()) * 2)  # z: over twice a disk
    O.cell.homoDeform = 1  # Newton for total velocities; no convective term (see README)
    O.cell.flipFlippable = True  # re-tilt the Lees-Edwards cell as the strain grows
    mat = O.materials.append(CohesiveTensileMat(kn=kn, ktOverKn=p['kt_over_kn'], frictionCoeff=p['mu'],
                                                restitution=p['e'], pullOff=0))
    O.bodies.append([disk(c, r, mat) for c, r in zip(centres, radii)])
    disk_area = float(np.sum(np.pi * radii ** 2))
    smallest = min(b.state.mass for b in O.bodies)
    O.dt = p['dt_fraction'] * collision_time(kn, p['e'], smallest / 2)
    ctrl = PlaneShearController(pressure=P, gp=gp, isotropic=True, shearRate=0, label='shearCell')
    O.engines = cohesive_engines(verlet_distance=-p['verlet'], extra=[ctrl], lean=p['engines'] == 'lean')

    # compress to P: until both stresses stay within 1 % of P over two checks, kinetic stress < 1 % of P
    t_unit = math.sqrt(m / P)
    settled = 0
    for _ in range(2000):
        O.run(max(1, int(0.5 * t_unit / O.dt)), True)
        s = ctrl.stress
        ok = abs(s[0, 0] / P - 1) < 0.01 and abs(s[1, 1] / P - 1) < 0.01 and ctrl.kineticStress.trace() < 1e-2 * P
        settled = settled + 1 if ok else 0
        if settled == 2:
            break
    else:
        raise RuntimeError(f'isotropic compression did not reach P in t = {O.time:.0f}: stress {s[0, 0]:.3f}, {s[1, 1]:.3f}')
    print(f'compressed: nu = {disk_area / (O.cell.hSize[0, 0] * O.cell.hSize[1, 1]):.4f} at t = {O.time:.1f}')

    set_cohesion(p['eta'] * P * d)
    start_shear(ctrl, p['I'] * math.sqrt(P / m), added_rate=p['I'] * math.sqrt(P / m))
    recorder = ShearRecorder(ctrl, disk_area, profile_from_strain=p['transient_strain'], layers=LAYERS)
    checkpoint(recorder)

# --- run to the target strain, checkpointing ------------------------------------------------------------
ctrl = controller()
rate = ctrl.shearRate
steps_start, wall_shear, cpu_shear = O.iter, time.time(), time.process_time()
while ctrl.strain < p['strain'] - 1e-12:
    chunk = min(p['checkpoint_strain'], p['strain'] - ctrl.strain)
    O.run(max(1, int(math.ceil(chunk / (rate * O.dt)))), True)
    checkpoint(recorder)
    print(f'strain {ctrl.strain:.2f} / {p["strain"]:g}  ({time.time() - wall_start:.0f} s)', flush=True)
    if p['target_error'] > 0:  # adaptive run length: stop once mu* is known well enough (rule: analysis.steady)
        cols = {c: np.array([r[COLUMNS.index(c)] for r in recorder.rows]) for c in ('strain', 'time', 'int_sxy', 'int_syy')}
        reached, f = target_reached(cols['time'], cols['int_sxy'], cols['int_syy'],
                                    steady_window(cols['strain'], p['transient_strain']), p['target_error'])
        if reached:
            print(f"target reached at strain {ctrl.strain:.2f}: mu* = {f['mean']:.4f} +- {f['err']:.4f}", flush=True)
            break

def profile_summary(profiles):
    """Mean normalised profile v_x/(gamma_dot H) against y/H and its fitted slope (1 = the imposed rate)."""
    if not profiles:
        return None
    y = np.array(profiles[0][1][0])
    v = np.nanmean(np.array([pv for _, (_, pv) in profiles]), axis=0)
    slope, intercept = np.polyfit(y, v, 1)
    return {'y_over_H': y.tolist(), 'vx_over_rate_H': v.tolist(), 'slope': float(slope),
            'max_residual': float(np.max(np.abs(v - (slope * y + intercept))))}


def time_mean_stress(series, window):
    """Exact time averages over the steady window from the stress integrated at every step."""
    if len(window) < 2:
        return None
    i, j = window[0], window[-1]
    dt = series['time'][j] - series['time'][i]
    return {k: float((series['int_' + k][j] - series['int_' + k][i]) / dt) for k in ('sxx', 'syy', 'sxy', 'syx')}


# --- steady-state summary, written last -------------------------------------------------------------
series = {c: np.array([r[k] for r in recorder.rows]) for k, c in enumerate(COLUMNS)}
window = steady_window(series['strain'], p['transient_strain'])
steps_shear = O.iter - steps_start
wall = time.time() - wall_shear
summary = {
    'params': p,
    'steady': summarize(series, window, ['mu_star', 'nu', 'sxx', 'syy', 'sxy', 'syx', 'I_measured', 'z',
                                         'z_no_rattlers', 'rattler_fraction', 'attractive_fraction', 'H',
                                         'kinetic_energy', 'mean_overlap', 'max_overlap']),
    'steady_window': {'from_strain': p['transient_strain'], 'records': int(len(window)),
                      'error': 'block averaging (Flyvbjerg-Petersen), largest level with >= 16 blocks'},
    'strain_reached': ctrl.strain, 'stopped_at_target': bool(p['target_error'] > 0 and ctrl.strain < p['strain'] - 1e-9),
    'n': len(O.bodies), 'dt': O.dt, 'steps': O.iter, 'wall_time_s': time.time() - wall_start,
    # CPU time of this process, all threads (a resumed run counts its last session only); of which shearing:
    'cpu_time_s': time.process_time(), 'cpu_time_shear_s': time.process_time() - cpu_shear,
    'shear_steps_this_session': steps_shear,
    'steps_per_s': steps_shear / wall if wall > 0 else float('nan'),
    'disk_steps_per_s': len(O.bodies) * steps_shear / wall if wall > 0 else float('nan'),
    'threads': O.numThreads,
    'velocity_profile': profile_summary(recorder.profiles),
    'stress_time_mean': time_mean_stress(series, window),
    # the law's mu*: ratio of the time-averaged stresses (the mean of the instantaneous ratio is biased,
    # and blows up with cohesion, where sigma_yy can come close to zero)
    'mu_star': friction_from_stress(series['time'], series['int_sxy'], series['int_syy'], window),
}
# I from the mean pressure (the instantaneous sigma_yy of a cohesive sample can reach zero)
if summary['stress_time_mean']:
    summary['I_from_mean_stress'] = rate * math.sqrt(m / summary['stress_time_mean']['syy'])
atomic_write_json(summary_file, summary)
mu = summary['mu_star']
print(f"{out.name}: mu* = {mu['mean']:.4f} +- {mu['err']:.4f}, nu = {summary['steady']['nu']['mean']:.4f}")
