"""Constitutive laws: tension only, continuity at the toe, rate dependence, bushing, articulation."""
import numpy as np
import pytest

from spine_model.laws import tissue as laws

K, TOE, TAU = 50e3, 1.0e-3, 0.005


def test_ligament_is_tension_only():
    assert laws.ligament_elastic_force(-1e-3, K, TOE) == 0.0
    assert laws.ligament_elastic_force(0.0, K, TOE) == 0.0
    # a slack ligament stays force-free however fast it moves
    assert laws.ligament_force(-1e-4, 10.0, K, TOE, TAU) == 0.0
    # a fast-shortening taut ligament unloads to zero, it never pushes
    assert laws.ligament_force(0.2e-3, -100.0, K, TOE, TAU) == 0.0


def test_ligament_toe_is_continuous_in_force_and_slope():
    eps = 1e-9
    below = laws.ligament_elastic_force(TOE - eps, K, TOE)
    above = laws.ligament_elastic_force(TOE + eps, K, TOE)
    assert above == pytest.approx(below, abs=3 * K * eps)  # no jump: only the slope times 2 eps
    assert laws.ligament_elastic_force(TOE, K, TOE) == pytest.approx(K * TOE / 2, rel=1e-12)
    slope_below = laws.ligament_tangent_stiffness(TOE - eps, K, TOE)
    slope_above = laws.ligament_tangent_stiffness(TOE + eps, K, TOE)
    assert slope_above == pytest.approx(slope_below, rel=1e-5)
    # the tangent is the derivative of the force
    for d in [0.3e-3, 0.9e-3, 2e-3]:
        numeric = (laws.ligament_elastic_force(d + 1e-8, K, TOE) - laws.ligament_elastic_force(d - 1e-8, K, TOE)) / 2e-8
        assert numeric == pytest.approx(laws.ligament_tangent_stiffness(d, K, TOE), rel=1e-5)


def test_ligament_linear_region_and_monotonic():
    d = np.linspace(0, 5e-3, 200)
    force = np.array([laws.ligament_elastic_force(x, K, TOE) for x in d])
    assert np.all(np.diff(force) >= 0)
    assert laws.ligament_elastic_force(3e-3, K, TOE) == pytest.approx(K * (3e-3 - TOE / 2))


def test_ligament_rate_dependence_increases_force_when_stretching():
    quasi_static = laws.ligament_force(2e-3, 0.0, K, TOE, TAU)
    fast = laws.ligament_force(2e-3, 0.7, K, TOE, TAU)  # 700 mm/s, the dynamic test rates
    assert fast == pytest.approx(quasi_static + TAU * K * 0.7)
    assert fast > quasi_static
    assert laws.ligament_force(2e-3, 0.7, K, TOE, 0.0) == pytest.approx(quasi_static)


@pytest.mark.parametrize("force", [0.0, 5.0, K * TOE / 2, 200.0])
def test_elongation_at_force_inverts_the_law(force):
    d = laws.ligament_elongation_at_force(force, K, TOE)
    assert laws.ligament_elastic_force(d, K, TOE) == pytest.approx(force, abs=1e-9)


def test_failure_ratio():
    assert laws.ligament_failure_ratio(-1e-3, 4e-3) == 0.0
    assert laws.ligament_failure_ratio(2e-3, 4e-3) == pytest.approx(0.5)


def test_disc_bushing_is_linear_viscoelastic():
    k = laws.disc_stiffness_matrix(1e5, 1e5, 1e6, 10, 20, 30)
    d = laws.disc_damping_matrix(k, 0.01)
    q = np.array([1e-3, 0, -1e-4, 0.01, 0.02, 0])
    qd = np.array([0, 0.1, 0, 0, 0, 1.0])
    f = laws.bushing_force(k, d, q, qd)
    assert f == pytest.approx(k @ q + 0.01 * k @ qd)
    assert laws.bushing_force(k, d, 2 * q, 0 * qd) == pytest.approx(2 * (k @ q))
    with pytest.raises(ValueError):
        laws.disc_stiffness_matrix(1e5, 1e5, -1, 10, 20, 30)
    with pytest.raises(ValueError):
        laws.disc_damping_matrix(k, -0.1)


def test_articulation_law_interpolates_and_keeps_stiffening():
    angles = np.radians([-20, -19, 0, 6, 7])
    moments = np.array([-1.0, -0.33, 0.0, 0.33, 1.0])
    laws.check_articulation_nodes(angles, moments)
    for a, m in zip(angles, moments):  # passes through every node
        assert laws.articulation_moment(a, angles, moments)[0] == pytest.approx(m, abs=1e-12)
    # beyond the last node the last secant slope continues: 2 deg past 7 deg adds 2 * 0.67 Nm
    assert laws.articulation_moment(np.radians(9), angles, moments)[0] == pytest.approx(1.0 + 2 * 0.67)
    assert laws.articulation_moment(np.radians(-21), angles, moments)[0] == pytest.approx(-1.0 - 0.67)
    grid = np.radians(np.linspace(-25, 10, 2000))
    values = np.array([laws.articulation_moment(a, angles, moments) for a in grid])
    assert np.all(np.diff(values[:, 0]) > 0)  # monotone: never softens into negative stiffness
    assert np.all(values[:, 1] >= 0)
    # the returned stiffness is the derivative, and it is continuous (C1 law)
    numeric = np.gradient(values[:, 0], grid)
    assert np.allclose(numeric[1:-1], values[1:-1, 1], rtol=2e-2, atol=0.5)
    assert np.max(np.abs(np.diff(values[:, 1]))) < 0.05 * np.max(values[:, 1])


@pytest.mark.parametrize("angles, moments", [
    ([-0.1, 0.0, 0.1], [-1.0, 0.2, 1.0]),     # does not pass through the origin
    ([-0.1, 0.0, 0.05, 0.04], [-1, 0, 1, 2]),  # angles not increasing
    ([-0.1, 0.0, 0.1], [1.0, 0.0, 2.0]),      # moment not increasing
])
def test_articulation_nodes_rejected(angles, moments):
    with pytest.raises(ValueError):
        laws.check_articulation_nodes(angles, moments)
