#!/usr/bin/env python
"""Calibrate the closed-loop neck-muscle controller on the NBDL 8 g mean input.

Usage::

    python scripts/calibrate_controller.py [--stages screen nelder-mead] [--max-evaluations 45]
                                           [--out spine_model/model/data/nbdl_controller_calibration.csv]
    python scripts/calibrate_controller.py --validate nbdl15g_frontal   # the calibrated defaults on 15 g

Target: the NBDL 8 g frontal point-wise mean head curves (reference_data/nbdl8g_frontal), the six
head channels of :data:`spine_model.loading.nbdl.COMPARED_CHANNELS`; fit measure: the ISO/TS 18571 overall
score of each channel (spine_model.validation.rating), objective: their mean (maximised; the minimum is
reported too). The model: the calibrated passive neck of spine_model/model/data, T1 driven by the 8 g mean
T1 motion, the 72 HYOID muscles under :class:`spine_model.mbs.musculature.NeckController`
(cases.run_nbdl_frontal).

Search (the neck was recalibrated beyond the neutral zone after the first grid calibration, whose
rows are in the git history of the output table): stage 'screen' runs the new otolith-type gain
K_a over :data:`SCREEN` with the other parameters at :data:`START`; stage 'nelder-mead' runs a
Nelder-Mead simplex over all six parameters from the best row so far, the parameters scaled by
:data:`STEP` (the initial simplex edges) and held within :data:`BOUNDS` (a point outside is
clipped onto them before it is run); stage 'start' runs the config defaults only. The muscle
paths are the config's (``nbdl.curved_muscle_paths``, column ``curved_muscle_paths``; rows of the
other paths are kept but never reused or chosen). Every evaluated point is one row of the output
table (the table is rewritten after each run, so a stopped search keeps its rows); the best row's
parameters (of the config's paths) are the defaults of ``nbdl.controller`` in workflow/schemas/config.schema.yaml
(tests/physics/test_nbdl_muscles.py checks they agree). NBDL 15 g is not used here: it is the validation
(``--validate`` only reports it).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model import REPO


from spine_model.io import atomic_write_text

PARAMETERS = ("head_angle_gain", "head_rate_gain", "length_gain", "delay_ms", "co_contraction",
              "head_acceleration_gain")
#: start: the defaults calibrated on the previous passive neck (K_p [1/rad], K_d [s/rad],
#: K_l [1/l_opt], delay [ms], co-contraction [-], K_a [1/g])
START = {"head_angle_gain": 0.5, "head_rate_gain": 0.4, "length_gain": 1.0, "delay_ms": 20.0,
         "co_contraction": 0.02, "head_acceleration_gain": 0.0}
#: initial simplex edge of each parameter (also its scale in the search)
STEP = {"head_angle_gain": 0.5, "head_rate_gain": 0.4, "length_gain": 1.0, "delay_ms": 10.0,
        "co_contraction": 0.03, "head_acceleration_gain": 0.05}
#: search bounds. Gains >= 0 (a negative gain inverts the reflex); delay: ASSUMPTION 10-60 ms, the
#: range of the neural delays the literature notes describe as effective (activation 25-50 ms after
#: onset matters, Wittek et al. 2001), without a published value for this model;
#: co-contraction up to 0.2 (the tonic solve must still hold the head upright)
BOUNDS = {"head_angle_gain": (0.0, 5.0), "head_rate_gain": (0.0, 4.0), "length_gain": (0.0, 10.0),
          "delay_ms": (10.0, 60.0), "co_contraction": (0.01, 0.2), "head_acceleration_gain": (0.0, 1.0)}
SCREEN = {"head_acceleration_gain": [0.0, 0.05, 0.1, 0.2]}
TARGET = "nbdl8g_frontal"
OUT = REPO / "spine_model" / "model" / "data" / "nbdl_controller_calibration.csv"


def controller_of(gains: dict):
    from spine_model.mbs.musculature import NeckController
    return NeckController(gains["head_angle_gain"], gains["head_rate_gain"], gains["length_gain"],
                          gains["delay_ms"] * 1e-3, gains["co_contraction"],
                          head_acceleration_gain=gains["head_acceleration_gain"])


def curved_default() -> bool:
    """The config default of ``nbdl.curved_muscle_paths`` (the muscle paths the cases run with)."""
    from spine_model.cases.config import validate_config
    return bool(validate_config({})["nbdl"]["curved_muscle_paths"])


def evaluate(gains: dict, target: str = TARGET, subject: str = "mean", curved: bool | None = None) -> dict:
    """ISO 18571 overall scores of one parameter set on the input of ``subject`` (a run or the
    mean) of ``target``, against the same subject's head curves; ``curved``: the curved muscle
    paths of spine_model.mbs.muscle_via (default: the config's ``nbdl.curved_muscle_paths``)."""
    from spine_model.loading import nbdl
    from spine_model.validation import rating
    from spine_model.cases.volunteer import run_nbdl_frontal
    from spine_model.model.parameters import resolve_model
    from spine_model.mbs.simulate import SimulationError, SolverSettings

    from spine_model.mbs.muscle_via import model_curved_paths

    curved = curved_default() if curved is None else curved
    head, t1 = nbdl.read_nbdl(REPO / "reference_data" / target)
    motion = nbdl.t1_motion(nbdl.subject_rows(t1, subject), subject)
    start = time.perf_counter()
    row = {**gains, "curved_muscle_paths": curved}
    model = resolve_model()
    try:
        series, metrics, info = run_nbdl_frontal(model, motion, SolverSettings(end_time=0.299),
                                                 controller=controller_of(gains), case=f"calibration {gains}",
                                                 muscle_paths=model_curved_paths(model) if curved else None)
    except SimulationError as error:
        row.update(status=f"failed: {error}", wall_s=time.perf_counter() - start)
        return row
    target_rows = nbdl.subject_rows(head, subject)
    for channel, (_, column, _, _) in nbdl.COMPARED_CHANNELS.items():
        row[f"iso_{channel}"] = rating.iso18571_scores(target_rows["time_ms"].to_numpy() * 1e-3,
                                                      target_rows[column].to_numpy(),
                                                      series["time_ms"].to_numpy() * 1e-3,
                                                      series[channel].to_numpy())["overall"]
    scores = [row[f"iso_{c}"] for c in nbdl.COMPARED_CHANNELS]
    values = dict(zip(metrics["metric"], metrics["value"]))
    row.update(iso_mean=float(np.mean(scores)), iso_min=float(np.min(scores)),
               peak_head_flexion_deg=values["peak_head_flexion_deg"],
               time_peak_head_flexion_ms=values["time_peak_head_flexion_ms"],
               max_force_ratio=info.max_force_ratio, **rest_posture(info.rest), status="ok",
               wall_s=time.perf_counter() - start)
    return row


def rest_posture(rest) -> dict:
    """The muscle-held rest posture the run starts from: head pitch and the C1-C2 and C4-C5
    rotations [deg] (the rest state has two branches, docs/diagnosis_nbdl_controller.md)."""
    return {"rest_head_pitch_deg": rest.head_pitch_deg, "rest_C1-C2_deg": rest.level_rotation_deg["C1-C2"],
            "rest_C4-C5_deg": rest.level_rotation_deg["C4-C5"]}


def fill_rest_postures(search: "Search") -> None:
    """Add the rest posture to rows that lack it (a static solve each, no impact run)."""
    from spine_model import G_STANDARD
    from spine_model.loading.posture import muscle_rest_state
    from spine_model.model.parameters import resolve_model

    model = resolve_model()
    for row in search.rows:
        if row["status"] == "ok" and not np.isfinite(row.get("rest_C1-C2_deg", np.nan)):
            _, _, rest = muscle_rest_state(model, controller_of(row), G_STANDARD, "calibration rest")
            row.update(rest_posture(rest))
    search.write()


def clipped(gains: dict) -> dict:
    """The parameter set held within :data:`BOUNDS` (rounded to 4 significant digits, so that the
    table shows what was run)."""
    return {k: float(f"{min(max(gains[k], BOUNDS[k][0]), BOUNDS[k][1]):.4g}") for k in PARAMETERS}


class Search:
    """Evaluated points (one table row each, cached by parameter set), written after every run."""

    def __init__(self, out: Path, keep: pd.DataFrame | None = None):
        self.out = out
        self.rows = [] if keep is None else keep.drop(columns=["target"], errors="ignore").to_dict("records")
        for row in self.rows:  # rows before the curved paths ran the straight HYOID paths
            if not isinstance(row.get("curved_muscle_paths"), (bool, np.bool_)):
                row["curved_muscle_paths"] = str(row.get("curved_muscle_paths")).lower() == "true"
        self.curved = curved_default()

    def run(self, stage: str, gains: dict) -> dict:
        gains = clipped(gains)
        for row in self.rows:
            if row["curved_muscle_paths"] == self.curved and all(np.isclose(row[k], gains[k]) for k in PARAMETERS):
                return row
        row = {"stage": stage, **evaluate(gains, curved=self.curved)}
        print(f"{stage}: {gains} -> iso_mean {row.get('iso_mean', float('nan')):.4f} "
              f"({row['status'][:60]}, {row['wall_s']:.0f} s)", flush=True)
        self.rows.append(row)
        self.write()
        return row

    def best(self) -> dict:
        """The best row of the current muscle paths (:attr:`curved`)."""
        ok = [r for r in self.rows if r["status"] == "ok" and r["curved_muscle_paths"] == self.curved]
        return max(ok, key=lambda r: r["iso_mean"])

    def write(self) -> None:
        table = pd.DataFrame(self.rows)
        table.insert(0, "target", f"{TARGET} mean (scripts/calibrate_controller.py)")
        table = table.sort_values("iso_mean", ascending=False, na_position="last")
        atomic_write_text(self.out, table.to_csv(index=False, float_format="%.6g", lineterminator="\n"))


def screen(search: Search) -> None:
    for name, values in SCREEN.items():
        for value in values:
            search.run("screen", {**START, name: value})


def nelder_mead(search: Search, max_evaluations: int) -> None:
    """Nelder-Mead on -(mean ISO score) in the scaled parameters; a failed run scores 0."""
    from scipy.optimize import minimize

    best = search.best()
    x0 = np.array([best[k] / STEP[k] for k in PARAMETERS])
    simplex = np.vstack([x0] + [x0 + np.eye(len(x0))[i] for i in range(len(x0))])

    def objective(x):
        row = search.run("nelder-mead", {k: v * STEP[k] for k, v in zip(PARAMETERS, x)})
        return -row["iso_mean"] if row["status"] == "ok" else 0.0

    minimize(objective, x0, method="Nelder-Mead",
             options={"initial_simplex": simplex, "maxfev": max_evaluations, "xatol": 0.05, "fatol": 1e-3})


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--stages", nargs="+", default=["screen", "nelder-mead"], choices=["start", "screen", "nelder-mead"],
                    help="start: the config defaults only (the simplex start when no row of the current paths exists)")
    ap.add_argument("--max-evaluations", type=int, default=45, help="Nelder-Mead function evaluations")
    ap.add_argument("--keep", action="store_true", help="keep the rows of an existing --out table")
    ap.add_argument("--fill-rest", action="store_true", help="add the rest posture to kept rows without it")
    ap.add_argument("--validate", default=None, help="only run the config defaults on this series (no search)")
    ap.add_argument("--validation-out", type=Path, default=None, help="--validate: table of the runs")
    ap.add_argument("--subjects", nargs="+", default=["mean"], help="--validate: inputs to run (runs or 'mean')")
    args = ap.parse_args(argv)
    if args.validate:
        from spine_model.cases.config import validate_config
        gains = validate_config({})["nbdl"]["controller"]
        rows = []
        for subject in args.subjects:
            rows.append({"series": args.validate, "subject": subject,
                         **evaluate({k: gains[k] for k in PARAMETERS}, args.validate, subject)})
            print(pd.Series(rows[-1]).to_string(), flush=True)
        if args.validation_out is not None:
            atomic_write_text(args.validation_out, pd.DataFrame(rows).to_csv(index=False, float_format="%.6g",
                                                                             lineterminator="\n"))
        return 0
    search = Search(args.out, pd.read_csv(args.out) if args.keep and args.out.exists() else None)
    if args.fill_rest:
        fill_rest_postures(search)
        return 0
    if "start" in args.stages:
        from spine_model.cases.config import validate_config
        defaults = validate_config({})["nbdl"]["controller"]
        search.run("start", {k: defaults[k] for k in PARAMETERS})
    if "screen" in args.stages:
        screen(search)
    if "nelder-mead" in args.stages:
        nelder_mead(search, args.max_evaluations)
    print(pd.DataFrame(search.rows).sort_values("iso_mean", ascending=False).head(5).to_string())
    return 0


if __name__ == "__main__":
    sys.exit(main())
