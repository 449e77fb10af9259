"""End-to-end: the Snakemake pipeline on the small test configuration (slow, run in CI)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from numeric_compare import FIT_RMS_MARGIN, Tolerance
from spine_model.calibration import REFERENCE, calibration_check
from spine_model.parameters import resolve_model

REPO = Path(__file__).resolve().parent.parent
# least squares on log values stop at xtol 1e-6 (about 1e-5 relative in the value) and the table keeps
# 6 digits; 1e-3 leaves room for the optimiser's path on another machine or thread count
CALIBRATED_VALUE = Tolerance(rel=1e-3, abs=0.0)


def _fit_of(name: str) -> tuple[str, str]:
    """(level, direction) of the fit that determines a calibrated parameter (C7-T1 copies C6-C7)."""
    _, level, parameter = name.split(".")
    direction = {"k_lateral_bending": "lateral_bending", "k_axial_rotation": "axial_rotation"}.get(parameter,
                                                                                                  "flexion_extension")
    return ("C6-C7" if level == "C7-T1" else level), direction


@pytest.mark.slow
def test_pipeline_end_to_end(tmp_path):
    """snakemake --cores 2 with config/test_config.yaml builds every target from a clean copy."""
    copy = tmp_path / "repo"
    shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", "results", "logs", ".snakemake", "_build",
                                                               "_generated", ".git", "__pycache__"))
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", "config/test_config.yaml"],
                         cwd=copy, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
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
    committed = pd.read_csv(REPO / "spine_model/data/calibrated_parameters.csv", comment="#").set_index("name")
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
    committed_nodes = pd.read_csv(REPO / "spine_model/data/articulation_nodes.csv", comment="#")
    assert list(fresh_nodes[["level", "axis"]].itertuples(index=False)) == list(
        committed_nodes[["level", "axis"]].itertuples(index=False))
    assert fresh_nodes["moment_Nm"].to_numpy() == pytest.approx(committed_nodes["moment_Nm"].to_numpy(), rel=1e-6)
    assert fresh_nodes["angle_rad"].to_numpy() == pytest.approx(committed_nodes["angle_rad"].to_numpy(), rel=1e-3)
    # tolerance-band regression: every validated quantity keeps the status of the stored production
    # run (a quantity leaving its band, or entering it, fails until the stored file is regenerated)
    stored_status = pd.read_csv(REPO / "tests/regression/validation_status.csv", comment="#")
    merged = validation.merge(stored_status, on=["case", "quantity"], suffixes=("", "_stored"))
    assert len(merged) >= 0.9 * len(validation), "most rows of the test run must have a stored status"
    changed = merged[merged["status"] != merged["status_stored"]]
    assert changed.empty, changed[["case", "quantity", "model", "lower", "upper", "status", "status_stored"]].to_string()
    assert {"nbdl15g_frontal_mean", "nbdl7g_lateral", "vertical_compression", "segment_C3C4",
            "whole_spine_whiplash_consistency", "rear_impact_whole_spine_4.5g", "whiplash_8.5g_muscles"} <= set(validation["case"])
    assert validation["score"].notna().sum() >= 2 * 6 * 5  # ISO components of both NBDL cases
    for figure in ["fig03_model_views", "fig08_posture_8.5g", "fig09_head_kinematics_8.5g", "fig18_max_rotation_C6-C7",
                   "fig04_nbdl15g_frontal", "fig05_nbdl7g_lateral", "fig06_segment_C3C4", "ligament_laws",
                   "vertical_loading", "muscles_kinematics_8.5g", "fig03_whole_spine_views", "whole_spine_rear_impact",
                   "whole_spine_rear_impact_postures"]:
        assert (copy / f"results/figures/{figure}.png").stat().st_size > 10_000
        assert (copy / f"results/figures/{figure}.svg").is_file()


@pytest.mark.slow
def test_bad_config_stops_the_pipeline_with_a_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("whiplash:\n  duration_ms: -105\n")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    run = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "-n", "--configfile", str(bad)],
                         cwd=REPO, env=env, capture_output=True, text=True)
    assert run.returncode != 0
    assert "whiplash.duration_ms" in run.stdout + run.stderr
