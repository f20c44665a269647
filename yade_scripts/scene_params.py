"""A scene's parameters: read from the command line (key=value) or a yade-batch table line, converted to
their types and checked against their ranges before anything is built. A bad one stops the run with one
line that names it, its value and what is allowed (exit status 2, no traceback)."""
import math
import sys

EXIT_BAD_INPUT = 2
MAX_OVERLAP = 0.1  # diameters: beyond it the grains are no longer nearly rigid (the run-time guard's limit)


class BadInput(ValueError):
    """A parameter the scene refuses; its message is the whole diagnosis."""


from common.numbers import not_a_number, number  # noqa: F401  (check_campaign takes them from here)


def convert(scene, name, value, default, allowed):
    """value (a string from the command line, or what a yade-batch table gave) as the type of the default.
    Integers accept an integral float (n=1e3); a bad value raises BadInput naming the parameter."""
    if isinstance(default, bool):
        raise TypeError('no boolean parameters')
    if isinstance(default, str):
        value = str(value)
        quoted = len(value) >= 2 and value[0] == value[-1] and value[0] in '"\''
        return value[1:-1] if quoted else value  # a table's 'text'
    x = number(value)
    if x is None:
        raise BadInput(f'{scene}: {name} = {value!r} is not a number{not_a_number(value)}: must be {allowed}')
    if isinstance(default, int):
        if not math.isfinite(x) or x != int(x):
            raise BadInput(f'{scene}: {name} = {value!r} is not an integer: must be {allowed}')
        return int(x)
    return x


def check_ranges(parameters, params, scene):
    """Complete params with defaults, convert and check each against its range; BadInput names the parameter.
    parameters: {name: (default, check, allowed range as said in the error)}."""
    unknown = set(params) - set(parameters)
    if unknown:
        raise BadInput(f'{scene}: unknown parameter(s) {", ".join(sorted(unknown))}; known: {", ".join(sorted(parameters))}')
    full = {k: convert(scene, k, params[k], default, allowed) if k in params else default
            for k, (default, _, allowed) in parameters.items()}
    for k, (_, ok, allowed) in parameters.items():
        if not ok(full[k]):  # NaN fails every comparison, so it is caught here too
            raise BadInput(f'{scene}: {k} = {full[k]!r} is out of range: must be {allowed}')
    return full


def command_line(parameters, scene, argv):
    """{key: string} from key=value arguments; anything else is refused."""
    cli = {}
    for a in argv:
        key, eq, value = a.partition('=')
        if not eq or not key:
            raise BadInput(f'{scene}: argument {a!r} is not key=value (known keys: {", ".join(sorted(parameters))})')
        if key in cli:
            raise BadInput(f'{scene}: {key} is given twice ({cli[key]!r} and {value!r})')
        cli[key] = value
    return cli


def refuse(message):
    """Stop the scene with one line, as LAMMPS does (ERROR: ...), and a non-zero status."""
    sys.stdout.flush()
    print(f'ERROR: {message}', file=sys.stderr, flush=True)
    import os
    os._exit(EXIT_BAD_INPUT)  # YADE's launcher turns SystemExit into a traceback and status 0


def table_line(parameters, scene, spec):
    """{key: text} of the yade-batch table line spec = 'file:line' (YADE_BATCH); unknown columns refused.
    The cells are read as text and converted like the command line's (yade-batch's own reader evaluates
    them as Python and fails on a bad one with a traceback)."""
    from yade import O
    from yade.utils import TableParamReader
    path, line = spec.rsplit(':', 1)
    row = TableParamReader(path).paramDict()[int(line)]
    O.tags['line'], O.tags['description'] = f'l{line}', row.get('description', '')
    values = {k: v for k, v in row.items() if k != 'description' and not k.startswith('!') and v != '*'}
    O.tags['params'] = ','.join(f'{k}={v}' for k, v in values.items())
    return values


def read_params(parameters, check, scene):
    """parameters: {name: (default, check, allowed)}; check: completes and validates the dict (raises
    ValueError). Reads key=value arguments, or the yade-batch table line when run by yade-batch (then no
    argument is allowed); a bad input stops the process here (refuse)."""
    import os
    try:
        given = command_line(parameters, scene, sys.argv[1:])
        if os.environ.get('YADE_BATCH'):
            if given:
                raise BadInput(f'{scene}: a yade-batch job takes its parameters from the table, not {sys.argv[1:]}')
            given = table_line(parameters, scene, os.environ['YADE_BATCH'])
        return check(given)
    except ValueError as err:  # BadInput, or a check's ValueError
        refuse(str(err))
