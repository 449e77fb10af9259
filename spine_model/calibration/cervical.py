"""Calibration of the cervical levels to Panjabi et al. 2001 (+/-1 Nm pure moments).

- C0-C1, C1-C2 (no disc): the articulation's moment-angle nodes are the loading branches of the
  Panjabi curves (points with |M| >= 0.05 Nm, plus the origin), i.e. the law is identified
  directly from the data; the neutral-zone points (rotation at zero load after unloading) cannot
  be represented by an elastic law without laxity and are excluded. Flexion and extension beyond
  the neutral zone (:func:`fit_upper_flexion_extension`): Nightingale et al. 2007 measured O-C2
  (C0-C1 and C1-C2 in series) to 3.5 Nm. Per side (flexion, extension) two values are fitted
  jointly to Panjabi's C0-C1 and C1-C2 loading points and Nightingale's O-C2 steps (0.5 ... 3.5
  Nm), each residual divided by its acceptance band (Panjabi: the validation band; Nightingale:
  the SD at that step): the O-C2 rotation increment from the outermost Panjabi node to a node
  added at 3.5 Nm (within +-1 Nm the law stays Panjabi's, as identified). Where the two data
  sets conflict at 1 Nm (:func:`nightingale_conflicts`: Panjabi's C0-C1 + C1-C2 rotation lies
  outside Nightingale's O-C2 +-1 SD there; in extension, -31.9 deg against -18.8 +- 6.1 deg) no
  law can meet both in absolute terms, and fitting the absolute values drove the increment to its
  lower bound (0.1 deg from 1 to 3.5 Nm, a wall of about 1400 Nm/rad that the head hits at 8.5 g
  with a 1.9 kN upper-neck shear spike). On such a side nothing is fitted: the law is identified
  from both data sets, as within +-1 Nm, with one node per Nightingale step beyond 1 Nm (1.5 ...
  3.5 Nm) at the outermost Panjabi angle plus the level's share of Nightingale's mean O-C2
  increment from 1 Nm to that step (:func:`nightingale_increments`). The rotation at 1 Nm is
  Panjabi's (its neutral zone), the stiffness beyond it Nightingale's. A scale on the Panjabi
  node angles as a second fitted value (it brings O-C2 extension nearer Nightingale's near zero
  load) was tried and dropped: any scale below 1 made the whole-spine muscle equilibrium
  (spine_model.cases.whole_spine, one-load-step Newton) fail. ASSUMPTION (no per-level
  data beyond 1 Nm): the increment is split between C0-C1 and C1-C2 in proportion to their
  Panjabi compliance beyond the neutral zone (rotation between the innermost and outermost
  loading points, :func:`upper_cervical_shares`). Lateral bending and axial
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
- Nightingale 2007 at C4-C5 and C6-C7 (to 3.5 Nm) is met with linear discs: the posterior bony
  contacts (data/bony_contacts.csv, derivation/bony_contacts.py) engage only beyond the
  largest measured extension, so the lower levels' response to 3.5 Nm is that of the disc,
  ligaments and facets fitted above; :func:`nightingale_check` measures it.

Residual: model rotation minus measured rotation [deg] at the measured moments (model curve
interpolated between static load steps).
"""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from spine_model.calibration.common import multistart_log_fit
from spine_model.cases.segment import DIRECTION_AXIS, flexibility_curve
from spine_model.mbs.simulate import SimulationError
from spine_model.model.parameters import ARTICULATION_LEVELS, DIRECTIONS, Parameter, ResolvedModel, resolve_model

REFERENCE = "reference_data/panjabi2001_cervical_flexibility/flexibility.csv"
NIGHTINGALE = "reference_data/nightingale2007_cervical_flexibility/flexibility.csv"
# Nightingale 2007 segment -> model flexibility unit (cases.flexibility_curve): O-C2 is C0, C1, C2
NIGHTINGALE_UNITS = {"O-C2": "C0-C2", "C4-C5": "C4-C5", "C6-C7": "C6-C7"}
NIGHTINGALE_SIDES = {"flexion": 1.0, "extension": -1.0}
NIGHTINGALE_LOAD_STEPS_FACTOR = 3  # 3.5 Nm curves: 3x the +-1 Nm load steps (~0.1 Nm resolution)
UPPER_INCREMENT_BOUNDS_DEG = (0.1, 30.0)  # O-C2 rotation from the outermost Panjabi node to 3.5 Nm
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


def load_nightingale(path: Path) -> pd.DataFrame:
    """Nightingale 2007 steps (reference_data/nightingale2007_cervical_flexibility), checked."""
    table = pd.read_csv(path)
    expected = {"segment", "direction", "step", "moment_Nm", "mean_rotation_deg", "lower_rotation_deg",
                "upper_rotation_deg", "sd_deg"}
    missing = expected - set(table.columns)
    if missing:
        raise ValueError(f"{path}: missing columns {sorted(missing)}")
    unknown = set(table["segment"]) - set(NIGHTINGALE_UNITS) | set(table["direction"]) - set(NIGHTINGALE_SIDES)
    if unknown:
        raise ValueError(f"{path}: unknown segment / direction {sorted(unknown)}; expected "
                         f"{sorted(NIGHTINGALE_UNITS)} and {sorted(NIGHTINGALE_SIDES)}")
    return table


def upper_cervical_shares(reference: pd.DataFrame) -> dict[str, dict[str, float]]:
    """ASSUMPTION behind the O-C2 split: {side: {level: share}} of C0-C1 and C1-C2 (sum 1), each
    level's Panjabi flexion / extension compliance beyond the neutral zone, i.e. the rotation
    between its innermost and outermost loading points of that side (about 0.33 and 1 Nm)."""
    shares = {}
    for side, sign in NIGHTINGALE_SIDES.items():
        compliance = {}
        for level in ARTICULATION_LEVELS:
            data = reference[(reference["level"] == level) & (reference["direction"] == "flexion_extension")
                             & (np.sign(reference["moment_Nm"]) == sign)]
            ordered = data.sort_values("moment_Nm", key=np.abs)["rotation_deg"].to_numpy()
            compliance[level] = abs(ordered[-1] - ordered[0])
        total = sum(compliance.values())
        if total <= 0.0:
            raise ValueError(f"{REFERENCE}: C0-C1 and C1-C2 {side} loading points show no compliance")
        shares[side] = {level: float(value / total) for level, value in compliance.items()}
    return shares


def articulation_nodes(reference: pd.DataFrame, upper_fit: dict[str, float] | None = None,
                       nightingale_moment: float = 3.5) -> pd.DataFrame:
    """Moment-angle nodes (project signs, rad) for C0-C1 and C1-C2 from the loading branches
    (lateral bending and axial rotation made symmetric, see the module text).

    ``upper_fit`` {side: O-C2 increment [rad]} (:func:`fit_upper_flexion_extension`): on that side
    of the flexion / extension law a node at ``nightingale_moment`` [Nm] is added, beyond the
    outermost Panjabi node by the level's share of the increment; {side: [(moment, increment)]}
    (:func:`nightingale_increments`) adds one such node per pair. Without it the law is Panjabi's loading branch, extrapolated linearly."""
    upper_fit = upper_fit or {}
    shares = upper_cervical_shares(reference) if upper_fit else {}
    rows = []
    for level in ARTICULATION_LEVELS:
        for direction in DIRECTIONS:
            axis, panjabi_sign = DIRECTION_AXIS[direction]
            data = reference[(reference["level"] == level) & (reference["direction"] == direction)]
            angles = np.radians(panjabi_sign * data["rotation_deg"].to_numpy())
            moments = panjabi_sign * data["moment_Nm"].to_numpy()
            source = f"Panjabi 2001 {direction} loading branch ({REFERENCE}); origin added"
            if direction == "flexion_extension" and upper_fit:
                angles, moments = angles.copy(), moments.copy()
                notes = []
                for side, increment in upper_fit.items():
                    sign = NIGHTINGALE_SIDES[side]
                    on_side = np.sign(moments) == sign
                    outermost = angles[on_side][np.argmax(np.abs(moments[on_side]))]
                    share = shares[side][level]
                    if np.ndim(increment) == 0:  # fitted: one node at the largest Nightingale moment
                        steps = [(nightingale_moment, float(increment))]
                        notes.append(f"{side}: node at {sign * nightingale_moment:g} Nm "
                                     f"{share:.3f} x {np.degrees(increment):.3g} deg beyond the outermost")
                    else:  # identified: a node per Nightingale step beyond 1 Nm
                        steps = [(float(m), float(a)) for m, a in increment]
                        notes.append(f"{side}: nodes at {sign * steps[0][0]:g} ... {sign * steps[-1][0]:g} Nm, "
                                     f"{share:.3f} x Nightingale's O-C2 mean increments from 1 Nm "
                                     f"({np.degrees(steps[0][1]):.3g} ... {np.degrees(steps[-1][1]):.3g} deg) "
                                     "beyond the outermost (the data sets conflict at 1 Nm)")
                    for moment, step_increment in steps:
                        angles = np.append(angles, outermost + sign * share * step_increment)
                        moments = np.append(moments, sign * moment)
                source = (f"Panjabi 2001 {direction} loading branch ({REFERENCE}), origin added; joint fit with "
                          f"Nightingale 2007 O-C2 ({NIGHTINGALE}): " + "; ".join(notes))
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


def _with_nodes(model: ResolvedModel, nodes: pd.DataFrame) -> ResolvedModel:
    updated = copy.copy(model)
    updated.articulation_nodes = nodes
    return updated


def nightingale_targets(nightingale: pd.DataFrame, segment: str, side: str) -> pd.DataFrame:
    """The loaded steps (0.5 ... 3.5 Nm) of one Nightingale segment and side."""
    data = nightingale[(nightingale["segment"] == segment) & (nightingale["direction"] == side)
                       & (nightingale["step"] > 0)].sort_values("step")
    if data.empty:
        raise ValueError(f"{NIGHTINGALE}: no {segment} {side} steps")
    return data


CONFLICT_MOMENT = 1.0  # [Nm] the moment at which Panjabi 2001 and Nightingale 2007 are compared for O-C2


def panjabi_oc2_rotation(reference: pd.DataFrame, side: str) -> float:
    """Panjabi 2001 C0-C1 + C1-C2 flexion / extension rotation [deg] at its outermost loading point
    of ``side`` (about 1 Nm): the O-C2 rotation the joint law keeps at 1 Nm."""
    sign = NIGHTINGALE_SIDES[side]
    total = 0.0
    for level in ARTICULATION_LEVELS:
        data = reference[(reference["level"] == level) & (reference["direction"] == "flexion_extension")
                         & (np.sign(reference["moment_Nm"]) == sign)]
        total += float(data.loc[data["moment_Nm"].abs().idxmax(), "rotation_deg"])
    return total


def nightingale_conflicts(reference: pd.DataFrame, nightingale: pd.DataFrame) -> dict[str, bool]:
    """{side: True where Panjabi's O-C2 rotation at 1 Nm lies outside Nightingale's O-C2 mean +- 1 SD
    at 1 Nm}: there no law through Panjabi's points can meet Nightingale's absolute rotations."""
    conflicts = {}
    for side, sign in NIGHTINGALE_SIDES.items():
        targets = nightingale_targets(nightingale, "O-C2", side)
        at_1Nm = targets.loc[(targets["moment_Nm"] - sign * CONFLICT_MOMENT).abs().idxmin()]
        panjabi = panjabi_oc2_rotation(reference, side)
        conflicts[side] = not (at_1Nm["lower_rotation_deg"] <= panjabi <= at_1Nm["upper_rotation_deg"])
    return conflicts


def nightingale_increments(nightingale: pd.DataFrame, side: str) -> list[tuple[float, float]]:
    """[(|moment| [Nm], O-C2 rotation increment [rad])] of Nightingale 2007's mean O-C2 curve from
    its 1 Nm step to each step beyond it (1.5 ... 3.5 Nm), as magnitudes."""
    sign = NIGHTINGALE_SIDES[side]
    targets = nightingale_targets(nightingale, "O-C2", side)
    origin = targets.loc[(targets["moment_Nm"] - sign * CONFLICT_MOMENT).abs().idxmin()]
    beyond = targets[targets["moment_Nm"].abs() > CONFLICT_MOMENT + 1e-9]
    increments = [(float(abs(row["moment_Nm"])), float(np.radians(abs(row["mean_rotation_deg"] - origin["mean_rotation_deg"]))))
                  for _, row in beyond.iterrows()]
    if any(b[1] <= a[1] for a, b in zip(increments[:-1], increments[1:])) or increments[0][1] <= 0.0:
        raise ValueError(f"{NIGHTINGALE}: the O-C2 {side} mean rotation must grow with the moment beyond 1 Nm")
    return increments


def fit_upper_flexion_extension(model: ResolvedModel, reference: pd.DataFrame, nightingale: pd.DataFrame,
                                load_steps: int, panjabi_band_deg: float) -> dict[str, float]:
    """Joint least-squares fit of the C0-C1 / C1-C2 flexion-extension laws to Panjabi 2001 (+-1 Nm,
    per level) and Nightingale 2007 (O-C2 to 3.5 Nm); see the module text. Residuals are in units of
    each dataset's acceptance band (Panjabi: ``panjabi_band_deg``; Nightingale: the SD of the step),
    so neither dataset wins by its number of points or its unit. On a side where the two conflict
    at 1 Nm (:func:`nightingale_conflicts`) nothing is fitted: Nightingale's increments beyond 1 Nm
    are taken as they are (:func:`nightingale_increments`). Returns {side: increment [rad]} (a fitted
    side) or {side: [(moment [Nm], increment [rad]), ...]} (an identified side)."""
    fitted: dict[str, float] = {}
    conflicts = nightingale_conflicts(reference, nightingale)
    for side, sign in NIGHTINGALE_SIDES.items():
        if conflicts[side]:
            fitted[side] = nightingale_increments(nightingale, side)
            continue
        targets = nightingale_targets(nightingale, "O-C2", side)
        peak = float(targets["moment_Nm"].abs().max())
        panjabi = {level: reference[(reference["level"] == level) & (reference["direction"] == "flexion_extension")
                                    & (np.sign(reference["moment_Nm"]) == sign)] for level in ARTICULATION_LEVELS}

        def residual(x):
            trial_fit = {**fitted, side: float(np.radians(np.exp(x[0])))}
            trial = _with_nodes(model, articulation_nodes(reference, trial_fit, peak))
            try:
                parts = [(model_rotations(trial, level, "flexion_extension", data["moment_Nm"].to_numpy(), load_steps)
                          - data["rotation_deg"].to_numpy()) / panjabi_band_deg for level, data in panjabi.items()]
                oc2 = model_rotations(trial, NIGHTINGALE_UNITS["O-C2"], "flexion_extension",
                                      targets["moment_Nm"].to_numpy(), load_steps * NIGHTINGALE_LOAD_STEPS_FACTOR)
                parts.append((oc2 - targets["mean_rotation_deg"].to_numpy()) / targets["sd_deg"].to_numpy())
            except SimulationError:
                return np.full(sum(len(d) for d in panjabi.values()) + len(targets), 1e3)
            return np.concatenate(parts)

        lower, upper = np.log(UPPER_INCREMENT_BOUNDS_DEG)
        solution = None
        for start_increment in (2.0, 8.0):  # stiff and soft continuation beyond the Panjabi range
            trial = least_squares(residual, np.array([np.log(start_increment)]), bounds=(lower, upper),
                                  diff_step=1e-3, xtol=1e-6, ftol=1e-8, max_nfev=60)
            if solution is None or trial.cost < solution.cost:
                solution = trial
        fitted[side] = float(f"{np.radians(np.exp(solution.x[0])):.6g}")
    # the accepted laws must solve cleanly (raises SimulationError otherwise)
    accepted = _with_nodes(model, articulation_nodes(reference, fitted))
    model_rotations(accepted, NIGHTINGALE_UNITS["O-C2"], "flexion_extension", np.array([3.5, -3.5]),
                    load_steps * NIGHTINGALE_LOAD_STEPS_FACTOR)
    return fitted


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
        lower = np.array([model.parameters[n].min for n in names])
        upper = np.array([model.parameters[n].max for n in names])

        def errors(values):
            trial = model.with_values({**fitted, **dict(zip(names, values))})
            return model_rotations(trial, level, direction, moments, load_steps) - measured

        starts = ([[slack if n.endswith("slack") else model.value(n) for n in names] for slack in SLACK_STARTS]
                  if len(names) > 1 else [[model.value(n) for n in names]])
        values = multistart_log_fit(errors, starts, lower, upper, len(measured))
        fitted.update(dict(zip(names, values)))
        # the accepted values must solve cleanly (raises SimulationError otherwise)
        model_rotations(model.with_values(fitted), level, direction, moments, load_steps)
    return fitted


def calibrate(reference_path: Path, load_steps: int = 12, base_model: ResolvedModel | None = None,
              articulation_nodes_path: Path | None = None, nightingale_path: Path | None = None,
              panjabi_band_deg: float = 1.5) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run the whole calibration; returns (calibrated parameter table, articulation nodes).

    ``nightingale_path``: Nightingale 2007 (:data:`NIGHTINGALE`); None = Panjabi 2001 only (the
    upper cervical laws are then the Panjabi loading branches extrapolated linearly)."""
    reference = load_reference(reference_path)
    model = base_model if base_model is not None else resolve_model()
    model.articulation_nodes = articulation_nodes(reference)
    if nightingale_path is not None:
        upper_fit = fit_upper_flexion_extension(model, reference, load_nightingale(nightingale_path),
                                                load_steps, panjabi_band_deg)
        model.articulation_nodes = articulation_nodes(reference, upper_fit)
    nodes = model.articulation_nodes
    rows = []
    for level in CALIBRATED_LEVELS:
        fitted = fit_level(model, reference, level, load_steps)
        model = model.with_values(fitted)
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


def nightingale_check(model: ResolvedModel, nightingale_path: Path, load_steps: int = 12) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Model vs Nightingale 2007 at every 0.5 Nm step; returns (points, errors per segment / side).

    errors: rotation at the largest moment (3.5 Nm) against mean +-1 SD, and the RMS error over the
    loaded steps against the mean SD over those steps."""
    nightingale = load_nightingale(nightingale_path)
    points, errors = [], []
    for segment, unit in NIGHTINGALE_UNITS.items():
        for side in NIGHTINGALE_SIDES:
            targets = nightingale_targets(nightingale, segment, side)
            moments = targets["moment_Nm"].to_numpy()
            model_values = model_rotations(model, unit, "flexion_extension", moments,
                                           load_steps * NIGHTINGALE_LOAD_STEPS_FACTOR)
            for (_, target), value in zip(targets.iterrows(), model_values):
                points.append({"segment": segment, "direction": side, "moment_Nm": target["moment_Nm"],
                               "model_rotation_deg": value, "mean_rotation_deg": target["mean_rotation_deg"],
                               "lower_rotation_deg": target["lower_rotation_deg"],
                               "upper_rotation_deg": target["upper_rotation_deg"]})
            end = targets.iloc[-1]
            errors.append({"segment": segment, "direction": side, "moment_Nm": end["moment_Nm"],
                           "model_rotation_deg": model_values[-1], "mean_rotation_deg": end["mean_rotation_deg"],
                           "lower_rotation_deg": end["lower_rotation_deg"], "upper_rotation_deg": end["upper_rotation_deg"],
                           "error_deg": model_values[-1] - end["mean_rotation_deg"], "sd_deg": end["sd_deg"],
                           "rms_error_deg": float(np.sqrt(np.mean((model_values - targets["mean_rotation_deg"]) ** 2))),
                           "mean_sd_deg": float(targets["sd_deg"].mean())})
    return pd.DataFrame(points), pd.DataFrame(errors)


def beyond_neutral_zone_curves(model: ResolvedModel, load_steps: int = 12) -> pd.DataFrame:
    """Model flexion / extension curves to +-3.5 Nm of the Nightingale 2007 units (segment, moment_Nm,
    rotation_deg; O-C2 = the model's C0-C2), for the calibration figure."""
    frames = []
    for segment, unit in NIGHTINGALE_UNITS.items():
        curve = flexibility_curve(model, unit, "flexion_extension", 3.5, load_steps * NIGHTINGALE_LOAD_STEPS_FACTOR)
        frames.append(pd.concat([pd.DataFrame({"moment_Nm": [0.0], "rotation_deg": [0.0]}),
                                 curve[["moment_Nm", "rotation_deg"]]]).assign(segment=segment))
    return pd.concat(frames, ignore_index=True).sort_values(["segment", "moment_Nm"], kind="stable")


def panjabi_sagittal_points(reference: pd.DataFrame) -> pd.DataFrame:
    """Panjabi 2001 flexion-extension loading points per Nightingale segment (segment, moment_Nm,
    rotation_deg): C4-C5 and C6-C7 as measured; O-C2 the sum of C0-C1 and C1-C2 at C0-C1's moments
    (C1-C2 interpolated on its branch of the same sign), for comparison with Nightingale's O-C2."""
    fe = reference[reference["direction"] == "flexion_extension"]
    rows = []
    for segment in NIGHTINGALE_UNITS:
        if segment != "O-C2":
            for _, r in fe[fe["level"] == segment].iterrows():
                rows.append({"segment": segment, "moment_Nm": r["moment_Nm"], "rotation_deg": r["rotation_deg"]})
            continue
        upper, lower = (fe[fe["level"] == level] for level in ARTICULATION_LEVELS)
        for _, r in upper.iterrows():
            branch = lower[np.sign(lower["moment_Nm"]) == np.sign(r["moment_Nm"])].sort_values("moment_Nm")
            rotation = r["rotation_deg"] + np.interp(r["moment_Nm"], branch["moment_Nm"], branch["rotation_deg"])
            rows.append({"segment": segment, "moment_Nm": r["moment_Nm"], "rotation_deg": rotation})
    return pd.DataFrame(rows)
