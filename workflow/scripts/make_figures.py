"""Snakemake adapter: every figure of the paper that the cases allow (results/figures/*.png, .svg)."""
from pathlib import Path

import pandas as pd

from spine_model import figures, model_views
from spine_model.logs import redirect_to_log
from spine_model.parameters import resolve_model

FIGURE_NUMBER = {8.5: "09", 6.5: "11", 4.5: "12", 2.5: "13"}
MAX_ROTATION_FIGURES = {"C2-C3": "14", "C3-C4": "15", "C4-C5": "16", "C5-C6": "17", "C6-C7": "18"}

with redirect_to_log(snakemake.log[0]):
    out = Path(snakemake.output[0]).parent
    model = resolve_model(snakemake.config["model_overrides"], calibrated=Path(snakemake.input.calibrated),
                          articulation_nodes=Path(snakemake.input.nodes))
    series = {Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.timeseries}
    metrics = {Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.metrics}
    peak_of = {name: float(name.split("_")[1][:-1]) for name in series}

    figures.save_figure(model_views.plot_model_views(model), out / "fig03_model_views")
    pulses = {f"{peak_of[name]:g} g": frame[["time_ms", "t1_accel_g"]] for name, frame in
              sorted(series.items(), key=lambda item: peak_of[item[0]])}
    figures.save_figure(figures.plot_input_pulses(pulses), out / "fig07_input_pulses")
    figures.save_figure(model_views.plot_postures(model, pd.read_csv(snakemake.input.poses),
                                                  title="Model posture at 0, 60, 120 ms, 8.5 g, no muscles"),
                        out / "fig08_posture_8.5g")
    for name, frame in series.items():
        peak = peak_of[name]
        note = figures.EXPERIMENT_NOTE_FIG9 if peak == 8.5 else None
        figures.save_figure(figures.plot_head_kinematics(frame, f"Head kinematics relative to T1, {peak:g} g",
                                                         experiment_note=note),
                            out / f"fig{FIGURE_NUMBER[peak]}_head_kinematics_{peak:g}g")
    figures.save_figure(figures.plot_intervertebral_rotations(series["whiplash_8.5g_none"]),
                        out / "fig10_intervertebral_rotations_8.5g")
    by_peak = {peak_of[name]: frame for name, frame in metrics.items()}
    for level, number in MAX_ROTATION_FIGURES.items():
        figures.save_figure(figures.plot_max_rotation_vs_pulse(by_peak, level), out / f"fig{number}_max_rotation_{level}")
    states = {Path(p).parent.name.rsplit("_", 1)[1]: pd.read_csv(p) for p in snakemake.input.muscle_series}
    if len(states) > 1:
        figures.save_figure(figures.plot_muscle_comparison(states), out / "muscles_kinematics_8.5g")
    calibration = pd.read_csv(snakemake.input.calibration)
    for direction in ["flexion_extension", "lateral_bending", "axial_rotation"]:
        figures.save_figure(figures.plot_calibration(calibration, direction), out / f"calibration_{direction}")
    figures.save_figure(figures.plot_calibration_nightingale(model), out / "calibration_nightingale2007")
    print("figures written to", out)
