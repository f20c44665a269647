# Head-on binary collision of two disks. Prints RESULT {restitution, duration, energy ratio, ...}.
import json
import sys

from yade import O
from yade.wrapper import CohesiveTensileMat
from yade.minieigenHP import Vector3

from contact_engines import cohesive_engines, collision_time
from disks import disk

p = json.loads(sys.argv[1])
r1, r2, e, dt_frac = p['r1'], p['r2'], p['e'], p['dt_frac']
mat = O.materials.append(CohesiveTensileMat(kn=1e4, restitution=e, pullOff=p.get('pullOff', 0)))
gap, v = 1e-4, 1.0
b1 = O.bodies.append(disk((0, 0), r1, mat))
b2 = O.bodies.append(disk((r1 + r2 + gap, 0), r2, mat))
O.bodies[b1].state.vel = Vector3(0.5 * v, 0, 0)
O.bodies[b2].state.vel = Vector3(-0.5 * v, 0, 0)
O.engines = cohesive_engines(lean=p.get('lean', True), extrapolate_rate=p.get('extrapolate', False))
m1, m2 = O.bodies[b1].state.mass, O.bodies[b2].state.mass
mstar = m1 * m2 / (m1 + m2)
tc = collision_time(1e4, e, mstar)
O.dt = dt_frac * tc

def kinetic():
    return sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in O.bodies)

def touching():
    return any(i.isReal for i in O.interactions)

k0 = kinetic()
# Times of first and last step with overlap; the touch lies between two steps, interpolate on the gap.
while not touching():
    O.step()
    assert O.iter < 10 * gap / v / O.dt + 10, 'disks never met'
i = O.interactions.all()[0]
t_start = O.time - i.geom.penetrationDepth / v  # overlap grows at v at first contact
zeta = i.phys.zeta
while touching():
    h_last, t_last = i.geom.penetrationDepth, O.time
    O.step()
vrel_after = O.bodies[b2].state.vel[0] - O.bodies[b1].state.vel[0]
t_end = t_last + h_last / vrel_after  # separating at vrel_after
print('RESULT ' + json.dumps({
    'restitution': vrel_after / v, 'duration': t_end - t_start, 'duration_theory': tc,
    'energy_ratio': kinetic() / k0, 'zeta': zeta, 'mstar': mstar, 'm1': m1, 'm2': m2, 'dt': O.dt,
    'z_max': max(abs(b.state.pos[2]) for b in O.bodies)}))
