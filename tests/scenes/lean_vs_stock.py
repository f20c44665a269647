# The same dense packing run on the lean 2D path and on YADE's stock engines, from the same state.
# Cases: 'shear' (Lees-Edwards cell, pressure-controlled height, cohesion), 'incline' (gravity at an
# angle, a row of fixed base grains, cohesion), 'shear_flip' (the shear cell tilted so that it flips
# (Cell.flipFlippable) near the end, which changes the interactions' periodic images; and midway the
# cohesion of the existing contacts doubled from Python, as plane_shear.py switches it on). With forces: a
# ForceEngine before the contact loop and permanent forces and torques as well (forces='engine': the ForceEngine only). With convert:
# both start on the stock engines, the state
# is saved and reloaded, and one goes on with contact_engines.lean_engines (as a warm start from a
# state saved before the lean path). The lean engines run inside a LeanStep (their own arrays); with compare=flat
# the reference is the same engines at the top level. Prints RESULT with the largest differences after `steps`.
import json
import math
import random
import sys

from yade import O
from yade.minieigenHP import Matrix3, Quaternion, Vector3
from yade.wrapper import CohesiveTensileMat, DiskContactLoop, ForceEngine, LayerStressIntegrator, PlaneShearController, SpatiallyOrderedCollider

from contact_engines import cohesive_engines, collision_time, lean_engines, scene_engines, set_engines
from disks import disk, staggered_lattice

p = json.loads(sys.argv[1])
n, steps, case = p.get('n', 225), p.get('steps', 2000), p['case']
KN = 1e4


def build(lean, own_arrays=True):
    O.reset()
    rng = random.Random(3)
    side = int(math.ceil(math.sqrt(n)))
    spacing = 0.98
    O.periodic = True
    mat = O.materials.append(CohesiveTensileMat(kn=KN, restitution=0.1, frictionCoeff=0.4, pullOff=p.get('pullOff', 0.0)))
    extra, gravity = [], (0, 0, 0)
    if case.startswith('shear'):
        # shear_flip: tilted by 7 lattice spacings (the lattice fits across the boundary), it flips at 7.5
        O.cell.hSize = Matrix3(side * spacing, 7 * spacing if case == 'shear_flip' else 0, 0, 0, side * spacing, 0, 0, 0, 3)
        O.cell.flipFlippable = case == 'shear_flip'
        O.cell.homoDeform = 1
        extra = [PlaneShearController(pressure=1.0, gp=100.0, shearRate=0.05, label='ctrl')]
        y0 = 0.5 * spacing
    else:  # a fixed base row at y = 0, disks above, gravity 30 degrees from the normal
        O.cell.hSize = Matrix3(side * spacing, 0, 0, 0, 4 * side * spacing, 0, 0, 0, 3)
        O.bodies.append([disk(((k + 0.5) * spacing, 0), 0.5, mat, fixed=True) for k in range(side)])
        gravity = (KN * 1e-4 * math.sin(math.radians(30)), -KN * 1e-4 * math.cos(math.radians(30)), 0)
        # the incline's layer stress, sampled every 3 steps (from the lean arrays inside a LeanStep)
        extra = [LayerStressIntegrator(origin=0.5, thickness=1.0, layers=4 * side, every=3, label='layers')]
        y0 = 1.0
    O.bodies.append(staggered_lattice(n, mat, rng, spacing, y0))
    for b in O.bodies:
        if b.dynamic:
            b.state.vel = Vector3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0)
            b.state.angVel = Vector3(0, 0, rng.uniform(-0.1, 0.1))
    for b in list(O.bodies)[::17]:  # some disks tilted about x: their orientation turns about z off the plane's axes
        if b.dynamic:
            b.state.ori = Quaternion(Vector3(1, 0, 0), 0.3)
    convert = p.get('convert', False)
    set_engines(cohesive_engines(gravity=gravity, extra=extra, lean=lean and not convert, sort_period=p.get('sort_period', 1000)),
                own_arrays=own_arrays)
    if 'sort_period' in p:  # sorted although the container is small
        next(e for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider)).minInteractions = 0
    O.dt = collision_time(KN, 0.1, 0.32) / 50
    if case.startswith('shear'):
        O.cell.velGrad = Matrix3(0, 0.05, 0, 0, 0, 0, 0, 0, 0)
    if p.get('forces'):  # other sources of force, which the contact forces must add to: an engine before the contact loop,
        engines = scene_engines()
        set_engines(engines[:1] + [ForceEngine(ids=list(range(n // 2, n // 2 + 20)), force=(0.3, -0.2, 0))] + engines[1:],
                    own_arrays=own_arrays)
        if p['forces'] != 'engine':  # 'engine': the ForceEngine alone, so that ForceResetter's reset is deferred
            O.forces.setPermF(n // 3, Vector3(0.2, 0.1, 0))  # permanent forces
            O.forces.setPermT(n // 3 + 1, Vector3(0, 0, 0.05))
    if convert:
        O.run(200, True)
        O.saveTmp('before')
        O.loadTmp('before')
        if lean:
            set_engines(lean_engines(scene_engines()), own_arrays=own_arrays)
    if case == 'shear_flip':
        O.run(steps // 2, True)
        for i in O.interactions:
            if i.isReal:
                i.phys.pullOff *= 2
        O.materials[0].pullOff *= 2
        O.run(steps - steps // 2, True)
    else:
        O.run(steps, True)
    stress = scene_engines()[3].stress if case.startswith('shear') else Matrix3.Zero
    layers = next((e for e in scene_engines() if isinstance(e, LayerStressIntegrator)), None)
    layer_sums = list(layers.sxxIntegral) + list(layers.syyIntegral) + list(layers.sxyIntegral) if layers else [0.0]
    # each real contact's objects: the step it began, the radii, the physics' constants, the overlap and normal force
    objects = {(i.id1, i.id2): (i.iterMadeReal, i.geom.refR1, i.geom.refR2, i.phys.kn, i.phys.ks, i.phys.zeta, i.phys.pullOff,
                                i.phys.frictionCoeff, i.geom.penetrationDepth, i.phys.totalNormalForce) for i in O.interactions if i.isReal}
    return layer_sums, objects, ([(b.state.pos, b.state.vel, b.state.angVel, b.state.ori) for b in O.bodies], stress,
            len(objects), O.cell.hSize[1, 1], O.cell.hSize[0, 1] / O.cell.hSize[0, 0],
            next((e.sorts for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider)), 0),
            next((e.slotsMoved for e in scene_engines() if isinstance(e, DiskContactLoop)), 0),  # disks its arrays hold out of id order
            next((getattr(e, 'gridRuns', 0) for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider)), 0))


# compare=flat: the reference is the same lean engines at the top level instead of YADE's stock engines
(stock_layers, stock_objects, stock), (lean_layers, lean_objects, lean) = (build(True, own_arrays=False) if p.get('compare') == 'flat' else build(False)), build(True)
both = stock_objects.keys() & lean_objects.keys()
made_real_differs = sum(1 for k in both if stock_objects[k][0] != lean_objects[k][0])
dconstants = max(abs(a - b) / max(abs(a), 1e-300) for k in both for a, b in zip(stock_objects[k][1:8], lean_objects[k][1:8]))
doverlap = max(abs(stock_objects[k][8] - lean_objects[k][8]) for k in both)
dnormal = max(abs(stock_objects[k][9] - lean_objects[k][9]) for k in both)
dpos = max((a[0] - b[0]).norm() for a, b in zip(stock[0], lean[0]))
dvel = max((a[1] - b[1]).norm() for a, b in zip(stock[0], lean[0]))
dspin = max((a[2] - b[2]).norm() for a, b in zip(stock[0], lean[0]))
vmax = max(a[1].norm() for a in stock[0])


def turn(a, b):
    """The angle of the rotation from orientation a to b."""
    angle = (a.conjugate() * b).toAxisAngle()[1] % (2 * math.pi)
    return min(angle, 2 * math.pi - angle)


dori = max(turn(a[3], b[3]) for a, b in zip(stock[0], lean[0]))
tilted = sum(1 for a in lean[0] if abs(a[3].toRotationMatrix()[2, 2]) < 0.99)
print('RESULT ' + json.dumps({'dpos': dpos, 'dvel': dvel, 'dspin': dspin, 'vmax': vmax, 'dori': dori, 'tilted': tilted,
                              'dstress': (stock[1] - lean[1]).maxAbsCoeff(), 'stress_yy': stock[1][1, 1],
                              'contacts': [stock[2], lean[2]],
                              'dlayers': max(abs(a - b) for a, b in zip(stock_layers, lean_layers)),
                              'layers_max': max(abs(a) for a in stock_layers), 'height': [stock[3], lean[3]], 'tilt': [stock[4], lean[4]],
                              'sorts': [stock[5], lean[5]], 'slots_moved': lean[6], 'grid_runs': [stock[7], lean[7]], 'contacts_in_both': len(both), 'made_real_differs': made_real_differs,
                              'dconstants': dconstants, 'doverlap': doverlap, 'dnormal': dnormal}))
