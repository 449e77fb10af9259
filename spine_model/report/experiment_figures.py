"""Figures of the validation cases against experiments: NBDL 15 g frontal (paper Fig 4), 7 g lateral
(Fig 5), vertical loading of head-T1. Pure plotting on results tables (see :mod:`spine_model.report.figures`
for the style and the writer); experimental data are passed in, never generated here.
"""
from __future__ import annotations

from typing import Mapping

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from spine_model.report.figures import STYLE, _legend, _new_figure, _require_columns, _style_axes, _zero_line, add_note
from spine_model.loading.nbdl import COMPARED_CHANNELS, CORRIDOR, MEAN

SUBJECT_STYLE = {"color": "0.55", "linewidth": 0.8, "alpha": 0.8}
NBDL_TIME_CHANNELS = ["head_angle_deg", "head_accel_x_g", "head_accel_z_g", "head_angular_accel_y_rad_per_s2"]
NO_OC_DATA = "No NBDL occipital-condyle data in ../shared: model only."


def _subjects(reference: pd.DataFrame) -> list[str]:
    return [s for s in dict.fromkeys(reference["subject"]) if s != MEAN and s not in CORRIDOR]


def _reference_curve(reference: pd.DataFrame, subject: str, column: str) -> tuple[np.ndarray, np.ndarray]:
    rows = reference[reference["subject"] == subject]
    return rows["time_ms"].to_numpy(), rows[column].to_numpy()


def plot_nbdl_mean(series: pd.DataFrame, reference: pd.DataFrame, scores: pd.DataFrame | None = None) -> Figure:
    """Paper Fig 4: the model driven by the mean T1 motion beside the 7 volunteers (grey), their
    point-wise mean (black) and mean +/- 1 SD (band): head CG and occipital-condyle trajectories in
    the sled X-Z plane, head angle, head x / z accelerations and angular acceleration."""
    _require_columns(series, ["time_ms", "head_x_sled_mm", "head_z_sled_mm", "oc_x_sled_mm", "oc_z_sled_mm"]
                     + NBDL_TIME_CHANNELS, "NBDL time series")
    fig, axes = _new_figure(figsize=(7.5, 8.2), nrows=3, ncols=2)
    colors = STYLE["colors"]
    ax = axes[0, 0]
    for subject in _subjects(reference):
        rows = reference[reference["subject"] == subject]
        ax.plot(rows["x_disp_mm"], rows["z_disp_mm"], **SUBJECT_STYLE,
                label="volunteers (7)" if subject == _subjects(reference)[0] else "_")
    mean = reference[reference["subject"] == MEAN]
    ax.plot(mean["x_disp_mm"], mean["z_disp_mm"], color=colors["reference"], linewidth=1.4, label="volunteer mean")
    ax.plot(series["head_x_sled_mm"], series["head_z_sled_mm"], color=colors["model"],
            linewidth=STYLE["linewidth"], label="model (mean T1 input)")
    _style_axes(ax, "head CG x (sled) [mm]", "head CG z (sled) [mm]")
    ax.set_title("Head CG trajectory", fontsize=STYLE["font_size"])
    ax.set_aspect("equal", adjustable="datalim")
    _legend(ax, loc="lower left")
    ax = axes[0, 1]
    ax.plot(series["oc_x_sled_mm"], series["oc_z_sled_mm"], color=colors["model"], linewidth=STYLE["linewidth"],
            label="model")
    _style_axes(ax, "OC x (sled) [mm]", "OC z (sled) [mm]")
    ax.set_title("Occipital condyle trajectory", fontsize=STYLE["font_size"])
    ax.set_aspect("equal", adjustable="datalim")
    add_note(ax, NO_OC_DATA, loc="lower left", wrap=34)
    for ax, channel in zip(axes[1:].ravel(), NBDL_TIME_CHANNELS):
        _, column, unit, what = COMPARED_CHANNELS[channel]
        for subject in _subjects(reference):
            ax.plot(*_reference_curve(reference, subject, column), **SUBJECT_STYLE)
        low, high = (_reference_curve(reference, name, column)[1] for name in CORRIDOR)
        time, mean_curve = _reference_curve(reference, MEAN, column)
        ax.fill_between(time, low, high, color=colors["reference"], alpha=STYLE["band_alpha"], label="mean +/- 1 SD")
        ax.plot(time, mean_curve, color=colors["reference"], linewidth=1.4, label="volunteer mean")
        ax.plot(series["time_ms"], series[channel], color=colors["model"], linewidth=STYLE["linewidth"], label="model")
        _zero_line(ax)
        _style_axes(ax, "time [ms]", f"[{unit}]")
        title = what[0].upper() + what[1:]
        if scores is not None:
            match = scores[scores["quantity"] == f"ISO 18571 overall: {what}"]
            if not match.empty:
                title += f"\nISO 18571 overall {float(match['score'].iloc[0]):.2f}"
        ax.set_title(title, fontsize=STYLE["font_size"] - 0.5)
    _legend(axes[1, 0], loc="upper left")
    fig.suptitle("NBDL 15 g frontal: model (mean T1 input, no muscles) vs volunteers", fontsize=STYLE["title_size"])
    return fig


def plot_nbdl_subjects(series_by_subject: Mapping[str, pd.DataFrame], reference: pd.DataFrame) -> Figure:
    """Each volunteer's own T1 input: model head angle and head CG trajectory beside that volunteer."""
    subjects = [s for s in series_by_subject if s != MEAN]
    if not subjects:
        fig, ax = _new_figure()
        add_note(ax, "No per-subject NBDL cases in this run (config nbdl.subjects).", loc="center")
        ax.set_axis_off()
        return fig
    fig, axes = _new_figure(figsize=(7.5, 1.9 * len(subjects) + 0.6), nrows=len(subjects), ncols=2, squeeze=False)
    colors = STYLE["colors"]
    for (ax_angle, ax_path), subject in zip(axes, subjects):
        series = series_by_subject[subject]
        rows = reference[reference["subject"] == subject]
        ax_angle.plot(rows["time_ms"], rows["y_rot_deg"], color=colors["reference"], label=subject)
        ax_angle.plot(series["time_ms"], series["head_angle_deg"], color=colors["model"], label="model")
        _style_axes(ax_angle, "time [ms]", "head angle [deg]")
        _legend(ax_angle, loc="upper left")
        ax_path.plot(rows["x_disp_mm"], rows["z_disp_mm"], color=colors["reference"])
        ax_path.plot(series["head_x_sled_mm"], series["head_z_sled_mm"], color=colors["model"])
        _style_axes(ax_path, "head CG x (sled) [mm]", "z [mm]")
    fig.suptitle("NBDL 15 g frontal: each volunteer's T1 input, model vs that volunteer", fontsize=STYLE["title_size"])
    return fig


def plot_lateral(series_by_side: Mapping[str, pd.DataFrame]) -> Figure:
    """Paper Fig 5: head CG linear acceleration (absolute) vs time in the 7 g lateral case, with the
    T1 pulse; no experimental overlay exists in the public data."""
    fig, axes = _new_figure(figsize=STYLE["figsize_tall"], nrows=2, ncols=1, sharex=True)
    for index, (side, series) in enumerate(sorted(series_by_side.items())):
        _require_columns(series, ["time_ms", "head_accel_x_g", "head_accel_y_g", "t1_accel_y_g"], f"lateral {side}")
        color = STYLE["cycle"][index]
        axes[0].plot(series["time_ms"], series["head_accel_y_g"], color=color, linewidth=STYLE["linewidth"],
                     label=f"head y, pulse toward the {side}")
        axes[0].plot(series["time_ms"], series["t1_accel_y_g"], color=color, linestyle="--", linewidth=1.0,
                     label=f"T1 y (input), {side}")
        axes[1].plot(series["time_ms"], series["head_accel_x_g"], color=color, linewidth=STYLE["linewidth"],
                     label=f"head x, {side}")
    for ax, label in zip(axes, ["lateral (y) acceleration [g]", "x acceleration [g]"]):
        _zero_line(ax)
        _style_axes(ax, "time [ms]", label)
        _legend(ax, loc="lower right")
    add_note(axes[0], "No public NBDL 7 g lateral data: model only. Pulse shape: the NBDL 15 g frontal mean sled "
                      "pulse scaled to 7 g (a labelled assumption).", loc="upper right", wrap=60, headroom=0.35)
    fig.suptitle("7 g lateral: head CG linear acceleration (no muscles)", fontsize=STYLE["title_size"])
    return fig


def plot_vertical(curves: Mapping[str, pd.DataFrame]) -> Figure:
    """Axial force vs head vertical displacement (T1 fixed, head guided), and the level rotations."""
    fig, axes = _new_figure(figsize=(7.5, 3.6), nrows=1, ncols=2)
    for index, (direction, curve) in enumerate(sorted(curves.items())):
        _require_columns(curve, ["force_N", "head_z_mm"], f"vertical {direction}")
        axes[0].plot(curve["head_z_mm"], curve["force_N"], marker="o", markersize=3, color=STYLE["cycle"][index],
                     label=direction)
        rotations = curve.filter(like="rotation_")
        levels = [c.removeprefix("rotation_").removesuffix("_deg") for c in rotations.columns]
        axes[1].plot(levels, rotations.iloc[-1].to_numpy(), marker="o", color=STYLE["cycle"][index],
                     label=f"{direction}, {abs(curve['force_N'].iloc[-1]):g} N")
    _style_axes(axes[0], "head z displacement [mm]", "axial force [N] (tension +)")
    _style_axes(axes[1], "level", "sagittal rotation [deg] (flexion +)")
    axes[1].tick_params(axis="x", rotation=60)
    for ax in axes:
        _zero_line(ax)
        _legend(ax, loc="best")
    add_note(axes[0], "No public head-T1 axial data in ../shared: model only.", loc="upper left", wrap=30)
    fig.suptitle("Vertical loading of the cervical spine (T1 fixed, head guided vertically)",
                 fontsize=STYLE["title_size"])
    return fig


# ---------------------------------------------------------------------------------------------
# Whole spine
# ---------------------------------------------------------------------------------------------
def plot_whole_spine_views(model) -> Figure:
    """Paper Fig 3, all regions: sagittal view of the whole-spine model's own geometry (body outlines
    from the landmarks, CGs), head to sacrum."""
    from spine_model.report.model_views import body_outlines
    from spine_model.model.parameters import WHOLE_SPINE_BODIES

    outlines = body_outlines(model, WHOLE_SPINE_BODIES)
    fig, ax = _new_figure(figsize=(4.8, 8.5))
    for index, body in enumerate(WHOLE_SPINE_BODIES):
        color = STYLE["cycle"][index % len(STYLE["cycle"])]
        for line in outlines[body]:
            ax.plot(line[:, 0] * 1e3, line[:, 2] * 1e3, color=color, linewidth=1.0)
        cg = model.body(body)["cg"]
        ax.plot(cg[0] * 1e3, cg[2] * 1e3, marker="+", color=color, markersize=5)
        ax.annotate(body, (cg[0] * 1e3, cg[2] * 1e3), xytext=(8, 0), textcoords="offset points",
                    fontsize=STYLE["font_size"] - 2, va="center")
    ax.set_aspect("equal", adjustable="datalim")
    _style_axes(ax, "x (anterior) [mm]", "z (superior) [mm]")
    ax.set_title("Whole-spine model, sagittal view (+ = body CG)", fontsize=STYLE["title_size"])
    add_note(ax, "Cervical geometry: HYOID 1.2; T2-S1: MyoTorso vertebra meshes registered onto T1 "
                 "(spine_model/model/data/thoracolumbar_provenance.yaml).", loc="lower left", wrap=42)
    return fig


def plot_rear_impact(series_by_case: Mapping[str, pd.DataFrame]) -> Figure:
    """Rear impact of the whole spine: thoracic and lumbar intervertebral rotations vs time (from
    the seated equilibrium), and T1 / head rotation relative to the sacrum."""
    fig, axes = _new_figure(figsize=(7.5, 7.0), nrows=3, ncols=1, sharex=True)
    styles = ["-", "--", ":", "-."]
    for number, (case, series) in enumerate(series_by_case.items()):
        time = series["time_ms"]
        for ax, prefix in ((axes[0], ("rotation_T",)), (axes[1], ("rotation_L", "rotation_T12"))):
            columns = [c for c in series.columns if c.startswith(prefix)]
            for index, column in enumerate(columns):
                # one colour per level, one line style per case; levels labelled once
                label = column.removeprefix("rotation_").removesuffix("_deg") if number == 0 else None
                ax.plot(time, series[column] - series[column].iloc[0], color=STYLE["cycle"][index % 10],
                        linewidth=1.0, linestyle=styles[number % len(styles)], label=label)
        axes[2].plot(time, series["t1_rotation_deg"] - series["t1_rotation_deg"].iloc[0], linewidth=STYLE["linewidth"],
                     label=f"T1 rel. pelvis ({case})")
        axes[2].plot(time, series["head_rotation_t1_deg"] - series["head_rotation_t1_deg"].iloc[0],
                     linewidth=STYLE["linewidth"], linestyle="--", label=f"head rel. T1 ({case})")
    for ax, label in zip(axes, ["thoracic levels [deg]", "lumbar levels [deg]", "rotation [deg]"]):
        _zero_line(ax)
        _style_axes(ax, "time [ms]", label)
        _legend(ax, loc="lower left", ncols=4, fontsize=STYLE["font_size"] - 3)
    cases = ", ".join(f"{case} {styles[n % len(styles)]}" for n, case in enumerate(series_by_case))
    add_note(axes[2], "Seated occupant (spine_model.cases.seat): pan, hinged seat back across the trunk, head restraint "
                      "('_nohr': none); all seat values assumptions; '_passive': thoracolumbar muscles passive, none at the neck. "
                      f"Line styles: {cases}. No public whole-spine rear-impact data: model only.",
             loc="upper right", wrap=60)
    fig.suptitle("Whole spine, seated rear impact (sled drives the seat, gravity on), flexion +",
                 fontsize=STYLE["title_size"])
    return fig


def plot_whole_spine_vertical(curves: Mapping[str, pd.DataFrame]) -> Figure:
    """Axial force vs T1 vertical displacement of the thoracolumbar column (sacrum fixed)."""
    fig, ax = _new_figure(figsize=(5.5, 3.8))
    for index, (direction, curve) in enumerate(sorted(curves.items())):
        _require_columns(curve, ["force_N", "t1_z_mm"], f"whole-spine vertical {direction}")
        ax.plot(curve["t1_z_mm"], curve["force_N"], marker="o", markersize=3, color=STYLE["cycle"][index],
                label=direction)
    _zero_line(ax)
    _style_axes(ax, "T1 z displacement [mm]", "axial force [N] (tension +)")
    _legend(ax, loc="lower right")
    add_note(ax, "T1 guided vertically, sacrum fixed; no public data: model only.", loc="upper left", wrap=34)
    ax.set_title("Vertical loading of the thoracolumbar column", fontsize=STYLE["title_size"])
    return fig
