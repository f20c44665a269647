"""Parameters of the plane shear scene: defaults (the paper's), allowed ranges, checks before anything runs."""
import json
import math
from pathlib import Path

from common.collision import damping_ratio
from common.run_io import verify_state
from common.steady import MIN_BLOCKS
from scene_params import MAX_OVERLAP, check_ranges

MIN_CELL_SIDE = 3.0  # d: a periodic cell's side must exceed twice a disk's box (YADE's collider)
# The height rule is explicit and the contacts' viscous forces answer the cell's own strain rate at once, so below a
# gain proportional to the damping the wall's rate flips sign every step and the stress never settles. Measured at
# n = 200, kappa = 1e4 (compression): unstable at gp = 0.6, 0.8, 1.0 and stable at 0.65, 0.9, 1.2 for e = 0.1, 0.01,
# 0.001, i.e. at about 1.1 times the damping ratio (results/campaign.md); 1.2 refuses every unstable case measured.
GP_PER_DAMPING_RATIO = 1.2


def force_free_overlap(full):
    """4 eta/kappa, in d: where a cohesive contact rests (kn h = sqrt(4 kn Nc h))."""
    return 4 * full['eta'] / full['kappa']


def overlap_advice(mean_overlap):
    """What to change when the largest overlap passes MAX_OVERLAP. Where the mean overlap is already a tenth of it
    the contacts are too soft for the flow (cohesion alone holds a contact at 4 eta/kappa d), and a smaller time step
    does not help: at kappa = 1e4, eta = 70, I = 0.2 and 0.3 (mean overlap 0.028 d) the runs at dt_fraction = 0.01
    failed as those at 0.02 did, after 14 and 20 strain units (results/campaign.md)."""
    if mean_overlap >= MAX_OVERLAP / 10:
        return f'raise kappa (the mean overlap is {mean_overlap:.3g} d: the contacts are too soft for this flow)'
    return 'raise kappa or lower dt_fraction'


# Force-free overlaps 4 eta/kappa (in d) of the campaign's runs: at 0.02 d and above they failed at I >= 0.2 (eta = 50
# and 70 at kappa = 1e4: 0.020 and 0.028 d; eta = 10 at kappa = 1e3: 0.04 d), passing 0.1 d; at 0.012 d and below
# (eta = 30 at kappa = 1e4, every stiffer run) they ran at every I (results/campaign.md)
SOFT_OVERLAP, RIGID_ENOUGH = 0.02, 0.012


def softness_warning(full):
    """A line to print before a run whose cohesive contacts are this soft, or None: it may fail after hours."""
    rest = force_free_overlap(full)
    if rest < SOFT_OVERLAP:
        return None
    return (f"WARNING: plane shear: 4 eta/kappa = {rest:.3g} d, the overlap at which cohesion alone holds a contact, is "
            f"{rest / MAX_OVERLAP:.0%} of the {MAX_OVERLAP} d limit: the campaign's runs this soft banded, and failed at "
            f"I >= 0.2 after up to 160 strain units; those at 4 eta/kappa <= {RIGID_ENOUGH} d ran at every I "
            f"(here kappa >= {4 * full['eta'] / RIGID_ENOUGH:.3g})")


# name: (default, check, allowed range as said in the error)
PARAMETERS = {
    'I': (0.05, lambda v: 0 < v <= 1, 'in (0, 1]'),
    'eta': (0.0, lambda v: 0 <= v <= 1000, 'in [0, 1000]'),
    'kappa': (1e4, lambda v: 10 <= v <= 1e7, 'in [10, 1e7]'),
    'e': (0.1, lambda v: 0 < v <= 1, 'in (0, 1]'),
    'mu': (0.4, lambda v: 0 <= v <= 10, 'in [0, 10]'),
    'kt_over_kn': (0.5, lambda v: 0 <= v <= 10, 'in [0, 10]'),
    'gp': (1.0, lambda v: 0 < v <= 1e3, 'in (0, 1e3] (units of sqrt(m kn))'),
    'n': (1000, lambda v: 16 <= v <= 10 ** 6 and v == int(v), 'an integer in [16, 1e6]'),
    'compress_kappa': (0.0, lambda v: v == 0 or 10 <= v <= 1e7, '0 (the run\'s kappa) or in [10, 1e7]: the packing is '
                       'compressed at this softer kappa, then stiffened to the run\'s and settled again'),
    'dt_fraction': (1 / 50, lambda v: 0 < v <= 0.5, 'in (0, 0.5] (of the binary contact time)'),
    # above 0.5 the swept bounds exceed half the cell's thickness in z (YADE's collider refuses)
    'verlet': (0.1, lambda v: 0 < v <= 0.5, 'in (0, 0.5] (collider sweep distance, in units of the smallest radius)'),
    'seed': (1, lambda v: v == int(v) and v >= 0, 'an integer >= 0'),
    'strain': (10.0, lambda v: 0 < v <= 1e4, 'in (0, 1e4]'),
    'transient_strain': (1.0, lambda v: v >= 0, '>= 0 (the least strain discarded; the data may ask for more)'),  # = make's TRANSIENT
    'target_error': (0.0, lambda v: 0 <= v < 1, 'in [0, 1) (stop once mu* is known to +-target_error; 0 = run to strain)'),
    'target_rel_error': (0.0, lambda v: 0 <= v < 1, 'in [0, 1) (stop once mu* is known to +-target_rel_error |mu*|, '
                         'or to target_error if larger; 0 = not relative)'),
    'min_window_strain': (10.0, lambda v: 0 <= v <= 1e4, 'in [0, 1e4] (the adaptive stop averages over at least this '
                          'much strain, and 8 independent samples: common.steady)'),
    'max_steps': (0, lambda v: v >= 0 and v == int(v), 'an integer >= 0 (time steps of shear at most; 0 = no cap)'),
    'record_strain': (0.01, lambda v: 0 < v <= 1, 'in (0, 1] (strain between records)'),
    'checkpoint_strain': (1.0, lambda v: 0 < v, '> 0 (strain between appends to the series and stop-rule checks)'),
    'state_every': (60.0, lambda v: 0 <= v <= 1e5, 'in [0, 1e5] wall seconds between saved states (at a checkpoint; '
                    '0 = at every checkpoint)'),
    'aspect': (1.0, lambda v: 0.1 <= v <= 10, 'in [0.1, 10] (L/H)'),
    'start_from': ('', lambda v: isinstance(v, str), 'a run directory ("" = a fresh packing): warm start from its state'),
    'engines': ('lean', lambda v: v in ('lean', 'stock'), "'lean' (the plugin's 2D contact loop and integrator) or 'stock' (YADE's)"),
    'out': ('', lambda v: isinstance(v, str), 'a directory path ("" = runs/shear/<name>)'),
}


def check(params):
    """Complete params with defaults and check every value; ValueError names the parameter and its range."""
    full = check_ranges(PARAMETERS, params, 'plane shear')
    if full['transient_strain'] >= full['strain']:
        raise ValueError(f"plane shear: transient_strain = {full['transient_strain']} must be below strain = {full['strain']}")
    # YADE's collider refuses a body larger than half the cell: the cell's short side, at its densest, must exceed ~3 d
    short = math.sqrt(full['n'] * math.pi / 4 * (1 + 0.2 ** 2 / 3) / 0.85 * min(full['aspect'], 1 / full['aspect']))
    if short < MIN_CELL_SIDE:
        raise ValueError(f"plane shear: n = {full['n']} with aspect = {full['aspect']:g}: the cell's short side would be "
                         f"{short:.2g} d once compressed, below the {MIN_CELL_SIDE:g} d a periodic cell needs (twice a disk's "
                         f"box): raise n (to {math.ceil(full['n'] * (MIN_CELL_SIDE / short) ** 2)}) or bring aspect nearer 1")
    # the steady window must hold enough records for a mean and its block error (MSER may cut up to half of it)
    records = (full['strain'] - full['transient_strain']) / full['record_strain']
    if records < 2 * MIN_BLOCKS:
        raise ValueError(f"plane shear: strain = {full['strain']:g} with transient_strain = {full['transient_strain']:g} "
                         f"leaves {records:.3g} records of {full['record_strain']:g} strain: too few for a mean and its "
                         f"error; strain must be at least {full['transient_strain'] + 2 * MIN_BLOCKS * full['record_strain']:g}")
    # an attractive contact rests at N = 0 at the overlap 4 Nc/kn = 4 eta d/kappa: the guard would stop the run
    if force_free_overlap(full) >= MAX_OVERLAP:
        raise ValueError(f"plane shear: kappa = {full['kappa']:g} with eta = {full['eta']:g}: the force-free overlap of a "
                         f"cohesive contact, 4 eta d / kappa = {force_free_overlap(full):.3g} d, is beyond the "
                         f"{MAX_OVERLAP} d of nearly rigid grains; kappa must be above {4 * full['eta'] / MAX_OVERLAP:g}")
    least_gp = GP_PER_DAMPING_RATIO * damping_ratio(full['e'])
    if full['gp'] < least_gp:
        raise ValueError(f"plane shear: gp = {full['gp']:g} with e = {full['e']:g}: the height rule is unstable below about "
                         f"1.1 times the contacts' damping ratio ({damping_ratio(full['e']):.3g}); gp must be at least {least_gp:.2g}")
    for k in ('n', 'seed', 'max_steps'):
        full[k] = int(full[k])
    if full['start_from']:
        check_warm_start(full)
    return full


# what a continued run may change: how long it runs and when it stops (not the physics, the records or the seed)
RESUME_MAY_DIFFER = ('strain', 'target_error', 'target_rel_error', 'min_window_strain', 'max_steps', 'compress_kappa', 'checkpoint_strain', 'state_every',
                     'transient_strain', 'engines', 'out')

# settings a warm start must share with the run it starts from (I and eta may differ)
WARM_START_SHARED = ('n', 'kappa', 'e', 'mu', 'kt_over_kn', 'gp', 'dt_fraction', 'aspect', 'verlet')


def check_warm_start(p):
    """The run to start from must exist and share WARM_START_SHARED; ValueError names what differs."""
    source = Path(p['start_from'])
    if not (source / 'state.yade.gz').exists() or not (source / 'params.json').exists():
        raise ValueError(f"plane shear: start_from = {p['start_from']!r} must be a plane-shear run directory with "
                         "params.json and state.yade.gz")
    try:
        src = json.loads((source / 'params.json').read_text())
    except (OSError, ValueError):
        raise ValueError(f"plane shear: start_from = {p['start_from']!r}: its params.json is damaged (not JSON)") from None
    if not isinstance(src, dict) or 'I' not in src or 'eta' not in src:
        raise ValueError(f"plane shear: start_from = {p['start_from']!r} is not a plane-shear run (its params.json has no I "
                         "and eta): a warm start needs a plane-shear state")
    damaged = verify_state(source / 'state.yade.gz')
    if damaged:
        raise ValueError(f"plane shear: start_from = {p['start_from']!r}: its state.yade.gz {damaged}: start from another "
                         "run, or from a fresh packing (start_from='')")
    for k in WARM_START_SHARED:
        theirs = src.get(k, PARAMETERS[k][0])  # a run made before a parameter existed had its default
        if theirs != p[k]:
            raise ValueError(f"plane shear: start_from run has {k} = {theirs!r}, this run {k} = {p[k]!r}: they must match")


def run_name(p):
    return f"I{p['I']:g}_eta{p['eta']:g}_n{p['n']}_k{p['kappa']:g}_s{p['seed']}"
