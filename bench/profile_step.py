# Where the time of one step goes, per engine (YADE's timing module), in a saved steady shear state.
# Usage: bin/yade -j 1 -n -x bench/profile_step.py RUN_DIR [STEPS] [lean|flat|stock]   (RUN_DIR holds state.yade.gz;
# lean: the lean 2D path in a LeanStep (its own arrays), flat: the same engines at the top level (YADE's objects
# read and written every step), stock: YADE's InteractionLoop and NewtonIntegrator)
import sys
import time

from yade import O, timing

from contact_engines import lean_engines, scene_engines, set_engines

run_dir = sys.argv[1]
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
O.load(f'{run_dir}/state.yade.gz')
path = sys.argv[3] if len(sys.argv) > 3 else 'lean'
engines = [e for e in scene_engines() if e.label != 'recording']  # the recorder belongs to the scene script
set_engines(engines if path == 'stock' else lean_engines(engines), own_arrays=path == 'lean')
O.run(200, True)  # warm up the collider
O.timingEnabled = True
timing.reset()
start = time.time()
O.run(steps, True)
wall = time.time() - start
print(f'RESULT {len(O.bodies)} disks, {steps} steps: {len(O.bodies) * steps / wall / 1e6:.2f} M disk-steps/s')
timing.stats()
if path == 'lean':  # the engines inside the LeanStep
    total = sum(e.execTime for e in scene_engines())
    for e in scene_engines():
        print(f'  {type(e).__name__:28s} {e.execCount:8d} runs {100 * e.execTime / max(total, 1):6.1f} %')
    print(f'  arrays written back {O.engines[0].syncs} times in {steps + 200} steps')
