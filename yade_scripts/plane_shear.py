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

from common.homogeneity import homogeneity
from common.steady import friction_from_stress, shear_steady_window, shear_target_reached, summarize, window_drift
from contact_engines import cohesive_engines, collision_time, lean_engines, scene_engines, set_engines
from disks import disk
from packing import polydisperse_radii, random_loose_packing
from run_lifecycle import RunDir
from scene_params import read_params
from common.run_io import REPO, read_csv
from shear_params import PARAMETERS, RESUME_MAY_DIFFER, check, run_name, softness_warning
from run_failure import UnstableRun, failed
from shear_recorder import COLUMNS, ShearRecorder

# --- parameters: command line key=value, or a yade-batch table line --------------------------------
p = read_params(PARAMETERS, check, 'plane shear')
warning = softness_warning(p)
if warning:
    print(warning, flush=True)
out = Path(p['out']) if p['out'] else REPO / 'runs' / 'shear' / run_name(p)
run = RunDir(out, p, 'plane shear', kind_key='I', may_differ=RESUME_MAY_DIFFER, state_every=p['state_every'])
series_file = out / 'timeseries.csv'
profile_file = out / 'velocity_profiles.csv'  # v_x/(gamma_dot H) in layers of y/H, per record of the shear
LAYERS = 8
PROFILE_COLUMNS = ['strain'] + [f'layer{j}' for j in range(LAYERS)]
if run.finished:
    print(f'{out}: finished already (summary.json exists)')
    sys.exit(0)

P, m, d = 1.0, 1.0, 1.0
kn = p['kappa'] * P
gp = p['gp'] * math.sqrt(m * kn)
wall_start = time.time()


def controller():
    return next(e for e in scene_engines() if isinstance(e, PlaneShearController))


def checkpoint(recorder, force_state=False):
    """The new records appended to the series, and every state_every seconds the state (run_lifecycle)."""
    run.checkpoint({series_file.name: (COLUMNS, recorder.rows),
                    profile_file.name: (PROFILE_COLUMNS, [[strain] + v for strain, (_, v) in recorder.profiles])},
                   force_state=force_state)


def load_state(path):
    """A saved scene, on the engines asked for (a state saved before the lean path has YADE's)."""
    O.load(str(path))
    if p['engines'] == 'lean':
        set_engines(lean_engines(scene_engines()))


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
    engines = [e for e in scene_engines() if e.label != 'recording']  # a loaded state's recorder is replaced
    shear = Matrix3(0, rate, 0, 0, 0, 0, 0, 0, 0)
    ctrl.isotropic, ctrl.shearRate = False, rate
    O.cell.velGrad = shear
    engines[-1].prevVelGrad = shear
    set_engines(engines)
    O.step()
    for b in O.bodies:
        b.state.vel = b.state.vel + Vector3(added_rate * b.state.pos[1], 0, 0)
    ctrl.strain = 0.0
    O.tags['phase'] = 'shear'
    O.tags['shear_start_iter'] = str(O.iter)
    record_steps = max(1, int(round(p['record_strain'] / (rate * O.dt))))
    set_engines(engines[:-1] + [PyRunner(iterPeriod=record_steps, command='recorder.record()', label='recording'),
                                engines[-1]])


def series_reaches_state():
    """True when the saved series and profiles run up to the loaded state (within a record), else why not."""
    period = next((e.iterPeriod for e in scene_engines() if e.label == 'recording'), None)
    start = int(O.tags['shear_start_iter']) if 'shear_start_iter' in O.tags.keys() else 0
    if period is None or O.iter - start < period:
        return True  # saved before the first record
    last = max((r[COLUMNS.index('iter')] for r in kept_rows() if r[COLUMNS.index('iter')] <= O.iter), default=None)
    if last is None or last < O.iter - period:
        return (f"{series_file.name} ends at step {last if last is not None else 'none'}, the state is at step {O.iter}: "
                'records are missing')
    strain_step = p['record_strain'] * 1.5
    profiles = [s for s in read_or_empty(profile_file).get('strain', []) if s <= controller().strain]
    if not profiles or profiles[-1] < controller().strain - strain_step:
        return (f"{profile_file.name} ends at strain {profiles[-1] if profiles else 'none'}, the state is at strain "
                f'{controller().strain:.3f}: records are missing')
    return True


def read_or_empty(path):
    try:
        return read_csv(path)
    except (OSError, ValueError, StopIteration):  # missing, unreadable, or without its header
        return {}


def kept_rows():
    data = read_or_empty(series_file)
    if list(data) != COLUMNS:
        return []
    i = COLUMNS.index('iter')
    return [[*r[:i], int(r[i]), *r[i + 1:]] for r in zip(*(data[c] for c in COLUMNS))]  # the step, as written


if run.has_checkpoint():  # --- continue an unfinished run ------------------------------------------------
    run.resume(load_state, series_reaches_state)
    rows = [r for r in kept_rows() if r[COLUMNS.index('iter')] <= O.iter]
    disk_area = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)
    recorder = ShearRecorder(controller(), disk_area, rows=rows, profile_from_strain=0, layers=LAYERS)
    prof = read_or_empty(profile_file) or {'strain': []}
    heights = [(j + 0.5) / LAYERS for j in range(LAYERS)]
    recorder.profiles = [(s, (heights, list(v))) for s, *v in zip(prof['strain'], *(prof.get(f'layer{j}', []) for j in range(LAYERS)))
                         if s <= controller().strain]
    print(f'{out}: continuing from strain {controller().strain:.3f}')
elif p['start_from']:  # --- a warm start from another run's state: new eta and shear rate, then on ---
    source = json.loads((Path(p['start_from']) / 'params.json').read_text())  # checked by shear_params.check
    run.started()
    load_state(Path(p['start_from']) / 'state.yade.gz')
    ctrl = controller()
    set_cohesion(p['eta'] * P * d)
    rate = p['I'] * math.sqrt(P / m)
    start_shear(ctrl, rate, added_rate=rate - ctrl.shearRate)
    disk_area = sum(math.pi * b.shape.radius ** 2 for b in O.bodies)
    recorder = ShearRecorder(ctrl, disk_area, profile_from_strain=0, layers=LAYERS)
    checkpoint(recorder, force_state=True)
    print(f"{out}: warm start from {p['start_from']} (I = {source['I']:g}, eta = {source['eta']:g})")
else:  # --- a new run: disks, isotropic compression without cohesion, cohesion on, shear -------------
    run.started()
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
    set_engines(cohesive_engines(verlet_distance=-p['verlet'], extra=[ctrl], lean=p['engines'] == 'lean'))

    # compress to P: until both stresses stay within 1 % of P over two checks, kinetic stress < 1 % of P
    t_unit = math.sqrt(m / P)
    settled = 0
    for _ in range(2000):
        run.run(max(1, int(0.5 * t_unit / O.dt)))
        s = ctrl.stress
        if not all(math.isfinite(s[k, k]) for k in (0, 1)):
            failed(out, UnstableRun(f't = {O.time:.1f} of the compression', 'stress is not finite', 'lower dt_fraction'))
        ok = abs(s[0, 0] / P - 1) < 0.01 and abs(s[1, 1] / P - 1) < 0.01 and ctrl.kineticStress.trace() < 1e-2 * P
        settled = settled + 1 if ok else 0
        if settled == 2:
            break
    else:
        failed(out, UnstableRun(f't = {O.time:.0f} of the compression', f'the stress did not settle at P '
                                f'({s[0, 0]:.3f}, {s[1, 1]:.3f} P)', 'lower dt_fraction or raise kappa'))
    print(f'compressed: nu = {disk_area / (O.cell.hSize[0, 0] * O.cell.hSize[1, 1]):.4f} at t = {O.time:.1f}')

    set_cohesion(p['eta'] * P * d)
    start_shear(ctrl, p['I'] * math.sqrt(P / m), added_rate=p['I'] * math.sqrt(P / m))
    recorder = ShearRecorder(ctrl, disk_area, profile_from_strain=0, layers=LAYERS)
    checkpoint(recorder, force_state=True)

# --- run to the target strain (or the target error, or the step cap), checkpointing -----------------------
ctrl = controller()
rate = ctrl.shearRate
shear_start = int(O.tags['shear_start_iter']) if 'shear_start_iter' in O.tags.keys() else 0  # older states: 0
steps_start, wall_shear, cpu_shear = O.iter, time.time(), time.process_time()
stop_reason = 'strain'
while ctrl.strain < p['strain'] - 1e-12:
    if p['max_steps'] and O.iter - shear_start >= p['max_steps']:
        stop_reason = 'max_steps'
        break
    chunk = min(p['checkpoint_strain'], p['strain'] - ctrl.strain)
    steps = max(1, int(math.ceil(chunk / (rate * O.dt))))
    if p['max_steps']:
        steps = min(steps, shear_start + p['max_steps'] - O.iter)
    run.run(steps)
    if recorder.failure:
        failed(out, recorder.failure)
    checkpoint(recorder)
    print(f'strain {ctrl.strain:.2f} / {p["strain"]:g}  ({time.time() - wall_start:.0f} s)', flush=True)
    if p['target_error'] > 0 or p['target_rel_error'] > 0:  # adaptive run length (rule: common.steady)
        cols = {c: np.array([r[COLUMNS.index(c)] for r in recorder.rows]) for c in ('strain', 'time', 'int_sxy', 'int_syy', 'nu')}
        reached, f, start = shear_target_reached(cols, p['transient_strain'], p['target_error'], p['target_rel_error'],
                                                   min_window=p['min_window_strain'])
        if reached:
            print(f"target reached at strain {ctrl.strain:.2f} (averaged from {start:.2f}): "
                  f"mu* = {f['mean']:.4f} +- {f['err']:.4f}", flush=True)
            stop_reason = 'target'
            break
checkpoint(recorder, force_state=True)  # the end state: to inspect, or to warm-start another run from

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
window, transient, transients = shear_steady_window(series, p['transient_strain'])
steps_shear = O.iter - steps_start
wall = time.time() - wall_shear
mu_star = friction_from_stress(series['time'], series['int_sxy'], series['int_syy'], window)
profile_strain = np.array([s for s, _ in recorder.profiles])
profile_values = np.array([v for _, (_, v) in recorder.profiles])
heights = [(j + 0.5) / LAYERS for j in range(LAYERS)]
cpu_total = run.cpu_total()
summary = {
    'params': p,
    'steady': summarize(series, window, ['mu_star', 'nu', 'sxx', 'syy', 'sxy', 'syx', 'I_measured', 'z',
                                         'z_no_rattlers', 'rattler_fraction', 'attractive_fraction', 'H',
                                         'kinetic_energy', 'mean_overlap', 'max_overlap']),
    'steady_window': {'from_strain': transient, 'records': int(len(window)),
                      'transient': {'rule': 'MSER on 10-record means of sigma_xy, sigma_yy (interval means) and nu, '
                                            'the latest of the three, at least transient_strain',
                                    'min_strain': p['transient_strain'], 'per_signal': transients},
                      # second half against first half of the window, in combined block errors (|z| > 3: a drift)
                      'drift_z': window_drift(series, window, mu_star['mean']),
                      'error': 'block averaging (Flyvbjerg-Petersen), largest level with >= 16 blocks'},
    'strain_reached': ctrl.strain, 'stop_reason': stop_reason, 'stopped_at_target': stop_reason == 'target',
    'n': len(O.bodies), 'dt': O.dt, 'steps': O.iter, 'shear_steps': O.iter - shear_start, 'wall_time_s': time.time() - wall_start,
    # CPU time of this process, all threads (a resumed run counts its last session only); of which shearing:
    'cpu_time_s': time.process_time(), 'cpu_time_shear_s': time.process_time() - cpu_shear,
    # every session's CPU time up to its last checkpoint, and this one's to the end: the run's cost
    'cpu_time_total_s': cpu_total,
    'shear_steps_this_session': steps_shear,
    'steps_per_s': steps_shear / wall if wall > 0 else float('nan'),
    'disk_steps_per_s': len(O.bodies) * steps_shear / wall if wall > 0 else float('nan'),
    'threads': O.numThreads,
    'velocity_profile': profile_summary(recorder.profiles[np.searchsorted(profile_strain, transient):]),
    'homogeneity': homogeneity(profile_strain, profile_values, heights, transient) if len(profile_strain) else None,
    'stress_time_mean': time_mean_stress(series, window),
    # the law's mu*: ratio of the time-averaged stresses (the mean of the instantaneous ratio is biased,
    # and blows up with cohesion, where sigma_yy can come close to zero)
    'mu_star': mu_star,
}
# I from the mean pressure (the instantaneous sigma_yy of a cohesive sample can reach zero)
if summary['stress_time_mean']:
    summary['I_from_mean_stress'] = rate * math.sqrt(m / summary['stress_time_mean']['syy'])
run.finish(summary)
mu = summary['mu_star']
print(f"{out.name}: mu* = {mu['mean']:.4f} +- {mu['err']:.4f}, nu = {summary['steady']['nu']['mean']:.4f}, "
      f"averaged from strain {transient:.2f} to {ctrl.strain:.2f} ({stop_reason})")
