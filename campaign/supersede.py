"""Retire the old runs that a rerun under the averaging rule replaces: for each run of OLD with a finished counterpart
(the same k*/I*_eta* path) in NEW, a row old against new in CSV, then the old run and its log removed (the commit
keeps them in history). Run it after collecting; `git add -A` then records both.

    python3 -m campaign.supersede OLD_DIR NEW_DIR CSV
"""
import argparse
import csv
import json
import math
import shutil
import sys
from pathlib import Path

COLUMNS = ['kappa', 'eta', 'I', 'mu_old', 'err_old', 'window_old', 'mu_new', 'err_new', 'window_new', 'z', 'cpu_h_new']


def measured(summary):
    """mu*, its error and the averaged strain (strain reached less the steady window's start) of a run's summary."""
    m = summary['mu_star']
    return m['mean'], m['err'], summary['strain_reached'] - summary['steady_window']['from_strain']


def comparison(point, old, new, cpu_s):
    """One CSV row: the point (k1e6/I0.1_eta10), the two summaries, the rerun's CPU seconds."""
    kappa = point.parts[0][1:]
    I, eta = point.parts[1][1:].split('_eta')
    (mo, eo, wo), (mn, en, wn) = measured(old), measured(new)
    return {'kappa': kappa, 'eta': eta, 'I': I, 'mu_old': f'{mo:.4f}', 'err_old': f'{eo:.4f}', 'window_old': f'{wo:.1f}',
            'mu_new': f'{mn:.4f}', 'err_new': f'{en:.4f}', 'window_new': f'{wn:.1f}',
            'z': f'{(mn - mo) / math.hypot(eo, en):+.2f}', 'cpu_h_new': f'{cpu_s / 3600:.2f}'}


def supersede(old_dir, new_dir, csv_path):
    """Rows appended to csv_path (its header written if new) and old runs removed; returns the points superseded."""
    old_dir, new_dir, csv_path = Path(old_dir), Path(new_dir), Path(csv_path)
    done = []
    for summary in sorted(old_dir.glob('k*/I*_eta*/summary.json')):
        point = summary.parent.relative_to(old_dir)
        rerun = new_dir / point
        if not (rerun / 'summary.json').exists():
            continue
        new = json.loads((rerun / 'summary.json').read_text())
        cost = rerun / 'cost.json'
        cpu = json.loads(cost.read_text())['cpu_s'] if cost.exists() else new.get('cpu_time_total_s', float('nan'))
        row = comparison(point, json.loads(summary.read_text()), new, cpu)
        fresh = not csv_path.exists()
        with open(csv_path, 'a', newline='') as f:  # the csv module's \r\n, as the file has
            w = csv.DictWriter(f, COLUMNS)
            if fresh:
                w.writeheader()
            w.writerow(row)
        shutil.rmtree(summary.parent)  # after its row is written: a failure in between keeps the old run
        log = summary.parent.with_name(summary.parent.name + '.log')
        if log.exists():
            log.unlink()
        done.append((str(point), row))
    return done


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('old', help='the runs before the rule (e.g. results/campaign/shear_..._from1)')
    ap.add_argument('new', help='the runs under the rule (e.g. results/campaign/shear_..._from1_win10)')
    ap.add_argument('csv', help='the comparison table (e.g. results/campaign/reruns_under_averaging_rule.csv)')
    args = ap.parse_args(argv)
    for name in (args.old, args.new):
        if not Path(name).is_dir():
            print(f'ERROR: supersede: {name} is not a directory', file=sys.stderr)
            return 2
    for point, row in supersede(args.old, args.new, args.csv):
        print(f"superseded {point}: {row['mu_old']} -> {row['mu_new']} (z = {row['z']})")
    return 0


if __name__ == '__main__':
    sys.exit(main())
