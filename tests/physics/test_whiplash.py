"""Bench-top whiplash response: the paper's findings as tolerance-band regression tests.

The bands are the config's (config/config.yaml, ``tolerances``), each with its stated source, so
the tests and the report judge against the same numbers.
"""
import numpy as np
import pandas as pd
import pytest

from spine_model.validation import rows as validation
from spine_model.cases.whiplash import run_whiplash
from spine_model.cases.config import REPO, load_config
from spine_model.loading.pulses import triangular_pulse
from spine_model.mbs.simulate import SolverSettings

CONFIG = load_config(REPO / "config" / "config.yaml")
TOLERANCES = CONFIG["tolerances"]
REGRESSION = REPO / "tests" / "regression" / "whiplash_8.5g_none_metrics.csv"


def findings(whiplash_8g5):
    series, metrics, _ = whiplash_8g5
    rows = validation.whiplash_findings(series, metrics, TOLERANCES, "whiplash_8.5g_none", 105.0)
    return {r["quantity"]: r for r in rows}


# Known deficiency (report "Findings" page, issue 11): with the posterior bony contacts the C-shape
# timing and the time of peak extension are reproduced, but the head drops more than "about 6 cm":
# -124.5 mm against the -75..-45 mm band since the upper cervical extension beyond 1 N m takes
# Nightingale 2007's increments (-109 mm with the near-rigid fitted wall before, -86.7 mm before
# the calibration beyond the neutral zone).
# strict=True: the day it passes, the marker must go.
HEAD_DROP_TOO_LARGE = pytest.mark.xfail(strict=True, reason="8.5 g head drop -124.5 mm, below the -75 mm band")


@pytest.mark.parametrize("quantity", [
    pytest.param("minimum head z (vertical) displacement", marks=HEAD_DROP_TOO_LARGE),
    "head x at the end of the pulse",
    "head z at the end of the pulse",
    "net rotation C0-C1..C2-C3 at 60 ms (S-shape, upper flexed)",
    "net rotation C5-C6..C7-T1 at 60 ms (S-shape, lower extended)",
    "time the upper levels (C0-C3) turn from flexion to extension",
    "time of maximum head extension",
    "levels in extension at peak head extension (C-shape)",
    "head rotation when head x first reaches -10 mm",
])
def test_paper_finding_at_8g5(whiplash_8g5, quantity):
    row = findings(whiplash_8g5)[quantity]
    assert row["status"] == "pass", (f"{quantity}: model {row['model']:.3g} {row['unit']} outside "
                                     f"[{row['lower']}, {row['upper']}] ({row['source']})")


def test_regression_against_stored_metrics(whiplash_8g5):
    """Key 8.5 g metrics against the stored values (tests/regression), 2 % or 0.5 unit tolerance."""
    _, metrics, _ = whiplash_8g5
    stored = pd.read_csv(REGRESSION, comment="#").set_index("metric")["value"]
    current = metrics.set_index("metric")["value"]
    for name, value in stored.items():
        assert current[name] == pytest.approx(value, rel=0.02, abs=0.5), name


def test_response_grows_with_pulse_level(model):
    coarse = SolverSettings(end_time=0.2, step_size=2e-4, output_period=1e-3)
    peaks = {}
    for peak in (2.5, 4.5, 6.5):
        _, metrics, _ = run_whiplash(model, triangular_pulse(peak, 105.0), coarse, case=f"{peak}g")
        peaks[peak] = metrics.set_index("metric")["value"]
    for name, sign in [("peak_head_extension_deg", 1), ("min_head_x_mm", -1), ("min_head_z_mm", -1)]:
        values = [sign * peaks[p][name] for p in sorted(peaks)]
        assert np.all(np.diff(values) > 0), (name, values)
