"""The campaign's plane-shear points: the one place they are written. The Makefile runs them in this order (cheap
blocks first), the report's grid table shows every one of them (run, banded, failed or not yet).

    python3 -m campaign.grid          prints kappa:eta:I for each point (what the Makefile reads)

Each point is written as its run directory names it (k<kappa>/I<I>_eta<eta>), so the numbers stay strings.
"""
import sys

# (kappas, etas, Is, why)
BLOCKS = [
    (('1e4',), ('0', '10', '30'), ('0.3', '0.2', '0.1', '0.05', '0.025', '0.01'), "the paper's grid at kappa = kn/P = 1e4"),
    (('1e5',), ('0', '10', '30'), ('0.2', '0.1', '0.025'), 'a coarser one at 1e5'),
    (('3e4', '9e4'), ('30',), ('0.1', '0.025'), 'eta/kappa^alpha equal to that of eta = 10 at 1e4: can falsify it'),
    (('1e3',), ('0', '10'), ('0.2', '0.1', '0.025'), 'softer grains'),
    (('1e4',), ('50', '70'), ('0.3', '0.2', '0.1', '0.05', '0.025', '0.01'), "the paper's strong cohesion"),
    (('1e5',), ('50', '70'), ('0.2', '0.1', '0.025'), 'strong cohesion at 1e5'),
    (('1e6',), ('10', '30'), ('0.1',), 'the fall of mu* with kappa'),
    (('1.4e5',), ('30',), ('0.1', '0.025'), 'eta/kappa^alpha tests'),
    (('1e6',), ('70',), ('0.1',), 'eta/kappa^alpha tests'),
    (('2e5',), ('30',), ('0.1',), 'eta/kappa^alpha tests'),
    (('1e6',), ('10', '30', '70'), ('0.2',), 'the fall with kappa at a second I'),
    (('1e6',), ('50',), ('0.1', '0.2'), 'how that fall grows with eta'),
    (('1e6',), ('10', '70', '30', '50'), ('0.025',), 'that fall near the quasi-static end'),
    (('1e6',), ('0',), ('0.1', '0.2', '0.025'), 'eta = 0, where that fall should vanish'),
    (('1e4', '1e5', '1e6'), ('2', '5'), ('0.2', '0.1', '0.025'), 'small cohesion (issue 37)'),
    (('1e7',), ('10', '30', '70'), ('0.2', '0.1', '0.025'), 'the rigid limit (issue 37)'),
    (('1e5',), ('0.5', '0.2'), ('0.1',), 'where the step in mu* at small cohesion happens (all of it by eta = 0.5)'),
    (('1e4', '1e5'), ('0.2', '0.5', '1'), ('0.1',), "whether the step's width depends on the stiffness"),
    (('1e5',), ('0.2', '0.5', '1'), ('0.025', '0.2'), "whether the step's width depends on I"),
]


def points():
    """(kappa, eta, I) strings of every point, in the campaign's order, each once."""
    out = []
    for kappas, etas, Is, _ in BLOCKS:
        for k in kappas:
            for e in etas:
                for i in Is:
                    if (k, e, i) not in out:
                        out.append((k, e, i))
    return out


def tables(wanted=None):
    """{kappa: (etas, Is, points)} as floats, kappas, etas and Is sorted: the report's table per kappa, of the
    campaign's points or of those wanted ([(kappa, eta, I)], e.g. make's SHEAR_POINTS)."""
    out = {}
    for k, e, i in (points() if wanted is None else wanted):
        etas, Is, pts = out.setdefault(float(k), (set(), set(), set()))
        etas.add(float(e)), Is.add(float(i)), pts.add((float(e), float(i)))
    return {k: (sorted(etas), sorted(Is), pts) for k, (etas, Is, pts) in sorted(out.items())}


if __name__ == '__main__':
    sys.stdout.write(' '.join(':'.join(p) for p in points()) + '\n')
