"""Whiplash bench-top sled (paper Figs 7-18): T1 driven by the pulse, with muscle state none, passive,
active (the paper's states) or controlled (an option); the whiplash metrics and body poses.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from spine_model.loading.posture import tonic_activation
from spine_model.loading.pulses import Pulse, warn_if_implausible
from spine_model.mbs.builder import BuildOptions, build
from spine_model.mbs.musculature import (CONTROLLED, MUSCLE_STATES, ExcitationProfile, Musculature, NeckController,
                                         equilibrate)
from spine_model.mbs.simulate import SolverSettings, check_finite_and_bounded, run_dynamic, timeseries
from spine_model.cases.result import CaseRun
from spine_model.model.parameters import BODIES, DISC_LEVELS, LEVELS, ResolvedModel


# ---------------------------------------------------------------------------------------------
# Whiplash bench-top sled (paper Figs 7-18)
# ---------------------------------------------------------------------------------------------
def run_whiplash(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = 0.0,
                 case: str = "whiplash") -> tuple[pd.DataFrame, pd.DataFrame, CaseRun]:
    """T1 translates along x with the pulse; no muscles. Returns (timeseries, metrics, run info)."""
    if isinstance(pulse, Pulse):
        warn_if_implausible(pulse, settings.end_time, context=case)
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse,
                                      gravity=gravity))
    run = run_dynamic(built, settings, context=case)
    series = timeseries(built, run, base_acceleration=pulse)
    check_finite_and_bounded(series, case)
    info = CaseRun(wall_seconds=run["wall_seconds"], steps=run["steps"], simulated_seconds=settings.end_time,
                   newton_iterations=run["newton_iterations"], jacobians=run["jacobians"],
                   poses=pose_table(built, run), definition=built.definition)
    return series, whiplash_metrics(series), info


def whiplash_metrics(series: pd.DataFrame) -> pd.DataFrame:
    """Peak values and their times from a whiplash time series (metric, value, unit).

    Rotations are measured from the posture at t = 0 (the rest posture the run starts from:
    the reference geometry without muscles, the static equilibrium with them), as the paper's
    kinematics start from zero; head translations are displacements from t = 0 already.
    """
    rows = []
    time = series["time_ms"].to_numpy()
    series = series.copy()
    for column in [c for c in series.columns if c == "head_rotation_deg" or c.startswith("rotation_")]:
        series[column] = series[column] - series[column].iloc[0]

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
    for level in ("C0-C1", "C1-C2", *DISC_LEVELS):
        penetration = series.filter(regex=f"^bony_contact_penetration_.*_{level}_mm$").to_numpy()
        if penetration.size:
            add(f"max_bony_contact_penetration_{level}_mm", max(0.0, penetration.max()), "mm")
    for level in LEVELS:
        if f"section_force_z_{level}_N" not in series.columns:  # a time series without section loads
            continue
        # section load of the level's passive tissues on the upper vertebra (simulate.section_load)
        axial, shear = series[f"section_force_z_{level}_N"].to_numpy(), series[f"section_force_x_{level}_N"].to_numpy()
        moment = series[f"section_moment_y_{level}_Nm"].to_numpy()
        add(f"max_section_tension_{level}_N", max(0.0, -axial.min()), "N")
        add(f"max_section_compression_{level}_N", max(0.0, axial.max()), "N")
        add(f"max_section_posterior_shear_{level}_N", max(0.0, shear.max()), "N")
        add(f"max_section_anterior_shear_{level}_N", max(0.0, -shear.min()), "N")
        add(f"max_section_extension_moment_{level}_Nm", max(0.0, moment.max()), "Nm")
        add(f"time_max_section_extension_moment_{level}_ms", time[np.argmax(moment)], "ms")
        add(f"max_section_flexion_moment_{level}_Nm", max(0.0, -moment.min()), "Nm")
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


def run_whiplash_muscles(model: ResolvedModel, pulse, settings, state: str, excitation: ExcitationProfile | None = None,
                         gravity: float = 0.0, case: str = "whiplash", equilibrium: bool = True,
                         controller: "NeckController | None" = None):
    """The bench-top whiplash case (T1 translates with ``pulse``) with muscle state 'none',
    'passive' or 'active' (the paper's states), or 'controlled' (an option: ``controller`` on a
    tonic activation from :func:`tonic_activation` with the case's gravity), started from the
    static equilibrium with the muscle loads (:func:`equilibrate`; ``equilibrium=False`` starts from
    the upright reference pose). Returns (timeseries with the muscle columns, metrics, info) like
    cases.run_whiplash."""

    if state not in MUSCLE_STATES + (CONTROLLED,):
        raise ValueError(f"muscle state must be one of {MUSCLE_STATES + (CONTROLLED,)}, got {state!r}")
    if state == CONTROLLED:
        if controller is None:
            raise ValueError(f"muscle state '{CONTROLLED}' needs a controller")
        musculature = Musculature(model, state, controller=controller)
        tonic = tonic_activation(model, musculature, gravity, controller.co_contraction)
        musculature.set_tonic_activation(tonic.activation, tonic.extensor_sign, tonic.lateral_sign)
    else:
        musculature = None if state == "none" else Musculature(model, state, excitation)
    options = BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse, gravity=gravity,
                           musculature=musculature)
    rest = None
    if musculature is not None and equilibrium:
        rest = equilibrate(model, musculature, options, context=f"{case}: muscle equilibrium")
    built = build(model, options)
    run = run_dynamic(built, settings, context=case, initial_coordinates=None if rest is None else rest.coordinates)
    series = timeseries(built, run, base_acceleration=pulse)
    check_finite_and_bounded(series, case)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    info = CaseRun(wall_seconds=run["wall_seconds"], steps=run["steps"], simulated_seconds=settings.end_time,
                   poses=pose_table(built, run), definition=built.definition, equilibrium=rest, run=run)
    return series, whiplash_metrics(series), info
