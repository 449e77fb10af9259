"""Bad input gets a clear error or a loud warning (issue 13, items 3 and 8): command-line config
values, non-finite numbers, solver settings, implausible pulses and results, spreadsheet CSV files,
result permissions, messages naming the user's --configfile."""
import math
import os
import stat
import warnings

import numpy as np
import pandas as pd
import pytest

from spine_model import G_STANDARD
from spine_model.cases.config import (ConfigError, coerce_to_schema, load_schema, validate_config,
                                      validate_workflow_config)
from spine_model.io import atomic_write_csv, atomic_write_text, temporary_directory
from spine_model.loading.pulses import (PulseError, PulseWarning, Pulse, pulse_concerns, read_pulse_csv,
                                        triangular_pulse, warn_if_implausible)
from spine_model.mbs.simulate import PhysicalBoundWarning, SolverSettings, SolverSettingsError, check_finite_and_bounded


# --- command-line values (Snakemake --config parses nested values as text) -------------------------
def test_command_line_text_is_read_by_the_schema_types():
    config = validate_config({}, command_line={
        "model_overrides": {"ligament.damping_time": "0.01", "disc.k_shear_x": "1.0e6"},
        "whiplash": {"peaks_g": ["3.0", "5"], "peak_time_ms": "null", "gravity": "true"},
        "vertical": {"load_steps": "5"}, "report": {"build": "False"}})
    assert config["model_overrides"] == {"ligament.damping_time": 0.01, "disc.k_shear_x": 1.0e6}
    assert config["whiplash"]["peaks_g"] == [3.0, 5.0] and config["whiplash"]["peak_time_ms"] is None
    assert config["whiplash"]["gravity"] is True and config["report"]["build"] is False
    assert config["vertical"]["load_steps"] == 5 and isinstance(config["vertical"]["load_steps"], int)
    # merged over the file's values key by key, as Snakemake merges them
    merged = validate_config({"model_overrides": {"disc.k_shear_x": 2e6}, "whiplash": {"duration_ms": 100.0}},
                             command_line={"model_overrides": {"ligament.damping_time": "0.02"}})
    assert merged["model_overrides"] == {"disc.k_shear_x": 2e6, "ligament.damping_time": 0.02}
    assert merged["whiplash"]["duration_ms"] == 100.0


def test_command_line_text_that_is_no_number_is_rejected_naming_the_option():
    with pytest.raises(ConfigError, match=r"^--config: key 'solver.step_size_ms': 'small' is not of type 'number'"):
        validate_workflow_config({}, [], {"solver": {"step_size_ms": "small"}})
    with pytest.raises(ConfigError, match=r"--config: key 'vertical.load_steps'"):
        validate_workflow_config({}, [], {"vertical": {"load_steps": "2.5"}})  # not an integer


def test_text_in_a_yaml_file_is_not_coerced():
    with pytest.raises(ConfigError, match="solver.step_size_ms"):
        validate_config({"solver": {"step_size_ms": "0.1"}}, origin="my.yaml")


def test_coercion_leaves_enumerations_and_text_alone():
    schema = load_schema()
    data = {"whiplash": {"muscles": ["none"]}, "segment": {"level": "C3-C4"}, "measured_pulses": [{"name": "1", "file": "2"}]}
    assert coerce_to_schema(data, schema) == data


# --- non-finite numbers ----------------------------------------------------------------------------
def _numeric_keys(schema: dict, path: tuple = ()):
    """(key path, how to place a value there) for every numeric value of the schema."""
    types = schema.get("type", [])
    types = [types] if isinstance(types, str) else types
    if "number" in types or "integer" in types:
        yield path, lambda value: value
    if "object" in types:
        for key, sub in schema.get("properties", {}).items():
            yield from _numeric_keys(sub, path + (key,))
        extra = schema.get("additionalProperties")
        if isinstance(extra, dict):
            for sub_path, place in _numeric_keys(extra, ()):
                yield path + ("x",) + sub_path, place
    if "array" in types and isinstance(schema.get("items"), dict):
        for sub_path, place in _numeric_keys(schema["items"], ()):
            yield path + (0,) + sub_path, place


def _config_with(path: tuple, value) -> dict:
    """A valid configuration (one entry in every list and mapping of the schema) with ``value`` at ``path``."""
    config = validate_config({"measured_pulses": [{"name": "a", "file": "a.csv"}],
                              "generated_pulses": [{"name": "g", "shape": "trapezoid", "delta_v_kmh": 10.0,
                                                    "peak_g": 5.0, "rise_ms": 10.0, "fall_ms": 10.0}],
                              "sensitivity": [{"label": "s", "overrides": {"x": 1.0}}],
                              "model_overrides": {"x": 1.0},
                              "tolerances": {"x": {"lower": 0.0, "upper": 1.0, "source": "s"}},
                              "whole_spine": {"rear_impact_peaks_g": [4.5]}})
    node = config
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return config


NUMERIC_KEYS = [path for path, _ in _numeric_keys(load_schema())]


def test_the_schema_has_the_numeric_keys_named_in_the_issue():
    dotted = {".".join(str(p) for p in path) for path in NUMERIC_KEYS}
    assert {"solver.step_size_ms", "whiplash.peaks_g.0", "solver.output_period_ms", "muscles.latency_ms",
            "tolerances.x.lower", "tolerances.x.upper", "model_overrides.x"} <= dotted
    assert len(dotted) > 30


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("path", NUMERIC_KEYS, ids=lambda p: ".".join(str(k) for k in p))
def test_every_numeric_key_requires_a_finite_number(path, value):
    with pytest.raises(ConfigError) as error:
        validate_config(_config_with(path, value), origin="my.yaml")
    message = str(error.value)
    assert message.startswith("my.yaml: key '" + ".".join(str(p) for p in path) + "'"), message
    assert "is not a finite number" in message


def test_yaml_nan_is_rejected_from_a_file(tmp_path):
    from spine_model.cases.config import load_config
    path = tmp_path / "nan.yaml"
    path.write_text("solver:\n  step_size_ms: .nan\n")
    with pytest.raises(ConfigError, match=r"nan.yaml: key 'solver.step_size_ms': nan is not a finite number"):
        load_config(path)


# --- messages name the user's --configfile ----------------------------------------------------------
def test_messages_name_the_file_or_option_the_bad_key_came_from(tmp_path):
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text("solver:\n  step_size_ms: 0.1\n")
    mine = tmp_path / "my_config.yaml"
    mine.write_text("whiplash:\n  duration_ms: -105\nunknown_section: {}\n")
    merged = {"solver": {"step_size_ms": 0.1}, "whiplash": {"duration_ms": -105}}
    with pytest.raises(ConfigError, match=r"^my_config.yaml: key 'whiplash.duration_ms'"):
        validate_workflow_config(merged, [mine], {}, root=tmp_path)
    with pytest.raises(ConfigError, match=r"^my_config.yaml: key '\(top level\)'.*unknown_section"):
        validate_workflow_config({**merged, "whiplash": {}, "unknown_section": {}}, [mine], {}, root=tmp_path)
    with pytest.raises(ConfigError, match=r"^config/config.yaml: key 'solver.step_size_ms'"):
        validate_workflow_config({"solver": {"step_size_ms": 5.0}}, [], {}, root=tmp_path)
    with pytest.raises(ConfigError, match=r"^--config: key 'whiplash.peak_time_ms'.*smaller than"):
        validate_workflow_config({}, [mine], {"whiplash": {"peak_time_ms": "200"}}, root=tmp_path)
    assert "config/config.yaml and --config" not in str(
        pytest.raises(ConfigError, validate_workflow_config, merged, [mine], {}, root=tmp_path).value)


# --- solver settings -------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, expected", [
    (dict(step_size=0.0), "step_size must be > 0 [s], got 0"),
    (dict(end_time=-0.3), "end_time must be > 0 [s], got -0.3"),
    (dict(output_period=math.nan), "output_period must be a finite number [s], got nan"),
    (dict(end_time=math.inf), "end_time must be a finite number [s]"),
    (dict(spectral_radius=1.2), "spectral_radius must be in [0, 1] [-], got 1.2"),
    (dict(step_size="1e-4"), "step_size must be a number [s], got '1e-4'"),
    (dict(end_time=1e-5), "step_size 0.0001 s is longer than end_time 1e-05 s"),
])
def test_solver_settings_are_checked_where_made(kwargs, expected):
    with pytest.raises(SolverSettingsError) as error:
        SolverSettings(**kwargs)
    assert expected in str(error.value)


def test_solver_settings_are_checked_when_changed():
    settings = SolverSettings()
    settings.end_time = 0.25  # the pipeline sets the end time of some cases after construction
    assert settings.end_time == 0.25
    with pytest.raises(SolverSettingsError, match="step_size must be > 0"):
        settings.step_size = 0.0


# --- implausible results ---------------------------------------------------------------------------
def _series(head_deg: float) -> pd.DataFrame:
    return pd.DataFrame({"time_ms": [0.0, 1.0], "head_rotation_deg": [0.0, head_deg],
                         "rotation_C0-C1_deg": [0.0, 10.0], "head_x_mm": [0.0, -50.0]})


def test_head_rotation_through_the_trunk_is_flagged_loudly():
    with pytest.warns(PhysicalBoundWarning, match=r"case x: NON-PHYSICAL RESULT: head_rotation_deg reached 302 deg"):
        check_finite_and_bounded(_series(-302.0), "case x")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_finite_and_bounded(_series(101.0), "case y")  # the 8.5 g peak extension: no warning
        # whole spine: head_rotation_deg is relative to the sacrum; the head on T1 is what is bounded
        check_finite_and_bounded(_series(-200.0).assign(head_rotation_t1_deg=[0.0, -84.0]), "rear impact")
    with pytest.warns(PhysicalBoundWarning, match="head_rotation_t1_deg reached 190 deg"):
        check_finite_and_bounded(_series(-250.0).assign(head_rotation_t1_deg=[0.0, -190.0]), "rear impact")


@pytest.mark.slow
def test_a_100g_pulse_is_flagged_as_implausible_and_non_physical(model):
    """The issue's probe: 100 g gave 302 deg of head rotation without a word."""
    from spine_model.cases.whiplash import run_whiplash
    with pytest.warns(Warning) as record:
        series, _, _ = run_whiplash(model, triangular_pulse(100.0, 105.0), SolverSettings(end_time=0.3, step_size=2e-4),
                                    case="whiplash_100g")
    categories = {type(w.message) for w in record.list}
    assert series["head_rotation_deg"].abs().max() > 180.0  # 303 deg at h = 0.2 ms
    assert {PulseWarning, PhysicalBoundWarning} <= categories


# --- pulses ----------------------------------------------------------------------------------------
def test_time_s_column_holding_milliseconds_is_flagged(tmp_path):
    path = tmp_path / "sled.csv"
    path.write_text("time_s,accel_g\n0,0\n52.5,8.5\n105,0\n")
    with pytest.warns(PulseWarning, match=r"sled.csv: .*lasts 105 s.*time_s column hold milliseconds"):
        pulse = read_pulse_csv(path)
    assert pulse.time_s[-1] == pytest.approx(105.0, rel=1e-6)  # read as written, not guessed


def test_pulse_longer_than_the_simulated_time_and_implausible_peaks_are_flagged():
    pulse = triangular_pulse(8.5, 400.0)
    assert pulse_concerns(pulse) == []
    concerns = pulse_concerns(pulse, end_time_s=0.3)
    assert len(concerns) == 1 and "extends to 400 ms, past the simulated time 300 ms" in concerns[0]
    assert pulse_concerns(triangular_pulse(100.0, 400.0), end_time_s=0.3, intrinsic=False) == concerns
    assert "implausibly weak" in pulse_concerns(triangular_pulse(0.1, 105.0))[0]
    assert "implausibly strong" in pulse_concerns(triangular_pulse(100.0, 105.0))[0]
    for peak in (2.5, 8.5, 15.0):
        assert pulse_concerns(triangular_pulse(peak, 105.0), end_time_s=0.3) == []
    weak = Pulse(np.array([0.0, 0.05, 0.1]), np.array([0.0, 0.3 * G_STANDARD, 0.0]), "weak probe")
    with pytest.warns(PulseWarning, match=r"run 1: weak probe: IMPLAUSIBLE PULSE: the pulse peaks at 0.3 g"):
        warn_if_implausible(weak, 0.3, context="run 1")


def test_pulse_csv_with_a_byte_order_mark_is_read(tmp_path):
    path = tmp_path / "excel.csv"
    path.write_bytes("\ufefftime_ms,accel_g\r\n0,0\r\n50,5\r\n100,0\r\n".encode("utf-8"))
    assert read_pulse_csv(path).value(0.05) == pytest.approx(5 * G_STANDARD, rel=1e-6)


@pytest.mark.parametrize("text, name", [("time_ms;accel_g\n0;0\n50;5\n", "semicolon"),
                                        ("time_ms\taccel_g\n0\t0\n50\t5\n", "tab")])
def test_pulse_csv_with_another_separator_names_it(tmp_path, text, name):
    path = tmp_path / "sheet.csv"
    path.write_text(text)
    with pytest.raises(PulseError, match=rf"sheet.csv, line 1: the fields are separated by '.' \({name}\); expected ','"):
        read_pulse_csv(path)


def test_pulse_file_that_is_not_utf8_is_named(tmp_path):
    path = tmp_path / "latin1.csv"
    path.write_bytes("# Messung \xfc\ntime_ms,accel_g\n0,0\n50,5\n".encode("latin-1"))
    with pytest.raises(PulseError, match=r"latin1.csv: not a UTF-8 text file"):
        read_pulse_csv(path)


# --- permissions of results ------------------------------------------------------------------------
@pytest.fixture
def umask_022():
    old = os.umask(0o022)
    yield
    os.umask(old)


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def test_results_have_ordinary_permissions(tmp_path, umask_022):
    atomic_write_text(tmp_path / "a.txt", "x")
    atomic_write_csv(tmp_path / "b.csv", pd.DataFrame({"x": [1.0]}))
    assert _mode(tmp_path / "a.txt") == 0o644 and _mode(tmp_path / "b.csv") == 0o644
    folder = temporary_directory(tmp_path, "case")
    assert _mode(folder) == 0o755 and folder.name.startswith(".case.")


def test_case_folders_have_ordinary_permissions(tmp_path, umask_022):
    from spine_model.cases.writer import CaseDirectory
    with CaseDirectory(tmp_path / "whiplash_8.5g_none") as folder:
        atomic_write_csv(folder / "metrics.csv", pd.DataFrame({"metric": ["m"], "value": [1.0]}))
    assert _mode(tmp_path / "whiplash_8.5g_none") == 0o755
    assert _mode(tmp_path / "whiplash_8.5g_none" / "metrics.csv") == 0o644


def test_permissions_follow_a_stricter_umask(tmp_path):
    old = os.umask(0o077)
    try:
        atomic_write_text(tmp_path / "private.txt", "x")
    finally:
        os.umask(old)
    assert _mode(tmp_path / "private.txt") == 0o600


@pytest.mark.slow
def test_snakemake_names_the_users_configfile_and_the_command_line(tmp_path):
    import subprocess
    import sys
    from spine_model.cases.config import REPO
    env = {**os.environ, "PATH": f"{os.path.dirname(sys.executable)}{os.pathsep}{os.environ['PATH']}"}
    bad = tmp_path / "my_bad.yaml"
    bad.write_text("solver:\n  output_period_ms: .inf\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "-n", "--configfile", str(bad)],
                         cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode != 0
    assert f"{bad}: key 'solver.output_period_ms': inf is not a finite number" in run.stdout + run.stderr
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "-n", "--config",
                          'model_overrides={"ligament.damping_time": "nan"}'],
                         cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode != 0
    assert "--config: key 'model_overrides.ligament.damping_time': nan is not a finite number" in run.stdout + run.stderr


def test_loud_warnings_of_a_job_reach_the_log_and_the_console(tmp_path, capsys):
    from spine_model.logs import redirect_to_log
    log = tmp_path / "logs" / "case.log"
    with redirect_to_log(log):
        with warnings.catch_warnings():
            warnings.simplefilter("always")
            warnings.warn("a 105 s pulse", PulseWarning)
            warnings.warn("an ordinary remark", UserWarning)
            print("progress")
    console = capsys.readouterr().err
    assert "WARNING (case.log): a 105 s pulse" in console and "ordinary remark" not in console
    text = log.read_text()
    assert "a 105 s pulse" in text and "an ordinary remark" in text and "progress" in text


def test_measured_pulse_of_the_pipeline_longer_than_the_run_is_flagged(tmp_path, monkeypatch):
    from spine_model.cases import writer as pipeline
    (tmp_path / "long.csv").write_text("time_ms,accel_g\n0,0\n200,8\n400,0\n")
    monkeypatch.setattr(pipeline, "REPO", tmp_path)
    config = validate_config({"measured_pulses": [{"name": "long", "file": "long.csv"}]})
    with pytest.warns(PulseWarning, match=r"measured pulse 'long': long.csv: IMPLAUSIBLE PULSE: the pulse extends "
                                          r"to 400 ms, past the simulated time 300 ms"):
        pulse = pipeline.pulse_for(config, "long")
    assert pulse.peak_g == pytest.approx(8.0, rel=1e-6)
