"""Regenerate the stored regression files of tests/regression from a production run.

Run only after a deliberate model change, on the results of the production configuration
(`make report`, config/config.yaml), and say in the commit message why the values moved:

    .venv/bin/python scripts/update_regression.py --results results

- tests/regression/validation_status.csv: the status (with the model value and band) of every row of
  results/summary/validation.csv;
- tests/regression/whiplash_8.5g_none_metrics.csv: the 8.5 g metrics named in the stored file
  (the list of names is kept; the values are replaced).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from spine_model import REPO

REGRESSION = REPO / "tests" / "regression"


def header_of(path: Path) -> str:
    """The leading comment lines of a stored file (kept as they are)."""
    return "".join(line for line in path.read_text().splitlines(keepends=True) if line.startswith("#"))


def update(results: Path) -> None:
    validation = pd.read_csv(results / "summary" / "validation.csv")
    status_file = REGRESSION / "validation_status.csv"
    header = header_of(status_file)
    # the production value and band too: the test leaves out rows whose value sits on a band edge
    status_file.write_text(header + validation[["case", "quantity", "status", "model", "lower", "upper"]].to_csv(
        index=False, float_format="%.6g"))

    metrics_file = REGRESSION / "whiplash_8.5g_none_metrics.csv"
    stored = pd.read_csv(metrics_file, comment="#")
    metrics = pd.read_csv(results / "cases" / "whiplash_8.5g_none" / "metrics.csv").set_index("metric")
    missing = sorted(set(stored["metric"]) - set(metrics.index))
    if missing:
        raise SystemExit(f"{results}/cases/whiplash_8.5g_none/metrics.csv lacks the stored metrics {missing}")
    stored["value"] = [float(f"{metrics.loc[name, 'value']:.6g}") for name in stored["metric"]]
    metrics_file.write_text(header_of(metrics_file) + stored.to_csv(index=False))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=REPO / "results", help="results folder of a production run")
    update(parser.parse_args().results)


if __name__ == "__main__":
    main()
