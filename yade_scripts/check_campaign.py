"""The Makefile's campaign variables, checked before any run starts: every point it would run goes through
the scene's own parameter checks (shear_params.check, incline_params.check), so a bad ETA, I, KAPPA, N,
STRAIN..., a malformed Bo:theta pair or REPLICAS is refused in one line, naming the variable.

    python3 yade_scripts/check_campaign.py VAR=value ...      (make runs it; exit 2 on bad input)
"""
import os
import sys
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parent), str(Path(__file__).resolve().parent.parent)]  # the scenes, common/

from incline_params import check as check_incline  # noqa: E402
from scene_params import BadInput, not_a_number, number  # noqa: E402
from shear_params import check as check_shear  # noqa: E402

# variable: scene parameter it becomes (for the message)
SHEAR_VARS = {'N': 'n', 'STRAIN': 'strain', 'TRANSIENT': 'transient_strain', 'TOL_REL': 'target_rel_error',
              'TOL_ABS': 'target_error', 'MAX_STEPS': 'max_steps', 'MIN_WINDOW': 'min_window_strain',
              'COMPRESS_KAPPA': 'compress_kappa'}
INCLINE_VARS = {'H': 'H', 'LENGTH': 'L', 'KAPPA_INCLINE': 'kappa', 'DURATION': 'duration',
                'TRANSIENT_TIME': 'transient', 'RAMP_RATE': 'ramp_rate', 'RAMP_TRANSIENT': 'transient'}


def words(v, var, parts):
    """The words of a variable, each with `parts` fields separated by ':'."""
    out = []
    for w in v.split():
        fields = w.split(':')
        if len(fields) != parts or not all(fields):
            shape = ':'.join(['x'] * parts)
            raise BadInput(f'make: {var}: {w!r} is not of the form {shape}')
        out.append(fields)
    return out


def options(v, var):
    """key=value words of SHEAR_OPTS / INCLINE_OPTS."""
    out = {}
    for w in v.split():
        k, eq, val = w.partition('=')
        if not eq or not k:
            raise BadInput(f'make: {var}: {w!r} is not key=value')
        out[k] = val
    return out


def relabel(err, var, value):
    """A scene's message, said of the make variable that gave the value."""
    return BadInput(f'make: {var} = {value!r}: {str(err).split(": ", 1)[-1]}')


def check_results(results):
    """RESULTS names a directory the runs can be written in: not empty (the runs would go to /), no spaces (make splits
    on them), and writable (its first existing parent, where it does not exist yet)."""
    if results is None:
        return
    if not results.strip():
        raise BadInput("make: RESULTS is empty: it must name the campaign's directory (default runs/campaign)")
    if any(c.isspace() for c in results):
        raise BadInput(f'make: RESULTS = {results!r} holds a space, which make cannot take in a path: choose one without')
    path = Path(results).expanduser().resolve()
    existing = next(p for p in [path, *path.parents] if p.exists())
    if not existing.is_dir():
        raise BadInput(f'make: RESULTS = {results!r}: {existing} is a file, not a directory')
    if not os.access(existing, os.W_OK | os.X_OK):
        raise BadInput(f'make: RESULTS = {results!r}: {existing} is not writable: choose a directory you can write in')


def owned(opts, var, owners):
    """*_OPTS may not set what a campaign variable or the run's own point sets (it would be two values for one
    parameter, and the run directory's name would not say which)."""
    for k in opts:
        if k in owners:
            raise BadInput(f'make: {var} sets {k}, which {owners[k]} sets: give it there, not in {var}')


def check(env):
    replicas = env.get('REPLICAS', '1')
    r = number(replicas)
    if r is None or r != int(r) or not 1 <= r <= 64 or replicas.strip() != str(int(r)):
        raise BadInput(f'make: REPLICAS = {replicas!r} is out of range: must be an integer in [1, 64] (written as one)')
    if env.get('LAUNCH', 'local') not in ('local', 'slurm'):
        raise BadInput(f"make: LAUNCH = {env['LAUNCH']!r}: must be 'local' (this machine's cores) or 'slurm' (a job per run)")
    if env.get('LAUNCH') == 'slurm':
        import shutil
        missing = [c for c in ('sbatch', 'squeue', 'scontrol', 'scancel') if shutil.which(c) is None]
        if missing:
            raise BadInput(f"make: LAUNCH = 'slurm' but {', '.join(missing)} is not on this machine's PATH: run make on a "
                           "login node of the cluster (or make cluster-deps for a local one)")
    check_results(env.get('RESULTS'))
    shear_opts = options(env.get('SHEAR_OPTS', ''), 'SHEAR_OPTS')
    owned(shear_opts, 'SHEAR_OPTS', {'I': 'I', 'eta': 'ETA', 'kappa': 'KAPPA', 'out': 'RESULTS',
                                     **{p: v for v, p in SHEAR_VARS.items()}})
    if r > 1 and 'seed' in shear_opts:
        raise BadInput('make: SHEAR_OPTS sets seed with REPLICAS > 1: the replicas take seeds 1 to REPLICAS')
    common = {p: env[v] for v, p in SHEAR_VARS.items() if v in env}
    above = env.get('COMPRESS_ABOVE', '3e6')
    if number(above) is None or not number(above) > 0:
        raise BadInput(f'make: COMPRESS_ABOVE = {above!r}: must be a number > 0 (the kappa above which points are compressed '
                       f'at COMPRESS_KAPPA){not_a_number(above)}')
    for v in ('ETA', 'I', 'KAPPA'):
        for w in env.get(v, '').split():
            if number(w) is None:
                raise BadInput(f'make: {v} = "{env[v]}": {w!r} is not a number{not_a_number(w)}')
    for kappa, eta, I in words(env.get('SHEAR_POINTS', ''), 'SHEAR_POINTS', 3):
        try:
            check_shear({**common, **shear_opts, 'kappa': kappa, 'eta': eta, 'I': I})
        except ValueError as err:
            name = str(err).split(': ', 1)[-1].split(' ', 1)[0]
            var = next((v for v, p in SHEAR_VARS.items() if p == name), None)
            var = var or {'kappa': 'KAPPA', 'eta': 'ETA', 'I': 'I'}.get(name, 'SHEAR_OPTS')
            if var in ('KAPPA', 'ETA', 'I') and not env.get(var, '').strip():  # the point came from SHEAR_POINTS itself
                var = 'SHEAR_POINTS'
            raise relabel(err, var, f'{kappa}:{eta}:{I}' if var == 'SHEAR_POINTS' else env.get(var, '')) from None
    incline_opts = options(env.get('INCLINE_OPTS', ''), 'INCLINE_OPTS')
    owned(incline_opts, 'INCLINE_OPTS', {'theta': 'INCLINE or RAMP', 'Bo': 'INCLINE or RAMP', 'protocol': 'the target',
                                         'out': 'RESULTS', 'ramp_rate': 'RAMP_RATE',
                                         **{p: v for v, p in INCLINE_VARS.items() if not v.startswith('RAMP')}})
    rates = env.get('RAMP_RATE', '0.02').split() or ['']
    for var, protocol in (('INCLINE', 'steady'), ('RAMP', 'ramp')):
        for (bo, theta), rate in ((pair, r) for pair in words(env.get(var, ''), var, 2) for r in rates):
            given = {p: env[v] for v, p in INCLINE_VARS.items() if v in env and not v.startswith('RAMP')}
            if protocol == 'ramp':
                given.update(transient=env.get('RAMP_TRANSIENT', '100'), duration='1e5', ramp_rate=rate)
            try:
                check_incline({**given, **incline_opts, 'Bo': bo, 'theta': theta, 'protocol': protocol})
            except ValueError as err:
                name = str(err).split(': ', 1)[-1].split(' ', 1)[0]
                if name == 'transient':
                    source = 'RAMP_TRANSIENT' if protocol == 'ramp' else 'TRANSIENT_TIME'
                else:
                    source = next((v for v, p in INCLINE_VARS.items() if p == name), None)
                if source in env:
                    raise relabel(err, source, env[source]) from None
                raise relabel(err, var, f'{bo}:{theta}') from None


if __name__ == '__main__':
    env = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
    try:
        check(env)
    except BadInput as err:
        print(f'ERROR: {err}', file=sys.stderr)
        sys.exit(2)
