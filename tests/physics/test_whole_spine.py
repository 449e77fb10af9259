"""Whole spine (C0 ... T1, T2-T12, L1-L5, S1): tables, builder, thoracolumbar calibration, cases."""
import re

import numpy as np
import pandas as pd
import pytest

from spine_model import REPO
from spine_model.mbs.builder import BuildOptions, build
from spine_model.model.definition import disc_frame, thoracolumbar_disc_stiffness
from spine_model.calibration.thoracolumbar import (WILKE_ROM, error_table, fit_thoracolumbar, rom_targets,
                                                   rotation_range, sagittal_range_of_motion, segment_rotations)
from spine_model.validation.rows import rotation_multiples, thoracolumbar_rows
from spine_model.loading.posture import postural_torques
from spine_model.model.parameters import (BODIES, DATA_DIR, THORACOLUMBAR_CALIBRATED, THORACOLUMBAR_LEVELS,
                                          WHOLE_SPINE_BODIES, WHOLE_SPINE_LEVELS, ModelParameterError,
                                          read_parameter_table)
from spine_model.loading.pulses import Pulse, triangular_pulse
from spine_model.mbs.simulate import SolverSettings, relative_rotations, upright_deviation_deg
from spine_model.cases import whole_spine
from numeric_compare import FIT_RMS_MARGIN, Tolerance

SHORT = SolverSettings(end_time=0.06, step_size=1e-4, output_period=1e-3)


# --- stage 1: tables and builder ------------------------------------------------------------------
def test_whole_body_list_and_levels():
    assert WHOLE_SPINE_BODIES[:9] == BODIES  # the cervical list is unchanged and comes first
    assert WHOLE_SPINE_BODIES[-1] == "S1" and len(WHOLE_SPINE_BODIES) == 26
    assert THORACOLUMBAR_LEVELS[0] == "T1-T2" and THORACOLUMBAR_LEVELS[-1] == "L5-S1"
    assert len(THORACOLUMBAR_LEVELS) == 17 and len(WHOLE_SPINE_LEVELS) == 25


def test_resolved_model_has_thoracolumbar_bodies_and_landmarks(model):
    for body in WHOLE_SPINE_BODIES:
        data = model.body(body)
        assert data["mass"] > 0 and np.all(np.linalg.eigvalsh(data["inertia"]) > 0)
    assert model.body("S1")["mass"] == pytest.approx(7.486)  # MyoTorso sacrum (renamed S1)
    assert model.landmark("L3", "endplate_superior_centre").shape == (3,)
    # cervical rows unchanged by the concatenation
    assert model.body("C0")["mass"] == pytest.approx(4.3)


def test_thoracolumbar_disc_frames_between_end_plates(model):
    for level in THORACOLUMBAR_LEVELS:
        upper, lower = level.split("-")
        centre, frame = disc_frame(model, upper, lower)
        assert np.allclose(frame.T @ frame, np.eye(3), atol=1e-12)
        assert frame[2, 2] > 0.7  # disc axis roughly superior
        top = model.landmark(upper, "endplate_inferior_centre")
        assert 0.0 < (top - centre) @ frame[:, 2] < 0.015  # half the gap below the upper end plate


def test_whole_spine_builds_and_assembles(model):
    built = build(model, BuildOptions(bodies=list(WHOLE_SPINE_BODIES), fixed_body="S1"))
    assert set(built.connectors) == set(WHOLE_SPINE_LEVELS)
    assert len(built.body_index) == len(WHOLE_SPINE_BODIES) - 1
    # ligaments at the cervical disc levels and T1-T2 ... L4-L5 (L5-S1: no sacrum posterior landmarks);
    # facets also at T2-T3 ... L4-L5 (T1's inferior facets are 14 mm from T2's: no joint; no sacrum facets)
    cervical = {f"C{i}-C{i + 1}" for i in range(2, 7)} | {"C7-T1"}
    assert {lig.level for lig in built.ligaments} == cervical | set(THORACOLUMBAR_LEVELS[:-1])
    assert {f.level for f in built.facets} == cervical | set(THORACOLUMBAR_LEVELS[1:-1])
    for level in THORACOLUMBAR_LEVELS[:-1]:
        kinds = {lig.kind for lig in built.ligaments if lig.level == level}
        assert {"ALL", "PLL", "LF", "ISL", "SSL"} <= kinds


def test_any_contiguous_sub_list_builds(model):
    build(model, BuildOptions(bodies=["T11", "T12", "L1", "L2"], fixed_body="L2"))
    with pytest.raises(ModelParameterError, match="contiguous"):
        build(model, BuildOptions(bodies=["T11", "L1"], fixed_body="L1"))
    with pytest.raises(ModelParameterError, match="non-thoracolumbar"):
        build(model, BuildOptions(bodies=["C3", "C4"], fixed_body="C4",
                                  level_rotational_stiffness={"C3-C4": np.ones(3)}))


def test_rib_cage_factor_scales_the_thoracic_rotational_stiffness(model):
    """The rib cage adds (factor - 1) x the linear segment stiffness to the disc bushing."""
    factor = model.value("thoracic.rib_cage_factor")
    with_ribs = thoracolumbar_disc_stiffness(model, "T5-T6", rib_cage=True)
    without = thoracolumbar_disc_stiffness(model, "T5-T6", rib_cage=False)
    segment = [model.value(f"segment.T5-T6.{k}") for k in ("k_lateral_bending", "k_flexion", "k_axial_rotation")]
    assert np.allclose(np.diag(with_ribs)[3:], np.diag(without)[3:] + (factor - 1.0) * np.array(segment))
    assert np.allclose(np.diag(with_ribs)[:3], np.diag(without)[:3])
    assert np.allclose(thoracolumbar_disc_stiffness(model, "T11-T12", True),
                       thoracolumbar_disc_stiffness(model, "T11-T12", False))  # floating ribs: no factor


def test_postural_torques_cervical_unchanged_and_sacrum_base(model):
    cervical = postural_torques(model, 9.81)
    assert list(cervical) == BODIES
    whole = postural_torques(model, 9.81, base="S1")
    assert list(whole) == WHOLE_SPINE_BODIES
    for body in BODIES[:-1]:  # every body above T1 gets the same pair sum
        assert np.allclose(whole[body], cervical[body], atol=1e-12)
    # the pairs cancel: no net external moment is added
    assert np.allclose(sum(whole.values()), 0.0, atol=1e-9)


def test_whole_spine_gravity_equilibrium_stays_upright(model):
    """The postural moments balance gravity in the reference posture; what remains are the axial /
    shear deflections of the column and the small T1 tilt they cause, which the head-neck (balanced
    by moments fixed at the reference) follows: within 1.5 deg per cervical level (C0-C1 about
    1.2 deg since the thoracolumbar discs are fitted with facets and ligaments), 0.5 deg below T1."""
    _, result, built = whole_spine.whole_spine_equilibrium(model, 9.81)
    assert upright_deviation_deg(built, result) < 1.5
    lower_part = [b for b in built.cg if b not in BODIES[:-1]]  # T1 ... S1
    rotations = {b: result["rotations"][b] for b in lower_part}
    assert max(np.abs(np.degrees(relative_rotations(rotations, u, l)[-1])).max()
               for u, l in zip(lower_part[:-1], lower_part[1:])) < 0.5
    head = (result["positions"]["C0"][-1] - model.body("C0")["cg"]) * 1e3
    # mm: axial / shear deflections of 24 levels only (about 0.2 mm per loaded lumbar level)
    assert abs(head[0]) < 2.0 and -10.0 < head[2] < 0.0
    assert result["load_factor"][-1] == pytest.approx(1.0)


# --- stage 2: calibration ---------------------------------------------------------------------------
# The fits stop at xatol 1e-5 in log k (minimize_scalar) or xtol 1e-6 relative in log k (least
# squares, log k ~ 13: 1.3e-5 in k), and write 6 significant digits: another CPU / BLAS kernel
# ends a few of those apart. 1e-4 is ten times that, and still far below any change of data or method.
FIT_VALUE = Tolerance(rel=1e-4, abs=0.0)
# Where the objective is flat or not smooth (a disc far softer than the ligaments and facets around
# it, e.g. T4-T5 / T5-T6 flexion against the assumed linear law), another kernel's optimiser stops
# elsewhere (measured with OPENBLAS_CORETYPE=Prescott: T5-T6 k_flexion 1.415 vs 1.277 Nm/rad, same
# RMS error 0.83 deg; T4-T5 4.045 vs 3.940 Nm/rad, RMS 0.80 vs 0.68 deg). There the committed value
# must fit at least as well: its RMS error no more than FIT_RMS_MARGIN (0.02 deg or mm) above the fresh fit's.
RMS_ERROR = re.compile(r"RMS error (\d+\.\d+) (deg|mm)")


def _rms_error(source: str, name: str) -> float:
    match = RMS_ERROR.search(source)
    assert match, f"{name}: the source names no 'RMS error <value> deg|mm': {source}"
    return float(match.group(1))


def test_calibrated_table_is_the_fit_and_loaded(model):
    committed = read_parameter_table(DATA_DIR / THORACOLUMBAR_CALIBRATED)
    fitted = fit_thoracolumbar()
    assert set(fitted["name"]) == set(committed)
    for row in fitted.itertuples():
        stored = committed[row.name]
        if not FIT_VALUE.agree(stored.value, row.value):
            fresh_rms, stored_rms = _rms_error(row.source, row.name), _rms_error(stored.source, row.name)
            assert stored_rms <= fresh_rms + FIT_RMS_MARGIN, (
                f"{row.name}: a fresh fit gives {row.value:g} with RMS error {fresh_rms}, better than the committed "
                f"{stored.value:g} (RMS error {stored_rms}): regenerate {THORACOLUMBAR_CALIBRATED}")
        assert model.value(row.name) == stored.value  # the loaded model uses the committed table as is
    for level in THORACOLUMBAR_LEVELS:
        for name in ("k_flexion", "k_lateral_bending", "k_axial_rotation", "k_axial"):
            assert f"disc.{level}.{name}" in committed
        for name in ("k_flexion", "k_lateral_bending", "k_axial_rotation"):
            assert f"segment.{level}.{name}" in committed
    # the lumbar slacks are calibrated, the thoracic ones assumed
    assert committed["ligament.L3-L4.slack"].source.startswith("calibrated")
    assert "ligament.T5-T6.slack" not in committed
    # directions without data are labelled; thoracic flexion/extension and lateral bending are fitted
    # to the Wilke 2017 ranges (the target and the fit error named)
    for name in ("disc.T5-T6.k_flexion", "disc.T1-T2.k_flexion", "disc.T9-T10.k_lateral_bending"):
        assert committed[name].source.startswith("calibrated") and WILKE_ROM in committed[name].source
        assert "band midpoint" in committed[name].source and RMS_ERROR.search(committed[name].source)
    assert "ASSUMPTION: symmetric split" in committed["segment.T5-T6.k_flexion"].source
    assert committed["disc.T12-L1.k_flexion"].source.startswith("ASSUMPTION")
    assert committed["disc.T12-L1.k_axial_rotation"].source.startswith("ASSUMPTION")
    assert committed["disc.L3-L4.k_axial"].source.startswith("ASSUMPTION")
    assert committed["disc.L3-L4.k_flexion"].source.startswith("calibrated")


def test_linear_bushing_rotates_by_moment_over_stiffness(model):
    # L5-S1 has no ligaments: the disc alone, exactly linear
    moments, rotations = segment_rotations(model, "L5-S1", "lateral_bending", 10.0, load_steps=2)
    k = model.value("disc.L5-S1.k_lateral_bending")
    assert rotations[-1] == pytest.approx(np.degrees(10.0 / k), rel=1e-6)


def test_thoracolumbar_ligaments_and_facets_stiffen_the_segment(model):
    """L4-L5: the posterior ligaments engage after the calibrated slack, so the flexion curve stiffens
    (secant stiffness grows with the moment) and the segment is far stiffer than its disc alone; the
    facets close in extension (compression-only contact); without ligaments and facets
    (BuildOptions.ligaments False) the response is the linear disc."""
    moments, rotations = segment_rotations(model, "L4-L5", "flexion_extension", 10.0, load_steps=10)
    secant = moments[1:] / np.radians(rotations[1:])
    assert secant[-1] > 1.2 * secant[0]
    k_disc = model.value("disc.L4-L5.k_flexion")
    assert np.radians(rotations[-1]) < 0.5 * 10.0 / k_disc
    built = build(model, BuildOptions(bodies=["L4", "L5"], fixed_body="L5", rib_cage=False))
    assert {f.level for f in built.facets} == {"L4-L5"} and {f.side for f in built.facets} == {"left", "right"}
    assert not any(lig.kind.startswith("JC") for lig in built.ligaments)  # no thoracolumbar capsules
    # thoracic ligaments (no slack) take part from the start: the disc is softer than the segment law
    assert model.value("disc.T5-T6.k_flexion") < model.value("segment.T5-T6.k_flexion")


@pytest.fixture(scope="module")
def errors(model):
    return error_table(model)


def test_error_table_covers_every_data_set(errors):
    lumbar = errors[errors["level"].isin(["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"])]
    assert len(lumbar) == 15 and set(lumbar["direction"]) == {"flexion_extension", "lateral_bending", "axial_rotation"}
    thoracic = errors[errors["level"].str.startswith("T")]
    assert set(thoracic["direction"]) == {"axial_rotation", "axial_tension", "axial_compression",
                                          "flexion_extension", "lateral_bending"}
    assert len(thoracic) == 55
    ranges = thoracic[thoracic["quantity"] == "range_of_motion"]
    assert len(ranges) == 22 and set(ranges["direction"]) == {"flexion_extension", "lateral_bending"}
    assert np.all(np.isfinite(errors["rms_error"]))


def test_calibration_errors_within_what_a_linear_bushing_allows(errors):
    rotation = errors[errors["unit"] == "deg"]
    assert rotation[rotation["level"].str.startswith("T")]["rms_error_deg"].max() < 0.6  # Wilke 2017
    assert rotation[rotation["level"].str.startswith("L")]["rms_error_deg"].max() < 3.0  # Yamamoto 1989
    # Panjabi 1976, mm at 160 N: one linear disc cannot err by less than half the measured tension /
    # compression difference (up to 0.094 mm, T1-T2), and the ligaments stiffen tension only; the
    # least-squares fit balances the two errors (opposite signs), and both stay below 0.12 mm
    axial = errors[errors["unit"] == "mm"]
    for level, pair in axial.groupby("level"):
        assert pair["error_at_max_load"].prod() < 0, level
        assert pair["rms_error"].max() < 0.12, level
    # a linear least-squares fit errs on both sides of the data, not all on one: over the lumbar
    # levels the flexion / extension error at the largest load has both signs, and stays below 4 deg
    lumbar_fe = rotation[rotation["level"].str.startswith("L") & (rotation["direction"] == "flexion_extension")]
    assert len(lumbar_fe) == 5
    assert (lumbar_fe["error_at_max_load"] > 0).any() and (lumbar_fe["error_at_max_load"] < 0).any()
    assert (lumbar_fe["error_at_max_load"].abs() < 4.0).all()


def test_thoracic_ranges_of_motion_meet_the_wilke_bands(errors):
    """Every thoracic level's full range at +-7.5 Nm (2-body static model, disc + ligaments + facets)
    lies in the Wilke 2017 band and within 0.05 deg of its midpoint, the fit target (the 1-D fit is
    exact; the later axial-rotation disc fit of the same level moves the range by < 0.02 deg
    through the coupling of the ligaments and facets); the range is the rotation at +7.5 Nm minus
    that at -7.5 Nm, and both have the sign of the moment."""
    ranges = errors[errors["quantity"] == "range_of_motion"]
    for row in ranges.itertuples():
        assert row.reference_lower <= row.model_at_max_load <= row.reference_upper, (row.level, row.direction)
        assert abs(row.model_at_max_load - row.reference_at_max_load) < 0.05, (row.level, row.direction)
        assert row.model_at_positive_load > 0 > row.model_at_negative_load, (row.level, row.direction)
        assert row.model_at_max_load == pytest.approx(row.model_at_positive_load - row.model_at_negative_load)
    # T1-T2 is the most mobile level in flexion/extension (14 deg against 6-8 deg)
    fe = ranges[ranges["direction"] == "flexion_extension"].set_index("level")["model_at_max_load"]
    assert fe.idxmax() == "T1-T2" and fe["T1-T2"] > 1.5 * fe.drop("T1-T2").max()


def test_thoracic_lateral_bending_is_mirror_symmetric(errors):
    """Left and right lateral bending of the symmetric segment give the same magnitude (1e-3 deg)."""
    lateral = errors[(errors["quantity"] == "range_of_motion") & (errors["direction"] == "lateral_bending")]
    assert (lateral["model_at_positive_load"] + lateral["model_at_negative_load"]).abs().max() < 1e-3


def test_thoracic_segment_law_takes_half_the_range_each_way(model):
    """segment.<level>.k_* of the fitted thoracic directions = 2 M / range (symmetric split)."""
    for target in rom_targets().itertuples():
        key = "k_flexion" if target.direction == "flexion_extension" else "k_lateral_bending"
        k = model.value(f"segment.{target.level}.{key}")
        assert np.degrees(target.moment_Nm / k) == pytest.approx(target.target_deg / 2, rel=1e-5)


def test_rotation_range_grows_as_the_disc_softens(model):
    """Monotonicity of the fitted quantity: halving the T5-T6 disc flexion stiffness widens the range."""
    import copy
    from spine_model.model.parameters import Parameter
    base = rotation_range(model, "T5-T6", "flexion_extension", 7.5)[2]
    softer = copy.copy(model)
    softer.parameters = dict(model.parameters)
    old = model.parameters["disc.T5-T6.k_flexion"]
    softer.parameters[old.name] = Parameter(old.name, old.value / 2, old.unit, old.min, old.max, "test")
    assert rotation_range(softer, "T5-T6", "flexion_extension", 7.5)[2] > base + 0.1


def test_wilke_range_table_errors_name_the_file_and_what_is_missing(tmp_path):
    from pathlib import Path
    repo = REPO
    target = tmp_path / WILKE_ROM
    target.parent.mkdir(parents=True)
    table = pd.read_csv(repo / WILKE_ROM)
    table.drop(columns=["band_high_deg"]).to_csv(target, index=False)
    with pytest.raises(ValueError, match=r"ranges\.csv: missing columns \['band_high_deg'\]"):
        rom_targets(tmp_path)
    table[table["level"] != "T5-T6"].to_csv(target, index=False)
    with pytest.raises(ValueError, match=r"ranges\.csv: expected one row per level.*T5-T6"):
        rom_targets(tmp_path)
    bad = table.copy()
    bad.loc[0, "band_low_deg"] = 20.0
    bad.to_csv(target, index=False)
    with pytest.raises(ValueError, match="band_low_deg must be"):
        rom_targets(tmp_path)


def test_range_of_motion_validation_rows_use_the_source_band():
    """A range row passes inside the Wilke band and fails outside it (the band, not the +-1.5 deg
    calibration band of the data-point rows)."""
    item = {"level": "T5-T6", "direction": "flexion_extension", "quantity": "range_of_motion", "unit": "deg",
            "n_points": 1, "rms_error": 0.0, "max_load": 7.5, "load_unit": "Nm", "error_at_max_load": 0.0,
            "model_at_max_load": 7.0, "reference_at_max_load": 7.0, "reference_lower": 6.0, "reference_upper": 8.0,
            "model_at_positive_load": 3.6, "model_at_negative_load": -3.4, "source": WILKE_ROM}
    tolerances = {"thoracolumbar_rotation_error_deg": {"lower": -1.5, "upper": 1.5, "source": "x"},
                  "thoracolumbar_axial_error_mm": {"lower": -0.1, "upper": 0.1, "source": "x"}}
    inside, = thoracolumbar_rows(pd.DataFrame([item]), tolerances)
    assert inside["status"] == "pass" and (inside["lower"], inside["upper"]) == (6.0, 8.0)
    assert inside["quantity"] == "range of motion at +/-7.5 Nm, flexion_extension"
    outside, = thoracolumbar_rows(pd.DataFrame([{**item, "model_at_max_load": 8.4}]), tolerances)
    assert outside["status"] == "fail"


def test_sagittal_range_of_motion_yardstick():
    """One-direction sagittal ranges: thoracic half the Wilke full range, lumbar Yamamoto at 10 Nm,
    T12-L1 the smaller neighbour; every level T1-T2 ... L5-S1 in both directions, positive."""
    ranges = sagittal_range_of_motion().set_index(["level", "direction"])
    assert len(ranges) == 2 * len(THORACOLUMBAR_LEVELS) and (ranges["rotation_deg"] > 0).all()
    assert ranges.loc[("T1-T2", "extension"), "rotation_deg"] == pytest.approx(7.0)
    assert ranges.loc[("T5-T6", "flexion"), "rotation_deg"] == pytest.approx(3.5)
    assert ranges.loc[("L1-L2", "extension"), "rotation_deg"] == pytest.approx(4.3)  # Yamamoto 1989, -10 Nm
    assert ranges.loc[("L1-L2", "flexion"), "full_range_deg"] == pytest.approx(5.8 + 4.3)
    for direction in ("flexion", "extension"):
        assert ranges.loc[("T12-L1", direction), "rotation_deg"] == min(
            ranges.loc[("T11-T12", direction), "rotation_deg"], ranges.loc[("L1-L2", direction), "rotation_deg"])


def test_rotation_multiples_scale_with_the_peak_and_name_missing_metrics():
    ranges = sagittal_range_of_motion()
    metrics = pd.DataFrame([{"metric": f"max_{r.direction}_{r.level}_deg", "value": r.rotation_deg, "unit": "deg"}
                            for r in ranges.itertuples()])
    table = rotation_multiples(metrics, ranges)
    assert np.allclose(table["multiple"], 1.0)
    doubled = rotation_multiples(metrics.assign(value=2 * metrics["value"]), ranges)
    assert np.allclose(doubled["multiple"], 2.0) and (doubled["full_range_multiple"] < doubled["multiple"]).all()
    with pytest.raises(KeyError, match="max_extension_T5-T6_deg"):
        rotation_multiples(metrics[metrics["metric"] != "max_extension_T5-T6_deg"], ranges)


# --- stage 3: cases ---------------------------------------------------------------------------------
def test_rear_impact_does_not_move_before_the_pulse(model):
    delayed = Pulse(np.array([0.03, 0.08, 0.13]), np.array([0.0, 2.5 * 9.81, 0.0]), "delayed")
    series, metrics, info = whole_spine.run_rear_impact(model, delayed, SHORT)
    for upper, lower in zip(WHOLE_SPINE_BODIES[:-1], WHOLE_SPINE_BODIES[1:]):
        assert f"rotation_{upper}-{lower}_deg" in series
    for column in ("t1_x_mm", "t1_z_mm", "t1_rotation_deg", "head_rotation_deg", "head_x_mm", "head_z_mm",
                   "head_rotation_t1_deg", "sacrum_accel_g", "head_accel_x_g"):
        assert column in series
    motion = series.filter(regex="^rotation_|^head_rotation|^head_[xz]_mm|^t1_")
    change = (motion - motion.iloc[0]).abs()
    before = series["time_ms"] <= 30.0
    assert change[before].to_numpy().max() < 1e-6
    assert change[~before].to_numpy().max() > 1e-3  # ... and does move once the pulse acts
    # rear impact: the sacrum is pushed forward, the trunk lags behind (T1 moves rearward)
    assert series["t1_x_mm"].iloc[-1] < 0


def test_whiplash_at_t1_of_the_whole_spine_equals_the_cervical_case(model):
    pulse = triangular_pulse(8.5, 105.0)
    settings = SolverSettings(end_time=0.1, step_size=1e-4, output_period=1e-3)
    for drive, tolerance in (("dalembert", 1e-5), ("motion", 1e-2)):
        difference, whole, cervical = whole_spine.run_whole_spine_whiplash_consistency(model, pulse, settings,
                                                                                       drive=drive)
        assert cervical["head_x_mm"].abs().max() > 10  # there is motion to compare
        assert difference["max_abs_diff_head_rotation_deg"] < tolerance  # deg
        assert difference["max_abs_diff_head_x_mm"] < tolerance  # mm
        assert difference["max_abs_diff_head_z_mm"] < tolerance
        assert difference["max_abs_diff_level_rotation_deg"] < tolerance


def test_pulse_displacement_is_the_double_integral():
    pulse = triangular_pulse(8.5, 105.0)
    motion = whole_spine.pulse_displacement(pulse)
    delta_v = 0.5 * pulse.acceleration.max() * 0.105
    assert motion(0.105)[0] == pytest.approx(delta_v * 0.105 / 2, rel=1e-9)  # symmetric triangle
    assert motion(0.2)[0] - motion(0.15)[0] == pytest.approx(delta_v * 0.05, rel=1e-9)


def test_whole_spine_vertical_loading(model):
    compression = whole_spine.whole_spine_vertical_loading(model, 100.0, "compression", load_steps=5)
    tension = whole_spine.whole_spine_vertical_loading(model, 100.0, "tension", load_steps=5)
    assert compression["force_N"].iloc[-1] == pytest.approx(-100.0)
    assert compression["t1_z_mm"].iloc[-1] < 0 < tension["t1_z_mm"].iloc[-1]
    assert np.all(np.diff(compression["t1_z_mm"]) < 0)
    levels = [c for c in compression if c.startswith("rotation_")]
    assert len(levels) == 17 and levels[-1] == "rotation_L5-S1_deg"
    with pytest.raises(ValueError):
        whole_spine.whole_spine_vertical_loading(model, 100.0, "shear")


@pytest.mark.slow
def test_rear_impact_at_8g5_runs_to_300ms_and_stays_bounded(model):
    """The strongest bench-top pulse on the whole spine at the production step: completes, finite,
    and the trunk is driven rearward relative to the sacrum. (Speed is measured by
    spine_model/studies/benchmark.py, not here.)"""
    series, metrics, info = whole_spine.run_rear_impact(model, triangular_pulse(8.5, 105.0),
                                                        SolverSettings(end_time=0.3, step_size=1e-4,
                                                                       output_period=5e-4))
    assert series["time_ms"].iloc[-1] == pytest.approx(300.0)
    assert np.isfinite(series.to_numpy(dtype=float)).all()
    assert series["t1_x_mm"].min() < -10.0


PLAUSIBLE_MULTIPLE = 1.5  # issue 17 section 4: no level beyond 1.5x its range of motion (engineering limit)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason=(
    "issue 17 section 4, measured on this version at 4.5 g: T1-T2 extends 24.1 deg, 3.4x its one-direction "
    "range of 7.0 deg (half the Wilke 2017 14 deg at +-7.5 Nm), and 8 thoracic levels exceed 1.5x (before the "
    "three-plane thoracic fit: 3.1x at T3-T4). The thorax bends back over the assumed spinous-tip seat back of "
    "this sacrum-driven run (whole_spine.run_rear_impact, no longer a pipeline case); the seated occupant of "
    "spine_model.cases.seat is checked in tests/physics/test_seat.py"))
def test_rear_impact_no_thoracolumbar_level_beyond_1_5x_its_range(model):
    """Plausibility: at 4.5 g (production step) every thoracolumbar level's peak flexion and extension
    stays within 1.5x its measured one-direction sagittal range of motion (thoracic: half the Wilke
    2017 full range at +-7.5 Nm; lumbar: Yamamoto 1989 at +-10 Nm; sagittal_range_of_motion)."""
    _, metrics, _ = whole_spine.run_rear_impact(model, triangular_pulse(4.5, 105.0),
                                                SolverSettings(end_time=0.3, step_size=1e-4, output_period=5e-4))
    multiples = rotation_multiples(metrics, sagittal_range_of_motion())
    worst = multiples.loc[multiples["multiple"].idxmax()]
    assert worst["multiple"] <= PLAUSIBLE_MULTIPLE, (
        f"{worst['level']} {worst['direction']}: {worst['peak_deg']:.1f} deg = {worst['multiple']:.2f}x its range "
        f"{worst['range_deg']:.2f} deg\n" + multiples.drop(columns="source").round(2).to_string())


def test_seat_back_touches_at_rest_and_supports_the_trunk(model):
    """The seat back touches the most posterior spinous tip at t = 0 (gaps >= 0) and takes part in
    the rest equilibrium (no motion at t = 0); in a rear impact it keeps T1 far closer to the
    sacrum than a free trunk does."""
    from spine_model.cases.whole_spine import SeatBack, run_rear_impact

    seat = SeatBack(model)
    gaps = [seat.gap(body) for body in seat.points]
    assert min(gaps) == pytest.approx(0.0, abs=1e-12) and all(g >= 0.0 for g in gaps)
    settings = SolverSettings(end_time=0.12, step_size=1e-4, output_period=1e-3)
    supported, _, _ = run_rear_impact(model, triangular_pulse(4.5, 105.0), settings, seat_back=True)
    free, _, _ = run_rear_impact(model, triangular_pulse(4.5, 105.0), settings, seat_back=False)
    assert abs(supported["t1_x_mm"].iloc[0]) < 1e-6  # at rest at t = 0
    assert supported["t1_x_mm"].min() > 0.5 * free["t1_x_mm"].min()  # less than half the free excursion


def test_symbolic_seat_back_law_equals_the_python_law(model):
    """The seat-back contacts as Exudyn symbolic user functions (builder.symbolic_contact_function)
    give the motion of the Python user functions calling spine_model.laws.tissue.facet_contact_force:
    L3-L4 on a fixed L5 with the seat back at L3 and L4, pushed back into it by an extension moment
    and a posterior force, fast enough for the contact damping to act. Tolerance 1e-9 m (round-off
    of the same expressions)."""
    from spine_model.cases.whole_spine import SeatBack

    def push(t):
        return np.array([-200.0 * np.sin(2 * np.pi * 10.0 * t) ** 2, 0.0, 0.0])

    settings = SolverSettings(end_time=0.05, step_size=1e-4, output_period=1e-3)
    runs = []
    for symbolic in (True, False):
        seat = SeatBack(model, bodies=("L3", "L4"), symbolic=symbolic)
        built = build(model, BuildOptions(bodies=["L3", "L4", "L5"], fixed_body="L5", rib_cage=False,
                                          body_forces={"L3": push}, attachments=(seat,)))
        runs.append((seat, built, whole_spine.run_dynamic(built, settings, context="seat back check")))
    (seat, built, symbolic_run), (_, _, python_run) = runs
    from spine_model.mbs.simulate import point_trajectory
    tip = point_trajectory(symbolic_run["positions"], symbolic_run["rotations"], built, "L3", seat.points["L3"])
    assert tip[:, 0].min() < seat.plane_x - 1e-4  # the spinous tip presses > 0.1 mm into the seat back
    assert np.abs(symbolic_run["positions"]["L3"] - python_run["positions"]["L3"]).max() < 1e-9


def test_rear_impact_with_thoracolumbar_muscles_starts_at_rest_and_muscles_pull(model):
    """'passive': the 126 thoracolumbar muscles (MyoTorso erector spinae and multifidus) take part in
    the rest equilibrium (no motion before the pulse) and pull at rest (every muscle tension > 0, at
    the minimum activation); with their resting moments balanced by the postural moments the seated
    posture stays within 1 deg per thoracolumbar level and 6 deg per cervical level of the reference
    (what remains: the muscles' compression of the column, which the moment pairs do not cancel)."""
    delayed = Pulse(np.array([0.03, 0.08, 0.13]), np.array([0.0, 2.5 * 9.81, 0.0]), "delayed")
    series, _, info = whole_spine.run_rear_impact(model, delayed, SHORT, muscles="passive")
    motion = series.filter(regex="^rotation_|^head_rotation|^head_[xz]_mm|^t1_")
    change = (motion - motion.iloc[0]).abs()
    assert change[series["time_ms"] <= 30.0].to_numpy().max() < 1e-6
    assert change[series["time_ms"] > 30.0].to_numpy().max() > 1e-3
    tensions = series.filter(regex="^muscle_force_")
    assert tensions.shape[1] == 126 and (tensions.iloc[0] > 0).all()
    rest = info.equilibrium
    rotations = dict(rest.rotations)
    rotations = {b: rotations[b][None] for b in WHOLE_SPINE_BODIES}
    deviation = {f"{u}-{l}": np.degrees(np.abs(relative_rotations(rotations, u, l)[-1])).max()
                 for u, l in zip(WHOLE_SPINE_BODIES[:-1], WHOLE_SPINE_BODIES[1:])}
    assert max(v for k, v in deviation.items() if k in THORACOLUMBAR_LEVELS) < 1.0
    assert max(deviation.values()) < 6.0
    # the run starts from that equilibrium (sagittal: the flexion angle is the largest component)
    assert abs(series["rotation_T5-T6_deg"].iloc[0]) == pytest.approx(deviation["T5-T6"], abs=1e-6)
    with pytest.raises(ValueError, match="muscles"):
        whole_spine.run_rear_impact(model, delayed, SHORT, muscles="active")


def test_thoracolumbar_muscle_coupling_explicit_equals_semi_implicit(model):
    """The thoracolumbar muscles use the explicit coupling (faster); on the heavy trunk bodies it
    must give the semi-implicit result (the cervical default) to within 1e-3 deg."""
    pulse = Pulse(np.array([0.0, 0.03, 0.06]), np.array([0.0, 4.5 * 9.81, 0.0]), "short")
    runs = [whole_spine.run_rear_impact(model, pulse, SHORT, muscles="passive", muscle_coupling=coupling)[0]
            for coupling in ("explicit", "semi-implicit")]
    columns = [c for c in runs[0] if c.startswith("rotation_")]
    assert runs[0][columns].abs().to_numpy().max() > 0.5  # the pulse moves the spine
    assert np.abs(runs[0][columns].to_numpy() - runs[1][columns].to_numpy()).max() < 1e-3
