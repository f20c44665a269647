"""campaign.supersede: a rerun under the averaging rule retires its old run, with one comparison row each."""
import csv
import json

from campaign.supersede import supersede


def write_run(root, point, mu, err, reached, start, cpu_s=None):
    run = root / point
    run.mkdir(parents=True)
    (run / 'summary.json').write_text(json.dumps({'mu_star': {'mean': mu, 'err': err}, 'strain_reached': reached,
                                                  'steady_window': {'from_strain': start}}))
    if cpu_s is not None:
        (run / 'cost.json').write_text(json.dumps({'cpu_s': cpu_s}))
    (root / (point + '.log')).write_text('log\n')


def test_a_rerun_retires_its_old_run_with_the_z_of_the_change(tmp_path):
    old, new, table = tmp_path / 'from1', tmp_path / 'from1_win10', tmp_path / 'reruns.csv'
    write_run(old, 'k1e6/I0.1_eta10', 0.4513, 0.0033, 7.0, 1.2)
    write_run(old, 'k1e6/I0.025_eta70', 0.43, 0.004, 9.0, 1.0)  # not rerun yet: stays
    write_run(new, 'k1e6/I0.1_eta10', 0.4518, 0.0027, 22.0, 11.5, cpu_s=468.0)
    done = supersede(old, new, table)
    assert [p for p, _ in done] == ['k1e6/I0.1_eta10']
    rows = list(csv.DictReader(open(table, newline='')))
    assert rows == [{'kappa': '1e6', 'eta': '10', 'I': '0.1', 'mu_old': '0.4513', 'err_old': '0.0033', 'window_old': '5.8',
                     'mu_new': '0.4518', 'err_new': '0.0027', 'window_new': '10.5', 'z': '+0.12', 'cpu_h_new': '0.13'}]
    assert table.read_bytes().endswith(b'\r\n')
    assert not (old / 'k1e6/I0.1_eta10').exists() and not (old / 'k1e6/I0.1_eta10.log').exists()
    assert (old / 'k1e6/I0.025_eta70/summary.json').exists() and (new / 'k1e6/I0.1_eta10/summary.json').exists()
    assert supersede(old, new, table) == [] and len(list(csv.DictReader(open(table, newline='')))) == 1  # once only
