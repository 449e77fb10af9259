"""Pulse definitions and files, configuration validation: clear errors, nothing half-written."""
import numpy as np
import pytest
import yaml

from spine_model import G_STANDARD
from spine_model.cases.config import ConfigError, load_config, validate_config
from spine_model.cases.registry import CaseRegistry
from spine_model.loading.pulses import PulseError, read_pulse_csv, triangular_pulse


def test_triangular_pulse_shape():
    pulse = triangular_pulse(8.5, 105.0)
    assert pulse.value(0.0) == 0.0
    assert pulse.value(0.0525) == pytest.approx(8.5 * G_STANDARD)
    assert pulse.value(0.02625) == pytest.approx(0.5 * 8.5 * G_STANDARD)
    assert pulse.value(0.105) == pytest.approx(0.0)
    assert pulse.value(0.2) == 0.0
    # velocity change of a triangle = peak * duration / 2
    t = np.linspace(0, 0.3, 30001)
    dv = np.trapezoid([pulse.value(x) for x in t], t)
    assert dv == pytest.approx(8.5 * G_STANDARD * 0.105 / 2, rel=1e-4)


@pytest.mark.parametrize("kwargs", [dict(peak_g=8.5, duration_ms=-105.0), dict(peak_g=0.0, duration_ms=105.0),
                                    dict(peak_g=8.5, duration_ms=105.0, peak_time_ms=200.0)])
def test_triangular_pulse_rejects_bad_values(kwargs):
    with pytest.raises(PulseError):
        triangular_pulse(**kwargs)


def test_pulse_csv_reads_units(tmp_path):
    path = tmp_path / "sled.csv"
    path.write_text("# measured sled pulse\ntime_ms,accel_g\n0,0\n50,5\n100,0\n")
    pulse = read_pulse_csv(path)
    assert pulse.value(0.05) == pytest.approx(5 * G_STANDARD)
    path.write_text("time_s,accel_m_per_s2\n0,0\n0.05,49.05\n0.1,0\n")
    assert read_pulse_csv(path, scale=2.0).value(0.05) == pytest.approx(98.1)


@pytest.mark.parametrize("text, expected", [
    ("time,accel\n0,0\n1,1\n", "header"),
    ("time_ms,accel_g\n0,0\n5,1\n5,2\n", "line 4"),
    ("time_ms,accel_g\n0,0\n5,1\n4,2\n", "increase strictly"),
    ("time_ms,accel_g\n0,0\n5,nan\n", "line 3, column 'accel_g'"),
    ("time_ms,accel_g\n0,0\n5,abc\n", "expected a number"),
    ("time_ms,accel_g\n0,0\n5\n", "expected 2 fields"),
    ("time_ms,accel_g\n0,0\n", "at least two data rows"),
    ("", "empty"),
])
def test_pulse_csv_errors_name_file_and_line(tmp_path, text, expected):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(PulseError) as error:
        read_pulse_csv(path)
    assert "bad.csv" in str(error.value)
    assert expected in str(error.value)


def test_config_defaults_and_cases():
    config = validate_config({})
    assert config["whiplash"]["peaks_g"] == [2.5, 4.5, 6.5, 8.5]
    assert config["whiplash"]["duration_ms"] == 105.0
    assert CaseRegistry(config).names("whiplash") == [f"whiplash_{peak}g_{state}" for peak in ("2.5", "4.5", "6.5", "8.5")
                                      for state in ("none", "passive", "active")]
    assert config["muscles"]["latency_ms"] == 70.0 and config["nbdl"]["subjects"][0] == "mean"


@pytest.mark.parametrize("config, key", [
    ({"whiplash": {"peaks": [1]}}, "whiplash"),
    ({"whiplash": {"duration_ms": -105}}, "whiplash.duration_ms"),
    ({"whiplash": {"peaks_g": ["high"]}}, "whiplash.peaks_g.0"),
    ({"whiplash": {"muscles": ["tense"]}}, "whiplash.muscles.0"),
    ({"muscles": {"level": 1.5}}, "muscles.level"),
    ({"nbdl": {"subjects": ["PID9999"]}}, "nbdl.subjects.0"),
    ({"solver": {"step_size_ms": "small"}}, "solver.step_size_ms"),
    ({"unknown_section": {}}, "(top level)"),
    ({"whiplash": {"peak_time_ms": 200}}, "whiplash.peak_time_ms"),
    ({"tolerances": {"x": {"lower": 1, "upper": 0, "source": "s"}}}, "tolerances.x"),
    ({"measured_pulses": [{"name": "a b", "file": "x.csv"}]}, "measured_pulses.0.name"),
])
def test_config_errors_name_the_key(config, key):
    with pytest.raises(ConfigError) as error:
        validate_config(config, origin="test.yaml")
    assert "test.yaml" in str(error.value)
    assert f"'{key}'" in str(error.value)


def test_repository_configs_are_valid():
    """The default config is valid, and so is the small test config merged over it as Snakemake
    does (--configfile updates the default mapping recursively; lists are replaced)."""
    from snakemake.utils import update_config
    from spine_model.cases.config import REPO
    config = load_config(REPO / "config" / "config.yaml")
    assert config["tolerances"], "config.yaml must define the tolerance bands"
    merged = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    update_config(merged, yaml.safe_load((REPO / ".test" / "config" / "config.yaml").read_text()))
    merged = validate_config(merged, origin=".test/config/config.yaml over config/config.yaml")
    assert merged["solver"]["step_size_ms"] == 0.2 and merged["nbdl"]["subjects"] == ["mean", "PID1635"]
    assert merged["tolerances"] == config["tolerances"] and merged["whole_spine"]["seat"]["recline_deg"] > 0


def test_config_file_errors(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        load_config(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("whiplash: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(bad)
    bad.write_text(yaml.safe_dump({"whiplash": {"end_time_ms": 50}}))
    with pytest.raises(ConfigError, match="end_time_ms"):
        load_config(bad)
