"""Signal processing used on measured inputs and on outputs compared with measurements.

``cfc_filter`` is the channel-frequency-class filter of SAE J211-1 (rev. March 1995), Appendix C:
a 2-pole Butterworth low-pass run forward and then backward over the data (4 poles, zero phase),
with the corner frequency chosen so that the pair meets the CFC corridor (-3 dB near 1.65 CFC Hz:
the digital design frequency is 2.0775 CFC). CFC 60 is the class SAE J211 gives for sled
acceleration; CFC 180 for head angular acceleration; CFC 1000 for head linear acceleration.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import lfilter, lfilter_zi


class SignalError(ValueError):
    """A signal cannot be processed (bad sampling, non-finite samples)."""


def cfc_filter(values, time_step_s: float, cfc: float) -> np.ndarray:
    """Zero-phase SAE J211 CFC filter of uniformly sampled ``values`` (sample spacing in seconds).

    The filter starts from the first (and, backward, the last) sample value, so a signal at rest at
    its ends is not disturbed there.
    """
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or len(values) < 3:
        raise SignalError(f"cfc_filter: expected a 1-D signal of at least 3 samples, got shape {values.shape}")
    if not np.all(np.isfinite(values)):
        raise SignalError("cfc_filter: the signal has non-finite samples")
    if not (time_step_s > 0 and cfc > 0):
        raise SignalError(f"cfc_filter: time step {time_step_s} s and CFC {cfc} must be > 0")
    if 2.0775 * cfc * time_step_s >= 0.5:
        raise SignalError(f"cfc_filter: CFC {cfc} needs a sampling rate above {2 * 2.0775 * cfc:.0f} Hz, "
                          f"got {1 / time_step_s:.0f} Hz")
    omega_d = 2.0 * np.pi * cfc * 2.0775
    omega_a = np.tan(omega_d * time_step_s / 2.0)
    denominator = 1.0 + np.sqrt(2.0) * omega_a + omega_a ** 2
    a0 = omega_a ** 2 / denominator
    a1, a2 = 2.0 * a0, a0
    b1 = -2.0 * (omega_a ** 2 - 1.0) / denominator
    b2 = (-1.0 + np.sqrt(2.0) * omega_a - omega_a ** 2) / denominator

    numerator, denominator_coefficients = [a0, a1, a2], [1.0, -b1, -b2]
    initial_state = lfilter_zi(numerator, denominator_coefficients)

    def one_pass(x: np.ndarray) -> np.ndarray:
        # start at rest at the first sample (unit DC gain), so the ends are not disturbed
        return lfilter(numerator, denominator_coefficients, x, zi=initial_state * x[0])[0]

    return one_pass(one_pass(values)[::-1])[::-1]


def uniform_step(time_s) -> float:
    """The sample spacing of a uniformly sampled time base; raises if it is not uniform."""
    time_s = np.asarray(time_s, dtype=float)
    steps = np.diff(time_s)
    if len(steps) == 0 or np.any(steps <= 0):
        raise SignalError("time base must increase strictly")
    step = float(np.median(steps))
    if np.max(np.abs(steps - step)) > 1e-6 * step + 1e-12:
        raise SignalError(f"time base is not uniform (steps {steps.min():.3g}..{steps.max():.3g} s)")
    return step
