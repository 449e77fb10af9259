"""Neck injury criteria per case: NIC, Nkm, IV-NIC, upper-neck loads, T1 acceleration, head rebound.

Small pure functions in SI units; :func:`injury_table` assembles the rows of
``results/cases/<case>/injury.csv`` (criterion, value, unit, time of the maximum, source) from a
case's time series, and :func:`write_injury_table` writes it atomically.

Signs. The model frame is x anterior, y left, z superior (SPEC section 4). Injury criteria use the
SAE J211 frame, x forward, y right, z down (shared/notes/frames.md): both are right-handed and differ
by a half turn about x, so a vector (force or moment alike) maps as (x, y, z) -> (x, -y, -z)
(:func:`project_to_sae_j211`, its own inverse). Upper-neck loads are the load that the neck (below)
exerts on the head (above), expressed in the head frame, as an upper-neck load cell fixed to the
head measures it: then SAE J211 gives tension as +Fz and a flexion moment as +My (the neck resisting
a flexed head pushes the chin up: +y about the SAE right-pointing axis), and +Fx is a forward push on
the head (the head lagging behind the neck, as early in a rear impact).

Which model element each criterion uses:
- NIC, T1 x-acceleration, head rebound: kinematics only (head CG relative to T1, the T1 input).
- Upper-neck Fx, Fz, My and Nkm: the time-series columns ``upper_neck_*`` written by
  :func:`spine_model.mbs.simulate.timeseries`: the C0-C1 articulation bushing (6-DOF, at the C0-C1 joint
  centre = occipital condyles) plus the C0-C1 posterior bony contacts plus, with muscles, the path
  forces of every muscle attached to the head, moved to the joint centre, in the head frame: every
  element that joins the head to the rest (the section load; tests check the head's equilibrium).
- IV-NIC: the sagittal intervertebral rotations ``rotation_<level>_deg``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model import G_STANDARD, REPO
from spine_model.io import atomic_write_csv
from spine_model.loading.signals import cfc_filter, uniform_step

PANJABI_ROM_FILE = REPO / "reference_data" / "panjabi2001_cervical_flexibility" / "rom_1Nm.csv"


class InjuryInputError(ValueError):
    """A time series or a range table cannot give an injury criterion (missing column, bad data)."""


# ---------------------------------------------------------------------------------------------
# Frames
# ---------------------------------------------------------------------------------------------
def project_to_sae_j211(vector) -> np.ndarray:
    """A vector (or an [n, 3] array) of the model frame (x anterior, y left, z superior) in SAE J211
    axes (x forward, y right, z down): (x, -y, -z). Forces and moments map alike (proper rotation)."""
    vector = np.asarray(vector, dtype=float)
    if vector.shape[-1] != 3:
        raise InjuryInputError(f"project_to_sae_j211: expected 3 components in the last axis, got shape {vector.shape}")
    return vector * np.array([1.0, -1.0, -1.0])


def sae_j211_to_project(vector) -> np.ndarray:
    """Inverse of :func:`project_to_sae_j211` (the same map: a half turn about x)."""
    return project_to_sae_j211(vector)


# ---------------------------------------------------------------------------------------------
# NIC (Bostrom et al. 1996)
# ---------------------------------------------------------------------------------------------
NIC_SOURCE = ("Bostrom et al. 1996, IRCOBI (definition as in shared/notes/literature.md)")
NIC_CFC = 60  # SAE J211 channel class of the accelerations in the NIC definition (literature.md)


def relative_acceleration_from_displacement(time_s, relative_x_m) -> np.ndarray:
    """a_rel = a_T1,x - a_head,x [m/s^2] from the head displacement relative to T1 along x [m]
    (x_rel = x_head - x_T1): a_rel = -d^2 x_rel / dt^2 (second-order central differences)."""
    time_s = np.asarray(time_s, dtype=float)
    step = uniform_step(time_s)
    relative_x_m = _finite_1d(relative_x_m, "relative x displacement", len(time_s))
    return -np.gradient(np.gradient(relative_x_m, step, edge_order=2), step, edge_order=2)


def nic(time_s, relative_acceleration, cfc: float = NIC_CFC) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """NIC(t) = 0.2 a_rel + v_rel^2 [m^2/s^2] (Bostrom et al. 1996).

    ``relative_acceleration``: a_rel(t) = a_T1,x - a_head,x [m/s^2], unfiltered; it is CFC filtered
    (class ``cfc``, default 60: the filter is linear, so filtering the difference equals the
    difference of the filtered channels) and integrated from v_rel(0) = 0 (trapezoidal rule).
    Returns (NIC, filtered a_rel, v_rel)."""
    time_s = np.asarray(time_s, dtype=float)
    step = uniform_step(time_s)
    acceleration = cfc_filter(_finite_1d(relative_acceleration, "relative acceleration", len(time_s)), step, cfc)
    velocity = np.concatenate([[0.0], np.cumsum(0.5 * (acceleration[1:] + acceleration[:-1]) * step)])
    return 0.2 * acceleration + velocity ** 2, acceleration, velocity


def rigid_body_point_acceleration(acceleration_cg, angular_velocity, angular_acceleration, offset) -> np.ndarray:
    """Acceleration [m/s^2] of a point of a rigid body, [n, 3]: a_P = a_CG + alpha x r + omega x (omega x r).

    ``acceleration_cg`` [m/s^2], ``angular_velocity`` [rad/s], ``angular_acceleration`` [rad/s^2] and
    ``offset`` r = P - CG [m], each [n, 3] (or [3], broadcast) in one and the same frame, the
    angular rates being those of the body relative to an inertial frame."""
    arrays = [np.atleast_2d(np.asarray(v, dtype=float)) for v in
              (acceleration_cg, angular_velocity, angular_acceleration, offset)]
    for array, what in zip(arrays, ("acceleration", "angular velocity", "angular acceleration", "offset")):
        if array.shape[-1] != 3 or not np.all(np.isfinite(array)):
            raise InjuryInputError(f"rigid_body_point_acceleration: {what} must be finite 3-vectors, "
                                   f"got shape {array.shape}")
    a, omega, alpha, r = np.broadcast_arrays(*arrays)
    return a + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))


def head_oc_offset(data_dir: Path | None = None) -> np.ndarray:
    """r = OC - head CG [m] in the reference posture, model axes: the C0-C1 joint centre (the
    occipital condyles, ``joints.csv``) minus the C0 centre of mass (``bodies.csv``), the points the
    model's upper-neck load and head CG refer to (spine_model/model/data, HYOID 1.2 geometry)."""
    from spine_model.model.parameters import DATA_DIR
    data_dir = Path(DATA_DIR if data_dir is None else data_dir)
    try:
        joints = pd.read_csv(data_dir / "joints.csv")
        bodies = pd.read_csv(data_dir / "bodies.csv")
    except (OSError, pd.errors.ParserError) as error:
        raise InjuryInputError(f"{data_dir}: cannot read joints.csv / bodies.csv: {error}") from error
    joint, head = joints[joints["level"] == "C0-C1"], bodies[bodies["body"] == "C0"]
    if len(joint) != 1 or len(head) != 1:
        raise InjuryInputError(f"{data_dir}: expected one C0-C1 row in joints.csv and one C0 row in bodies.csv")
    return (joint[["x_m", "y_m", "z_m"]].to_numpy(float)[0] - head[["cg_x_m", "cg_y_m", "cg_z_m"]].to_numpy(float)[0])


def sagittal_rotation_matrices(pitch_rad) -> np.ndarray:
    """[n, 3, 3] rotations by ``pitch_rad`` about the model's +y axis (left): flexion positive, as
    ``head_rotation_deg`` (the x axis tips down, -z, for a positive angle)."""
    pitch = np.asarray(pitch_rad, dtype=float)
    c, s, zero, one = np.cos(pitch), np.sin(pitch), np.zeros_like(pitch), np.ones_like(pitch)
    return np.stack([np.stack([c, zero, s], -1), np.stack([zero, one, zero], -1), np.stack([-s, zero, c], -1)], -2)


def oc_relative_acceleration(time_s, relative_x_m, head_pitch_rad, offset_m) -> np.ndarray:
    """a_rel at the occipital condyles, a_T1,x - a_OC,x [m/s^2], from the head CG motion relative to T1.

    The head CG relative acceleration (:func:`relative_acceleration_from_displacement`) is moved to
    the OC by the rigid-body transfer (:func:`rigid_body_point_acceleration`) with the head's angular
    velocity and acceleration, the first and second time derivatives of its sagittal angle
    ``head_pitch_rad`` (relative to the reference posture, about +y; planar motion), and the OC
    offset r = R_y(pitch) ``offset_m`` (reference-posture OC - CG). Valid where the relative x axis
    is inertial (T1, or the base the head angle is measured from, does not rotate)."""
    time_s = np.asarray(time_s, dtype=float)
    step = uniform_step(time_s)
    pitch = _finite_1d(head_pitch_rad, "head pitch", len(time_s))
    omega_y = np.gradient(pitch, step, edge_order=2)
    alpha_y = np.gradient(omega_y, step, edge_order=2)
    zeros = np.zeros_like(pitch)
    omega, alpha = np.stack([zeros, omega_y, zeros], -1), np.stack([zeros, alpha_y, zeros], -1)
    offset = np.einsum("nij,j->ni", sagittal_rotation_matrices(pitch), np.asarray(offset_m, dtype=float))
    transfer = rigid_body_point_acceleration(np.zeros((len(time_s), 3)), omega, alpha, offset)[:, 0]
    return relative_acceleration_from_displacement(time_s, relative_x_m) - transfer


def t1_pulse_end_s(series: pd.DataFrame) -> float | None:
    """End of the T1 pulse [s]: the time of the last sample with nonzero ``t1_accel_g`` (the input
    acceleration), or None without that column or without a nonzero sample."""
    if "t1_accel_g" not in series.columns:
        return None
    acceleration = series["t1_accel_g"].to_numpy(dtype=float)
    nonzero = np.flatnonzero(np.abs(acceleration) > 0.0)
    return float(series["time_ms"].to_numpy(dtype=float)[nonzero[-1]] * 1e-3) if len(nonzero) else None


def head_pitch_deg(series: pd.DataFrame) -> np.ndarray | None:
    """The head's sagittal angle relative to the reference posture [deg] (flexion +) from a case
    series, or None: ``head_rotation_deg`` is the head relative to the case's fixed body (T1 in the
    cervical cases, the sacrum in the whole spine: both only translate, so it is the absolute
    angle), plus ``t1_angle_deg`` where T1 itself rotates (NBDL: driven T1, the head on T1)."""
    if "head_rotation_deg" not in series.columns:
        return None
    pitch = series["head_rotation_deg"].to_numpy(dtype=float)
    if "t1_angle_deg" in series.columns:
        pitch = pitch + series["t1_angle_deg"].to_numpy(dtype=float)
    return pitch


# ---------------------------------------------------------------------------------------------
# Nkm (Schmitt et al. 2001/2002)
# ---------------------------------------------------------------------------------------------
NKM_SOURCE = "Schmitt et al. 2002 (intercepts as in shared/notes/literature.md, coded from Euro NCAP, secondary)"
NKM_SHEAR_INTERCEPT_N = 845.0  # [N] anterior and posterior shear (Schmitt et al. 2002)
NKM_FLEXION_INTERCEPT_NM = 88.1  # [N m] (Schmitt et al. 2002)
NKM_EXTENSION_INTERCEPT_NM = 47.5  # [N m] (Schmitt et al. 2002)
NKM_COMBINATIONS = ("Nfa", "Nfp", "Nea", "Nep")  # flexion / extension x anterior / posterior shear


def nkm(fx_sae_N, my_sae_Nm) -> dict[str, np.ndarray]:
    """The four Nkm combinations over time from the upper-neck shear Fx [N] and moment My [N m] at
    the occipital condyles, SAE J211 signs (+Fx anterior, +My flexion).

    Nkm(t) = Fx(t) / F_int + My(t) / M_int. Every time sample belongs to the one combination its
    signs select (f: My >= 0, e: My < 0; a: Fx >= 0, p: Fx < 0), where both terms are >= 0; the
    other three are 0 there. Returns {"Nfa", "Nfp", "Nea", "Nep"} -> array.

    ASSUMPTION: "anterior" (a) is the positive SAE J211 shear, +Fx (the neck pushing the head
    forward); the label-to-sign mapping of Schmitt et al. is not in shared/, the intercepts are."""
    fx = _finite_1d(fx_sae_N, "upper-neck Fx")
    my = _finite_1d(my_sae_Nm, "upper-neck My", len(fx))
    flexion, anterior = my >= 0.0, fx >= 0.0
    moment_term = np.where(flexion, my / NKM_FLEXION_INTERCEPT_NM, -my / NKM_EXTENSION_INTERCEPT_NM)
    value = np.abs(fx) / NKM_SHEAR_INTERCEPT_N + moment_term
    masks = {"Nfa": flexion & anterior, "Nfp": flexion & ~anterior, "Nea": ~flexion & anterior,
             "Nep": ~flexion & ~anterior}
    return {name: np.where(mask, value, 0.0) for name, mask in masks.items()}


# ---------------------------------------------------------------------------------------------
# IV-NIC (Panjabi et al. 1999)
# ---------------------------------------------------------------------------------------------
IVNIC_SOURCE = ("Panjabi et al. 1999 (IV-NIC, as defined in Panjabi et al. 2005, J Biomech 38(8):1694-1701, "
                "shared/notes/literature.md); physiological ranges: Panjabi et al. "
                "2001 Spine 26(24):2692-2700, rotation at +1 N m (flexion) and -1 N m (extension), "
                "reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv")


@dataclass(frozen=True)
class PhysiologicalRange:
    level: str
    flexion_deg: float  # > 0
    extension_deg: float  # > 0 (magnitude)


def physiological_ranges(path: Path = PANJABI_ROM_FILE) -> dict[str, PhysiologicalRange]:
    """Sagittal physiological ranges per level from a ``rom_1Nm.csv`` table (Panjabi et al. 2001, the
    average curves at +1 N m and -1 N m; levels C0-C1 ... C6-C7, no C7-T1).

    ASSUMPTION: Panjabi et al. 1999 divide by the physiological range of the same specimens; the
    model has none of its own, so the ranges of the data it is calibrated to (+-1 N m) stand in."""
    path = Path(path)
    try:
        table = pd.read_csv(path)
    except (OSError, pd.errors.ParserError) as error:
        raise InjuryInputError(f"{path}: cannot read the range table: {error}") from error
    needed = ["level", "direction", "rotation_at_plus_1Nm_deg", "rotation_at_minus_1Nm_deg"]
    missing = [c for c in needed if c not in table.columns]
    if missing:
        raise InjuryInputError(f"{path}: missing columns {missing}; expected {needed}")
    ranges = {}
    for index, row in table[table["direction"] == "flexion_extension"].iterrows():
        flexion, extension = float(row["rotation_at_plus_1Nm_deg"]), -float(row["rotation_at_minus_1Nm_deg"])
        if not (np.isfinite(flexion) and np.isfinite(extension) and flexion > 0 and extension > 0):
            raise InjuryInputError(f"{path}, line {index + 2} ({row['level']}): expected flexion > 0 at +1 N m and "
                                   f"extension < 0 at -1 N m, got {row['rotation_at_plus_1Nm_deg']} / "
                                   f"{row['rotation_at_minus_1Nm_deg']} deg")
        ranges[str(row["level"])] = PhysiologicalRange(str(row["level"]), flexion, extension)
    if not ranges:
        raise InjuryInputError(f"{path}: no flexion_extension rows")
    return ranges


def iv_nic(rotation_deg, physiological: PhysiologicalRange) -> tuple[np.ndarray, np.ndarray]:
    """IV-NIC(t) of one level: (flexion ratio, extension ratio), each the rotation in that direction
    (from the start posture, flexion positive) over the physiological range of that direction; 0
    while the level turns the other way."""
    rotation = _finite_1d(rotation_deg, f"rotation of {physiological.level}")
    rotation = rotation - rotation[0]
    return (np.maximum(rotation, 0.0) / physiological.flexion_deg,
            np.maximum(-rotation, 0.0) / physiological.extension_deg)


# ---------------------------------------------------------------------------------------------
# Head rebound, peaks
# ---------------------------------------------------------------------------------------------
def head_rebound_velocity(time_s, relative_x_m) -> tuple[float, float]:
    """Largest forward (+x) velocity [m/s] of the head relative to T1 after its largest rearward
    displacement, and its time [s]; (0, time of the rearward peak) if it never moves forward."""
    time_s = np.asarray(time_s, dtype=float)
    step = uniform_step(time_s)
    x = _finite_1d(relative_x_m, "relative x displacement", len(time_s))
    velocity = np.gradient(x, step, edge_order=2)
    start = int(np.argmin(x))
    index = start + int(np.argmax(velocity[start:]))
    return max(0.0, float(velocity[index])), float(time_s[index] if velocity[index] > 0 else time_s[start])


def peak(time_s, values, end_time_s: float | None = None) -> tuple[float, float]:
    """(maximum, its time) of ``values`` over t <= ``end_time_s`` (the whole record if None)."""
    time_s = np.asarray(time_s, dtype=float)
    values = _finite_1d(values, "signal", len(time_s))
    mask = np.ones(len(time_s), bool) if end_time_s is None else time_s <= end_time_s
    if not mask.any():
        raise InjuryInputError(f"peak: no samples at or before {end_time_s} s")
    index = int(np.argmax(np.where(mask, values, -np.inf)))
    return float(values[index]), float(time_s[index])


# ---------------------------------------------------------------------------------------------
# The table of a case
# ---------------------------------------------------------------------------------------------
UPPER_NECK_COLUMNS = {"force": [f"upper_neck_force_{a}_N" for a in "xyz"],
                      "moment": [f"upper_neck_moment_{a}_Nm" for a in "xyz"]}
UPPER_NECK_SOURCE = ("model: C0-C1 articulation + C0-C1 bony contacts + head muscles (if any), load of the neck on "
                     "the head at the occipital condyles (C0-C1 joint centre), head frame, SAE J211 signs")
INJURY_COLUMNS = ["criterion", "value", "unit", "time_ms", "source"]


def injury_table(series: pd.DataFrame, ranges: dict[str, PhysiologicalRange] | None = None,
                 relative_x_column: str = "head_x_mm", nic_end_time_s: float | None = None,
                 context: str = "time series", oc_offset_m=None) -> pd.DataFrame:
    """Rows of ``injury.csv`` from a case time series (report/contract.md columns).

    ``relative_x_column``: head CG x displacement relative to T1 [mm] along T1's initial x axis
    (``head_x_mm`` in the cervical cases, ``head_x_t1_mm`` in the whole spine). NIC uses the head
    CG: the x axis of the T1 frame, valid while T1 does not rotate (ASSUMPTION where it does).
    ``nic_end_time_s``: end of the NIC window. Bostrom et al. 1996 take the maximum before head
    restraint contact; the model has no head restraint, so by default the whole record is used and
    the row's source says so. ``NIC_max`` takes the head acceleration at the
    head CG, ``NIC_OC_max`` at the occipital condyles (:func:`oc_relative_acceleration`, offset
    ``oc_offset_m``, default :func:`head_oc_offset`; needs the head angle, :func:`head_pitch_deg`).
    Criteria whose channels the series lacks are left out."""
    if "time_ms" not in series.columns:
        raise InjuryInputError(f"{context}: no time_ms column")
    series, resampled = uniformly_sampled(series, context)
    time_s = series["time_ms"].to_numpy(dtype=float) * 1e-3
    rows = []

    def add(criterion, value, unit, time, source):
        rows.append({"criterion": criterion, "value": float(value), "unit": unit,
                     "time_ms": float(time) * 1e3 if time is not None else np.nan, "source": source})

    if relative_x_column in series.columns:
        relative_x = series[relative_x_column].to_numpy(dtype=float) * 1e-3
        nic_values, _, _ = nic(time_s, relative_acceleration_from_displacement(time_s, relative_x))
        value, time = peak(time_s, nic_values, nic_end_time_s)
        window = ("whole record (no head restraint in the model)" if nic_end_time_s is None
                  else f"t <= {nic_end_time_s * 1e3:g} ms")
        add("NIC_max", value, "m^2/s^2", time, f"{NIC_SOURCE}; head CG relative to T1 ({relative_x_column}), "
                                               f"CFC {NIC_CFC}; maximum over {window}")
        pitch = head_pitch_deg(series)
        oc_values = None
        if pitch is not None:
            offset = head_oc_offset() if oc_offset_m is None else np.asarray(oc_offset_m, dtype=float)
            oc_values, _, _ = nic(time_s, oc_relative_acceleration(time_s, relative_x, np.radians(pitch), offset))
            value, time = peak(time_s, oc_values, nic_end_time_s)
            add("NIC_OC_max", value, "m^2/s^2", time,
                f"{NIC_SOURCE}; head acceleration at the occipital condyles (C0-C1 joint centre), rigid-body "
                f"transfer from the head CG ({relative_x_column}) with the head angle's rates; CFC {NIC_CFC}; "
                f"maximum over {window}")
        pulse_end = t1_pulse_end_s(series)
        if pulse_end is not None and nic_end_time_s is None:
            phase = (f"maximum over the T1 pulse, t <= {pulse_end * 1e3:g} ms (last sample of nonzero T1 "
                     "acceleration; ASSUMPTION: a stand-in for the phase a head restraint would act in, not part "
                     "of the definition)")
            value, time = peak(time_s, nic_values, pulse_end)
            add("NIC_pulse_max", value, "m^2/s^2", time, f"{NIC_SOURCE}; head CG; CFC {NIC_CFC}; {phase}")
            if oc_values is not None:
                value, time = peak(time_s, oc_values, pulse_end)
                add("NIC_OC_pulse_max", value, "m^2/s^2", time,
                    f"{NIC_SOURCE}; occipital condyles; CFC {NIC_CFC}; {phase}")
        rebound, time = head_rebound_velocity(time_s, relative_x)
        add("head_rebound_velocity", rebound, "m/s", time,
            f"model: largest forward head CG velocity relative to T1 after its largest rearward displacement "
            f"({relative_x_column})")
    if "t1_accel_g" in series.columns:
        step = uniform_step(time_s)
        t1 = cfc_filter(series["t1_accel_g"].to_numpy(dtype=float) * G_STANDARD, step, NIC_CFC)
        value, time = peak(time_s, np.abs(t1))
        add("T1_accel_x_peak", value / G_STANDARD, "g", time, f"model input: |T1 x-acceleration|, CFC {NIC_CFC}")

    if all(c in series.columns for c in UPPER_NECK_COLUMNS["force"] + UPPER_NECK_COLUMNS["moment"]):
        force = project_to_sae_j211(series[UPPER_NECK_COLUMNS["force"]].to_numpy(dtype=float))
        moment = project_to_sae_j211(series[UPPER_NECK_COLUMNS["moment"]].to_numpy(dtype=float))
        for name, values, unit in (("Fx", force[:, 0], "N"), ("Fz", force[:, 2], "N"), ("My", moment[:, 1], "N m")):
            for sense, signed in (("max", values), ("min", -values)):
                value, time = peak(time_s, signed)
                add(f"upper_neck_{name}_{sense}", value if sense == "max" else -value, unit, time, UPPER_NECK_SOURCE)
        combinations = nkm(force[:, 0], moment[:, 1])
        best = None
        for name in NKM_COMBINATIONS:
            value, time = peak(time_s, combinations[name])
            add(name, value, "-", time, f"{NKM_SOURCE}; loads at the occipital condyles (no load-cell offset)")
            best = (name, value, time) if best is None or value > best[1] else best
        add("Nkm_max", best[1], "-", best[2], f"{NKM_SOURCE}; largest of the four ({best[0]})")

    ranges = physiological_ranges() if ranges is None else ranges
    for level, physiological in ranges.items():
        column = f"rotation_{level}_deg"
        if column not in series.columns:
            continue
        flexion, extension = iv_nic(series[column].to_numpy(dtype=float), physiological)
        for sense, values in (("flexion", flexion), ("extension", extension)):
            value, time = peak(time_s, values)
            add(f"IV-NIC_{sense}_{level}", value, "-", time, IVNIC_SOURCE)
    if not rows:
        raise InjuryInputError(f"{context}: none of the channels of an injury criterion is present")
    table = pd.DataFrame(rows, columns=INJURY_COLUMNS)
    if resampled:
        table["source"] = table["source"] + f"; {resampled}"
    return table


CURVE_COLUMNS = ["time_ms", "NIC_CG_m2_per_s2", "NIC_OC_m2_per_s2", "Nkm", "Nkm_combination",
                 "Fx_N", "Fz_N", "My_Nm"]


def injury_curves(series: pd.DataFrame, relative_x_column: str | None = None, oc_offset_m=None,
                  context: str = "time series") -> pd.DataFrame:
    """The criteria over time of a case series (the curves behind the maxima of :func:`injury_table`):
    NIC(t) at the head CG and at the OC [m^2/s^2], Nkm(t) (the combination the signs select at each
    sample, named in ``Nkm_combination``) and the upper-neck Fx, Fz [N], My [N m] in SAE J211 signs.
    Columns the series cannot give are NaN."""
    if "time_ms" not in series.columns:
        raise InjuryInputError(f"{context}: no time_ms column")
    series, _ = uniformly_sampled(series, context)
    time_s = series["time_ms"].to_numpy(dtype=float) * 1e-3
    out = pd.DataFrame({name: np.full(len(time_s), np.nan) for name in CURVE_COLUMNS})
    out["time_ms"] = time_s * 1e3
    out["Nkm_combination"] = ""
    column = relative_x_column or case_relative_x_column(series)
    if column in series.columns:
        relative_x = series[column].to_numpy(dtype=float) * 1e-3
        out["NIC_CG_m2_per_s2"] = nic(time_s, relative_acceleration_from_displacement(time_s, relative_x))[0]
        pitch = head_pitch_deg(series)
        if pitch is not None:
            offset = head_oc_offset() if oc_offset_m is None else oc_offset_m
            out["NIC_OC_m2_per_s2"] = nic(time_s, oc_relative_acceleration(time_s, relative_x, np.radians(pitch),
                                                                           offset))[0]
    if all(c in series.columns for c in UPPER_NECK_COLUMNS["force"] + UPPER_NECK_COLUMNS["moment"]):
        force = project_to_sae_j211(series[UPPER_NECK_COLUMNS["force"]].to_numpy(dtype=float))
        moment = project_to_sae_j211(series[UPPER_NECK_COLUMNS["moment"]].to_numpy(dtype=float))
        out["Fx_N"], out["Fz_N"], out["My_Nm"] = force[:, 0], force[:, 2], moment[:, 1]
        combinations = nkm(force[:, 0], moment[:, 1])
        stacked = np.stack([combinations[name] for name in NKM_COMBINATIONS], -1)
        out["Nkm"] = stacked.max(axis=1)
        out["Nkm_combination"] = np.array(NKM_COMBINATIONS)[np.argmax(stacked, axis=1)]
    return out


def uniformly_sampled(series: pd.DataFrame, context: str = "time series") -> tuple[pd.DataFrame, str]:
    """``series`` on a uniform time base, and a note saying how it was made ('' if it already was).

    A time series whose output period is not a multiple of the solver step has output times on the
    step grid, so the spacing alternates (e.g. 0.4 / 0.6 ms for 0.5 ms at h = 0.2 ms). The CFC
    filter and the derivatives need a uniform base: every column is linearly interpolated onto the
    mean spacing over the same span (well below the CFC 60 band for the sub-millisecond spacing of
    the cases)."""
    time_ms = series["time_ms"].to_numpy(dtype=float)
    steps = np.diff(time_ms)
    if len(steps) < 2 or np.any(steps <= 0) or not np.all(np.isfinite(time_ms)):
        raise InjuryInputError(f"{context}: time_ms must be finite and strictly increasing")
    step = float(np.median(steps))
    if np.max(np.abs(steps - step)) <= 1e-6 * step:
        return series, ""
    count = int(round((time_ms[-1] - time_ms[0]) / np.mean(steps))) + 1
    uniform = np.linspace(time_ms[0], time_ms[-1], count)
    columns = {"time_ms": uniform}
    for name in series.columns:
        if name != "time_ms" and pd.api.types.is_numeric_dtype(series[name]):
            columns[name] = np.interp(uniform, time_ms, series[name].to_numpy(dtype=float))
    note = (f"non-uniform output times ({steps.min():.3g}..{steps.max():.3g} ms) resampled linearly to "
            f"{uniform[1] - uniform[0]:.3g} ms")
    return pd.DataFrame(columns), note


def write_injury_table(series: pd.DataFrame, path: Path, **options) -> pd.DataFrame:
    """Compute :func:`injury_table` and write it to ``path`` atomically (nothing on error)."""
    table = injury_table(series, context=str(path), **options)
    atomic_write_csv(Path(path), table)
    return table


def case_relative_x_column(series: pd.DataFrame) -> str:
    """The head-relative-to-T1 x column of a case: ``head_x_t1_mm`` in the whole spine (whose
    ``head_x_mm`` is relative to the sacrum), else ``head_x_mm``."""
    return "head_x_t1_mm" if "head_x_t1_mm" in series.columns else "head_x_mm"


def write_case_injury(case_dir: Path, **options) -> pd.DataFrame:
    """``<case_dir>/injury.csv`` from ``<case_dir>/timeseries.csv`` (the pipeline's adapter; the
    in-memory series of a run gives the same rows up to the CSV rounding, see tests)."""
    case_dir = Path(case_dir)
    path = case_dir / "timeseries.csv"
    try:
        series = pd.read_csv(path)
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as error:
        raise InjuryInputError(f"{path}: cannot read the time series: {error}") from error
    options.setdefault("relative_x_column", case_relative_x_column(series))
    return write_injury_table(series, case_dir / "injury.csv", **options)


def _finite_1d(values, what: str, length: int | None = None) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or len(values) < 3:
        raise InjuryInputError(f"{what}: expected a 1-D signal of at least 3 samples, got shape {values.shape}")
    if length is not None and len(values) != length:
        raise InjuryInputError(f"{what}: {len(values)} samples for a time base of {length}")
    if not np.all(np.isfinite(values)):
        raise InjuryInputError(f"{what}: non-finite samples")
    return values


# ---------------------------------------------------------------------------------------------
# Published reference values (only as shared/notes/literature.md states them) and the run summary
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ReferenceValue:
    """A published value a criterion is set beside: ``value`` [unit], an optional range
    (``lower``, ``upper``) and the source; ``kind`` says what the number is."""

    criterion: str
    label: str
    value: float
    unit: str
    source: str
    kind: str
    lower: float | None = None
    upper: float | None = None


PANJABI_2005 = "Panjabi et al. 2005, J Biomech 38(8):1694-1701 (abstract)"
EURO_NCAP = "Euro NCAP / ANCAP rear impact protocol (secondary)"
SCHMITT_2002 = "Schmitt et al. 2002 (as coded from Euro NCAP, secondary)"
REFERENCE_VALUES = (
    ReferenceValue("NIC", "NIC threshold, proposed", 15.0, "m^2/s^2", PANJABI_2005, "proposed injury threshold"),
    ReferenceValue("NIC", "NIC threshold, rear impact on the bench-top model", 8.7, "m^2/s^2", PANJABI_2005,
                   "threshold found, with its range", 7.7, 9.7),
    ReferenceValue("NIC", "Euro NCAP medium pulse, higher to lower limit", 11.0, "m^2/s^2", EURO_NCAP,
                   "rating limits of a sled test with seat and head restraint", 11.0, 24.0),
    ReferenceValue("NIC", "Euro NCAP high pulse, higher to lower limit", 13.0, "m^2/s^2", EURO_NCAP,
                   "rating limits of a sled test with seat and head restraint", 13.0, 23.0),
    ReferenceValue("Nkm", "Nkm intercept, shear", NKM_SHEAR_INTERCEPT_N, "N", SCHMITT_2002,
                   "intercept: |Fx| alone at this value gives Nkm = 1"),
    ReferenceValue("Nkm", "Nkm intercept, flexion", NKM_FLEXION_INTERCEPT_NM, "N m", SCHMITT_2002,
                   "intercept: My alone at this value gives Nkm = 1"),
    ReferenceValue("Nkm", "Nkm intercept, extension", NKM_EXTENSION_INTERCEPT_NM, "N m", SCHMITT_2002,
                   "intercept: My alone at minus this value gives Nkm = 1"),
    ReferenceValue("IV-NIC", "IV-NIC rear-impact threshold, C5-C6", 1.5, "-", PANJABI_2005,
                   "threshold (the sources give the span 1.5 at C5-C6 to 3.4 at C7-T1 only)"),
    ReferenceValue("IV-NIC", "IV-NIC rear-impact threshold, C7-T1", 3.4, "-", PANJABI_2005,
                   "threshold; the model has no C7-T1 IV-NIC: not compared"),
)
"""The published values the report sets beside the criteria, as shared/notes/literature.md states
them (its sources named in ``source``). Nkm = 1 is where a load reaches an
intercept, by the definition of the intercepts, not a published injury threshold."""


def reference_value(label: str) -> ReferenceValue:
    for reference in REFERENCE_VALUES:
        if reference.label == label:
            return reference
    raise KeyError(f"no reference value '{label}'; known: {[r.label for r in REFERENCE_VALUES]}")


SUMMARY_COLUMNS = ["case", "family", "group", "pulse", "muscles", "criterion", "value", "unit", "time_ms"]


def case_group(case: dict) -> str:
    """The report group of an injury case (registry dict): whiplash, nbdl15g, nbdl8g, rear_impact."""
    family = case["family"]
    if family == "nbdl_frontal":
        return f"nbdl{case.get('series') or ''}"
    return family


def summary_table(tables: dict) -> pd.DataFrame:
    """``results/tables/injury_summary.csv``: the rows of every case's ``injury.csv`` with the case,
    its family, report group, pulse and muscle state. ``tables``: case name -> (registry dict of the
    case, its injury table)."""
    frames = []
    for name, (case, table) in tables.items():
        missing = [c for c in INJURY_COLUMNS if c not in table.columns]
        if missing:
            raise InjuryInputError(f"results/cases/{name}/injury.csv: missing columns {missing}")
        pulse = case.get("pulse") or {}
        text = (f"{pulse['peak_g']:g} g" if pulse.get("kind") == "triangular" and pulse.get("peak_g") is not None
                else pulse.get("label") or case.get("variant") or "")
        frame = table[["criterion", "value", "unit", "time_ms"]].copy()
        frame.insert(0, "muscles", case.get("muscles", "none"))
        frame.insert(0, "pulse", text)
        frame.insert(0, "group", case_group(case))
        frame.insert(0, "family", case["family"])
        frame.insert(0, "case", name)
        frames.append(frame)
    if not frames:
        return pd.DataFrame(columns=SUMMARY_COLUMNS)
    return pd.concat(frames, ignore_index=True)[SUMMARY_COLUMNS]


def figure_references() -> dict[str, list[tuple]]:
    """The reference lines of the injury figures, (label with value and source, value, lower, upper)
    per plotted quantity: NIC [m^2/s^2], Nkm [-], upper-neck Fx [N] and My [N m] (the Nkm intercepts;
    no published limit of Fz is in shared/). The Euro NCAP limits belong to a sled protocol with a
    seat and a head restraint, unlike these cases: listed in the tables only."""
    proposed = reference_value("NIC threshold, proposed")
    found = reference_value("NIC threshold, rear impact on the bench-top model")
    shear = reference_value("Nkm intercept, shear")
    flexion, extension = reference_value("Nkm intercept, flexion"), reference_value("Nkm intercept, extension")
    return {
        "NIC": [(f"{proposed.value:g} m²/s², proposed threshold (Panjabi et al. 2005)", proposed.value, None, None),
                (f"{found.value:g} ({found.lower:g}–{found.upper:g}) m²/s², rear impact, bench-top model "
                 "(Panjabi et al. 2005)", found.value, found.lower, found.upper)],
        "Nkm": [("Nkm = 1: a load at an intercept (Schmitt et al. 2002)", 1.0, None, None)],
        "Fx_N": [(f"±{shear.value:g} N, Nkm shear intercept (Schmitt et al. 2002)", shear.value, None, None),
                 ("_minus", -shear.value, None, None)],
        "My_Nm": [(f"{flexion.value:g} N m flexion / −{extension.value:g} N m extension, Nkm intercepts "
                   "(Schmitt et al. 2002)", flexion.value, None, None), ("_minus", -extension.value, None, None)],
    }
