"""The fast paths of the musculature's Exudyn coupling (spine_model.mbs.musculature) give the numbers of
the direct ones: body states from the coordinate vectors, muscle loads as per-step load vectors,
the batched loads of the static Jacobian, the array path of the Bezier curves, several poses of a
muscle path at once.

Runs about 10 s: one 20 ms 8.5 g run with passive muscles from the upright pose (every pre-step
checked) and one static muscle equilibrium.
"""
from __future__ import annotations

import numpy as np
import pytest
import exudyn as exu

from spine_model.laws import muscle as muscle_law
from spine_model.mbs.builder import BuildOptions, build
from spine_model.laws.muscle_paths import path_point_forces
from spine_model.mbs.musculature import Musculature, _RigidBodyStates, equilibrate
from spine_model.model.parameters import BODIES
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import SolverSettings, run_dynamic

FREE = [b for b in BODIES if b != "T1"]
# The fast paths do the same products and sums as the direct ones (Exudyn's outputs, one pose at a
# time): they agree to round-off, a few units of 1e-16 relative; 1e-12 leaves room and still fails
# on any wrong sign, index or formula (those give differences of order 1).
ROUND_OFF = 1e-12


def _oblique_pulse(t: float) -> np.ndarray:
    """The 8.5 g bench-top pulse turned out of the sagittal plane (rear, left and up) [m/s^2], so
    that every body rotates about all three axes (a sagittal run leaves half of the rotation
    matrix entries and angular velocity components at zero)."""
    return triangular_pulse(8.5, 105.0)(t)[0] * np.array([0.8, 0.5, 0.3])


@pytest.fixture(scope="module")
def checked_run(model):
    """A 20 ms run with passive muscles from the upright pose under an oblique pulse (the bodies move
    and rotate about all axes under the unbalanced muscle loads and the pulse); in every pre-step the
    musculature's body states are compared with Exudyn's outputs."""
    musculature = Musculature(model, "passive")
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=_oblique_pulse,
                                      musculature=musculature))
    out, cfg = exu.OutputVariableType, exu.ConfigurationType.Current
    largest = {"r": 0.0, "R": 0.0, "v": 0.0, "w": 0.0, "checks": 0, "motion": 0.0}
    previous = built.mbs.GetPreStepUserFunction()["function"]
    reader = {}

    def checking_pre_step(mbs, t):
        states = reader.setdefault("states", _RigidBodyStates(mbs, [built.body_index[b] for b in FREE]))
        r, R, v, w = states(mbs)
        for i, body in enumerate(FREE):
            index = built.body_index[body]
            direct = [np.asarray(mbs.GetObjectOutputBody(index, kind, [0.0, 0.0, 0.0], cfg)) for kind in
                      (out.Position, out.RotationMatrix, out.Velocity, out.AngularVelocity)]
            for name, fast, exact in zip("rRvw", (r[i], R[i], v[i], w[i]), direct):
                scale = max(1.0, np.abs(exact).max())
                largest[name] = max(largest[name], np.abs(fast.ravel() - exact.ravel()).max() / scale)
            largest["motion"] = max(largest["motion"], np.abs(w[i]).min())
        largest["checks"] += 1
        return previous(mbs, t)

    built.keep_alive.append(checking_pre_step)
    built.mbs.SetPreStepUserFunction(checking_pre_step)
    run = run_dynamic(built, SolverSettings(end_time=0.02))
    return built, musculature, run, largest


def test_body_states_from_the_coordinates_are_exudyns_outputs(checked_run):
    _, _, run, largest = checked_run
    assert largest["checks"] == run["steps"]
    assert largest["motion"] > 0.1  # [rad/s]: the bodies do turn about every axis
    for name in "rRvw":
        assert largest[name] <= ROUND_OFF, name


def test_muscle_loads_and_dampers_hold_the_law_at_the_current_state(checked_run):
    """After the first step the muscle loads are plain load vectors (no Python call per residual),
    and every load and damper holds the value of the muscle law at the state of the last update."""
    built, musculature, _, _ = checked_run
    musculature.records()  # updates to the final state
    mbs = built.mbs
    _, forces, torques, _, _, damping = musculature._evaluate(*musculature._read_states(mbs), musculature._activation,
                                                              split_damping=True)
    scale = np.abs(forces).max()
    assert scale > 1.0  # [N]
    for force_load, torque_load, slot in musculature._loads:
        for load, expected in ((force_load, forces[slot]), (torque_load, torques[slot])):
            assert mbs.GetLoadParameter(load, "loadVectorUserFunction") == 0
            np.testing.assert_allclose(mbs.GetLoadParameter(load, "loadVector"), expected, rtol=0.0, atol=ROUND_OFF * scale)
    assert len(musculature._dampers) > 50
    for damper, m in musculature._dampers:
        assert mbs.GetObjectParameter(damper, "damping") == pytest.approx(damping[m], rel=ROUND_OFF, abs=0.0)


def _random_poses(model, count, seed):
    rng = np.random.default_rng(seed)
    nb = len(FREE)
    r = np.zeros((count, nb + 1, 3))
    R = np.tile(np.eye(3), (count, nb + 1, 1, 1))
    for k in range(count):
        for i, body in enumerate(FREE):
            r[k, i] = model.body(body)["cg"] + rng.normal(0.0, 0.003, 3)
            angle = rng.normal(0.0, 0.15, 3)
            R[k, i] = exu.utilities.RotationVector2RotationMatrix(angle)
    return r, R


def test_batched_static_loads_are_the_law_at_rest_pose_by_pose(model):
    """The static solve's loads of many poses at once equal the dynamic law at zero velocity, and a
    pose gives the same numbers alone as in a batch (the forward differences of the Jacobian, steps
    of 1e-9 m, divide any inconsistency by 1e-9)."""
    musculature = Musculature(model, "passive")
    musculature.bind(FREE, {b: model.body(b)["cg"] for b in BODIES})
    r, R = _random_poses(model, 6, seed=5)
    activation = np.linspace(0.01, 0.6, len(musculature.names))
    forces, torques = musculature._static_loads(r, R, activation)
    zero = np.zeros_like(r[0])
    for k in range(len(r)):
        _, f, t, _, _, _ = musculature._evaluate(r[k], R[k], zero, zero, activation)
        scale = np.abs(f).max()
        np.testing.assert_allclose(forces[k], f, rtol=0.0, atol=ROUND_OFF * scale)
        np.testing.assert_allclose(torques[k], t, rtol=0.0, atol=ROUND_OFF * scale)
        alone_f, alone_t = musculature._static_loads(r[k:k + 1], R[k:k + 1], activation)
        np.testing.assert_allclose(alone_f[0], forces[k], rtol=0.0, atol=1e-16 * scale)
        np.testing.assert_allclose(alone_t[0], torques[k], rtol=0.0, atol=1e-16 * scale)


def test_the_static_jacobian_configurations_are_foreseen(model):
    """Exudyn differentiates each muscle load by forward differences; the musculature predicts those
    configurations and evaluates them in one batch per Jacobian: almost every evaluation is batched
    (if Exudyn's differentiation changed, they would all be single and this fails)."""
    rest = equilibrate(model, Musculature(model, "passive"), BuildOptions(bodies=list(BODIES), fixed_body="T1"))
    counts = rest.load_evaluations
    assert counts["single"] > 0
    assert counts["batched"] > 20 * counts["single"]


@pytest.mark.parametrize("curve", ["ACTIVE_FORCE_LENGTH_CURVE", "FIBRE_FORCE_LENGTH_CURVE", "FORCE_VELOCITY_CURVE"])
def test_array_path_of_the_curves_equals_the_scalar_path(curve):
    """Both paths solve x(u) = x to 1e-13 (different starts and stops); with curve slopes <= 5 their y
    agree within 1e-11."""
    c = getattr(muscle_law, curve)
    x = np.random.default_rng(2).uniform(c.x_min - 0.05, c.x_max + 0.05, 400)
    array = muscle_law.evaluate_curve(c, x)
    scalar = np.array([muscle_law.evaluate_curve(c, float(v)) for v in x])
    np.testing.assert_allclose(array, scalar, rtol=0.0, atol=1e-11)


def test_point_forces_of_several_poses_are_those_of_each_pose():
    rng = np.random.default_rng(4)
    points = rng.normal(0.0, 0.05, (7, 4, 3))   # 7 poses of a 4-point path [m]
    tension = rng.uniform(0.0, 200.0, 7)        # [N]
    together = path_point_forces(points, tension)
    assert together.shape == (7, 4, 3)
    for k in range(7):
        np.testing.assert_allclose(together[k], path_point_forces(points[k], tension[k]), rtol=0.0, atol=ROUND_OFF * 200.0)
    np.testing.assert_allclose(together.sum(axis=1), 0.0, atol=1e-9 * 200.0)  # a closed force system per pose
