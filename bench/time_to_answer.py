"""Time to reach mu* +- TARGET (default 0.005) at I = 0.05, eta = 30, n = 1000, with and without a warm start,
both with the adaptive run length (target_error), run side by side, one core each. The warm run starts from SOURCE, a
finished plane-shear run at another I (e.g. the accuracy-cost sweep's I = 0.1, eta = 30 base run). Prints
and writes OUT/time_to_answer_TARGET.json; the runs stay in RUNS_DIR (resumable). With --no-run, the runs are
not started or resumed: a run that has not finished is reported as far as it got (its error of mu* so far, and
the strain it would need at that rate, err ~ 1/sqrt(averaging strain)). The time to the answer is counted in
time steps (the cold run's compression included; the warm run's source is a sweep's previous point, already
paid for): a step costs the same in both, and steps, unlike CPU seconds, add up over resumed sessions.

    /usr/bin/python3 bench/time_to_answer.py [--no-run] SOURCE [RUNS_DIR [OUT_DIR [TARGET]]]    (make time-to-answer)
"""
import json
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
from accuracy_cost_sweep import run  # noqa: E402  (this folder: the same way of launching a run)
from analysis.accuracy_cost import mu_from_strains, series  # noqa: E402
from common.run_io import atomic_write_text  # noqa: E402
POINT = {'I': 0.05, 'eta': 30, 'n': 1000, 'target_error': 0.005, 'strain': 800}
COLD_TRANSIENT = 4  # strain units: the campaign's cohesive transient from a fresh packing
WARM_TRANSIENT = 1  # from a steady state at a neighbouring I (checked after the fact: 'mu_from_strain')


def finished(out, params):
    """Run plane shear in `out` (accuracy_cost_sweep.run: one core, log.txt) unless done; its summary or None."""
    run(out, params)
    f = out / 'summary.json'
    return json.loads(f.read_text()) if f.exists() else None


def steps_done(data, start_iter):
    """Time steps a run has made, from its time series `data` (the cold run's compression included; a warm run's
    from its source's last step): its cost in units that do not depend on the machine, nor on how many sessions it took."""
    return int(data['iter'][-1]) - start_iter


def resumed(out):
    """Whether the run was continued from a checkpoint: its summary's CPU time then counts the last session only."""
    return any('continuing from strain' in l for l in open(out / 'log.txt'))


def so_far(out, transient, target, start_iter):
    """An unfinished run as far as it got: strain, steps and wall time (from its log), mu* and its error over the
    window after `transient`, and the strain and steps that would bring the error to `target` at the same rate."""
    f = mu_from_strains(out, (transient,))[transient]
    data = series(out)
    strain, first_iter = float(data['strain'][-1]), int(data['iter'][0])
    steps = steps_done(data, start_iter)
    needed = transient + (strain - transient) * (f['err'] / target) ** 2
    wall = [float(l.split('(')[1].split()[0]) for l in open(out / 'log.txt') if l.startswith('strain ')]
    return {'finished': False, 'strain': strain, 'steps': steps, 'wall_s': wall[-1] if wall else None, 'mu_star': f['mean'],
            'err': f['err'], 'strain_needed': needed,
            'steps_needed': round(first_iter - start_iter + needed * (data['iter'][-1] - first_iter) / strain)}


def main(source, runs, out_dir, target, start_runs=True):
    runs, out_dir = Path(runs) / f'target{target:g}', Path(out_dir)
    point = {**POINT, 'target_error': target}
    cases = {'cold': {**point, 'transient_strain': COLD_TRANSIENT},
             'warm': {**point, 'transient_strain': WARM_TRANSIENT, 'start_from': str(Path(source).resolve())}}
    if start_runs:
        with ThreadPoolExecutor(2) as pool:
            done = dict(zip(cases, pool.map(lambda c: finished(runs / c, cases[c]), cases)))
    else:
        done = {c: json.loads((runs / c / 'summary.json').read_text()) if (runs / c / 'summary.json').exists() else None for c in cases}
    start_iter = {'cold': 0, 'warm': json.loads((Path(source) / 'summary.json').read_text())['steps']}
    result = {}
    for case, s in done.items():
        if s is None:
            if (runs / case / 'timeseries.csv').exists():
                result[case] = so_far(runs / case, cases[case]['transient_strain'], target, start_iter[case])
                print(case, 'not finished:', json.dumps(result[case]))
            else:
                print(f'{case}: did not start, see {runs / case}/log.txt')
            continue
        result[case] = {'mu_star': s['mu_star']['mean'], 'err': s['mu_star']['err'], 'reached': s['stopped_at_target'],
                        'strain': s['strain_reached'], 'steps': steps_done(series(runs / case), start_iter[case]),
                        'resumed': resumed(runs / case), 'cpu_s': s['cpu_time_s'], 'cpu_shear_s': s['cpu_time_shear_s'],
                        'mu_from_strain': {t0: f['mean'] for t0, f in mu_from_strains(runs / case, (0, 0.5, 1, 2, 4)).items()}}
        print(case, json.dumps(result[case]))
    if all(result.get(c, {}).get('finished', True) for c in cases) and len(result) == 2:
        # the same n, dt and shear rate in both: a step costs the same, so the ratio of steps is the ratio of times
        result['steps_ratio_cold_over_warm'] = result['cold']['steps'] / result['warm']['steps']
        print(f"time to mu* +- {target}: cold {result['cold']['steps']} steps, warm {result['warm']['steps']} steps, "
              f"ratio {result['steps_ratio_cold_over_warm']:.2f}")
        if not (result['cold']['resumed'] or result['warm']['resumed']):  # CPU seconds count every step only then
            result['cpu_ratio_cold_over_warm'] = result['cold']['cpu_s'] / result['warm']['cpu_s']
            print(f"  in CPU time: cold {result['cold']['cpu_s']:.0f} s, warm {result['warm']['cpu_s']:.0f} s, "
                  f"ratio {result['cpu_ratio_cold_over_warm']:.2f}")
    atomic_write_text(out_dir / f'time_to_answer_{target:g}.json', json.dumps({'point': point, 'source': str(source), **result}, indent=1))


if __name__ == '__main__':
    start = '--no-run' not in sys.argv
    args = [a for a in sys.argv[1:] if a != '--no-run']
    main(args[0], args[1] if len(args) > 1 else REPO / 'runs' / 'time_to_answer',
         args[2] if len(args) > 2 else REPO / 'results', float(args[3]) if len(args) > 3 else 0.005, start)
