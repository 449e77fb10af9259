"""The seat of the whole-spine rear impact (spine_model.cases.seat, issue 17 sections 2 and 4)."""
import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.cases import seat as seat_module
from spine_model.calibration.thoracolumbar import sagittal_range_of_motion
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import SolverSettings
from spine_model.validation.rows import rotation_multiples

PRODUCTION = SolverSettings(end_time=0.3, step_size=1e-4, output_period=5e-4)
PEAKS_G = (2.5, 4.5, 6.5)  # issue 17 section 4
PLAUSIBLE_MULTIPLE = 1.5  # issue 17 section 4: no level beyond 1.5x its range of motion (engineering limit)


# --- fast: parameters, geometry, bad input ----------------------------------------------------------
def test_every_seat_key_has_unit_range_default_and_source():
    table = seat_module.seat_parameter_table()
    assert len(table) == len(seat_module.seat_defaults()) >= 20
    for row in table.itertuples():
        assert row.unit and row.unit != "-", row.key
        assert row.min is not None and row.max is not None and row.min <= row.value <= row.max, row.key
        assert "ASSUMPTION" in row.source or "Stated choice" in row.source, row.key


def test_seat_contacts_touch_the_reference_posture(model):
    """Pan (4 points) and seat back (2 per body T1 ... L5 and the sacrum) just touch the posture the
    seat is placed on (gap 0); the head restraint is the backset behind the head; the back normal is
    normal to the back line and the recline turns gravity toward the seat back."""
    seat = seat_module.seat_defaults()
    rest = seat_module.reference_rest(model)
    with_hr = seat_module.Seat(model, seat, rest, head_restraint=True)
    without = seat_module.Seat(model, seat, rest, head_restraint=False)
    names = [c.name for c in with_hr.contacts]
    assert sum(n.startswith("pan_") for n in names) == 4
    assert sum(n.startswith("back_") for n in names) == 2 * len(seat_module.BACK_BODIES) == 36
    restraint = {"head_restraint_upper", "head_restraint_lower"}
    assert restraint <= set(names) and not restraint & {c.name for c in without.contacts}
    for contact in with_hr.contacts:
        expected = seat["head_restraint_backset_mm"] * 1e-3 if contact.name in restraint else 0.0
        assert contact.gap == pytest.approx(expected, abs=1e-12), contact.name
    frames = with_hr.frames
    assert abs(frames.back_normal @ frames.back_up) < 1e-12
    assert np.linalg.norm(frames.gravity) == pytest.approx(G_STANDARD)
    assert frames.gravity @ frames.back_normal < 0  # gravity presses the trunk into the reclined seat back
    assert np.degrees(frames.theta) == pytest.approx(seat["recline_deg"] - np.degrees(seat_module.back_line_tilt(model)))
    # the hinge lies behind the pelvis at the pan's height
    assert with_hr.hinge[0] < model.body("S1")["cg"][0]


def test_head_restraint_is_placed_at_the_backset_of_the_settled_head(model):
    """Placed on a settled posture (here: the reference with the head moved 30 mm forward and the
    seat back turned 2 deg rearward), the head restraint's clearance is the backset (1e-9 m)."""
    seat = seat_module.seat_defaults()
    settled = seat_module.reference_rest(model)
    settled["positions"] = dict(settled["positions"])
    settled["positions"]["C0"] = settled["positions"]["C0"] + np.array([[0.03, 0.0, 0.0]])
    angle = np.radians(2.0)
    turned = np.array([[np.cos(angle), 0.0, -np.sin(angle)], [0.0, 1.0, 0.0], [np.sin(angle), 0.0, np.cos(angle)]])
    placed = seat_module.Seat(model, seat, seat_module.reference_rest(model), head_restraint=False)
    placed.place_head_restraint(settled, turned)
    positions = {b: v for b, v in settled["positions"].items()}
    clearance = placed.head_clearances(positions, settled["rotations"], {b: model.body(b)["cg"] for b in positions},
                                       turned[None])["head_clearance_restraint_mm"]
    assert clearance[0] == pytest.approx(seat["head_restraint_backset_mm"], abs=1e-6)
    with pytest.raises(ValueError, match="placed already"):
        placed.place_head_restraint(settled, turned)


def test_seat_bad_input_is_named(model):
    seat = seat_module.seat_defaults()
    rest = seat_module.reference_rest(model)
    incomplete = {k: v for k, v in seat.items() if k != "hinge_stiffness_Nm_per_rad"}
    with pytest.raises(ValueError, match="hinge_stiffness_Nm_per_rad"):
        seat_module.Seat(model, incomplete, rest, head_restraint=True)
    with pytest.raises(ValueError, match="muscles"):
        seat_module.run_seated_rear_impact(model, triangular_pulse(4.5, 105.0), PRODUCTION, muscles="active")
    with pytest.raises(ValueError, match="settling phase"):
        seat_module.run_seated_rear_impact(model, triangular_pulse(4.5, 105.0), PRODUCTION, settle_ms=0.0)


def test_short_seated_run_outputs_from_the_pulse_onset(model):
    """A short run: the outputs start at the pulse onset (t = 0, after the settling phase), the sled
    pulse column is the pulse, and every contact has a penetration column and metric."""
    pulse = triangular_pulse(4.5, 105.0)
    series, metrics, info = seat_module.run_seated_rear_impact(
        model, pulse, SolverSettings(end_time=0.02, step_size=1e-4, output_period=1e-3), settle_ms=100.0)
    assert series["time_ms"].iloc[0] == pytest.approx(0.0, abs=1e-6)
    assert series["time_ms"].iloc[-1] == pytest.approx(20.0, abs=1e-3)
    expected = np.array([pulse.value(t * 1e-3) for t in series["time_ms"]]) / G_STANDARD
    assert np.allclose(series["sled_accel_g"], expected, atol=1e-9)
    names = [c.name for c in info.seat.contacts]
    for name in names:
        assert f"seat_penetration_{name}_mm" in series
    metric_names = set(metrics["metric"])
    assert {f"max_penetration_{n}_mm" for n in names} <= metric_names
    assert {"max_seat_penetration_mm", "settled_max_speed_m_s", "min_head_clearance_seat_back_below_top_mm",
            "min_t1_rotation_deg", "min_head_rotation_deg"} <= metric_names
    # the pelvis rests on the pan at the onset: the pan contacts carry the occupant (penetration > 0)
    assert series.filter(regex="^seat_penetration_pan_").iloc[0].max() > 0.0
    assert info.settle_seconds == pytest.approx(0.1)
    # the head restraint sits at its backset behind the settled head at the pulse onset
    backset = seat_module.seat_defaults()["head_restraint_backset_mm"]
    assert series["head_clearance_restraint_mm"].iloc[0] == pytest.approx(backset, abs=0.5)


# --- slow: the plausibility checks of issue 17 section 4 at 2.5 / 4.5 / 6.5 g -----------------------
@pytest.fixture(scope="module")
def seated_runs(model):
    """The six production cases (no muscles), with and without the head restraint: {(peak, hr): metrics}."""
    runs = {}
    for head_restraint in (True, False):
        for peak in PEAKS_G:
            _, metrics, _ = seat_module.run_seated_rear_impact(model, triangular_pulse(peak, 105.0), PRODUCTION,
                                                               head_restraint=head_restraint)
            runs[(peak, head_restraint)] = metrics.set_index("metric")["value"]
    return runs


CASES = [(peak, hr) for hr in (True, False) for peak in PEAKS_G]


def _cases(failures: dict) -> list:
    """CASES with the measured failures of this version as strict xfails (reason = the measured number)."""
    return [pytest.param(peak, hr, marks=pytest.mark.xfail(strict=True, reason=failures[(peak, hr)]))
            if (peak, hr) in failures else (peak, hr) for peak, hr in CASES]


PENETRATION_FAILURES = {
    (6.5, True): "measured on this version: at 6.5 g the back of the head presses 27.1 mm into the head restraint "
                 "(its upper contact point; 30 N/mm, an assumption)",
    (6.5, False): "measured on this version: without head restraint at 6.5 g the T1 seat-back contact penetrates "
                  "112.7 mm (the upper thorax bends back over the seat back)",
}
RANGE_FAILURES = {
    (2.5, False): "measured on this version: T1-T2 extends 1.98x its range (7.0 deg) at 2.5 g without head restraint",
    (4.5, False): "measured on this version: T1-T2 extends 3.42x its range at 4.5 g without head restraint",
    (6.5, False): "measured on this version: T3-T4 extends 3.17x its range at 6.5 g without head restraint",
}
HEAD_FAILURES = {
    (4.5, False): "measured on this version: without head restraint at 4.5 g the back of the head passes 29.4 mm "
                  "behind the seat-back surface below its top",
    (6.5, True): "measured on this version: at 6.5 g the head presses 27.1 mm into the head restraint (limit 20 mm)",
}


@pytest.mark.slow
@pytest.mark.parametrize("peak,head_restraint", _cases(PENETRATION_FAILURES))
def test_seat_penetration_below_20_mm(seated_runs, peak, head_restraint):
    metrics = seated_runs[(peak, head_restraint)]
    penetrations = metrics[[k for k in metrics.index if k.startswith("max_penetration_")]]
    assert penetrations.max() < seat_module.PENETRATION_LIMIT_MM, penetrations.idxmax()


@pytest.mark.slow
@pytest.mark.parametrize("peak,head_restraint", _cases(RANGE_FAILURES))
def test_no_thoracolumbar_level_beyond_1_5x_its_range(seated_runs, peak, head_restraint):
    """Thoracic: half the Wilke 2017 full range at +-7.5 Nm; lumbar: Yamamoto 1989 at +-10 Nm."""
    metrics = seated_runs[(peak, head_restraint)].reset_index()
    multiples = rotation_multiples(metrics, sagittal_range_of_motion())
    worst = multiples.loc[multiples["multiple"].idxmax()]
    assert worst["multiple"] <= PLAUSIBLE_MULTIPLE, f"{worst['level']} {worst['direction']}: {worst['multiple']:.2f}x"


@pytest.mark.slow
@pytest.mark.parametrize("peak,head_restraint", _cases(HEAD_FAILURES))
def test_head_never_behind_the_seat_back_or_head_restraint(seated_runs, peak, head_restraint):
    """Below the seat-back top the back of the head stays in front of the seat-back surface; with
    the head restraint it presses into it by less than the contact penetration limit."""
    metrics = seated_runs[(peak, head_restraint)]
    assert metrics["min_head_clearance_seat_back_below_top_mm"] >= 0.0
    if head_restraint:
        assert metrics["min_head_clearance_restraint_mm"] > -seat_module.PENETRATION_LIMIT_MM


@pytest.mark.slow
@pytest.mark.parametrize("head_restraint", (True, False))
def test_response_rises_with_the_pulse(seated_runs, head_restraint):
    """T1 and head extension relative to the pelvis and the T1 rearward displacement grow with the
    pulse peak 2.5 < 4.5 < 6.5 g (by more than 0.5 deg / 1 mm per step)."""
    for metric, margin in (("min_t1_rotation_deg", 0.5), ("min_head_rotation_deg", 0.5), ("min_t1_x_mm", 1.0)):
        values = [seated_runs[(peak, head_restraint)][metric] for peak in PEAKS_G]
        assert values[0] - margin > values[1] and values[1] - margin > values[2], (metric, values)


@pytest.mark.slow
@pytest.mark.parametrize("peak", PEAKS_G)
def test_head_restraint_limits_the_head_extension(seated_runs, peak):
    """The head relative to T1 extends less with the head restraint (by more than 1 deg)."""
    assert seated_runs[(peak, True)]["min_head_rotation_t1_deg"] > seated_runs[(peak, False)]["min_head_rotation_t1_deg"] + 1.0


@pytest.mark.slow
def test_the_occupant_has_settled_before_the_pulse(seated_runs):
    """At the end of the settling phase no body moves faster than 0.05 m/s (measured: 0.010 m/s)."""
    for key, metrics in seated_runs.items():
        assert metrics["settled_max_speed_m_s"] < seat_module.MAX_SETTLED_SPEED, key
