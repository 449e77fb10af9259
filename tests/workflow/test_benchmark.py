"""spine_model/studies/benchmark.py: the reference workload, the accuracy tolerances and the step-size
convergence table (make bench)."""
import math
from pathlib import Path

import pytest

from spine_model import REPO
from spine_model.cases.config import load_config
from spine_model.studies import benchmark



def test_metric_tolerances_are_those_of_issue_14():
    """0.5 deg for angles, 0.5 mm for displacements, 1 % for every other metric."""
    assert benchmark.metric_tolerance("deg") == ("absolute", 0.5)
    assert benchmark.metric_tolerance("mm") == ("absolute", 0.5)
    for unit in ("N", "ms", "-"):
        assert benchmark.metric_tolerance(unit) == ("relative", 0.01)


def test_reference_workload_runs_and_grows_with_the_step_count():
    """The fixed reference chain solves; 10x the steps take longer (timing: a loose check only)."""
    short = min(benchmark.reference_chain_seconds(30) for _ in range(3))
    long = benchmark.reference_chain_seconds(300)
    assert math.isfinite(short) and short > 0.0
    assert long > short


def test_convergence_table_compares_every_metric_with_the_smallest_step():
    """On a short 8.5 g run (20 ms): the smallest step is the reference (zero error, within), every
    metric appears at every step, errors are value - reference and the verdict follows the
    tolerance; the summary counts the metrics outside."""
    config = load_config(REPO / "config" / "config.yaml")
    config["whiplash"]["end_time_ms"] = 20.0
    table, summary = benchmark.convergence_table(config, steps_ms=(0.2, 0.1))
    assert set(table["step_ms"]) == {0.1, 0.2}
    reference = table[table["step_ms"] == 0.1]
    assert (reference["error"].abs() < 1e-12).all() and reference["within"].all()
    coarse = table[table["step_ms"] == 0.2].set_index("metric")
    assert set(coarse.index) == set(reference["metric"])
    assert (coarse["error"] - (coarse["value"] - coarse["reference_value"])).abs().max() < 1e-12
    bound = [t * (abs(r) if k == "relative" else 1.0)
             for t, r, k in zip(coarse["tolerance"], coarse["reference_value"], coarse["tolerance_kind"])]
    assert ((coarse["error"].abs() <= bound) == coarse["within"]).all()
    rows = summary.set_index("step_ms")
    assert rows.loc[0.1, "outside_tolerance"] == 0
    assert rows.loc[0.2, "outside_tolerance"] == int((~coarse["within"]).sum())
    assert rows.loc[0.2, "steps"] == 100 and rows.loc[0.1, "newton_per_step"] >= 1.0


def test_nbdl_rows_are_the_pipeline_cases_with_and_without_the_controlled_muscles():
    """A 20 ms NBDL 8 g mean run each way: the row names the pipeline's case, counts the steps of
    the configured step size, and its total (with the static equilibria) contains the solver time."""
    config = load_config(REPO / "config" / "config.yaml")
    config["nbdl"]["end_time_ms"] = 20.0
    model = benchmark.model_for(config)
    for muscles, case in ((True, "nbdl8g_frontal_mean"), (False, "nbdl8g_frontal_mean_nomuscles")):
        row = benchmark.bench_nbdl(config, model, "8g", muscles)
        assert row["case"] == case
        assert row["steps"] == round(20.0 / config["solver"]["step_size_ms"])
        assert 0.0 < row["wall_s"] <= row["total_s"]
