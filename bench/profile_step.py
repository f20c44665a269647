# Where the time of one step goes, per engine (YADE's timing module), in a saved steady shear state.
# Usage: bin/yade -j 1 -n -x bench/profile_step.py RUN_DIR [STEPS] [stock]   (RUN_DIR holds state.yade.gz;
# the engines are the lean 2D path unless 'stock': YADE's InteractionLoop and NewtonIntegrator)
import sys
import time

from yade import O, timing

from contact_engines import lean_engines

run_dir = sys.argv[1]
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
O.load(f'{run_dir}/state.yade.gz')
O.engines = [e for e in O.engines if e.label != 'recording']  # the recorder belongs to the scene script
if not (len(sys.argv) > 3 and sys.argv[3] == 'stock'):
    O.engines = lean_engines(O.engines)
O.run(200, True)  # warm up the collider
O.timingEnabled = True
timing.reset()
start = time.time()
O.run(steps, True)
wall = time.time() - start
print(f'RESULT {len(O.bodies)} disks, {steps} steps: {len(O.bodies) * steps / wall / 1e6:.2f} M disk-steps/s')
timing.stats()
