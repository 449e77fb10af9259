"""Volunteer cases: NBDL frontal sled runs driven by the measured T1 motion, and the 7 g lateral
case, with the closed-loop neck muscles or the postural stand-in.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from spine_model import G_STANDARD
from spine_model.cases.whiplash import pose_table
from spine_model.loading.posture import gravity_equilibrium, muscle_rest_state, postural_torques
from spine_model.loading.pulses import Pulse
from spine_model.mbs.builder import BuildOptions, build, constant_loads
from spine_model.mbs.simulate import (SimulationError, SolverSettings, check_finite_and_bounded, point_trajectory,
                                      run_dynamic, timeseries)
from spine_model.cases.result import CaseRun
from spine_model.model.parameters import BODIES, ResolvedModel


def run_nbdl_frontal(model: ResolvedModel, motion, settings: SolverSettings, gravity: float = G_STANDARD,
                     case: str = "nbdl", postural_hold: bool = True,
                     controller=None, muscle_paths=None) -> tuple[pd.DataFrame, pd.DataFrame, CaseRun]:
    """NBDL frontal: T1 driven by the measured T1 motion (:class:`spine_model.loading.nbdl.T1Motion`), gravity
    on, starting at rest.

    ``controller`` None: no muscles; the static equilibrium under gravity with the postural moments
    that stand in for the volunteers' tonic neck muscles (:func:`postural_torques`) unless
    ``postural_hold`` is False. A :class:`spine_model.mbs.musculature.NeckController`: the 72 HYOID
    muscles hold the head (:func:`muscle_rest_state`, no postural moments) and react under the
    controller during the impact; ``muscle_paths``: their path table (:func:`muscle_rest_state`).

    The time series holds the results contract plus sled-frame channels compared with the
    volunteers: head CG and occipital-condyle (C0-C1 joint centre, on the head) displacements,
    head angle, head CG absolute accelerations (sled axes) and head angular acceleration.
    """
    musculature, tonic, rest = None, None, None
    if controller is None:
        coordinates, equilibrium, _ = gravity_equilibrium(model, gravity, context=case, postural_hold=postural_hold)
        torques = postural_torques(model, gravity) if postural_hold else {}
    else:
        musculature, tonic, rest = muscle_rest_state(model, controller, gravity, case, muscle_paths=muscle_paths)
        coordinates, torques = rest.coordinates, {}
        equilibrium = {"rotations": {"C0": rest.rotations["C0"][None]}, "positions": {"C0": rest.positions["C0"][None]}}
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True, base_motion=motion,
                                      gravity=gravity, body_torques=constant_loads(torques), musculature=musculature))
    run = run_dynamic(built, settings, context=case, initial_coordinates=coordinates, acceleration_bodies=("C0",))
    series = timeseries(built, run)
    time_s, positions, rotations = run["time_s"], run["positions"], run["rotations"]
    sled = np.column_stack([motion.sled_position(time_s), np.zeros_like(time_s), np.zeros_like(time_s)])
    condyle = point_trajectory(positions, rotations, built, "C0", model.joint_centre("C0-C1"))
    extra = {}
    for name, track in (("head", positions["C0"]), ("oc", condyle), ("t1", positions["T1"])):
        in_sled = (track - sled - (track[0] - sled[0])) * 1e3
        extra[f"{name}_x_sled_mm"], extra[f"{name}_z_sled_mm"] = in_sled[:, 0], in_sled[:, 2]
    head_angle = np.unwrap(np.arctan2(rotations["C0"][:, 0, 2], rotations["C0"][:, 0, 0]))
    t1_angle = np.arctan2(rotations["T1"][:, 0, 2], rotations["T1"][:, 0, 0])
    extra["head_angle_deg"] = np.degrees(head_angle - head_angle[0])
    extra["t1_angle_deg"] = np.degrees(t1_angle - t1_angle[0])
    linear, angular = run["accelerations"]["C0"]
    # the model frame is inertial, gravity is a load: the CG acceleration is the absolute one
    extra["head_accel_x_g"], extra["head_accel_z_g"] = linear[:, 0] / G_STANDARD, linear[:, 2] / G_STANDARD
    extra["head_angular_accel_y_rad_per_s2"] = angular[:, 1]
    series = pd.concat([series, pd.DataFrame(extra)], axis=1)
    check_finite_and_bounded(series, case)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    equilibrium_angle = np.degrees(np.arctan2(equilibrium["rotations"]["C0"][-1, 0, 2],
                                              equilibrium["rotations"]["C0"][-1, 0, 0]))
    head_drop = (equilibrium["positions"]["C0"][-1] - model.body("C0")["cg"]) * 1e3
    metrics = pd.DataFrame([
        {"metric": "gravity_head_flexion_deg", "value": float(equilibrium_angle), "unit": "deg"},
        {"metric": "gravity_head_x_mm", "value": float(head_drop[0]), "unit": "mm"},
        {"metric": "gravity_head_z_mm", "value": float(head_drop[2]), "unit": "mm"},
        {"metric": "peak_head_flexion_deg", "value": float(extra["head_angle_deg"].max()), "unit": "deg"},
        {"metric": "time_peak_head_flexion_ms", "value": float(series["time_ms"].iloc[np.argmax(extra["head_angle_deg"])]), "unit": "ms"},
        {"metric": "max_head_x_sled_mm", "value": float(extra["head_x_sled_mm"].max()), "unit": "mm"},
        {"metric": "min_head_z_sled_mm", "value": float(extra["head_z_sled_mm"].min()), "unit": "mm"},
        {"metric": "min_head_accel_x_g", "value": float(extra["head_accel_x_g"].min()), "unit": "g"},
    ])
    info = CaseRun(wall_seconds=run["wall_seconds"], steps=run["steps"], simulated_seconds=settings.end_time,
                   poses=pose_table(built, run), definition=built.definition, tonic=tonic, rest=rest,
                   max_force_ratio=max_muscle_force_ratio(musculature, series, case))
    return series, metrics, info


MAX_MUSCLE_FORCE_RATIO = 1.8
"""[-] physiological bound of the Hill element's tension over its maximum isometric force (eccentric
force plateau of the Millard force-velocity curve, about 1.8 in lengthening; the issue's bound)."""


def max_muscle_force_ratio(musculature, series: pd.DataFrame, case: str) -> float:
    """Largest tension / max isometric force of any muscle over the run (nan without muscles);
    raises beyond :data:`MAX_MUSCLE_FORCE_RATIO` (a diverging or non-physical muscle state)."""
    if musculature is None:
        return float("nan")
    force = series[[f"muscle_force_{n}_N" for n in musculature.names]].to_numpy()
    ratio = float((force / np.array([p.max_isometric_force for p in musculature.parameters])).max())
    if not ratio <= MAX_MUSCLE_FORCE_RATIO:
        raise SimulationError(f"{case}: a muscle force reaches {ratio:.2f} x its maximum isometric force "
                              f"(> {MAX_MUSCLE_FORCE_RATIO})")
    return ratio


def run_lateral(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = G_STANDARD,
                case: str = "lateral", controller=None, muscle_paths=None) -> tuple[pd.DataFrame, pd.DataFrame, CaseRun]:
    """Lateral sled: T1 translates (no rotation) with a pulse along y, gravity on, from rest: with
    the postural moments (:func:`postural_torques`) and no muscles (``controller`` None), or with
    the muscles held and controlled as in :func:`run_nbdl_frontal`. The time series adds the head
    CG absolute acceleration (global axes) in g. ``muscle_paths``: as :func:`run_nbdl_frontal`."""
    musculature, tonic, rest = None, None, None
    if controller is None:
        coordinates, _, _ = gravity_equilibrium(model, gravity, context=case)
        torques = postural_torques(model, gravity)
    else:
        musculature, tonic, rest = muscle_rest_state(model, controller, gravity, case, muscle_paths=muscle_paths)
        coordinates, torques = rest.coordinates, {}
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True,
                                      base_acceleration=pulse, gravity=gravity,
                                      body_torques=constant_loads(torques), musculature=musculature))
    run = run_dynamic(built, settings, context=case, initial_coordinates=coordinates, acceleration_bodies=("C0",))
    series = timeseries(built, run, base_acceleration=pulse)
    linear, _ = run["accelerations"]["C0"]
    # the model frame moves with T1 (d'Alembert loads): absolute = relative + T1 acceleration
    base = np.array([pulse(t) for t in run["time_s"]])
    absolute = (linear + base) / G_STANDARD
    series = pd.concat([series, pd.DataFrame({"head_accel_x_g": absolute[:, 0], "head_accel_y_g": absolute[:, 1],
                                              "head_accel_z_g": absolute[:, 2]})], axis=1)
    check_finite_and_bounded(series, case)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    time_ms = series["time_ms"].to_numpy()
    metrics = pd.DataFrame([
        {"metric": "peak_abs_head_accel_y_g", "value": float(np.abs(absolute[:, 1]).max()), "unit": "g"},
        {"metric": "time_peak_abs_head_accel_y_ms", "value": float(time_ms[np.argmax(np.abs(absolute[:, 1]))]), "unit": "ms"},
        {"metric": "peak_abs_head_y_mm", "value": float(series["head_y_mm"].abs().max()), "unit": "mm"},
        {"metric": "peak_abs_head_lateral_bending_deg", "value": float(series["head_lateral_bending_deg"].abs().max()), "unit": "deg"},
        {"metric": "max_abs_head_rotation_deg", "value": float(series["head_rotation_deg"].abs().max()), "unit": "deg"},
    ])
    info = CaseRun(wall_seconds=run["wall_seconds"], steps=run["steps"], simulated_seconds=settings.end_time,
                   poses=pose_table(built, run), definition=built.definition, tonic=tonic, rest=rest,
                   max_force_ratio=max_muscle_force_ratio(musculature, series, case))
    return series, metrics, info
