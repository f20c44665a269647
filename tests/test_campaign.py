"""`make quick`: the whole campaign path end to end (runs, law, figures, report), small and short, and
its resumability."""
import csv
import json
import os
import re
import subprocess

import pytest

from conftest import REPO

pytestmark = pytest.mark.slow  # the long tier (make test-all)

FIGURES = ['fig2a_mu_of_I', 'fig2b_law_params', 'fig2cf_mu_of_eta', 'fig3_incline', 'nu_z_of_I']
# the cohesionless law measured at n = 1000, strain 10 from 4, I = 0.025-0.2, kinetic stress about the centre
# of mass (results/campaign_n1000/law.csv)
MU_S_N1000, MU_S_N1000_ERR = 0.2817, 0.0027


def make_quick(results):
    proc = subprocess.run(['make', '-j', '2', '--no-print-directory', 'quick', f'QUICK_RESULTS={results}'], cwd=REPO,
                          capture_output=True, text=True, timeout=1800, env=dict(os.environ, OMP_NUM_THREADS='1'))
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


@pytest.fixture(scope='module')
def quick(tmp_path_factory):
    results = tmp_path_factory.mktemp('quick')
    return results, make_quick(results)


def summaries(results):
    return {p: p.stat().st_mtime_ns for p in results.rglob('summary.json')}


def test_quick_campaign_writes_law_table_figures_and_report(quick):
    results, out = quick
    assert 'runs done' in out  # the campaign progress line
    law = {float(r['eta']): r for r in csv.DictReader(open(results / 'law.csv'))}
    assert set(law) == {0.0, 30.0}
    for name in FIGURES:
        for ext in ('png', 'pdf'):
            assert (results / 'figures' / f'{name}.{ext}').stat().st_size > 1000, name
    report = (results / 'report.md').read_text()
    assert '| 0 |' in report and 'μs*' in report and 'Incline' in report
    for name in FIGURES:
        assert f'figures/{name}.png' in report
    doc = json.loads((results / 'law.json').read_text())
    assert doc['runs'] == 6 and 'steady_rule' in doc
    # the ramp at two rates: its stopping angles side by side, the change between them
    rows = re.findall(r'^\| 0 \| (0\.[12]) \| ([0-9.]+)° \| [0-9.]+ \| ([+-][0-9.]+°|–) \|$', report, re.M)
    assert [r[0] for r in rows] == ['0.2', '0.1'], rows
    assert abs(float(rows[0][2][:-1]) - (float(rows[1][1]) - float(rows[0][1]))) <= 0.011, rows
    # the cost section's total is every run's CPU over all its sessions (cost.json), shear and incline
    cpu_h = sum(json.loads(p.read_text())['cpu_s'] for p in results.rglob('cost.json')) / 3600
    total = float(re.search(r'Total: ([0-9.]+) core-hours', report).group(1))
    assert abs(total - cpu_h) <= 0.006, (total, cpu_h)


def test_quick_cohesionless_law_agrees_with_the_n1000_campaign_and_cohesion_raises_friction(quick):
    results, _ = quick
    law = {float(r['eta']): {k: float(v) for k, v in r.items()} for r in csv.DictReader(open(results / 'law.csv'))}
    mu_s, err = law[0]['mu_s'], law[0]['mu_s_err']
    # n = 200 over 3 strain units: agreement within 3 combined standard errors
    assert abs(mu_s - MU_S_N1000) < 3 * (err ** 2 + MU_S_N1000_ERR ** 2) ** 0.5, (mu_s, err)
    # cohesion raises friction, at each rate (not through the fit's intercept: at n = 200 a point may band and leave
    # eta = 30 two points, whose extrapolation to I = 0 carried an error of 0.5 in one realization)
    points = {(float(r['eta']), float(r['I'])): r for r in csv.DictReader(open(results / 'points.csv')) if r['steady'] == '1'}
    rates = sorted(I for eta, I in points if eta == 30 and (0, I) in points)
    assert len(rates) >= 2, sorted(points)
    for I in rates:
        c, d = points[30, I], points[0, I]
        assert float(c['mu']) > float(d['mu']) + 3 * (float(c['mu_err']) ** 2 + float(d['mu_err']) ** 2) ** 0.5, (I, c['mu'], d['mu'])
    assert law[30]['nu_max'] < law[0]['nu_max'] - 0.05  # cohesion loosens the packing


def test_rerun_keeps_finished_runs_and_redoes_only_an_unfinished_one(quick):
    results, _ = quick
    before = summaries(results)
    assert len(before) == 10  # 6 shear points, 2 steady incline runs, 2 ramps (two rates)
    out = make_quick(results)
    assert 'bin/yade' not in out and summaries(results) == before  # nothing recomputed
    # a run interrupted after its last checkpoint: no summary. Only it is run again, and the law is remade.
    unfinished = next(p for p in before if 'I0.1_eta30' in str(p))
    unfinished.unlink()
    law_mtime = (results / 'law.json').stat().st_mtime_ns
    out = make_quick(results)
    after = summaries(results)
    assert out.count('plane_shear.py') == 1 and 'I=0.1 eta=30' in out
    assert {p: t for p, t in after.items() if p != unfinished} == {p: t for p, t in before.items() if p != unfinished}
    assert unfinished.exists() and (results / 'law.json').stat().st_mtime_ns > law_mtime
