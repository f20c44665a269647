"""mu* and nu at any (I, eta, kappa) from the committed law (law.json's closed form, analysis.closed_form), with their
errors and where the point lies: inside the measured domain, or an extrapolation (named), or in the region where runs
banded or failed.

    python3 -m analysis.predict eta=20 kappa=3e5 I=0.05 [--law results/campaign/law.json] [--json]
    python3 -m analysis.predict eta=20 kappa=inf I=0.05       the rigid limit (the form's, beyond the stiffest run)
"""
import json
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DEFAULT_LAW = REPO / 'results' / 'campaign' / 'law.json'
ARGS = {'I': (lambda v: 0 < v <= 1, 'in (0, 1]'), 'eta': (lambda v: 0 <= v <= 1000, 'in [0, 1000]'),
        'kappa': (lambda v: 10 <= v <= 1e12 or v == math.inf, 'in [10, 1e12], or inf (rigid grains)')}


class BadInput(ValueError):
    pass


def where(domain, I, eta, kappa):
    """'inside the measured ranges', or what lies outside: 'extrapolated in kappa (above 1e6)', 'banded region (4 eta/kappa >= 0.02)'..."""
    notes = []
    for name, v in (('I', I), ('eta', eta), ('kappa', kappa)):
        lo, hi = domain[name]
        if v < lo * (1 - 1e-9):
            notes.append(f'extrapolated in {name} (below {lo:g})')
        elif v > hi * (1 + 1e-9):
            towards = ((', at' if v == math.inf else ', towards') + " the form's rigid limit (the cohesionless law plus the step)"
                       if name == 'kappa' else '')
            notes.append(f'extrapolated in {name} (above {hi:g}){towards}')
    least = domain.get('eta_least_cohesive')
    if least is not None and 0 < eta < least * (1 - 1e-9):
        notes.append(f'between eta = 0 and {least:g}, where no point measures the step at small cohesion')
    banded = domain.get('banded_above_4eta_over_kappa')
    if banded is not None and eta > 0 and 4 * eta / kappa >= banded:
        notes.append(f'banded region (4 eta/kappa = {4 * eta / kappa:.3g} >= {banded:.3g}: such runs banded or failed, '
                     'the law does not hold there)')
    return '; '.join(notes) if notes else 'inside the measured ranges'


def predict(I, eta, kappa, law_path=DEFAULT_LAW):
    """{'mu', 'mu_err', 'nu', 'nu_err', 'domain'} at (I, eta, kappa) from law.json's closed form."""
    from analysis.closed_form import evaluate, read
    form = read(law_path)
    if 'mu' not in form:
        raise BadInput(f'predict: {law_path} holds no closed form ({form.get("error", "made before it")}): '
                       'remake it with make law')
    mu, mu_err = evaluate(form['mu'], 'mu', I, eta, kappa)
    nu, nu_err = evaluate(form['nu'], 'nu', I, eta, kappa)
    return {'mu': mu, 'mu_err': mu_err, 'nu': nu, 'nu_err': nu_err, 'domain': where(form['domain'], I, eta, kappa)}


def parse(argv):
    from common.numbers import not_a_number, number
    given, law, as_json = {}, DEFAULT_LAW, False
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == '--json':
            as_json = True
        elif a == '--law':
            if not args:
                raise BadInput('predict: --law needs a path to a law.json')
            law = Path(args.pop(0))
        elif a.startswith('--law='):
            law = Path(a.split('=', 1)[1])
        else:
            k, eq, v = a.partition('=')
            if not eq or k not in ARGS:
                raise BadInput(f'predict: {a!r} is not one of I=, eta=, kappa= (or --law PATH, --json)')
            if k in given:
                raise BadInput(f'predict: {k} is given twice')
            x = number(v)
            ok, allowed = ARGS[k]
            if x is None or math.isnan(x) or not ok(x):
                raise BadInput(f'predict: {k} = {v!r} is out of range{not_a_number(v)}: must be {allowed}')
            given[k] = x
    missing = [k for k in ARGS if k not in given]
    if missing:
        raise BadInput(f'predict: give {", ".join(f"{k}=" for k in missing)} (e.g. eta=20 kappa=3e5 I=0.05)')
    if not law.exists():
        raise BadInput(f'predict: {law} does not exist: make law writes it, or give --law PATH')
    return given, law, as_json


def main(argv=None):
    try:
        given, law, as_json = parse(sys.argv[1:] if argv is None else argv)
        out = predict(given['I'], given['eta'], given['kappa'], law)
    except BadInput as err:
        print(f'ERROR: {err}', file=sys.stderr)
        return 2
    except ModuleNotFoundError as err:  # a python3 that pyenv or a virtualenv puts first, without the field's packages
        print(f'ERROR: predict: {err.name} is not installed for {sys.executable}: run it with /usr/bin/python3 '
              f'(make setup installs Debian\'s python3-{err.name}) or pip install {err.name}', file=sys.stderr)
        return 2
    except (OSError, ValueError, KeyError) as err:
        print(f'ERROR: predict: {law} cannot be read as a law ({err})', file=sys.stderr)
        return 2
    if as_json:
        print(json.dumps(out))
    else:
        print(f"mu* = {out['mu']:.4f} +- {out['mu_err']:.4f}, nu = {out['nu']:.4f} +- {out['nu_err']:.4f} at "
              f"I = {given['I']:g}, eta = {given['eta']:g}, kappa = {given['kappa']:g} ({out['domain']})")
    return 0


if __name__ == '__main__':
    sys.exit(main())
