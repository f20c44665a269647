# Throughput of the incline's step (our law, gravity, the fixed base, LayerStressIntegrator, YADE's collider on the
# lean 2D path): flowing-disk-steps per second of CPU, from a flowing state of the campaign's incline (Bo = 50, 25 deg,
# H = 30, L = 40, kappa = 1e4) that `make` prepares once outside the checkout (INCLINE_STATE below).
# Usage: bin/yade -j 1 -n -x bench/incline_throughput.py [STEPS] [WARM] [VERLET] [STRESS_EVERY]
# (VERLET: the collider's sweep in units of the smallest radius, default 0.1 as the scene's; STRESS_EVERY: steps
# between the layer-stress samples, default the scene's 10)
import sys
import time

from yade import O
from yade.wrapper import InsertionSortCollider, LayerStressIntegrator

from bench.dense_lattice import CELLS
from bench.yade_cell import warm_up
from contact_engines import COLLIDER_TARGET_INTERV, lean_engines, scene_engines, set_engines

INCLINE_STATE = CELLS / 'incline_Bo50_theta25_H30_L40' / 'state.yade.gz'

steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
warm = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
verlet = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
stress_every = int(sys.argv[4]) if len(sys.argv) > 4 else 10
if not INCLINE_STATE.exists():
    raise SystemExit(f'{INCLINE_STATE} is missing: make {INCLINE_STATE} (a 40-time-unit incline run, a few minutes)')
O.load(str(INCLINE_STATE))
engines = lean_engines(scene_engines())
for e in engines:
    if isinstance(e, InsertionSortCollider):
        e.verletDist = -verlet  # negative: in units of the smallest radius, as contact_engines sets it
        e.targetInterv = COLLIDER_TARGET_INTERV  # the scenes' setting, whichever revision saved the state
    if isinstance(e, LayerStressIntegrator):
        e.every = stress_every
set_engines(engines)
n = sum(1 for b in O.bodies if b.dynamic)
warm_up(warm)
t0, w0 = time.process_time(), time.perf_counter()  # CPU time of this process: a loaded machine distorts it less than wall time
O.run(steps, True)
cpu, wall = time.process_time() - t0, time.perf_counter() - w0
contacts = sum(1 for i in O.interactions if i.isReal)
print(f'RESULT engine=yade-incline n={n} base={len(O.bodies) - n} disk_steps_per_s={n * steps / cpu:.0f} '
      f'disk_steps_per_wall_s={n * steps / wall:.0f} verlet={verlet} stress_every={stress_every} '
      f'contacts_per_disk={contacts / n:.2f} time={O.time:.2f}')
