"""Tests of spine_model.validation.rating: ISO/TS 18571 scores via objective-rating-metrics, grades, peak errors.

The signals are analytic shapes (half-sine pulses), not reference data. The first ISO call of the
session compiles the package's DTW with numba (a few seconds); the signals are kept at 0.1 s
(1001 samples at 10 kHz) so every later call is fast.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from spine_model.validation import rating as R

T_END_S = 0.1


def half_sine(t, start=0.02, duration=0.05, amplitude=1.0):
    """Half-sine pulse of ``duration`` starting at ``start`` (0 elsewhere)."""
    t = np.asarray(t, dtype=float)
    inside = (t >= start) & (t <= start + duration)
    return np.where(inside, amplitude * np.sin(np.pi * (t - start) / duration), 0.0)


@pytest.fixture(scope="module")
def grid():
    return np.arange(1001) * 1e-4  # 0 .. 0.1 s at 10 kHz


# ---------------------------------------------------------------------------------------------
# ISO 18571 scores
# ---------------------------------------------------------------------------------------------
def test_identical_signals_score_one_everywhere(grid):
    y = half_sine(grid)
    scores = R.iso18571_scores(grid, y, grid, y)
    assert set(scores) == set(R.SCORE_KEYS)
    for key, value in scores.items():
        assert value == pytest.approx(1.0, abs=1e-9), key


def test_time_shift_lowers_phase_but_not_magnitude(grid):
    ref = half_sine(grid)
    shift_s = 0.008
    shifted = half_sine(grid, start=0.02 + shift_s)
    scores = R.iso18571_scores(grid, ref, grid, shifted)
    # package rule: phase = (eps_p N - |n_shift|) / (eps_p N), eps_p = 0.2, N = 1001 samples
    expected_phase = (0.2 * grid.size - shift_s / R.ISO_DT_S) / (0.2 * grid.size)
    assert scores["phase"] == pytest.approx(expected_phase, abs=0.01)
    assert scores["phase"] < 0.7
    assert scores["magnitude"] > 0.97  # same shape after the phase shift is removed
    assert scores["overall"] < 0.95


def test_scaled_copy_lowers_magnitude_and_keeps_phase(grid):
    ref = half_sine(grid)
    scores = R.iso18571_scores(grid, ref, grid, 1.5 * ref)
    assert scores["phase"] == pytest.approx(1.0, abs=1e-12)  # scaling does not shift
    assert scores["magnitude"] < 0.7
    assert scores["corridor"] < 0.8  # zero baseline before and after the pulse still scores 1
    assert R.iso18571_rating(scores["overall"]) != "excellent"


@pytest.mark.parametrize("make", [lambda t, y: -y, lambda t, y: 3.0 * y + 0.5,
                                  lambda t, y: y + 0.3 * np.sin(2 * np.pi * 180 * t),
                                  lambda t, y: half_sine(t, start=0.045, duration=0.02)])
def test_scores_stay_in_unit_interval(grid, make):
    ref = half_sine(grid)
    scores = R.iso18571_scores(grid, ref, grid, make(grid, ref))
    for key, value in scores.items():
        assert 0.0 <= value <= 1.0, (key, value)
        assert math.isfinite(value)


def test_resampling_onto_common_grid(grid):
    # the same smooth pulse sampled at 1 kHz (reference) and at an irregular rate over a longer
    # range (model): after resampling onto the common 10 kHz grid the two are nearly identical
    t_ref = np.arange(0.0, 0.1 + 1e-12, 1e-3)
    t_mod = np.sort(np.concatenate([np.linspace(-0.01, 0.12, 900), [0.0505]]))
    scores = R.iso18571_scores(t_ref, half_sine(t_ref), t_mod, half_sine(t_mod))
    assert scores["overall"] > 0.97
    assert scores["phase"] == pytest.approx(1.0)


def test_common_grid_is_uniform_10khz_over_the_overlap():
    g = R.common_grid(np.array([0.0, 0.05]), np.array([0.01, 0.2]))
    assert g[0] == pytest.approx(0.01)
    assert g[-1] == pytest.approx(0.05)
    assert g.size == 401
    assert np.allclose(np.diff(g), 1e-4)
    g2 = R.common_grid(np.array([0.0, 0.05]), np.array([0.0, 0.05]), t_start_s=0.02, t_end_s=0.03)
    assert (g2[0], g2.size) == (pytest.approx(0.02), 101)


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------
def test_bad_inputs_raise_with_messages(grid):
    y = half_sine(grid)
    t_back = grid.copy()
    t_back[10] = t_back[9]
    with pytest.raises(ValueError, match="strictly increasing"):
        R.iso18571_scores(t_back, y, grid, y)
    y_nan = y.copy()
    y_nan[5] = np.nan
    with pytest.raises(ValueError, match="model: values contain NaN"):
        R.iso18571_scores(grid, y, grid, y_nan)
    with pytest.raises(ValueError, match="at least 20"):
        R.iso18571_scores(grid, y, grid + 0.0995, y)  # 0.5 ms overlap
    with pytest.raises(ValueError, match="do not overlap"):
        R.iso18571_scores(grid, y, grid + 1.0, y)
    with pytest.raises(ValueError, match="1001 samples but values have 1000"):
        R.iso18571_scores(grid, y[:-1], grid, y)
    with pytest.raises(ValueError, match="reference is constant"):
        R.iso18571_scores(grid, np.zeros_like(grid), grid, y)
    with pytest.raises(ValueError, match="max_samples"):
        R.iso18571_scores(grid, y, grid, y, max_samples=500)
    with pytest.raises(ValueError, match="seconds"):  # times in ms by mistake: 100 s of signal
        R.iso18571_scores(grid * 1e3, y, grid * 1e3, y)


# ---------------------------------------------------------------------------------------------
# Grades
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("score, grade", [
    (1.0, "excellent"), (0.9400001, "excellent"), (0.94, "good"), (0.8000001, "good"), (0.80, "fair"),
    (0.5800001, "fair"), (0.58, "poor"), (0.0, "poor")])
def test_rating_bands_at_edges(score, grade):
    assert R.iso18571_rating(score) == grade


@pytest.mark.parametrize("bad", [1.2, -0.1, float("nan")])
def test_rating_rejects_out_of_range(bad):
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        R.iso18571_rating(bad)


# ---------------------------------------------------------------------------------------------
# Peak and scalar errors
# ---------------------------------------------------------------------------------------------
def test_peak_errors_on_half_sines():
    t = np.arange(0.0, 101.0)  # ms, 1 ms steps: both peaks fall on a sample
    ref = half_sine(t, start=0.0, duration=100.0)             # peak 1.0 at 50 ms
    model = half_sine(t, start=5.0, duration=100.0, amplitude=1.2)  # peak 1.2 at 55 ms
    out = R.peak_errors(t, ref, t, model, sign=+1)
    assert out["reference_peak"] == pytest.approx(1.0)
    assert out["model_peak"] == pytest.approx(1.2)
    assert out["peak_error"] == pytest.approx(0.2)
    assert out["relative_peak_error"] == pytest.approx(0.2)
    assert out["reference_peak_time"] == pytest.approx(50.0)
    assert out["model_peak_time"] == pytest.approx(55.0)
    assert out["peak_time_error"] == pytest.approx(5.0)  # positive: the model peaks later


def test_peak_errors_minimum_and_sign():
    t = np.arange(0.0, 101.0)
    ref = -half_sine(t, start=10.0, duration=60.0, amplitude=2.0)   # min -2 at 40 ms
    model = -half_sine(t, start=0.0, duration=60.0, amplitude=1.0)  # min -1 at 30 ms
    out = R.peak_errors(t, ref, t, model, sign=-1)
    assert (out["reference_peak"], out["model_peak"]) == (pytest.approx(-2.0), pytest.approx(-1.0))
    assert out["relative_peak_error"] == pytest.approx(-0.5)  # half the magnitude
    assert out["peak_error"] == pytest.approx(1.0)
    assert out["peak_time_error"] == pytest.approx(-10.0)
    # sign=+1 on the same signals finds the (zero) maxima instead
    assert R.peak_errors(t, ref, t, model, sign=+1)["reference_peak"] == pytest.approx(0.0)
    assert math.isnan(R.peak_errors(t, ref, t, model, sign=+1)["relative_peak_error"])
    with pytest.raises(ValueError, match="sign must be"):
        R.peak_errors(t, ref, t, model, sign=0)
    with pytest.raises(ValueError, match="strictly increasing"):
        R.peak_errors(t[::-1], ref, t, model)


def test_relative_error():
    assert R.relative_error(1.5, 1.0) == pytest.approx(0.5)
    assert R.relative_error(-4.0, -2.0) == pytest.approx(1.0)
    assert R.relative_error(0.0, 3.0) == pytest.approx(-1.0)
    with pytest.raises(ValueError, match="reference is 0"):
        R.relative_error(1.0, 0.0)
    with pytest.raises(ValueError, match="finite"):
        R.relative_error(float("nan"), 1.0)
