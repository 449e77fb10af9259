"""T1 acceleration pulses: the paper's triangular bench-top pulse and measured pulses from CSV.

A pulse is a function a(t) [m/s^2] -> 3-vector in the global frame (x anterior), zero after its
last sample. CSV pulses: a header naming the time column with its unit (``time_ms`` or ``time_s``)
and the acceleration column with its unit (``accel_g`` or ``accel_m_per_s2``); optional ``#``
comment lines before the header.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spine_model import G_STANDARD

TIME_UNITS = {"time_ms": 1e-3, "time_s": 1.0}
ACCELERATION_UNITS = {"accel_g": G_STANDARD, "accel_m_per_s2": 1.0}


class PulseError(ValueError):
    """A pulse definition or pulse file is invalid; the message names file, line and expectation."""


@dataclass(frozen=True)
class Pulse:
    """Tabulated base acceleration along one global axis (linear interpolation, zero outside the
    samples); the whiplash pulses act along x (anterior), the lateral NBDL pulse along y (left)."""

    time_s: np.ndarray
    acceleration: np.ndarray  # [m/s^2] along `axis`
    label: str
    axis: int = 0  # 0 x anterior, 1 y left, 2 z superior

    def __call__(self, t: float) -> np.ndarray:
        vector = np.zeros(3)
        vector[self.axis] = self.value(t)
        return vector

    def value(self, t: float) -> float:
        """Acceleration [m/s^2] along the pulse axis at time t [s]."""
        if t < self.time_s[0] or t > self.time_s[-1]:
            return 0.0
        return float(np.interp(t, self.time_s, self.acceleration))

    @property
    def peak_g(self) -> float:
        return float(np.max(np.abs(self.acceleration)) / G_STANDARD)


def triangular_pulse(peak_g: float, duration_ms: float, peak_time_ms: float | None = None) -> Pulse:
    """Triangle from 0 at t = 0 to ``peak_g`` at ``peak_time_ms`` (default: mid-pulse) back to 0."""
    if not (duration_ms > 0):
        raise PulseError(f"pulse duration must be > 0 ms, got {duration_ms}")
    if not (peak_g > 0):
        raise PulseError(f"pulse peak must be > 0 g, got {peak_g}")
    peak_time_ms = 0.5 * duration_ms if peak_time_ms is None else peak_time_ms
    if not (0 < peak_time_ms < duration_ms):
        raise PulseError(f"pulse peak time must lie inside (0, {duration_ms}) ms, got {peak_time_ms}")
    time_s = np.array([0.0, peak_time_ms, duration_ms]) * 1e-3
    acceleration = np.array([0.0, peak_g * G_STANDARD, 0.0])
    return Pulse(time_s, acceleration, f"triangular {peak_g:g} g, {duration_ms:g} ms")


def read_pulse_csv(path: Path, scale: float = 1.0) -> Pulse:
    """Read a measured pulse; raises :class:`PulseError` naming the file and line of any defect."""
    path = Path(path)
    if not path.is_file():
        raise PulseError(f"{path}: pulse file not found")
    with open(path, newline="") as stream:
        lines = [(number, line) for number, line in enumerate(stream, start=1)
                 if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise PulseError(f"{path}: empty pulse file; expected a header and at least two rows")
    header_line, header_text = lines[0]
    header = [name.strip() for name in next(csv.reader([header_text]))]
    time_column = [name for name in header if name in TIME_UNITS]
    accel_column = [name for name in header if name in ACCELERATION_UNITS]
    if len(time_column) != 1 or len(accel_column) != 1:
        raise PulseError(f"{path}, line {header_line}: header {header} must name exactly one time column "
                         f"({' or '.join(TIME_UNITS)}) and one acceleration column ({' or '.join(ACCELERATION_UNITS)})")
    time_index, accel_index = header.index(time_column[0]), header.index(accel_column[0])
    times, accelerations = [], []
    for number, text in lines[1:]:
        fields = next(csv.reader([text]))
        if len(fields) != len(header):
            raise PulseError(f"{path}, line {number}: expected {len(header)} fields, got {len(fields)}")
        values = []
        for index, column in ((time_index, time_column[0]), (accel_index, accel_column[0])):
            try:
                value = float(fields[index])
            except ValueError:
                raise PulseError(f"{path}, line {number}, column '{column}': expected a number, "
                                 f"got {fields[index]!r}") from None
            if not math.isfinite(value):
                raise PulseError(f"{path}, line {number}, column '{column}': value is {fields[index]!r}; "
                                 "expected a finite number")
            values.append(value)
        if times and values[0] <= times[-1][0]:
            raise PulseError(f"{path}, line {number}: time {values[0]} is not greater than the previous "
                             f"time {times[-1][0]} (line {times[-1][1]}); times must increase strictly")
        times.append((values[0], number))
        accelerations.append(values[1])
    if len(times) < 2:
        raise PulseError(f"{path}: expected at least two data rows, got {len(times)}")
    time_s = np.array([t for t, _ in times]) * TIME_UNITS[time_column[0]]
    if time_s[0] < 0:
        raise PulseError(f"{path}, line {times[0][1]}: the pulse must start at t >= 0")
    acceleration = np.array(accelerations) * ACCELERATION_UNITS[accel_column[0]] * scale
    return Pulse(time_s, acceleration, f"{path.name}" + (f" x {scale:g}" if scale != 1.0 else ""))
