"""NBDL / lateral cases with the neck muscles: tonic activation (static optimisation), the held
posture under gravity, the closed-loop controller (signs, delay, bounds), the muscle-force bound,
the NBDL 8 g input, and the calibrated controller defaults."""
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.cases.config import REPO, validate_config
from spine_model.mbs.musculature import CONTROLLED, Musculature, NeckController
from spine_model.loading.posture import _LevelMoments, level_moments, tonic_activation
from spine_model.loading.nbdl import read_nbdl, sled_pulse, subject_ids, subject_rows, t1_motion
from spine_model.model.parameters import BODIES
from spine_model.mbs.simulate import SimulationError, SolverSettings

NBDL8 = REPO / "reference_data" / "nbdl8g_frontal"
CALIBRATION = REPO / "spine_model" / "model" / "data" / "nbdl_controller_calibration.csv"


def _best_calibration_row() -> pd.Series:
    """The best calibration row run with the config's muscle paths (``nbdl.curved_muscle_paths``;
    the rows before the curved paths have the column false or empty)."""
    table = pd.read_csv(CALIBRATION)
    curved = table["curved_muscle_paths"].astype(str).str.lower() == "true"
    table = table[(curved == bool(validate_config({})["nbdl"]["curved_muscle_paths"])) & (table["status"] == "ok")]
    return table.sort_values("iso_mean", ascending=False).iloc[0]


@pytest.fixture(scope="module")
def controller():
    return NeckController(head_angle_gain=1.0, head_rate_gain=0.1, length_gain=1.0, delay_s=0.02,
                          co_contraction=0.02)


@pytest.fixture(scope="module")
def tonic(model, controller):
    musculature = Musculature(model, CONTROLLED, controller=controller)
    return musculature, tonic_activation(model, musculature, G_STANDARD, controller.co_contraction)


def test_level_moment_map_equals_the_postural_moment_pairs(model):
    """The linear level-moment map used by the tonic solve reproduces level_moments (built on
    cases.postural_torques) for arbitrary loads and gravity, to round-off."""
    linear = _LevelMoments(model, list(BODIES), "T1")
    rng = np.random.default_rng(1)
    forces, torques = rng.normal(scale=50.0, size=(8, 3)), rng.normal(scale=2.0, size=(8, 3))
    reference = level_moments(model, {b: (forces[i], torques[i]) for i, b in enumerate(linear.above)}, G_STANDARD)
    assert np.abs(linear(forces, torques, G_STANDARD) - reference).max() < 1e-9 * np.abs(reference).max()


def test_tonic_activation_balances_gravity_at_every_level(tonic):
    """Static optimisation: the muscles carry the head's gravity moment at all 8 levels (residual
    below 0.01 Nm, against a flexing gravity moment of 0.5-1.3 Nm per level), activations within
    [minimum activation, 1]; both sagittal roles exist."""
    musculature, result = tonic
    assert result.levels == ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]
    gravity = G_STANDARD * _LevelMoments(musculature.model, list(BODIES), "T1").gravity_unit
    assert (gravity[:, 1] > 0.3).all()  # gravity flexes every level: the muscles must extend
    assert np.abs(result.residual_Nm).max() < 0.01
    a = result.activation
    assert a.min() >= musculature.minimum_activation - 1e-12 and a.max() <= 1.0
    assert (result.extensor_sign > 0).sum() > 10 and (result.extensor_sign < 0).sum() > 10


def test_more_co_contraction_raises_every_tonic_activation_on_average(model, tonic):
    """The co-contraction level is the target of the optimisation: a higher level gives a higher
    mean activation and still balances gravity."""
    musculature, low = tonic
    high = tonic_activation(model, musculature, G_STANDARD, 0.10)
    assert high.activation.mean() > low.activation.mean()
    assert np.median(high.activation) > np.median(low.activation)
    assert np.abs(high.residual_Nm).max() < 0.01


def test_tonic_activation_is_left_right_symmetric(tonic):
    """The HYOID set is bilateral and the load sagittal: each muscle and its mirror get the same
    tonic activation (0.001) and opposite lateral roles."""
    musculature, result = tonic
    muscles = pd.read_csv(REPO / "spine_model" / "model" / "data" / "muscles.csv", keep_default_na=False)
    mirror = dict(zip(muscles["name"], muscles["mirror_of"]))
    index = {n: i for i, n in enumerate(musculature.names)}
    pairs = [(index[n], index[mirror[n]]) for n in musculature.names if mirror.get(n) in index]
    assert len(pairs) >= 60
    for i, j in pairs:
        assert result.activation[i] == pytest.approx(result.activation[j], abs=1e-3)
        assert result.extensor_sign[i] == result.extensor_sign[j]


def _fake_musculature(n=4):
    return SimpleNamespace(names=[f"m{i}" for i in range(n)], rest_activation=np.full(n, 0.05),
                           extensor_sign=np.array([1.0, 1.0, -1.0, -1.0]), lateral_sign=np.zeros(n),
                           minimum_activation=0.01, _free=["C0"],
                           _array_parameters=SimpleNamespace(optimal_fibre_length=np.full(n, 0.1)))


def _pitched(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]])


def test_controller_drives_extensors_when_the_head_flexes_after_the_delay():
    """Head flexed by 0.1 rad from t = 10 ms: nothing changes before 10 ms + delay; then the
    extensors get +K_p 0.1, the flexors are released (down to 0 at most), and a stretched muscle
    gets K_l x stretch / l_opt."""
    ctrl = NeckController(head_angle_gain=2.0, head_rate_gain=0.0, length_gain=1.0, delay_s=0.02, co_contraction=0.05)
    m = _fake_musculature()
    zero = np.zeros((1, 3))
    lengths = np.full(4, 0.2)
    for step in range(0, 61):
        t = step * 1e-3
        stretched = lengths + (np.array([0.0, 0.01, 0.0, 0.0]) if t >= 0.010 else 0.0)
        ctrl.record(m, t, (zero, _pitched(0.1 if t >= 0.010 else 0.0), zero, zero), stretched)
    before = ctrl.excitation(m, 0.029)
    np.testing.assert_allclose(before, 0.05, atol=1e-12)
    after = ctrl.excitation(m, 0.031)
    np.testing.assert_allclose(after, [0.05 + 0.2, 0.05 + 0.2 + 0.1, 0.0, 0.0], atol=1e-9)
    with pytest.raises(ValueError, match="delay_s"):
        NeckController(1.0, 0.0, 0.0, -0.01, 0.0)


def test_controller_head_deceleration_drives_extensors_after_the_delay():
    """Otolith-type loop: the head decelerating forward at 10 g from t = 10 ms (head upright, no
    rotation) gives the extensors +K_a x 10 and releases the flexors once the 5 ms sensing window
    and the delay have passed; nothing before the delay."""
    ctrl = NeckController(head_angle_gain=0.0, head_rate_gain=0.0, length_gain=0.0, delay_s=0.02, co_contraction=0.05,
                          head_acceleration_gain=0.02)
    m = _fake_musculature()
    zero = np.zeros((1, 3))
    for step in range(0, 61):
        t = step * 1e-3
        velocity = np.array([[-10.0 * G_STANDARD * max(t - 0.010, 0.0), 0.0, 0.0]])
        ctrl.record(m, t, (zero, _pitched(0.0), velocity, zero), np.full(4, 0.2))
    np.testing.assert_allclose(ctrl.excitation(m, 0.029), 0.05, atol=1e-12)
    np.testing.assert_allclose(ctrl.excitation(m, 0.040), [0.25, 0.25, 0.0, 0.0], atol=1e-9)


def test_controller_static_activation_is_the_feedback_steady_state():
    ctrl = NeckController(head_angle_gain=2.0, head_rate_gain=0.5, length_gain=1.0, delay_s=0.02, co_contraction=0.05)
    m = _fake_musculature()
    np.testing.assert_allclose(ctrl.static_activation(m, _pitched(0.05)), [0.15, 0.15, 0.01, 0.01], atol=1e-9)


@pytest.fixture(scope="module")
def rest(model, controller):
    from spine_model.loading.posture import muscle_rest_state
    return muscle_rest_state(model, controller, G_STANDARD, "test")


def test_muscles_hold_the_head_upright_under_gravity(rest):
    """Without postural moments the ligamentous head hangs in about 70 deg of flexion
    (test_validation_cases); with the tonic muscles and the head-angle loop the head stays within
    3 deg of upright, every level within 15 deg (the soft upper cervical neutral zones)."""
    _, _, state = rest
    assert abs(state.head_pitch_deg) < 3.0
    assert max(abs(v) for v in state.level_rotation_deg.values()) < 15.0


def test_muscle_force_bound_fails_loudly(model, monkeypatch):
    from spine_model.cases import volunteer
    musculature = Musculature(model, "passive")
    series = pd.DataFrame({f"muscle_force_{n}_N": [0.0, 1.5 * p.max_isometric_force]
                           for n, p in zip(musculature.names, musculature.parameters)})
    assert volunteer.max_muscle_force_ratio(musculature, series, "x") == pytest.approx(1.5)
    monkeypatch.setattr(volunteer, "MAX_MUSCLE_FORCE_RATIO", 1.2)
    with pytest.raises(SimulationError, match="maximum isometric force"):
        volunteer.max_muscle_force_ratio(musculature, series, "x")


def test_nbdl8g_sled_pulse_is_the_nominal_8_g_deceleration():
    _, t1 = read_nbdl(NBDL8)
    for subject in subject_ids(t1) + ["mean"]:
        time_s, sled = sled_pulse(subject_rows(t1, subject))
        plateau = (time_s > 0.115) & (time_s < 0.155)
        assert -9.5 < np.median(sled[plateau]) / G_STANDARD < -6.0, subject
        assert np.abs(sled[time_s < 0.02]).max() / G_STANDARD < 1.0, subject


def test_config_controller_defaults_are_the_best_calibration_row():
    """The calibrated gains (scripts/calibrate_controller.py, NBDL 8 g mean, the rows of the
    config's muscle paths) are the config defaults."""
    best = _best_calibration_row()
    gains = validate_config({})["nbdl"]["controller"]
    for key in ("head_angle_gain", "head_rate_gain", "length_gain", "delay_ms", "co_contraction",
                "head_acceleration_gain"):
        assert gains[key] == pytest.approx(best[key], rel=1e-9), key


def test_default_controller_rests_in_the_posture_branch_it_was_calibrated_in(model):
    """The muscle-held rest posture has two branches (upper neck flexed / lower extended, or the
    reverse; docs/diagnosis_nbdl_controller.md) and the 8 g fit depends on which one a run starts
    from. The config defaults must start from the branch of their calibration row (C1-C2 rotation
    within 1 deg of the row's), so that a flip of the branch fails here, not silently in the scores."""
    from spine_model.loading.posture import muscle_rest_state
    from spine_model.cases.writer import controller_for, nbdl_muscle_paths
    best = _best_calibration_row()
    config = validate_config({})
    _, _, rest = muscle_rest_state(model, controller_for(config), G_STANDARD, "defaults",
                                   muscle_paths=nbdl_muscle_paths(config, model))
    assert rest.level_rotation_deg["C1-C2"] == pytest.approx(best["rest_C1-C2_deg"], abs=1.0)
    assert rest.head_pitch_deg == pytest.approx(best["rest_head_pitch_deg"], abs=0.5)


@pytest.mark.slow
def test_controlled_nbdl8g_mean_is_at_rest_before_the_pulse_and_flexes_less_than_without(model, controller):
    """Starts from the muscle equilibrium (no jump in the first 20 ms) and, over 200 ms, the muscles
    reduce the head flexion of the ligamentous neck with postural moments."""
    from spine_model.cases.volunteer import run_nbdl_frontal
    _, t1 = read_nbdl(NBDL8)
    motion = t1_motion(subject_rows(t1, "mean"), "mean")
    settings = SolverSettings(end_time=0.2)
    with_muscles, _, info = run_nbdl_frontal(model, motion, settings, controller=controller, case="m")
    without, _, _ = run_nbdl_frontal(model, motion, settings, case="n")
    early = with_muscles[with_muscles["time_ms"] <= 20.0]
    assert early["head_angle_deg"].abs().max() < 0.5 and early["head_x_sled_mm"].abs().max() < 1.0
    assert with_muscles["head_angle_deg"].max() < without["head_angle_deg"].max() - 10.0
    assert info.max_force_ratio < 1.8


@pytest.mark.slow
def test_controlled_lateral_right_mirrors_left(model, controller):
    from spine_model.cases.volunteer import run_lateral
    from spine_model.loading.nbdl import lateral_pulse_shape
    _, t1 = read_nbdl(REPO / "reference_data" / "nbdl15g_frontal")
    rows = subject_rows(t1, "mean")
    settings = SolverSettings(end_time=0.12)
    left, _, _ = run_lateral(model, lateral_pulse_shape(rows, 7.0, "left"), settings, controller=controller)
    right, _, _ = run_lateral(model, lateral_pulse_shape(rows, 7.0, "right"), settings, controller=controller)
    assert left["head_y_mm"].abs().max() > 5.0
    assert np.abs(left["head_y_mm"] + right["head_y_mm"]).max() < 1e-3
    assert np.abs(left["head_z_mm"] - right["head_z_mm"]).max() < 1e-3


def test_nbdl_cases_of_the_registry_carry_series_subject_and_muscle_state():
    """Each NBDL case is compared with the reference curve of its series and subject, from the
    registry (spine_model.cases.registry), not parsed from its name."""
    from spine_model.cases.registry import CaseRegistry
    from spine_model.cases.config import REPO, load_config
    registry = CaseRegistry(load_config(REPO / "config" / "config.yaml"))
    case = registry["nbdl8g_frontal_test_1587_nomuscles"]
    assert (case.series, case.variant, case.muscles) == ("8g", "test_1587", "none")
    case = registry["nbdl15g_frontal_mean"]
    assert (case.series, case.variant, case.muscles) == ("15g", "mean", "controlled")
    assert registry["nbdl7g_lateral_left_nomuscles"].muscles == "none"


def test_nbdl_iso_summary_has_one_block_per_series():
    """15 g / 8 g x with / without muscles, each with its own mean case and worst / best run."""
    from spine_model.report.reporting import nbdl_iso_summary
    rows = []
    for case, score in [("nbdl15g_frontal_mean", 0.7), ("nbdl15g_frontal_PID1635", 0.5), ("nbdl15g_frontal_PID1636", 0.6),
                        ("nbdl15g_frontal_mean_nomuscles", 0.3), ("nbdl8g_frontal_mean", 0.8),
                        ("nbdl8g_frontal_test_1587", 0.75)]:
        rows.append({"case": case, "quantity": "ISO 18571 overall: head angle", "model": score})
    summary = nbdl_iso_summary(pd.DataFrame(rows))
    assert list(summary["series"]) == ["15 g, muscles", "15 g, no muscles", "8 g, muscles"]
    first = summary.iloc[0]
    assert first["mean input"] == pytest.approx(0.7) and first["worst subject"] == "nbdl15g_frontal_PID1635"
    assert first["best score"] == pytest.approx(0.6)
    assert summary.iloc[2]["mean input"] == pytest.approx(0.8)
