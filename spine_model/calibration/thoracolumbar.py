"""Calibration of the thoracolumbar discs (T1-T2 ... L5-S1) to the segment data in shared/.

Every thoracolumbar level is a 6-DOF linear viscoelastic disc bushing plus, at T1-T2 ... L4-L5, the
ligaments ALL, PLL, LF, ISL, SSL with the cervical laws (definition.ligament_kinds; ASSUMPTION
ligament.thoracolumbar.* in parameters.csv) and, at T2-T3 ... L4-L5, the facet contacts
(definition.has_facets; gap facet.thoracolumbar.gap). The fit has two stages:

1. the *segment* law: one linear stiffness per level and direction, least squares through the
   origin (closed form: compliance c = sum(M_i theta_i) / sum(M_i^2), k = 1 / c), written as
   ``segment.<level>.k_*``. It is the target where a direction has no data (below) and the base of
   the rib-cage stiffness (definition.thoracolumbar_disc_stiffness);
2. the *disc* stiffness ``disc.<level>.k_*`` with the ligaments and facets in place: a bounded 1-D
   least-squares fit (scipy minimize_scalar on log k) of the RMS rotation error of the 2-body static model (lower
   vertebra fixed, rib cage off, pure moment about the disc-frame axis; :func:`segment_rotations`)
   against the data points, i.e. against exactly what :func:`error_table` reports. Where the
   ligaments and facets alone are already stiffer than the data the disc ends at its lower bound
   (said in the row's source).

Data per level and direction (reference_data/, see each provenance.yaml):
- L1-L2 ... L5-S1 flexion/extension (one k for both branches), lateral bending, axial rotation:
  Yamamoto 1989, pure moments 2.5 ... 10 Nm (the curves stiffen);
- T1-T2 ... T11-T12 axial rotation: Wilke 2017 loading curves to about 7.5 Nm (points with
  M >= 0.05 Nm; the neutral zone near 0 Nm excluded as in the cervical calibration);
- T1-T2 ... T11-T12 flexion/extension and lateral bending: the full range of motion at +-7.5 Nm of
  the Wilke 2017 abstract (reference_data/wilke2017_thoracic_rom_abstract: a value at T1-T2
  flexion/extension, bands over groups of levels elsewhere). The disc is fitted so that the model's
  full range (rotation at +7.5 Nm minus that at -7.5 Nm) equals the band midpoint (:func:`rom_targets`);
  how the range divides into the two directions is left to the model's ligaments and facets. The
  linear segment law of these directions takes half the range each way (symmetric split, ASSUMPTION
  stated in the dataset's provenance);
- T1-T2 ... T11-T12 axial stiffness: Panjabi 1976 displacement at 160 N in tension and in
  compression; the disc k_axial minimises the squared errors of both (the ligaments act in tension).
ASSUMPTIONS (no data): T12-L1 (in no data set): segment = geometric mean of T11-T12 and L1-L2, disc fitted to it as above;
lumbar axial stiffness (T12-L1 ... L5-S1) = 5 x the median secant compression stiffness of the
Demetropoulos 1998 whole lumbar spines T12-L5 (5 equal levels in series; L5-S1 not in the
specimens, same value), taken as the disc's (the ligaments are slack in compression).
Lumbar / thoracic shear: parameter disc.thoracolumbar.shear_fraction (parameters.csv).
The fitted thoracic stiffnesses are those of single segments with their costovertebral joints
(Wilke 2017) but without the closed rib cage (sternum, costal cartilages); that is added in the
whole-spine model by thoracic.rib_cage_factor (builder, RIB_CAGE_LEVELS; ASSUMPTION, parameters.csv).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model.cases.segment import static_load_response
from spine_model.model.definition import disc_frame
from spine_model import REPO
from spine_model.calibration.common import multistart_log_fit
from spine_model.calibration.cervical import SLACK_STARTS
from spine_model.model.parameters import (DATA_DIR, THORACIC_LEVELS, THORACOLUMBAR_CALIBRATED, THORACOLUMBAR_LEVELS,
                                          Parameter, ResolvedModel)
from spine_model.mbs.simulate import relative_rotations

YAMAMOTO = "reference_data/yamamoto1989_lumbar_flexibility/flexibility.csv"
WILKE = "reference_data/wilke2017_thoracic_axial_rotation/loading_curves.csv"
WILKE_ROM = "reference_data/wilke2017_thoracic_rom_abstract/ranges.csv"
WILKE_ROM_DIRECTIONS = ("flexion_extension", "lateral_bending")  # fitted to the abstract's ranges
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
SLACK_RANGE = (1.0e-5, 6.0e-3)  # [m] as the cervical ligament slacks
# lumbar levels with ligaments and flexion/extension data: slacks fitted (others: ligament.thoracolumbar.slack)
SLACK_FIT_LEVELS = ["L1-L2", "L2-L3", "L3-L4", "L4-L5"]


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


def rom_targets(repo: Path = REPO) -> pd.DataFrame:
    """Thoracic full ranges of motion the flexion/extension and lateral-bending fits aim at: level,
    direction, moment_Nm, band_low_deg, band_high_deg, target_deg (band midpoint: a band covers a
    group of levels, so its middle is the one value it gives a level), stated_as, source."""
    path = repo / WILKE_ROM
    table = pd.read_csv(path)
    needed = {"level", "direction", "moment_Nm", "stated_as", "band_low_deg", "band_high_deg"}
    missing = needed - set(table.columns)
    if missing:
        raise ValueError(f"{path}: missing columns {sorted(missing)} (expected {sorted(needed)})")
    table = table[table["direction"].isin(WILKE_ROM_DIRECTIONS)].copy()
    got = set(zip(table["level"], table["direction"]))
    wanted = {(level, d) for level in THORACIC_LEVELS for d in WILKE_ROM_DIRECTIONS}
    if got != wanted or len(table) != len(wanted):
        raise ValueError(f"{path}: expected one row per level {THORACIC_LEVELS} and direction "
                         f"{list(WILKE_ROM_DIRECTIONS)}; missing {sorted(wanted - got)}")
    bad = table[~(table["band_low_deg"] <= table["band_high_deg"]) | ~(table["band_low_deg"] > 0)
                | ~(table["moment_Nm"] > 0)]
    if len(bad):
        raise ValueError(f"{path}: band_low_deg must be > 0 and <= band_high_deg and moment_Nm > 0; "
                         f"rows {bad[['level', 'direction']].values.tolist()}")
    table["target_deg"] = 0.5 * (table["band_low_deg"] + table["band_high_deg"])
    table["source"] = WILKE_ROM
    return table[["level", "direction", "moment_Nm", "band_low_deg", "band_high_deg", "target_deg",
                  "stated_as", "source"]].reset_index(drop=True)


def _rom_target(targets: pd.DataFrame, level: str, direction: str) -> pd.Series:
    return targets[(targets["level"] == level) & (targets["direction"] == direction)].iloc[0]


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


def segment_fit(repo: Path = REPO) -> tuple[dict[tuple[str, str], float], dict[tuple[str, str], str]]:
    """Linear whole-segment rotational stiffness [Nm/rad] and its source per (level, direction)."""
    data = rotation_data(repo)
    fitted: dict[tuple[str, str], float] = {}
    sources: dict[tuple[str, str], str] = {}
    for (level, direction), group in data.groupby(["level", "direction"]):
        compliance = fit_compliance(group["moment_Nm"], group["rotation_deg"])
        fitted[(level, direction)] = 1.0 / compliance
        residual = np.degrees(group["moment_Nm"].to_numpy() * compliance) - group["rotation_deg"].to_numpy()
        largest = np.argmax(np.abs(group["moment_Nm"].to_numpy()))
        sources[(level, direction)] = (
            f"calibrated: least-squares linear segment fit to {group['source'].iloc[0]} {level} {direction} "
            f"({len(group)} points, |M| {np.abs(group['moment_Nm']).min():.2f}-{np.abs(group['moment_Nm']).max():.2f} Nm); "
            f"RMS error of this linear law {np.sqrt(np.mean(residual ** 2)):.2f} deg, at the largest moment "
            f"{residual[largest]:+.2f} deg")
    targets = rom_targets(repo)
    for level in THORACIC_LEVELS:
        for direction in WILKE_ROM_DIRECTIONS:
            target = _rom_target(targets, level, direction)
            # the linear law that gives the target range with half of it in each direction
            fitted[(level, direction)] = 2.0 * target["moment_Nm"] / math.radians(target["target_deg"])
            sources[(level, direction)] = (
                f"calibrated: linear segment law through the full range of motion at +-{target['moment_Nm']:g} Nm of "
                f"{WILKE_ROM} {level} {direction} (band midpoint {target['target_deg']:g} deg of the band "
                f"{target['band_low_deg']:g}-{target['band_high_deg']:g} deg; exact by construction, fit error 0 deg), "
                "with half the range in each direction (ASSUMPTION: symmetric split, see the dataset's provenance)")
    for direction in ROTATION_PARAMETER:
        fitted[("T12-L1", direction)] = math.sqrt(fitted[("T11-T12", direction)] * fitted[("L1-L2", direction)])
        sources[("T12-L1", direction)] = ("ASSUMPTION: T12-L1 is in no data set in shared/: geometric mean of the "
                                          f"T11-T12 and L1-L2 {direction} segment values")
    return fitted, sources


def _model_with(model: ResolvedModel, values: dict[str, tuple[float, str, tuple[float, float]]]) -> ResolvedModel:
    """A copy of ``model`` whose parameters ``name: (value, unit, (min, max))`` are set (added if new)."""
    return model.with_values({name: Parameter(name, float(value), unit, low, high, "thoracolumbar calibration (in progress)")
                              for name, (value, unit, (low, high)) in values.items()})


def fit_targets(level: str, direction: str, data: pd.DataFrame,
                segment: dict[tuple[str, str], float]) -> tuple[np.ndarray, np.ndarray, str]:
    """(moments [Nm], rotations [deg], kind) the disc fit must reproduce: the data points, or, for a
    direction without data (T12-L1), the assumed linear segment law at the moments of the level's
    axial-rotation data if any, else of L1-L2 (both signs for flexion/extension). The thoracic
    flexion/extension and lateral bending are fitted to their range instead (:func:`_fit_range`)."""
    rows = data[(data["level"] == level) & (data["direction"] == direction)]
    if len(rows):
        return rows["moment_Nm"].to_numpy(float), rows["rotation_deg"].to_numpy(float), "data"
    template = data[(data["level"] == level) & (data["direction"] == "axial_rotation")]
    if not len(template):
        template = data[(data["level"] == "L1-L2") & (data["direction"] == direction)]
    moments = np.abs(template["moment_Nm"].to_numpy(float))
    if direction == "flexion_extension":
        moments = np.concatenate([moments, -moments])
    return moments, np.degrees(moments / segment[(level, direction)]), "assumed"


def rotation_errors(model: ResolvedModel, level: str, direction: str, moments: np.ndarray,
                    measured_deg: np.ndarray) -> np.ndarray:
    """Model minus measured rotation [deg] at each moment (static solves to the largest moment of
    each sign, interpolated along the load steps)."""
    model_values = np.zeros_like(measured_deg)
    for sign in (+1.0, -1.0):
        mask = np.sign(moments) == sign
        if not mask.any():
            continue
        steps_m, steps_r = segment_rotations(model, level, direction, sign * np.abs(moments[mask]).max())
        order = np.argsort(steps_m)
        model_values[mask] = np.interp(moments[mask], steps_m[order], steps_r[order])
    return model_values - measured_deg


def _fit_log_stiffness(objective, bounds: tuple[float, float]) -> float:
    from scipy.optimize import minimize_scalar
    result = minimize_scalar(objective, bounds=(math.log(bounds[0]), math.log(bounds[1])), method="bounded",
                             options={"xatol": 1e-5})
    return float(math.exp(result.x))


def _fit_flexion_with_slack(base: ResolvedModel, current: dict, level: str, data: pd.DataFrame) -> list[dict]:
    """Lumbar flexion/extension: disc k_flexion, the posterior-ligament slack and the ALL slack of the
    level fitted together (bounded least squares, several slack starts; the cervical method of
    spine_model.calibration.cervical) to the Yamamoto 1989 points of both branches. The data have a wide
    neutral zone (about 5-7 deg at 2.5 Nm, then stiffening), which a linear disc with ligaments that
    engage after a slack follows; flexion and extension are resisted by different ligaments, so the
    two slacks are identifiable from the two branches. ``current`` is updated in place."""
    rows_data = data[(data["level"] == level) & (data["direction"] == "flexion_extension")]
    moments, measured = rows_data["moment_Nm"].to_numpy(float), rows_data["rotation_deg"].to_numpy(float)
    names = [f"disc.{level}.k_flexion", f"ligament.{level}.slack", f"ligament.{level}.all_slack"]
    units = ["Nm/rad", "m", "m"]
    ranges = [K_ROTATION_RANGE, SLACK_RANGE, SLACK_RANGE]
    lower, upper = np.array([r[0] for r in ranges]), np.array([r[1] for r in ranges])

    def trial_model(values):
        return _model_with(base, {**current, **{n: (v, u, r) for n, v, u, r in zip(names, values, units, ranges)}})

    def errors(values):
        return rotation_errors(trial_model(values), level, "flexion_extension", moments, measured)

    fit = multistart_log_fit(errors, [[current[names[0]][0], slack, slack] for slack in SLACK_STARTS], lower, upper,
                             len(measured))
    values = [float(f"{v:.6g}") for v in fit]
    rms = float(np.sqrt(np.mean(errors(np.array(values)) ** 2)))
    rows = []
    for name, value, unit, (low, high) in zip(names, values, units, ranges):
        current[name] = (value, unit, (low, high))
        rows.append({"name": name, "value": value, "unit": unit, "min": low, "max": high,
                     "source": (f"calibrated: {name.split('.')[-1]} fitted together with "
                                f"{', '.join(n.split('.')[-1] for n in names if n != name)} (bounded least squares on "
                                f"the 2-body static model with the ligaments and facets, lower fixed, starts {SLACK_STARTS} m) to "
                                f"{YAMAMOTO} {level} flexion_extension ({len(moments)} points); RMS error {rms:.2f} deg")})
    return rows


def rotation_range(model: ResolvedModel, level: str, direction: str, moment_Nm: float) -> tuple[float, float, float]:
    """(rotation at +moment, rotation at -moment, full range = their difference) [deg] of the 2-body
    static model about the disc-frame axis of ``direction``."""
    positive = float(segment_rotations(model, level, direction, abs(moment_Nm))[1][-1])
    negative = float(segment_rotations(model, level, direction, -abs(moment_Nm))[1][-1])
    return positive, negative, positive - negative


def _fit_range(base: ResolvedModel, current: dict, level: str, direction: str, target: pd.Series) -> dict:
    """Thoracic flexion/extension or lateral bending: the disc stiffness whose segment (disc +
    ligaments + facets, 2-body static) has the target full range at +-moment (bounded 1-D least
    squares on log k). ``current`` is updated in place; returns the table row."""
    name = f"disc.{level}.{ROTATION_PARAMETER[direction]}"

    def objective(log_k):
        trial = _model_with(base, {**current, name: (math.exp(log_k), "Nm/rad", K_ROTATION_RANGE)})
        return (rotation_range(trial, level, direction, target["moment_Nm"])[2] - target["target_deg"]) ** 2

    k = float(f"{_fit_log_stiffness(objective, K_ROTATION_RANGE):.6g}")
    current[name] = (k, "Nm/rad", K_ROTATION_RANGE)
    positive, negative, full = rotation_range(_model_with(base, current), level, direction, target["moment_Nm"])
    bound = ""
    if k <= 1.001 * K_ROTATION_RANGE[0]:
        bound = " The disc is at its lower bound: the ligaments and facets alone are stiffer than the target."
    elif k >= 0.999 * K_ROTATION_RANGE[1]:
        bound = " The disc is at its upper bound."
    return {"name": name, "value": k, "unit": "Nm/rad", "min": K_ROTATION_RANGE[0], "max": K_ROTATION_RANGE[1],
            "source": (f"calibrated: disc stiffness with the level's ligaments and facets (if any) in place (bounded 1-D "
                       f"least squares on the 2-body static model, lower fixed, rib cage off) to the full range of motion "
                       f"at +-{target['moment_Nm']:g} Nm of {WILKE_ROM} {level} {direction}: target = band midpoint "
                       f"{target['target_deg']:g} deg (band {target['band_low_deg']:g}-{target['band_high_deg']:g} deg); "
                       f"model range {full:.2f} deg ({positive:+.2f} / {negative:+.2f} deg at +/-{target['moment_Nm']:g} Nm), "
                       f"RMS error {abs(full - target['target_deg']):.2f} deg.{bound}")}


def fit_thoracolumbar(repo: Path = REPO, model: ResolvedModel | None = None) -> pd.DataFrame:
    """The calibrated parameter rows (name, value, unit, min, max, source) of every thoracolumbar level:
    segment.<level>.k_* (linear segment laws) and disc.<level>.k_* (fitted with the ligaments and facets)."""
    from spine_model.model.parameters import resolve_model
    data = rotation_data(repo)
    rom = rom_targets(repo)
    segment, segment_sources = segment_fit(repo)
    base = model if model is not None else resolve_model()
    panjabi = pd.read_csv(repo / PANJABI)
    lumbar_k = lumbar_axial_stiffness(repo)
    rows = []
    for level in THORACOLUMBAR_LEVELS:
        # start from the segment values: the disc fits of one direction barely see the others
        current = {f"disc.{level}.{p}": (segment[(level, d)], "Nm/rad", K_ROTATION_RANGE)
                   for d, p in ROTATION_PARAMETER.items()}
        current[f"disc.{level}.k_axial"] = (lumbar_k, "N/m", K_AXIAL_RANGE)
        for direction, parameter in ROTATION_PARAMETER.items():
            rows.append({"name": f"segment.{level}.{parameter}", "value": float(f"{segment[(level, direction)]:.6g}"),
                         "unit": "Nm/rad", "min": K_ROTATION_RANGE[0], "max": K_ROTATION_RANGE[1],
                         "source": segment_sources[(level, direction)]})
        if level in THORACIC_LEVELS:
            values = panjabi[panjabi["level"] == level].set_index("load")["displacement_at_160N_mm"]

            def axial_objective(log_k, values=values):
                trial = _model_with(base, {**current, f"disc.{level}.k_axial": (math.exp(log_k), "N/m", K_AXIAL_RANGE)})
                tension = segment_axial_displacement(trial, level, PANJABI_FORCE) - values["tension"]
                compression = -segment_axial_displacement(trial, level, -PANJABI_FORCE) - values["compression"]
                return tension ** 2 + compression ** 2

            k_axial = float(f"{_fit_log_stiffness(axial_objective, K_AXIAL_RANGE):.6g}")
            error = math.sqrt(axial_objective(math.log(k_axial)) / 2)
            axial_source = (f"calibrated: {PANJABI} {level}: disc stiffness minimising the squared errors of the model "
                            f"(disc + ligaments, 2-body static) displacement at 160 N in tension ({values['tension']:.4f} mm) "
                            f"and compression ({values['compression']:.4f} mm); RMS error {error:.4f} mm "
                            "(see calibration_thoracolumbar.error_table)")
        else:
            k_axial = float(f"{lumbar_k:.6g}")
            axial_source = (f"ASSUMPTION from data: {DEMETROPOULOS}: {DEMETROPOULOS_LEVELS} x the median secant compression "
                            "stiffness (force / displacement at peak force) of the 9 whole lumbar spines T12-L5, i.e. "
                            "equal levels in series (L5-S1 not in the specimens: same value), taken as the disc's (the "
                            "ligaments are slack in compression); tension is about 5x softer")
        current[f"disc.{level}.k_axial"] = (k_axial, "N/m", K_AXIAL_RANGE)
        if level in SLACK_FIT_LEVELS:
            rows.extend(_fit_flexion_with_slack(base, current, level, data))
        for direction, parameter in ROTATION_PARAMETER.items():
            name = f"disc.{level}.{parameter}"
            if name in {row["name"] for row in rows}:
                continue
            if level in THORACIC_LEVELS and direction in WILKE_ROM_DIRECTIONS:
                rows.append(_fit_range(base, current, level, direction, _rom_target(rom, level, direction)))
                continue
            moments, rotations, kind = fit_targets(level, direction, data, segment)

            def objective(log_k, name=name, direction=direction, moments=moments, rotations=rotations):
                trial = _model_with(base, {**current, name: (math.exp(log_k), "Nm/rad", K_ROTATION_RANGE)})
                return float(np.mean(rotation_errors(trial, level, direction, moments, rotations) ** 2))

            k = float(f"{_fit_log_stiffness(objective, K_ROTATION_RANGE):.6g}")
            current[name] = (k, "Nm/rad", K_ROTATION_RANGE)
            rms = math.sqrt(objective(math.log(k)))
            bound = (" The disc is at its lower bound: the ligaments and facets alone are stiffer than the target."
                     if k <= 1.001 * K_ROTATION_RANGE[0] else "")
            what = (f"the data points of segment.{level}.{parameter} (see its source)" if kind == "data" else
                    f"the assumed linear segment law segment.{level}.{parameter} at {len(moments)} moments "
                    f"up to {np.abs(moments).max():.2f} Nm")
            prefix = "calibrated" if kind == "data" else "ASSUMPTION (target law): fitted"
            source = (f"{prefix}: disc stiffness with the level's ligaments and facets (if any) in place (bounded 1-D least squares on the "
                      f"2-body static model, lower fixed, rib cage off) to {what}; RMS error {rms:.2f} deg.{bound}")
            rows.append({"name": name, "value": k, "unit": "Nm/rad", "min": K_ROTATION_RANGE[0],
                         "max": K_ROTATION_RANGE[1], "source": source})
        rows.append({"name": f"disc.{level}.k_axial", "value": k_axial, "unit": "N/m",
                     "min": K_AXIAL_RANGE[0], "max": K_AXIAL_RANGE[1], "source": axial_source})
    return pd.DataFrame(rows)


SAGITTAL_LIMIT_LUMBAR_MOMENT = 10.0  # [Nm] Yamamoto 1989's largest moment (the issue's +-10 Nm range)


def sagittal_range_of_motion(repo: Path = REPO) -> pd.DataFrame:
    """The measured one-direction sagittal range of motion of every thoracolumbar level, the yardstick
    of the rear-impact plausibility check: level, direction ('flexion' / 'extension'), moment_Nm,
    rotation_deg (> 0), full_range_deg (both directions), source.

    T1-T2 ... T11-T12: half the Wilke 2017 full range at +-7.5 Nm (band midpoint, :func:`rom_targets`;
    ASSUMPTION symmetric split, stated in the dataset's provenance); L1-L2 ... L5-S1: Yamamoto 1989
    at +10 / -10 Nm; T12-L1 (in no data set): ASSUMPTION the smaller of the T11-T12 and L1-L2 values
    per direction (the stricter yardstick)."""
    rows = []
    for target in rom_targets(repo).itertuples():
        if target.direction != "flexion_extension":
            continue
        for direction in ("flexion", "extension"):
            rows.append({"level": target.level, "direction": direction, "moment_Nm": target.moment_Nm,
                         "rotation_deg": target.target_deg / 2, "full_range_deg": target.target_deg,
                         "source": f"{WILKE_ROM}: half the full range (band midpoint {target.target_deg:g} deg); "
                                   "ASSUMPTION symmetric split"})
    yamamoto = pd.read_csv(repo / YAMAMOTO)
    sagittal = yamamoto[(yamamoto["direction"] == "flexion_extension")
                        & (yamamoto["moment_Nm"].abs() == SAGITTAL_LIMIT_LUMBAR_MOMENT)]
    for level in LUMBAR_LEVELS:
        values = sagittal[sagittal["level"] == level].set_index("branch")["rotation_deg"].abs()
        if set(values.index) != {"flexion", "extension"}:
            raise ValueError(f"{repo / YAMAMOTO}: {level} lacks a flexion or extension point at "
                             f"+-{SAGITTAL_LIMIT_LUMBAR_MOMENT:g} Nm")
        for direction in ("flexion", "extension"):
            rows.append({"level": level, "direction": direction, "moment_Nm": SAGITTAL_LIMIT_LUMBAR_MOMENT,
                         "rotation_deg": float(values[direction]), "full_range_deg": float(values.sum()),
                         "source": f"{YAMAMOTO}: {level} {direction} at {SAGITTAL_LIMIT_LUMBAR_MOMENT:g} Nm"})
    table = pd.DataFrame(rows)
    for direction in ("flexion", "extension"):
        neighbours = table[table["level"].isin(["T11-T12", "L1-L2"]) & (table["direction"] == direction)]
        smaller = neighbours.loc[neighbours["rotation_deg"].idxmin()]
        rows.append({**smaller.to_dict(), "level": "T12-L1",
                     "source": f"ASSUMPTION: T12-L1 is in no data set: the smaller of T11-T12 and L1-L2 ({smaller['level']}: "
                               f"{smaller['source']})"})
    order = {level: i for i, level in enumerate(THORACOLUMBAR_LEVELS)}
    return pd.DataFrame(rows).sort_values("level", key=lambda c: c.map(order), kind="stable").reset_index(drop=True)


def write_calibrated_table(path: Path = DATA_DIR / THORACOLUMBAR_CALIBRATED, repo: Path = REPO) -> pd.DataFrame:
    """Fit and write the thoracolumbar calibrated table (loaded by resolve_model)."""
    from spine_model.io import atomic_write_text
    table = fit_thoracolumbar(repo)
    header = ("# Thoracolumbar segment laws and disc bushings, written by spine_model.calibration.thoracolumbar."
              "write_calibrated_table (linear least squares, then bounded 1-D fits of the disc with the "
              "ligaments on the static model; deterministic).\n")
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
    _, result = static_load_response(model, [upper, lower], lower, upper, moment=vector, rib_cage=False,
                                     load_steps=load_steps, context=f"thoracolumbar flexibility {level} {direction}")
    rotation = relative_rotations(result["rotations"], upper, lower) @ axis  # lower frame = global at t = 0
    return result["load_factor"] * moment_Nm, np.degrees(rotation)


def segment_axial_displacement(model: ResolvedModel, level: str, force_N: float) -> float:
    """Displacement [mm] of the upper vertebra's disc centre along the disc axis under an axial
    force through the disc centre (lower fixed)."""
    upper, lower = level.split("-")
    centre, frame = disc_frame(model, upper, lower)
    vector = force_N * frame[:, 2]
    _, result = static_load_response(model, [upper, lower], lower, upper, force=vector, force_point=centre,
                                     rib_cage=False, load_steps=2, context=f"thoracolumbar axial {level}")
    position = result["positions"][upper][-1] + result["rotations"][upper][-1] @ (centre - model.body(upper)["cg"])
    return float((position - centre) @ frame[:, 2] * 1e3)


def error_table(model: ResolvedModel, repo: Path = REPO) -> pd.DataFrame:
    """Model vs data per level and direction: level, direction, quantity, unit, n_points, rms_error,
    max_load, error_at_max_load, model_at_max_load, reference_at_max_load, source. Rotations in
    deg (rms_error_deg = rms_error there), axial displacements in mm. quantity 'rotation' /
    'displacement': at the data points (error and values at the largest load); 'range_of_motion':
    thoracic flexion/extension and lateral bending, the model's full range at +-max_load (its
    rotations there in model_at_positive_load / model_at_negative_load) against the Wilke 2017 band
    reference_lower ... reference_upper (reference_at_max_load = the band midpoint, the fit target)."""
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
    for target in rom_targets(repo).itertuples():
        positive, negative, full = rotation_range(model, target.level, target.direction, target.moment_Nm)
        rows.append({"level": target.level, "direction": target.direction, "quantity": "range_of_motion",
                     "unit": "deg", "n_points": 1, "rms_error": abs(full - target.target_deg),
                     "max_load": target.moment_Nm, "load_unit": "Nm", "error_at_max_load": full - target.target_deg,
                     "model_at_max_load": full, "reference_at_max_load": target.target_deg,
                     "reference_lower": target.band_low_deg, "reference_upper": target.band_high_deg,
                     "model_at_positive_load": positive, "model_at_negative_load": negative,
                     "source": target.source})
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
    # rotation / displacement at the largest measured load, unless the row is a full range of motion
    table["quantity"] = table["quantity"].where(table["quantity"].notna(),
                                                np.where(table["unit"] == "deg", "rotation", "displacement"))
    table["rms_error_deg"] = np.where(table["unit"] == "deg", table["rms_error"], np.nan)
    return table
