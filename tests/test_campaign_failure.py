"""A point made to fail (kn/P = 40 at I = 1: overlaps beyond the 0.1 d guard within a tenth of a strain) in a
campaign with a healthy one: it stops with its cause, the step and the setting to change, leaves failed.json,
`make -k` goes on with the other point, and the progress line and the report list it."""
import json
import subprocess

from conftest import REPO


def test_a_blow_up_leaves_failed_json_and_the_campaign_goes_on_and_lists_it(tmp_path):
    args = ['make', '-k', '-j', '1', '--no-print-directory', 'shear', f'RESULTS={tmp_path}', 'REUSE=', 'N=64',
            'SHEAR_POINTS=40:0:1 1e4:0:0.2', 'STRAIN=1', 'TRANSIENT=0.5', 'TOL_REL=0', 'TOL_ABS=0']
    proc = subprocess.run(args, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode != 0  # the failed point fails the make, at its end, after the others ran
    assert '1 point(s) failed' in proc.stderr, proc.stderr[-2000:]
    failed = next(tmp_path.rglob('I1_eta0/failed.json'))
    f = json.loads(failed.read_text())
    assert f['cause'].startswith('overlap') and f['setting'].startswith('raise kappa') and f['iter'] > 0
    assert not (failed.parent / 'summary.json').exists()
    assert next(tmp_path.rglob('I0.2_eta0/summary.json')).exists()
    assert 'run failed' in proc.stdout and 'ERROR: unstable run at strain' in proc.stdout  # the log's last lines
    assert '1 failed' in proc.stdout and 'overlap' in proc.stdout  # the progress line
    assert proc.stdout.count('  failed: ') == 1  # listed with its cause once, on the campaign's last line
    report = tmp_path / 'report.md'
    shear = next(tmp_path.glob('shear_*'))
    subprocess.run(['/usr/bin/python3', '-m', 'analysis.report', '--results', str(tmp_path), '--shear', str(shear),
                    '--out', str(report)], cwd=REPO, check=True, capture_output=True, timeout=300)
    text = report.read_text()
    assert '## Failed runs' in text and 'I1_eta0' in text and f['setting'] in text
    assert 'failed runs (1)' in text  # its CPU counts in the campaign's cost


def test_a_known_failure_is_not_run_again_and_the_law_is_made_from_the_other_points(tmp_path):
    """The same campaign twice: the second time the failed point is skipped (its failed.json stands) and the law
    is made from the healthy point in the same make; RETRY_FAILED=1 runs it again."""
    common = [f'RESULTS={tmp_path}', 'REUSE=', 'N=64', 'SHEAR_POINTS=40:0:1 1e4:0:0.2', 'STRAIN=1', 'TRANSIENT=0.5',
              'TOL_REL=0', 'TOL_ABS=0']
    make = ['make', '-k', '-j', '1', '--no-print-directory']
    first = subprocess.run(make + ['law'] + common, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0 and 'run failed' in first.stdout, first.stdout[-2000:] + first.stderr[-2000:]
    law = json.loads((tmp_path / 'law.json').read_text())
    assert law['runs'] == 1, law  # made in the same make, from the healthy point alone
    log = next(tmp_path.rglob('I1_eta0.log'))
    before = log.read_text()
    again = subprocess.run(make + ['shear'] + common, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert 'known failure, not run again' in again.stdout and log.read_text() == before
    assert again.returncode != 0 and '1 point(s) failed' in again.stderr  # still said, and still failing the make
    retried = subprocess.run(make + ['shear', 'RETRY_FAILED=1'] + common, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert 'known failure' not in retried.stdout and len(log.read_text()) > len(before)
