# Plane shear of cohesive disks without gravity at imposed shear rate and pressure (Rognon et al.,
# CFM 2007, section 2 and Fig. 1a). Units: d = 1, m = 1 (disk of diameter d), P = 1, so gamma_dot = I.
#
#   bin/yade -n -x yade_scripts/plane_shear.py I=0.1 eta=50 n=1000
#   bin/yade-batch shear.table yade_scripts/plane_shear.py        (columns named as the parameters)
#
# Outputs in runs/shear/<name>/ (or out=...): params.json, timeseries.csv, velocity_profiles.csv, state.yade.gz,
# summary.json (written last: a run without it is unfinished). The lifecycle (continue, warm start, checkpoints,
# signals) is scene_run.SceneRun's.
import json
import math
import time
from pathlib import Path

import numpy as np
from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController, PyRunner

from common.steady import shear_target_reached
from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import disk
from packing import polydisperse_radii, random_loose_packing
from run_failure import UnstableRun, failed
from scene_run import SceneRun, expose
from shear_params import PARAMETERS, RESUME_MAY_DIFFER, check, run_name, softness_warning
from shear_recorder import COLUMNS, MAX_KINETIC_PER_GRAIN, ShearRecorder, kept_rows, profiles_until, read_or_empty
from shear_summary import steady_summary

P, m, d = 1.0, 1.0, 1.0
LAYERS = 8  # the velocity profile: v_x/(gamma_dot H) in layers of y/H, per record of the shear
PROFILE_COLUMNS = ['strain'] + [f'layer{j}' for j in range(LAYERS)]


def time_left(history, settled_at=0.01):
    """', ~N s left' from how fast the stress's relative distance from P fell over the last 20 checks (its log
    against wall time, a straight line where the relaxation is exponential), or '' while it does not fall."""
    if len(history) < 20:
        return ''
    t, log_off = np.array(history[-20:]).T
    rate = np.polyfit(t, log_off, 1)[0]
    if not rate < 0 or log_off[-1] <= math.log(settled_at) or log_off[-1] > math.log(0.5):  # not yet near P: unknown
        return ''
    return f', ~{(math.log(settled_at) - log_off[-1]) / rate:.0f} s left at this rate'


class PlaneShear(SceneRun):
    scene, kind_key, runs_dir = 'plane shear', 'I', 'shear'
    parameters, check, may_differ, run_name = PARAMETERS, staticmethod(check), RESUME_MAY_DIFFER, staticmethod(run_name)

    longer = {'strain': +1, 'target_error': -1, 'target_rel_error': -1, 'max_steps': +1, 'min_window_strain': +1}
    unbounded_at_zero = ('max_steps',)  # (a target of 0 is none: the run goes to its strain, the longest)

    def warning(self):
        return softness_warning(self.p)

    def build(self):
        """n disks (d +- 20 %) in a loose random packing in a periodic cell, compressed isotropically to P without
        cohesion until both stresses stay within 1 % of P (kinetic stress < 1 %), then cohesion on and the shear."""
        p = self.p
        rng = np.random.default_rng(p['seed'])
        radii = polydisperse_radii(p['n'], rng)
        centres, L, H = random_loose_packing(radii, 0.45, rng, aspect=p['aspect'])
        O.periodic = True
        O.cell.hSize = Matrix3(L, 0, 0, 0, H, 0, 0, 0, 3 * float(radii.max()) * 2)  # z: over twice a disk
        O.cell.homoDeform = 1  # Newton for total velocities; no convective term (docs/plane_shear.md)
        O.cell.flipFlippable = True  # re-tilt the Lees-Edwards cell as the strain grows
        kn = p['kappa'] * P
        # compress_kappa: the packing made with softer contacts (fewer, longer steps), then stiffened and settled again
        soft = min(p['compress_kappa'], p['kappa']) * P if p['compress_kappa'] > 0 else kn
        mat = O.materials.append(CohesiveTensileMat(kn=soft, ktOverKn=p['kt_over_kn'], frictionCoeff=p['mu'],
                                                    restitution=p['e'], pullOff=0))
        O.bodies.append([disk(c, r, mat) for c, r in zip(centres, radii)])
        self.area = float(np.sum(np.pi * radii ** 2))
        smallest = min(b.state.mass for b in O.bodies)
        O.dt = p['dt_fraction'] * collision_time(soft, p['e'], smallest / 2)
        ctrl = PlaneShearController(pressure=P, gp=p['gp'] * math.sqrt(m * soft), isotropic=True, shearRate=0,
                                    label='shearCell')
        set_engines(cohesive_engines(verlet_distance=-p['verlet'], extra=[ctrl], lean=p['engines'] == 'lean'))
        self.settle(ctrl)
        if soft != kn:
            steps = O.iter
            self.stiffen(kn, ctrl, smallest)
            self.settle(ctrl)
            print(f'compressed at kappa = {soft / P:g}, then stiffened to {kn / P:g}: {steps} + {O.iter - steps} steps',
                  flush=True)
        print(f'compressed: nu = {self.disk_area() / (O.cell.hSize[0, 0] * O.cell.hSize[1, 1]):.4f} at t = {O.time:.1f}')
        self.set_cohesion(p['eta'] * P * d)
        self.start_shear(self.controller(), p['I'] * math.sqrt(P / m), added_rate=p['I'] * math.sqrt(P / m))

    def settle(self, ctrl):
        """Isotropic compression to P until both stresses stay within 1 % of P over two checks and the kinetic stress
        is below 1 % of P; a blow-up, or a stress that never settles, stops the run (failed.json)."""
        settled, wall, history = 0, time.time(), []
        for k in range(2000):
            self.run_steps(max(1, int(0.5 * math.sqrt(m / P) / O.dt)))
            s, kinetic = ctrl.stress, ctrl.kineticStress.trace()
            where = f't = {O.time:.1f} of the compression'
            if not all(math.isfinite(s[k, k]) for k in (0, 1)):
                failed(self.out, UnstableRun(where, 'stress is not finite', 'lower dt_fraction'))
            # a time step too long for the contacts shows first in the grains' agitation, while the stress is still at P
            energy = 0.5 * kinetic * O.cell.hSize[0, 0] * O.cell.hSize[1, 1] / len(O.bodies)
            if not energy <= MAX_KINETIC_PER_GRAIN:
                failed(self.out, UnstableRun(where, f'kinetic energy per grain {energy:.3g} P d^2 exceeds '
                                             f'{MAX_KINETIC_PER_GRAIN:g}', 'lower dt_fraction'))
            ok = abs(s[0, 0] / P - 1) < 0.01 and abs(s[1, 1] / P - 1) < 0.01 and kinetic < 1e-2 * P
            settled = settled + 1 if ok else 0
            if settled == 2:
                break
            off = max(abs(s[0, 0] / P - 1), abs(s[1, 1] / P - 1), 1e-12)
            history.append((time.time(), math.log(off)))
            if k % 20 == 19:
                print(f'compressing: t = {O.time:.0f}, stress {s[0, 0]:.3f}, {s[1, 1]:.3f} P, kinetic {kinetic:.2g} P '
                      f'({time.time() - wall:.0f} s{time_left(history)})', flush=True)
        else:
            failed(self.out, UnstableRun(f't = {O.time:.0f} of the compression', f'the stress did not settle at P '
                                         f'({s[0, 0]:.3f}, {s[1, 1]:.3f} P, kinetic {kinetic:.2g} P: settled below 1e-2)',
                                         'lower dt_fraction, raise kappa or raise gp'))

    def stiffen(self, kn, ctrl, smallest):
        """The contacts made stiffer (kn, kt, and each pair's damping, which follows kn), the time step and the
        controller's gain with them: a packing prepared at a softer kappa, to be settled at the run's."""
        p = self.p
        l = math.log(p['e'])
        for mat in O.materials:
            mat.kn = kn
        for i in O.interactions:
            if i.isReal:
                m1, m2 = O.bodies[i.id1].state.mass, O.bodies[i.id2].state.mass
                mstar = m1 * m2 / (m1 + m2)
                i.phys.kn, i.phys.ks = kn, p['kt_over_kn'] * kn
                i.phys.zeta = 2 * math.sqrt(mstar * kn) * (-l) / math.sqrt(math.pi ** 2 + l ** 2)
        O.dt = p['dt_fraction'] * collision_time(kn, p['e'], smallest / 2)
        ctrl.gp = p['gp'] * math.sqrt(m * kn)

    def warm_start(self):
        """From another run's state: cohesion and shear rate set anew, the grains given the change of mean flow."""
        source = json.loads((Path(self.p['start_from']) / 'params.json').read_text())  # checked by shear_params.check
        self.load_state(Path(self.p['start_from']) / 'state.yade.gz')
        ctrl = self.controller()
        self.set_cohesion(self.p['eta'] * P * d)
        rate = self.p['I'] * math.sqrt(P / m)
        self.start_shear(ctrl, rate, added_rate=rate - ctrl.shearRate)
        print(f"{self.out}: warm start from {self.p['start_from']} (I = {source['I']:g}, eta = {source['eta']:g})")

    def resumed(self):
        rows = [r for r in kept_rows(self.out / 'timeseries.csv') if r[COLUMNS.index('iter')] <= O.iter]
        self.new_recorder(rows)
        self.recorder.profiles = profiles_until(self.out / 'velocity_profiles.csv', self.controller().strain, LAYERS)
        print(f'{self.out}: continuing from strain {self.controller().strain:.3f}')

    def reaches(self):
        """True when the saved series and profiles run up to the loaded state (within a record), else why not."""
        period = next((e.iterPeriod for e in scene_engines() if e.label == 'recording'), None)
        start = int(O.tags['shear_start_iter']) if 'shear_start_iter' in O.tags.keys() else 0
        if period is None or O.iter - start < period:
            return True  # saved before the first record
        last = max((r[COLUMNS.index('iter')] for r in kept_rows(self.out / 'timeseries.csv') if r[COLUMNS.index('iter')] <= O.iter),
                   default=None)
        if last is None or last < O.iter - period:
            return (f"timeseries.csv ends at step {last if last is not None else 'none'}, the state is at step {O.iter}: "
                    'records are missing')
        strain = self.controller().strain
        profiles = [s for s in read_or_empty(self.out / 'velocity_profiles.csv').get('strain', []) if s <= strain]
        if not profiles or profiles[-1] < strain - self.p['record_strain'] * 1.5:
            return (f"velocity_profiles.csv ends at strain {profiles[-1] if profiles else 'none'}, the state is at strain "
                    f'{strain:.3f}: records are missing')
        return True

    # --- the shear: to the target strain, the target error or the step cap ---------------------------------
    def advance(self):
        p, ctrl = self.p, self.controller()
        if not hasattr(self, 'shear_start'):  # this session's first stretch
            self.shear_start = int(O.tags['shear_start_iter']) if 'shear_start_iter' in O.tags.keys() else 0
            self.steps_start, self.wall_shear, self.cpu_shear = O.iter, time.time(), time.process_time()
        if ctrl.strain >= p['strain'] - 1e-12:
            return 'strain'
        if p['max_steps'] and O.iter - self.shear_start >= p['max_steps']:
            return 'max_steps'
        steps = max(1, int(math.ceil(min(p['checkpoint_strain'], p['strain'] - ctrl.strain) / (ctrl.shearRate * O.dt))))
        if p['max_steps']:
            steps = min(steps, self.shear_start + p['max_steps'] - O.iter)
        self.run_steps(steps)
        if self.recorder.failure:
            failed(self.out, self.recorder.failure)
        self.checkpoint()
        print(f'strain {ctrl.strain:.2f} / {p["strain"]:g}  ({time.time() - self.wall_start:.0f} s)', flush=True)
        if p['target_error'] > 0 or p['target_rel_error'] > 0:  # adaptive run length (rule: common.steady)
            cols = {c: np.array([r[COLUMNS.index(c)] for r in self.recorder.rows]) for c in ('strain', 'time', 'int_sxy', 'int_syy', 'nu')}
            reached, f, start = shear_target_reached(cols, p['transient_strain'], p['target_error'], p['target_rel_error'],
                                                     min_window=p['min_window_strain'])
            if reached:
                print(f"target reached at strain {ctrl.strain:.2f} (averaged from {start:.2f}): "
                      f"mu* = {f['mean']:.4f} +- {f['err']:.4f}", flush=True)
                return 'target'
        return None

    def series(self):
        return {'timeseries.csv': (COLUMNS, self.recorder.rows),
                'velocity_profiles.csv': (PROFILE_COLUMNS, [[s] + v for s, (_, v) in self.recorder.profiles])}

    def summary(self, reason):
        ctrl, steps, wall = self.controller(), O.iter - self.steps_start, time.time() - self.wall_shear
        physics, self.transient = steady_summary(self.recorder.rows, self.recorder.profiles, LAYERS,
                                                 self.p['transient_strain'], ctrl.shearRate, m)
        return {**physics, 'params': self.p, 'strain_reached': ctrl.strain, 'stopped_at_target': reason == 'target',
                'n': len(O.bodies), 'dt': O.dt, 'steps': O.iter, 'shear_steps': O.iter - self.shear_start,
                # CPU time of this process, all threads (a resumed run counts its last session only); of which shearing
                'cpu_time_s': time.process_time(), 'cpu_time_shear_s': time.process_time() - self.cpu_shear,
                'shear_steps_this_session': steps, 'steps_per_s': steps / wall if wall > 0 else float('nan'),
                'disk_steps_per_s': len(O.bodies) * steps / wall if wall > 0 else float('nan'), 'threads': O.numThreads}

    def final_line(self, s):
        return (f"{self.out.name}: mu* = {s['mu_star']['mean']:.4f} +- {s['mu_star']['err']:.4f}, "
                f"nu = {s['steady']['nu']['mean']:.4f}, averaged from strain {self.transient:.2f} to "
                f"{s['strain_reached']:.2f} ({s['stop_reason']})")

    # --- helpers ------------------------------------------------------------------------------------------
    @staticmethod
    def controller():
        return next(e for e in scene_engines() if isinstance(e, PlaneShearController))

    def disk_area(self):
        return getattr(self, 'area', None) or sum(math.pi * b.shape.radius ** 2 for b in O.bodies)

    def new_recorder(self, rows=None):
        self.recorder = ShearRecorder(self.controller(), self.disk_area(), rows=rows, profile_from_strain=0, layers=LAYERS)
        expose(recorder=self.recorder)  # the recording PyRunner's command

    @staticmethod
    def set_cohesion(pull_off):
        """Nc in the material and in every existing contact."""
        for mat in O.materials:
            mat.pullOff = pull_off
        for i in O.interactions:
            if i.isReal:
                i.phys.pullOff = pull_off

    def start_shear(self, ctrl, rate, added_rate):
        """Switch the imposed shear rate to `rate`, giving the grains `added_rate` y more mean flow, then record.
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
        record_steps = max(1, int(round(self.p['record_strain'] / (rate * O.dt))))
        set_engines(engines[:-1] + [PyRunner(iterPeriod=record_steps, command='recorder.record()', label='recording'),
                                    engines[-1]])
        self.new_recorder()
        self.checkpoint(force_state=True)


PlaneShear().main()
