"""Calibration of the cervical levels to Panjabi et al. 2001 (+/-1 Nm pure moments).

- C0-C1, C1-C2 (no disc): the articulation's moment-angle nodes are the loading branches of the
  Panjabi curves (points with |M| >= 0.05 Nm, plus the origin), i.e. the law is identified
  directly from the data; the neutral-zone points (rotation at zero load after unloading) cannot
  be represented by an elastic law without laxity and are excluded. Lateral bending and axial
  rotation are made bilaterally symmetric (:func:`symmetric_branches`): a mean model of a
  bilaterally symmetric anatomy must mirror a left load onto a right one, and the left / right
  differences of the mean curves (up to 10.7 deg at C1-C2 in axial rotation) are not anatomical.
  Flexion and extension stay as measured.
- C2-C3 ... C6-C7: least-squares fit, in three sequential steps, of
  (1) the disc flexion stiffness, the level's ligament slack (elongation before the
      measured ligament laws engage, same for all ligaments of the level) and the facet gap
      (closure before the stiff facet contact engages) to the six
      flexion / extension points, (2) the disc lateral-bending stiffness to the six lateral
      bending points, (3) the disc axial-rotation stiffness to the six axial-rotation points.
- C7-T1 (no Panjabi data): takes the C6-C7 values, stated as such in the source column.

Residual: model rotation minus measured rotation [deg] at the measured moments (model curve
interpolated between static load steps).
"""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from spine_model.cases import DIRECTION_AXIS, flexibility_curve
from spine_model.simulate import SimulationError
from spine_model.parameters import (ARTICULATION_LEVELS, DIRECTIONS, Parameter, ResolvedModel,
                                    resolve_model)

REFERENCE = "reference_data/panjabi2001_cervical_flexibility/flexibility.csv"
NEUTRAL_ZONE_MOMENT = 0.05  # [Nm] points below this are the neutral zone (excluded)
CALIBRATED_LEVELS = ["C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]
DISC_PARAMETER = {"flexion_extension": "k_flexion", "lateral_bending": "k_lateral_bending",
                  "axial_rotation": "k_axial_rotation"}
AXIS_NAME = {0: "x", 1: "y", 2: "z"}
SLACK_STARTS = [1e-4, 5e-4, 1e-3, 2e-3, 3.5e-3]  # [m] start values of the ligament slack fit


def load_reference(path: Path) -> pd.DataFrame:
    reference = pd.read_csv(path)
    return reference[reference["moment_Nm"].abs() >= NEUTRAL_ZONE_MOMENT].copy()


SYMMETRIC_DIRECTIONS = ("lateral_bending", "axial_rotation")


def symmetric_branches(angles: np.ndarray, moments: np.ndarray, what: str) -> tuple[np.ndarray, np.ndarray]:
    """Mirror-symmetric nodes from a positive and a negative loading branch: the i-th smallest
    positive point and the i-th smallest negative point (by |moment|) become +/- their mean
    magnitudes. Raises unless both branches have the same number of points."""
    positive, negative = moments > 0, moments < 0
    if positive.sum() != negative.sum():
        raise ValueError(f"{what}: {positive.sum()} positive and {negative.sum()} negative points; "
                         "cannot pair them for a symmetric law")
    order_pos = np.argsort(moments[positive])
    order_neg = np.argsort(-moments[negative])
    mean_angles = 0.5 * (angles[positive][order_pos] - angles[negative][order_neg])
    mean_moments = 0.5 * (moments[positive][order_pos] - moments[negative][order_neg])
    return np.concatenate([-mean_angles[::-1], mean_angles]), np.concatenate([-mean_moments[::-1], mean_moments])


def articulation_nodes(reference: pd.DataFrame) -> pd.DataFrame:
    """Moment-angle nodes (project signs, rad) for C0-C1 and C1-C2 from the loading branches
    (lateral bending and axial rotation made symmetric, see the module text)."""
    rows = []
    for level in ARTICULATION_LEVELS:
        for direction in DIRECTIONS:
            axis, panjabi_sign = DIRECTION_AXIS[direction]
            data = reference[(reference["level"] == level) & (reference["direction"] == direction)]
            angles = np.radians(panjabi_sign * data["rotation_deg"].to_numpy())
            moments = panjabi_sign * data["moment_Nm"].to_numpy()
            source = f"Panjabi 2001 {direction} loading branch ({REFERENCE}); origin added"
            if direction in SYMMETRIC_DIRECTIONS:
                angles, moments = symmetric_branches(angles, moments, f"{level} {direction}")
                source = (f"Panjabi 2001 {direction} loading branches ({REFERENCE}), mean of left and right "
                          "magnitudes (bilateral symmetry); origin added")
            nodes = sorted(zip(np.append(angles, 0.0), np.append(moments, 0.0)))
            for angle, moment in nodes:
                rows.append({"level": level, "axis": AXIS_NAME[axis], "angle_rad": round(float(angle), 8),
                             "moment_Nm": round(float(moment), 8), "source": source})
    return pd.DataFrame(rows)


def model_rotations(model: ResolvedModel, level: str, direction: str, moments: np.ndarray,
                    load_steps: int) -> np.ndarray:
    """Model rotation [deg, Panjabi signs] at the given moments [Nm]."""
    peak = float(np.max(np.abs(moments)))
    curve = flexibility_curve(model, level, direction, moment_Nm=peak, load_steps=load_steps)
    curve_moments = np.concatenate([curve["moment_Nm"].to_numpy(), [0.0]])
    curve_angles = np.concatenate([curve["rotation_deg"].to_numpy(), [0.0]])
    order = np.argsort(curve_moments)
    return np.interp(moments, curve_moments[order], curve_angles[order])


def _with_values(model: ResolvedModel, values: dict[str, float]) -> ResolvedModel:
    updated = copy.copy(model)
    updated.parameters = dict(model.parameters)
    for name, value in values.items():
        parameter = copy.copy(updated.parameters[name])
        parameter.value = float(value)
        updated.parameters[name] = parameter
    return updated


def fit_level(model: ResolvedModel, reference: pd.DataFrame, level: str, load_steps: int) -> dict[str, float]:
    """Sequential least-squares fit of one disc level; returns the fitted parameter values."""
    fitted: dict[str, float] = {}
    steps = [("flexion_extension", [f"disc.{level}.k_flexion", f"ligament.{level}.slack", f"ligament.{level}.all_slack",
                                    f"facet.{level}.gap"]),
             ("lateral_bending", [f"disc.{level}.k_lateral_bending"]),
             ("axial_rotation", [f"disc.{level}.k_axial_rotation"])]
    for direction, names in steps:
        data = reference[(reference["level"] == level) & (reference["direction"] == direction)]
        moments, measured = data["moment_Nm"].to_numpy(), data["rotation_deg"].to_numpy()
        lower = np.log([model.parameters[n].min for n in names])
        upper = np.log([model.parameters[n].max for n in names])

        def residual(log_values):
            trial = _with_values(model, {**fitted, **dict(zip(names, np.exp(log_values)))})
            try:
                return model_rotations(trial, level, direction, moments, load_steps) - measured
            except SimulationError:
                # a trial the static solver cannot equilibrate is a bad trial, not a result:
                # steer the optimiser away from it (the final values are re-checked below)
                return np.full(len(measured), 1e3)

        # the slack makes the problem multimodal (ligaments engaged or not within +/-1 Nm):
        # start from several slacks and keep the best local optimum
        starts = [np.log([slack if n.endswith("slack") else model.value(n) for n in names])
                  for slack in SLACK_STARTS] if len(names) > 1 else [np.log([model.value(n) for n in names])]
        solution = None
        for start in starts:
            start = np.clip(start, lower + 1e-6, upper - 1e-6)
            trial = least_squares(residual, start, bounds=(lower, upper), x_scale=1.0, diff_step=1e-3,
                                  xtol=1e-6, ftol=1e-8, max_nfev=60)
            if solution is None or trial.cost < solution.cost:
                solution = trial
        fitted.update(dict(zip(names, np.exp(solution.x))))
        # the accepted values must solve cleanly (raises SimulationError otherwise)
        model_rotations(_with_values(model, fitted), level, direction, moments, load_steps)
    return fitted


def calibrate(reference_path: Path, load_steps: int = 12, base_model: ResolvedModel | None = None,
              articulation_nodes_path: Path | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run the whole calibration; returns (calibrated parameter table, articulation nodes)."""
    reference = load_reference(reference_path)
    nodes = articulation_nodes(reference)
    model = base_model if base_model is not None else resolve_model()
    model.articulation_nodes = nodes
    rows = []
    for level in CALIBRATED_LEVELS:
        fitted = fit_level(model, reference, level, load_steps)
        model = _with_values(model, fitted)
        for name, value in fitted.items():
            rows.append(_parameter_row(model.parameters[name], value,
                                       f"calibrated: fit to Panjabi 2001 {level} ({REFERENCE}); see calibration_errors.csv"))
    for name_template in ["disc.{}.k_flexion", "disc.{}.k_lateral_bending", "disc.{}.k_axial_rotation",
                          "ligament.{}.slack", "ligament.{}.all_slack", "facet.{}.gap"]:
        source = model.parameters[name_template.format("C6-C7")]
        rows.append(_parameter_row(model.parameters[name_template.format("C7-T1")], source.value,
                                   "no C7-T1 data in Panjabi 2001: value of C6-C7 (calibrated)"))
    return pd.DataFrame(rows), nodes


def _parameter_row(parameter: Parameter, value: float, source: str) -> dict:
    return {"name": parameter.name, "value": float(f"{value:.6g}"), "unit": parameter.unit,
            "min": parameter.min, "max": parameter.max, "source": source}


def calibration_check(model: ResolvedModel, reference_path: Path, load_steps: int = 12,
                      levels: list[str] | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Model vs Panjabi 2001 at every measured moment; returns (points, errors per level/direction)."""
    reference = load_reference(reference_path)
    levels = levels or sorted(reference["level"].unique())
    points, errors = [], []
    for level in levels:
        for direction in DIRECTIONS:
            data = reference[(reference["level"] == level) & (reference["direction"] == direction)]
            moments, measured = data["moment_Nm"].to_numpy(), data["rotation_deg"].to_numpy()
            model_values = model_rotations(model, level, direction, moments, load_steps)
            for m, r_model, r_ref in zip(moments, model_values, measured):
                points.append({"level": level, "direction": direction, "moment_Nm": m,
                               "model_rotation_deg": r_model, "reference_rotation_deg": r_ref})
            positive, negative = np.argmax(moments), np.argmin(moments)
            errors.append({"level": level, "direction": direction,
                           "rms_error_deg": float(np.sqrt(np.mean((model_values - measured) ** 2))),
                           "rom_error_pos_deg": float(model_values[positive] - measured[positive]),
                           "rom_error_neg_deg": float(model_values[negative] - measured[negative]),
                           "reference_rom_pos_deg": float(measured[positive]),
                           "reference_rom_neg_deg": float(measured[negative]),
                           "model_rom_pos_deg": float(model_values[positive]),
                           "model_rom_neg_deg": float(model_values[negative])})
    return pd.DataFrame(points), pd.DataFrame(errors)
