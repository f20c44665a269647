"""Reading a scene's parameters from the command line (key=value) or a yade-batch table line."""
import sys

from yade import utils


def read_params(parameters, check):
    """parameters: {name: (default, ...)}; check: completes and validates the dict (raises ValueError)."""
    cli = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
    unknown = set(cli) - set(parameters)
    if unknown:
        raise ValueError(f'unknown parameter(s) {sorted(unknown)}; known: {sorted(parameters)}')
    defaults = {k: (type(v[0])(cli[k]) if k in cli else v[0]) for k, v in parameters.items()}
    utils.readParamsFromTable(noTableOk=True, **defaults)
    from yade.params import table  # filled by readParamsFromTable
    return check({k: getattr(table, k) for k in parameters})
