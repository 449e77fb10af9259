"""Case definitions and runners: whiplash bench-top sled, motion segment loads, segment flexibility.

Each runner takes a :class:`~spine_model.parameters.ResolvedModel` and plain settings and returns
pandas tables of the results contract (see ``report/contract.md``); writing files is left to the
caller (the Snakemake scripts), which writes them atomically.
"""
from __future__ import annotations


import numpy as np
import pandas as pd

from spine_model.builder import BuildOptions, build, disc_frame
from spine_model.parameters import BODIES, DISC_LEVELS, LEVELS, ResolvedModel
from spine_model.pulses import Pulse
from spine_model.simulate import (SimulationError, SolverSettings, check_finite_and_bounded, relative_rotations,
                                  point_trajectory, run_dynamic, run_static, timeseries)

# Motion-segment loads of the paper's Fig 6: name -> (kind, axis index, sign). Signs per the
# paper's caption: +AS anterior shear (+x), +LLS left lateral shear (+y), +TNS tension (+z),
# +RLB right lateral bending (+x moment), +FLX flexion (+y moment), +LAR left axial rotation (+z).
SEGMENT_LOADS = {
    "anterior_shear": ("force", 0, +1), "posterior_shear": ("force", 0, -1),
    "left_lateral_shear": ("force", 1, +1), "right_lateral_shear": ("force", 1, -1),
    "tension": ("force", 2, +1), "compression": ("force", 2, -1),
    "right_lateral_bending": ("moment", 0, +1), "left_lateral_bending": ("moment", 0, -1),
    "flexion": ("moment", 1, +1), "extension": ("moment", 1, -1),
    "left_axial_rotation": ("moment", 2, +1), "right_axial_rotation": ("moment", 2, -1),
}
SEGMENT_LOAD_LABELS = {
    "anterior_shear": "+AS", "posterior_shear": "-AS", "left_lateral_shear": "+LLS",
    "right_lateral_shear": "-LLS", "tension": "+TNS", "compression": "-TNS",
    "right_lateral_bending": "+RLB", "left_lateral_bending": "-RLB", "flexion": "+FLX",
    "extension": "-FLX", "left_axial_rotation": "+LAR", "right_axial_rotation": "-LAR",
}
# rotation axis of each flexibility direction in the project frame and the sign that maps the
# project's positive rotation onto Panjabi's positive (flexion, LEFT bending, LEFT axial rotation)
DIRECTION_AXIS = {"flexion_extension": (1, +1), "lateral_bending": (0, -1), "axial_rotation": (2, +1)}


# ---------------------------------------------------------------------------------------------
# Whiplash bench-top sled (paper Figs 7-18)
# ---------------------------------------------------------------------------------------------
def run_whiplash(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = 0.0,
                 case: str = "whiplash") -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """T1 translates along x with the pulse; no muscles. Returns (timeseries, metrics, run info)."""
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse,
                                      gravity=gravity))
    run = run_dynamic(built, settings, context=case)
    series = timeseries(built, run, base_acceleration=pulse)
    check_finite_and_bounded(series, case)
    info = {"wall_seconds": run["wall_seconds"], "steps": run["steps"], "simulated_seconds": settings.end_time,
            "poses": pose_table(built, run)}
    return series, whiplash_metrics(series), info


def whiplash_metrics(series: pd.DataFrame) -> pd.DataFrame:
    """Peak values and their times from a whiplash time series (metric, value, unit)."""
    rows = []
    time = series["time_ms"].to_numpy()

    def add(metric, value, unit):
        rows.append({"metric": metric, "value": float(value), "unit": unit})

    head = series["head_rotation_deg"].to_numpy()
    add("peak_head_extension_deg", max(0.0, -head.min()), "deg")
    add("time_peak_head_extension_ms", time[np.argmin(head)], "ms")
    add("peak_head_flexion_deg", max(0.0, head.max()), "deg")
    add("min_head_x_mm", series["head_x_mm"].min(), "mm")
    add("time_min_head_x_ms", time[np.argmin(series["head_x_mm"].to_numpy())], "ms")
    add("min_head_z_mm", series["head_z_mm"].min(), "mm")
    add("time_min_head_z_ms", time[np.argmin(series["head_z_mm"].to_numpy())], "ms")
    add("final_head_rotation_deg", head[-1], "deg")
    add("max_abs_head_lateral_mm", series["head_y_mm"].abs().max(), "mm")
    for level in LEVELS:
        rotation = series[f"rotation_{level}_deg"].to_numpy()
        add(f"max_flexion_{level}_deg", max(0.0, rotation.max()), "deg")
        add(f"max_extension_{level}_deg", max(0.0, -rotation.min()), "deg")
        add(f"time_max_extension_{level}_ms", time[np.argmin(rotation)], "ms")
        add(f"max_abs_lateral_bending_{level}_deg", series[f"lateral_bending_{level}_deg"].abs().max(), "deg")
        add(f"max_abs_axial_rotation_{level}_deg", series[f"axial_rotation_{level}_deg"].abs().max(), "deg")
    for level in DISC_LEVELS:
        force = series[f"disc_axial_{level}_N"].to_numpy()
        add(f"max_disc_tension_{level}_N", max(0.0, force.max()), "N")
        add(f"max_disc_compression_{level}_N", max(0.0, -force.min()), "N")
    for level in DISC_LEVELS:
        shear = series[f"disc_shear_x_{level}_N"].to_numpy()
        add(f"max_disc_anterior_shear_{level}_N", max(0.0, shear.max()), "N")
        add(f"max_disc_posterior_shear_{level}_N", max(0.0, -shear.min()), "N")
        closures = series.filter(regex=f"^facet_closure_.*_{level}_mm$").to_numpy()
        add(f"max_facet_closure_{level}_mm", max(0.0, closures.max()), "mm")
    for level in ("C0-C1", "C1-C2"):
        force = series[f"articulation_axial_{level}_N"].to_numpy()
        add(f"max_articulation_tension_{level}_N", max(0.0, force.max()), "N")
        add(f"max_articulation_compression_{level}_N", max(0.0, -force.min()), "N")
    ratios = [c for c in series.columns if c.startswith("ligament_ratio_")]
    if ratios:
        add("max_ligament_failure_ratio", series[ratios].to_numpy().max(), "-")
    return pd.DataFrame(rows)


def pose_table(built, run) -> pd.DataFrame:
    """Body CG positions and sagittal angles at every output time (for posture figures)."""
    rows = []
    time_ms = run["time_s"] * 1e3
    for body in built.cg:
        positions = run["positions"][body]
        rotations = run["rotations"][body]
        angle = np.degrees(np.arctan2(rotations[:, 0, 2], rotations[:, 0, 0]))  # about +y
        for i in range(len(time_ms)):
            rows.append((time_ms[i], body, *positions[i], angle[i]))
    return pd.DataFrame(rows, columns=["time_ms", "body", "x_m", "y_m", "z_m", "sagittal_angle_deg"])


# ---------------------------------------------------------------------------------------------
# Motion segment (paper Fig 6) and flexibility (calibration)
# ---------------------------------------------------------------------------------------------
def segment_response(model: ResolvedModel, level: str, load: str, force_N: float, moment_Nm: float,
                     load_steps: int = 10) -> pd.DataFrame:
    """Static response of a motion segment, lower vertebra fixed, to one of the Fig 6 loads.

    Returns one row per load step: load factor, applied load, the translations [mm] of the upper
    vertebra's disc-centre point and its rotations [deg] (rotation vector relative to the lower
    vertebra: x = right lateral bending, y = flexion, z = left axial rotation).
    """
    if load not in SEGMENT_LOADS:
        raise KeyError(f"unknown segment load '{load}'; expected one of {sorted(SEGMENT_LOADS)}")
    kind, axis, sign = SEGMENT_LOADS[load]
    upper, lower = level.split("-")
    vector = np.zeros(3)
    vector[axis] = sign * (force_N if kind == "force" else moment_Nm)
    if level in DISC_LEVELS:
        centre, _ = disc_frame(model, upper, lower)
    else:
        centre = model.joint_centre(level)
    options = BuildOptions(bodies=[upper, lower], fixed_body=lower)
    if kind == "force":
        # a force through the upper vertebra's CG is shifted to the disc centre by adding its moment
        lever = centre - model.body(upper)["cg"]
        options.body_forces[upper] = lambda factor: factor * vector
        options.body_torques[upper] = lambda factor: factor * np.cross(lever, vector)
    else:
        options.body_torques[upper] = lambda factor: factor * vector
    built = build(model, options)
    result = run_static(built, load_steps, context=f"segment {level} {load}")
    point = point_trajectory(result["positions"], result["rotations"], built, upper, centre)
    translation = (point - centre) * 1e3
    rotation = np.degrees(relative_rotations(result["rotations"], upper, lower))
    frame = pd.DataFrame({
        "load_factor": result["load_factor"],
        "load_value": result["load_factor"] * sign * (force_N if kind == "force" else moment_Nm),
        "load_unit": "N" if kind == "force" else "Nm",
        "translation_x_mm": translation[:, 0], "translation_y_mm": translation[:, 1],
        "translation_z_mm": translation[:, 2],
        "rotation_x_deg": rotation[:, 0], "rotation_y_deg": rotation[:, 1], "rotation_z_deg": rotation[:, 2],
    })
    check_finite_and_bounded(frame.select_dtypes("number"), f"segment {level} {load}")
    return frame


def flexibility_curve(model: ResolvedModel, level: str, direction: str, moment_Nm: float = 1.0,
                      load_steps: int = 12) -> pd.DataFrame:
    """Moment-rotation curve for +/- pure moments in Panjabi's sign convention.

    Columns: level, direction, moment_Nm, rotation_deg (flexion / left bending / left axial rotation +).
    """
    axis, panjabi_sign = DIRECTION_AXIS[direction]
    rows = []
    for sign in (+1, -1):
        vector = np.zeros(3)
        vector[axis] = sign * panjabi_sign * moment_Nm
        upper, lower = level.split("-")
        options = BuildOptions(bodies=[upper, lower], fixed_body=lower,
                               body_torques={upper: (lambda factor, v=vector: factor * v)})
        built = build(model, options)
        result = run_static(built, load_steps, context=f"flexibility {level} {direction}")
        rotation = np.degrees(relative_rotations(result["rotations"], upper, lower)[:, axis])
        for factor, angle in zip(result["load_factor"][1:], rotation[1:]):
            rows.append({"level": level, "direction": direction,
                         "moment_Nm": sign * factor * moment_Nm, "rotation_deg": panjabi_sign * angle})
    curve = pd.DataFrame(rows).sort_values("moment_Nm").reset_index(drop=True)
    if not np.all(np.isfinite(curve["rotation_deg"])) or curve["rotation_deg"].abs().max() > 90:
        raise SimulationError(f"flexibility {level} {direction}: non-physical rotation; the solve diverged")
    return curve
