# A column of spheres released on a rough floor, in 3D on YADE's stock engines (contact_engines.cohesive_engines_3d):
# cohesionless it collapses and spreads; with a Bond number Bo_g = Nc/(m g) well above 1 it stands.
#
#   bin/yade -n -x examples/column_collapse_3d.py Bo=0        (prints RESULT {...}: height and spread, before and after)
import json
import sys

import numpy as np
from yade import O, utils
from yade.wrapper import CohesiveTensileMat

from contact_engines import cohesive_engines_3d, collision_time

args = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
bo, side, layers, kn, e, g = float(args.get("Bo", 0)), 4, 8, 1e4, 0.1, 1.0
rng = np.random.default_rng(1)
mat = CohesiveTensileMat(kn=kn, restitution=e, frictionCoeff=0.4)
O.materials.append(mat)
O.bodies.append(utils.box((0, 0, -0.5), (30, 30, 0.5), material=mat, fixed=True))  # the floor, its top at z = 0
for k in range(layers):  # a square column of side x side spheres per layer, d in [0.9, 1), slightly jiggled
    for i in range(side):
        for j in range(side):
            r = 0.5 * rng.uniform(0.9, 1.0)
            O.bodies.append(utils.sphere((i - (side - 1) / 2 + rng.normal(0, 0.02), j - (side - 1) / 2 + rng.normal(0, 0.02),
                                          0.5 + k), r, material=mat))
spheres = [b for b in O.bodies if isinstance(b.shape, type(O.bodies[1].shape))]
m = min(b.state.mass for b in spheres)
mat.pullOff = bo * m * g
O.engines = cohesive_engines_3d(gravity=(0, 0, -g))
O.dt = collision_time(kn, e, m / 2) / 50


def shape():
    z = np.array([b.state.pos[2] for b in spheres])
    xy = np.array([[b.state.pos[0], b.state.pos[1]] for b in spheres])
    return float(z.max() + 0.5), float(np.abs(xy).max() + 0.5)


height0, spread0 = shape()
O.run(int(40 / O.dt), True)
height, spread = shape()
print('RESULT ' + json.dumps({'Bo': bo, 'height0': height0, 'height': height, 'spread0': spread0, 'spread': spread,
                              'kinetic': float(utils.kineticEnergy())}))
