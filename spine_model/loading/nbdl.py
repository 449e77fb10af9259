"""NBDL 15 g and 8 g frontal volunteer tests (Ewing & Thomas 1972; paper Fig 4): T1 input and comparisons.

Data: ``reference_data/nbdl15g_frontal`` and ``reference_data/nbdl8g_frontal`` (same layout, both
curated by ``derivation/reference_data.py``; read their ``provenance.yaml``: the 8 g T1 rotation
is read as radians there, a labelled assumption). Frames and signs, as established there from the
data for both series: x anterior, z superior,
+y rotation = flexion; displacements and rotations are relative to the SLED; linear accelerations
are ABSOLUTE accelerations with components along the sled axes.

How the model is driven (one inertial frame, axes parallel to the sled's, origin moving with the
sled's velocity before impact):
- T1 x: the double integral of the measured T1 x acceleration, from rest (an accelerometer channel:
  integrating it is smoothing; differentiating the film displacement twice would amplify its
  0.0155 mm quantisation into tens of g);
- T1 z: the measured T1 z displacement (the sled does not move vertically; the curated T1 z
  acceleration is exactly its second derivative, checked in ``tests/physics/test_validation_cases.py``);
- T1 sagittal rotation: the measured T1 y rotation;
all three low-pass filtered with SAE J211 CFC 60 (the class for sled / T1 kinematics) and
interpolated by C2 cubic splines, applied at the T1 CG (the NBDL T1 reference point is not documented
in the source: an assumption). The sled position, needed only to express model results in the sled
frame, is T1 x (inertial) minus the measured T1 x displacement.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline

from spine_model import G_STANDARD
from spine_model.loading.signals import cfc_filter, uniform_step

MEAN = "mean"
CORRIDOR = ("mean_minus_1SD", "mean_plus_1SD")
INPUT_CFC = 60.0  # SAE J211 class for sled / T1 kinematics


class NBDLDataError(ValueError):
    """The curated NBDL files are missing a subject, a column or have a bad time base."""


#: What the head x / z displacement channels of each curated series are measured from, decided
#: by the data (``tests/data/test_nbdl_reference_frames.py``): a displacement and an acceleration of the same point must
#: satisfy a = x'' (+ the sled deceleration in x, the displacements being sled-relative). 8 g: the
#: head displacements as given satisfy it (rms residual over 30-200 ms, mean of the 10 runs: x
#: 0.48 g, z 0.20 g): they are relative to the SLED, like the T1 ones. 15 g: as given they do not
#: (x 4.58 g, z 5.41 g), but the head displacement plus the same subject's T1 displacement does (x
#: 1.29 g, z 0.57 g): the 15 g head displacements are the head RELATIVE TO T1 (sled axes). Read
#: as sled-relative, the 15 g head-to-T1 distance would shrink from 198 mm to 55-104 mm in every
#: subject (at 8 g: 151-210 mm). :func:`read_nbdl` adds the T1 displacement to the 15 g head
#: displacements, so that every consumer compares sled-relative head displacements.
HEAD_DISPLACEMENT_REFERENCE = {"nbdl15g_frontal": "t1", "nbdl8g_frontal": "sled"}


def head_relative_to_sled(head: pd.DataFrame, t1: pd.DataFrame, reference: str) -> pd.DataFrame:
    """The head table with x_disp_mm / z_disp_mm relative to the sled. ``reference`` 'sled': as given;
    't1': the same subject's T1 displacement added at each sample (exact for the runs and the mean,
    the sum being linear); the mean -/+ 1 SD rows are recomputed as the point-wise sample SD
    (ddof 1) of the runs' sums (the statistics of the curated files are those point-wise
    statistics, tests/data/test_reference_data.py)."""
    if reference == "sled":
        return head
    if reference != "t1":
        raise NBDLDataError(f"NBDL head displacement reference must be 'sled' or 't1', got {reference!r}")
    head = head.copy()
    subjects = subject_ids(t1)
    sums = {}
    for subject in subjects + [MEAN]:
        rows_h, rows_t = head["subject"] == subject, t1["subject"] == subject
        t_h, t_t = head.loc[rows_h, "time_ms"].to_numpy(), t1.loc[rows_t, "time_ms"].to_numpy()
        if len(t_h) != len(t_t) or np.abs(t_h - t_t).max() > 1e-9:
            raise NBDLDataError(f"NBDL data: head and T1 time bases of '{subject}' differ")
        for column in ("x_disp_mm", "z_disp_mm"):
            head.loc[rows_h, column] = head.loc[rows_h, column].to_numpy() + t1.loc[rows_t, column].to_numpy()
    for column in ("x_disp_mm", "z_disp_mm"):
        runs = np.column_stack([head.loc[head["subject"] == s, column].to_numpy() for s in subjects])
        sums[column] = (runs.mean(axis=1), runs.std(axis=1, ddof=1))
    for sign, subject in zip((-1.0, 1.0), CORRIDOR):
        rows_h = head["subject"] == subject
        for column, (mean, sd) in sums.items():
            head.loc[rows_h, column] = mean + sign * sd
    return head


def read_nbdl(reference_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The curated head and T1 tables (long format: subject, time_ms, channels...), the head
    displacements relative to the sled (:data:`HEAD_DISPLACEMENT_REFERENCE`; the series is the
    directory name)."""
    reference_dir = Path(reference_dir)
    if reference_dir.name not in HEAD_DISPLACEMENT_REFERENCE:
        raise NBDLDataError(f"{reference_dir}: unknown NBDL series '{reference_dir.name}'; the reference of its "
                            f"head displacements is known for {sorted(HEAD_DISPLACEMENT_REFERENCE)}")
    tables = []
    for name, columns in (("head.csv", ["subject", "time_ms", "x_accel_g", "z_accel_g", "y_rot_accel_rad_per_s2",
                                        "x_disp_mm", "z_disp_mm", "y_rot_deg"]),
                          ("t1.csv", ["subject", "time_ms", "x_accel_g", "z_accel_g", "x_disp_mm", "z_disp_mm",
                                      "y_rot_deg"])):
        path = reference_dir / name
        if not path.is_file():
            raise NBDLDataError(f"{path}: NBDL reference file not found")
        table = pd.read_csv(path)
        missing = [c for c in columns if c not in table.columns]
        if missing:
            raise NBDLDataError(f"{path}: missing columns {missing}; expected {columns}")
        tables.append(table)
    head = head_relative_to_sled(tables[0], tables[1], HEAD_DISPLACEMENT_REFERENCE[reference_dir.name])
    return head, tables[1]


def subject_ids(t1: pd.DataFrame) -> list[str]:
    """The volunteer ids (the statistics rows excluded), in file order."""
    return [s for s in dict.fromkeys(t1["subject"]) if s != MEAN and s not in CORRIDOR]


def subject_rows(table: pd.DataFrame, subject: str) -> pd.DataFrame:
    rows = table[table["subject"] == subject].sort_values("time_ms").reset_index(drop=True)
    if rows.empty:
        raise NBDLDataError(f"NBDL data: no rows for subject '{subject}'; have {sorted(set(table['subject']))}")
    return rows


@dataclass
class T1Motion:
    """Prescribed T1 motion: callable t [s] -> [x, y, z, rot_x, rot_y, rot_z] relative to t = 0
    ([m], [rad], inertial axes), held at the last sample after the data end."""

    label: str
    end_time_s: float
    x: CubicSpline  # inertial T1 x [m]
    z: CubicSpline  # T1 z [m]
    rotation_y: CubicSpline  # T1 sagittal rotation [rad], flexion +
    sled_x: CubicSpline  # sled x [m] in the inertial frame

    def __call__(self, t: float) -> np.ndarray:
        t = min(max(t, 0.0), self.end_time_s)
        return np.array([float(self.x(t)), 0.0, float(self.z(t)), 0.0, float(self.rotation_y(t)), 0.0])

    def sled_position(self, time_s: np.ndarray) -> np.ndarray:
        return self.sled_x(np.clip(time_s, 0.0, self.end_time_s))


def t1_motion(t1_rows: pd.DataFrame, label: str, cfc: float = INPUT_CFC) -> T1Motion:
    """The T1 input of one subject (or the mean) from its curated T1 rows (see the module text)."""
    time_s = t1_rows["time_ms"].to_numpy(dtype=float) * 1e-3
    step = uniform_step(time_s)
    if abs(time_s[0]) > 1e-12:
        raise NBDLDataError(f"NBDL T1 data of '{label}' must start at t = 0, starts at {time_s[0] * 1e3} ms")
    accel_x = cfc_filter(t1_rows["x_accel_g"].to_numpy(dtype=float) * G_STANDARD, step, cfc)
    x_inertial = CubicSpline(time_s, accel_x, bc_type="natural").antiderivative(2)  # from rest, x(0) = 0
    z = cfc_filter(t1_rows["z_disp_mm"].to_numpy(dtype=float) * 1e-3, step, cfc)
    rotation = cfc_filter(np.radians(t1_rows["y_rot_deg"].to_numpy(dtype=float)), step, cfc)
    x_sled_relative = cfc_filter(t1_rows["x_disp_mm"].to_numpy(dtype=float) * 1e-3, step, cfc)
    sled = x_inertial(time_s) - x_sled_relative
    return T1Motion(label=label, end_time_s=float(time_s[-1]), x=x_inertial,
                    z=CubicSpline(time_s, z - z[0]), rotation_y=CubicSpline(time_s, rotation - rotation[0]),
                    sled_x=CubicSpline(time_s, sled - sled[0]))


# model channel -> (reference table, reference column, unit, what)
COMPARED_CHANNELS = {
    "head_x_sled_mm": ("head", "x_disp_mm", "mm", "head CG x displacement (sled frame)"),
    "head_z_sled_mm": ("head", "z_disp_mm", "mm", "head CG z displacement (sled frame)"),
    "head_angle_deg": ("head", "y_rot_deg", "deg", "head sagittal rotation (flexion +, sled frame)"),
    "head_accel_x_g": ("head", "x_accel_g", "g", "head CG x acceleration (absolute, sled axes)"),
    "head_accel_z_g": ("head", "z_accel_g", "g", "head CG z acceleration (absolute, sled axes)"),
    "head_angular_accel_y_rad_per_s2": ("head", "y_rot_accel_rad_per_s2", "rad/s^2", "head angular acceleration (y)"),
}


def sled_pulse(t1_rows: pd.DataFrame, cfc: float = INPUT_CFC) -> tuple[np.ndarray, np.ndarray]:
    """The sled acceleration [m/s^2] of one NBDL frontal run (15 g or 8 g), on the data's time base [s]:
    T1 absolute x acceleration minus the second derivative of the T1 x displacement relative to the
    sled, CFC 60 filtered (the differentiated film displacement is noisy; the filter removes it).
    Negative = deceleration (the sled brakes, the occupant moves forward relative to it)."""
    time_s = t1_rows["time_ms"].to_numpy(dtype=float) * 1e-3
    step = uniform_step(time_s)
    displacement = t1_rows["x_disp_mm"].to_numpy(dtype=float) * 1e-3
    relative_acceleration = np.gradient(np.gradient(displacement, time_s), time_s)
    absolute = t1_rows["x_accel_g"].to_numpy(dtype=float) * G_STANDARD
    return time_s, cfc_filter(absolute - relative_acceleration, step, cfc)


def lateral_pulse_shape(t1_rows: pd.DataFrame, peak_g: float, side: str):
    """The lateral T1 pulse of the 7 g lateral case: a LABELLED ASSUMPTION, no lateral sled data
    being public here. Shape: the NBDL 15 g frontal mean sled pulse (:func:`sled_pulse` of the
    mean rows), scaled to ``peak_g``; direction: T1 accelerated toward ``side`` ('left' = +y), so
    the head lags toward the other side. Returns a :class:`spine_model.loading.pulses.Pulse` along y."""
    from spine_model.loading.pulses import Pulse  # local: pulses does not depend on nbdl

    if side not in ("left", "right"):
        raise ValueError(f"lateral pulse side must be 'left' or 'right', got {side!r}")
    time_s, sled = sled_pulse(t1_rows)
    shape = -sled / np.max(-sled)  # the deceleration as a positive shape with peak 1
    shape[shape < 0.0] = 0.0
    sign = 1.0 if side == "left" else -1.0
    return Pulse(time_s, sign * peak_g * G_STANDARD * shape,
                 f"{peak_g:g} g lateral toward the {side} (shape: NBDL 15 g frontal mean sled pulse)", axis=1)
