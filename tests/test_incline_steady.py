"""A steady cohesionless flow down the incline on a small layer (H = 10 d, L = 20 d, kn/P_base = 1e3) over 300
time units: steadiness, the stress balance, tan theta, Bagnold; and the surface plug that cohesion makes."""
import pytest

from test_incline import run_incline

pytestmark = pytest.mark.slow


@pytest.fixture(scope='module')
def steady_flow(tmp_path_factory):
    return run_incline(tmp_path_factory.mktemp('incline') / 'steady', theta=21, duration=300, transient=150)


def test_steady_flow_is_reported_steady(steady_flow):
    assert steady_flow[0]['flowed'] and steady_flow[0]['regime'] == 'steady'


def test_layer_stresses_balance_the_momentum_of_the_grains_above(steady_flow):
    summary, _ = steady_flow
    # exact time averages of the layer stress against weight and momentum change above each plane;
    # measured: normal 0.996, shear 0.997 (the weight above is sampled every 0.5 time units)
    assert summary['bulk_momentum_balance']['normal'] == pytest.approx(1.0, abs=0.01)
    assert summary['bulk_momentum_balance']['shear'] == pytest.approx(1.0, abs=0.01)


def test_steady_flow_stress_is_hydrostatic_and_bulk_friction_is_tan_theta(steady_flow):
    summary, _ = steady_flow
    assert abs(summary['bulk_unsteadiness']) < 0.01  # the flow neither gains nor loses momentum: steady
    assert summary['bulk_pressure_over_hydrostatic'] == pytest.approx(1.0, abs=0.015)
    # measured: +0.02 %; the statistical error of mu* (block averaging) is printed
    print(f"bulk mu* / tan(theta) - 1 = {summary['bulk_mu_star'] / summary['tan_theta'] - 1:+.4f} "
          f"(error {summary['bulk_mu_star_err'] / summary['tan_theta']:.4f})")
    assert summary['bulk_mu_star'] == pytest.approx(summary['tan_theta'], rel=0.02)


def test_cohesionless_inertial_number_is_uniform_in_bulk_bagnold(steady_flow):
    summary, _ = steady_flow
    assert summary['bulk_I_std'] < 0.1 * summary['bulk_I_mean']
    print(f"Bagnold exponent fitted on H = 10: {summary['bagnold_exponent']:.3f} (theory 1.5)")
    assert 1.0 < summary['bagnold_exponent'] < 2.0


def test_cohesion_makes_a_surface_plug_and_breaks_bagnold_scaling(tmp_path, steady_flow):
    # H = 20, Bo_g = 50 at 34 degrees: eta grows from ~3 at the base to >20 near the surface. (At H = 15 the
    # top layers' shear rate sat at 8-12 % of the base's in two realisations: on the 10 % edge of the plug
    # rule. At H = 20 it is 3-5 %: a 6 d plug, measured.)
    summary, prof = run_incline(tmp_path / 'plug', H=20, Bo=50, theta=34, duration=300, transient=150)
    assert summary['flowed'] and summary['regime'] == 'steady'
    print(f"plug thickness: {summary['plug_thickness']:.1f} d at Bo_g = 50 (Bo_g = 0: {steady_flow[0]['plug_thickness']:.1f} d)")
    assert steady_flow[0]['plug_thickness'] == 0.0
    assert summary['plug_thickness'] >= 2.0
    # I is no longer uniform: it falls toward the surface (paper, Fig. 3), unlike the cohesionless flow
    mask = (prof['y'] > 3) & (prof['y'] < summary['surface'] - 3)
    I = prof['I'][mask]
    assert I[-1] < 0.5 * I[0]
    assert summary['bulk_mu_star'] == pytest.approx(summary['tan_theta'], rel=0.02)
