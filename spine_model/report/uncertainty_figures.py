"""Figures and tables of the uncertainty chapter (report/uncertainty.md) from results/uncertainty/.

:func:`plot_bands` draws the 5-95 % bands of head rotation, head x and z over time with the median
and the nominal run; :func:`plot_indices` the sensitivity indices of the key outputs;
:func:`write_figures` writes both per case into results/figures/ (rule ``uncertainty_figures``) and
:func:`write_fragment` the markdown the chapter includes (sampled variables, ranked assumptions,
bands) with copies of the figures (called by workflow/scripts/render_report_inputs.py).
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from spine_model.report.figures import _legend, _new_figure, _style_axes, save_figure
from spine_model.report.reporting import markdown_table
from spine_model.studies.uncertainty import CHANNELS, KEY_OUTPUTS, PERCENTILES, RBD_SAMPLES_PER_HARMONIC

CHANNEL_LABELS = {"head_rotation_deg": ("head rotation (flexion +)", "deg"),
                  "head_x_mm": ("head x relative to T1", "mm"), "head_z_mm": ("head z relative to T1", "mm")}
BAND_GROUPS = ("kinematics", "level rotation", "disc force (Table 1)", "section load", "injury")
BAND_TEXT = f"{PERCENTILES[0]:g}–{PERCENTILES[-1]:g} %"


def plot_bands(bands: pd.DataFrame, case: str):
    """Three panels: the band, median and nominal run of each channel of :data:`CHANNELS`."""
    fig, axes = _new_figure(figsize=(11, 3.6), ncols=3)
    for ax, channel in zip(np.atleast_1d(axes), CHANNELS):
        rows = bands[bands["channel"] == channel]
        label, unit = CHANNEL_LABELS[channel]
        ax.fill_between(rows["time_ms"], rows["p05"], rows["p95"], color="tab:blue", alpha=0.3,
                        label=f"{BAND_TEXT} band")
        ax.plot(rows["time_ms"], rows["p50"], color="tab:blue", lw=1.2, label="median")
        ax.plot(rows["time_ms"], rows["nominal"], color="black", lw=1.0, ls="--", label="nominal model")
        _style_axes(ax, "time [ms]", f"{label} [{unit}]")
    _legend(np.atleast_1d(axes)[0], loc="best", fontsize=8)
    fig.suptitle(f"{case}: {BAND_TEXT} bands over the sampled assumptions")
    return fig


def plot_indices(indices: pd.DataFrame, ranking: pd.DataFrame, case: str, index: str):
    """Heat map of ``index`` (S1 or ST) of the ranked variables for the key outputs."""
    outputs = [o for o in KEY_OUTPUTS if o in set(indices["output"])]
    parameters = list(ranking["parameter"])
    fig, ax = _new_figure(figsize=(10, 0.35 * len(parameters) + 2.0))
    if not outputs:
        ax.text(0.5, 0.5, "no indices: too few successful samples for the estimator", ha="center",
                transform=ax.transAxes)
        ax.set_axis_off()
        return fig
    grid = np.full((len(parameters), len(outputs)), np.nan)
    chosen = indices[indices["index"] == index]
    for j, output in enumerate(outputs):
        values = chosen[chosen["output"] == output].set_index("parameter")["value"]
        grid[:, j] = [values.get(p, np.nan) for p in parameters]
    image = ax.imshow(np.clip(grid, 0.0, 1.0), aspect="auto", cmap="viridis", vmin=0.0, vmax=1.0)
    ax.set_xticks(range(len(outputs)), outputs, rotation=35, ha="right", fontsize=8)
    ax.set_yticks(range(len(parameters)), parameters, fontsize=8)
    fig.colorbar(image, ax=ax, label=f"Sobol index {index} (negative estimates shown as 0)")
    ax.set_title(f"{case}: sensitivity of the key outputs (rows ranked by mean {index})")
    return fig


def _variables_table(design: dict) -> pd.DataFrame:
    rows = []
    for v in design["variables"]:
        rows.append({"variable": v["name"], "sets": ", ".join(v["parameters"]) if v["parameters"] != [v["name"]]
                     else "itself", "kind": v["kind"], "low": v["low"], "high": v["high"],
                     "distribution": v["distribution"], "source": v["source"]})
    return pd.DataFrame(rows)


def case_fragment(case: str, results_dir: Path, figure_dir_in_book: str) -> str:
    """The chapter's section of one case: summary, figures, ranked assumptions, scalar bands."""
    base = Path(results_dir) / "uncertainty" / case
    summary = pd.read_csv(base / "summary.csv").iloc[0]
    ranking = pd.read_csv(base / "ranking.csv")
    bands = pd.read_csv(base / "bands.csv")
    bands = bands[bands["group"].isin(BAND_GROUPS) & (bands[["p05", "p95", "nominal"]].abs().max(axis=1) > 0)]
    lines = [f"## {case}", "",
             f"{int(summary['runs'])} sampled runs ({summary['method']}, base sample size {int(summary['samples'])}, "
             f"{int(summary['variables'])} variables) and the nominal run; **{int(summary['failed'])} failed** "
             f"(failure fraction {summary['failure_fraction']:.3f}; nominal run: {summary['nominal_status']}); "
             f"{summary['seconds_per_sample']:.2f} s per sample (mean wall time of the successful runs). "
             f"Indices: {summary['estimator']}.", "",
             f"```{{figure}} {figure_dir_in_book}/uncertainty_bands_{case}.png",
             f":name: fig-uncertainty-bands-{case}", "",
             f"{case}: {BAND_TEXT} bands (shaded), median and nominal run of head rotation, head x and z.", "```", "",
             f"```{{figure}} {figure_dir_in_book}/uncertainty_indices_{case}.png",
             f":name: fig-uncertainty-indices-{case}", "",
             f"{case}: sensitivity indices of the key outputs.", "```", "",
             f"Ranked assumptions ({summary['index']} averaged over the key outputs; `outputs` = how many):", "",
             markdown_table(ranking, float_format="{:.3f}") if ranking["mean_index"].notna().any() else
             "*No indices: too few successful samples for the estimator (RBD-FAST needs at least "
             f"{RBD_SAMPLES_PER_HARMONIC}, Sobol at least two complete blocks).*", "",
             f"{BAND_TEXT} bands of the scalar outputs (nominal = the unperturbed model; width = p95 − p05; "
             "outputs that are zero in every run are left out):", "",
             markdown_table(bands.drop(columns=["relative_width"]), float_format="{:.4g}"), ""]
    return "\n".join(lines)


def write_figures(cases, results_dir: Path, figures_dir: Path) -> list[Path]:
    """The band and index figures of every swept case into ``figures_dir`` (PNG and SVG)."""
    written = []
    for case in cases:
        base = Path(results_dir) / "uncertainty" / case
        summary = pd.read_csv(base / "summary.csv").iloc[0]
        figures = {f"uncertainty_bands_{case}": plot_bands(pd.read_csv(base / "bands_timeseries.csv"), case),
                   f"uncertainty_indices_{case}": plot_indices(pd.read_csv(base / "indices.csv"),
                                                               pd.read_csv(base / "ranking.csv"), case,
                                                               summary["index"])}
        for name, fig in figures.items():
            written += save_figure(fig, Path(figures_dir) / name)
    return written


FRAGMENT_DIR = "uncertainty"  # below report/_generated: cases.md and the figures it shows


def write_fragment(results_dir: Path, generated_dir: Path, cases=None, figures_dir: Path | None = None) -> bool:
    """``<generated_dir>/uncertainty/cases.md`` (included by report/uncertainty.md) and copies of its
    figures beside it, from ``results_dir``: the cases ``cases`` (default: every
    results/uncertainty/<case>/summary.csv). Without sweep results it says so. Returns whether
    there were results."""
    from spine_model.io import atomic_write_text
    results_dir = Path(results_dir)
    figures_dir = Path(figures_dir) if figures_dir else results_dir / "figures"
    out = Path(generated_dir) / FRAGMENT_DIR
    out.mkdir(parents=True, exist_ok=True)
    design_path = results_dir / "uncertainty" / "design.yaml"
    if cases is None:
        cases = sorted(p.parent.name for p in (results_dir / "uncertainty").glob("*/summary.csv"))
    cases = [c for c in cases if (results_dir / "uncertainty" / c / "summary.csv").is_file()]
    if not design_path.is_file() or not cases:
        atomic_write_text(out / "cases.md", "*Uncertainty sweep results are not available in this run "
                                            "(results/uncertainty/; config `uncertainty.cases`).*\n")
        return False
    design = yaml.safe_load(design_path.read_text())
    parts = ["## Sampled variables", "",
             f"Design: {design['method']}, base sample size {design['samples']}, seed {design['seed']}, "
             f"{design['runs']} runs per case plus the nominal run; ranges from `{design['ranges']}`.", "",
             markdown_table(_variables_table(design), float_format="{:.4g}"), ""]
    for case in cases:
        for kind in ("bands", "indices"):
            source = figures_dir / f"uncertainty_{kind}_{case}.png"
            if source.is_file():
                shutil.copyfile(source, out / source.name)
            else:
                from spine_model.report.figures import placeholder_figure
                save_figure(placeholder_figure(source.stem), out / source.stem, formats=("png",))
        parts.append(case_fragment(case, results_dir, f"_generated/{FRAGMENT_DIR}"))
    atomic_write_text(out / "cases.md", "\n".join(parts) + "\n")
    return True
