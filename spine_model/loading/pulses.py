"""T1 acceleration pulses: the paper's triangular bench-top pulse, half-sine and trapezoidal pulses
given by their velocity change, and measured pulses from CSV.

A pulse is a function a(t) [m/s^2] -> 3-vector in the global frame (x anterior), zero after its
last sample. CSV pulses: a header naming the time column with its unit (``time_ms`` or ``time_s``)
and the acceleration column with its unit (``accel_g`` or ``accel_m_per_s2``); optional ``#``
comment lines before the header; a UTF-8 byte-order mark (as spreadsheets write) is accepted, other
separators than ',' are named in the error.

Implausible pulses (too long, too weak or too strong for a sled test, or longer than the simulated
time) give a loud :class:`PulseWarning`: usually a unit error in the file's header.
"""
from __future__ import annotations

import csv
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spine_model import G_STANDARD
from spine_model.logs import LoudWarning

TIME_UNITS = {"time_ms": 1e-3, "time_s": 1.0}
ACCELERATION_UNITS = {"accel_g": G_STANDARD, "accel_m_per_s2": 1.0}


# Plausible sled pulses (ASSUMPTION: bounds of a loud warning, not of an error, since a deliberate
# test may pass them): the whiplash and NBDL sled tests of the sources peak at 2.5 ... 15 g and last
# about 0.1 ... 0.3 s (paper: 2.5-8.5 g, 105 ms; reference_data/nbdl15g_frontal: 15 g, 299 ms).
MIN_PLAUSIBLE_PEAK_G = 0.5  # below: hardly a crash pulse (an accel_m_per_s2 column holding g is 9.81x too weak)
MAX_PLAUSIBLE_PEAK_G = 50.0  # the schema's maximum of whiplash.peaks_g (an accel_g column holding m/s^2 is 9.81x too strong)
MAX_PLAUSIBLE_DURATION_S = 2.0  # the schema's maximum simulated time, 2000 ms (a time_s column holding ms is 1000x too long)
SEPARATORS = {";": "semicolon", "\t": "tab", "|": "vertical bar"}


class PulseError(ValueError):
    """A pulse definition or pulse file is invalid; the message names file, line and expectation."""


class PulseWarning(LoudWarning):
    """A pulse is implausible for a sled test (probably a unit error); the run goes on."""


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


def pulse_concerns(pulse: Pulse, end_time_s: float | None = None, intrinsic: bool = True) -> list[str]:
    """Why ``pulse`` looks implausible for a sled test (empty when it does not); ``end_time_s``: the
    simulated time [s], which the pulse should not outlast; ``intrinsic`` False: only that check."""
    concerns = []
    duration = float(pulse.time_s[-1])
    if intrinsic and duration > MAX_PLAUSIBLE_DURATION_S:
        concerns.append(f"the pulse lasts {duration:g} s, longer than any sled pulse (< {MAX_PLAUSIBLE_DURATION_S:g} s): "
                        "does a time_s column hold milliseconds? (then name it time_ms)")
    if end_time_s is not None and duration > end_time_s * (1 + 1e-9):
        concerns.append(f"the pulse extends to {duration * 1e3:g} ms, past the simulated time {end_time_s * 1e3:g} ms: "
                        "its rest is not applied")
    peak = pulse.peak_g
    if intrinsic and peak < MIN_PLAUSIBLE_PEAK_G:
        concerns.append(f"the pulse peaks at {peak:.3g} g, implausibly weak for a crash pulse (< {MIN_PLAUSIBLE_PEAK_G:g} g): "
                        "does an accel_m_per_s2 column hold g, or is the scale wrong?")
    if intrinsic and peak > MAX_PLAUSIBLE_PEAK_G:
        concerns.append(f"the pulse peaks at {peak:.3g} g, implausibly strong for a whiplash sled (> {MAX_PLAUSIBLE_PEAK_G:g} g): "
                        "does an accel_g column hold m/s^2, or is the scale wrong?")
    return concerns


def warn_if_implausible(pulse: Pulse, end_time_s: float | None = None, context: str = "pulse",
                        intrinsic: bool = True) -> list[str]:
    """Issue a :class:`PulseWarning` for every concern of :func:`pulse_concerns`; returns the concerns."""
    concerns = pulse_concerns(pulse, end_time_s, intrinsic)
    for concern in concerns:
        warnings.warn(f"{context}: {pulse.label}: IMPLAUSIBLE PULSE: {concern}", PulseWarning, stacklevel=2)
    return concerns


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


KMH = 1.0 / 3.6  # [m/s] per km/h
HALF_SINE_SAMPLES = 2001
"""Samples of a half-sine pulse: the tabulated pulse is interpolated linearly, so its velocity change
falls short of the exact sine's by about (pi / (n - 1))^2 / 12 of it (2e-7 for 2001 samples)."""


def _positive(value, name: str, context: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise PulseError(f"{context}: {name} must be a number, got {value!r}") from None
    if not (math.isfinite(number) and number > 0):
        raise PulseError(f"{context}: {name} must be a finite number > 0, got {value!r}")
    return number


def _peak_or_duration(peak_g, duration_ms, context: str) -> None:
    if (peak_g is None) == (duration_ms is None):
        raise PulseError(f"{context}: give exactly one of peak_g and duration_ms (the velocity change fixes the "
                         f"other), got peak_g={peak_g!r}, duration_ms={duration_ms!r}")


def half_sine_pulse(delta_v_m_per_s: float, peak_g: float | None = None, duration_ms: float | None = None,
                    context: str = "half-sine pulse") -> Pulse:
    """a(t) = A sin(pi t / T) for 0 <= t <= T, 0 after: a half sine of velocity change
    delta_v = 2 A T / pi [m/s], given with its peak A (``peak_g``) or its duration T (``duration_ms``).
    Tabulated at :data:`HALF_SINE_SAMPLES` points (the peak is a sample, exactly ``peak_g``)."""
    delta_v = _positive(delta_v_m_per_s, "delta_v", context)
    _peak_or_duration(peak_g, duration_ms, context)
    if peak_g is not None:
        peak = _positive(peak_g, "peak_g", context) * G_STANDARD
        duration = math.pi * delta_v / (2.0 * peak)
    else:
        duration = _positive(duration_ms, "duration_ms", context) * 1e-3
        peak = math.pi * delta_v / (2.0 * duration)
    time_s = np.linspace(0.0, duration, HALF_SINE_SAMPLES)
    acceleration = peak * np.sin(np.pi * time_s / duration)
    acceleration[[0, -1]] = 0.0
    return Pulse(time_s, acceleration, f"half-sine {delta_v / KMH:g} km/h, {peak / G_STANDARD:.3g} g, "
                                       f"{duration * 1e3:.4g} ms")


def trapezoidal_pulse(delta_v_m_per_s: float, rise_ms: float, fall_ms: float, peak_g: float | None = None,
                      duration_ms: float | None = None, context: str = "trapezoidal pulse") -> Pulse:
    """A trapezoid: linear rise from 0 to the plateau A over ``rise_ms``, plateau, linear fall to 0
    over ``fall_ms``; duration T = rise + plateau + fall and velocity change
    delta_v = A (T - (rise + fall) / 2) [m/s]. Given with A (``peak_g``: then T follows) or T
    (``duration_ms``: then A follows); rise or fall may be 0 (a step)."""
    delta_v = _positive(delta_v_m_per_s, "delta_v", context)
    _peak_or_duration(peak_g, duration_ms, context)
    ramps = []
    for value, name in ((rise_ms, "rise_ms"), (fall_ms, "fall_ms")):
        try:
            ramp = float(value)
        except (TypeError, ValueError):
            raise PulseError(f"{context}: {name} must be a number >= 0, got {value!r}") from None
        if not (math.isfinite(ramp) and ramp >= 0):
            raise PulseError(f"{context}: {name} must be a finite number >= 0, got {value!r}")
        ramps.append(ramp * 1e-3)
    rise, fall = ramps
    if peak_g is not None:
        peak = _positive(peak_g, "peak_g", context) * G_STANDARD
        plateau = delta_v / peak - 0.5 * (rise + fall)
        if plateau < 0:
            raise PulseError(f"{context}: with peak_g {peak_g:g} the ramps alone ({rise_ms:g} + {fall_ms:g} ms) "
                             f"change the velocity by {0.5 * peak * (rise + fall) / KMH:.4g} km/h, more than "
                             f"delta_v {delta_v / KMH:.4g} km/h; expected shorter ramps, a lower peak or a larger delta_v")
    else:
        duration = _positive(duration_ms, "duration_ms", context) * 1e-3
        plateau = duration - rise - fall
        if plateau < 0:
            raise PulseError(f"{context}: rise_ms + fall_ms ({rise_ms:g} + {fall_ms:g} ms) exceed duration_ms "
                             f"{duration_ms:g}; expected rise + fall <= duration")
        peak = delta_v / (duration - 0.5 * (rise + fall))
    corners = np.array([0.0, rise, rise + plateau, rise + plateau + fall])
    values = np.array([0.0, peak, peak, 0.0])
    keep = np.concatenate([[True], np.diff(corners) > 0])  # a zero ramp or plateau: one sample less
    time_s, acceleration = corners[keep], values[keep]
    if rise == 0:  # a step at t = 0: the sample at t = 0 holds the plateau
        acceleration[0] = peak
    if fall == 0:  # a step down at the end: the plateau lasts to the last sample
        acceleration[-1] = peak
    return Pulse(time_s, acceleration, f"trapezoid {delta_v / KMH:g} km/h, {peak / G_STANDARD:.3g} g, "
                                       f"{corners[-1] * 1e3:.4g} ms (rise {rise_ms:g}, fall {fall_ms:g} ms)")


def velocity_change(pulse: Pulse) -> np.ndarray:
    """v(t) [m/s] at the pulse's samples: the exact integral of the linearly interpolated acceleration."""
    steps = np.diff(pulse.time_s)
    return np.concatenate([[0.0], np.cumsum(0.5 * (pulse.acceleration[1:] + pulse.acceleration[:-1]) * steps)])


INPUT_COLUMNS = ["time_ms", "accel_g", "velocity_m_per_s"]


def pulse_table(pulse: Pulse):
    """The pulse as written to ``results/cases/<case>/input.csv``: time [ms], acceleration [g] and
    velocity change [m/s] at its samples; :func:`read_pulse_csv` reads it back as the same pulse."""
    import pandas as pd
    return pd.DataFrame({"time_ms": pulse.time_s * 1e3, "accel_g": pulse.acceleration / G_STANDARD,
                         "velocity_m_per_s": velocity_change(pulse)}, columns=INPUT_COLUMNS)


def read_pulse_csv(path: Path, scale: float = 1.0) -> Pulse:
    """Read a measured pulse; raises :class:`PulseError` naming the file and line of any defect."""
    path = Path(path)
    if not path.is_file():
        raise PulseError(f"{path}: pulse file not found")
    try:
        # utf-8-sig: spreadsheets start a UTF-8 CSV with a byte-order mark, which would else stick to
        # the first column name
        with open(path, newline="", encoding="utf-8-sig") as stream:
            lines = [(number, line) for number, line in enumerate(stream, start=1)
                     if line.strip() and not line.lstrip().startswith("#")]
    except UnicodeDecodeError as error:
        raise PulseError(f"{path}: not a UTF-8 text file ({error}); save the CSV as UTF-8") from None
    if not lines:
        raise PulseError(f"{path}: empty pulse file; expected a header and at least two rows")
    header_line, header_text = lines[0]
    header = [name.strip() for name in next(csv.reader([header_text]))]
    if len(header) == 1:
        for separator, name in SEPARATORS.items():
            if separator in header_text:
                raise PulseError(f"{path}, line {header_line}: the fields are separated by '{separator}' ({name}); "
                                 "expected ',' (comma) with '.' as the decimal point, e.g. 'time_ms,accel_g'")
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
    pulse = Pulse(time_s, acceleration, f"{path.name}" + (f" x {scale:g}" if scale != 1.0 else ""))
    warn_if_implausible(pulse, context=str(path))
    return pulse
