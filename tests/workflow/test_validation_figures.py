"""Tests of spine_model.report.validation_figures: Fig 6 motion-segment bars, model vs Panjabi 2001 rows,
ligament laws vs Mattucci & Cronin 2015.

Synthetic inputs are arbitrary shapes (not reference data); the fit tests use the curated
reference_data/mattucci2015_ligaments tables and the packaged model parameters.
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from spine_model.report import validation_figures as V  # noqa: E402
from spine_model.cases.segment import SEGMENT_LOADS  # noqa: E402
from spine_model.model.parameters import resolve_model  # noqa: E402

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


# ---------------------------------------------------------------------------------------------
# Synthetic inputs
# ---------------------------------------------------------------------------------------------
def synthetic_response(load: str, steps: int = 10, force=39.0, moment=1.8, rotation_per_nm=3.0) -> pd.DataFrame:
    """Linear response: the load's own axis moves, 0.01 mm/N or ``rotation_per_nm`` deg/Nm."""
    kind, axis, sign = SEGMENT_LOADS[load]
    factor = np.linspace(0.1, 1.0, steps)
    value = factor * sign * (force if kind == "force" else moment)
    data = {"load_factor": factor, "load_value": value, "load_unit": "N" if kind == "force" else "Nm"}
    for i, a in enumerate("xyz"):
        data[f"translation_{a}_mm"] = 0.01 * value if (kind == "force" and i == axis) else 0.001 * factor
        data[f"rotation_{a}_deg"] = rotation_per_nm * value if (kind == "moment" and i == axis) else 0.0
    return pd.DataFrame(data)


def synthetic_responses(**kwargs) -> dict[str, pd.DataFrame]:
    return {load: synthetic_response(load, **kwargs) for load in V.FIG06_ORDER}


def synthetic_panjabi(plus=4.0, minus=-5.0) -> pd.DataFrame:
    return pd.DataFrame([{"level": "C3-C4", "direction": d, "rotation_at_plus_1Nm_deg": plus,
                          "rotation_at_minus_1Nm_deg": minus, "rom_deg": plus - minus}
                         for d in ("flexion_extension", "lateral_bending", "axial_rotation")])


def assert_written(paths, stem):
    assert sorted(p.suffix for p in paths) == [".png", ".svg"]
    png, svg = stem.with_suffix(".png"), stem.with_suffix(".svg")
    assert png.read_bytes()[:8] == PNG_MAGIC
    assert png.stat().st_size > 10_000
    assert b"<svg" in svg.read_bytes()[:2000]


# ---------------------------------------------------------------------------------------------
# Figure 6
# ---------------------------------------------------------------------------------------------
def test_fig06_writes_png_and_svg(tmp_path):
    stem = tmp_path / "figs" / "fig06_segment_C3C4"
    paths = V.fig06_segment_bars(synthetic_responses(), synthetic_panjabi(), stem)
    assert_written(paths, stem)


def test_fig06_accepts_metrics_tables(tmp_path):
    metrics = {}
    for load, r in synthetic_responses().items():
        last = r.iloc[-1]
        rows = [{"metric": c, "value": last[c], "unit": "mm" if "translation" in c else "deg"}
                for c in V.TRANSLATION_COLUMNS + V.ROTATION_COLUMNS]
        rows.append({"metric": "load", "value": last["load_value"], "unit": last["load_unit"]})
        metrics[load] = pd.DataFrame(rows)
    assert_written(V.fig06_segment_bars(metrics, synthetic_panjabi(), tmp_path / "f6"), tmp_path / "f6")


def test_fig06_refuses_a_missing_load_case(tmp_path):
    responses = synthetic_responses()
    del responses["left_axial_rotation"]
    with pytest.raises(ValueError, match=r"missing: \['left_axial_rotation'\]"):
        V.fig06_segment_bars(responses, synthetic_panjabi(), tmp_path / "f6")
    assert not (tmp_path / "f6.png").exists()
    responses = synthetic_responses()
    responses["torsion"] = responses["flexion"]
    with pytest.raises(ValueError, match="unknown load case"):
        V.fig06_segment_bars(responses, synthetic_panjabi(), tmp_path / "f6")


def test_panjabi_rotation_maps_signs_onto_project_frame():
    rom = synthetic_panjabi(plus=4.0, minus=-5.0)  # Panjabi: + = flexion / LEFT bending / LEFT axial
    assert V.panjabi_rotation(rom, "C3-C4", "flexion") == pytest.approx(4.0)
    assert V.panjabi_rotation(rom, "C3-C4", "extension") == pytest.approx(-5.0)
    # project rot_x = RIGHT bending: right bending is Panjabi's minus side, sign flipped
    assert V.panjabi_rotation(rom, "C3-C4", "right_lateral_bending") == pytest.approx(5.0)
    assert V.panjabi_rotation(rom, "C3-C4", "left_lateral_bending") == pytest.approx(-4.0)
    assert V.panjabi_rotation(rom, "C3-C4", "left_axial_rotation") == pytest.approx(4.0)
    assert V.panjabi_rotation(rom, "C3-C4", "right_axial_rotation") == pytest.approx(-5.0)
    assert np.isnan(V.panjabi_rotation(rom, "C0-C1", "flexion"))


def test_segment_comparison_rows_from_responses_and_curve():
    rom = synthetic_panjabi(plus=4.0, minus=-5.0)
    # synthetic model: 3 deg/Nm about the load axis -> 3 deg at 1 Nm (project frame)
    rows = V.segment_comparison_rows(rom, responses=synthetic_responses(rotation_per_nm=3.0))
    assert list(rows["load"]) == list(V.COMPARISON_ORDER)
    by_load = rows.set_index("load")
    # Panjabi convention: right bending is negative for model and Panjabi alike
    assert by_load.loc["right_lateral_bending", "model_rotation_deg"] == pytest.approx(-3.0)
    assert by_load.loc["right_lateral_bending", "panjabi_rotation_deg"] == pytest.approx(-5.0)
    assert by_load.loc["right_lateral_bending", "difference_deg"] == pytest.approx(2.0)
    assert by_load.loc["flexion", "relative_error"] == pytest.approx(-0.25)
    assert set(rows["model_source"]) == {"Fig 6 response interpolated at 1 Nm"}

    curve = pd.DataFrame([{"level": "C3-C4", "direction": d, "moment_Nm": m, "rotation_deg": r}
                          for d in ("flexion_extension", "lateral_bending", "axial_rotation")
                          for m, r in ((-1.0, -6.0), (-0.5, -2.0), (0.5, 1.0), (1.0, 4.4))])
    rows = V.segment_comparison_rows(rom, curve=curve).set_index("load")
    assert rows.loc["flexion", "model_rotation_deg"] == pytest.approx(4.4)
    assert rows.loc["left_lateral_bending", "model_rotation_deg"] == pytest.approx(4.4)
    assert rows.loc["right_axial_rotation", "difference_deg"] == pytest.approx(-1.0)
    with pytest.raises(ValueError, match="flexibility curve or the Fig 6 responses"):
        V.segment_comparison_rows(rom)


def test_model_at_1nm_needs_load_steps_reaching_1nm():
    short = synthetic_response("flexion", moment=0.8)
    assert np.isnan(V._model_at_1nm(short, "flexion"))
    assert V._model_at_1nm(synthetic_response("extension", rotation_per_nm=2.0), "extension") == pytest.approx(-2.0)


# ---------------------------------------------------------------------------------------------
# Ligament laws vs Mattucci 2015
# ---------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def base_model():
    return resolve_model()


def synthetic_mattucci(tmp_path, model, scale=1.0, specimens=True):
    """corridors.csv = ``scale`` x the model law on 0..3 mm; two specimen curves per type
    (specimens.csv, written only when ``specimens``)."""
    mdir = tmp_path / "mattucci"
    mdir.mkdir(parents=True)
    d = np.linspace(0.0, 3.0, 13)
    corridor, failures, curves = [], [], []
    for ligament, mtype in V.MATTUCCI_TYPE.items():
        mean = scale * V.law_force(model, ligament, d)
        for x, f in zip(d, mean):
            corridor.append({"ligament": mtype, "displacement_mm": x, "force_mean_N": f,
                             "force_sd_N": 0.1 * f, "n_specimens": 2})
        for j, factor in enumerate((0.8, 1.2)):
            failures.append({"ligament": mtype, "specimen": f"S{j}", "side": "", "level": "C3-C4",
                             "source_file": f"raw/{mtype}_{j}.csv", "nofailure_max_displacement_mm": 3.3,
                             "nofailure_end_displacement_mm": 3.3, "nofailure_end_force_N": factor * mean[-1],
                             "failure_elongation_mm": 3.3, "failure_force_N": factor * mean[-1]})
            curves += [{"ligament": mtype, "specimen": f"S{j}", "side": "", "level": "C3-C4", "point": i + 1,
                        "elongation_mm": 1.1 * x, "force_N": factor * f} for i, (x, f) in enumerate(zip(d, mean))]
    pd.DataFrame(corridor).to_csv(mdir / "corridors.csv", index=False)
    pd.DataFrame(failures).to_csv(mdir / "failure_points.csv", index=False)
    if specimens:
        pd.DataFrame(curves).to_csv(mdir / "specimens.csv", index=False)
    return mdir


def test_ligament_figure_writes_png_and_svg(tmp_path, base_model):
    mdir = synthetic_mattucci(tmp_path / "with", base_model)
    stem = tmp_path / "out" / "ligament_laws"
    assert_written(V.ligament_law_figure(base_model, mdir, stem), stem)
    # without specimens.csv the figure is still written (corridor and failure points only)
    mdir2 = synthetic_mattucci(tmp_path / "without", base_model, specimens=False)
    stem2 = tmp_path / "out" / "ligament_laws_no_specimens"
    assert_written(V.ligament_law_figure(base_model, mdir2, stem2), stem2)


def test_read_specimen_curves_synthetic(tmp_path, base_model):
    mdir = synthetic_mattucci(tmp_path, base_model)
    failures = pd.read_csv(mdir / "failure_points.csv")
    curves = V.read_specimen_curves(failures, "ALL", mdir)
    assert [label for label, _ in curves] == ["S0 C3-C4", "S1 C3-C4"]
    law = V.law_force(base_model, "ALL", np.linspace(0.0, 3.0, 13))
    for (_, c), factor in zip(curves, (0.8, 1.2)):
        assert list(c.columns) == ["displacement_mm", "force_N"]
        np.testing.assert_allclose(c["displacement_mm"], 1.1 * np.linspace(0.0, 3.0, 13))
        np.testing.assert_allclose(c["force_N"], factor * law)
    # no specimens.csv: no curves (the figure notes it); a listed specimen without a curve: error
    assert V.read_specimen_curves(failures, "ALL", tmp_path / "absent") == []
    extra = pd.concat([failures, failures.iloc[[0]].assign(specimen="S9")], ignore_index=True)
    with pytest.raises(FileNotFoundError, match="S9"):
        V.read_specimen_curves(extra, "ALL", mdir)


def test_read_specimen_curves_on_curated_data():
    """The curated specimens.csv (no ../shared needed) holds one curve per failure_points.csv row,
    ending at that row's damage onset and covering its maximum no-failure elongation."""
    failures = pd.read_csv(V.MATTUCCI_DIR / "failure_points.csv")
    laws_table = pd.read_csv(V.MATTUCCI_DIR / "ligament_laws.csv").set_index("ligament")
    for mtype in V.MATTUCCI_TYPE.values():
        curves = V.read_specimen_curves(failures, mtype)
        fp = failures[failures["ligament"] == mtype]
        assert len(curves) == len(fp) == laws_table.loc[mtype, "n_specimens"]
        assert len({label for label, _ in curves}) == len(curves), mtype  # capsular sides kept apart
        for (label, c), row in zip(curves, fp.itertuples(index=False)):
            assert len(c) >= 5, label
            assert c["displacement_mm"].iloc[-1] == pytest.approx(row.nofailure_end_displacement_mm, abs=6e-4)
            assert c["force_N"].iloc[-1] == pytest.approx(row.nofailure_end_force_N, abs=6e-3)
            assert c["displacement_mm"].max() == pytest.approx(row.nofailure_max_displacement_mm, abs=6e-4)


def test_ligament_fit_rows_synthetic_units(tmp_path, base_model):
    # a corridor made of the law itself must give RMS 0 (catches mm / m and N/mm / N/m slips)
    mdir = synthetic_mattucci(tmp_path, base_model)
    rows = V.ligament_fit_rows(base_model, mdir).set_index("ligament")
    for ligament in V.MATTUCCI_TYPE:
        assert rows.loc[ligament, "rms_error_N"] == pytest.approx(0.0, abs=1e-9)
        assert rows.loc[ligament, "elongation_max_mm"] == pytest.approx(3.0)
        assert rows.loc[ligament, "n_specimens"] == 2


def test_ligament_fit_rows_on_curated_data(base_model):
    rows = V.ligament_fit_rows(base_model, V.MATTUCCI_DIR).set_index("ligament")
    assert list(rows.index) == list(V.LIGAMENT_PANELS)
    curated = pd.read_csv(V.MATTUCCI_DIR / "ligament_laws.csv").set_index("ligament")
    stiff = resolve_model({f"ligament.{lig}.stiffness": 2.0 * base_model.value(f"ligament.{lig}.stiffness")
                           for lig in V.MATTUCCI_TYPE})
    stiff_rows = V.ligament_fit_rows(stiff, V.MATTUCCI_DIR).set_index("ligament")
    for ligament, mtype in V.MATTUCCI_TYPE.items():
        rms = rows.loc[ligament, "rms_error_N"]
        assert np.isfinite(rms) and rms > 0.0
        # the packaged laws are the curated fits: same RMS as ligament_laws.csv (rounded tables)
        assert rms == pytest.approx(curated.loc[mtype, "fit_rmse_N"], abs=0.01)
        assert rows.loc[ligament, "n_specimens"] == curated.loc[mtype, "n_specimens"]
        assert rows.loc[ligament, "elongation_max_mm"] > 1.0
        # a doubled stiffness fits the specimen mean worse
        assert rms < stiff_rows.loc[ligament, "rms_error_N"]
    assert np.isnan(rows.loc["SSL", "rms_error_N"])
    assert "no Mattucci" in rows.loc["SSL", "note"]


def test_read_mattucci_requires_corridors(tmp_path):
    with pytest.raises(FileNotFoundError, match="corridors.csv"):
        V.read_mattucci(tmp_path)
