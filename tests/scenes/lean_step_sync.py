# The lean engines inside a LeanStep (their own arrays between steps) against the same engines at the top level
# (YADE's objects read and written every step), from the same dense cohesive sheared cell, through what may read or
# change YADE's objects while the arrays hold the state. Cases:
#   pyrunner:     a PyRunner every 37 steps reads the positions, slows some disks and, once, doubles the cohesion of
#                 the contacts, in the middle of one O.run;
#   between_runs: the same changes made from Python between two O.run calls, and O.step() calls in between;
#   save_load:    O.saveTmp / O.loadTmp between two runs;
#   add_body:     a disk added between two runs;
#   realperiod:   a PyRunner on the wall clock (realPeriod), whose activation no step can foresee, reads the contacts'
#                 outcomes (overlap, normal force, contact point) at every step;
#   engines_changed: between runs the LeanStep's own list of engines changes (in the flat build, O.engines): a
#                 PyRunner that meddles every 5 steps is inserted, then it is taken out and the controller moved last;
#   exception:    the integrator raises (damping set between runs) after the contact step of a step that did not store
#                 the outcomes, so that the write-back after the error recomputes them.
# Prints RESULT with the largest differences (bit for bit: 0) and what the PyRunner saw.
import json
import math
import random
import sys

from yade import O
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import CohesiveTensileMat, PlaneShearController, PyRunner

from contact_engines import cohesive_engines, collision_time, scene_engines, set_engines
from disks import disk, square_periodic_cell, staggered_lattice

p = json.loads(sys.argv[1])
case, n, steps = p['case'], p.get('n', 225), p.get('steps', 1200)
KN = 1e4
seen = []


def outcomes():
    """What a write-back gives the contacts from the contact step's outcomes."""
    return sum(i.geom.penetrationDepth + i.geom.contactPoint[0] + i.phys.normalForce[1] for i in O.interactions if i.isReal)


def meddle():
    """What a PyRunner or a user may do: read positions, slow some disks, double the contacts' cohesion once."""
    seen.append((sum(b.state.pos[0] + b.state.pos[1] for b in O.bodies), outcomes()))
    for b in list(O.bodies)[::17]:
        b.state.vel = b.state.vel * 0.9
        b.state.angVel = b.state.angVel * 0.5
    if len(seen) == 5:
        for i in O.interactions:
            if i.isReal:
                i.phys.pullOff *= 2


def build(own_arrays):
    O.reset()
    seen.clear()
    rng = random.Random(3)
    spacing = 0.98
    side = square_periodic_cell(n, spacing)
    mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=5.0))
    O.bodies.append(staggered_lattice(n, mat, rng, spacing))
    for b in O.bodies:
        b.state.vel = Vector3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0)
        b.state.angVel = Vector3(0, 0, rng.uniform(-0.1, 0.1))
    extra = [PlaneShearController(pressure=1.0, gp=100.0, shearRate=0.05, label='ctrl')]
    if case == 'pyrunner':
        extra.append(PyRunner(iterPeriod=37, command='meddle()', label='meddler'))
    if case == 'realperiod':
        extra.append(PyRunner(realPeriod=1e-9, command='seen.append(outcomes())'))
    set_engines(cohesive_engines(extra=extra), own_arrays=own_arrays)
    O.dt = collision_time(KN, 0.1, 0.32) / 50
    O.cell.velGrad = Matrix3(0, 0.05, 0, 0, 0, 0, 0, 0, 0)
    if case in ('pyrunner', 'realperiod'):
        O.run(steps, True)
    elif case == 'exception':
        O.run(steps, True)
        scene_engines()[-1].damping = 0.1  # refused by the integrator at the next step, after the contact step
        try:
            O.run(10, True)
        except RuntimeError as err:
            seen.append(str(err))
    elif case == 'between_runs':
        O.run(steps // 2, True)
        meddle()
        for _ in range(3):
            O.step()
        meddle()
        meddle()
        meddle()
        meddle()  # the fifth: the cohesion doubles
        O.run(steps - steps // 2 - 3, True)
    elif case == 'engines_changed':
        O.run(steps // 3, True)
        engines = scene_engines()

        def install(new):
            if own_arrays:
                O.engines[0].engines = new  # the same LeanStep, another list
            else:
                O.engines = new
        install(engines[:-1] + [PyRunner(iterPeriod=5, command='meddle()')] + engines[-1:])
        O.run(steps // 3, True)
        ctrl = [e for e in engines if isinstance(e, PlaneShearController)]
        install([e for e in engines if not isinstance(e, PlaneShearController)] + ctrl)  # the controller last
        O.run(steps - 2 * (steps // 3), True)
    elif case == 'save_load':
        O.run(steps // 2, True)
        O.saveTmp('middle')
        O.loadTmp('middle')
        O.run(steps - steps // 2, True)
    elif case == 'add_body':
        O.run(steps // 2, True)
        # in the gap above the top row, so that it comes into contact during the second run
        O.bodies.append(disk((0.3 * side * spacing, side * spacing - 0.05), 0.4, O.materials[0]))
        O.bodies[-1].state.vel = Vector3(0, -0.5, 0)
        O.run(steps - steps // 2, True)
    ctrl = next(e for e in scene_engines() if isinstance(e, PlaneShearController))
    return {'bodies': [(b.state.pos, b.state.vel, b.state.angVel, b.state.ori, O.forces.f(b.id), O.forces.t(b.id)) for b in O.bodies],
            # every value the write-back gives a contact's objects, those it makes for the contacts begun since the last
            # one included (prevHdot is NaN only on a contact not stepped yet)
            'contacts': sorted((i.id1, i.id2, i.iterMadeReal, i.geom.refR1, i.geom.refR2, tuple(i.geom.normal), i.geom.penetrationDepth,
                                tuple(i.geom.contactPoint), None if case == 'exception' else tuple(i.geom.shearInc), i.phys.kn, i.phys.ks, i.phys.zeta, i.phys.pullOff,
                                i.phys.frictionCoeff, None if math.isnan(i.phys.prevHdot) else i.phys.prevHdot, i.phys.totalNormalForce,
                                tuple(i.phys.shearForce), tuple(i.phys.normalForce))
                               for i in O.interactions if i.isReal),
            'stress': ctrl.stress, 'seen': list(seen), 'syncs': O.engines[0].syncs if own_arrays else None,
            'stores': O.engines[0].outcomeStores if own_arrays else None,
            'iter': O.iter}


flat, arrays = build(False), build(True)
diff = {k: max(max(abs(a[k][j] - b[k][j]) for j in range(3)) for a, b in zip(flat['bodies'], arrays['bodies']))
        for k in (0, 1, 2, 4, 5)}
print('RESULT ' + json.dumps({
    'dpos': diff[0], 'dvel': diff[1], 'dspin': diff[2], 'dforce': diff[4], 'dtorque': diff[5],
    'dori': max(abs(a[3][j] - b[3][j]) for a, b in zip(flat['bodies'], arrays['bodies']) for j in range(4)),
    'bodies': [len(flat['bodies']), len(arrays['bodies'])], 'iter': [flat['iter'], arrays['iter']],
    'contacts_same': flat['contacts'] == arrays['contacts'], 'contacts': len(flat['contacts']),
    'dstress': (flat['stress'] - arrays['stress']).maxAbsCoeff(), 'seen_same': flat['seen'] == arrays['seen'],
    'seen': len(flat['seen']), 'syncs': arrays['syncs'], 'stores': arrays['stores'], 'said': flat['seen'][-1:],
    'vmax': max(b[1].norm() for b in flat['bodies'])}))
