"""The report's grid table (analysis.report.grid_section): every point the campaign must cover is shown, with its
μ* and flags, as failed, or as not run, so that no point of the grid is dropped silently (issue 15)."""
import json

from analysis.report import grid_section


def failed_run(root, kappa, eta, I):
    """A failed run's marker, its point in the params.json beside it, as a scene leaves them."""
    run = root / f'k{kappa:g}' / f'I{I:g}_eta{eta:g}'
    run.mkdir(parents=True)
    (run / 'params.json').write_text(json.dumps({'kappa': kappa, 'eta': eta, 'I': I}))
    (run / 'failed.json').write_text(json.dumps({'cause': 'overlap'}))
    return run / 'failed.json'


def test_grid_shows_each_point_as_run_banded_failed_or_not_run(tmp_path):
    rows = [{'kappa': 1e4, 'eta': 0.0, 'I': 0.1, 'mu': 0.3957, 'homogeneous': 1, 'steady': 1},
            {'kappa': 1e4, 'eta': 50.0, 'I': 0.05, 'mu': 1.9445, 'homogeneous': 0, 'steady': 1},
            {'kappa': 1e5, 'eta': 50.0, 'I': 0.05, 'mu': 1.0, 'homogeneous': 1, 'steady': 1}]  # another stiffness
    failed = [failed_run(tmp_path, 1e4, 50.0, 0.2)]
    lines = grid_section(rows, failed, {1e4: ((0, 50), (0.05, 0.1, 0.2), {(e, i) for e in (0.0, 50.0) for i in (0.05, 0.1, 0.2)})})
    assert '| 0 | – | 0.396 | – |' in lines
    assert '| 50 | 1.944 b | – | failed |' in lines
    assert lines[-2] == ('3 of 6 points run; not yet: κ = 10000, η = 0, I = 0.05; κ = 10000, η = 0, I = 0.2; '
                         'κ = 10000, η = 50, I = 0.1.')


def test_a_finished_grid_says_so_and_marks_an_unsteady_point():
    rows = [{'kappa': 1e5, 'eta': 10.0, 'I': 0.025, 'mu': 0.41, 'homogeneous': 1, 'steady': 0}]
    lines = grid_section(rows, [], {1e5: ((10,), (0.025,), {(10.0, 0.025)})})
    assert '| 10 | 0.410 s |' in lines and lines[-2] == '1 of 1 points run.'


def test_make_campaign_runs_the_points_of_campaign_grid_in_its_order():
    """The Makefile's points are campaign.grid's, the one place they are written, and the report's table holds each."""
    import subprocess
    from campaign.grid import points, tables
    from conftest import REPO
    out = subprocess.run(['make', '-s', '-C', str(REPO), '--eval', 'show-points: ; @echo $(CAMPAIGN_POINTS)', 'show-points'],
                         capture_output=True, text=True, check=True).stdout
    assert out.split() == [':'.join(p) for p in points()] and len(points()) > 40
    in_tables = {(k, e, i) for k, (_, _, pts) in tables().items() for e, i in pts}
    assert in_tables == {tuple(float(x) for x in p) for p in points()}


def test_a_point_outside_a_kappas_grid_is_blank_not_missing():
    rows = [{'kappa': 1e6, 'eta': 10.0, 'I': 0.1, 'mu': 0.45, 'homogeneous': 1, 'steady': 1}]
    lines = grid_section(rows, [], {1e6: ((0, 10), (0.1, 0.2), {(10.0, 0.1), (0.0, 0.2)})})
    assert '| 0 |  | – |' in lines and '| 10 | 0.450 |  |' in lines and lines[-2].startswith('1 of 2 points run')


def test_failed_table_puts_the_overlaps_band_and_kinetic_energy_before_the_failure(tmp_path):
    """A cohesive contact at rest sits at h = 4 Nc/kn = 4 eta/kappa d; the failed-runs table sets the run's mean and
    typical largest overlap beside it, with the banding index of its last strain unit and the rise of its kinetic
    energy (numbers from series written as a scene writes them, gzipped as collected)."""
    import gzip
    import numpy as np
    from analysis.report import failed_section
    from common.homogeneity import banding_index
    runs = tmp_path / 'shear'
    marker = failed_run(runs, 1e4, 70.0, 0.3)
    ke = [1.0] * 18 + [3.0, 5.0]  # the last tenth at 4x the median
    rows = ['strain,mean_overlap,max_overlap,kinetic_energy'] + [f'{0.1 * k},0.028,{0.05 + 0.001 * k},{e}' for k, e in enumerate(ke)]
    (marker.parent / 'timeseries.csv.gz').write_bytes(gzip.compress(('\n'.join(rows) + '\n').encode()))
    y = (np.arange(8) + 0.5) / 8
    step = np.where(y < 0.5, 0.0, 1.0)  # all the shear in one band: index 1
    prof = ['strain,' + ','.join(f'layer{k}' for k in range(8))]
    prof += [f'{0.1 * k},' + ','.join(f'{u:g}' for u in step) for k in range(20)]
    (marker.parent / 'velocity_profiles.csv.gz').write_bytes(gzip.compress(('\n'.join(prof) + '\n').encode()))
    early = failed_run(runs, 1e3, 10.0, 0.1)  # failed before its first record
    (early.parent / 'timeseries.csv').write_text('strain,mean_overlap,max_overlap,kinetic_energy\n')
    lines = failed_section([runs])
    line = next(l for l in lines if 'I0.3_eta70' in l)
    band = banding_index(y, step)  # 0.99 with 8 layers; the noise (the halves' difference) is zero
    assert band > 0.95 and line.endswith(f'| 0.0280 | 0.0595 | 0.0280 | {band:.2f} | 4.0 |'), line
    line = next(l for l in lines if 'I0.1_eta10' in l)
    assert line.endswith('| – | – | 0.0400 | – | – |'), line
