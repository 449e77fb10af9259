#!/usr/bin/env python
"""Calibrate the closed-loop neck-muscle controller on the NBDL 8 g mean input (grid search).

Usage::

    python scripts/calibrate_controller.py [--processes 2] [--out spine_model/nbdl_controller_calibration.csv]

Target: the NBDL 8 g frontal point-wise mean head curves (reference_data/nbdl8g_frontal), the six
head channels of :data:`spine_model.nbdl.COMPARED_CHANNELS`; fit measure: the ISO/TS 18571 overall
score of each channel (spine_model.rating), objective: their mean (the minimum is reported too). The
model: the calibrated passive neck of spine_model/data, T1 driven by the 8 g mean T1 motion, the
72 HYOID muscles under :class:`spine_model.musculature.NeckController` (cases.run_nbdl_frontal).
Every grid point is one row of the output table (gains, scores, peak head flexion and its time,
wall time); the best row's gains are the defaults of ``nbdl.controller`` in
workflow/schemas/config.schema.yaml (tests/test_nbdl_muscles.py checks they agree). NBDL 15 g is
not used here: it is the validation.
"""
from __future__ import annotations

import argparse
import itertools
import sys
import time
from multiprocessing import Pool
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from spine_model.io import atomic_write_text  # noqa: E402

#: the grids, run in stages (all combinations within a stage); delay and co-contraction are
#: calibrated too (no published value is available here). Each stage refines the best region of the
#: one before (stage 1: the rate gain mattered most, a proportional gain of 2 made every result worse).
GRIDS = {
    1: {"head_angle_gain": [0.5, 1.0, 2.0],   # [1/rad]
        "head_rate_gain": [0.0, 0.1],         # [s/rad]
        "length_gain": [0.0, 0.5, 1.0],       # [1 / optimal fibre length]
        "delay_ms": [20.0],                   # [ms]
        "co_contraction": [0.02]},            # [-]
    2: {"head_angle_gain": [0.5],
        "head_rate_gain": [0.2, 0.4],
        "length_gain": [1.0],
        "delay_ms": [10.0, 20.0],
        "co_contraction": [0.02, 0.1]},
    # stage 2: the largest rate gain was best, co-contraction 0.1 worse than 0.02, the delay minor
    3: {"head_angle_gain": [0.25, 0.5],
        "head_rate_gain": [0.8, 1.6],
        "length_gain": [1.0],
        "delay_ms": [20.0],
        "co_contraction": [0.02]},
}
TARGET = "nbdl8g_frontal"
OUT = REPO / "spine_model" / "nbdl_controller_calibration.csv"


def evaluate(gains: dict) -> dict:
    """ISO 18571 overall scores of one gain set on the 8 g mean input."""
    from spine_model import nbdl, rating
    from spine_model.cases import run_nbdl_frontal
    from spine_model.musculature import NeckController
    from spine_model.parameters import resolve_model
    from spine_model.simulate import SimulationError, SolverSettings

    head, t1 = nbdl.read_nbdl(REPO / "reference_data" / TARGET)
    motion = nbdl.t1_motion(nbdl.subject_rows(t1, nbdl.MEAN), nbdl.MEAN)
    controller = NeckController(gains["head_angle_gain"], gains["head_rate_gain"], gains["length_gain"],
                                gains["delay_ms"] * 1e-3, gains["co_contraction"])
    start = time.perf_counter()
    row = dict(gains)
    try:
        series, metrics, _ = run_nbdl_frontal(resolve_model(), motion, SolverSettings(end_time=0.299),
                                              controller=controller, case=f"calibration {gains}")
    except SimulationError as error:
        row.update(status=f"failed: {error}", wall_s=time.perf_counter() - start)
        return row
    target = nbdl.subject_rows(head, nbdl.MEAN)
    for channel, (_, column, _, _) in nbdl.COMPARED_CHANNELS.items():
        row[f"iso_{channel}"] = rating.iso18571_scores(target["time_ms"].to_numpy() * 1e-3, target[column].to_numpy(),
                                                      series["time_ms"].to_numpy() * 1e-3,
                                                      series[channel].to_numpy())["overall"]
    scores = [row[f"iso_{c}"] for c in nbdl.COMPARED_CHANNELS]
    values = dict(zip(metrics["metric"], metrics["value"]))
    row.update(iso_mean=float(np.mean(scores)), iso_min=float(np.min(scores)),
               peak_head_flexion_deg=values["peak_head_flexion_deg"],
               time_peak_head_flexion_ms=values["time_peak_head_flexion_ms"], status="ok",
               wall_s=time.perf_counter() - start)
    return row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--processes", type=int, default=2)
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--stages", type=int, nargs="+", default=sorted(GRIDS), help="grid stages to run")
    ap.add_argument("--append", type=Path, default=None,
                    help="a table of earlier stages (this script's output) whose rows are kept")
    args = ap.parse_args(argv)
    grid = [{"stage": stage, **dict(zip(GRIDS[stage], values))}
            for stage in args.stages for values in itertools.product(*GRIDS[stage].values())]
    with Pool(args.processes) as pool:
        rows = pool.map(_evaluate_staged, grid, chunksize=1)
    table = pd.DataFrame(rows)
    table.insert(0, "target", f"{TARGET} mean (scripts/calibrate_controller.py)")
    if args.append is not None:
        earlier = pd.read_csv(args.append, comment="#")
        if "target" not in earlier:
            earlier.insert(0, "target", table["target"].iloc[0])
        if "stage" not in earlier:
            earlier.insert(1, "stage", 1)
        table = pd.concat([earlier[earlier["stage"].isin(set(earlier["stage"]) - set(args.stages))], table],
                          ignore_index=True)
    table = table.sort_values("iso_mean", ascending=False, na_position="last")
    atomic_write_text(args.out, table.to_csv(index=False, float_format="%.6g", lineterminator="\n"))
    print(table.head(5).to_string())
    return 0


def _evaluate_staged(point: dict) -> dict:
    gains = {k: v for k, v in point.items() if k != "stage"}
    return {"stage": point["stage"], **evaluate(gains)}


if __name__ == "__main__":
    sys.exit(main())
