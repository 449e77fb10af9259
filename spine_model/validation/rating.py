"""Objective rating of time histories (ISO/TS 18571) and simple peak / scalar errors.

ISO/TS 18571 ("Road vehicles - Objective rating metric for non-ambiguous signals") rates a model
signal against a reference signal with four scores in [0, 1] - corridor, phase, magnitude and
slope - and their weighted sum, the overall score (weights 0.4 / 0.2 / 0.2 / 0.2). The scores are
computed by the MIT-licensed reference implementation ``objective-rating-metrics`` 1.3 (VSI TU
Graz, class ``objective_rating_metrics.rating.ISO18571``) with its default (ISO) parameters; this
module only prepares the signals the way that implementation requires:

- both signals as (n, 2) arrays [time in s, value] of *equal length on the same time grid*
  (the package does not interpolate: it raises ``CurveLengthError`` otherwise);
- sampled at 10 kHz (its docstring: "time vector in [s] with sampling frequency of 10 kHz"; the
  slope score smooths the derivative over 9 samples and the phase / DTW windows are fractions of the
  sample count, so the scores depend on the sampling rate and are ISO-conformant only at 10 kHz);
- memory: the magnitude score builds a full n x n distance matrix (scipy ``cdist``) and a DTW
  cost matrix of the same size, i.e. about 16 n^2 bytes (400 MB at n = 5001, 0.5 s at 10 kHz),
  hence :data:`MAX_SAMPLES`.

The first call in a process takes several seconds (numba compiles the DTW of ``dtwalign``); later
calls take about 0.5 s for 3000 samples. The package is imported lazily, so importing this module
costs nothing (``dtwalign`` imports ``matplotlib.pyplot`` and ``seaborn`` when it is loaded).

Units: whatever the caller uses, except that times passed to :func:`iso18571_scores` are in
seconds (the 10 kHz grid is defined in seconds). :func:`peak_errors` works in any time unit.
"""
from __future__ import annotations

import math

import numpy as np

ISO_SAMPLING_HZ = 10_000.0
"""Sampling rate of the common grid [Hz] (objective-rating-metrics 1.3 / ISO/TS 18571)."""

ISO_DT_S = 1.0 / ISO_SAMPLING_HZ
"""Step of the common grid [s]."""

MIN_SAMPLES = 20
"""Fewest grid samples accepted (2 ms at 10 kHz): the slope score needs >= 9 samples for its 9-point
smoothing, and a shorter window makes the phase search (20 % of the samples) meaningless."""

MAX_SAMPLES = 5001
"""Most grid samples accepted by default (0.5 s at 10 kHz; about 400 MB for the magnitude score's
n x n matrices). Pass ``max_samples`` to :func:`iso18571_scores` to allow more."""

SCORE_KEYS = ("corridor", "phase", "magnitude", "slope", "overall")

# ISO/TS 18571:2014 grades of the overall score R (sliding scale): excellent R > 0.94,
# good 0.80 < R <= 0.94, fair 0.58 < R <= 0.80, poor R <= 0.58. objective-rating-metrics 1.3
# computes the scores only and contains no grade table (its rating.py and METADATA were checked),
# so the bands are quoted from the standard, not from the package.
ISO_GRADE_BANDS = (("excellent", 0.94), ("good", 0.80), ("fair", 0.58))
"""(grade, exclusive lower bound) from the best grade down; below the last bound: ``poor``."""


# ---------------------------------------------------------------------------------------------
# Input checks
# ---------------------------------------------------------------------------------------------
def _signal(time, values, what: str) -> tuple[np.ndarray, np.ndarray]:
    """Check one signal: 1-D, equal lengths, >= 2 samples, finite, time strictly increasing."""
    t = np.asarray(time, dtype=float)
    y = np.asarray(values, dtype=float)
    if t.ndim != 1 or y.ndim != 1:
        raise ValueError(f"{what}: time and values must be 1-D, got shapes {t.shape} and {y.shape}")
    if t.size != y.size:
        raise ValueError(f"{what}: time has {t.size} samples but values have {y.size}")
    if t.size < 2:
        raise ValueError(f"{what}: need at least 2 samples, got {t.size}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"{what}: time contains NaN or inf (first at index {int(np.argmin(np.isfinite(t)))})")
    if not np.all(np.isfinite(y)):
        raise ValueError(f"{what}: values contain NaN or inf (first at index {int(np.argmin(np.isfinite(y)))})")
    steps = np.diff(t)
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0))
        raise ValueError(f"{what}: time must be strictly increasing; t[{i}] = {t[i]:g} is followed by "
                         f"t[{i + 1}] = {t[i + 1]:g}")
    return t, y


def common_grid(time_ref_s, time_model_s, dt_s: float = ISO_DT_S, t_start_s: float | None = None,
                t_end_s: float | None = None) -> np.ndarray:
    """Uniform grid ``t_start + k dt`` (k = 0, 1, ...) covering the common interval of two signals.

    The interval is [max of the two start times, min of the two end times], optionally narrowed by
    ``t_start_s`` / ``t_end_s``; the last grid point is the last one <= the interval end (to 1e-9 dt).
    No extrapolation: a grid point always lies inside both signals' time ranges.
    """
    t_ref = np.asarray(time_ref_s, dtype=float)
    t_mod = np.asarray(time_model_s, dtype=float)
    start = max(t_ref[0], t_mod[0])
    end = min(t_ref[-1], t_mod[-1])
    if t_start_s is not None:
        if t_start_s < start:
            raise ValueError(f"t_start_s = {t_start_s:g} s lies before the common interval [{start:g}, {end:g}] s")
        start = float(t_start_s)
    if t_end_s is not None:
        if t_end_s > end:
            raise ValueError(f"t_end_s = {t_end_s:g} s lies after the common interval [{start:g}, {end:g}] s")
        end = float(t_end_s)
    if end <= start:
        raise ValueError(f"the signals do not overlap in time: reference [{t_ref[0]:g}, {t_ref[-1]:g}] s, "
                         f"model [{t_mod[0]:g}, {t_mod[-1]:g}] s, evaluation interval [{start:g}, {end:g}] s")
    n = int(math.floor((end - start) / dt_s + 1e-9)) + 1
    return start + dt_s * np.arange(n)


# ---------------------------------------------------------------------------------------------
# ISO/TS 18571
# ---------------------------------------------------------------------------------------------
def iso18571_scores(time_ref_s, reference, time_model_s, model, t_start_s: float | None = None,
                    t_end_s: float | None = None, max_samples: int = MAX_SAMPLES) -> dict[str, float]:
    """ISO/TS 18571 scores of ``model`` against ``reference``: a dict with keys ``corridor``,
    ``phase``, ``magnitude``, ``slope``, ``overall``, each a float in [0, 1] (1 = identical).

    Grid rule: both signals are linearly interpolated (``numpy.interp``) onto one uniform 10 kHz
    grid (step :data:`ISO_DT_S` = 0.1 ms) starting at the later of the two start times and ending at
    the last grid point not after the earlier of the two end times (see :func:`common_grid`;
    ``t_start_s`` / ``t_end_s`` narrow the interval). ISO/TS 18571 requires both signals at the
    same sampling rate over the same interval; objective-rating-metrics 1.3 requires equal-length
    arrays sampled at 10 kHz. The scores are computed with the package's ISO defaults and are not
    rounded (the package rounds to 3 digits unless asked not to).

    Times in seconds, strictly increasing; values in any unit (the same for both signals).

    Raises ValueError for non-1-D input, unequal time / value lengths, NaN or inf, time not strictly
    increasing, no overlap, an overlap shorter than :data:`MIN_SAMPLES` grid samples, more than
    ``max_samples`` samples, or a constant signal on the grid (the cross-correlation used by the
    phase score, and for a constant reference the corridor width, are undefined).
    """
    t_ref, y_ref = _signal(time_ref_s, reference, "reference")
    t_mod, y_mod = _signal(time_model_s, model, "model")
    grid = common_grid(t_ref, t_mod, ISO_DT_S, t_start_s, t_end_s)
    if grid.size < MIN_SAMPLES:
        raise ValueError(f"the common time interval [{grid[0]:g}, {grid[-1]:g}] s gives {grid.size} samples at "
                         f"{ISO_SAMPLING_HZ:g} Hz; ISO 18571 rating needs at least {MIN_SAMPLES} "
                         f"({(MIN_SAMPLES - 1) * ISO_DT_S * 1e3:g} ms). Are the times in seconds?")
    if grid.size > max_samples:
        raise ValueError(f"the common time interval gives {grid.size} samples at {ISO_SAMPLING_HZ:g} Hz, more than "
                         f"max_samples = {max_samples} (the magnitude score needs ~16 n^2 bytes: "
                         f"{16 * grid.size ** 2 / 1e9:.1f} GB); narrow t_start_s / t_end_s or raise max_samples. "
                         "Are the times in seconds?")
    ref_on_grid = np.interp(grid, t_ref, y_ref)
    mod_on_grid = np.interp(grid, t_mod, y_mod)
    for what, values in (("reference", ref_on_grid), ("model", mod_on_grid)):
        if np.ptp(values) == 0.0:
            raise ValueError(f"{what} is constant ({values[0]:g}) on the evaluation interval; the ISO 18571 "
                             "phase score (cross-correlation) is undefined for a constant signal")

    from objective_rating_metrics.rating import ISO18571  # lazy: numba, pyplot, seaborn

    rater = ISO18571(np.column_stack([grid, ref_on_grid]), np.column_stack([grid, mod_on_grid]), dt=ISO_DT_S)
    raw = {"corridor": rater.corridor_rating(ndigits=-1), "phase": rater.phase_rating(ndigits=-1),
           "magnitude": rater.magnitude_rating(ndigits=-1), "slope": rater.slope_rating(ndigits=-1),
           "overall": rater.overall_rating(ndigits=-1)}
    # the package's scores lie in [0, 1] by construction; clip only floating-point round-off
    return {key: float(min(1.0, max(0.0, float(raw[key])))) for key in SCORE_KEYS}


def iso18571_rating(overall: float) -> str:
    """ISO/TS 18571 grade of an overall score: ``excellent`` (R > 0.94), ``good`` (0.80 < R <= 0.94),
    ``fair`` (0.58 < R <= 0.80) or ``poor`` (R <= 0.58).

    Bands: ISO/TS 18571:2014 sliding scale (see :data:`ISO_GRADE_BANDS`; objective-rating-metrics 1.3
    has no grade table). Raises ValueError for a score outside [0, 1] or NaN.
    """
    value = float(overall)
    if not (0.0 <= value <= 1.0):  # also catches NaN
        raise ValueError(f"ISO 18571 overall score must lie in [0, 1], got {overall!r}")
    for grade, lower in ISO_GRADE_BANDS:
        if value > lower:
            return grade
    return "poor"


# ---------------------------------------------------------------------------------------------
# Peak and scalar errors
# ---------------------------------------------------------------------------------------------
def relative_error(model: float, reference: float) -> float:
    """(model - reference) / reference, as a fraction: +0.5 means the model is 1.5 times the
    reference (for a negative reference too: -4 against -2 is +1.0, twice the magnitude).

    Raises ValueError when the reference is 0 (undefined) or either value is not finite.
    """
    m, r = float(model), float(reference)
    if not (math.isfinite(m) and math.isfinite(r)):
        raise ValueError(f"relative_error: model ({model!r}) and reference ({reference!r}) must be finite")
    if r == 0.0:
        raise ValueError("relative_error: the reference is 0, a relative error is undefined; "
                         f"report the absolute error instead (model - reference = {m:g})")
    return (m - r) / r


def peak_errors(time_ref, reference, time_model, model, sign: int = +1) -> dict[str, float]:
    """Peak of each signal and their differences.

    ``sign = +1`` takes each signal's maximum, ``sign = -1`` its minimum (e.g. peak extension when
    flexion is positive). Peaks are sample values (no interpolation between samples), searched over
    each signal's whole given time range; on ties the first sample counts. Returns
    ``model_peak``, ``reference_peak``, ``peak_error`` (model - reference, value unit),
    ``relative_peak_error`` (:func:`relative_error`, NaN when the reference peak is 0),
    ``model_peak_time``, ``reference_peak_time`` and ``peak_time_error`` (model - reference; in
    the unit of the time arrays: positive = the model peaks later).
    """
    if sign not in (+1, -1):
        raise ValueError(f"peak_errors: sign must be +1 (maximum) or -1 (minimum), got {sign!r}")
    t_ref, y_ref = _signal(time_ref, reference, "reference")
    t_mod, y_mod = _signal(time_model, model, "model")
    i_ref = int(np.argmax(sign * y_ref))
    i_mod = int(np.argmax(sign * y_mod))
    ref_peak, mod_peak = float(y_ref[i_ref]), float(y_mod[i_mod])
    return {
        "model_peak": mod_peak,
        "reference_peak": ref_peak,
        "peak_error": mod_peak - ref_peak,
        "relative_peak_error": relative_error(mod_peak, ref_peak) if ref_peak != 0.0 else float("nan"),
        "model_peak_time": float(t_mod[i_mod]),
        "reference_peak_time": float(t_ref[i_ref]),
        "peak_time_error": float(t_mod[i_mod] - t_ref[i_ref]),
    }
