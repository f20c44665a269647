# Gravity flow of cohesive disks down a rough incline (Rognon et al., CFM 2007, Fig. 1b, Fig. 3):
# a layer of thickness H on a row of fixed, contacting grains, periodic along the flow, free surface.
# Units: d = 1, m = 1 (disk of diameter d), g = 1, so time is in sqrt(d/g).
#
#   bin/yade -n -x yade_scripts/incline.py theta=22 Bo=50 H=30
#   bin/yade -n -x yade_scripts/incline.py protocol=ramp theta=30 Bo=100     (slope lowered until it stops)
#   bin/yade -n -x yade_scripts/incline.py protocol=ramp theta=21 ramp_rate=-0.02   (raised until it accelerates)
#
# Outputs in runs/incline/<name>/ (or out=...): params.json, timeseries.csv, profiles.csv (time-averaged
# over t >= transient; the ramp: profiles_ramp.csv, one block per window of slope), state.yade.gz,
# summary.json (written last). The lifecycle (continue, checkpoints, signals) is scene_run.SceneRun's.
import math

import numpy as np
from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat

from common.incline_profiles import FLOW_VELOCITY, StopRule, bagnold_exponent, bulk_friction, bulk_mask, plug_thickness, profiles, regime, surface_height
from common.run_io import atomic_write_csv
from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import disk
from incline_params import NU_GUESS, PARAMETERS, RESUME_MAY_DIFFER, base_pressure, check, run_name
from incline_recorder import COLUMNS, InclineRecorder, layer_stress_engine
from packing import polydisperse_radii, random_loose_packing
from run_failure import UnstableRun, failed
from scene_run import SceneRun

m, g, d = 1.0, 1.0, 1.0
CHECKPOINT_RECORDS = 20  # records between checkpoints (appends; a state every state_every seconds)
ACCELERATING = 0.05


def gravity(theta_deg):
    t = math.radians(theta_deg)
    return (g * math.sin(t), -g * math.cos(t), 0)


class Incline(SceneRun):
    scene, kind_key, runs_dir = 'incline', 'protocol', 'incline'
    parameters, check, may_differ, run_name = PARAMETERS, staticmethod(check), RESUME_MAY_DIFFER, staticmethod(run_name)
    longer = {'duration': +1}

    def build(self):
        """The rough base (a row of fixed, contacting grains of the same size distribution, closing the period), the
        grains dropped from a loose packing above it, the material (kn / P_base = kappa), the engines."""
        p = self.p
        rng = np.random.default_rng(p['seed'])
        base_d = []
        while sum(base_d) < p['L']:
            base_d.append(2 * float(polydisperse_radii(1, rng)[0]))
        base_d = np.array(base_d) * p['L'] / sum(base_d)
        L = p['L']
        # the flowing grains: as many as fill H at NU_GUESS, dropped from a loose random packing above the base
        mean_area = math.pi / 4 * (1 + 0.2 ** 2 / 3)  # <pi d^2 / 4> for d uniform in [0.8, 1.2]
        n = int(round(NU_GUESS * L * p['H'] / mean_area))
        radii = polydisperse_radii(n, rng)
        loose_height = float(np.sum(np.pi * radii ** 2)) / 0.45 / L
        centres, _, _ = random_loose_packing(radii, 0.45, rng, aspect=L / loose_height)
        base_top = float(base_d.max() / 2)
        cell_height = 3 * loose_height + 20  # far above the layer: nothing wraps around through the top
        O.periodic = True
        O.cell.hSize = Matrix3(L, 0, 0, 0, cell_height, 0, 0, 0, 3 * 1.2)
        kn = p['kappa'] * base_pressure(p, g)  # kn / P_base = kappa, P_base the weight per unit length
        mat = O.materials.append(CohesiveTensileMat(kn=kn, ktOverKn=p['kt_over_kn'], frictionCoeff=p['mu'], restitution=p['e'],
                                                    pullOff=p['Bo'] * m * g))
        x = 0.0
        for dk in base_d:
            O.bodies.append(disk((x + dk / 2, 0.0), dk / 2, mat, fixed=True))
            x += dk
        O.bodies.append([disk((c[0], base_top + 1.2 + c[1]), r, mat) for c, r in zip(centres, radii)])
        layers = int(math.ceil(1.5 * p['H'])) + 5
        set_engines(cohesive_engines(gravity=gravity(p['theta']), extra=[layer_stress_engine(base_top, layers, every=p['stress_every'])],
                                     lean=p['engines'] == 'lean'))
        O.dt = p["dt_fraction"] * collision_time(kn, p["e"], 2 * float(min(radii)) ** 2)  # two smallest disks: m* = m/2 = 2 r^2
        self.recorder = InclineRecorder(scene_engines()[-2], p['L'])
        # the ramp's windows and the stop rule: everything the loop carries from one record to the next
        self.loop = {'theta': p['theta'], 'averaging': False, 'window_from': p['theta'], 'ramp_windows': [], 'ramp_rows': [],
                     'ramp_columns': [], 'stop_rule': StopRule(p['transient'])}

    def reaches(self):
        return True if self.run.progress else 'no progress saved with it'

    def resumed(self):
        """The averaging from the progress saved with the state."""
        saved = self.run.progress
        self.recorder = InclineRecorder(scene_engines()[-2], self.p['L'])
        self.recorder.restore(saved['recorder'])
        self.loop = saved['loop']
        print(f"{self.out}: continuing from t = {O.time:.1f}", flush=True)

    def series(self):
        return {'timeseries.csv': (COLUMNS, self.recorder.rows)}

    def progress(self):
        return {'recorder': self.recorder.progress(), 'loop': self.loop}

    # --- the run: record every record_time; average profiles after the transient; the ramp lowers the slope and
    # averages the profiles over each span of ramp_window degrees (quasi-steady windows) -------------------------
    def advance(self):
        p, loop, recorder = self.p, self.loop, self.recorder
        if not hasattr(self, 'newton'):  # this session's first record
            self.newton = scene_engines()[-1]
            self.record_steps = max(1, int(round(p['record_time'] / O.dt)))
            self.stopping_angle = self.accelerating_angle = None
        if O.time >= p['duration']:
            return 'duration'
        self.run_steps(self.record_steps)
        if O.time >= p['transient']:
            if not loop['averaging']:  # the window starts here: stress integrals and momenta are taken from now
                recorder.reset_sums()
                loop['averaging'] = True
            if p['protocol'] == 'ramp':
                loop['theta'] = p['theta'] - p['ramp_rate'] * (O.time - p['transient'])
                self.newton.gravity = Vector3(*gravity(loop['theta']))
            recorder.accumulate()
            if p['protocol'] == 'ramp' and abs(loop['window_from'] - loop['theta']) >= p['ramp_window']:
                self.close_ramp_window(loop['theta'])
                # a rising slope ends when the flow accelerates: over each of the last two windows, more than
                # ACCELERATING of the driving weight went into accelerating the grains (0 in a steady flow; a
                # quasi-steady ramp at 0.01 deg/time on H = 10 lags by 0.00-0.04, measured)
                windows = loop['ramp_windows']
                if p['ramp_rate'] < 0 and len(windows) >= 2 and all(w['bulk_unsteadiness'] > ACCELERATING for w in windows[-2:]):
                    self.accelerating_angle = windows[-2]['theta_from']
                    return 'accelerating'
        theta = loop['theta']
        try:
            recorder.record(theta)
        except UnstableRun as err:
            failed(self.out, err)
        row = recorder.rows[-1]
        if loop['stop_rule'].update(row[0], row[3], row[4]) and O.time > 20.0:  # the rule: common.incline_profiles.StopRule
            self.stopping_angle = theta
            return 'stopped'
        if p['protocol'] == 'ramp' and not 0 < theta < 89:
            return 'slope'
        if len(recorder.rows) % CHECKPOINT_RECORDS == 0:
            self.checkpoint()
        if len(recorder.rows) % 200 == 0:
            print(f't = {O.time:.0f} / {p["duration"]:g}, theta = {theta:.2f}, U = {recorder.rows[-1][3]:.3f}', flush=True)
        return None

    def profile_summary(self, prof, theta_deg):
        """Bulk and surface figures of one set of time-averaged profiles."""
        h = surface_height(prof['y'], prof['nu'])
        mask = bulk_mask(prof['y'], h)
        tan = math.tan(math.radians(theta_deg))
        out = {'surface': h, 'tan_theta': tan,
               'bulk_mu_star': float(np.sum(prof['tau'][mask]) / np.sum(prof['P'][mask])),
               'bulk_pressure_over_hydrostatic': float(np.sum(prof['P'][mask]) / np.sum(prof['P_hydrostatic'][mask])),
               # the stresses against what the momentum balance of the grains above requires: 1 for an exact measure
               'bulk_momentum_balance': {'normal': float(np.sum(prof['P'][mask]) / np.sum(prof['P_balance'][mask])),
                                         'shear': float(np.sum(prof['tau'][mask]) / np.sum(prof['tau_balance'][mask]))},
               # share of the driving weight that went into accelerating the flow (> 0) over the window
               'bulk_unsteadiness': float(np.sum(prof['P_hydrostatic'][mask] * tan - prof['tau_balance'][mask])
                                          / np.sum(prof['P_hydrostatic'][mask] * tan)),
               'bulk_I_mean': float(np.mean(prof['I'][mask])), 'bulk_I_std': float(np.std(prof['I'][mask])),
               'plug_thickness': plug_thickness(prof['y'], prof['shear_rate'], prof['nu'], h),
               'surface_velocity': float(np.max(prof['v'][prof['y'] < h]))}
        intervals = self.recorder.interval_stress()
        if len(intervals) >= 16:
            _, out['bulk_mu_star_err'] = bulk_friction(intervals, mask)
        try:  # a layer too thin for the fit (H = 4, 5) has none: said as None, the run still finishes
            out['bagnold_exponent'] = bagnold_exponent(prof['y'], prof['v'], h, (prof['y'] > 3) & (prof['y'] < h))
        except (RuntimeError, ValueError, TypeError):
            out['bagnold_exponent'] = None
        return out

    def layer_profiles(self, theta):
        r = self.recorder
        return profiles(r.sums, r.snapshots, r.stress(), self.p['L'], r.layer, theta, self.p['Bo'], m, g, d,
                        r.momentum_rate_above())

    def close_ramp_window(self, theta_to):
        """Profiles averaged over the slopes window_from .. theta_to, appended to the ramp's outputs."""
        loop = self.loop
        if self.recorder.snapshots:
            mid = 0.5 * (loop['window_from'] + theta_to)
            prof = self.layer_profiles(mid)
            loop['ramp_rows'].extend([loop['window_from'], theta_to, *row] for row in zip(*prof.values()))
            loop['ramp_windows'].append({'theta_from': loop['window_from'], 'theta_to': theta_to,
                                         'snapshots': self.recorder.snapshots, **self.profile_summary(prof, mid)})
            loop['ramp_columns'] = ['theta_from', 'theta_to', *prof]
        self.recorder.reset_sums()
        loop['window_from'] = theta_to

    def summary(self, reason):
        p, theta, rule = self.p, self.loop['theta'], self.loop['stop_rule']
        series = np.array(self.recorder.rows)
        kn = O.materials[0].kn
        s = {'params': p, 'n': sum(1 for b in O.bodies if b.dynamic), 'kn': kn, 'dt': O.dt, 'steps': O.iter, 'time': O.time,
             'regime': ('stopped' if self.stopping_angle is not None else 'accelerating' if self.accelerating_angle is not None
                        else regime(series[:, 0], series[:, 3], series[:, 4], g * math.sin(math.radians(theta)))),
             'stopping_angle': self.stopping_angle, 'accelerating_angle': self.accelerating_angle,
             'tan_theta': math.tan(math.radians(p['theta'])),
             # a layer that never flowed after the transient has no stopping angle (seen: a cohesive block rocking
             # on its tangential springs at Bo 200, 38 degrees, U within +-0.1 and decaying)
             'max_velocity_after_transient': rule.u_max,
             'flowed': rule.u_max > FLOW_VELOCITY * math.sqrt(g * d)}
        if not s['flowed']:  # at rest or creeping (a rocking block is neither at rest nor flowing): stopped
            s['stopping_angle'] = None
            s['regime'] = 'stopped'
        if p['protocol'] == 'ramp':
            self.close_ramp_window(theta)
            if self.loop['ramp_rows']:
                atomic_write_csv(self.out / 'profiles_ramp.csv', self.loop['ramp_columns'], self.loop['ramp_rows'])
            s['ramp_windows'] = self.loop['ramp_windows']
        elif self.recorder.snapshots:  # also at rest: the static profile must be exactly hydrostatic
            prof = self.layer_profiles(p['theta'])
            atomic_write_csv(self.out / 'profiles.csv', list(prof), np.column_stack(list(prof.values())).tolist())
            s.update({'snapshots': self.recorder.snapshots, **self.profile_summary(prof, p['theta'])})
        return s

    def final_line(self, s):
        return (f"{self.out.name}: regime {s['regime']}" + (f", bulk mu* = {s.get('bulk_mu_star', float('nan')):.4f}"
                                                          f" (tan theta = {s['tan_theta']:.4f})" if 'bulk_mu_star' in s else '')
                + (f", stopped at {s['stopping_angle']:.2f} deg" if s['stopping_angle'] is not None else ''))


Incline().main()
