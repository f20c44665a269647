"""make status: each run of a results tree as finished, failed, running (with the lock's holder), stopped where
the same command continues it, or new; from the files a scene leaves."""
import json

from campaign.status import status
from common.run_io import run_lock_holder, take_run_lock


def run_dir(root, name, series=None, **files):
    d = root / name
    d.mkdir(parents=True)
    (d / 'params.json').write_text(json.dumps({'I': 0.1}))
    if series is not None:
        (d / 'timeseries.csv').write_text('strain,mu_star\n' + ''.join(f'{s},0.4\n' for s in series))
    for f, content in files.items():
        (d / f.replace('_', '.')).write_text(json.dumps(content))
    return d


def test_status_tells_finished_failed_running_stopped_and_new_runs(tmp_path):
    run_dir(tmp_path, 'a_finished', [1, 2], summary_json={'mu_star': {}})
    run_dir(tmp_path, 'b_failed', [1], failed_json={'cause': 'overlap 0.102 d exceeds 0.1 d', 'where': 'strain 6.1'})
    running = run_dir(tmp_path, 'c_running', [0.5, 1.5], cost_json={'cpu_s': 7200})
    stopped = run_dir(tmp_path, 'd_stopped', [0.5, 1.5])
    (stopped / 'timeseries.csv').open('a').write('2.5,')  # a line torn by a kill
    run_dir(tmp_path, 'e_new')
    lock, holder = take_run_lock(running)
    assert holder is None and run_lock_holder(running).startswith('pid ')
    try:
        rows = {r['run'].rsplit('/', 1)[-1]: r for r in status(tmp_path)}
    finally:
        lock.close()
    assert [r['state'] for r in rows.values()] == ['finished', 'failed', 'running', 'stopped', 'new']
    assert rows['b_failed']['detail'] == 'overlap 0.102 d exceeds 0.1 d at strain 6.1'
    assert rows['c_running']['detail'].startswith('strain 1.5, pid ') and rows['c_running']['cpu_h'] == 2.0
    assert rows['d_stopped']['detail'].startswith('strain 1.5, last written 0 min ago')
    assert run_lock_holder(running) is None  # closed: released, and the reader found it free
    assert status(tmp_path)[2]['state'] == 'stopped'


def test_a_second_lock_on_a_held_directory_is_refused_naming_the_holder(tmp_path):
    lock, _ = take_run_lock(tmp_path)
    try:
        again, holder = take_run_lock(tmp_path, patience=0.1)
        assert again is None and holder == run_lock_holder(tmp_path) and holder.startswith('pid ')
    finally:
        lock.close()
    again, holder = take_run_lock(tmp_path, patience=0.1)
    assert holder is None
    again.close()
