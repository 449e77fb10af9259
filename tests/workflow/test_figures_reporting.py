"""Tests of the report layer: spine_model.report.figures, spine_model.report.reporting and the report build.

Fast tests use small synthetic DataFrames (their values are arbitrary shapes, not reference
data). The test marked ``slow`` renders the report inputs from a synthetic ``results/`` tree and
builds the Jupyter Book with warnings as errors, once with every input and once with the optional
inputs missing.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from spine_model import REPO
from spine_model.report import figures as F  # noqa: E402
from spine_model.report import reporting as R  # noqa: E402

RENDER_SCRIPT = REPO / "workflow" / "scripts" / "render_report_inputs.py"
LEVELS = list(F.SAGITTAL_LEVELS)
PEAKS = (2.5, 4.5, 6.5, 8.5)


# ---------------------------------------------------------------------------------------------
# Synthetic results (shapes only; not reference data)
# ---------------------------------------------------------------------------------------------
def synthetic_timeseries(peak: float = 8.5, n: int = 301) -> pd.DataFrame:
    t = np.linspace(0.0, 300.0, n)
    d = {
        "time_ms": t,
        "t1_accel_g": np.where(t <= 105.0, peak * (1.0 - np.abs(t - 52.5) / 52.5), 0.0),
        "head_rotation_deg": -5.0 * peak * np.sin(np.pi * t / 300.0),
        "head_x_mm": -10.0 * peak * np.sin(np.pi * t / 300.0),
        "head_y_mm": np.zeros_like(t),
        "head_z_mm": -7.0 * peak * np.sin(np.pi * t / 300.0),
    }
    for i, lv in enumerate(LEVELS):
        d[f"rotation_{lv}_deg"] = (3 - i) * np.sin(np.pi * t / 120.0) * (t < 120) - peak * np.sin(np.pi * t / 300.0)
        d[f"lateral_bending_{lv}_deg"] = np.zeros_like(t)
        d[f"axial_rotation_{lv}_deg"] = np.zeros_like(t)
    for lv in LEVELS[2:]:
        d[f"disc_axial_{lv}_N"] = 10.0 * peak * np.sin(np.pi * t / 150.0)
    return pd.DataFrame(d)


def synthetic_metrics(peak: float) -> pd.DataFrame:
    rows = []
    for i, lv in enumerate(LEVELS):
        rows.append((f"max_flexion_{lv}_deg", 0.3 * peak / (i + 1), "deg"))
        rows.append((f"max_extension_{lv}_deg", 1.1 * peak, "deg"))
    rows += [("peak_head_extension_deg", 5.0 * peak, "deg"), ("time_peak_head_extension_ms", 130.0, "ms"),
             ("min_head_z_mm", -7.0 * peak, "mm"), ("time_min_head_z_ms", 150.0, "ms"),
             ("min_head_x_mm", -10.0 * peak, "mm")]
    return pd.DataFrame(rows, columns=["metric", "value", "unit"])


def synthetic_calibration() -> pd.DataFrame:
    rows = []
    for direction in ("flexion_extension", "lateral_bending", "axial_rotation"):
        for lv in LEVELS[:7]:
            for m in (-1.0, -0.66, -0.33, -0.004, 0.003, 0.33, 0.66, 1.0):
                ref = 4.0 * np.sign(m) * abs(m) ** 0.5 + (1.0 if m > 0 else -1.0)
                rows.append((lv, direction, m, 4.0 * m, ref))
    return pd.DataFrame(rows, columns=["level", "direction", "moment_Nm", "model_rotation_deg",
                                       "reference_rotation_deg"])


def synthetic_validation() -> pd.DataFrame:
    return pd.DataFrame([
        ("whiplash_8.5g_none", "min_head_z_mm", "mm", -59.5, -60.0, -70.0, -50.0,
         "paper text (Fig 9 discussion)", "pass"),
        ("whiplash_8.5g_none", "time_peak_head_extension_ms", "ms", 180.0, 130.0, 115.0, 145.0,
         "paper text", "fail"),
        ("whiplash_8.5g_none", "max_extension_C5-C6_deg", "deg", 12.0, np.nan, np.nan, np.nan,
         "Panjabi group curves (not public)", "no-data"),
        ("calibration", "rom_flexion_C3-C4_deg", "deg", 4.2, 4.45, 3.5, 5.5,
         "reference_data/panjabi2001 | digitised", "pass"),
    ], columns=R.VALIDATION_COLUMNS).assign(finding=["F01", "F06", "", ""])  # the paper-finding ids (contract)


def write_results_tree(root: Path, complete: bool = True) -> None:
    """A synthetic results/ tree (+ reference_data/). complete=False leaves the optional inputs
    out: only validation.csv and a few cases are written, no figures."""
    res = root / "results"
    (res / "summary").mkdir(parents=True)
    synthetic_validation().to_csv(res / "summary" / "validation.csv", index=False)
    peaks = PEAKS if complete else (8.5,)
    for p in peaks:
        case = res / "cases" / f"whiplash_{p}g_none"
        case.mkdir(parents=True)
        synthetic_timeseries(p).to_csv(case / "timeseries.csv", index=False)
        synthetic_metrics(p).to_csv(case / "metrics.csv", index=False)
    if not complete:
        return
    calib = synthetic_calibration()
    calib.to_csv(res / "summary" / "calibration.csv", index=False)
    pd.DataFrame([(lv, "flexion_extension", 0.4, 0.1, -0.2, "k_flexion", 1.2, "Nm/deg")
                  for lv in LEVELS[:7]],
                 columns=["level", "direction", "rms_error_deg", "rom_error_pos_deg",
                          "rom_error_neg_deg", "parameter", "value", "unit"]
                 ).to_csv(res / "summary" / "calibration_errors.csv", index=False)
    t1 = []
    for q in ("max_tension", "max_compression"):
        for m in ("none", "passive", "active"):
            for i, lv in enumerate(LEVELS[2:7]):
                t1.append((m, q, lv, 100.0 - 10 * i if m == "none" else np.nan, 90.0 - 10 * i))
    (res / "tables").mkdir()
    pd.DataFrame(t1, columns=["muscles", "quantity", "level", "model_N", "paper_N"]).to_csv(
        res / "tables" / "table1_disc_forces.csv", index=False)
    pd.DataFrame([("baseline", "-", 60.0, 130.0, -150.0, -60.0, 12.0)],
                 columns=["label", "overrides", "peak_head_extension_deg", "time_peak_head_extension_ms",
                          "min_head_x_mm", "min_head_z_mm", "max_level_extension_deg"]
                 ).to_csv(res / "summary" / "sensitivity.csv", index=False)
    pd.DataFrame([("L1-L2", "axial_rotation", "deg", 5, 0.5, 10.0, "Nm", 3.0, 2.5, 0.5)],
                 columns=["level", "direction", "unit", "n_points", "rms_error", "max_load", "load_unit",
                          "model_at_max_load", "reference_at_max_load", "error_at_max_load"]
                 ).to_csv(res / "summary" / "thoracolumbar_calibration_errors.csv", index=False)
    for case in ("nbdl15g_frontal_mean", "nbdl8g_frontal_mean", "nbdl7g_lateral_left", "vertical_compression",
                 "whole_spine_whiplash_consistency",
                 "whiplash_8.5g_passive", "whiplash_8.5g_active"):
        (res / "cases" / case).mkdir(parents=True)
        pd.DataFrame({"metric": ["peak_value"], "value": [1.0], "unit": ["-"]}).to_csv(
            res / "cases" / case / "metrics.csv", index=False)
    pd.DataFrame({"latency_ms": [40.0, 100.0], "peak_head_extension_deg": [140.0, 141.0]}).to_csv(
        res / "summary" / "muscle_latency_sensitivity.csv", index=False)
    # a seated rear impact (spine_model.cases.seat): the metrics its checks table reads
    from spine_model.calibration.thoracolumbar import sagittal_range_of_motion
    rear = res / "cases" / "rear_impact_whole_spine_4.5g"
    rear.mkdir(parents=True)
    seat_metrics = {"max_seat_penetration_mm": 11.0, "min_head_clearance_seat_back_below_top_mm": 40.0,
                    "min_head_clearance_restraint_mm": -3.0, "min_t1_rotation_deg": -13.0,
                    "min_head_rotation_deg": -12.9, "min_head_rotation_t1_deg": -6.7, "settled_max_speed_m_s": 0.01,
                    **{f"max_{r.direction}_{r.level}_deg": 0.5 * r.rotation_deg
                       for r in sagittal_range_of_motion().itertuples()}}
    pd.DataFrame({"metric": list(seat_metrics), "value": list(seat_metrics.values())}).to_csv(rear / "metrics.csv",
                                                                                              index=False)
    pd.DataFrame([{"case": rear.name, "wall_s": 30.0}]).to_csv(rear / "run.csv", index=False)
    segment = res / "cases" / "segment_C3C4_extension"
    segment.mkdir(parents=True)
    pd.DataFrame({"metric": ["translation_x_mm", "rotation_y_deg", "load"], "value": [-0.1, -3.0, -1.8],
                  "unit": ["mm", "deg", "Nm"]}).to_csv(segment / "metrics.csv", index=False)
    resolved_dir = res / "cases" / "whiplash_8.5g_none"
    resolved = {  # layout of spine_model.model.parameters.ResolvedModel.to_dict()
        "overrides": {},
        "parameters": {"disc.C2-C3.k_flexion": {"value": 1.5, "unit": "Nm/rad",
                                                "source": "calibrated to Panjabi 2001 | fit"}},
        "articulation_nodes": [{"level": "C0-C1", "axis": "flexion", "angle_rad": 0.01 * i,
                                "moment_Nm": 0.1 * i} for i in range(15)],
    }
    (resolved_dir / "model.yaml").write_text(yaml.safe_dump(resolved))
    figs = res / "figures"
    ts = {p: synthetic_timeseries(p) for p in PEAKS}
    met = {p: synthetic_metrics(p) for p in PEAKS}
    F.save_figure(F.plot_input_pulses({f"{p} g": ts[p] for p in PEAKS}), figs / "fig07_input_pulses")
    for num, p in ((9, 8.5), (11, 6.5), (12, 4.5), (13, 2.5)):
        note = F.EXPERIMENT_NOTE_FIG9 if p == 8.5 else None
        F.save_figure(F.plot_head_kinematics(ts[p], f"{p} g", experiment_note=note),
                      figs / f"fig{num:02d}_head_kinematics_{p}g")
    F.save_figure(F.plot_intervertebral_rotations(ts[8.5]), figs / "fig10_intervertebral_rotations_8.5g")
    for num, lv in zip(range(14, 19), LEVELS[2:7]):
        F.save_figure(F.plot_max_rotation_vs_pulse(met, lv), figs / f"fig{num}_max_rotation_{lv}")
    for direction in ("flexion_extension", "lateral_bending", "axial_rotation"):
        F.save_figure(F.plot_calibration(calib, direction), figs / f"calibration_{direction}")
    F.save_figure(F.plot_muscle_comparison({"none": ts[8.5], "passive": ts[6.5]}), figs / "muscles_kinematics_8.5g")
    # drawn by the model's own code or from the validation cases (tested in their own modules)
    for name in ("fig03_model_views", "fig08_posture_8.5g", "fig04_nbdl15g_frontal", "fig04_nbdl15g_frontal_subjects",
                 "fig05_nbdl7g_lateral", "fig06_segment_C3C4", "ligament_laws", "vertical_loading",
                 "fig03_whole_spine_views", "whole_spine_rear_impact", "whole_spine_rear_impact_postures",
                 "whole_spine_vertical_loading"):
        F.save_figure(F.placeholder_figure(name, "synthetic stand-in"), figs / name)
    # the other per-pulse figures of the default cases (config/config.yaml, which the render script reads;
    # spine_model.cases.registry) and the injury chapter's figures and table
    from spine_model.cases.registry import CaseRegistry
    from spine_model.cases.config import load_config
    registry = CaseRegistry(load_config(REPO / "config" / "config.yaml"))
    for name in registry.case_figures() + list(F.INJURY_FIGURES):
        if not (figs / f"{name}.png").is_file():
            F.save_figure(F.placeholder_figure(name, "synthetic stand-in"), figs / name)
    for case in registry.pulse_cases:  # the configured pulses beyond the triangles (generated pulses)
        if not (res / "cases" / case.name / "metrics.csv").is_file():
            (res / "cases" / case.name).mkdir(parents=True, exist_ok=True)
            synthetic_metrics(8.5).to_csv(res / "cases" / case.name / "metrics.csv", index=False)
    _injury_summary([20.0, 5.0]).to_csv(res / "tables" / "injury_summary.csv", index=False)
    ref = root / "reference_data" / "panjabi2001_cervical"
    ref.mkdir(parents=True)
    (ref / "provenance.yaml").write_text(
        "citation: Panjabi MM et al. (2001) Spine 26(24):2692-2700\n"
        "figure: mean moment-rotation curves\nobtained: digitised corridor (SAFER HBM)\n"
        "licence: Apache-2.0\nscript: scripts/derive_panjabi2001.py\n"
        "url: https://github.com/saferhbm/validation\nunits: {moment: Nm, rotation: deg}\n")


# ---------------------------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------------------------
def _labelled_lines(ax):
    return [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]


def test_plot_input_pulses():
    pulses = {f"{p} g": synthetic_timeseries(p)[["time_ms", "t1_accel_g"]] for p in PEAKS}
    fig = F.plot_input_pulses(pulses)
    assert isinstance(fig, Figure)
    (ax,) = fig.axes
    assert len(_labelled_lines(ax)) == 4
    assert "ms" in ax.get_xlabel() and "(g" in ax.get_ylabel()
    assert ax.get_title() == "T1 acceleration profiles"
    assert ax.get_legend() is not None


def test_plot_head_kinematics_with_note():
    fig = F.plot_head_kinematics(synthetic_timeseries(), "Head, 8.5 g", experiment_note=F.EXPERIMENT_NOTE_FIG9)
    assert len(fig.axes) == 2
    top, bottom = fig.axes
    assert len(_labelled_lines(top)) == 1 and len(_labelled_lines(bottom)) == 2
    assert "deg" in top.get_ylabel() and "mm" in bottom.get_ylabel() and "ms" in bottom.get_xlabel()
    texts = " ".join(t.get_text().replace("\n", " ") for t in top.texts)
    assert "not publicly available" in texts
    # no note requested: no text in the axes, and nothing but model curves drawn
    fig2 = F.plot_head_kinematics(synthetic_timeseries(), "Head")
    assert not fig2.axes[0].texts


def test_plot_head_kinematics_missing_column():
    with pytest.raises(ValueError, match="head_z_mm"):
        F.plot_head_kinematics(synthetic_timeseries().drop(columns="head_z_mm"), "x")


def test_plot_intervertebral_rotations_bands():
    fig = F.plot_intervertebral_rotations(synthetic_timeseries())
    (ax,) = fig.axes
    assert [ln.get_label() for ln in _labelled_lines(ax)] == LEVELS
    labels = [p.get_label() for p in ax.patches]
    assert "S-shape (paper: ~60 ms)" in labels and "C-shape transition" in labels
    assert "ms" in ax.get_xlabel() and "deg" in ax.get_ylabel()


def test_plot_max_rotation_vs_pulse():
    fig = F.plot_max_rotation_vs_pulse({p: synthetic_metrics(p) for p in PEAKS}, "C2-C3")
    (ax,) = fig.axes
    lines = _labelled_lines(ax)
    assert len(lines) == 2
    np.testing.assert_allclose(lines[0].get_xdata(), PEAKS)
    np.testing.assert_allclose(lines[1].get_ydata(), [1.1 * p for p in PEAKS])
    assert all(ln.get_marker() not in (None, "None", "") for ln in lines)
    assert "(g)" in ax.get_xlabel() and "deg" in ax.get_ylabel()
    assert any("not publicly available" in t.get_text().replace("\n", " ") for t in ax.texts)


def test_plot_calibration_subplots_and_hollow_neutral_zone():
    calib = synthetic_calibration()
    fig = F.plot_calibration(calib, "flexion-extension")
    assert len(fig.axes) == 7
    for ax in fig.axes:
        assert "deg" in ax.get_xlabel() and "Nm" in ax.get_ylabel()
        model, ref, nz = _labelled_lines(ax)
        assert model.get_label() == "model"
        assert len(ref.get_xdata()) == 6 and len(nz.get_xdata()) == 2
        assert nz.get_markerfacecolor() == "none"
    with pytest.raises(ValueError, match="direction"):
        F.plot_calibration(calib, "torsion")


def test_save_figure_png_svg_atomic(tmp_path):
    fig = F.plot_input_pulses({"8.5 g": synthetic_timeseries()})
    written = F.save_figure(fig, tmp_path / "sub" / "fig09_head_kinematics_8.5g")
    names = sorted(p.name for p in (tmp_path / "sub").iterdir())
    assert names == ["fig09_head_kinematics_8.5g.png", "fig09_head_kinematics_8.5g.svg"]
    assert [p.name for p in written] == ["fig09_head_kinematics_8.5g.png", "fig09_head_kinematics_8.5g.svg"]
    png = (tmp_path / "sub" / "fig09_head_kinematics_8.5g.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in (tmp_path / "sub" / "fig09_head_kinematics_8.5g.svg").read_bytes()[:500]
    # a trailing .png is ignored, reruns overwrite in place and leave no temporary file
    F.save_figure(fig, tmp_path / "sub" / "fig09_head_kinematics_8.5g.png")
    assert sorted(p.name for p in (tmp_path / "sub").iterdir()) == names


# ---------------------------------------------------------------------------------------------
# Reporting
# ---------------------------------------------------------------------------------------------
def test_markdown_table_escapes_and_formats():
    df = pd.DataFrame({"name": ["a|b", "c*d"], "x": [1.23456, np.nan], "n": [3, 4]})
    md = R.markdown_table(df, float_format="{:.2f}")
    lines = md.strip().splitlines()
    assert lines[0] == "| name | x | n |"
    assert lines[1] == "| :--- | ---: | ---: |"
    assert lines[2] == "| a\\|b | 1.23 | 3 |"
    assert lines[3] == f"| c\\*d | {R.NA_REP} | 4 |"
    # every row has the same number of unescaped cell separators
    counts = {ln.replace("\\|", "").count("|") for ln in lines}
    assert counts == {4}
    assert R.markdown_table(df, float_format="%.1f").splitlines()[2] == "| a\\|b | 1.2 | 3 |"
    assert "No rows" in R.markdown_table(df.iloc[0:0])


def test_validation_table_marks_fail_rows():
    v = synthetic_validation()
    md = R.validation_table(v)
    rows = md.strip().splitlines()[2:]
    assert len(rows) == 4
    fail_rows = [r for r in rows if "FAIL" in r]
    assert len(fail_rows) == 1 and "time\\_peak\\_head\\_extension\\_ms" in fail_rows[0]
    assert all("FAIL" not in r for r in rows if "min\\_head\\_z" in r)
    one = R.validation_table(v, case="calibration")
    assert one.splitlines()[0].startswith("| quantity |") and len(one.strip().splitlines()) == 3
    assert "**FAIL**" in R.validation_table(v, style="bold")
    with pytest.raises(ValueError, match="status"):
        R.validation_table(v.drop(columns="status"))


def test_pass_fail_summary_counts():
    counts = R.pass_fail_counts(synthetic_validation())
    row = counts.set_index("case").loc["whiplash_8.5g_none"]
    assert (row["pass"], row["fail"], row["no-data"], row["total"]) == (1, 1, 1, 3)
    assert counts.iloc[-1]["case"] == "all" and counts.iloc[-1]["total"] == 4
    text = R.pass_fail_summary(synthetic_validation())
    assert "4 compared quantities" in text and "**1 FAIL**" in text


def test_validation_groups():
    g = R.validation_groups(synthetic_validation())
    assert len(g["whiplash"]) == 3 and len(g["calibration"]) == 1
    assert len(g["findings"]) == 2 and g["other"].empty


def test_table1_and_parameters_and_provenance():
    t1 = pd.DataFrame([("none", "max_tension", "C2-C3", 88.0, 95.0),
                       ("passive", "max_tension", "C2-C3", np.nan, 223.0)],
                      columns=["muscles", "quantity", "level", "model_N", "paper_N"])
    md = R.table1_markdown(t1)
    assert "| 8.5 g | max tension | none | 88 / 95 |" in md and f"{R.NA_REP} / 223" in md
    p = R.parameters_markdown({"discs": {"C2-C3": {"k": {"value": 2.0, "unit": "Nm/rad", "source": "fit"}}}})
    assert "| C2-C3.k | 2 | Nm/rad | fit |" in p
    prov = R.provenance_markdown({"ds": {"citation": "X (2001)", "licence": "CC-BY",
                                         "script": "scripts/a.py", "url": "https://e.org/a_b"}})
    assert prov.startswith("## ds") and "`scripts/a.py`" in prov and "<https://e.org/a_b>" in prov


# ---------------------------------------------------------------------------------------------
# Render script + book build (slow)
# ---------------------------------------------------------------------------------------------
def _run_render(root: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(RENDER_SCRIPT), "--results", str(root / "results"),
         "--reference-data", str(root / "reference_data"), "--out", str(root / "report" / "_generated")],
        cwd=REPO, capture_output=True, text=True, timeout=300)


def _build_book(root: Path) -> subprocess.CompletedProcess:
    jb = Path(sys.executable).with_name("jupyter-book")
    cmd = [str(jb)] if jb.exists() else [sys.executable, "-m", "jupyter_book"]
    env = {**os.environ, "no_proxy": "*", "http_proxy": "http://127.0.0.1:9", "https_proxy": "http://127.0.0.1:9"}
    return subprocess.run(cmd + ["build", str(root / "report"), "--warningiserror", "--nitpick",
                                 "--keep-going", "--all"],
                          capture_output=True, text=True, timeout=600, env=env)


def test_render_rejects_malformed_input_naming_the_file(tmp_path):
    (tmp_path / "results" / "summary").mkdir(parents=True)
    bad = tmp_path / "results" / "summary" / "validation.csv"
    synthetic_validation().drop(columns="status").to_csv(bad, index=False)
    r = _run_render(tmp_path)
    assert r.returncode == 2
    assert str(bad) in r.stderr and "status" in r.stderr
    assert not (tmp_path / "report" / "_generated" / "manifest.json").exists()


@pytest.mark.slow
@pytest.mark.parametrize("complete", [True, False], ids=["all-inputs", "optional-missing"])
def test_render_and_build_book(tmp_path, complete):
    write_results_tree(tmp_path, complete=complete)
    shutil.copytree(REPO / "report", tmp_path / "report",
                    ignore=shutil.ignore_patterns("_build", "_generated"))
    r = _run_render(tmp_path)
    assert r.returncode == 0, r.stderr
    gen = tmp_path / "report" / "_generated"
    for name in ("validation_all.md", "validation_whiplash.md", "validation_findings.md",
                 "calibration_errors.md", "table1.md", "metrics_8.5g.md", "parameters.md",
                 "provenance.md"):
        assert (gen / name).is_file(), name
    assert (gen / "figures" / "fig10_intervertebral_rotations_8.5g.png").is_file()
    manifest = json.loads((gen / "manifest.json").read_text())
    if complete:
        assert set(manifest["figures"].values()) == {"copied"}
        assert set(manifest["fragments"].values()) == {"generated"}
    else:
        assert set(manifest["figures"].values()) == {"placeholder"}
        assert "not available in this run" in (gen / "table1.md").read_text()
    assert not list(gen.rglob("*.tmp"))

    b = _build_book(tmp_path)
    log = b.stdout + b.stderr
    assert b.returncode == 0, log[-5000:]
    assert "WARNING" not in log, log[-5000:]
    html = tmp_path / "report" / "_build" / "html"
    assert (html / "index.html").is_file()
    intro = (html / "intro.html").read_text(encoding="utf-8")
    assert "time_peak_head_extension_ms" in intro and "FAIL" in intro
    assert "4 compared quantities" in intro
    whiplash = " ".join((html / "whiplash.html").read_text(encoding="utf-8").split())
    assert "not publicly available" in whiplash
    if complete:
        assert "Panjabi MM et al. (2001)" in (html / "provenance.html").read_text(encoding="utf-8")
        model = (html / "model.html").read_text(encoding="utf-8")
        assert "disc.C2-C3.k_flexion" in model and "articulation_nodes (15 entries)" in model
        # the quoted numbers of the prose are those generated from this results tree
        numbers = yaml.safe_load((gen / "numbers.yml").read_text(encoding="utf-8"))
        assert f"It extends {numbers['w85_peak_head_extension']} relative to T1" in whiplash
        assert "{{" not in whiplash
        # MathJax is served by the book itself, not by a CDN
        assert (html / "_static" / "mathjax" / "tex-chtml.js").is_file()
        assert "cdn.jsdelivr.net" not in model and "_static/mathjax/tex-chtml.js" in model


# ---------------------------------------------------------------------------------------------
# The built pages in a real browser, with the network off (slow; needs Chromium)
# ---------------------------------------------------------------------------------------------
CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def chromium_binary() -> str | None:
    return next((path for path in map(shutil.which, CHROMIUM_NAMES) if path), None)


def chromium(binary: str, page: Path, profile: Path, *output: str) -> subprocess.CompletedProcess:
    """Headless Chromium on ``page`` with every remote host unreachable (an unreachable proxy and
    no name resolution), so that anything the page needs from the network fails to load."""
    return subprocess.run([binary, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                           "--disable-component-update", "--disable-sync", "--no-first-run",
                           f"--user-data-dir={profile}", "--proxy-server=127.0.0.1:9",
                           "--host-resolver-rules=MAP * ~NOTFOUND", "--virtual-time-budget=10000",
                           *output, page.as_uri()], capture_output=True, text=True, timeout=180)


@pytest.mark.slow
def test_built_pages_render_equations_offline(tmp_path):
    """model.html, opened in headless Chromium without network access, shows typeset equations:
    one MathJax container per maths element of the page and no raw TeX delimiters left."""
    binary = chromium_binary()
    if binary is None:
        pytest.skip(f"Chromium not found (looked for {', '.join(CHROMIUM_NAMES)}); install it "
                    "(Debian: apt-get install chromium) to check that the report's equations render")
    write_results_tree(tmp_path, complete=True)
    shutil.copytree(REPO / "report", tmp_path / "report", ignore=shutil.ignore_patterns("_build", "_generated"))
    assert _run_render(tmp_path).returncode == 0
    b = _build_book(tmp_path)
    assert b.returncode == 0, (b.stdout + b.stderr)[-5000:]
    page = tmp_path / "report" / "_build" / "html" / "model.html"
    source = page.read_text(encoding="utf-8")
    n_math = source.count('class="math notranslate nohighlight"')
    assert n_math >= 5, "model.html should hold the element laws' equations"
    run = chromium(binary, page, tmp_path / "profile", "--dump-dom")
    assert run.returncode == 0, run.stderr[-3000:]
    dom = run.stdout
    assert dom.count("<mjx-container") >= n_math, f"{dom.count('<mjx-container')} typeset of {n_math} maths elements"
    text = re.sub(r"<script.*?</script>", " ", dom, flags=re.S)
    for raw in ("\\(", "\\[", "$$"):
        assert raw not in text, f"raw TeX {raw!r} left in the rendered page"
    assert "<mjx-merror" not in dom, "MathJax reported a TeX error"
    shot = tmp_path / "model.png"
    chromium(binary, page, tmp_path / "profile2", f"--screenshot={shot}", "--window-size=1280,2400")
    assert shot.is_file() and shot.stat().st_size > 10_000


def test_chromium_lookup_reports_absence(tmp_path, monkeypatch):
    """Where no Chromium is on the PATH the browser test skips (it does not fail)."""
    monkeypatch.setenv("PATH", str(tmp_path))
    assert chromium_binary() is None
    fake = tmp_path / "chromium"
    fake.write_text("#!/bin/sh\n")
    fake.chmod(0o755)
    assert chromium_binary() == str(fake)


# ---------------------------------------------------------------------------------------------
# Nightingale 2007 (calibration beyond the neutral zone): validation rows, table, figure
# ---------------------------------------------------------------------------------------------
def _nightingale_errors(model_at_end: float, rms: float) -> pd.DataFrame:
    """Synthetic nightingale_check errors: one segment / side, band -12 ... -6 deg, mean SD 2 deg."""
    return pd.DataFrame([{"segment": "C4-C5", "direction": "extension", "moment_Nm": -3.5,
                          "model_rotation_deg": model_at_end, "mean_rotation_deg": -9.0, "lower_rotation_deg": -12.0,
                          "upper_rotation_deg": -6.0, "error_deg": model_at_end + 9.0, "sd_deg": 3.0,
                          "rms_error_deg": rms, "mean_sd_deg": 2.0}])


def test_nightingale_rows_status_against_one_sd():
    from spine_model.validation.rows import nightingale_rows
    inside = nightingale_rows(_nightingale_errors(-7.0, 1.5))
    assert [r["case"] for r in inside] == ["segment_C4C5_flexibility"] * 2
    assert [r["status"] for r in inside] == ["pass", "pass"]
    assert inside[0]["quantity"] == "rotation at -3.5 Nm (Nightingale 2007 C4-C5 extension)"
    assert (inside[0]["lower"], inside[0]["upper"]) == (-12.0, -6.0)
    outside = nightingale_rows(_nightingale_errors(-5.0, 2.5))
    assert [r["status"] for r in outside] == ["fail", "fail"]


def test_nightingale_before_after_table_reads_the_validation_rows():
    from spine_model.validation.rows import nightingale_rows, to_frame
    validation = to_frame(nightingale_rows(_nightingale_errors(-8.0, 0.5)))
    previous = _nightingale_errors(-5.0, 2.5)
    text = R.nightingale_before_after(validation, previous, {"panjabi_deg": -30.0, "nightingale_mean_deg": -20.0,
                                                             "nightingale_lower_deg": -25.0})
    line = [ln for ln in text.splitlines() if ln.startswith("| C4-C5")][0]
    assert "| -5.0 | -8.0 | pass |" in line and "2.5 / 0.5 / 2.0" in line
    assert "-30.0°" in text and "-25.0°" in text
    assert "not available" in R.nightingale_before_after(validation.iloc[0:0], previous).lower()


def test_plot_calibration_beyond_neutral_zone():
    moments = np.linspace(-3.5, 3.5, 15)
    curves = pd.DataFrame({"segment": "C4-C5", "moment_Nm": moments, "rotation_deg": 2.5 * moments})
    steps = np.arange(-7, 8) * 0.5
    nightingale = pd.DataFrame({"segment": "C4-C5", "moment_Nm": steps, "mean_rotation_deg": 2.4 * steps,
                                "lower_rotation_deg": 2.4 * steps - 1, "upper_rotation_deg": 2.4 * steps + 1})
    panjabi = pd.DataFrame({"segment": "C4-C5", "moment_Nm": [-1.0, 1.0], "rotation_deg": [-2.0, 2.0]})
    fig = F.plot_calibration_beyond_neutral_zone(curves, nightingale, panjabi)
    assert isinstance(fig, Figure) and len(fig.axes) == 1 and fig.axes[0].get_title() == "C4-C5"
    with pytest.raises(ValueError, match="Nightingale table"):
        F.plot_calibration_beyond_neutral_zone(curves, nightingale.drop(columns="lower_rotation_deg"), panjabi)


def test_whiplash_before_after_pairs_previous_and_this_run():
    previous = pd.DataFrame({"metric": ["min_head_z_mm", "max_disc_tension_C2-C3_N"], "unit": ["mm", "N"],
                             "none": [-80.0, 1500.0], "passive": [-70.0, 900.0]})
    now = {"none": pd.DataFrame({"metric": ["min_head_z_mm"], "value": [-60.0]})}
    text = R.whiplash_before_after(previous, now)
    assert "none: previous → this" in text and "passive" not in text
    assert "| min\\_head\\_z\\_mm | mm | -80 → -60 |" in text  # markdown-escaped underscores
    assert f"1500 → {R.NA_REP}" in text
    assert "not available" in R.whiplash_before_after(previous, {}).lower()


def test_section_load_table_lays_levels_out_as_columns():
    metrics = {"none": pd.DataFrame({"metric": ["max_section_tension_C0-C1_N", "max_section_tension_C7-T1_N",
                                                "max_section_extension_moment_C7-T1_Nm"],
                                     "value": [630.4, 677.0, 71.2]})}
    text = R.section_load_table(metrics)
    header = text.splitlines()[0]
    assert header.index("C0-C1") < header.index("C7-T1")  # anatomical order
    assert "| max tension \\[N\\] | none | 630 | 677 |" in text  # markdown-escaped brackets
    assert f"| max compression \\[N\\] | none | {R.NA_REP} | {R.NA_REP} |" in text
    assert f"| max extension moment \\[Nm\\] | none | {R.NA_REP} | 71 |" in text
    assert "not available" in R.section_load_table({}).lower()


# ---------------------------------------------------------------------------------------------
# Injury criteria chapter
# ---------------------------------------------------------------------------------------------
def _injury_summary(nic_oc_values):
    """A synthetic summary: one whiplash case per NIC_OC_max value (other criteria fixed)."""
    from spine_model.validation.injury import SUMMARY_COLUMNS
    rows = []
    for index, value in enumerate(nic_oc_values):
        case = f"whiplash_{index}.0g_none"
        for criterion, v in (("NIC_max", value / 2), ("NIC_OC_max", value), ("Nkm_max", 1.5), ("Nea", 1.5),
                             ("Nep", 0.2), ("Nfa", 0.1), ("Nfp", 0.0), ("IV-NIC_extension_C5-C6", 1.0),
                             ("IV-NIC_flexion_C5-C6", 0.5), ("upper_neck_Fx_min", -100.0)):
            rows.append({"case": case, "family": "whiplash", "group": "whiplash", "pulse": f"{index} g",
                         "muscles": "none", "criterion": criterion, "value": v, "unit": "-", "time_ms": 50.0})
    return pd.DataFrame(rows, columns=SUMMARY_COLUMNS)


def test_injury_fragments_set_the_values_beside_the_published_ones():
    from spine_model.validation.injury import REFERENCE_VALUES
    fragments = R.injury_fragments(_injury_summary([20.0, 9.0, 5.0]), REFERENCE_VALUES)
    assert set(fragments) == set(R.injury_fragment_names())
    table = [line for line in fragments["injury_whiplash_references.md"].splitlines() if line.startswith("| ")]
    header = [c.strip() for c in table[0].strip("|").split("|")]
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in table[2:]]  # after the separator
    oc_15 = header.index("NIC OC vs 15")
    oc_87 = header.index("NIC OC vs 8.7 (7.7–9.7)")
    assert [row[oc_15] for row in cells] == ["above", "below", "below"]
    assert [row[oc_87] for row in cells] == ["above", "within", "below"]  # 9.0 lies in 7.7-9.7
    assert all(row[header.index("Nkm max vs 1")] == "above" for row in cells)
    assert all(row[header.index("IV-NIC C5-C6 ext. vs 1.5")] == "below" for row in cells)
    assert "1.00/0.50" in fragments["injury_whiplash_ivnic.md"]
    assert "Nea" in fragments["injury_whiplash_nkm.md"]  # the largest combination is named
    assert "No NBDL 15 g frontal case" in fragments["injury_nbdl15g_nic.md"]
    missing = R.injury_fragments(None, REFERENCE_VALUES)
    assert "not available" in missing["injury_whiplash_nic.md"] and "Panjabi" in missing["injury_references.md"]
    with pytest.raises(ValueError, match="injury_summary.csv: missing"):
        R.injury_fragments(_injury_summary([1.0]).drop(columns="group"), REFERENCE_VALUES)


def test_injury_figures_draw_the_published_values_with_their_sources():
    from spine_model.validation.injury import figure_references
    time = np.linspace(0.0, 300.0, 61)
    frame = pd.DataFrame({"time_ms": time, "NIC_OC_m2_per_s2": np.sin(time / 50), "NIC_CG_m2_per_s2": time / 30,
                          "Nkm": time / 300, "Fx_N": -time, "Fz_N": time, "My_Nm": -time / 10})
    curves = {"none": {"8.5 g": frame}, "active": {"8.5 g": frame}}
    made = F.injury_figures(curves, figure_references())
    assert set(made) == set(F.INJURY_FIGURES)
    nic = made["injury_nic_whiplash"]
    lines = {line.get_label(): line for line in nic.axes[0].get_lines()}
    proposed = [label for label in lines if "proposed threshold (Panjabi et al. 2005)" in label]
    assert len(proposed) == 1 and lines[proposed[0]].get_ydata()[0] == pytest.approx(15.0)
    assert [a.get_title() for a in nic.axes[:2]] == ["muscles: none", "muscles: active"]  # state order
    loads = made["injury_upper_neck_whiplash"]
    fx_levels = sorted(line.get_ydata()[0] for line in loads.axes[0].get_lines() if "Schmitt" in line.get_label()
                       or line.get_label() == "_minus")
    assert fx_levels == pytest.approx([-845.0, 845.0])
    placeholders = F.injury_figures({}, figure_references())
    assert set(placeholders) == set(F.INJURY_FIGURES)
