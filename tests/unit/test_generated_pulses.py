"""Half-sine and trapezoidal pulses given by their velocity change: the velocity change, peak and
duration as requested (closed forms), bad definitions rejected with the config key named, and the
written input.csv read back as a measured pulse gives the same pulse and the same case."""
import math

import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.cases.registry import CaseRegistry, PulseSpec
from spine_model.cases.config import ConfigError, validate_config
from spine_model.loading.pulses import (HALF_SINE_SAMPLES, KMH, PulseError, half_sine_pulse, pulse_table,
                                        read_pulse_csv, trapezoidal_pulse, velocity_change)

DELTA_V = 15.76 * KMH  # [m/s]


def integral(pulse, step=1e-6):
    """Velocity change by brute-force quadrature of the pulse function (independent of its samples)."""
    t = np.arange(0.0, pulse.time_s[-1] + 2 * step, step)
    return np.trapezoid([pulse.value(x) for x in t], t)


def test_kmh_conversion():
    assert 36.0 * KMH == pytest.approx(10.0, rel=1e-15)


def test_half_sine_by_duration_has_the_velocity_change_and_the_closed_form_peak():
    pulse = half_sine_pulse(DELTA_V, duration_ms=105.0)
    assert pulse.time_s[-1] == pytest.approx(0.105, rel=1e-15)
    assert pulse.peak_g * G_STANDARD == pytest.approx(math.pi * DELTA_V / (2 * 0.105), rel=1e-12)  # A = pi dv / 2T
    # the tabulated pulse (linear interpolation) falls short of the sine by (pi / (n - 1))^2 / 12
    shortfall = (math.pi / (HALF_SINE_SAMPLES - 1)) ** 2 / 12
    assert velocity_change(pulse)[-1] == pytest.approx(DELTA_V * (1 - shortfall), rel=1e-9)
    assert integral(pulse) == pytest.approx(DELTA_V, rel=1e-5)
    # a sine: the value at a quarter of the duration is A sin(pi / 4)
    assert pulse.value(0.105 / 4) == pytest.approx(pulse.peak_g * G_STANDARD * math.sin(math.pi / 4), rel=1e-6)
    assert pulse.value(0.2) == 0.0


def test_half_sine_by_peak_has_the_closed_form_duration():
    pulse = half_sine_pulse(DELTA_V, peak_g=6.0)
    assert pulse.peak_g == pytest.approx(6.0, rel=1e-12)
    assert pulse.time_s[-1] == pytest.approx(math.pi * DELTA_V / (2 * 6.0 * G_STANDARD), rel=1e-12)
    assert velocity_change(pulse)[-1] == pytest.approx(DELTA_V, rel=1e-6)


def test_trapezoid_by_peak_has_the_velocity_change_and_the_closed_form_duration():
    pulse = trapezoidal_pulse(DELTA_V, rise_ms=20.0, fall_ms=30.0, peak_g=6.0)
    peak = 6.0 * G_STANDARD
    duration = DELTA_V / peak + 0.5 * (0.020 + 0.030)  # dv = A (T - (rise + fall) / 2)
    assert pulse.time_s[-1] == pytest.approx(duration, rel=1e-12)
    assert pulse.peak_g == pytest.approx(6.0, rel=1e-12)
    assert velocity_change(pulse)[-1] == pytest.approx(DELTA_V, rel=1e-12)  # piecewise linear: exact
    assert integral(pulse) == pytest.approx(DELTA_V, rel=1e-5)
    assert pulse.value(0.010) == pytest.approx(0.5 * peak, rel=1e-9)  # half-way up the rise
    assert pulse.value(duration - 0.015) == pytest.approx(0.5 * peak, rel=1e-9)  # half-way down the fall


def test_trapezoid_by_duration_has_the_closed_form_peak():
    pulse = trapezoidal_pulse(DELTA_V, rise_ms=10.0, fall_ms=10.0, duration_ms=100.0)
    assert pulse.time_s[-1] == pytest.approx(0.1, rel=1e-15)
    assert pulse.peak_g * G_STANDARD == pytest.approx(DELTA_V / (0.1 - 0.01), rel=1e-12)
    assert velocity_change(pulse)[-1] == pytest.approx(DELTA_V, rel=1e-12)


@pytest.mark.parametrize("rise, fall", [(0.0, 20.0), (20.0, 0.0), (0.0, 0.0), (50.0, 50.0)])
def test_trapezoid_steps_and_triangles_keep_the_velocity_change(rise, fall):
    pulse = trapezoidal_pulse(DELTA_V, rise_ms=rise, fall_ms=fall, duration_ms=100.0)
    assert velocity_change(pulse)[-1] == pytest.approx(DELTA_V, rel=1e-12)
    assert np.all(np.diff(pulse.time_s) > 0)
    if rise == 0:  # a step at t = 0
        assert pulse.value(0.0) == pytest.approx(pulse.peak_g * G_STANDARD, rel=1e-12)


@pytest.mark.parametrize("call, message", [
    (lambda: half_sine_pulse(DELTA_V), "exactly one of peak_g and duration_ms"),
    (lambda: half_sine_pulse(DELTA_V, peak_g=6.0, duration_ms=100.0), "exactly one of peak_g and duration_ms"),
    (lambda: half_sine_pulse(-1.0, peak_g=6.0), "delta_v must be a finite number > 0"),
    (lambda: half_sine_pulse(DELTA_V, duration_ms=float("nan")), "duration_ms must be a finite number > 0"),
    (lambda: trapezoidal_pulse(DELTA_V, 60.0, 60.0, duration_ms=100.0), "exceed duration_ms"),
    (lambda: trapezoidal_pulse(DELTA_V, 200.0, 200.0, peak_g=6.0), "the ramps alone"),
    (lambda: trapezoidal_pulse(DELTA_V, -1.0, 10.0, peak_g=6.0), "rise_ms must be a finite number >= 0"),
    (lambda: trapezoidal_pulse(DELTA_V, 10.0, "x", peak_g=6.0), "fall_ms must be a number >= 0"),
])
def test_bad_generator_inputs_are_named(call, message):
    with pytest.raises(PulseError, match=message):
        call()


def _registry(generated):
    return CaseRegistry({**validate_config({}), "generated_pulses": generated})


def test_config_entries_become_cases_and_bad_entries_name_their_key():
    registry = _registry([{"name": "hs", "shape": "half_sine", "delta_v_kmh": 15.76, "duration_ms": 105.0},
                          {"name": "tz", "shape": "trapezoid", "delta_v_kmh": 15.76, "peak_g": 6.0,
                           "rise_ms": 20.0, "fall_ms": 20.0}])
    assert {"whiplash_hs_none", "whiplash_tz_none"} <= set(registry.names("whiplash"))
    assert "whiplash_hs_passive" not in registry.names("whiplash")  # as measured pulses: muscles off
    spec = registry["whiplash_tz_none"].pulse
    assert spec.is_generated and velocity_change(spec.pulse())[-1] == pytest.approx(DELTA_V, rel=1e-12)
    assert "head_kinematics_hs" in registry.case_figures()
    assert PulseSpec(**spec.as_dict()) == spec  # survives the rule params (plain data)
    bad = [
        ({"name": "hs", "shape": "half_sine", "delta_v_kmh": 15.76}, r"generated_pulses\.0'.*exactly one of"),
        ({"name": "tz", "shape": "trapezoid", "delta_v_kmh": 15.76, "peak_g": 6.0},
         r"generated_pulses\.0'.*needs rise_ms and fall_ms"),
        ({"name": "hs", "shape": "half_sine", "delta_v_kmh": 15.76, "peak_g": 6.0, "rise_ms": 5.0},
         "belong to shape 'trapezoid'"),
        ({"name": "8.5g", "shape": "half_sine", "delta_v_kmh": 15.76, "peak_g": 6.0}, r"generated_pulses\.0\.name"),
        ({"name": "hs", "shape": "half_sine", "delta_v_kmh": 0.0, "peak_g": 6.0}, r"generated_pulses\.0\.delta_v_kmh"),
        ({"name": "tz", "shape": "trapezoid", "delta_v_kmh": 15.76, "duration_ms": 30.0, "rise_ms": 20.0,
          "fall_ms": 20.0}, r"generated_pulses\.0'.*exceed duration_ms"),
    ]
    for entry, message in bad:
        with pytest.raises(ConfigError, match=message):
            _registry([entry])


def test_the_schema_rejects_unknown_keys_and_shapes():
    with pytest.raises(ConfigError, match="generated_pulses"):
        validate_config({"generated_pulses": [{"name": "a", "shape": "square", "delta_v_kmh": 10.0, "peak_g": 5.0}]})
    with pytest.raises(ConfigError, match="generated_pulses"):
        validate_config({"generated_pulses": [{"name": "a", "shape": "half_sine", "delta_v_kmh": 10.0,
                                               "peak_g": 5.0, "dv": 1.0}]})


@pytest.mark.parametrize("pulse", [half_sine_pulse(DELTA_V, duration_ms=105.0),
                                   trapezoidal_pulse(DELTA_V, 20.0, 20.0, peak_g=6.0),
                                   trapezoidal_pulse(DELTA_V, 0.0, 10.0, duration_ms=90.0)], ids=["half-sine",
                                                                                                  "trapezoid", "step"])
def test_the_written_input_reads_back_as_the_same_pulse(tmp_path, pulse):
    from spine_model.io import atomic_write_csv
    path = tmp_path / "input.csv"
    atomic_write_csv(path, pulse_table(pulse), float_format="%.17g")  # as spine_model.cases.writer writes it
    table = pd.read_csv(path)
    assert list(table.columns) == ["time_ms", "accel_g", "velocity_m_per_s"]
    assert table["velocity_m_per_s"].iloc[-1] == pytest.approx(velocity_change(pulse)[-1], rel=1e-15)
    again = read_pulse_csv(path)
    assert np.allclose(again.time_s, pulse.time_s, rtol=1e-15, atol=1e-18)
    assert np.allclose(again.acceleration, pulse.acceleration, rtol=1e-14, atol=1e-12)
    probe = np.linspace(0.0, pulse.time_s[-1] * 1.2, 997)
    assert max(abs(again.value(t) - pulse.value(t)) for t in probe) < 1e-10 * pulse.peak_g * G_STANDARD


def test_a_case_rerun_from_its_input_csv_is_the_same_case(tmp_path):
    """The generated case writes input.csv; a measured pulse naming that file gives the same time series."""
    from spine_model.cases.writer import write_whiplash_case
    generated = {"name": "hs", "shape": "half_sine", "delta_v_kmh": 5.0, "duration_ms": 30.0}  # 7.4 g
    whiplash = {"end_time_ms": 40.0, "duration_ms": 30.0, "muscles": ["none"]}  # a short run
    write_whiplash_case(validate_config({"whiplash": whiplash, "generated_pulses": [generated]}), "whiplash_hs_none",
                        tmp_path / "generated")
    written = tmp_path / "generated" / "input.csv"
    assert pd.read_csv(written)["velocity_m_per_s"].iloc[-1] == pytest.approx(5.0 * KMH, rel=1e-6)
    measured = validate_config({"whiplash": whiplash, "measured_pulses": [{"name": "again", "file": str(written)}]})
    write_whiplash_case(measured, "whiplash_again_none", tmp_path / "measured")
    first = pd.read_csv(tmp_path / "generated" / "timeseries.csv")
    second = pd.read_csv(tmp_path / "measured" / "timeseries.csv")
    assert list(first.columns) == list(second.columns) and len(first) == len(second)
    assert np.allclose(first.to_numpy(), second.to_numpy(), rtol=1e-9, atol=1e-9)
    assert first["t1_accel_g"].abs().max() > 7.0  # the pulse acted
    # and it writes the same input again (to the last digits of the ms -> s -> ms round trip)
    assert np.allclose(pd.read_csv(tmp_path / "measured" / "input.csv").to_numpy(), pd.read_csv(written).to_numpy(),
                       rtol=1e-14, atol=1e-15)
