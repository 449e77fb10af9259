"""Snakemake adapter: every figure of the paper that the cases allow (results/figures/*.png, .svg), one
set per pulse of the run; the names come from spine_model.cases.registry (the paper's number where the
paper has the figure)."""
from pathlib import Path

import pandas as pd

from spine_model.report import figures, model_views
from spine_model.cases.registry import MAX_ROTATION_FIGURES, Case
from spine_model.logs import redirect_to_log
from spine_model.model.definition import read_model_file

with redirect_to_log(snakemake.log[0]):
    out = Path(snakemake.output[0]).parent
    model, _ = read_model_file(Path(snakemake.input.model[0]))
    cases = [Case.from_dict(c) for c in snakemake.params.pulse_cases]
    series = {case.name: pd.read_csv(case.path("timeseries.csv")) for case in cases}
    figures.save_figure(model_views.plot_model_views(model), out / "fig03_model_views")
    figures.save_figure(figures.plot_input_pulses({case.pulse.text: series[case.name][["time_ms", "t1_accel_g"]]
                                                   for case in cases}), out / "fig07_input_pulses")
    for case in cases:
        pulse, frame = case.pulse, series[case.name]
        note = figures.EXPERIMENT_NOTE_FIG9 if pulse.paper_figure("head_kinematics") == "09" else None
        figures.save_figure(figures.plot_head_kinematics(frame, f"Head kinematics relative to T1, {pulse.text}",
                                                         experiment_note=note),
                            out / pulse.figure_name("head_kinematics"))
        figures.save_figure(model_views.plot_postures(
            model, pd.read_csv(case.path("poses.csv")),
            title=f"Model posture at 0, 60, 120 ms, {pulse.text}, no muscles"), out / pulse.figure_name("posture"))
        figures.save_figure(figures.plot_intervertebral_rotations(
            frame, title=f"Intervertebral rotations (flexion +), {pulse.text}", paper_windows=pulse.is_paper_pulse),
            out / pulse.figure_name("intervertebral_rotations"))
    by_peak = {case.pulse.peak_g: pd.read_csv(case.path("metrics.csv")) for case in cases
               if case.pulse.kind == "triangular"}
    if by_peak:
        for level, number in MAX_ROTATION_FIGURES.items():
            figures.save_figure(figures.plot_max_rotation_vs_pulse(by_peak, level),
                                out / f"fig{number}_max_rotation_{level}")
    muscle_cases = [Case.from_dict(c) for c in snakemake.params.muscle_cases]
    for pulse in dict.fromkeys(case.pulse for case in muscle_cases):
        states = {case.muscles: pd.read_csv(case.path("timeseries.csv")) for case in muscle_cases
                  if case.pulse == pulse}
        if len(states) > 1:
            figures.save_figure(figures.plot_muscle_comparison(states, peak_g=pulse.peak_g),
                                out / pulse.figure_name("muscles_kinematics"))
    calibration = pd.read_csv(snakemake.input.calibration)
    for direction in ["flexion_extension", "lateral_bending", "axial_rotation"]:
        figures.save_figure(figures.plot_calibration(calibration, direction), out / f"calibration_{direction}")
    figures.save_figure(figures.plot_calibration_nightingale(model), out / "calibration_nightingale2007")
    print("figures written to", out)
