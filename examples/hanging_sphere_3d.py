# A sphere hanging under a fixed one by cohesion alone, in 3D on YADE's stock engines (contact_engines.
# cohesive_engines_3d), and a sphere dropped on a box floor. The contact's largest attraction is the pull-off force
# Nc, so the sphere holds if and only if Nc > m g: Bo_g = Nc/(m g) > 1.
#
#   bin/yade -n -x examples/hanging_sphere_3d.py Bo=1.05        (prints RESULT {...}: held, gap, floor)
import json
import sys

from yade import O, utils
from yade.minieigenHP import Vector3
from yade.wrapper import CohesiveTensileMat

from contact_engines import cohesive_engines_3d, collision_time

args = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
bo = float(args.get('Bo', 1.05))
kn, e, r, g = 1e4, 0.1, 0.5, 1.0
mat = CohesiveTensileMat(kn=kn, restitution=e, pullOff=0)
O.materials.append(mat)
top = O.bodies.append(utils.sphere((0, 0, 0), r, material=mat, fixed=True))
ball = O.bodies.append(utils.sphere((0, 0, -2 * r), r, material=mat))
m = O.bodies[ball].state.mass
mat.pullOff = bo * m * g
# it starts where the attraction is largest, h = Nc/kn, at rest
O.bodies[ball].state.pos = Vector3(0, 0, -(2 * r - mat.pullOff / kn))
# a second sphere dropped on a box floor, far away: it must rest on it, not pass through
floor = O.bodies.append(utils.box((10, 0, -5), (2, 2, 0.5), material=mat, fixed=True))
dropped = O.bodies.append(utils.sphere((10, 0, -4.5 + r + 1.0), r, material=mat))
O.engines = cohesive_engines_3d(gravity=(0, 0, -g))
O.dt = collision_time(kn, e, m) / 50  # against a fixed body the reduced mass is the sphere's
O.run(int(60 / O.dt), True)
gap = float((O.bodies[ball].state.pos - O.bodies[top].state.pos).norm() - 2 * r)
rest = float(O.bodies[dropped].state.pos[2] - (-4.5))  # its centre above the floor's top
print('RESULT ' + json.dumps({'Bo': bo, 'held': gap < 0, 'gap': gap, 'floor_rest_height': rest, 'mass': m}))
