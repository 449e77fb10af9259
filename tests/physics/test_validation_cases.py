"""Validation cases: NBDL T1 input (frames, signs, filters), the driven base, postural hold under
gravity, lateral mirror symmetry, vertical loading."""
import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.mbs.builder import BuildOptions, build
from spine_model.loading.posture import gravity_equilibrium, postural_torques
from spine_model.cases.volunteer import run_lateral, run_nbdl_frontal
from spine_model.cases.segment import vertical_loading
from spine_model.cases.config import REPO
from spine_model.loading.nbdl import lateral_pulse_shape, read_nbdl, sled_pulse, subject_ids, subject_rows, t1_motion
from spine_model.model.parameters import BODIES
from spine_model.mbs.simulate import SolverSettings, body_poses, run_dynamic, upright_deviation_deg

NBDL = REPO / "reference_data" / "nbdl15g_frontal"


@pytest.fixture(scope="module")
def nbdl_data():
    return read_nbdl(NBDL)


def test_t1_z_acceleration_is_the_second_derivative_of_the_z_displacement(nbdl_data):
    """Why T1 z is driven by the displacement: in the curated data the T1 z acceleration is exactly
    the second derivative of the T1 z displacement (the sled does not move vertically)."""
    _, t1 = nbdl_data
    for subject in subject_ids(t1):
        rows = subject_rows(t1, subject)
        t = rows["time_ms"].to_numpy() * 1e-3
        a = rows["z_accel_g"].to_numpy() * G_STANDARD
        v = np.concatenate([[0.0], np.cumsum(0.5 * (a[1:] + a[:-1]) * np.diff(t))])
        z = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
        assert np.abs(z - rows["z_disp_mm"].to_numpy() * 1e-3).max() < 0.5e-3, subject


def test_t1_input_follows_the_measured_channels(nbdl_data):
    _, t1 = nbdl_data
    rows = subject_rows(t1, "mean")
    motion = t1_motion(rows, "mean")
    t = rows["time_ms"].to_numpy() * 1e-3
    applied = np.array([motion(x) for x in t])
    # the CFC 60 filter changes the smooth film displacement / rotation by well under their range
    assert np.abs(applied[:, 2] * 1e3 - rows["z_disp_mm"]).max() < 2.0
    assert np.abs(np.degrees(applied[:, 4]) - rows["y_rot_deg"]).max() < 0.5
    assert np.all(applied[:, [1, 3, 5]] == 0.0)
    # T1 relative to the sled = inertial T1 minus the sled: the measured displacement back
    relative = (applied[:, 0] - motion.sled_position(t)) * 1e3
    assert np.abs(relative - rows["x_disp_mm"]).max() < 2.0
    # held after the data end
    assert np.allclose(motion(10.0), motion(t[-1]))


def test_sled_pulse_is_the_nominal_15_g_deceleration(nbdl_data):
    _, t1 = nbdl_data
    for subject in subject_ids(t1) + ["mean"]:
        time_s, sled = sled_pulse(subject_rows(t1, subject))
        plateau = (time_s > 0.100) & (time_s < 0.130)
        assert -17.0 < np.median(sled[plateau]) / G_STANDARD < -13.0, subject
        assert np.abs(sled[time_s < 0.02]).max() / G_STANDARD < 1.0, subject


def test_driven_base_applies_the_prescribed_motion(model):
    """A T1 motion given to the generic joint is the T1 pose the solver produces."""
    def motion(t):
        return np.array([0.05 * t ** 2, 0.0, -0.02 * t, 0.0, np.radians(20.0) * t / 0.05, 0.0])

    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True, base_motion=motion))
    run = run_dynamic(built, SolverSettings(end_time=0.05, step_size=1e-4, output_period=1e-3))
    cg0 = built.cg["T1"]
    for i, t in enumerate(run["time_s"]):
        expected = motion(t)
        assert np.allclose(run["positions"]["T1"][i] - cg0, expected[:3], atol=1e-8)
        angle = np.arctan2(run["rotations"]["T1"][i][0, 2], run["rotations"]["T1"][i][0, 0])
        assert angle == pytest.approx(expected[4], abs=1e-8)


def test_postural_moments_hold_the_upright_posture_under_gravity(model):
    """With the postural moments the static equilibrium under gravity stays upright (only the
    elements' small axial / shear deflections); without them the ligamentous neck lets the head
    hang forward."""
    torques = postural_torques(model, G_STANDARD)
    assert np.allclose(sum(torques.values()), 0.0, atol=1e-12)  # internal pairs only
    _, held, _ = gravity_equilibrium(model, G_STANDARD)
    head = held["rotations"]["C0"][-1]
    assert abs(np.degrees(np.arctan2(head[0, 2], head[0, 0]))) < 1.0
    assert np.linalg.norm(held["positions"]["C0"][-1] - model.body("C0")["cg"]) < 2e-3
    _, hanging, _ = gravity_equilibrium(model, G_STANDARD, postural_hold=False)
    head = hanging["rotations"]["C0"][-1]
    assert np.degrees(np.arctan2(head[0, 2], head[0, 0])) > 30.0


def test_nbdl_mean_input_moves_the_head_forward_and_into_flexion(model, nbdl_data):
    """Frontal impact: relative to the sled the head moves forward and down and flexes; at rest
    before the pulse (starts from equilibrium: no jump in the first 20 ms)."""
    _, t1 = nbdl_data
    motion = t1_motion(subject_rows(t1, "mean"), "mean")
    series, metrics, _ = run_nbdl_frontal(model, motion, SolverSettings(end_time=0.15), case="nbdl test")
    early = series[series["time_ms"] <= 20.0]
    assert early["head_angle_deg"].abs().max() < 0.5 and early["head_x_sled_mm"].abs().max() < 1.0
    late = series[series["time_ms"] >= 120.0]
    assert late["head_x_sled_mm"].min() > 20.0
    assert late["head_z_sled_mm"].max() < 0.0
    assert late["head_angle_deg"].min() > 10.0
    assert series["head_accel_x_g"].min() < -10.0  # the head is decelerated with the sled
    assert abs(series["head_y_mm"]).max() < 1e-6  # sagittal input, no lateral motion


def test_lateral_pulse_to_the_right_mirrors_the_left(model, nbdl_data):
    _, t1 = nbdl_data
    rows = subject_rows(t1, "mean")
    settings = SolverSettings(end_time=0.12)
    left, _, _ = run_lateral(model, lateral_pulse_shape(rows, 7.0, "left"), settings)
    right, _, _ = run_lateral(model, lateral_pulse_shape(rows, 7.0, "right"), settings)
    assert left["head_y_mm"].abs().max() > 5.0  # the head lags: it moves
    assert np.abs(left["head_y_mm"] + right["head_y_mm"]).max() < 1e-6
    assert np.abs(left["head_z_mm"] - right["head_z_mm"]).max() < 1e-6
    assert np.abs(left["head_accel_y_g"] + right["head_accel_y_g"]).max() < 1e-6
    assert np.abs(left["lateral_bending_C4-C5_deg"] + right["lateral_bending_C4-C5_deg"]).max() < 1e-6
    # T1 accelerated toward the left (+y): the head lags to the right relative to T1 at first
    first = left[(left["time_ms"] > 40) & (left["time_ms"] < 90)]
    assert first["head_y_mm"].mean() < 0.0


def test_lateral_pulse_shape_is_labelled_and_scaled(nbdl_data):
    _, t1 = nbdl_data
    pulse = lateral_pulse_shape(subject_rows(t1, "mean"), 7.0, "right")
    assert pulse.axis == 1 and pulse.peak_g == pytest.approx(7.0)
    assert pulse(0.115)[1] < 0.0  # toward the right = -y
    assert "NBDL 15 g frontal mean sled pulse" in pulse.label
    with pytest.raises(ValueError, match="side"):
        lateral_pulse_shape(subject_rows(t1, "mean"), 7.0, "up")


@pytest.mark.parametrize("direction, sign", [("compression", -1.0), ("tension", +1.0)])
def test_vertical_loading_is_monotonic_and_stiffening(model, direction, sign):
    curve = vertical_loading(model, 250.0, direction, load_steps=10)
    force, displacement = curve["force_N"].to_numpy(), curve["head_z_mm"].to_numpy()
    assert np.all(np.sign(force[1:]) == sign) and np.all(np.sign(displacement[1:]) == sign)
    assert np.all(np.diff(np.abs(displacement)) > 0)  # more force, more displacement
    tangent = np.diff(np.abs(force)) / np.diff(np.abs(displacement))
    assert tangent[-1] >= tangent[0]  # the column does not soften
    assert curve.filter(like="rotation_").abs().to_numpy().max() < 20.0


def test_held_posture_far_from_the_reference_raises(model, monkeypatch):
    """gravity_equilibrium fails loudly, rather than returning a posture on another branch, when
    the held posture deviates from the reference by more than MAX_HELD_DEVIATION_DEG."""
    from spine_model.loading import posture
    from spine_model.mbs.simulate import SimulationError

    _, held, built = gravity_equilibrium(model, G_STANDARD)
    deviation = upright_deviation_deg(built, held)
    assert 0.0 < deviation < posture.MAX_HELD_DEVIATION_DEG
    monkeypatch.setattr(posture, "MAX_HELD_DEVIATION_DEG", 0.5 * deviation)
    with pytest.raises(SimulationError, match="held posture under gravity deviates"):
        gravity_equilibrium(model, G_STANDARD)
