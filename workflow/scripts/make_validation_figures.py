"""Snakemake adapter: figures of the validation cases (Figs 4, 5, 6, ligament laws, vertical loading)."""
from pathlib import Path

import pandas as pd

from spine_model.report import experiment_figures, model_views, validation_figures
from spine_model.report.figures import save_figure
from spine_model.logs import redirect_to_log
from spine_model.loading.nbdl import read_nbdl
from spine_model.model.definition import read_model_file
from spine_model.model.parameters import WHOLE_SPINE_BODIES


def by_variant(paths, muscles: str | None = None):
    """Tables of the given case files keyed by their case's variant (registry: subject, side, load, ...),
    only those of the muscle state ``muscles`` when given."""
    return {VARIANT[Path(p).parent.name]: pd.read_csv(p) for p in paths
            if muscles is None or MUSCLES[Path(p).parent.name] == muscles}


VARIANT = {c["name"]: c["variant"] or c["pulse"]["label"] + ("" if c["muscles"] == "none" else f"_{c['muscles']}")
           for c in snakemake.params.cases if c["variant"] or c["pulse"]}
MUSCLES = {c["name"]: c["muscles"] for c in snakemake.params.cases}

with redirect_to_log(snakemake.log[0]):
    out = Path(snakemake.output[0]).parent
    reference, _ = read_nbdl(Path(snakemake.input.nbdl_head).parent)  # head displacements relative to the sled
    # the figures show the cases with muscles (the _nomuscles sensitivity cases are in the tables)
    nbdl = by_variant(snakemake.input.nbdl, muscles="controlled")
    validation = pd.read_csv(snakemake.input.validation)
    scores = validation[validation["case"] == "nbdl15g_frontal_mean"]
    if "mean" in nbdl:
        figure = experiment_figures.plot_nbdl_mean(nbdl["mean"], reference, scores)
    else:
        figure = experiment_figures.plot_nbdl_subjects({}, reference)
    save_figure(figure, out / "fig04_nbdl15g_frontal")
    save_figure(experiment_figures.plot_nbdl_subjects(nbdl, reference), out / "fig04_nbdl15g_frontal_subjects")
    lateral = by_variant(snakemake.input.lateral, muscles="controlled")
    save_figure(experiment_figures.plot_lateral(lateral), out / "fig05_nbdl7g_lateral")
    vertical = by_variant(snakemake.input.vertical)
    save_figure(experiment_figures.plot_vertical(vertical), out / "vertical_loading")
    level = snakemake.params.config["segment"]["level"]
    responses = by_variant(snakemake.input.segment)
    validation_figures.fig06_segment_bars(responses, Path(snakemake.input.panjabi),
                                          out / f"fig06_segment_{level.replace('-', '')}", level=level)
    model, _ = read_model_file(Path(snakemake.input.model[0]))
    validation_figures.ligament_law_figure(model, Path(snakemake.input.mattucci).parent, out / "ligament_laws")
    save_figure(experiment_figures.plot_whole_spine_views(model), out / "fig03_whole_spine_views")
    rear = by_variant(snakemake.input.rear_impact)
    save_figure(experiment_figures.plot_rear_impact(rear), out / "whole_spine_rear_impact")
    # posture snapshots of the first rear-impact case (no muscles), in the sled (sacrum) frame
    poses_path = Path(snakemake.input.rear_impact_poses[0])
    seat = pd.read_csv(snakemake.input.rear_impact_seat[0])
    save_figure(model_views.plot_postures(
        model, pd.read_csv(poses_path), times_ms=(0.0, 100.0, 200.0, 300.0), bodies=WHOLE_SPINE_BODIES, height=7.0,
        seat=seat, title=f"{poses_path.parent.name}: posture in the sled (seat) frame, occupant axes; seat in blue"),
        out / "whole_spine_rear_impact_postures")
    whole_vertical = by_variant(snakemake.input.whole_vertical)
    save_figure(experiment_figures.plot_whole_spine_vertical(whole_vertical), out / "whole_spine_vertical_loading")
    print("validation figures written to", out)
