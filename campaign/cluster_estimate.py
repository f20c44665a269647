"""Wall time of a campaign on C cores, on paper, from the measured cost of its finished runs.

    python3 -m campaign.cluster_estimate RUNS_DIR [RUNS_DIR ...] [--cores 2 64 512] [--min-steady-strain 2]
                                         [--project KAPPA:ETA:I ...]   (points not yet run, projected)

Each plane-shear run's CPU time splits into the set-up (packing and compression), the transient (up to
the steady window's start) and the averaging (the rest). k seed replicas of a point, each run to the
target error times sqrt(k), each cost set-up + transient + averaging / k (the error falls as one over the
square root of the averaged strain), but no replica averages less than --min-steady-strain (the block
error needs its blocks). An incline run is one trajectory: it cannot be split. Cores are handed out as a
scheduler would: while there are more runs than cores, longest first onto the least loaded core (LPT);
the cores left over go, one replica at a time, to the point that is then the slowest.
"""
import argparse
import heapq
import json
from pathlib import Path


def run_costs(root):
    """[(name, setup_s, transient_s, averaging_s, averaging_strain, point)] of every finished run under root;
    point: (kappa, eta, I) of a shear run, from its parameters. An incline run has only a set-up cost (the
    whole run), no averaging to split and no point."""
    out = []
    for p in sorted(Path(root).rglob('summary.json')):
        s = json.loads(p.read_text())
        cost = p.parent / 'cost.json'
        total = json.loads(cost.read_text())['cpu_s'] if cost.exists() else s.get('cpu_time_s', s.get('wall_time_s', 0))
        name = str(p.parent.relative_to(root))
        if 'shear_steps' not in s:  # an incline run
            out.append((name, total, 0.0, 0.0, 0.0, None))
            continue
        shear = s.get('cpu_time_shear_s', total) * total / max(s.get('cpu_time_s', total), 1e-9)
        start, end = s['steady_window']['from_strain'], s['strain_reached']
        transient = shear * start / end
        p_ = s['params']
        out.append((name, total - shear, transient, shear - transient, end - start, (p_['kappa'], p_['eta'], p_['I'])))
    return out


def projected(runs, points):
    """Runs for the points (kappa, eta, I) not among `runs`, their costs projected from the measured shear
    runs: the CPU time per strain unit scales as 1 / (I dt) and the set-up's as 1 / dt, with dt ~ kappa^-1/2;
    the transient and averaging strains are the medians of the measured ones."""
    from statistics import median
    measured = [(r[5], r) for r in runs if r[5] and r[4] > 0]
    if not measured:
        raise SystemExit('cluster_estimate: --project needs finished shear runs to scale from')
    per_strain = median(r[3] / r[4] * I / kappa ** 0.5 for (kappa, _, I), r in measured)  # at I = 1, kappa = 1
    setup = median(r[1] / kappa ** 0.5 for (kappa, _, _), r in measured)
    averaging = median(r[4] for _, r in measured)
    transient = median(r[2] / r[3] * r[4] for _, r in measured)  # strain: the cost is linear in it
    done = {pt for pt, _ in measured}
    return [(f'projected k{kappa:g}/I{I:g}_eta{eta:g}', setup * kappa ** 0.5, per_strain * kappa ** 0.5 / I * transient,
             per_strain * kappa ** 0.5 / I * averaging, averaging, (kappa, eta, I))
            for kappa, eta, I in points if (kappa, eta, I) not in done]


def replica_time(run, k, min_strain):
    _, setup, transient, averaging, strain, _ = run
    k = min(k, max(1, int(strain // min_strain)))
    return setup + transient + averaging / k


def makespan(runs, cores, min_strain):
    """(wall time in s, replicas per run) on `cores` cores."""
    replicas = [1] * len(runs)
    if len(runs) > cores:  # LPT: longest first onto the least loaded core
        loads = [0.0] * cores
        for t in sorted((replica_time(r, 1, min_strain) for r in runs), reverse=True):
            heapq.heappush(loads, heapq.heappop(loads) + t)
        return max(loads), replicas
    spare = cores - len(runs)
    while spare > 0:
        times = [replica_time(r, k, min_strain) for r, k in zip(runs, replicas)]
        slowest = max(range(len(runs)), key=times.__getitem__)
        if replica_time(runs[slowest], replicas[slowest] + 1, min_strain) >= times[slowest]:
            break  # the slowest cannot be split further
        replicas[slowest] += 1
        spare -= 1
    return max(replica_time(r, k, min_strain) for r, k in zip(runs, replicas)), replicas


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('roots', nargs='+')
    ap.add_argument('--cores', type=int, nargs='+', default=[2, 64, 512])
    ap.add_argument('--min-steady-strain', type=float, default=2.0)
    ap.add_argument('--project', nargs='+', metavar='KAPPA:ETA:I',
                    help='points of a campaign (as the Makefile\'s SHEAR_POINTS): those not finished are added with '
                         'costs projected from the finished ones')
    ap.add_argument('--json')
    a = ap.parse_args(argv)
    runs = [r for root in a.roots for r in run_costs(root)]
    if not runs:
        raise SystemExit(f'cluster_estimate: no finished run under {a.roots}')
    if a.project:
        extra = projected(runs, [tuple(float(v) for v in p.split(':')) for p in a.project])
        print(f'{len(runs)} runs measured, {len(extra)} projected')
        runs += extra
    total = sum(r[1] + r[2] + r[3] for r in runs)
    slow = sorted(runs, key=lambda r: -(r[1] + r[2] + r[3]))[:5]
    print(f'{len(runs)} runs, {total / 3600:.2f} core-hours in all; the slowest:')
    for r in slow:
        print(f'  {r[0]}: {(r[1] + r[2] + r[3]) / 3600:.2f} h (set-up {r[1] / 60:.1f} min, transient {r[2] / 60:.1f} min, '
              f'averaging {r[3] / 60:.1f} min over {r[4]:.0f} strain)')
    rows = []
    for c in a.cores:
        wall, replicas = makespan(runs, c, a.min_steady_strain)
        rows.append({'cores': c, 'wall_h': wall / 3600, 'max_replicas': max(replicas),
                     'efficiency': total / (c * wall)})
        print(f'{c:5d} cores: {wall / 3600:6.2f} h wall, up to {max(replicas)} replicas per point, '
              f'efficiency {total / (c * wall):.2f}')
    if a.json:
        Path(a.json).write_text(json.dumps({'runs': len(runs), 'core_hours': total / 3600, 'by_cores': rows}, indent=1))


if __name__ == '__main__':
    main()
