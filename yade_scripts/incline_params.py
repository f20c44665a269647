"""Parameters of the incline scene: defaults, allowed ranges, checks before anything runs."""
import math

from scene_params import MAX_OVERLAP, check_ranges

NU_GUESS = 0.8  # the solid fraction the layer is sized for, and its base pressure (kn = kappa P_base) from


def base_pressure(p, g=1.0):
    """The weight per unit length of the layer at rest, NU_GUESS (4/pi) g H cos(theta) (m = 1 for d = 1)."""
    return NU_GUESS * 4 / math.pi * g * p['H'] * math.cos(math.radians(p['theta']))

# name: (default, check, allowed range as said in the error)
PARAMETERS = {
    'theta': (22.0, lambda v: 0 <= v < 90, 'in [0, 90) degrees'),
    'Bo': (0.0, lambda v: 0 <= v <= 1000, 'in [0, 1000] (Nc / m g)'),
    'H': (30.0, lambda v: 3 <= v <= 500, 'in [3, 500] diameters (thickness of the layer at rest)'),
    'L': (40.0, lambda v: 5 <= v <= 2000, 'in [5, 2000] diameters (period along the flow)'),
    'kappa': (1e4, lambda v: 10 <= v <= 1e7, 'in [10, 1e7] (kn over the pressure at the base)'),
    'e': (0.1, lambda v: 0 < v <= 1, 'in (0, 1]'),
    'mu': (0.4, lambda v: 0 <= v <= 10, 'in [0, 10]'),
    'kt_over_kn': (0.5, lambda v: 0 <= v <= 10, 'in [0, 10]'),
    'dt_fraction': (1 / 50, lambda v: 0 < v <= 0.5, 'in (0, 0.5] (of the binary contact time)'),
    'seed': (1, lambda v: v == int(v) and v >= 0, 'an integer >= 0'),
    'duration': (600.0, lambda v: 0 < v <= 1e6, 'in (0, 1e6] (time, in sqrt(d/g))'),
    'transient': (300.0, lambda v: v >= 0, '>= 0 (time discarded before averaging)'),
    'record_time': (0.5, lambda v: 0 < v <= 100, 'in (0, 100]'),
    'stress_every': (10, lambda v: v == int(v) and 1 <= v <= 1000, 'an integer in [1, 1000] (steps between samples of '
                     'the layer stresses; 1 = every step; the contact forces change over a collision time, ~50 steps)'),
    'protocol': ('steady', lambda v: v in ('steady', 'ramp'), "'steady' or 'ramp'"),
    'ramp_rate': (0.02, lambda v: 0 < abs(v) <= 1, 'in [-1, 0) or (0, 1] degrees per unit time (ramp: > 0 lowers the slope '
                  'until the flow stops, < 0 raises it until the flow accelerates)'),
    'ramp_window': (1.0, lambda v: 0 < v <= 45, 'in (0, 45] degrees (ramp: profiles averaged over each such span of slope)'),
    'state_every': (60.0, lambda v: 0 <= v <= 1e5, 'in [0, 1e5] wall seconds between saved states (0 = at every checkpoint)'),
    'engines': ('lean', lambda v: v in ('lean', 'stock'), "'lean' (the plugin's 2D contact loop and integrator) or 'stock' (YADE's)"),
    'out': ('', lambda v: isinstance(v, str), 'a directory path ("" = runs/incline/<name>)'),
}


# what a continued run may change: its length and how it is saved (not the physics, the records or the seed)
RESUME_MAY_DIFFER = ('duration', 'state_every', 'engines', 'out')


def check(params):
    """Complete params with defaults and check every value; ValueError names the parameter and its range."""
    full = check_ranges(PARAMETERS, params, 'incline')
    if full['protocol'] == 'steady' and full['transient'] >= full['duration']:
        raise ValueError(f"incline: transient = {full['transient']} must be below duration = {full['duration']}")
    # an attractive contact rests at N = 0 at the overlap 4 Nc/kn (Nc = Bo m g, kn = kappa P_base): as plane shear
    rest = 4 * full['Bo'] / (full['kappa'] * base_pressure(full))
    if rest >= MAX_OVERLAP:
        raise ValueError(f"incline: kappa = {full['kappa']:g} with Bo = {full['Bo']:g}: the force-free overlap of a cohesive "
                         f"contact, 4 Nc/kn = {rest:.3g} d, is beyond the {MAX_OVERLAP} d of nearly rigid grains; kappa must be "
                         f"above {4 * full['Bo'] / (MAX_OVERLAP * base_pressure(full)):.3g}")
    full['seed'] = int(full['seed'])
    full['stress_every'] = int(full['stress_every'])
    return full


def run_name(p):
    return f"{p['protocol']}_theta{p['theta']:g}_Bo{p['Bo']:g}_H{p['H']:g}_L{p['L']:g}_s{p['seed']}"
