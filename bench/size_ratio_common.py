# What bench/size_ratio.py (YADE) and bench/size_ratio_lammps.py (LAMMPS) share: their arguments, the alternation of
# the two sizes and the RESULT line. Plain Python: both YADE's interpreter and the LAMMPS wheel's import it.
import statistics
import time

DEFAULTS = [1000, 16000, 8, 1000, 3000]  # N_SMALL N_LARGE SEGMENTS STEPS WARM


def parse(args, tool):
    """N_SMALL N_LARGE SEGMENTS STEPS WARM from the command line's integers (defaults for those left out)."""
    values = [int(a) for a in args]
    n_small, n_large, segments, steps, warm = values + DEFAULTS[len(values):]
    for name, value, ok, allowed in (('N_SMALL', n_small, n_small >= 2, '>= 2'), ('N_LARGE', n_large, n_large > n_small, f'> N_SMALL = {n_small}'),
                                     ('SEGMENTS', segments, segments >= 1, '>= 1'), ('STEPS', steps, steps >= 1, '>= 1'),
                                     ('WARM', warm, warm >= 0, '>= 0')):
        if not ok:
            raise SystemExit(f'{tool}: {name} = {value}: allowed {allowed}')
    return n_small, n_large, segments, steps, warm


def alternate(run, n_small, n_large, segments, steps, first=0):
    """SEGMENTS pairs of runs, one per size, of N_LARGE * STEPS disk-steps each, the first of each pair alternating
    (the small size first in pair k when k + first is even); run(n, steps) runs that size's cell. Returns ns per
    disk-step (process CPU time) per size, and prints each run."""
    ns = {n_small: [], n_large: []}
    for s in range(segments):
        for n in ((n_small, n_large) if (s + first) % 2 == 0 else (n_large, n_small)):
            count = steps * n_large // n  # the same disk-steps for both
            t0 = time.process_time()
            run(n, count)
            ns[n].append(1e9 * (time.process_time() - t0) / (n * count))
            print(f'n={n} steps={count} ns_per_disk_step={ns[n][-1]:.2f}', flush=True)
    return ns


def result_line(engine, ns, n_small, n_large, segments):
    ratios = [a / b for a, b in zip(ns[n_large], ns[n_small])]
    return (f'RESULT engine={engine} n_small={n_small} n_large={n_large} segments={segments} large_over_small={statistics.median(ratios):.3f} '
            f'range={min(ratios):.3f}-{max(ratios):.3f} ns_small={statistics.median(ns[n_small]):.2f} ns_large={statistics.median(ns[n_large]):.2f}')
