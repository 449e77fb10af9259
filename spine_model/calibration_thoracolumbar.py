"""Calibration of the thoracolumbar segment bushings (T1-T2 ... L5-S1) to the segment data in shared/.

Every thoracolumbar level is one 6-DOF linear viscoelastic bushing that stands for the whole
segment (disc, ligaments, facets; no facet landmarks exist for these levels). A linear rotational
spring under a pure moment M rotates by M / k (exactly, for rotation about one bushing axis), so
the least-squares fit of one stiffness to the points (M_i, theta_i) is closed form:
compliance c = sum(M_i theta_i) / sum(M_i^2), k = 1 / c. :func:`error_table` then checks the
*model* (2-body static solves with the builder, rib cage off, moments about the disc-frame axes)
against every data point.

Data per level and direction (reference_data/, see each provenance.yaml):
- L1-L2 ... L5-S1 flexion/extension (one k for both branches), lateral bending, axial rotation:
  Yamamoto 1989, pure moments 2.5 ... 10 Nm (the curves stiffen: a linear bushing cannot follow
  them; the error at the largest moment is reported);
- T1-T2 ... T11-T12 axial rotation: Wilke 2017 loading curves to about 7.5 Nm (points with
  M >= 0.05 Nm; the neutral zone near 0 Nm excluded as in the cervical calibration);
- T1-T2 ... T11-T12 axial stiffness: Panjabi 1976 displacement at 160 N in tension and in
  compression; one linear k for both: compliance = mean of the two flexibilities.
ASSUMPTIONS (no data): thoracic flexion/extension and lateral bending stiffness = the level's
axial-rotation fit; T12-L1 (in no data set) = geometric mean of T11-T12 and L1-L2; lumbar axial
stiffness (T12-L1 ... L5-S1) = 5 x the median secant compression stiffness of the Demetropoulos 1998
whole lumbar spines T12-L5 (5 equal levels in series; L5-S1 not in the specimens, same value).
Lumbar / thoracic shear: parameter disc.thoracolumbar.shear_fraction (parameters.csv).
The fitted thoracic stiffnesses are those of isolated segments; the rib cage is added in the
whole-spine model by thoracic.rib_cage_factor (builder, RIB_CAGE_LEVELS).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model.builder import BuildOptions, build, disc_frame
from spine_model.parameters import (DATA_DIR, THORACIC_LEVELS, THORACOLUMBAR_CALIBRATED, THORACOLUMBAR_LEVELS,
                                    ResolvedModel)
from spine_model.simulate import SimulationError, relative_rotations, run_static

REPO = Path(__file__).resolve().parent.parent
YAMAMOTO = "reference_data/yamamoto1989_lumbar_flexibility/flexibility.csv"
WILKE = "reference_data/wilke2017_thoracic_axial_rotation/loading_curves.csv"
PANJABI = "reference_data/panjabi1976_thoracic_axial/axial_flexibility.csv"
DEMETROPOULOS = "reference_data/demetropoulos1998_lumbar/force_displacement.csv"
LUMBAR_LEVELS = ["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"]
WILKE_MIN_MOMENT = 0.05  # [Nm] neutral-zone points below this are excluded
PANJABI_FORCE = 160.0  # [N] test load of the displacement values
DEMETROPOULOS_LEVELS = 5  # T12-L1 ... L4-L5 in the T12-L5 specimens
ROTATION_PARAMETER = {"flexion_extension": "k_flexion", "lateral_bending": "k_lateral_bending",
                      "axial_rotation": "k_axial_rotation"}
DIRECTION_AXIS = {"lateral_bending": 0, "flexion_extension": 1, "axial_rotation": 2}  # disc-frame axes
K_ROTATION_RANGE = (0.5, 1.0e5)  # [Nm/rad]
K_AXIAL_RANGE = (1.0e4, 1.0e9)  # [N/m]


def rotation_data(repo: Path = REPO) -> pd.DataFrame:
    """All rotational data points: level, direction, moment_Nm, rotation_deg, source (signed for
    flexion/extension, magnitudes for lateral bending and axial rotation: side not stated)."""
    yamamoto = pd.read_csv(repo / YAMAMOTO)
    yamamoto = yamamoto[yamamoto["moment_Nm"] != 0.0]
    rows = [yamamoto.assign(source=YAMAMOTO)[["level", "direction", "moment_Nm", "rotation_deg", "source"]]]
    wilke = pd.read_csv(repo / WILKE)
    wilke = wilke[wilke["moment_Nm"] >= WILKE_MIN_MOMENT]
    rows.append(wilke.assign(direction="axial_rotation", source=WILKE)[
        ["level", "direction", "moment_Nm", "rotation_deg", "source"]])
    return pd.concat(rows, ignore_index=True)


def fit_compliance(moments: np.ndarray, rotations_deg: np.ndarray) -> float:
    """Least-squares compliance [rad/Nm] of theta = c M through the origin."""
    moments = np.asarray(moments, float)
    return float(np.radians(np.sum(moments * np.asarray(rotations_deg, float)) / np.sum(moments ** 2)))


def lumbar_axial_stiffness(repo: Path = REPO) -> float:
    """Per-level axial stiffness [N/m]: 5 x the median over the specimens of the secant compression
    stiffness (force / displacement at the curve's peak force) of the whole lumbar spines."""
    data = pd.read_csv(repo / DEMETROPOULOS)
    data = data[data["load_case"] == "compression"]
    secants = []
    for _, curve in data.groupby("specimen"):
        peak = curve["force_N"].idxmax()
        secants.append(curve.loc[peak, "force_N"] / (curve.loc[peak, "displacement_mm"] * 1e-3))
    return DEMETROPOULOS_LEVELS * float(np.median(secants))


def fit_thoracolumbar(repo: Path = REPO) -> pd.DataFrame:
    """The calibrated parameter rows (name, value, unit, min, max, source) of every thoracolumbar level."""
    data = rotation_data(repo)
    fitted: dict[tuple[str, str], float] = {}
    sources: dict[tuple[str, str], str] = {}
    for (level, direction), group in data.groupby(["level", "direction"]):
        compliance = fit_compliance(group["moment_Nm"], group["rotation_deg"])
        fitted[(level, direction)] = 1.0 / compliance
        residual = np.degrees(group["moment_Nm"].to_numpy() * compliance) - group["rotation_deg"].to_numpy()
        largest = np.argmax(np.abs(group["moment_Nm"].to_numpy()))
        sources[(level, direction)] = (
            f"calibrated: least-squares linear fit to {group['source'].iloc[0]} {level} {direction} "
            f"({len(group)} points, |M| {np.abs(group['moment_Nm']).min():.2f}-{np.abs(group['moment_Nm']).max():.2f} Nm); "
            f"RMS error {np.sqrt(np.mean(residual ** 2)):.2f} deg, error at the largest moment "
            f"{residual[largest]:+.2f} deg (see calibration_thoracolumbar.error_table)")
    for level in THORACIC_LEVELS:
        for direction in ("flexion_extension", "lateral_bending"):
            fitted[(level, direction)] = fitted[(level, "axial_rotation")]
            sources[(level, direction)] = (
                f"ASSUMPTION: no {direction} data for {level} in shared/ (Wilke 2017 text files hold axial "
                f"rotation only): equal to the {level} axial-rotation fit to {WILKE}")
    for direction in ROTATION_PARAMETER:
        fitted[("T12-L1", direction)] = math.sqrt(fitted[("T11-T12", direction)] * fitted[("L1-L2", direction)])
        sources[("T12-L1", direction)] = ("ASSUMPTION: T12-L1 is in no data set in shared/: geometric mean of the "
                                          f"T11-T12 and L1-L2 {direction} values")
    panjabi = pd.read_csv(repo / PANJABI)
    lumbar_k = lumbar_axial_stiffness(repo)
    rows = []
    for level in THORACOLUMBAR_LEVELS:
        for direction, parameter in ROTATION_PARAMETER.items():
            rows.append({"name": f"disc.{level}.{parameter}", "value": float(f"{fitted[(level, direction)]:.6g}"),
                         "unit": "Nm/rad", "min": K_ROTATION_RANGE[0], "max": K_ROTATION_RANGE[1],
                         "source": sources[(level, direction)]})
        if level in THORACIC_LEVELS:
            values = panjabi[panjabi["level"] == level].set_index("load")["displacement_at_160N_mm"]
            k_axial = PANJABI_FORCE / (1e-3 * float(values.mean()))
            source = (f"calibrated: {PANJABI} {level}: 160 N / mean of the tension ({values['tension']:.4f} mm) and "
                      f"compression ({values['compression']:.4f} mm) displacements (least squares of one linear "
                      f"compliance); error {values['compression'] - values['tension']:+.4f} mm / "
                      f"{values['tension'] - values['compression']:+.4f} mm in tension / compression x 1/2")
        else:
            k_axial = lumbar_k
            source = (f"ASSUMPTION from data: {DEMETROPOULOS}: {DEMETROPOULOS_LEVELS} x the median secant compression "
                      "stiffness (force / displacement at peak force) of the 9 whole lumbar spines T12-L5, i.e. "
                      "equal levels in series (L5-S1 not in the specimens: same value); tension is about 5x softer")
        rows.append({"name": f"disc.{level}.k_axial", "value": float(f"{k_axial:.6g}"), "unit": "N/m",
                     "min": K_AXIAL_RANGE[0], "max": K_AXIAL_RANGE[1], "source": source})
    return pd.DataFrame(rows)


def write_calibrated_table(path: Path = DATA_DIR / THORACOLUMBAR_CALIBRATED, repo: Path = REPO) -> pd.DataFrame:
    """Fit and write the thoracolumbar calibrated table (loaded by resolve_model)."""
    from spine_model.io import atomic_write_text
    table = fit_thoracolumbar(repo)
    header = ("# Thoracolumbar segment bushings, written by spine_model.calibration_thoracolumbar."
              "write_calibrated_table (closed-form least squares; deterministic).\n")
    atomic_write_text(Path(path), header + table.to_csv(index=False))
    return table


# ---------------------------------------------------------------------------------------------
# model check: static 2-body solves
# ---------------------------------------------------------------------------------------------
def segment_rotations(model: ResolvedModel, level: str, direction: str, moment_Nm: float,
                      load_steps: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Pure moment about the disc-frame axis of ``direction`` on the upper vertebra, lower fixed,
    rib cage off (isolated segment as tested). Returns (moments [Nm], rotations [deg]) at the
    load steps (rotation about the same disc-frame axis, sign of the moment)."""
    upper, lower = level.split("-")
    _, frame = disc_frame(model, upper, lower)
    axis = frame[:, DIRECTION_AXIS[direction]]
    vector = moment_Nm * axis
    built = build(model, BuildOptions(bodies=[upper, lower], fixed_body=lower, rib_cage=False,
                                      body_torques={upper: (lambda factor, v=vector: factor * v)}))
    result = run_static(built, load_steps, context=f"thoracolumbar flexibility {level} {direction}")
    rotation = relative_rotations(result["rotations"], upper, lower) @ axis  # lower frame = global at t = 0
    return result["load_factor"] * moment_Nm, np.degrees(rotation)


def segment_axial_displacement(model: ResolvedModel, level: str, force_N: float) -> float:
    """Displacement [mm] of the upper vertebra's disc centre along the disc axis under an axial
    force through the disc centre (lower fixed)."""
    upper, lower = level.split("-")
    centre, frame = disc_frame(model, upper, lower)
    vector = force_N * frame[:, 2]
    lever = centre - model.body(upper)["cg"]
    built = build(model, BuildOptions(bodies=[upper, lower], fixed_body=lower, rib_cage=False,
                                      body_forces={upper: (lambda factor: factor * vector)},
                                      body_torques={upper: (lambda factor: factor * np.cross(lever, vector))}))
    result = run_static(built, 2, context=f"thoracolumbar axial {level}")
    position = result["positions"][upper][-1] + result["rotations"][upper][-1] @ (centre - model.body(upper)["cg"])
    return float((position - centre) @ frame[:, 2] * 1e3)


def error_table(model: ResolvedModel, repo: Path = REPO) -> pd.DataFrame:
    """Model vs data per level and direction: level, direction, unit, n_points, rms_error,
    max_load, error_at_max_load, model_at_max_load, reference_at_max_load, source. Rotations in
    deg (rms_error_deg = rms_error there), axial displacements in mm."""
    data = rotation_data(repo)
    rows = []
    for (level, direction), group in data.groupby(["level", "direction"], sort=False):
        moments = group["moment_Nm"].to_numpy()
        measured = group["rotation_deg"].to_numpy()
        model_values = np.zeros_like(measured)
        for sign in (+1.0, -1.0):
            mask = np.sign(moments) == sign
            if not mask.any():
                continue
            peak = sign * np.abs(moments[mask]).max()
            steps_m, steps_r = segment_rotations(model, level, direction, peak)
            model_values[mask] = np.interp(moments[mask], *(
                (steps_m, steps_r) if sign > 0 else (steps_m[::-1], steps_r[::-1])))
        error = model_values - measured
        largest = int(np.argmax(np.abs(moments)))
        if direction == "flexion_extension":  # both ends: report the larger error of the two
            ends = [int(np.argmax(moments)), int(np.argmin(moments))]
            largest = max(ends, key=lambda i: abs(error[i]))
        rows.append({"level": level, "direction": direction, "unit": "deg", "n_points": len(group),
                     "rms_error": float(np.sqrt(np.mean(error ** 2))), "max_load": float(moments[largest]),
                     "load_unit": "Nm", "error_at_max_load": float(error[largest]),
                     "model_at_max_load": float(model_values[largest]),
                     "reference_at_max_load": float(measured[largest]), "source": group["source"].iloc[0]})
    panjabi = pd.read_csv(repo / PANJABI)
    for level in THORACIC_LEVELS:
        values = panjabi[panjabi["level"] == level].set_index("load")["displacement_at_160N_mm"]
        tension = segment_axial_displacement(model, level, PANJABI_FORCE)
        compression = -segment_axial_displacement(model, level, -PANJABI_FORCE)
        for load, model_value in (("tension", tension), ("compression", compression)):
            error = model_value - float(values[load])
            rows.append({"level": level, "direction": f"axial_{load}", "unit": "mm", "n_points": 1,
                         "rms_error": abs(error), "max_load": PANJABI_FORCE, "load_unit": "N",
                         "error_at_max_load": error, "model_at_max_load": model_value,
                         "reference_at_max_load": float(values[load]), "source": PANJABI})
    table = pd.DataFrame(rows)
    table["rms_error_deg"] = np.where(table["unit"] == "deg", table["rms_error"], np.nan)
    return table
