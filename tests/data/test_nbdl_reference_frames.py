"""What the NBDL head displacements are measured from (spine_model.loading.nbdl.HEAD_DISPLACEMENT_REFERENCE),
decided by the data: a displacement and an acceleration of the same point satisfy a = x'' (+ the
sled deceleration in x), and the head CG stays at a neck's length from T1. Tolerances: the
Savitzky-Golay second derivative (41 samples, cubic) of the 0.0155 mm film quantisation leaves
about 0.2-0.5 g rms at 8 g; the hypotheses below differ by factors of 3-10."""

import numpy as np
import pandas as pd
import pytest
from scipy.signal import savgol_filter

from spine_model import G_STANDARD, REPO
from spine_model.loading.nbdl import (CORRIDOR, HEAD_DISPLACEMENT_REFERENCE, MEAN, NBDLDataError, head_relative_to_sled,
                                      read_nbdl, subject_ids, subject_rows)

DT_S = 0.5e-3


def _d2(y):
    return savgol_filter(y, 41, 3, deriv=2, delta=DT_S)


def _smooth(y):
    return savgol_filter(y, 41, 3)


def _raw(series):
    d = REPO / "reference_data" / series
    return pd.read_csv(d / "head.csv"), pd.read_csv(d / "t1.csv")


def _residual_g(series, add_t1: bool) -> tuple[float, float]:
    """rms over 30-200 ms and the runs of head a - x'' - sled (x) and a - z'' (z) [g]."""
    head, t1 = _raw(series)
    runs = subject_ids(t1)
    sled = np.median([_smooth(subject_rows(t1, r).x_accel_g.to_numpy() * G_STANDARD)
                      - _d2(subject_rows(t1, r).x_disp_mm.to_numpy() * 1e-3) for r in runs], axis=0)
    ex, ez = [], []
    for r in runs:
        h, t = subject_rows(head, r), subject_rows(t1, r)
        x = h.x_disp_mm.to_numpy() + (t.x_disp_mm.to_numpy() if add_t1 else 0.0)
        z = h.z_disp_mm.to_numpy() + (t.z_disp_mm.to_numpy() if add_t1 else 0.0)
        window = (h.time_ms >= 30) & (h.time_ms <= 200)
        ex.append((_smooth(h.x_accel_g.to_numpy() * G_STANDARD) - sled - _d2(x * 1e-3))[window])
        ez.append((_smooth(h.z_accel_g.to_numpy() * G_STANDARD) - _d2(z * 1e-3))[window])
    return (float(np.sqrt(np.mean(np.concatenate(ex) ** 2))) / G_STANDARD,
            float(np.sqrt(np.mean(np.concatenate(ez) ** 2))) / G_STANDARD)


def test_8g_head_displacements_are_sled_relative():
    as_given, plus_t1 = _residual_g("nbdl8g_frontal", False), _residual_g("nbdl8g_frontal", True)
    assert max(as_given) < 1.0, as_given            # found x 0.48 g, z 0.20 g
    assert min(plus_t1) > 3.0 * max(as_given), (as_given, plus_t1)
    assert HEAD_DISPLACEMENT_REFERENCE["nbdl8g_frontal"] == "sled"


def test_15g_head_displacements_are_relative_to_t1():
    as_given, plus_t1 = _residual_g("nbdl15g_frontal", False), _residual_g("nbdl15g_frontal", True)
    assert max(plus_t1) < 2.0, plus_t1               # found x 1.29 g, z 0.57 g
    assert min(as_given) > 3.0 * min(plus_t1) and max(as_given) > 3.0 * max(plus_t1), (as_given, plus_t1)
    assert HEAD_DISPLACEMENT_REFERENCE["nbdl15g_frontal"] == "t1"


@pytest.mark.parametrize("series", ["nbdl15g_frontal", "nbdl8g_frontal"])
def test_read_head_cg_stays_a_neck_length_from_t1(series):
    """With the sled-relative head displacements of read_nbdl, the head CG - T1 CG distance (the
    model's upright offset, 198 mm) stays within 140-250 mm in every run over 0-200 ms, the flexion
    phase (found 151-241 mm); the raw 15 g table, read as sled-relative, shrinks it to 55-104 mm.
    (After 200 ms some runs reach 300-465 mm at 15 g: not explained, noted in the diagnosis.)"""
    head, t1 = read_nbdl(REPO / "reference_data" / series)
    offset = np.array([0.0446, 0.1928])  # [m] head CG - T1 CG (x, z), spine_model geometry, upright
    for run in subject_ids(t1):
        h, t = subject_rows(head, run), subject_rows(t1, run)
        dx = (h.x_disp_mm - t.x_disp_mm).to_numpy() * 1e-3
        dz = (h.z_disp_mm - t.z_disp_mm).to_numpy() * 1e-3
        distance = np.hypot(offset[0] + dx, offset[1] + dz)[h.time_ms.to_numpy() <= 200.0] * 1e3
        assert 140.0 < distance.min() and distance.max() < 250.0, (series, run, distance.min(), distance.max())


def test_converted_mean_and_corridor_are_pointwise_statistics_of_the_runs():
    head, t1 = read_nbdl(REPO / "reference_data" / "nbdl15g_frontal")
    runs = subject_ids(t1)
    for column in ("x_disp_mm", "z_disp_mm"):
        v = np.column_stack([subject_rows(head, r)[column].to_numpy() for r in runs])
        scale = np.abs(v).max()
        np.testing.assert_allclose(subject_rows(head, MEAN)[column].to_numpy(), v.mean(axis=1), atol=2e-5 * scale)
        sd = v.std(axis=1, ddof=1)
        np.testing.assert_allclose(subject_rows(head, CORRIDOR[1])[column].to_numpy(), v.mean(axis=1) + sd,
                                   atol=2e-5 * scale)
    # channels other than the displacements are untouched
    raw, _ = _raw("nbdl15g_frontal")
    np.testing.assert_array_equal(head["y_rot_deg"].to_numpy(), raw["y_rot_deg"].to_numpy())


def test_unknown_series_or_reference_is_rejected(tmp_path):
    with pytest.raises(NBDLDataError, match="unknown NBDL series"):
        read_nbdl(tmp_path / "nbdl20g_frontal")
    head, t1 = _raw("nbdl8g_frontal")
    with pytest.raises(NBDLDataError, match="must be 'sled' or 't1'"):
        head_relative_to_sled(head, t1, "head")
