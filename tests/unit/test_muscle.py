"""Hill-type muscle (Millard 2013 curves, rigid tendon): curve landmarks, activation, pennation, MTU force."""
import numpy as np
import pytest

from spine_model.laws import muscle as m

# digastric_post of HYOID 1.2 (.osim lines 2477-2483): pennate, so cos(alpha) matters.
DIGASTRIC_POST = m.MuscleParameters(max_isometric_force=109.62, optimal_fibre_length=0.0205,
                                    tendon_slack_length=0.034134, pennation_at_optimal=0.2496)


def _optimal_mtu_length(p):
    return p.tendon_slack_length + p.optimal_fibre_length * np.cos(p.pennation_at_optimal)


# --- active force-length ---------------------------------------------------------------------
def test_active_force_length_peaks_at_one_at_optimal_length():
    assert m.active_force_length(1.0) == pytest.approx(1.0, abs=1e-12)
    x = np.linspace(0.3, 2.0, 17001)
    y = m.active_force_length(x)
    assert y.max() == pytest.approx(1.0, abs=1e-12)
    assert x[np.argmax(y)] == pytest.approx(1.0, abs=1e-3)
    # rising below, falling above the optimum
    assert np.all(np.diff(y[(x >= m.AFL_MIN_NORM_ACTIVE_FIBRE_LENGTH) & (x <= 1.0)]) >= -1e-12)
    assert np.all(np.diff(y[(x >= 1.0) & (x <= m.AFL_MAX_NORM_ACTIVE_FIBRE_LENGTH)]) <= 1e-12)


def test_active_force_length_range_and_asymmetry_as_the_curve_says():
    # zero (minimum_value 0) at and outside [0.4441, 1.8123]
    for x in [0.2, 0.4441, 1.8123, 2.2]:
        assert m.active_force_length(x) == pytest.approx(0.0, abs=1e-12)
    assert m.active_force_length(0.5) > 0.0 and m.active_force_length(1.75) > 0.0
    # half-maximum points: the ascending limb (0.61) is closer than the descending (1.43)
    x = np.linspace(0.44, 1.82, 13801)
    above = x[m.active_force_length(x) >= 0.5]
    left, right = 1.0 - above[0], above[-1] - 1.0
    assert 0.3 < left < right < 0.5
    # symmetric-ish: the two half widths differ by < 15 %
    assert right / left == pytest.approx(1.0, abs=0.15)
    # the shallow ascending limb has the slope the .osim states, between transition and shoulder
    h = 1e-6
    slope = (m.active_force_length(0.84 + h) - m.active_force_length(0.84 - h)) / (2 * h)
    assert slope == pytest.approx(m.AFL_SHALLOW_ASCENDING_SLOPE, rel=1e-6)


def test_curves_are_smooth():
    """Quintic Bezier elbows join with continuous value and slope (C1 checked numerically)."""
    for curve in [m.ACTIVE_FORCE_LENGTH_CURVE, m.FIBRE_FORCE_LENGTH_CURVE, m.FORCE_VELOCITY_CURVE]:
        knots = list(curve.x_ctrl[:, 0]) + [curve.x_max]
        for k in knots:
            e = 1e-7
            y_l, y_0, y_r = (m.evaluate_curve(curve, k + d) for d in (-e, 0.0, e))
            assert abs(y_r - y_l) < 1e-5
            s_l = (y_0 - m.evaluate_curve(curve, k - 2 * e)) / (2 * e)
            s_r = (m.evaluate_curve(curve, k + 2 * e) - y_0) / (2 * e)
            assert s_l == pytest.approx(s_r, abs=1e-3)


# --- passive force-length --------------------------------------------------------------------
def test_passive_force_zero_below_slack_then_monotonic():
    assert m.passive_force_length(0.5) == 0.0
    assert m.passive_force_length(1.0) == pytest.approx(0.0, abs=1e-14)
    x = np.linspace(1.0, 2.0, 2001)
    y = m.passive_force_length(x)
    assert np.all(np.diff(y) > 0.0)
    assert m.passive_force_length(1.0 + m.FPE_STRAIN_AT_ONE_NORM_FORCE) == pytest.approx(1.0, abs=1e-12)
    # linear beyond, with the stiffness at one norm force 2 / 0.7
    assert m.passive_force_length(1.9) == pytest.approx(1.0 + 0.2 * 2.0 / 0.7, rel=1e-12)
    # toe: low stiffness 0.2 at the foot, much lower than at one norm force
    h = 1e-6
    assert (m.passive_force_length(1.035 + h) - m.passive_force_length(1.035 - h)) / (2 * h) == \
        pytest.approx(m.FPE_STIFFNESS_AT_LOW_FORCE, rel=1e-5)


# --- force-velocity --------------------------------------------------------------------------
def test_force_velocity_landmarks():
    assert m.force_velocity(0.0) == pytest.approx(1.0, abs=1e-12)
    assert m.force_velocity(-1.0) == pytest.approx(0.0, abs=1e-12)
    assert m.force_velocity(-1.5) == 0.0            # faster than v_max: no active force
    assert m.force_velocity(1.0) == pytest.approx(m.FV_MAX_ECCENTRIC_MULTIPLIER, abs=1e-12)
    assert m.force_velocity(2.0) == pytest.approx(1.4, abs=1e-12)   # eccentric plateau
    v = np.linspace(-1.0, 1.0, 2001)
    f = m.force_velocity(v)
    assert np.all(np.diff(f) >= -1e-12)
    assert np.all(f[v > 0] > 1.0) and np.all(f[v < 0] < 1.0)
    h = 1e-6
    assert (m.force_velocity(h) - m.force_velocity(-h)) / (2 * h) == pytest.approx(m.FV_ISOMETRIC_SLOPE, rel=1e-6)


# --- activation dynamics ---------------------------------------------------------------------
def _step_response(a0, u, tau_act, tau_deact, t_end, dt=5e-5):
    """RK4 integration of activation_derivative for a step in excitation."""
    n = int(round(t_end / dt))
    a = np.empty(n + 1)
    a[0] = a0
    f = lambda x: m.activation_derivative(x, u, tau_act, tau_deact)
    for i in range(n):
        x = a[i]
        k1 = f(x); k2 = f(x + 0.5 * dt * k1); k3 = f(x + 0.5 * dt * k2); k4 = f(x + dt * k3)
        a[i + 1] = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return np.arange(n + 1) * dt, a


def _crossing_time(t, y, level):
    i = np.nonzero(np.diff(np.sign(y - level)))[0][0]
    return t[i] + (level - y[i]) * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def test_activation_rises_with_activation_time_constant():
    tau_a, tau_d = 0.010, 0.040
    t, a = _step_response(0.0, 1.0, tau_a, tau_d, 0.1)
    # near a = 1 tau -> 2 tau_a, so the approach to u is slower than a plain exponential
    assert 0.995 < a[-1] < 1.0  # closed form at 10 tau_a: 1 - a = 3.2e-3 and np.all(np.diff(a) >= 0)
    t63 = _crossing_time(t, a, 1.0 - np.exp(-1.0))
    # closed form of the law: t = tau_a [(0.5 + 1.5 u) ln(u / (u - a)) - 1.5 a], u = 1, a = 1 - 1/e
    expected = tau_a * (2.0 - 1.5 * (1.0 - np.exp(-1.0)))
    assert t63 == pytest.approx(expected, rel=1e-4)
    assert t63 == pytest.approx(tau_a, rel=0.06)       # about one activation time constant


def test_activation_decays_with_deactivation_time_constant():
    tau_a, tau_d = 0.010, 0.040
    t, a = _step_response(1.0, 0.0, tau_a, tau_d, 0.25)
    # near a = 0 tau -> 2 tau_d: a slow tail
    assert np.all(np.diff(a) <= 0) and a[-1] < 0.02
    t63 = _crossing_time(t, a, np.exp(-1.0))
    # closed form: t = 2 tau_d ln(a0 (1 + 3 a1) / (a1 (1 + 3 a0))), a0 = 1, a1 = 1/e
    a1 = np.exp(-1.0)
    expected = 2.0 * tau_d * np.log((1.0 + 3.0 * a1) / (a1 * 4.0))
    assert t63 == pytest.approx(expected, rel=1e-4)
    assert 0.5 * tau_d < t63 < tau_d                  # governed by tau_d, not tau_a
    # deactivation is slower than activation here because tau_d = 4 tau_a
    assert t63 > 2 * tau_a


def test_activation_derivative_sign_minimum_and_vectorised():
    assert m.activation_derivative(0.3, 0.3, 0.01, 0.04) == 0.0
    assert m.activation_derivative(0.2, 0.8, 0.01, 0.04) > 0.0
    assert m.activation_derivative(0.8, 0.2, 0.01, 0.04) < 0.0
    # with a minimum activation the asymptote is the minimum, not 0
    assert m.activation_derivative(0.01, 0.0, 0.01, 0.04, minimum_activation=0.01) == 0.0
    out = m.activation_derivative(np.array([0.1, 0.5, 0.9]), np.array([1.0, 0.5, 0.0]), 0.01, 0.04)
    assert out.shape == (3,) and out[0] > 0 and out[1] == 0 and out[2] < 0
    # initial slope of the activation step from 0 to 1 is 1 / (0.5 tau_a)
    assert m.activation_derivative(0.0, 1.0, 0.01, 0.04) == pytest.approx(1.0 / 0.005)


# --- pennation -------------------------------------------------------------------------------
def test_pennation_increases_as_fibre_shortens():
    lo, a0 = 0.0205, 0.2496
    assert m.pennation_angle(lo, lo, a0) == pytest.approx(a0, rel=1e-12)
    lengths = np.linspace(1.6 * lo, 0.5 * lo, 50)
    alpha = m.pennation_angle(lengths, lo, a0)
    assert np.all(np.diff(alpha) > 0)
    # constant thickness
    assert np.allclose(lengths * np.sin(alpha), lo * np.sin(a0), rtol=1e-12)
    assert m.pennation_angle(lo * np.sin(a0), lo, a0) == pytest.approx(np.pi / 2)
    assert m.pennation_angle(0.03, lo, 0.0) == 0.0


def test_along_tendon_force_is_fibre_force_times_cos_alpha():
    p = DIGASTRIC_POST
    for stretch in [0.005, 0.012, 0.02]:
        length = p.tendon_slack_length + stretch
        lm, vm, alpha = m.rigid_tendon_fibre_kinematics(length, 0.0, p)
        assert lm * np.cos(alpha) == pytest.approx(stretch, rel=1e-12)         # projection
        assert alpha == pytest.approx(m.pennation_angle(lm, p.optimal_fibre_length, p.pennation_at_optimal))
        fibre = p.max_isometric_force * m.fibre_force_normalised(lm / p.optimal_fibre_length, 0.0, 0.7)
        assert m.muscle_force(length, 0.0, 0.7, p) == pytest.approx(fibre * np.cos(alpha), rel=1e-12)
    # fibre velocity is the MTU velocity projected on the fibre (d l_M / d l_MTU = cos alpha)
    length, e = _optimal_mtu_length(p), 1e-9
    lm_p, _, _ = m.rigid_tendon_fibre_kinematics(length + e, 0.0, p)
    lm_m, _, _ = m.rigid_tendon_fibre_kinematics(length - e, 0.0, p)
    _, vm, alpha = m.rigid_tendon_fibre_kinematics(length, 1.0, p)
    assert vm == pytest.approx((lm_p - lm_m) / (2 * e), rel=1e-6)
    assert vm == pytest.approx(np.cos(alpha), rel=1e-12)


# --- musculotendon force ---------------------------------------------------------------------
def test_muscle_force_zero_without_activation_at_or_below_slack():
    p = DIGASTRIC_POST
    l_opt_mtu = _optimal_mtu_length(p)   # fibre at optimal = passive slack length (strain 0)
    for length in [0.5 * p.tendon_slack_length, p.tendon_slack_length, p.tendon_slack_length + 0.01,
                   l_opt_mtu]:
        assert m.muscle_force(length, 0.0, 0.0, p) == pytest.approx(0.0, abs=1e-9)
    # a slack tendon carries nothing even when the muscle is fully activated
    assert m.muscle_force(p.tendon_slack_length, 0.0, 1.0, p) == 0.0
    assert m.muscle_force(p.tendon_slack_length - 0.001, 0.1, 1.0, p) == 0.0
    # beyond the passive slack length a passive muscle pulls
    assert m.muscle_force(l_opt_mtu + 0.3 * p.optimal_fibre_length, 0.0, 0.0, p) > 0.0


def test_muscle_force_at_optimal_length_is_fmax_cos_pennation():
    p = DIGASTRIC_POST
    force = m.muscle_force(_optimal_mtu_length(p), 0.0, 1.0, p)
    assert force == pytest.approx(p.max_isometric_force * np.cos(p.pennation_at_optimal), rel=1e-10)
    # unpennate muscle: exactly F_max; half activation: half the force
    q = m.MuscleParameters(max_isometric_force=527.73, optimal_fibre_length=0.092, tendon_slack_length=0.0766)
    assert m.muscle_force(q.tendon_slack_length + q.optimal_fibre_length, 0.0, 1.0, q) == pytest.approx(527.73)
    assert m.muscle_force(q.tendon_slack_length + q.optimal_fibre_length, 0.0, 0.5, q) == pytest.approx(0.5 * 527.73)


def test_muscle_force_velocity_dependence_and_never_negative():
    p = DIGASTRIC_POST
    l0 = _optimal_mtu_length(p)
    iso = m.muscle_force(l0, 0.0, 1.0, p)
    assert m.muscle_force(l0, -0.05, 1.0, p) < iso < m.muscle_force(l0, 0.05, 1.0, p)
    # shortening faster than v_max: active force vanishes, passive is 0 at optimal length
    assert m.muscle_force(l0, -2.0, 1.0, p) == pytest.approx(0.0, abs=1e-9)
    rng = np.random.default_rng(0)
    lengths = rng.uniform(0.0, 0.12, 2000)
    velocities = rng.uniform(-2.0, 2.0, 2000)
    activations = rng.uniform(-0.2, 1.2, 2000)
    forces = m.muscle_force(lengths, velocities, activations, p)
    assert forces.shape == (2000,) and np.all(forces >= 0.0) and np.all(np.isfinite(forces))
    # with fibre damping a fast-shortening muscle unloads to zero, it never pushes
    damped = m.MuscleParameters(109.62, 0.0205, 0.034134, 0.2496, fibre_damping=0.1)
    assert m.muscle_force(l0, -1.0, 0.0, damped) == 0.0
    assert np.all(m.muscle_force(lengths, velocities, activations, damped) >= 0.0)


def test_muscle_force_vectorised_matches_scalar():
    p = DIGASTRIC_POST
    lengths = np.linspace(0.03, 0.08, 11)
    vec = m.muscle_force(lengths, 0.01, 0.6, p)
    assert vec.shape == (11,)
    assert np.allclose(vec, [m.muscle_force(float(x), 0.01, 0.6, p) for x in lengths], rtol=1e-12, atol=1e-12)
    grid = m.muscle_force(lengths[:, None], np.array([-0.1, 0.0, 0.1])[None, :], 1.0, p)
    assert grid.shape == (11, 3)
    assert isinstance(m.muscle_force(0.05, 0.0, 1.0, p), float)


def test_parameters_ratio_and_thickness():
    p = DIGASTRIC_POST
    assert p.tendon_to_fibre_ratio == pytest.approx(0.034134 / 0.0205)
    assert p.fibre_thickness == pytest.approx(0.0205 * np.sin(0.2496))
    with pytest.raises(Exception):
        p.max_isometric_force = 1.0   # frozen
