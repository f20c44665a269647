"""The committed law, figures and report are what the code makes of the committed runs: `make outputs` on a copy of
results/campaign gives the same bytes (paths aside). A change to the analysis, or a run collected, without
`make outputs RESULTS=results/campaign` after it fails here."""
import shutil
import subprocess

import pytest

from conftest import REPO

COMMITTED = REPO / 'results' / 'campaign'
TEXT = ['law.json', 'law.csv', 'points.csv', 'collapse.json', 'rigid_limit.json', 'incline_prediction.json', 'report.md']


@pytest.mark.skipif(not (COMMITTED / 'law.json').exists(), reason='no committed campaign')
def test_committed_law_figures_and_report_are_what_make_outputs_makes_of_the_committed_runs(tmp_path):
    copy = tmp_path / 'results' / 'campaign'
    shutil.copytree(COMMITTED, copy, ignore=shutil.ignore_patterns('.done'))
    proc = subprocess.run(['make', '--no-print-directory', 'outputs', f'RESULTS={copy}'], cwd=REPO, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    stale = [name for name in TEXT
             if (copy / name).read_text().replace(f'{tmp_path}/', '') != (COMMITTED / name).read_text()]
    figures = sorted(p.relative_to(COMMITTED) for p in (COMMITTED / 'figures').glob('*.png'))
    assert figures, 'no committed figures'
    stale += [str(f) for f in figures if (copy / f).read_bytes() != (COMMITTED / f).read_bytes()]
    assert not stale, f'stale (run `make outputs RESULTS=results/campaign` and commit): {stale}'
