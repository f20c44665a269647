# What the lean 2D path refuses, each with the message it raises: a sphere free to move in z, a body
# off the plane z = 0, numerical damping, a clump, a disk whose material was swapped from Python after contacts had
# checked it (at its next new contact), a negative DiskContactLoop.reorderPeriod (set on the engine: at the first step;
# at construction: 'reorder_period_built'). Prints RESULT {case: message or None}.
import json

from yade import O
from yade.minieigenHP import Vector3
from yade.wrapper import CohesiveTensileMat, DiskContactLoop, FrictMat

from contact_engines import cohesive_engines
from disks import disk


def attempt(case):
    O.reset()
    mat = O.materials.append(CohesiveTensileMat())
    a, b = disk((0, 0), 0.5, mat), disk((0.99, 0), 0.5, mat)
    if case == 'free_in_z':
        b.state.blockedDOFs = ''
    if case == 'off_plane':
        b.state.pos = Vector3(0.99, 0, 0.1)
    O.bodies.append([a, b])
    if case == 'material_swapped':
        O.bodies.append(disk((5, 0), 0.5, mat))  # apart at first
    if case == 'clump':
        O.bodies.clump([0, 1])
    O.engines = cohesive_engines()
    if case == 'damping':
        O.engines[-1].damping = 0.2
    if case == 'reorder_period':
        next(e for e in O.engines if isinstance(e, DiskContactLoop)).reorderPeriod = -1
    O.dt = 1e-4
    try:
        for _ in range(5):  # one step at a time: O.run right after an engine raised could return at once (seen under load)
            O.step()
        if case == 'material_swapped':  # b was checked at its contact with a; now another material, and a new contact
            O.bodies[1].material = FrictMat()
            O.bodies[2].state.pos = Vector3(1.98, 0, 0)
            for _ in range(5):
                O.step()
    except (RuntimeError, ValueError) as err:
        return str(err)
    return None


def construct(**attrs):
    try:
        DiskContactLoop(**attrs)
    except ValueError as err:
        return str(err)
    return None


print('RESULT ' + json.dumps({**{c: attempt(c) for c in ('free_in_z', 'off_plane', 'damping', 'clump', 'material_swapped', 'reorder_period', 'disks')},
                             'reorder_period_built': construct(reorderPeriod=-3)}))
