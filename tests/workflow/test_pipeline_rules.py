"""The pipeline reruns exactly what a change affects; the case registry defines every case once.

The rerun tests are dry runs: a copy of the workflow gets every output as an empty file,
``snakemake --touch --forceall`` records each job's params (config slice, case, code fingerprint)
as if it had run, and ``snakemake --summary`` then says, per output file, whether its params
changed under a modified config or package (Snakemake's default rerun triggers).
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from spine_model import REPO
from spine_model.cases.registry import (RULE_CONFIG, CaseRegistry, PulseSpec, config_slice, peak_label, rule_config,
                                        source_fingerprint)
from spine_model.cases.config import ConfigError, load_config, validate_config

WORKFLOW_PARTS = ["Snakefile", "workflow", "config", ".test", "spine_model", "reference_data", "report"]
TEST_CONFIG = ".test/config/config.yaml"


# ---------------------------------------------------------------------------------------------
# Case registry
# ---------------------------------------------------------------------------------------------
def test_peak_labels_are_distinct_and_keep_the_default_names():
    assert [peak_label(p) for p in (2.5, 4.5, 6.5, 8.5, 4)] == ["2.5g", "4.5g", "6.5g", "8.5g", "4.0g"]
    assert peak_label(8.54) == "8.54g" and peak_label(8.54) != peak_label(8.5)
    assert peak_label(8.500000001) != peak_label(8.5)  # never rounded onto another peak


def test_duplicate_peaks_and_colliding_names_are_rejected():
    with pytest.raises(ConfigError, match=r"whiplash.peaks_g.*duplicate peak\(s\) 8.5 g"):
        CaseRegistry(validate_config({"whiplash": {"peaks_g": [8.5, 3.0, 8.50]}}))
    with pytest.raises(ConfigError, match="whole_spine.rear_impact_peaks_g"):
        CaseRegistry(validate_config({"whole_spine": {"rear_impact_peaks_g": [4.5, 4.5]}}))
    # 8.5 and 8.54 g are two cases
    names = CaseRegistry(validate_config({"whiplash": {"peaks_g": [8.5, 8.54], "muscles": ["none"]}})).names("whiplash")
    assert names == ["whiplash_8.5g_none", "whiplash_8.54g_none"]


def test_default_registry_keeps_the_paper_cases_and_figure_names():
    registry = CaseRegistry(validate_config({}))
    assert len(registry.names("whiplash")) == 12 and registry.paper_pulse.label == "8.5g"
    assert registry.paper_note is None
    assert [c.name for c in registry.muscle_cases(registry.paper_pulse)] == [
        "whiplash_8.5g_none", "whiplash_8.5g_passive", "whiplash_8.5g_active"]
    figures = registry.case_figures()
    for name in ["fig08_posture_8.5g", "fig09_head_kinematics_8.5g", "fig10_intervertebral_rotations_8.5g",
                 "fig11_head_kinematics_6.5g", "fig12_head_kinematics_4.5g", "fig13_head_kinematics_2.5g",
                 "fig14_max_rotation_C2-C3", "fig18_max_rotation_C6-C7", "muscles_kinematics_8.5g"]:
        assert name in figures
    assert "posture_2.5g" in figures and "intervertebral_rotations_6.5g" in figures
    assert len(figures) == len(set(figures))
    assert registry.names("rear_impact") == [f"rear_impact_whole_spine_{peak}{muscles}{restraint}"
                                             for peak in ("2.5g", "4.5g", "6.5g") for muscles in ("", "_passive")
                                             for restraint in ("", "_nohr")]
    assert len(registry.names()) == len(set(registry.names()))


def test_a_single_other_pulse_gets_its_cases_and_a_note_instead_of_the_paper_comparison():
    registry = CaseRegistry(validate_config({"whiplash": {"peaks_g": [3.0]},
                                             "measured_pulses": [{"name": "sled", "file": "sled.csv"}]}))
    assert registry.names("whiplash") == ["whiplash_3.0g_none", "whiplash_3.0g_passive", "whiplash_3.0g_active",
                                          "whiplash_sled_none"]
    assert registry.paper_pulse is None and "8.5 g" in registry.paper_note and "3 g" in registry.paper_note
    assert [c.name for c in registry.table1_cases] == ["whiplash_3.0g_none", "whiplash_3.0g_passive",
                                                       "whiplash_3.0g_active"]
    figures = registry.case_figures()
    assert {"head_kinematics_3.0g", "posture_3.0g", "intervertebral_rotations_3.0g", "head_kinematics_sled",
            "muscles_kinematics_3.0g", "fig14_max_rotation_C2-C3"} <= set(figures)
    assert not [f for f in figures if "8.5" in f]
    # the schema's name pattern keeps measured names apart from peak labels; the registry checks anyway
    with pytest.raises(ConfigError, match="measured_pulses.0.name"):
        CaseRegistry({**validate_config({}), "measured_pulses": [{"name": "8.5g", "file": "a.csv", "scale": 1.0}]})


def test_case_round_trips_through_its_params_form():
    registry = CaseRegistry(validate_config({}))
    for case in registry:
        assert type(case).from_dict(case.as_dict()) == case
        assert all(case.path(f).startswith(f"results/cases/{case.name}/") for f in case.outputs)
    with pytest.raises(KeyError, match="not an output"):
        registry["vertical_tension"].path("poses.csv")


def test_triangular_pulse_of_a_case_is_the_configured_one():
    pulse = PulseSpec("3.0g", "triangular", 3.0, 105.0, None).pulse()
    assert pulse.peak_g == pytest.approx(3.0, rel=1e-12)
    assert pulse.time_s[-1] == pytest.approx(0.105, rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Config slices and code fingerprints
# ---------------------------------------------------------------------------------------------
def test_every_rule_slice_names_existing_config_keys():
    # the run's configuration: the schema defaults merged with config/config.yaml (the tolerances
    # have no schema defaults)
    config = load_config(REPO / "config" / "config.yaml")
    for rule in RULE_CONFIG:
        sliced = rule_config(config, rule)
        assert sliced, rule
    assert config_slice(config, ["whiplash.gravity", "solver"]) == {"whiplash": {"gravity": False},
                                                                   "solver": config["solver"]}
    with pytest.raises(KeyError):
        config_slice(config, ["whiplash.no_such_key"])


def test_a_writer_runs_from_its_slice_alone(tmp_path):
    """A rule script gets only its slice: a writer needing more would fail with a KeyError."""
    from spine_model.cases.writer import write_segment_case
    config = validate_config({"segment": {"load_steps": 3}})
    metrics = write_segment_case(rule_config(config, "segment"), "extension", tmp_path / "segment_C3C4_extension")
    assert metrics.set_index("metric").loc["rotation_y_deg", "value"] < -0.5  # extension turns C3 backwards


def test_code_fingerprint_follows_the_imported_modules(tmp_path):
    scripts = REPO / "workflow" / "scripts"
    assert source_fingerprint(scripts / "run_whiplash.py") == source_fingerprint(scripts / "run_segment.py")
    assert source_fingerprint(scripts / "make_table1.py") != source_fingerprint(scripts / "run_whiplash.py")
    script = tmp_path / "adapter.py"
    script.write_text("from spine_model.laws.tissue import ligament_force\n")
    laws_only = source_fingerprint(script)
    script.write_text("from spine_model.laws import tissue\nfrom spine_model.report import figures\n")
    assert source_fingerprint(script) != laws_only


# ---------------------------------------------------------------------------------------------
# Dry runs: which jobs a change reruns
# ---------------------------------------------------------------------------------------------
def _env(root: Path) -> dict:
    return {**os.environ, "PYTHONPATH": str(root),
            "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}


def _snakemake(root: Path, *args: str) -> str:
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", *args], cwd=root, env=_env(root),
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return run.stdout


def _summary(root: Path, *args: str) -> dict[str, tuple[str, str, str]]:
    """output file -> (rule, status, plan) of ``snakemake --summary``."""
    rows = {}
    for line in _snakemake(root, "--summary", *args).splitlines()[1:]:
        fields = line.split("\t")
        if len(fields) >= 6 and fields[0]:
            rows[fields[0]] = (fields[2], fields[4], fields[5])
    return rows


def _params_changed(summary) -> dict[str, set[str]]:
    """rule -> case folders (or output files) whose params changed."""
    changed: dict[str, set[str]] = {}
    for output, (rule, status, _) in summary.items():
        if status == "params changed":
            changed.setdefault(rule, set()).add(Path(output).parent.name)
    return changed


@pytest.fixture(scope="module")
def built_workflow(tmp_path_factory):
    """A workflow copy whose every job is recorded as run with the test config."""
    root = tmp_path_factory.mktemp("workflow")
    for part in WORKFLOW_PARTS:
        source = REPO / part
        if source.is_dir():
            shutil.copytree(source, root / part, ignore=shutil.ignore_patterns("__pycache__", "_build", "_generated"))
        else:
            shutil.copy2(source, root / part)
    summary = _summary(root, "--configfile", TEST_CONFIG)
    for output in summary:
        (root / output).parent.mkdir(parents=True, exist_ok=True)
        (root / output).touch()
    _snakemake(root, "--touch", "--forceall", "--configfile", TEST_CONFIG)
    assert "Nothing to be done" in _snakemake(root, "-n", "--configfile", TEST_CONFIG)
    return root


def _with_config(root: Path, name: str, changes: dict) -> str:
    """The test config with ``changes`` merged over it (as Snakemake merges config files)."""
    from snakemake.utils import update_config
    config = yaml.safe_load((root / TEST_CONFIG).read_text())
    update_config(config, changes)
    path = root / f"{name}.yaml"
    path.write_text(yaml.safe_dump(config))
    return str(path)


SOLVER_RULES = {"whiplash", "sensitivity", "muscle_sensitivity", "nbdl_frontal", "lateral", "rear_impact",
                "whole_spine_consistency", "uncertainty_batch"}
SIMULATION_RULES = SOLVER_RULES | {"calibrate", "flexibility", "segment", "vertical", "whole_spine_vertical",
                                   "thoracolumbar_errors"}


def test_a_solver_change_reruns_the_dynamic_cases_only(built_workflow):
    changed = _params_changed(_summary(built_workflow, "--configfile", _with_config(
        built_workflow, "step", {"solver": {"step_size_ms": 0.25}})))
    # report_inputs has the whole config as a param: the report's prose restates configured inputs
    assert set(changed) == SOLVER_RULES | {"report_inputs"}
    # whiplash: 4 triangles x 3 muscle states and the 2 generated pulses of config/config.yaml (muscles off);
    # NBDL: 15 g mean and PID1635, 8 g mean (.test config), each with and without muscles
    assert len(changed["whiplash"]) == 14 and len(changed["nbdl_frontal"]) == 6


def test_a_model_override_reruns_every_simulation(built_workflow):
    summary = _summary(built_workflow, "--configfile", _with_config(
        built_workflow, "override", {"model_overrides": {"ligament.damping_time": 0.01}}))
    changed = _params_changed(summary)
    assert SIMULATION_RULES <= set(changed)
    # and everything downstream of them is planned, report included
    assert summary["report/_build/html/index.html"][2] == "update pending"


def test_a_muscle_excitation_change_reruns_the_muscle_cases_only(built_workflow):
    changed = _params_changed(_summary(built_workflow, "--configfile", _with_config(
        built_workflow, "muscles", {"muscles": {"level": 0.3}})))
    assert set(changed) == {"whiplash", "muscle_sensitivity", "report_inputs"}
    assert changed["whiplash"] == {f"whiplash_{p}g_{s}" for p in ("2.5", "4.5", "6.5", "8.5")
                                   for s in ("passive", "active")}


def test_a_new_pulse_adds_its_cases_and_keeps_the_others(built_workflow):
    summary = _summary(built_workflow, "--configfile", _with_config(
        built_workflow, "peaks", {"whiplash": {"peaks_g": [2.5, 4.5, 6.5, 8.5, 3.0]}}))
    pending = {rule for rule, _, plan in summary.values() if plan == "update pending"}
    assert pending == {"whiplash", "injury", "injury_summary", "figures", "table1", "validation", "validation_figures",
                       "report_inputs", "report"}
    for rule in ("whiplash", "injury"):  # the new cases and their injury criteria, nothing else
        planned = {Path(o).parent.name for o, (r, _, plan) in summary.items() if r == rule and plan == "update pending"}
        assert planned == {"whiplash_3.0g_none", "whiplash_3.0g_passive", "whiplash_3.0g_active"}, rule


def _changed_after_editing(workflow: Path, module: str) -> dict:
    """The rules whose params change when a comment is appended to ``spine_model/<module>`` (restored after)."""
    path = workflow / "spine_model" / module
    original = path.read_text()
    try:
        path.write_text(original + "\n# a changed comment changes the fingerprint\n")
        return _params_changed(_summary(workflow, "--configfile", TEST_CONFIG))
    finally:
        path.write_text(original)


def test_a_package_change_reruns_the_jobs_importing_it(built_workflow):
    changed = _changed_after_editing(built_workflow, "report/figures.py")
    assert "figures" in changed and "report_inputs" in changed
    assert not set(changed) & SIMULATION_RULES, "a figure module change must not rerun the simulations"
    assert SIMULATION_RULES <= set(_changed_after_editing(built_workflow, "laws/tissue.py"))


def test_benchmark_reads_the_pipeline_benchmark_files(tmp_path):
    from spine_model.studies import benchmark
    (tmp_path / "whiplash_8.5g_none.tsv").write_text(
        "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
        "33.89\t0:00:33\t178.62\t339.0\t100.0\t110.0\t0.0\t0.2\t50.0\t16.0\n")
    rows = benchmark.pipeline_job_rows(tmp_path)
    assert len(rows) == 1 and rows[0]["case"] == "pipeline job whiplash_8.5g_none"
    assert rows[0]["wall_s"] == pytest.approx(33.89, abs=0.01) and "max RSS 179 MB" in rows[0]["note"]
    assert benchmark.pipeline_job_rows(tmp_path / "absent") == []
    (tmp_path / "broken.tsv").write_text("wall\n1\n")
    with pytest.raises(SystemExit, match="broken.tsv"):
        benchmark.pipeline_job_rows(tmp_path)


def test_table1_has_rows_per_pulse_and_the_paper_values_at_8_5_g_only():
    import pandas as pd
    from spine_model.validation.rows import paper_rows, table1
    paper = pd.read_csv(REPO / "reference_data" / "paper_table1" / "table1_disc_forces.csv")

    def metrics(value):
        return pd.DataFrame({"metric": [f"max_disc_{k}_{lv}_N" for k in ("tension", "compression")
                                        for lv in ("C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7")],
                             "value": value, "unit": "N"})
    table = table1({(3.0, "none"): metrics(10.0), (8.5, "none"): metrics(20.0)}, paper)
    at_3 = table[table["peak_g"] == 3.0]
    assert set(at_3["muscles"]) == {"none"} and len(at_3) == 10
    assert (at_3["model_N"] == 10.0).all() and at_3["paper_N"].isna().all()
    at_8 = paper_rows(table)
    assert len(at_8) == len(paper) and at_8["paper_N"].notna().all()
    assert (at_8[at_8["muscles"] == "none"]["model_N"] == 20.0).all()
    assert at_8[at_8["muscles"] != "none"]["model_N"].isna().all()  # states not run at 8.5 g
