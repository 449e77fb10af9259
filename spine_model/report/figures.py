"""Report figures: pure plotting functions on results tables, plus an atomic figure writer.

Every ``plot_*`` function takes pandas DataFrames (or dicts of them) in the results contract
(``results/cases/<case>/timeseries.csv``, ``metrics.csv``, ``results/summary/calibration.csv``),
does no file discovery, and returns a :class:`matplotlib.figure.Figure`. Figures are built with
the object-oriented API on an Agg canvas, so importing this module never selects or needs a GUI
backend and never touches pyplot's global state.

Units in figures: ms, mm, deg, N, Nm, g. Signs follow the contract: sagittal rotations flexion
positive, head translation relative to T1 in the initial T1 frame (posterior x negative).

No experimental curve is ever drawn here unless it is passed in explicitly: where the paper's
experimental overlays are not public, the ``experiment_note`` keyword writes a visible note instead.
"""
from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from spine_model.io import atomic_write

# ---------------------------------------------------------------------------------------------
# Style: one place for every figure of the report.
# ---------------------------------------------------------------------------------------------
STYLE: dict = {
    "figsize": (7.0, 4.2),
    "figsize_tall": (7.0, 6.0),
    "panel_size": (2.6, 2.3),  # per subplot of the calibration grids
    "dpi": 150,
    "font_size": 9,
    "title_size": 11,
    "linewidth": 1.6,
    "marker": "o",
    "markersize": 5,
    "grid_alpha": 0.3,
    "note_font_size": 7.5,
    "note_wrap": 70,
    "band_alpha": 0.15,
    "colors": {
        "rotation": "#1f4e79",
        "head_x": "#c0504d",
        "head_z": "#4f8a3c",
        "flexion": "#1f77b4",
        "extension": "#d62728",
        "model": "#1f4e79",
        "reference": "#222222",
        "s_shape": "#f2c14e",
        "c_shape": "#8fb3d9",
    },
    # one colour per pulse / per level, in a fixed order
    "cycle": ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
              "#7f7f7f", "#bcbd22", "#17becf"],
}

SAGITTAL_LEVELS = ("C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1")
"""Intervertebral levels of the cervical model, cranial to caudal (names as in the contract)."""

S_SHAPE_BAND_MS = (55.0, 65.0)
C_SHAPE_BAND_MS = (75.0, 100.0)

EXPERIMENT_NOTE_FIG9 = ("Experimental curves of Panjabi et al. (Fig 9 of the paper) are not "
                        "publicly available: not shown.")
EXPERIMENT_NOTE_FIG14_18 = ("Experimental values of Panjabi et al. (Figs 14-18 of the paper) are not "
                            "publicly available: not shown.")

NEUTRAL_ZONE_MOMENT_TOL_NM = 0.05
"""|moment| below which a reference calibration point is treated as a neutral-zone point."""


def _new_figure(figsize=None, nrows: int = 1, ncols: int = 1, sharex: bool = False,
                squeeze: bool = True):
    fig = Figure(figsize=figsize or STYLE["figsize"], dpi=STYLE["dpi"], layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, sharex=sharex, squeeze=squeeze)
    return fig, axes


def _style_axes(ax, xlabel: str, ylabel: str) -> None:
    ax.set_xlabel(xlabel, fontsize=STYLE["font_size"])
    ax.set_ylabel(ylabel, fontsize=STYLE["font_size"])
    ax.tick_params(labelsize=STYLE["font_size"])
    ax.grid(True, alpha=STYLE["grid_alpha"])


def _zero_line(ax) -> None:
    ax.axhline(0.0, color="0.5", linewidth=0.8, zorder=0, label="_zero")


def _require_columns(df: pd.DataFrame, columns, what: str) -> None:
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(f"{what}: missing column(s) {missing}; available: {list(df.columns)}")


def add_note(ax, note: str | None, loc: str = "upper right", wrap: int | None = None,
             headroom: float = 0.0) -> None:
    """Write ``note`` in a framed box inside ``ax`` (no-op for None / empty).

    ``headroom``: extra fraction of the current y range added above the data so that a note at
    the top of the axes does not hide a curve.
    """
    if not note:
        return
    if headroom > 0.0:
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo, hi + headroom * (hi - lo))
    text = "\n".join(textwrap.wrap(note, wrap or STYLE["note_wrap"]))
    if "center" in loc:
        x, ha = 0.5, "center"
    else:
        x, ha = (0.98, "right") if "right" in loc else (0.02, "left")
    y, va = (0.97, "top") if "upper" in loc else (0.03, "bottom")
    ax.text(x, y, text, transform=ax.transAxes, ha=ha, va=va, fontsize=STYLE["note_font_size"],
            style="italic", zorder=10,
            bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "edgecolor": "0.6",
                  "alpha": 0.9})


def _legend(ax, **kwargs) -> None:
    kwargs.setdefault("fontsize", STYLE["font_size"] - 1)
    kwargs.setdefault("framealpha", 0.9)
    ax.legend(**kwargs)


# ---------------------------------------------------------------------------------------------
# Figure 7: input pulses
# ---------------------------------------------------------------------------------------------
def plot_input_pulses(pulses: Mapping[str, pd.DataFrame],
                      title: str = "T1 acceleration profiles") -> Figure:
    """Fig 07: T1 acceleration (g) vs time (ms), one line per pulse (dict label -> DataFrame)."""
    if not pulses:
        raise ValueError("plot_input_pulses: no pulse given")
    fig, ax = _new_figure()
    for i, (label, df) in enumerate(pulses.items()):
        _require_columns(df, ["time_ms", "t1_accel_g"], f"pulse {label!r}")
        ax.plot(df["time_ms"], df["t1_accel_g"], color=STYLE["cycle"][i % len(STYLE["cycle"])],
                linewidth=STYLE["linewidth"], label=str(label))
    _zero_line(ax)
    _style_axes(ax, "Time (ms)", "T1 acceleration (g, +x anterior)")
    ax.set_title(title, fontsize=STYLE["title_size"])
    _legend(ax, loc="upper right")
    return fig


# ---------------------------------------------------------------------------------------------
# Figures 9, 11-13: head kinematics
# ---------------------------------------------------------------------------------------------
def plot_head_kinematics(ts: pd.DataFrame, title: str, experiment_note: str | None = None) -> Figure:
    """Figs 09, 11-13: head rotation (deg, top panel) and head x / z translation (mm, bottom panel)
    relative to T1 vs time (ms).

    ``experiment_note``: text printed in a box in the top panel, e.g.
    :data:`EXPERIMENT_NOTE_FIG9`. No experimental curve is drawn.
    """
    _require_columns(ts, ["time_ms", "head_rotation_deg", "head_x_mm", "head_z_mm"], "head kinematics")
    fig, (ax_rot, ax_tr) = _new_figure(STYLE["figsize_tall"], nrows=2, sharex=True)
    t = ts["time_ms"]
    ax_rot.plot(t, ts["head_rotation_deg"], color=STYLE["colors"]["rotation"],
                linewidth=STYLE["linewidth"], label="head rotation (flexion +)")
    _zero_line(ax_rot)
    _style_axes(ax_rot, "", "Head rotation rel. T1 (deg)")
    _legend(ax_rot, loc="lower left")
    add_note(ax_rot, experiment_note, loc="upper center", wrap=120, headroom=0.3)

    ax_tr.plot(t, ts["head_x_mm"], color=STYLE["colors"]["head_x"], linewidth=STYLE["linewidth"],
               label="head x (anterior +)")
    ax_tr.plot(t, ts["head_z_mm"], color=STYLE["colors"]["head_z"], linewidth=STYLE["linewidth"],
               linestyle="--", label="head z (superior +)")
    _zero_line(ax_tr)
    _style_axes(ax_tr, "Time (ms)", "Head CG translation rel. T1 (mm)")
    _legend(ax_tr, loc="lower left")
    fig.suptitle(title, fontsize=STYLE["title_size"])
    return fig


# ---------------------------------------------------------------------------------------------
# Figure 10: intervertebral rotations
# ---------------------------------------------------------------------------------------------
def plot_intervertebral_rotations(ts: pd.DataFrame,
                                  title: str = "Intervertebral rotations (flexion +)",
                                  levels=SAGITTAL_LEVELS, paper_windows: bool = True) -> Figure:
    """Fig 10: sagittal rotation of every level present in ``ts`` vs time, with the paper's
    S-shape (55-65 ms) and C-shape transition (75-100 ms) windows of its 8.5 g case shaded
    (``paper_windows``; off for the other pulses, where the paper states no timing)."""
    _require_columns(ts, ["time_ms"], "intervertebral rotations")
    present = [lv for lv in levels if f"rotation_{lv}_deg" in ts.columns]
    if not present:
        raise ValueError("intervertebral rotations: no rotation_<level>_deg column found; "
                         f"available: {list(ts.columns)}")
    fig, ax = _new_figure((7.5, 4.5))
    if paper_windows:
        ax.axvspan(*S_SHAPE_BAND_MS, color=STYLE["colors"]["s_shape"], alpha=STYLE["band_alpha"] * 2,
                   label="S-shape (paper: ~60 ms)", zorder=0)
        ax.axvspan(*C_SHAPE_BAND_MS, color=STYLE["colors"]["c_shape"], alpha=STYLE["band_alpha"] * 2,
                   label="C-shape transition", zorder=0)
    for i, lv in enumerate(present):
        ax.plot(ts["time_ms"], ts[f"rotation_{lv}_deg"], color=STYLE["cycle"][i % len(STYLE["cycle"])],
                linewidth=STYLE["linewidth"], label=lv)
    _zero_line(ax)
    _style_axes(ax, "Time (ms)", "Intervertebral rotation (deg, flexion +)")
    ax.set_title(title, fontsize=STYLE["title_size"])
    _legend(ax, loc="center left", bbox_to_anchor=(1.01, 0.5))
    return fig


# ---------------------------------------------------------------------------------------------
# Figures 14-18: max rotation vs pulse peak
# ---------------------------------------------------------------------------------------------
def metric_value(metrics: pd.DataFrame, name: str) -> float:
    """Value of metric ``name`` in a ``metric,value,unit`` table (NaN when absent)."""
    _require_columns(metrics, ["metric", "value"], "metrics table")
    rows = metrics.loc[metrics["metric"] == name, "value"]
    if rows.empty:
        return float("nan")
    return float(rows.iloc[0])


def plot_max_rotation_vs_pulse(metrics_by_peak: Mapping[float, pd.DataFrame], level: str,
                               experiment_note: str | None = EXPERIMENT_NOTE_FIG14_18,
                               title: str | None = None) -> Figure:
    """Figs 14-18: max flexion and max extension (deg, both as positive magnitudes) of ``level``
    vs T1 pulse peak (g). ``metrics_by_peak`` maps the peak (g) to that case's metrics table."""
    if not metrics_by_peak:
        raise ValueError("plot_max_rotation_vs_pulse: no case given")
    peaks = sorted(float(p) for p in metrics_by_peak)
    by_peak = {float(p): df for p, df in metrics_by_peak.items()}
    flex = np.array([metric_value(by_peak[p], f"max_flexion_{level}_deg") for p in peaks])
    ext = np.array([metric_value(by_peak[p], f"max_extension_{level}_deg") for p in peaks])
    fig, ax = _new_figure((6.0, 4.2))
    ax.plot(peaks, flex, color=STYLE["colors"]["flexion"], marker=STYLE["marker"],
            markersize=STYLE["markersize"], linewidth=STYLE["linewidth"], label="max flexion (model)")
    ax.plot(peaks, ext, color=STYLE["colors"]["extension"], marker="s",
            markersize=STYLE["markersize"], linewidth=STYLE["linewidth"], linestyle="--",
            label="max extension (model, magnitude)")
    _style_axes(ax, "T1 pulse peak (g)", f"Max. rotation {level} (deg)")
    ax.set_xticks(peaks)
    ax.set_xlim(min(peaks) - 0.5, max(peaks) + 0.5)
    finite = np.concatenate([flex[np.isfinite(flex)], ext[np.isfinite(ext)]])
    top = float(finite.max()) if finite.size else 1.0
    ax.set_ylim(0.0, max(top, 1e-3) * 1.6)  # head room for the legend and the note
    ax.set_title(title or f"Maximum intervertebral angles, {level}", fontsize=STYLE["title_size"])
    _legend(ax, loc="upper left")
    add_note(ax, experiment_note, loc="upper right", wrap=42)
    return fig


# ---------------------------------------------------------------------------------------------
# Calibration: moment-rotation curves per level
# ---------------------------------------------------------------------------------------------
def _norm_direction(text) -> str:
    return str(text).strip().lower().replace("-", "_").replace(" ", "_")


def _level_sort_key(level: str):
    order = {lv: i for i, lv in enumerate(SAGITTAL_LEVELS)}
    return (order.get(level, len(order)), level)


def plot_calibration(calib: pd.DataFrame, direction: str, title: str | None = None,
                     nz_moment_tol: float = NEUTRAL_ZONE_MOMENT_TOL_NM) -> Figure:
    """One figure for ``direction`` (e.g. ``flexion_extension``): a subplot per level with the
    model moment-rotation curve (line) and the Panjabi 2001 reference points (markers).

    Paper convention: moment (Nm) on y, rotation (deg) on x. Reference points in the neutral zone
    are drawn hollow: those flagged by a boolean ``neutral_zone`` column when present, otherwise
    those with |moment| < ``nz_moment_tol`` (the model has no laxity, so it cannot follow them).
    """
    _require_columns(calib, ["level", "direction", "moment_Nm", "model_rotation_deg",
                             "reference_rotation_deg"], "calibration table")
    want = _norm_direction(direction)
    sel = calib[calib["direction"].map(_norm_direction) == want]
    if sel.empty:
        raise ValueError(f"calibration table has no rows for direction {direction!r}; available: "
                         f"{sorted(set(calib['direction'].astype(str)))}")
    levels = sorted(sel["level"].astype(str).unique(), key=_level_sort_key)
    n = len(levels)
    ncols = min(4, n)
    nrows = int(np.ceil(n / ncols))
    pw, ph = STYLE["panel_size"]
    fig, axes = _new_figure((pw * ncols, ph * nrows + 0.6), nrows=nrows, ncols=ncols, squeeze=False)
    flat = list(axes.ravel())
    for ax in flat[n:]:
        fig.delaxes(ax)
    for ax, lv in zip(flat, levels):
        d = sel[sel["level"].astype(str) == lv].sort_values("moment_Nm")
        m = d[np.isfinite(d["model_rotation_deg"].astype(float))]
        ax.plot(m["model_rotation_deg"], m["moment_Nm"], color=STYLE["colors"]["model"],
                linewidth=STYLE["linewidth"], label="model")
        r = d[np.isfinite(d["reference_rotation_deg"].astype(float))]
        if "neutral_zone" in r.columns:
            nz = r["neutral_zone"].astype(str).str.lower().isin(["true", "1", "yes"])
        else:
            nz = r["moment_Nm"].abs() < nz_moment_tol
        ax.plot(r.loc[~nz, "reference_rotation_deg"], r.loc[~nz, "moment_Nm"], linestyle="none",
                marker=STYLE["marker"], markersize=STYLE["markersize"],
                color=STYLE["colors"]["reference"], label="Panjabi 2001")
        ax.plot(r.loc[nz, "reference_rotation_deg"], r.loc[nz, "moment_Nm"], linestyle="none",
                marker=STYLE["marker"], markersize=STYLE["markersize"], markerfacecolor="none",
                color=STYLE["colors"]["reference"], label="Panjabi 2001, neutral zone")
        ax.axhline(0.0, color="0.5", linewidth=0.6, zorder=0, label="_zero")
        ax.axvline(0.0, color="0.5", linewidth=0.6, zorder=0, label="_zero")
        _style_axes(ax, "Rotation (deg)", "Moment (Nm)")
        ax.set_title(lv, fontsize=STYLE["font_size"] + 1)
    handles, labels = flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=3, fontsize=STYLE["font_size"])
    pretty = want.replace("_", " / " if want == "flexion_extension" else " ")
    fig.suptitle(title or f"Segment flexibility, {pretty} (±1 Nm pure moment)",
                 fontsize=STYLE["title_size"])
    return fig


def plot_calibration_beyond_neutral_zone(curves: pd.DataFrame, nightingale: pd.DataFrame,
                                         panjabi: pd.DataFrame) -> Figure:
    """Flexion / extension to +-3.5 Nm per Nightingale 2007 segment (O-C2, C4-C5, C6-C7): the model
    curve (line), Nightingale's mean (markers) and +-1 SD corridor (band), and Panjabi 2001's loading
    points within +-1 Nm (O-C2: C0-C1 + C1-C2). Moment on y, rotation on x, as the other calibration
    figures. Inputs: spine_model.calibration.cervical.beyond_neutral_zone_curves, load_nightingale,
    panjabi_sagittal_points."""
    _require_columns(curves, ["segment", "moment_Nm", "rotation_deg"], "model curves")
    _require_columns(nightingale, ["segment", "moment_Nm", "mean_rotation_deg", "lower_rotation_deg",
                                   "upper_rotation_deg"], "Nightingale table")
    _require_columns(panjabi, ["segment", "moment_Nm", "rotation_deg"], "Panjabi points")
    segments = list(dict.fromkeys(nightingale["segment"]))
    pw, ph = STYLE["panel_size"]
    fig, axes = _new_figure((1.3 * pw * len(segments), 1.3 * ph + 0.6), ncols=len(segments), squeeze=False)
    for ax, segment in zip(axes[0], segments):
        model = curves[curves["segment"] == segment].sort_values("moment_Nm")
        data = nightingale[nightingale["segment"] == segment].sort_values("moment_Nm")
        ax.fill_betweenx(data["moment_Nm"], data["lower_rotation_deg"], data["upper_rotation_deg"],
                         color=STYLE["colors"]["reference"], alpha=STYLE["band_alpha"], linewidth=0,
                         label="Nightingale 2007, mean ± 1 SD")
        ax.plot(data["mean_rotation_deg"], data["moment_Nm"], linestyle="none", marker=STYLE["marker"],
                markersize=STYLE["markersize"], color=STYLE["colors"]["reference"], label="Nightingale 2007, mean")
        points = panjabi[panjabi["segment"] == segment]
        ax.plot(points["rotation_deg"], points["moment_Nm"], linestyle="none", marker="s",
                markersize=STYLE["markersize"], markerfacecolor="none", color=STYLE["colors"]["extension"],
                label="Panjabi 2001 (O-C2: C0-C1 + C1-C2)")
        ax.plot(model["rotation_deg"], model["moment_Nm"], color=STYLE["colors"]["model"],
                linewidth=STYLE["linewidth"], label="model")
        ax.axhline(0.0, color="0.5", linewidth=0.6, zorder=0, label="_zero")
        ax.axvline(0.0, color="0.5", linewidth=0.6, zorder=0, label="_zero")
        _style_axes(ax, "Rotation (deg)", "Moment (Nm)")
        ax.set_title(segment, fontsize=STYLE["font_size"] + 1)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=STYLE["font_size"])
    fig.suptitle("Flexion (+) / extension (−) beyond the neutral zone, to ±3.5 Nm", fontsize=STYLE["title_size"])
    return fig


def plot_calibration_nightingale(model, load_steps: int = 12) -> Figure:
    """:func:`plot_calibration_beyond_neutral_zone` for ``model`` and the committed reference data."""
    from spine_model.calibration import cervical as calibration
    from spine_model.cases.config import REPO
    return plot_calibration_beyond_neutral_zone(
        calibration.beyond_neutral_zone_curves(model, load_steps),
        calibration.load_nightingale(REPO / calibration.NIGHTINGALE),
        calibration.panjabi_sagittal_points(calibration.load_reference(REPO / calibration.REFERENCE)))


# ---------------------------------------------------------------------------------------------
# Placeholder and writer
# ---------------------------------------------------------------------------------------------
def placeholder_figure(name: str, message: str = "figure not produced in this run") -> Figure:
    """Small grey figure stating that ``name`` was not produced (used by the report)."""
    fig = Figure(figsize=(5.0, 1.6), dpi=STYLE["dpi"])
    FigureCanvasAgg(fig)
    fig.patch.set_facecolor("#f0f0f0")
    fig.text(0.5, 0.62, message, ha="center", va="center", fontsize=12, color="0.25")
    fig.text(0.5, 0.32, name, ha="center", va="center", fontsize=9, color="0.4", family="monospace")
    return fig


_SUFFIXES = (".png", ".svg")


def save_figure(fig: Figure, path_without_suffix, formats=("png", "svg")) -> list[Path]:
    """Write ``fig`` as ``<path>.png`` (dpi 150) and ``<path>.svg``, each atomically.

    Each file is written by :func:`spine_model.io.atomic_write`, so a reader never sees a
    half-written figure. A trailing ``.png`` / ``.svg``
    on the path is ignored; any other dot is kept (``fig09_head_kinematics_8.5g`` stays intact).
    SVG output carries no date and a fixed hash salt, so reruns give identical files.
    Returns the written paths.
    """
    base = str(path_without_suffix)
    for sfx in _SUFFIXES:
        if base.endswith(sfx):
            base = base[: -len(sfx)]
    base_path = Path(base)
    base_path.parent.mkdir(parents=True, exist_ok=True)
    written = []
    for fmt in formats:
        target = Path(f"{base}.{fmt}")

        def draw(stream, fmt=fmt):
            if fmt == "svg":
                import matplotlib
                with matplotlib.rc_context({"svg.hashsalt": "spine_model"}):
                    fig.savefig(stream, format="svg", metadata={"Date": None})
            elif fmt == "png":
                fig.savefig(stream, format="png", dpi=STYLE["dpi"], metadata={"Software": None})
            else:
                fig.savefig(stream, format=fmt, dpi=STYLE["dpi"])

        atomic_write(target, draw)
        written.append(target)
    return written


# ---------------------------------------------------------------------------------------------
# Musculature: kinematics with and without muscles at one pulse
# ---------------------------------------------------------------------------------------------
MUSCLE_STATE_ORDER = ("none", "passive", "active")


def plot_muscle_comparison(series_by_state: Mapping[str, pd.DataFrame], peak_g: float = 8.5) -> Figure:
    """Head rotation, head x and z translation vs time and the maximum extension per level, for
    the muscle states run (rotations from the rest posture at t = 0, as in the metrics)."""
    states = [s for s in MUSCLE_STATE_ORDER if s in series_by_state]
    fig, axes = _new_figure(figsize=(7.5, 6.0), nrows=2, ncols=2)
    for index, state in enumerate(states):
        ts = series_by_state[state]
        _require_columns(ts, ["time_ms", "head_rotation_deg", "head_x_mm", "head_z_mm"], f"{state} time series")
        color = STYLE["cycle"][index]
        axes[0, 0].plot(ts["time_ms"], ts["head_rotation_deg"] - ts["head_rotation_deg"].iloc[0], color=color,
                        linewidth=STYLE["linewidth"], label=state)
        axes[0, 1].plot(ts["time_ms"], ts["head_x_mm"], color=color, linewidth=STYLE["linewidth"], label=state)
        axes[1, 0].plot(ts["time_ms"], ts["head_z_mm"], color=color, linewidth=STYLE["linewidth"], label=state)
        extension = [-(ts[f"rotation_{lv}_deg"] - ts[f"rotation_{lv}_deg"].iloc[0]).min() for lv in SAGITTAL_LEVELS]
        width = 0.8 / max(len(states), 1)
        axes[1, 1].bar(np.arange(len(SAGITTAL_LEVELS)) + (index - (len(states) - 1) / 2) * width,
                       np.maximum(extension, 0.0), width=width, color=color, label=state)
    for ax, ylabel in zip([axes[0, 0], axes[0, 1], axes[1, 0]],
                          ["head rotation [deg] (flexion +)", "head x [mm]", "head z [mm]"]):
        _zero_line(ax)
        _style_axes(ax, "time [ms]", ylabel)
        _legend(ax, loc="best")
    axes[1, 1].set_xticks(np.arange(len(SAGITTAL_LEVELS)), SAGITTAL_LEVELS, rotation=60)
    _style_axes(axes[1, 1], "level", "max extension [deg]")
    _legend(axes[1, 1], loc="upper left")
    fig.suptitle(f"Musculature at {peak_g:g} g: kinematics relative to T1 (from the rest posture)",
                 fontsize=STYLE["title_size"])
    return fig


# ---------------------------------------------------------------------------------------------
# Injury criteria over time (spine_model.validation.injury.injury_curves), whiplash pulse series
# ---------------------------------------------------------------------------------------------
INJURY_FIGURES = ("injury_nic_whiplash", "injury_nkm_whiplash", "injury_upper_neck_whiplash")
"""The figures of the "Injury criteria" chapter (rule injury_summary)."""


def _injury_panels(curves: Mapping[str, Mapping[str, pd.DataFrame]], nrows: int, height: float):
    states = [s for s in MUSCLE_STATE_ORDER if s in curves] + [s for s in curves if s not in MUSCLE_STATE_ORDER]
    if not states:
        raise ValueError("injury figure: no curves given")
    fig, axes = _new_figure(figsize=(3.0 * len(states) + 0.8, height), nrows=nrows, ncols=len(states),
                            squeeze=False)
    return fig, axes, states


def _reference_lines(ax, references, axis: str = "y") -> None:
    """Draw each (label, value, lower, upper) as a dashed line (and a band for a range)."""
    styles = ["--", ":", "-.", (0, (5, 2, 1, 2))]
    index = -1
    for label, value, lower, upper in references:
        index += 0 if label.startswith("_") else 1  # a "_..." line continues the previous one (its other sign)
        ax.axhline(value, color=STYLE["colors"]["reference"], linestyle=styles[max(index, 0) % len(styles)],
                   linewidth=1.0, label=label, zorder=1)
        if lower is not None and upper is not None and lower != upper:
            ax.axhspan(lower, upper, color=STYLE["colors"]["reference"], alpha=STYLE["band_alpha"], zorder=0,
                       label="_band")


def plot_injury_nic(curves: Mapping[str, Mapping[str, pd.DataFrame]], references=()) -> Figure:
    """NIC(t) per muscle state (one panel each) and pulse (one colour each): at the occipital
    condyles (solid) and at the head CG (thin dashed). ``curves``: state -> pulse text ->
    :func:`spine_model.validation.injury.injury_curves` frame; ``references``: (label, value, lower, upper)
    lines [m^2/s^2], each label naming its source."""
    fig, axes, states = _injury_panels(curves, 1, 4.2)
    for column, state in enumerate(states):
        ax = axes[0, column]
        for index, (pulse, frame) in enumerate(curves[state].items()):
            _require_columns(frame, ["time_ms", "NIC_OC_m2_per_s2", "NIC_CG_m2_per_s2"], f"{state} {pulse} curves")
            color = STYLE["cycle"][index % len(STYLE["cycle"])]
            ax.plot(frame["time_ms"], frame["NIC_OC_m2_per_s2"], color=color, linewidth=STYLE["linewidth"],
                    label=f"{pulse}, OC")
            ax.plot(frame["time_ms"], frame["NIC_CG_m2_per_s2"], color=color, linewidth=0.8, linestyle="--",
                    label=f"{pulse}, head CG")
        _finish_injury_panel(ax, references, "NIC [m²/s²]" if column == 0 else "", state)
    return _injury_legend(fig, axes, "NIC(t): T1 relative to the head at the occipital condyles (solid) and at the "
                                     "head CG (dashed)")


def _finish_injury_panel(ax, references, ylabel: str, state: str | None, xlabel: str = "time [ms]") -> None:
    _reference_lines(ax, references)
    _zero_line(ax)
    _style_axes(ax, xlabel, ylabel)
    if state:
        ax.set_title(f"muscles: {state}", fontsize=STYLE["font_size"] + 1)


def _injury_legend(fig, axes, title: str, rows: int = 1) -> Figure:
    """One legend below the panels (the labels of the first column, each once) and the title."""
    handles, labels = [], []
    for row in range(rows):
        for handle, label in zip(*axes[row, 0].get_legend_handles_labels()):
            if label not in labels:
                handles.append(handle)
                labels.append(label)
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=STYLE["font_size"] - 1)
    fig.suptitle(title, fontsize=STYLE["title_size"])
    return fig


def plot_injury_nkm(curves: Mapping[str, Mapping[str, pd.DataFrame]], references=()) -> Figure:
    """Nkm(t) (the combination the load signs select at each sample) per muscle state and pulse;
    ``references``: (label, value, lower, upper) lines."""
    fig, axes, states = _injury_panels(curves, 1, 3.9)
    for column, state in enumerate(states):
        ax = axes[0, column]
        for index, (pulse, frame) in enumerate(curves[state].items()):
            _require_columns(frame, ["time_ms", "Nkm"], f"{state} {pulse} curves")
            ax.plot(frame["time_ms"], frame["Nkm"], color=STYLE["cycle"][index % len(STYLE["cycle"])],
                    linewidth=STYLE["linewidth"], label=pulse)
        _finish_injury_panel(ax, references, "Nkm [-]" if column == 0 else "", state)
    return _injury_legend(fig, axes, "Nkm(t) at the occipital condyles (Nfa / Nfp / Nea / Nep, whichever the signs "
                                     "select)")


def plot_injury_upper_neck(curves: Mapping[str, Mapping[str, pd.DataFrame]], references=None) -> Figure:
    """Upper-neck Fx, Fz [N] and My [N m] (SAE J211 signs) per muscle state (columns) and pulse;
    ``references``: {"Fx_N" | "Fz_N" | "My_Nm": [(label, value, lower, upper), ...]} lines."""
    references = references or {}
    rows = (("Fx_N", "Fx [N] (+ head pushed forward)"), ("Fz_N", "Fz [N] (+ tension)"),
            ("My_Nm", "My [N m] (+ flexion)"))
    fig, axes, states = _injury_panels(curves, 3, 8.2)
    for column, state in enumerate(states):
        for row, (name, ylabel) in enumerate(rows):
            ax = axes[row, column]
            for index, (pulse, frame) in enumerate(curves[state].items()):
                _require_columns(frame, ["time_ms", name], f"{state} {pulse} curves")
                ax.plot(frame["time_ms"], frame[name], color=STYLE["cycle"][index % len(STYLE["cycle"])],
                        linewidth=STYLE["linewidth"] * 0.8, label=pulse)
            _finish_injury_panel(ax, references.get(name, ()), ylabel if column == 0 else "",
                                 state if row == 0 else None, "time [ms]" if row == len(rows) - 1 else "")
    return _injury_legend(fig, axes, "Upper-neck loads at the occipital condyles, head frame, SAE J211 signs",
                          rows=len(rows))


def injury_figures(curves: Mapping[str, Mapping[str, pd.DataFrame]], references: Mapping[str, list]) -> dict:
    """{name: Figure} of :data:`INJURY_FIGURES` from the curves (state -> pulse text -> frame) and the
    reference lines of :func:`spine_model.validation.injury.figure_references`; placeholders without curves."""
    if not curves:
        return {name: placeholder_figure(name, "no triangular whiplash pulse in this run") for name in INJURY_FIGURES}
    return {"injury_nic_whiplash": plot_injury_nic(curves, references.get("NIC", ())),
            "injury_nkm_whiplash": plot_injury_nkm(curves, references.get("Nkm", ())),
            "injury_upper_neck_whiplash": plot_injury_upper_neck(curves, {k: references.get(k, ()) for k in
                                                                          ("Fx_N", "Fz_N", "My_Nm")})}
