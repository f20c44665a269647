"""The campaign's wall time on C cores, on paper (campaign.cluster_estimate): the scheduling rules."""
import json

import pytest

from campaign.cluster_estimate import makespan, replica_time, run_costs

H = 3600.0


def test_more_runs_than_cores_are_scheduled_longest_first():
    runs = [('a', 0, 0, 3 * H, 10, None), ('b', 0, 0, 2 * H, 10, None), ('c', 0, 0, 2 * H, 10, None), ('d', 0, 0, 1 * H, 10, None)]
    wall, replicas = makespan(runs, 2, 2.0)
    assert wall == pytest.approx(4 * H)  # {3 + 1, 2 + 2}
    assert replicas == [1, 1, 1, 1]


def test_spare_cores_split_the_slowest_points_averaging_not_their_transient():
    runs = [('slow', 60, 0.1 * H, 0.9 * H, 10.0, None), ('fast', 0, 0, 0.2 * H, 10.0, None)]
    wall, replicas = makespan(runs, 5, 2.0)
    assert replicas == [4, 1]  # 5 cores: four replicas of the slow point, one of the fast
    assert wall == pytest.approx(60 + 0.1 * H + 0.9 * H / 4)


def test_a_replica_never_averages_less_than_the_minimum_strain():
    run = ('p', 0, 0.0, 1.0 * H, 6.0, None)
    assert replica_time(run, 10, 2.0) == pytest.approx(H / 3)


def test_costs_are_read_from_a_run_directory(tmp_path):
    d = tmp_path / 'shear' / 'k1e4' / 'I0.1_eta0'
    d.mkdir(parents=True)
    (d / 'summary.json').write_text(json.dumps({'shear_steps': 10, 'cpu_time_s': 100.0, 'cpu_time_shear_s': 90.0,
                                                'steady_window': {'from_strain': 2.0}, 'strain_reached': 8.0,
                                                'params': {'kappa': 1e4, 'eta': 0.0, 'I': 0.1}}))
    (d / 'cost.json').write_text(json.dumps({'cpu_s': 200.0}))  # two sessions: the split scales with the total
    [(name, setup, transient, averaging, strain, point)] = run_costs(tmp_path)
    assert name == 'shear/k1e4/I0.1_eta0' and point == (1e4, 0.0, 0.1)
    assert (setup, transient, averaging, strain) == pytest.approx((20.0, 45.0, 135.0, 6.0))


def test_points_not_run_are_projected_as_one_over_I_dt():
    from campaign.cluster_estimate import projected
    runs = [('shear/k1e4/I0.1_eta0', 10.0, 100.0, 300.0, 6.0, (1e4, 0.0, 0.1))]  # 50 s per strain; 2 strain of transient
    [(name, setup, transient, averaging, strain, point)] = projected(runs, [(1e4, 0.0, 0.1), (1e6, 10.0, 0.01)])
    assert point == (1e6, 10.0, 0.01)
    assert name == 'projected k1e+06/I0.01_eta10'
    # 10x the steps per strain from I, 10x from dt ~ kappa^-1/2: 5000 s per strain
    assert (setup, transient, averaging, strain) == pytest.approx((100.0, 2 * 5000.0, 6 * 5000.0, 6.0))
