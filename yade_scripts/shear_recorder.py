"""What the plane shear cell records every few steps, and the run-time guard against instability."""
import math

from yade import O

from run_failure import UnstableRun
from shear_params import MAX_OVERLAP, overlap_advice

COLUMNS = ['strain', 'time', 'iter', 'L', 'H', 'sxx', 'syy', 'sxy', 'syx', 'mu_star', 'I_measured', 'nu', 'z',
           'z_no_rattlers', 'rattler_fraction', 'attractive_fraction', 'kinetic_energy', 'mean_overlap',
           'max_overlap', 'int_sxx', 'int_syy', 'int_sxy', 'int_syx']


# kinetic energy of the velocity fluctuations per grain, in P d^2 (m = 1): a dense flow at I <= 1 has well
# under 1; beyond this the run has blown up
MAX_KINETIC_PER_GRAIN = 100.0


def velocity_profile(layers):
    """Mean v_x of the disks in `layers` slices of the cell height, at the slices' mid-heights.
    Positions are wrapped into the cell; a disk k periods above has its Lees-Edwards image's velocity
    v_x - k gamma_dot H."""
    H, rate = O.cell.hSize[1, 1], O.cell.velGrad[0, 1]
    sums, counts = [0.0] * layers, [0] * layers
    for b in O.bodies:
        k = math.floor(b.state.pos[1] / H)
        j = min(layers - 1, int((b.state.pos[1] / H - k) * layers))
        sums[j] += b.state.vel[0] - k * rate * H
        counts[j] += 1
    y = [(j + 0.5) * H / layers for j in range(layers)]
    return y, [s / c if c else float('nan') for s, c in zip(sums, counts)]


class ShearRecorder:
    def __init__(self, controller, disk_area, grain_mass=1.0, rows=None, profile_from_strain=float('inf'), layers=8):
        self.controller, self.disk_area, self.grain_mass = controller, disk_area, grain_mass
        self.rows = rows if rows is not None else []
        self.failure = None  # an UnstableRun the guard found: the run is paused, the scene reports it
        self.profile_from_strain, self.layers = profile_from_strain, layers
        self.profiles = []  # (strain, (y/H, v_x/(gamma_dot H))) per record in the steady window

    def record(self):
        c = self.controller
        s = c.stress
        hs = O.cell.hSize
        L, H = hs[0, 0], hs[1, 1]
        n = len(O.bodies)
        contacts = [0] * n
        n_real = n_attr = 0
        overlap_sum = overlap_max = 0.0
        for i in O.interactions:
            if not i.isReal:
                continue
            n_real += 1
            contacts[i.id1] += 1
            contacts[i.id2] += 1
            n_attr += i.phys.isAttractive
            h = i.geom.penetrationDepth
            overlap_sum += h
            overlap_max = max(overlap_max, h)
        # rattlers carry fewer than two contacts (no force balance is possible with one)
        active = [k for k in contacts if k >= 2]
        kinetic = 0.5 * c.kineticStress.trace() * L * H
        row = [c.strain, O.time, O.iter, L, H, s[0, 0], s[1, 1], s[0, 1], s[1, 0], c.effectiveFriction,
               c.shearRate * math.sqrt(self.grain_mass / s[1, 1]) if s[1, 1] > 0 else float('nan'),
               self.disk_area / (L * H), 2 * n_real / n, sum(active) / len(active) if active else 0.0,
               1 - len(active) / n, n_attr / n_real if n_real else 0.0, kinetic,
               overlap_sum / n_real if n_real else 0.0, overlap_max]
        integral = c.stressTimeIntegral
        row += [integral[0, 0], integral[1, 1], integral[0, 1], integral[1, 0]]
        try:
            self.guard(row)
        except UnstableRun as err:  # not raised through the PyRunner (YADE would print its traceback): pause
            self.failure = err
            O.pause()
            return
        self.rows.append(row)
        if c.strain >= self.profile_from_strain:
            y, v = velocity_profile(self.layers)
            self.profiles.append((c.strain, ([yy / H for yy in y], [vv / (c.shearRate * H) for vv in v])))

    @staticmethod
    def guard(row):
        """Stops a run whose record shows a blow-up or grains no longer nearly rigid (UnstableRun)."""
        values = dict(zip(COLUMNS, row))
        where = f"strain {values['strain']:.3f}"
        if not all(math.isfinite(values[k]) for k in ('sxx', 'syy', 'sxy', 'H', 'kinetic_energy', 'max_overlap')):
            raise UnstableRun(where, 'stress, height or velocities are not finite', 'lower dt_fraction')
        if values['max_overlap'] > MAX_OVERLAP:
            raise UnstableRun(where, f"overlap {values['max_overlap']:.3g} d exceeds {MAX_OVERLAP} d",
                              overlap_advice(values['mean_overlap']))
        per_grain = values['kinetic_energy'] / len(O.bodies)
        if per_grain > MAX_KINETIC_PER_GRAIN:
            raise UnstableRun(where, f'kinetic energy per grain {per_grain:.3g} P d^2 exceeds {MAX_KINETIC_PER_GRAIN:g}',
                              'lower dt_fraction')


# --- reading the records back, to continue a run --------------------------------------------------------------
def read_or_empty(path):
    from common.run_io import read_csv
    try:
        return read_csv(path)
    except (OSError, ValueError, StopIteration):  # missing, unreadable, or without its header
        return {}


def kept_rows(series_file):
    """The series' rows as the recorder wrote them (the step as an integer), or [] if it is not ours."""
    data = read_or_empty(series_file)
    if list(data) != COLUMNS:
        return []
    i = COLUMNS.index('iter')
    return [[*r[:i], int(r[i]), *r[i + 1:]] for r in zip(*(data[c] for c in COLUMNS))]


def profiles_until(profile_file, strain, layers):
    """The saved velocity profiles up to strain, as ShearRecorder.profiles holds them."""
    prof = read_or_empty(profile_file) or {'strain': []}
    heights = [(j + 0.5) / layers for j in range(layers)]
    return [(s, (heights, list(v))) for s, *v in zip(prof['strain'], *(prof.get(f'layer{j}', []) for j in range(layers)))
            if s <= strain]
