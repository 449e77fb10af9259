"""Static segment cases: the motion-segment loads of the paper's Fig 6, +/-1 N m flexibility curves,
vertical loading and guided axial curves.

Each runner takes a :class:`~spine_model.model.parameters.ResolvedModel` and plain settings and returns
pandas tables of the results contract (see ``report/contract.md``); writing files is left to the
caller (the Snakemake scripts), which writes them atomically.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from spine_model.mbs.builder import BuildOptions, build
from spine_model.model.definition import disc_frame
from spine_model.mbs.simulate import (SimulationError, check_finite_and_bounded, point_trajectory, relative_rotations,
                                      run_static)
from spine_model.model.parameters import BODIES, DISC_LEVELS, ResolvedModel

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


def axial_load(force_N: float, direction: str, what: str = "vertical loading") -> np.ndarray:
    """The vertical force vector [N] of an axial loading case: 'compression' (down) or 'tension'."""
    if direction not in ("compression", "tension"):
        raise ValueError(f"{what} direction must be 'compression' or 'tension', got {direction!r}")
    if not force_N > 0:
        raise ValueError(f"{what} force must be > 0 N, got {force_N}")
    return np.array([0.0, 0.0, (-1.0 if direction == "compression" else 1.0) * force_N])


def vertical_loading(model: ResolvedModel, max_force_N: float, direction: str, load_steps: int = 20) -> pd.DataFrame:
    """Axial loading of the whole cervical spine, T1 fixed: a vertical force at the head CG, the head
    guided so that it only translates vertically (no rotation, no horizontal motion: the
    end condition of axial column tests with a constrained head). ``direction`` 'compression'
    (force down) or 'tension'. Returns load steps: force [N] (tension +), head z displacement [mm]
    (up +), and per level the sagittal rotation [deg] (the curvature change)."""
    force = axial_load(max_force_N, direction)
    return guided_axial_curve(model, list(BODIES), "T1", "C0", force, load_steps, "head_z_mm",
                              f"vertical loading {direction}")


def guided_axial_curve(model: ResolvedModel, bodies: list[str], fixed_body: str, loaded_body: str,
                       force: np.ndarray, load_steps: int, displacement_column: str, context: str) -> pd.DataFrame:
    """Static axial column test: ``force`` [N, global] ramped at the CG of ``loaded_body``, which is
    guided to pure vertical translation, ``fixed_body`` fixed. Returns per load step force_N (the z
    component, tension +), ``displacement_column`` (the loaded body's z displacement [mm], up +)
    and rotation_<upper>-<lower>_deg (sagittal) of every level of ``bodies``."""
    built = build(model, BuildOptions(bodies=list(bodies), fixed_body=fixed_body, vertical_guide=loaded_body,
                                      body_forces={loaded_body: lambda factor: factor * force}))
    result = run_static(built, load_steps, context=context)
    loaded = result["positions"][loaded_body]
    frame = {"force_N": result["load_factor"] * force[2], displacement_column: (loaded[:, 2] - loaded[0, 2]) * 1e3}
    for upper, lower in zip(bodies[:-1], bodies[1:]):
        frame[f"rotation_{upper}-{lower}_deg"] = np.degrees(relative_rotations(result["rotations"], upper, lower)[:, 1])
    frame = pd.DataFrame(frame)
    check_finite_and_bounded(frame, context)
    return frame


# ---------------------------------------------------------------------------------------------
# Motion segment (paper Fig 6) and flexibility (calibration)
# ---------------------------------------------------------------------------------------------
def static_load_response(model: ResolvedModel, bodies: list[str], fixed_body: str, loaded_body: str, *,
                         load_steps: int, context: str, moment: np.ndarray | None = None,
                         force: np.ndarray | None = None, force_point: np.ndarray | None = None,
                         rib_cage: bool = True):
    """The one static solver of the segment tests: ``bodies`` with ``fixed_body`` held, a pure
    ``moment`` [Nm] and / or a ``force`` [N] acting at ``force_point`` (global, reference posture;
    default the CG) on ``loaded_body``, both ramped with the load factor (the force is applied at the
    CG with its moment about the CG added). ``rib_cage``: False for isolated thoracic segments as
    tested in vitro. Returns (built model, static result of :func:`spine_model.mbs.simulate.run_static`)."""
    options = BuildOptions(bodies=list(bodies), fixed_body=fixed_body, rib_cage=rib_cage)
    torque = np.zeros(3) if moment is None else np.asarray(moment, dtype=float)
    if force is not None:
        force = np.asarray(force, dtype=float)
        if force_point is not None:
            torque = torque + np.cross(force_point - model.body(loaded_body)["cg"], force)
        options.body_forces[loaded_body] = lambda factor: factor * force
    options.body_torques[loaded_body] = lambda factor: factor * torque
    built = build(model, options)
    return built, run_static(built, load_steps, context=context)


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
    # a force acts at the disc centre (applied at the upper vertebra's CG with its moment added)
    built, result = static_load_response(
        model, [upper, lower], lower, upper, load_steps=load_steps, context=f"segment {level} {load}",
        **({"force": vector, "force_point": centre} if kind == "force" else {"moment": vector}))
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

    ``level`` is a motion segment (C4-C5) or a multi-level unit (C0-C2: C0, C1 and C2, the
    intermediate vertebra free, as Nightingale 2007 tested O-C2); the moment acts on the upper
    body, the lower is fixed, the rotation is that of the upper relative to the lower body.
    Columns: level, direction, moment_Nm, rotation_deg (flexion / left bending / left axial rotation +).
    """
    axis, panjabi_sign = DIRECTION_AXIS[direction]
    upper, lower = level.split("-")
    if upper not in BODIES or lower not in BODIES or BODIES.index(lower) <= BODIES.index(upper):
        raise ValueError(f"flexibility unit '{level}': expected <upper>-<lower> with bodies of {BODIES}, upper first")
    bodies = BODIES[BODIES.index(upper):BODIES.index(lower) + 1]
    rows = []
    for sign in (+1, -1):
        vector = np.zeros(3)
        vector[axis] = sign * panjabi_sign * moment_Nm
        _, result = static_load_response(model, bodies, lower, upper, moment=vector, load_steps=load_steps,
                                         context=f"flexibility {level} {direction}")
        rotation = np.degrees(relative_rotations(result["rotations"], upper, lower)[:, axis])
        for factor, angle in zip(result["load_factor"][1:], rotation[1:]):
            rows.append({"level": level, "direction": direction,
                         "moment_Nm": sign * factor * moment_Nm, "rotation_deg": panjabi_sign * angle})
    curve = pd.DataFrame(rows).sort_values("moment_Nm").reset_index(drop=True)
    if not np.all(np.isfinite(curve["rotation_deg"])) or curve["rotation_deg"].abs().max() > 90:
        raise SimulationError(f"flexibility {level} {direction}: non-physical rotation; the solve diverged")
    return curve


