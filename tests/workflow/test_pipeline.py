"""End-to-end: the Snakemake pipeline on the small test configuration (slow, run in CI)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from numeric_compare import FIT_RMS_MARGIN, Tolerance
from spine_model import REPO
from spine_model.calibration.cervical import REFERENCE, calibration_check
from spine_model.model.parameters import resolve_model

# least squares on log values stop at xtol 1e-6 (about 1e-5 relative in the value) and the table keeps
# 6 digits; 1e-3 leaves room for the optimiser's path on another machine or thread count
CALIBRATED_VALUE = Tolerance(rel=1e-3, abs=0.0)


def _fit_of(name: str) -> tuple[str, str]:
    """(level, direction) of the fit that determines a calibrated parameter (C7-T1 copies C6-C7)."""
    _, level, parameter = name.split(".")
    direction = {"k_lateral_bending": "lateral_bending", "k_axial_rotation": "axial_rotation"}.get(parameter,
                                                                                                  "flexion_extension")
    return ("C6-C7" if level == "C7-T1" else level), direction


TEST_CONFIG = ".test/config/config.yaml"  # merged by Snakemake over config/config.yaml


def _env(copy: Path) -> dict:
    # the copy's own package, not an installed one
    return {**os.environ, "PYTHONPATH": str(copy),
            "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}


@pytest.fixture(scope="module")
def pipeline_copy(tmp_path_factory):
    """A clean copy of the repository on which snakemake --cores 2 --configfile .test/... ran."""
    copy = tmp_path_factory.mktemp("pipeline") / "repo"
    shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", "results", "logs", ".snakemake", "_build",
                                                               "_generated", ".git", "__pycache__"))
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", TEST_CONFIG],
                         cwd=copy, env=_env(copy), capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return copy


EDGE_FRACTION = 0.01
"""Rows whose production value lies within 1 % of a band edge (relative to the edge value) are left
out of the status comparison: the test's 0.2 ms step moves scores and times by up to about 1 %
(e.g. an NBDL 15 g ISO score of 0.580 at h = 0.1 ms against 0.575 at 0.2 ms, edge 0.58)."""


@pytest.mark.slow
def test_pipeline_end_to_end(pipeline_copy):
    """snakemake --cores 2 with the small test config builds every target from a clean copy."""
    copy = pipeline_copy
    assert (copy / "report/_build/html/index.html").is_file()
    validation = pd.read_csv(copy / "results/summary/validation.csv")
    assert set(validation["status"]) <= {"pass", "fail", "no-data"}
    # one row per calibrated level and direction (rotation at +1 Nm), and the paper's findings
    calibration = validation[validation["quantity"].str.startswith("rotation at +1 Nm")
                             & validation["case"].str.endswith("_flexibility")]
    assert len(calibration) == 7 * 3
    assert validation["source"].str.contains("F01").any()
    # the test configuration (0.2 ms step) agrees with the production step (0.1 ms, stored
    # regression values) within 3 % on the peak head translations
    stored = pd.read_csv(REPO / "tests/regression/whiplash_8.5g_none_metrics.csv", comment="#").set_index("metric")
    metrics = pd.read_csv(copy / "results/cases/whiplash_8.5g_none/metrics.csv").set_index("metric")
    for name in ["min_head_x_mm", "min_head_z_mm"]:
        assert metrics.loc[name, "value"] == pytest.approx(stored.loc[name, "value"], rel=0.03), name
    # the pipeline's calibration step reproduces the committed calibrated table: each value within
    # rel 1e-3, or, where the fit does not determine it (e.g. an ALL slack beyond the extension
    # reached at -1 Nm), the committed table fits that level and direction at least as well
    fresh = pd.read_csv(copy / "results/calibration/calibrated_parameters.csv", comment="#").set_index("name")
    committed = pd.read_csv(REPO / "spine_model/model/data/calibrated_parameters.csv", comment="#").set_index("name")
    assert list(fresh.index) == list(committed.index)
    fresh_rms = pd.read_csv(copy / "results/summary/calibration_errors.csv").set_index(["level", "direction"])["rms_error_deg"]
    committed_rms = None
    for name in committed.index:
        if CALIBRATED_VALUE.agree(fresh.loc[name, "value"], committed.loc[name, "value"]):
            continue
        if committed_rms is None:
            _, errors = calibration_check(resolve_model(), REPO / REFERENCE, load_steps=12)
            committed_rms = errors.set_index(["level", "direction"])["rms_error_deg"]
        key = _fit_of(name)
        assert committed_rms[key] <= fresh_rms[key] + FIT_RMS_MARGIN, (
            f"{name}: the pipeline's calibration gives {fresh.loc[name, 'value']:g} (RMS {fresh_rms[key]:.3f} deg at "
            f"{key}), a better fit than the committed {committed.loc[name, 'value']:g} (RMS {committed_rms[key]:.3f} deg)")
    # ... and the committed upper cervical laws (flexion-extension fitted with Nightingale 2007)
    fresh_nodes = pd.read_csv(copy / "results/calibration/articulation_nodes.csv", comment="#")
    committed_nodes = pd.read_csv(REPO / "spine_model/model/data/articulation_nodes.csv", comment="#")
    assert list(fresh_nodes[["level", "axis"]].itertuples(index=False)) == list(
        committed_nodes[["level", "axis"]].itertuples(index=False))
    assert fresh_nodes["moment_Nm"].to_numpy() == pytest.approx(committed_nodes["moment_Nm"].to_numpy(), rel=1e-6)
    assert fresh_nodes["angle_rad"].to_numpy() == pytest.approx(committed_nodes["angle_rad"].to_numpy(), rel=1e-3)
    # tolerance-band regression: every validated quantity keeps the status of the stored production
    # run (a quantity leaving its band, or entering it, fails until the stored file is regenerated)
    stored_status = pd.read_csv(REPO / "tests/regression/validation_status.csv", comment="#")
    merged = validation.merge(stored_status, on=["case", "quantity"], suffixes=("", "_stored"))
    assert len(merged) >= 0.9 * len(validation), "most rows of the test run must have a stored status"
    # a production value on a band edge (within EDGE_FRACTION of the edge value) may change its
    # status with the test's larger step alone: those rows are left out, and must stay few
    # (a value exactly on the edge of an exact band, e.g. 8 of 8 levels, is not "near": it is compared)
    on_edge = np.zeros(len(merged), dtype=bool)
    for edge in ("lower_stored", "upper_stored"):
        distance = (merged["model_stored"] - merged[edge]).abs()
        on_edge |= ((distance > 0) & (distance <= EDGE_FRACTION * merged[edge].abs())).fillna(False).to_numpy()
    assert on_edge.sum() <= 0.02 * len(merged), merged[on_edge][["case", "quantity", "model_stored"]].to_string()
    merged = merged[~on_edge]
    changed = merged[merged["status"] != merged["status_stored"]]
    assert changed.empty, changed[["case", "quantity", "model", "lower", "upper", "status", "status_stored"]].to_string()
    assert {"nbdl15g_frontal_mean", "nbdl7g_lateral", "vertical_compression", "segment_C3C4",
            "whole_spine_whiplash_consistency", "rear_impact_whole_spine_4.5g", "whiplash_8.5g_muscles"} <= set(validation["case"])
    assert validation["score"].notna().sum() >= 2 * 6 * 5  # ISO components of both NBDL cases
    # injury criteria of every dynamic case (rule injury, spine_model.validation.injury)
    injury = pd.read_csv(copy / "results/cases/whiplash_8.5g_none/injury.csv").set_index("criterion")
    assert {"NIC_max", "Nkm_max", "upper_neck_My_min", "IV-NIC_extension_C6-C7"} <= set(injury.index)
    assert injury.loc["NIC_max", "value"] > 0 and injury.loc["upper_neck_My_min", "value"] < 0  # extension at 8.5 g
    assert (copy / "results/cases/nbdl15g_frontal_mean/injury.csv").is_file()
    assert (copy / "results/cases/rear_impact_whole_spine_4.5g/injury.csv").is_file()
    summary = pd.read_csv(copy / "results/tables/injury_summary.csv")  # rule injury_summary (the report's chapter)
    assert {"NIC_OC_max", "NIC_OC_pulse_max", "Nkm_max"} <= set(summary["criterion"])
    assert set(summary["group"]) == {"whiplash", "nbdl15g", "nbdl8g", "rear_impact"}
    # a generated pulse of config/config.yaml: its input.csv holds the configured velocity change
    generated = pd.read_csv(copy / "results/cases/whiplash_halfsine_15kmh_none/input.csv")
    assert generated["velocity_m_per_s"].iloc[-1] == pytest.approx(15.76 / 3.6, rel=1e-6)
    for figure in ["fig03_model_views", "fig08_posture_8.5g", "fig09_head_kinematics_8.5g", "fig18_max_rotation_C6-C7",
                   "fig04_nbdl15g_frontal", "fig05_nbdl7g_lateral", "fig06_segment_C3C4", "ligament_laws",
                   "vertical_loading", "muscles_kinematics_8.5g", "fig03_whole_spine_views", "whole_spine_rear_impact",
                   "whole_spine_rear_impact_postures"]:
        assert (copy / f"results/figures/{figure}.png").stat().st_size > 10_000
        assert (copy / f"results/figures/{figure}.svg").is_file()
    # every simulation rule wrote its benchmark file
    assert (copy / "results/benchmarks/whiplash_8.5g_none.tsv").is_file()
    assert (copy / "results/benchmarks/rear_impact_whole_spine_4.5g.tsv").is_file()


@pytest.mark.slow
def test_a_single_other_pulse_builds_its_cases_figures_table_rows_and_report_section(pipeline_copy):
    """peaks_g: [3.0] alone (no 8.5 g): on the built tree Snakemake runs the 3 g cases and the jobs
    that depend on the pulses, nothing else; figures, Table 1 rows and the report section of 3 g
    appear, and the report says the paper's 8.5 g comparisons are skipped."""
    copy = pipeline_copy
    config = copy / "three_g.yaml"
    config.write_text((copy / TEST_CONFIG).read_text() + "whiplash:\n  peaks_g: [3.0]\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", str(config)],
                         cwd=copy, env=_env(copy), capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert "rule calibrate:" not in run.stdout and "rule nbdl_frontal:" not in run.stdout
    for state in ("none", "passive", "active"):
        assert (copy / f"results/cases/whiplash_3.0g_{state}/metrics.csv").is_file()
    for figure in ["head_kinematics_3.0g", "posture_3.0g", "intervertebral_rotations_3.0g", "muscles_kinematics_3.0g",
                   "fig07_input_pulses", "fig14_max_rotation_C2-C3"]:
        assert (copy / f"results/figures/{figure}.png").stat().st_size > 10_000, figure
    table1 = pd.read_csv(copy / "results/tables/table1_disc_forces.csv")
    assert set(table1["peak_g"]) == {3.0} and set(table1["muscles"]) == {"none", "passive", "active"}
    assert table1["model_N"].notna().all() and table1["paper_N"].isna().all()  # the paper has 8.5 g only
    validation = pd.read_csv(copy / "results/summary/validation.csv")
    skipped = validation[validation["source"].str.contains("not in this run's whiplash.peaks_g", regex=False)]
    assert not skipped.empty and (skipped["status"] == "no-data").all()
    # no 8.5 g comparison is made; the paper's 8.5 g findings stay listed as not checked
    assert (validation[validation["case"].str.contains("8.5g")]["status"] == "no-data").all()
    sections = (copy / "report/_generated/whiplash_pulses.md").read_text()
    assert "## Response at 3 g" in sections and "head_kinematics_3.0g.png" in sections
    assert "8.5 g" in (copy / "report/_generated/paper_note.md").read_text()
    html = (copy / "report/_build/html/whiplash.html").read_text()
    assert "Response at 3 g" in html and "head_kinematics_3.0g.png" in html


@pytest.mark.slow
def test_bad_config_stops_the_pipeline_with_a_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("whiplash:\n  duration_ms: -105\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "-n", "--configfile", str(bad)],
                         cwd=REPO, env=_env(REPO), capture_output=True, text=True)
    assert run.returncode != 0
    assert "whiplash.duration_ms" in run.stdout + run.stderr
