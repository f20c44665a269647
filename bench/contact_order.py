# What the order of the interaction container costs in a long run, and what SpatiallyOrderedCollider's sort gains
# back. The collider's first sweep leaves the container in order of x; then it appends the pairs it finds and an
# erase moves the last interaction into the gap, so the order decays as the contacts turn over, and beyond a core's
# cache each contact's disks are read from further away. The cell of bench/prepare_cell.py is sheared STRAIN more
# strain units without sorting and saved (once, outside the checkout); then, from that state, runs with the sort
# off and on (at the collider's first run after the load, then every 1000 steps, as the scenes) alternate, one core,
# REPEATS pairs. The potential pairs (boxes that overlap) come and go at every run of the collider, so the order
# decays within some 10^4 steps: the mean gap printed is that at the end of each run.
# Usage: bin/yade -j 1 -n -x bench/contact_order.py N [STRAIN] [REPEATS] [STEPS] [WARM]
#        ... bench/contact_order.py N STRAIN --once sorted|unsorted STEPS WARM   (one run: bench/step_instructions.py)
import statistics
import sys
import time

from yade import O
from yade.wrapper import SpatiallyOrderedCollider

from bench.dense_lattice import CELLS, SHEAR_RATE, load_cell
from bench.yade_cell import shear_cell, warm_up
from contact_engines import scene_engines
from contact_order import mean_gap

SORT_PERIOD = 1000  # contact_engines.cohesive_engines' default
n = int(sys.argv[1])
strain = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
once = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] == '--once' else None
rest = sys.argv[4:] if once else sys.argv[3:]
variant = rest.pop(0) if once else None
repeats = 1 if once else int(rest.pop(0)) if rest else 5
steps = int(rest.pop(0)) if rest else 3000
warm = int(rest.pop(0)) if rest else 200
if variant not in (None, 'sorted', 'unsorted'):
    raise SystemExit(f'--once takes sorted or unsorted, not {variant}')
aged = CELLS / f'cell_n{n}_aged{strain:g}.yade.gz'
if not aged.exists():
    cell = load_cell(n)
    shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], sort_period=0)
    if strain > 0:  # 0: the fresh cell, as the throughput benchmarks start
        O.run(int(strain / SHEAR_RATE / O.dt), True)
    tmp = aged.with_name(aged.name + '.tmp.yade.gz')
    O.save(str(tmp))
    tmp.rename(aged)
    print(f'aged: {aged} after {strain:g} strain units ({O.iter} steps)', flush=True)


def run(sort):
    """disk-steps per CPU second of STEPS steps after WARM from the aged state, and the order's mean gap after them."""
    O.load(str(aged))
    collider = next(e for e in scene_engines() if isinstance(e, SpatiallyOrderedCollider))
    collider.sortPeriod = SORT_PERIOD if sort else 0  # sorted: at the collider's first run after the load, then as the scenes
    warm_up(warm)
    t0 = time.process_time()
    O.run(steps, True)
    return n * steps / (time.process_time() - t0), mean_gap(), collider.sorts


if once:
    rate, gap, sorts = run(variant == 'sorted')
    print(f'RESULT engine=yade-{variant} n={n} disk_steps_per_s={rate:.0f} gap={gap:.2f} sorts={sorts}')
    sys.exit(0)
ratios = []
for r in range(repeats):
    order = (False, True) if r % 2 == 0 else (True, False)
    got = {sort: run(sort) for sort in order}
    ratios.append(got[True][0] / got[False][0])
    print(f'repeat {r + 1}: unsorted {got[False][0]:.0f}, sorted {got[True][0]:.0f} disk-steps/s, ratio {ratios[-1]:.3f}; '
          f'mean gap unsorted {got[False][1]:.2f}, sorted {got[True][1]:.2f}', flush=True)
print(f'RESULT n={n} aged={strain:g} sorted/unsorted median {statistics.median(ratios):.3f} '
      f'range {min(ratios):.3f}-{max(ratios):.3f} over {repeats} repeats')
