# Instructions per disk-step of the plane-shear step (or of the incline's, --scene incline), counted by valgrind's callgrind: the same count for the same
# binary and input whatever else the host runs, so two versions can be compared on a loaded machine where wall-clock
# ratios spread by +-20 %. Instructions are not time (cache misses are not counted; see --cache-sim), so a change
# found here is confirmed by an interleaved timing before it is called faster.
#
# It runs bench/shear_throughput.py (bench/incline_throughput.py) twice under callgrind, with STEPS and 2 STEPS measured steps after the same warm-up,
# and takes the difference, so the set-up (Python, the cell) cancels; the functions are counted inclusively.
# Usage: python3 bench/step_instructions.py [--scene shear|incline|aged-sorted|aged-unsorted] [--n 1000] [--steps 200] [--warm 200] [--tree .] [--cache-sim]
# (the incline's n is its state's: the flowing disks, per which it counts)
import argparse
import re
import subprocess
import tempfile
from pathlib import Path

PARTS = {  # what is reported: a label and a pattern of callgrind_annotate's function names
    'step': r'yade::LeanStep::action\(\)',
    'contacts': r'yade::LeanState::contactStep\(',
    'integrator': r'yade::LeanState::integrate\(',
    'collider': r'yade::(InsertionSortCollider::action\(\)|LeanState::gridRun\()',  # sweep and prune, or the grid on the arrays
    'controller': r'yade::PlaneShearController::action\(\)',
    'force reset': r'yade::ForceContainer::reset\(',
    'layer stress': r'yade::LayerStressIntegrator::sampleArrays\(',
}


def count(tree, scene, n, steps, warm, cache_sim, ll, work):
    """Inclusive event counts per part, and the disks counted, for one run of `steps` measured steps."""
    out = Path(work) / f'cg.{steps}.%p'
    if scene == 'shear':
        bench = [f'{tree}/bench/shear_throughput.py', str(n), str(steps), 'lean', '0.1', str(warm)]
    elif scene == 'incline':
        bench = [f'{tree}/bench/incline_throughput.py', str(steps), str(warm)]
    else:  # 'aged-sorted', 'aged-unsorted': the shear cell aged 3 strain units, sorted once or not (bench/contact_order.py)
        bench = [f'{tree}/bench/contact_order.py', str(n), '3', '--once', scene.split('-')[1], str(steps), str(warm)]
    cmd = ['valgrind', '--tool=callgrind', '--trace-children=yes', f'--callgrind-out-file={out}',
           "--toggle-collect=yade::LeanStep::action()", *(['--cache-sim=yes'] if cache_sim else []), *([f'--LL={ll}'] if ll else []),
           f'{tree}/bin/yade', '-j', '1', '-n', '-x', *bench]
    log = subprocess.run(cmd, capture_output=True, text=True, cwd=tree)
    if 'RESULT' not in log.stdout:
        raise SystemExit(f'the run failed:\n{log.stdout[-2000:]}\n{log.stderr[-2000:]}')
    disks = int(re.search(r'RESULT .* n=(\d+)', log.stdout).group(1))
    # the YADE process is the file with the most data (bin/yade's shell and Python's helpers are small)
    data = max(Path(work).glob(f'cg.{steps}.*'), key=lambda p: p.stat().st_size)
    text = subprocess.run(['callgrind_annotate', '--inclusive=yes', '--threshold=100', str(data)],
                          capture_output=True, text=True, check=True).stdout
    events = re.search(r'^Events shown:\s+(.*)$', text, re.M).group(1).split()
    parts = {}
    for line in text.splitlines():
        m = re.match(r'^\s*((?:(?:[\d,]+|\.)\s+(?:\([^)]*\)\s+)?)+)(\S.*)$', line)  # counts ('.': 0), then file:function
        if not m:
            continue
        tokens = re.sub(r'\([^)]*\)', ' ', m.group(1)).split()
        if not all(re.fullmatch(r'\d[\d,]*|\.', t) for t in tokens):
            continue
        values = [0 if t == '.' else int(t.replace(',', '')) for t in tokens]
        for label, pattern in PARTS.items():
            if label not in parts and re.search(pattern, m.group(2)):
                parts[label] = dict(zip(events, values))
    for p in Path(work).glob(f'cg.{steps}.*'):
        p.unlink()
    return events, parts, disks


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--scene', choices=('shear', 'incline', 'aged-sorted', 'aged-unsorted'), default='shear',
                    help='aged-*: the shear cell after 3 more strain units without sorting its interactions, then sorted '
                         'once (SpatiallyOrderedCollider) or not (bench/contact_order.py, which makes the aged state once)')
    ap.add_argument('--n', type=int, default=1000, help='disks of the shear cell (the incline: its state\'s)')
    ap.add_argument('--steps', type=int, default=200, help='measured steps of the first run (the second runs twice as many)')
    ap.add_argument('--warm', type=int, default=200, help='steps before the measured ones, in both runs')
    ap.add_argument('--tree', default=str(Path(__file__).resolve().parent.parent), help='the checkout to measure (its bin/yade and plugin)')
    ap.add_argument('--cache-sim', action='store_true', help="also valgrind's simulated cache misses (D1mr: first level, DLmr: last level)")
    ap.add_argument('--ll', help="the last level valgrind simulates, size,associativity,line (e.g. 524288,8,64: a core's L2 of 512 KiB, "
                                 "the level beyond which a miss costs most here; default: the host's last level)")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        cache_sim = a.cache_sim or bool(a.ll)
        events, one, n = count(a.tree, a.scene, a.n, a.steps, a.warm, cache_sim, a.ll, work)
        _, two, _ = count(a.tree, a.scene, a.n, 2 * a.steps, a.warm, cache_sim, a.ll, work)
    shown = [e for e in events if e in ('Ir', 'D1mr', 'DLmr', 'D1mw', 'DLmw')]
    print(f'# {a.tree}: {a.scene}, n = {n}, per disk-step over {a.steps} steps (after {a.warm} + {a.steps}), inclusive')
    print('part'.ljust(12) + ''.join(e.rjust(10) for e in shown))
    for label in PARTS:
        if label in one and label in two:
            per = [(two[label][e] - one[label][e]) / (n * a.steps) for e in shown]
            print(label.ljust(12) + ''.join(f'{v:10.2f}' for v in per))


if __name__ == '__main__':
    main()
