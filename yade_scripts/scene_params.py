"""A scene's parameters: checked against their ranges, read from the command line (key=value) or a
yade-batch table line."""
import sys


def check_ranges(parameters, params, scene):
    """Complete params with defaults and check each against its range; ValueError names the parameter.
    parameters: {name: (default, check, allowed range as said in the error)}."""
    unknown = set(params) - set(parameters)
    if unknown:
        raise ValueError(f'unknown {scene} parameter(s) {sorted(unknown)}; known: {sorted(parameters)}')
    full = {k: params.get(k, default) for k, (default, _, _) in parameters.items()}
    for k, (_, ok, allowed) in parameters.items():
        if not ok(full[k]):  # NaN fails every comparison, so it is caught here too
            raise ValueError(f'{scene}: {k} = {full[k]!r} is out of range: must be {allowed}')
    return full


def read_params(parameters, check):
    """parameters: {name: (default, ...)}; check: completes and validates the dict (raises ValueError)."""
    cli = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
    unknown = set(cli) - set(parameters)
    if unknown:
        raise ValueError(f'unknown parameter(s) {sorted(unknown)}; known: {sorted(parameters)}')
    defaults = {k: (type(v[0])(cli[k]) if k in cli else v[0]) for k, v in parameters.items()}
    from yade import utils
    utils.readParamsFromTable(noTableOk=True, **defaults)
    from yade.params import table  # filled by readParamsFromTable
    return check({k: getattr(table, k) for k in parameters})
