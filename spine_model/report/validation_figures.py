"""Validation figures and tables of the model's components against public data.

- :func:`fig06_segment_bars`: the paper's Fig 6 - C3-C4 motion-segment translations and rotations
  under the twelve load cases (1.8 Nm moments, 39 N shear, 73.6 N axial forces) - with Panjabi et
  al. 2001 rotations at their +/-1 Nm end where the load is a pure moment;
  :func:`segment_comparison_rows`: model vs Panjabi 2001 at +/-1 Nm in a tidy table.
- :func:`ligament_law_figure`: the model's ligament force-elongation laws beside the Mattucci &
  Cronin 2015 specimen curves and their mean +/- 1 SD corridor; :func:`ligament_fit_rows`: RMS
  force error of each law against the corridor mean.

Plotting follows :mod:`spine_model.report.figures` (object-oriented Matplotlib on an Agg canvas, the same
STYLE; files written by :func:`spine_model.report.figures.save_figure` as PNG and SVG). Units: mm, deg,
N, Nm. Project frame: x anterior, y left, z superior; rotations of the upper vertebra relative to
the lower: x = right lateral bending, y = flexion, z = left axial rotation. Panjabi 2001 signs:
flexion, LEFT lateral bending, LEFT axial rotation positive (mapped with
:data:`spine_model.cases.segment.DIRECTION_AXIS`).

No experimental value is invented or extrapolated: Panjabi's curves end at +/-1 Nm and are drawn
there (not at 1.8 Nm); the paper's own experimental Fig 6 values (its ref. [23]) are not public
here, so the translations are model-only.
"""
from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from spine_model.laws import tissue as laws
from spine_model import REPO
from spine_model.cases.segment import DIRECTION_AXIS, SEGMENT_LOAD_LABELS, SEGMENT_LOADS
from spine_model.report.figures import STYLE, _new_figure, _require_columns, _style_axes, add_note, save_figure
from spine_model.model.parameters import DISC_LEVELS, ResolvedModel
from spine_model.validation.rating import relative_error

PANJABI_DIR = REPO / "reference_data" / "panjabi2001_cervical_flexibility"
MATTUCCI_DIR = REPO / "reference_data" / "mattucci2015_ligaments"
"""Curated Mattucci tables: corridors, failure points, fitted laws and the per-specimen curves
(``specimens.csv``, the No_Failure curves as recorded, rounded)."""
SPECIMEN_COLUMNS = ("ligament", "specimen", "side", "level", "point", "elongation_mm", "force_N")

AXES = ("x", "y", "z")
TRANSLATION_COLUMNS = tuple(f"translation_{a}_mm" for a in AXES)
ROTATION_COLUMNS = tuple(f"rotation_{a}_deg" for a in AXES)
FIG06_ORDER = ("anterior_shear", "posterior_shear", "left_lateral_shear", "right_lateral_shear",
               "tension", "compression", "right_lateral_bending", "left_lateral_bending",
               "flexion", "extension", "left_axial_rotation", "right_axial_rotation")
"""Load cases in the order of the paper's Fig 6 caption (forces in the top row, moments below)."""

COMPARISON_ORDER = ("flexion", "extension", "left_lateral_bending", "right_lateral_bending",
                    "left_axial_rotation", "right_axial_rotation")
"""Moment loads in the order of Panjabi's directions, + side (flexion / left / left) first."""

PANJABI_LABEL = "Panjabi 2001, ±1 Nm (not 1.8 Nm)"
MODEL_1NM_LABEL = "model at 1 Nm (interpolated between its load steps)"
FIG06_NOTE = ("Translations and coupled rotations: model only (the paper's experimental Fig 6 values, "
              "its ref. [23], are not public here). Panjabi 2001 average curves end at ±1 Nm: shown there "
              "beside the model at 1 Nm, not extrapolated to 1.8 Nm.")

LIGAMENT_PANELS = ("ALL", "PLL", "LF", "ISL", "JC", "SSL")
MATTUCCI_TYPE = {"ALL": "ALL", "PLL": "PLL", "LF": "LF", "ISL": "ISL", "JC": "CL"}
"""Model ligament type -> Mattucci 2015 type (CL = one facet capsule = the model's JC per side).
SSL was not tested by Mattucci & Cronin 2015."""
SSL_NOTE = ("SSL: no Mattucci 2015 data (not tested). Law mapped from a secondary compilation "
            "(BMC Musculoskelet Disord 2010 11:151, Table 3), not fitted to specimens.")
CORRIDOR_RULE = ("corridor = mean ± 1 SD (sample SD) of the specimens' force at 40 common elongations from 0 to "
                 "the 10th percentile of the specimens' maximum no-failure elongation, each specimen only up "
                 "to its own maximum (reference_data/mattucci2015_ligaments/corridors.csv)")


# ---------------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------------
def load_panjabi_rom(source=None) -> pd.DataFrame:
    """Panjabi 2001 rotations at +/-1 Nm (``rom_1Nm.csv``): a DataFrame is checked and returned,
    a path may name the file or the dataset directory (default: the curated dataset)."""
    if isinstance(source, pd.DataFrame):
        table = source
    else:
        path = Path(source) if source is not None else PANJABI_DIR
        if path.is_dir():
            path = path / "rom_1Nm.csv"
        if not path.exists():
            raise FileNotFoundError(f"Panjabi 2001 table not found: {path}")
        table = pd.read_csv(path)
    _require_columns(table, ["level", "direction", "rotation_at_plus_1Nm_deg", "rotation_at_minus_1Nm_deg"],
                     "Panjabi 2001 rom table")
    return table


def _moment_direction(load: str) -> tuple[str, int, int, int]:
    """For a moment load: (Panjabi direction, project axis, Panjabi sign of the moment, Panjabi->project sign)."""
    kind, axis, sign = SEGMENT_LOADS[load]
    if kind != "moment":
        raise ValueError(f"{load} is not a moment load")
    for direction, (dir_axis, to_project) in DIRECTION_AXIS.items():
        if dir_axis == axis:
            return direction, axis, sign * to_project, to_project
    raise KeyError(f"no Panjabi direction about project axis {axis}")


def panjabi_rotation(panjabi: pd.DataFrame, level: str, load: str) -> float:
    """Panjabi 2001 rotation [deg] at the 1 Nm end of the loading branch matching moment ``load``,
    in the project frame (the sign of the model's rotation about the load axis); NaN if absent."""
    direction, _, panjabi_sign, to_project = _moment_direction(load)
    rows = panjabi[(panjabi["level"] == level) & (panjabi["direction"] == direction)]
    if rows.empty:
        return float("nan")
    column = "rotation_at_plus_1Nm_deg" if panjabi_sign > 0 else "rotation_at_minus_1Nm_deg"
    return float(to_project * rows.iloc[0][column])


def _final_values(frame: pd.DataFrame, load: str) -> dict[str, float]:
    """Final translations / rotations and the load of one Fig 6 case, from a ``response.csv`` table
    (last load step) or a ``metrics.csv`` table (metric, value, unit)."""
    if "metric" in frame.columns:
        values = dict(zip(frame["metric"], frame["value"].astype(float)))
        missing = [c for c in TRANSLATION_COLUMNS + ROTATION_COLUMNS if c not in values]
        if missing:
            raise ValueError(f"segment case {load!r}: metrics table lacks {missing}")
        out = {c: values[c] for c in TRANSLATION_COLUMNS + ROTATION_COLUMNS}
        out["load_value"] = values.get("load", float("nan"))
        units = dict(zip(frame["metric"], frame["unit"].astype(str))) if "unit" in frame.columns else {}
        out["load_unit"] = units.get("load", "")
        return out
    _require_columns(frame, list(TRANSLATION_COLUMNS + ROTATION_COLUMNS), f"segment case {load!r} response")
    if frame.empty:
        raise ValueError(f"segment case {load!r}: empty response table")
    last = frame.iloc[-1]
    out = {c: float(last[c]) for c in TRANSLATION_COLUMNS + ROTATION_COLUMNS}
    out["load_value"] = float(last["load_value"]) if "load_value" in frame.columns else float("nan")
    out["load_unit"] = str(last["load_unit"]) if "load_unit" in frame.columns else ""
    return out


def _model_at_1nm(frame: pd.DataFrame, load: str) -> float:
    """Model rotation [deg, project frame] about the load axis at |M| = 1 Nm, linearly interpolated
    between the response's own load steps (the origin included); NaN if the table cannot give it."""
    if "metric" in frame.columns or "load_value" not in frame.columns:
        return float("nan")
    _, axis, _, _ = _moment_direction(load)
    magnitude = np.abs(frame["load_value"].to_numpy(float))
    rotation = frame[ROTATION_COLUMNS[axis]].to_numpy(float)
    if magnitude[0] > 0.0:
        magnitude, rotation = np.concatenate([[0.0], magnitude]), np.concatenate([[0.0], rotation])
    if magnitude.max() < 1.0 or np.any(np.diff(magnitude) <= 0):
        return float("nan")
    return float(np.interp(1.0, magnitude, rotation))


def _wrap(text: str, width: int) -> str:
    return "\n".join(textwrap.wrap(text, width))


def _check_responses(responses: Mapping[str, pd.DataFrame]) -> None:
    missing = [load for load in FIG06_ORDER if load not in responses]
    if missing:
        raise ValueError(f"Fig 6 needs all 12 motion-segment load cases; missing: {missing} "
                         f"(expected keys: {list(FIG06_ORDER)})")
    unknown = sorted(set(responses) - set(FIG06_ORDER))
    if unknown:
        raise ValueError(f"Fig 6: unknown load case(s) {unknown}; expected keys: {list(FIG06_ORDER)}")


def read_segment_responses(cases_dir, tag: str = "C3C4") -> dict[str, pd.DataFrame]:
    """``{load: response.csv}`` of ``<cases_dir>/segment_<tag>_<load>/`` for the 12 Fig 6 loads
    (missing cases are simply absent; :func:`fig06_segment_bars` reports them)."""
    out = {}
    for load in FIG06_ORDER:
        path = Path(cases_dir) / f"segment_{tag}_{load}" / "response.csv"
        if path.exists():
            out[load] = pd.read_csv(path)
    return out


# ---------------------------------------------------------------------------------------------
# Figure 6
# ---------------------------------------------------------------------------------------------
def plot_fig06_segment_bars(responses: Mapping[str, pd.DataFrame], panjabi=None, level: str = "C3-C4",
                            note: str | None = FIG06_NOTE):
    """Fig 6 as a :class:`~matplotlib.figure.Figure`; see :func:`fig06_segment_bars`."""
    _check_responses(responses)
    rom = load_panjabi_rom(panjabi)
    finals = {load: _final_values(responses[load], load) for load in FIG06_ORDER}
    t_max = max(abs(finals[ld][c]) for ld in FIG06_ORDER for c in TRANSLATION_COLUMNS)
    r_values = [abs(finals[ld][c]) for ld in FIG06_ORDER for c in ROTATION_COLUMNS]
    r_values += [abs(panjabi_rotation(rom, level, ld)) for ld in FIG06_ORDER[6:]
                 if np.isfinite(panjabi_rotation(rom, level, ld))]
    t_lim = 1.15 * max(t_max, 1e-3)
    r_lim = 1.15 * max(max(r_values), 1e-3)

    fig, axes = _new_figure((13.0, 6.2), nrows=2, ncols=6, squeeze=False)
    trans_colors = ["#c0504d", "#e8a09e", "#8c2d2a"]
    rot_colors = ["#1f4e79", "#8fb3d9", "#4a7fb0"]
    x_t, x_r = np.arange(3), np.arange(3) + 4.0
    for ax, load in zip(axes.ravel(), FIG06_ORDER):
        v = finals[load]
        ax.bar(x_t, [v[c] for c in TRANSLATION_COLUMNS], color=trans_colors, width=0.8, edgecolor="0.2",
               linewidth=0.5)
        ax.set_ylim(-t_lim, t_lim)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
        ax.axvline(3.0, color="0.6", linewidth=0.6, linestyle=":")
        twin = ax.twinx()
        twin.bar(x_r, [v[c] for c in ROTATION_COLUMNS], color=rot_colors, width=0.8, edgecolor="0.2",
                 linewidth=0.5)
        twin.set_ylim(-r_lim, r_lim)
        if SEGMENT_LOADS[load][0] == "moment":
            axis = SEGMENT_LOADS[load][1]
            ref = panjabi_rotation(rom, level, load)
            if np.isfinite(ref):
                twin.plot([x_r[axis] + 0.18], [ref], linestyle="none", marker="D", markersize=6,
                          markerfacecolor="none", markeredgecolor="black", markeredgewidth=1.3, zorder=5)
            at_1 = _model_at_1nm(responses[load], load)
            if np.isfinite(at_1):
                twin.plot([x_r[axis] - 0.18], [at_1], linestyle="none", marker="o", markersize=5,
                          markerfacecolor="white", markeredgecolor=STYLE["colors"]["model"],
                          markeredgewidth=1.3, zorder=5)
        ax.set_xticks(list(x_t) + list(x_r), ["x", "y", "z", "x", "y", "z"])
        ax.tick_params(labelsize=STYLE["font_size"] - 1)
        twin.tick_params(labelsize=STYLE["font_size"] - 1)
        ax.grid(True, axis="y", alpha=STYLE["grid_alpha"])
        magnitude = v["load_value"]
        unit = v["load_unit"] or ("Nm" if SEGMENT_LOADS[load][0] == "moment" else "N")
        size = f" ({abs(magnitude):g} {unit})" if np.isfinite(magnitude) else ""
        ax.set_title(f"{SEGMENT_LOAD_LABELS[load]}{size}", fontsize=STYLE["font_size"] + 1)
        column = list(FIG06_ORDER).index(load) % 6
        if column == 0:
            ax.set_ylabel("Translation (mm)", fontsize=STYLE["font_size"])
        else:
            ax.tick_params(labelleft=False)
        if column == 5:
            twin.set_ylabel("Rotation (deg)", fontsize=STYLE["font_size"])
        else:
            twin.tick_params(labelright=False)
    handles = [Patch(facecolor=trans_colors[0], edgecolor="0.2", label="translation x / y / z (model only)"),
               Patch(facecolor=rot_colors[0], edgecolor="0.2", label="rotation x / y / z (model)"),
               Line2D([], [], linestyle="none", marker="o", markerfacecolor="white",
                      markeredgecolor=STYLE["colors"]["model"], label=MODEL_1NM_LABEL),
               Line2D([], [], linestyle="none", marker="D", markerfacecolor="none", markeredgecolor="black",
                      label=PANJABI_LABEL)]
    legend = fig.legend(handles=handles, loc="outside lower center", ncols=4, fontsize=STYLE["font_size"],
                        title=_wrap(note, 170) if note else None, title_fontsize=STYLE["note_font_size"])
    if note:
        legend.get_title().set_style("italic")
    fig.suptitle(f"Motion segment {level}: displacements of the upper vertebra under the Fig 6 loads "
                 "(x anterior, y left, z superior; rotations x = right bending, y = flexion, z = left axial)",
                 fontsize=STYLE["title_size"] - 1)
    return fig


def fig06_segment_bars(responses: Mapping[str, pd.DataFrame], panjabi, path_stem, level: str = "C3-C4") -> list[Path]:
    """Paper Fig 6: bars of the 3 translations (mm, left axis) and 3 rotations (deg, right axis) of
    the upper vertebra of ``level`` under each of the 12 motion-segment loads, one panel per load
    (forces +AS ... -TNS on top, moments +RLB ... -LAR below; ``spine_model.cases.segment.SEGMENT_LOADS``).

    ``responses``: ``{load: table}`` for every key of :data:`FIG06_ORDER`, each a ``response.csv``
    (the last load step is drawn) or a ``metrics.csv`` table of the case. Raises ValueError naming
    any missing (or unknown) load case. ``panjabi``: ``rom_1Nm.csv`` as DataFrame or path (file or
    dataset directory). For the six moment loads the primary rotation carries Panjabi 2001 at its
    +/-1 Nm end (hollow diamond, legend "Panjabi 2001, ±1 Nm (not 1.8 Nm)") beside the model at 1 Nm
    interpolated between its own load steps (needs a ``response.csv`` table). Translations are
    model-only. Writes ``<path_stem>.png`` and ``.svg``; returns the paths.
    """
    fig = plot_fig06_segment_bars(responses, panjabi, level)
    return save_figure(fig, path_stem)


def segment_comparison_rows(panjabi=None, curve: pd.DataFrame | None = None,
                            responses: Mapping[str, pd.DataFrame] | None = None,
                            level: str = "C3-C4") -> pd.DataFrame:
    """Model vs Panjabi 2001 rotation at +/-1 Nm for ``level``, one row per direction and side.

    Model source, in order of preference: ``curve`` (a flexibility ``curve.csv``: level, direction,
    moment_Nm, rotation_deg in Panjabi's convention, whose end points are exactly +/-1 Nm), else the
    Fig 6 ``responses`` (rotation about the load axis interpolated at |M| = 1 Nm between the model's
    own load steps). Columns: level, direction, moment_Nm (Panjabi sign), load (the Fig 6 load of
    that sense), load_label, model_rotation_deg, panjabi_rotation_deg (both in Panjabi's convention:
    flexion, left bending, left axial rotation positive), difference_deg (model - Panjabi),
    relative_error (fraction, :func:`spine_model.validation.rating.relative_error`), model_source.
    """
    if curve is None and responses is None:
        raise ValueError("segment_comparison_rows: give a flexibility curve or the Fig 6 responses")
    rom = load_panjabi_rom(panjabi)
    if curve is not None:
        _require_columns(curve, ["level", "direction", "moment_Nm", "rotation_deg"], "flexibility curve")
    rows = []
    for load in COMPARISON_ORDER:
        direction, _, panjabi_sign, to_project = _moment_direction(load)
        reference = to_project * panjabi_rotation(rom, level, load)  # back to Panjabi's convention
        model, source = float("nan"), "none"
        if curve is not None:
            c = curve[(curve["level"] == level) & (curve["direction"] == direction)].sort_values("moment_Nm")
            if not c.empty and c["moment_Nm"].min() <= -1.0 + 1e-9 and c["moment_Nm"].max() >= 1.0 - 1e-9:
                model = float(np.interp(float(panjabi_sign), c["moment_Nm"], c["rotation_deg"]))
                source = "flexibility curve at ±1 Nm"
        if not np.isfinite(model) and responses is not None and load in responses:
            model = to_project * _model_at_1nm(responses[load], load)
            source = "Fig 6 response interpolated at 1 Nm" if np.isfinite(model) else "none"
        difference = model - reference
        rows.append({"level": level, "direction": direction, "moment_Nm": float(panjabi_sign), "load": load,
                     "load_label": SEGMENT_LOAD_LABELS[load], "model_rotation_deg": model,
                     "panjabi_rotation_deg": reference, "difference_deg": difference,
                     "relative_error": (relative_error(model, reference)
                                        if np.isfinite(model) and np.isfinite(reference) and reference != 0
                                        else float("nan")),
                     "model_source": source})
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------------------------
# Ligament laws vs Mattucci & Cronin 2015
# ---------------------------------------------------------------------------------------------
def ligament_law(model: ResolvedModel, ligament: str, level: str | None = None) -> dict[str, float]:
    """Resolved law parameters of a ligament type, in mm / N (as ``definition.ligament_definitions``:
    ``ligament.<type>.stiffness`` x ``ligament.<level>.stiffness_scale`` when ``level`` is given)."""
    scale = model.value(f"ligament.{level}.stiffness_scale") if level else 1.0
    return {"stiffness_N_per_mm": scale * model.value(f"ligament.{ligament}.stiffness") * 1e-3,
            "toe_mm": model.value(f"ligament.{ligament}.toe_elongation") * 1e3,
            "failure_mm": model.value(f"ligament.{ligament}.failure_elongation") * 1e3}


def law_force(model: ResolvedModel, ligament: str, elongation_mm, level: str | None = None) -> np.ndarray:
    """Quasi-static force [N] of the model law (:func:`spine_model.laws.tissue.ligament_elastic_force`) at
    elongations [mm] beyond the law's reference length."""
    p = ligament_law(model, ligament, level)
    k = p["stiffness_N_per_mm"] * 1e3
    toe = p["toe_mm"] * 1e-3
    return np.array([laws.ligament_elastic_force(float(d) * 1e-3, k, toe)
                     for d in np.atleast_1d(np.asarray(elongation_mm, float))])


def read_mattucci(mattucci_dir=None) -> dict[str, pd.DataFrame]:
    """The curated Mattucci tables: ``corridors`` (required), ``failure_points`` and ``laws`` (when present);
    the specimen curves are read per type by :func:`read_specimen_curves`."""
    d = Path(mattucci_dir) if mattucci_dir is not None else MATTUCCI_DIR
    path = d / "corridors.csv"
    if not path.exists():
        raise FileNotFoundError(f"Mattucci corridor table not found: {path}")
    out = {"corridors": pd.read_csv(path)}
    _require_columns(out["corridors"], ["ligament", "displacement_mm", "force_mean_N", "force_sd_N", "n_specimens"],
                     str(path))
    for key, name in (("failure_points", "failure_points.csv"), ("laws", "ligament_laws.csv")):
        if (d / name).exists():
            out[key] = pd.read_csv(d / name)
    return out


def _read_specimens(path: Path) -> pd.DataFrame:
    # side is '' for all but the capsular specimens: keep it text, not NaN
    table = pd.read_csv(path, dtype={"ligament": str, "specimen": str, "side": str, "level": str},
                        keep_default_na=False)
    _require_columns(table, list(SPECIMEN_COLUMNS), str(path))
    return table


def read_specimen_curves(failure_points: pd.DataFrame, mattucci_type: str,
                         mattucci_dir=None) -> list[tuple[str, pd.DataFrame]]:
    """No_Failure curves (displacement mm, force N, in recorded order) of the included specimens of
    one Mattucci type, in the order of ``failure_points`` (specimen, side, level), read from the
    curated ``<mattucci_dir>/specimens.csv`` (default :data:`MATTUCCI_DIR`). Returns [] when that
    file is absent; a specimen of ``failure_points`` without a curve in it is an error."""
    d = Path(mattucci_dir) if mattucci_dir is not None else MATTUCCI_DIR
    path = d / "specimens.csv"
    if not path.exists():
        return []
    specimens = _read_specimens(path)
    specimens = specimens[specimens["ligament"] == mattucci_type]
    groups = {key: g for key, g in specimens.groupby(["specimen", "side", "level"], sort=False)}
    curves = []
    for row in failure_points[failure_points["ligament"] == mattucci_type].itertuples(index=False):
        side = "" if pd.isna(row.side) else str(row.side)
        g = groups.get((str(row.specimen), side, str(row.level)))
        if g is None:
            raise FileNotFoundError(f"specimen {mattucci_type} {row.specimen} {side} {row.level} listed in "
                                    f"failure_points.csv has no curve in {path}")
        g = g.sort_values("point")
        label = " ".join(x for x in (str(row.specimen), side, str(row.level)) if x)
        curves.append((label, pd.DataFrame({"displacement_mm": g["elongation_mm"].to_numpy(float),
                                            "force_N": g["force_N"].to_numpy(float)})))
    return curves


def ligament_fit_rows(model: ResolvedModel, mattucci_dir=None, level: str | None = None) -> pd.DataFrame:
    """Per ligament type, the RMS force error [N] of the model law against the Mattucci 2015
    specimen mean curve (``corridors.csv`` force_mean_N), at the corridor's elongations (all points,
    unweighted), with the elongation range, the number of points and of specimens (at the start and
    at the end of the corridor) and the law's parameters. SSL (no Mattucci data) gets NaN errors and
    a note. ``level``: apply that level's ``stiffness_scale`` (default: the type law)."""
    tables = read_mattucci(mattucci_dir)
    corridors = tables["corridors"]
    laws_table = tables.get("laws")
    rows = []
    for ligament in LIGAMENT_PANELS:
        p = ligament_law(model, ligament, level)
        row = {"ligament": ligament, "mattucci_type": MATTUCCI_TYPE.get(ligament, ""),
               "law_stiffness_N_per_mm": p["stiffness_N_per_mm"], "law_toe_mm": p["toe_mm"]}
        c = corridors[corridors["ligament"] == MATTUCCI_TYPE.get(ligament, "-")].sort_values("displacement_mm")
        if c.empty:
            row.update({"elongation_min_mm": float("nan"), "elongation_max_mm": float("nan"), "n_points": 0,
                        "n_specimens": 0, "n_specimens_at_end": 0, "rms_error_N": float("nan"),
                        "max_abs_error_N": float("nan"), "mean_force_at_end_N": float("nan"),
                        "reference_fit_rmse_N": float("nan"),
                        "note": "no Mattucci 2015 data" if ligament == "SSL" else "type not in corridors.csv"})
        else:
            d = c["displacement_mm"].to_numpy(float)
            error = law_force(model, ligament, d, level) - c["force_mean_N"].to_numpy(float)
            reference_rmse = float("nan")
            if laws_table is not None and "fit_rmse_N" in laws_table.columns:
                match = laws_table.loc[laws_table["ligament"] == MATTUCCI_TYPE[ligament], "fit_rmse_N"]
                reference_rmse = float(match.iloc[0]) if not match.empty else float("nan")
            row.update({"elongation_min_mm": float(d.min()), "elongation_max_mm": float(d.max()),
                        "n_points": int(d.size), "n_specimens": int(c["n_specimens"].max()),
                        "n_specimens_at_end": int(c["n_specimens"].iloc[-1]),
                        "rms_error_N": float(np.sqrt(np.mean(error ** 2))),
                        "max_abs_error_N": float(np.abs(error).max()),
                        "mean_force_at_end_N": float(c["force_mean_N"].iloc[-1]),
                        "reference_fit_rmse_N": reference_rmse, "note": ""})
        rows.append(row)
    return pd.DataFrame(rows)


def plot_ligament_laws(model: ResolvedModel, mattucci_dir=None, level: str | None = None):
    """Figure of :func:`ligament_law_figure` (returns the :class:`~matplotlib.figure.Figure`)."""
    tables = read_mattucci(mattucci_dir)
    corridors, failures = tables["corridors"], tables.get("failure_points")
    slacks = [model.value(f"ligament.{lv}.slack") * 1e3 for lv in DISC_LEVELS
              if f"ligament.{lv}.slack" in model.parameters]
    all_slacks = [model.value(f"ligament.{lv}.all_slack") * 1e3 for lv in DISC_LEVELS
                  if f"ligament.{lv}.all_slack" in model.parameters] or [float("nan")]
    fig, axes = _new_figure((11.0, 6.6), nrows=2, ncols=3, squeeze=False)
    any_specimens = False
    for ax, ligament in zip(axes.ravel(), LIGAMENT_PANELS):
        p = ligament_law(model, ligament, level)
        mtype = MATTUCCI_TYPE.get(ligament)
        c = corridors[corridors["ligament"] == mtype].sort_values("displacement_mm") if mtype else corridors.iloc[0:0]
        curves = read_specimen_curves(failures, mtype, mattucci_dir) if (mtype and failures is not None) else []
        any_specimens |= bool(curves)
        for i, (_, curve) in enumerate(curves):
            ax.plot(curve["displacement_mm"], curve["force_N"], color="0.6", linewidth=0.7,
                    label="Mattucci 2015 specimens" if i == 0 else "_specimen")
        f_top = 0.0
        if not c.empty:
            d = c["displacement_mm"].to_numpy(float)
            mean, sd = c["force_mean_N"].to_numpy(float), c["force_sd_N"].to_numpy(float)
            ax.fill_between(d, mean - sd, mean + sd, color=STYLE["colors"]["reference"], alpha=0.18,
                            linewidth=0, label="specimen mean ± 1 SD")
            ax.plot(d, mean, color=STYLE["colors"]["reference"], linewidth=1.0, zorder=4, label="specimen mean")
            f_top = float(np.max(mean + sd))
        if failures is not None and mtype:
            fp = failures[failures["ligament"] == mtype]
            if not fp.empty:
                ax.plot(fp["failure_elongation_mm"], fp["failure_force_N"], linestyle="none", marker="x",
                        markersize=4, color="0.35", label="specimen failure (max force)")
                f_top = max(f_top, float(fp["failure_force_N"].max()))
        d_end = float(c["displacement_mm"].max()) if not c.empty else 0.0
        x_max = max(p["failure_mm"], d_end) * 1.05
        if failures is not None and mtype and not failures[failures["ligament"] == mtype].empty:
            x_max = max(x_max, float(failures.loc[failures["ligament"] == mtype, "failure_elongation_mm"].max()) * 1.05)
        x_fit = np.linspace(0.0, d_end if d_end > 0 else p["failure_mm"], 80)
        ax.plot(x_fit, law_force(model, ligament, x_fit, level), color=STYLE["colors"]["model"],
                linewidth=STYLE["linewidth"] + 0.6, zorder=3, label="model law")
        if d_end > 0:
            x_ext = np.linspace(d_end, p["failure_mm"], 40)
            ax.plot(x_ext, law_force(model, ligament, x_ext, level), color=STYLE["colors"]["model"],
                    linewidth=STYLE["linewidth"], linestyle="--", label="model law beyond the corridor")
        f_fail = float(law_force(model, ligament, [p["failure_mm"]], level)[0])
        ax.plot([p["failure_mm"]], [f_fail], linestyle="none", marker="s", markersize=5,
                color=STYLE["colors"]["model"], label="model failure elongation")
        ax.set_xlim(0.0, x_max)
        ax.set_ylim(min(0.0, float(np.min(c["force_mean_N"] - c["force_sd_N"])) if not c.empty else 0.0),
                    1.1 * max(f_top, f_fail, 1.0))
        _style_axes(ax, "Elongation (mm)", "Force (N)")
        title = ligament if ligament != "JC" else "JC (Mattucci CL, one capsule)"
        ax.set_title(f"{title}  k = {p['stiffness_N_per_mm']:.1f} N/mm, toe = {p['toe_mm']:.2f} mm",
                     fontsize=STYLE["font_size"])
        if ligament == "SSL":
            add_note(ax, SSL_NOTE, loc="upper left", wrap=42)
    handles, labels = [], []
    for ax in axes.ravel():
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    slack_text = ""
    if slacks:
        slack_text = (f" In the assembled model the ligaments of each level are also slack by that level's calibrated "
                      f"slack (ALL {min(all_slacks):.2f}-{max(all_slacks):.2f} mm, the others "
                      f"{min(slacks):.2f}-{max(slacks):.2f} mm), which shifts these laws to the right.")
    specimen_text = ("" if any_specimens else " Specimen curves not drawn: no specimens.csv (or no "
                     "failure_points.csv) in the Mattucci data folder.")
    note = ("Corridor: " + CORRIDOR_RULE.split("corridor = ")[1] + ". Dashed: law beyond the corridor range "
            f"(extrapolation).{slack_text}{specimen_text}")
    legend = fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize=STYLE["font_size"],
                        title=_wrap(note, 160), title_fontsize=STYLE["note_font_size"])
    legend.get_title().set_style("italic")
    fig.suptitle("Ligament laws (quasi-static) vs Mattucci & Cronin 2015 tensile tests", fontsize=STYLE["title_size"])
    return fig


def ligament_law_figure(model: ResolvedModel, mattucci_dir, path_stem,
                        level: str | None = None) -> list[Path]:
    """One panel per ligament type (ALL, PLL, LF, ISL, JC, SSL): the model's quasi-static law
    (:func:`spine_model.laws.tissue.ligament_elastic_force`, resolved parameters of ``model``; solid over the
    corridor range, dashed beyond it up to the model failure elongation, square at failure) beside
    every included Mattucci & Cronin 2015 specimen curve (grey; curated ``<mattucci_dir>/specimens.csv``,
    skipped with a note when absent), the
    specimens' failure points (x) and the corridor: mean ± 1 SD of force at common elongations over
    the specimens that reach each elongation, as curated in ``<mattucci_dir>/corridors.csv`` (rule
    in :data:`CORRIDOR_RULE`). JC is compared with Mattucci's CL (one facet capsule); the SSL panel
    states that Mattucci has no SSL data. Elongation is measured from the law's reference length
    (the calibrated per-level slack is stated in a note, not added). Writes PNG and SVG.
    """
    fig = plot_ligament_laws(model, mattucci_dir, level)
    return save_figure(fig, path_stem)
