"""Benchmark: seconds per case (one whiplash, one segment case) and the whole pipeline from clean.

Usage: python -m spine_model.studies.benchmark [--out results/benchmark.csv] [--skip-pipeline] [--skip-convergence]
Writes rows: case, simulated_s, steps, wall_s, cores, note, total_s (with set-up / equilibria where
given), reference_s (the fixed reference workload with the same steps, :func:`reference_chain_seconds`,
timed right after the case) and ratio = wall_s / reference_s (total_ratio = total_s / reference_s):
the ratio holds on a loaded machine. The muscle cases: whiplash 8.5 g passive and active, NBDL 15 g
and 8 g mean with the controlled neck muscles (:func:`bench_nbdl`).
The whole-pipeline row runs `snakemake --cores 2` in a temporary copy of the repository (so
results/ here is untouched). The jobs of the last pipeline run in this tree are added from their
Snakemake benchmark files (results/benchmarks/*.tsv), where present. Beside --out:
benchmark_convergence.csv (every 8.5 g whiplash metric at h = 0.05 ... 1 ms against the 0.05 ms
run, with the tolerance of :func:`metric_tolerance`) and benchmark_convergence_summary.csv (per
step: wall time, reference, Newton iterations, metrics outside their tolerance).
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from spine_model import G_STANDARD, REPO
from spine_model.loading import nbdl
from spine_model.cases.volunteer import run_lateral, run_nbdl_frontal
from spine_model.cases.whiplash import run_whiplash
from spine_model.cases.segment import segment_response, vertical_loading
from spine_model.cases.config import load_config
from spine_model.io import atomic_write_csv
from spine_model.cases.whiplash import run_whiplash_muscles
from spine_model.cases.whole_spine import run_rear_impact
from spine_model.cases.writer import controller_for, excitation_for, model_for, nbdl_muscle_paths, solver_settings
from spine_model.loading.pulses import triangular_pulse


REFERENCE_CHAIN_BODIES = 9


def reference_chain_seconds(steps: int, end_time: float = 0.3) -> float:
    """Wall time [s] of the fixed reference workload: a pure-Exudyn chain of 9 rigid bodies (0.5 kg,
    2 cm apart) joined to the ground and to each other by 8 linear 6-DOF
    RigidBodySpringDampers (no user functions), loaded by a constant 8.5 g mass-proportional load
    along x, integrated with fixed solver settings (generalized-alpha, spectral radius 0.8, modified
    Newton with Exudyn's default tolerances, one thread) over ``steps`` steps. Timed in the same process as a case, the ratio case / chain
    holds on a loaded machine where the absolute seconds do not."""
    import numpy as np
    import exudyn as exu
    import exudyn.utilities  # noqa: F401  (registers mbs.Create* helpers)

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    previous = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0])
    stiffness = np.diag([1e6, 1e6, 1e6, 20.0, 20.0, 20.0])  # [N/m, Nm/rad]
    inertia = exu.utilities.RigidBodyInertia(mass=0.5, inertiaTensor=np.diag([2e-4, 2e-4, 3e-4]))  # [kg, kg m^2]
    for i in range(REFERENCE_CHAIN_BODIES):
        position = [0.0, 0.0, 0.02 * (i + 1)]
        body = mbs.CreateRigidBody(inertia=inertia, referencePosition=position, gravity=[-8.5 * 9.81, 0.0, 0.0])
        mbs.CreateRigidBodySpringDamper(itemNumbers=[previous, body], localPosition0=[0.0, 0.0, 0.01],
                                        localPosition1=[0.0, 0.0, -0.01], stiffness=stiffness,
                                        damping=0.005 * stiffness, useGlobalFrame=False)
        previous = body
    mbs.Assemble()
    # fixed solver settings (Exudyn's Newton defaults), independent of the production settings, so
    # that the workload stays the same when those change
    ss = exu.SimulationSettings()
    ss.timeIntegration.numberOfSteps = steps
    ss.timeIntegration.endTime = end_time
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.8
    ss.timeIntegration.newton.useModifiedNewton = True
    ss.timeIntegration.verboseMode = 0
    ss.solution.file.write = False
    ss.parallel.numberOfThreads = 1
    start = time.perf_counter()
    mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    wall = time.perf_counter() - start
    return wall


class RowsWithReference(list):
    """Benchmark rows; appending a dynamic case's row times the reference workload with the same
    step count and simulated time right away (the load of a shared machine drifts) and adds
    ``reference_s`` and ``ratio`` = wall_s / reference_s (and ``total_ratio`` = total_s / reference_s
    where the row has a total with set-up and equilibria)."""

    def append(self, row: dict) -> None:
        steps, simulated = row.get("steps"), row.get("simulated_s")
        if simulated and steps and simulated > 0:
            reference = reference_chain_seconds(int(steps), float(simulated))
            row = {**row, "reference_s": round(reference, 3), "ratio": round(row["wall_s"] / reference, 2)}
            if row.get("total_s"):
                row["total_ratio"] = round(row["total_s"] / reference, 2)
        super().append(row)


def bench_cases(config: dict) -> list[dict]:
    model = model_for(config)
    settings = solver_settings(config)
    rows = RowsWithReference()
    start = time.perf_counter()
    _, _, info = run_whiplash(model, triangular_pulse(8.5, 105.0), settings, case="whiplash_8.5g_none")
    rows.append({"case": "whiplash_8.5g_none", "simulated_s": settings.end_time, "steps": info.steps,
                 "wall_s": round(info.wall_seconds, 3), "cores": 1, "total_s": round(time.perf_counter() - start, 3),
                 "note": (f"solver only, h = {settings.step_size * 1e3:g} ms, generalized-alpha, one thread; "
                          f"{info.newton_iterations / info.steps:.2f} Newton iterations per step, "
                          f"{info.jacobians} Jacobians; total_s: build, solve and results tables")})
    for state in ("passive", "active"):
        start = time.perf_counter()
        _, _, info = run_whiplash_muscles(model, triangular_pulse(8.5, 105.0), settings, state, excitation_for(config),
                                          case=f"whiplash_8.5g_{state}")
        total = time.perf_counter() - start
        rows.append({"case": f"whiplash_8.5g_{state}", "simulated_s": settings.end_time, "steps": info.steps,
                     "wall_s": round(info.wall_seconds, 3), "cores": 1, "total_s": round(total, 3),
                     "note": f"solver only, 72 muscles; {total:.1f} s with the static muscle equilibrium and set-up"})
    start = time.perf_counter()
    segment = config["segment"]
    segment_response(model, segment["level"], "extension", segment["shear_force_N"], segment["moment_Nm"],
                     segment["load_steps"])
    rows.append({"case": f"segment_{segment['level'].replace('-', '')}_extension", "simulated_s": 0.0,
                 "steps": segment["load_steps"], "wall_s": round(time.perf_counter() - start, 3), "cores": 1,
                 "note": "static, build + solve"})
    for series, muscles in (("15g", True), ("8g", True), ("15g", False)):
        rows.append(bench_nbdl(config, model, series, muscles))
    _, t1 = nbdl.read_nbdl(REPO / "reference_data" / "nbdl15g_frontal")
    mean_rows = nbdl.subject_rows(t1, nbdl.MEAN)
    lateral_settings = solver_settings(config)
    lateral_settings.end_time = config["lateral"]["end_time_ms"] * 1e-3
    _, _, info = run_lateral(model, nbdl.lateral_pulse_shape(mean_rows, config["lateral"]["peak_g"], "left"),
                             lateral_settings, case="nbdl7g_lateral_left_nomuscles")
    rows.append({"case": "nbdl7g_lateral_left_nomuscles", "simulated_s": lateral_settings.end_time, "steps": info.steps,
                 "wall_s": round(info.wall_seconds, 3), "cores": 1, "note": "solver only, without muscles, one thread"})
    rear_settings = solver_settings(config)
    rear_settings.end_time = config["whole_spine"]["end_time_ms"] * 1e-3
    _, _, info = run_rear_impact(model, triangular_pulse(4.5, config["whole_spine"]["pulse_duration_ms"]),
                                 rear_settings, case="rear_impact_whole_spine_4.5g")
    rows.append({"case": "rear_impact_sacrum_driven_4.5g", "simulated_s": rear_settings.end_time, "steps": info.steps,
                 "wall_s": round(info.wall_seconds, 3), "cores": 1,
                 "note": "whole spine C0-S1 (25 bodies), solver only, one thread"})
    start = time.perf_counter()
    _, _, info = run_rear_impact(model, triangular_pulse(4.5, config["whole_spine"]["pulse_duration_ms"]),
                                 rear_settings, case="rear_impact_whole_spine_4.5g_passive", muscles="passive")
    rows.append({"case": "rear_impact_sacrum_driven_4.5g_passive", "simulated_s": rear_settings.end_time,
                 "steps": info.steps, "wall_s": round(info.wall_seconds, 3), "cores": 1,
                 "note": ("whole spine with 126 thoracolumbar muscles, solver only, one thread; "
                          f"{time.perf_counter() - start:.1f} s with the static muscle equilibrium and set-up")})
    start = time.perf_counter()
    vertical_loading(model, config["vertical"]["max_force_N"], "compression", config["vertical"]["load_steps"])
    rows.append({"case": "vertical_compression", "simulated_s": 0.0, "steps": config["vertical"]["load_steps"],
                 "wall_s": round(time.perf_counter() - start, 3), "cores": 1, "note": "static, build + solve"})
    return rows


def bench_nbdl(config: dict, model, series: str, muscles: bool) -> dict:
    """The NBDL frontal case of the mean T1 input of ``series`` ('15g' or '8g') as the pipeline runs it
    (pipeline.write_nbdl_case without writing): with the 72 neck muscles under the closed-loop
    controller (case nbdl<series>_frontal_mean; total_s adds the tonic activation and the static
    muscle equilibrium) or without them (..._nomuscles: the postural moments, after the static
    gravity equilibrium)."""
    nbdl_config = config["nbdl"]
    _, t1 = nbdl.read_nbdl(REPO / "reference_data" / f"nbdl{series}_frontal")
    motion = nbdl.t1_motion(nbdl.subject_rows(t1, nbdl.MEAN), nbdl.MEAN, cfc=nbdl_config["input_cfc"])
    settings = solver_settings(config, nbdl_config["end_time_ms"])
    case = f"nbdl{series}_frontal_mean" + ("" if muscles else "_nomuscles")
    start = time.perf_counter()
    _, _, info = run_nbdl_frontal(model, motion, settings, gravity=G_STANDARD if nbdl_config["gravity"] else 0.0,
                                  case=case, postural_hold=nbdl_config["postural_hold"],
                                  controller=controller_for(config) if muscles else None,
                                  muscle_paths=nbdl_muscle_paths(config, model) if muscles else None)
    total = time.perf_counter() - start
    what = ("72 muscles under the controller; total_s with the tonic activation and the static muscle equilibrium"
            if muscles else "without muscles (postural moments); total_s with the static gravity equilibrium")
    return {"case": case, "simulated_s": settings.end_time, "steps": info.steps, "wall_s": round(info.wall_seconds, 3),
            "cores": 1, "total_s": round(total, 3), "note": f"solver only, driven T1, one thread, {what}"}


CONVERGENCE_STEPS_MS = (0.05, 0.1, 0.2, 0.5, 1.0)


def metric_tolerance(unit: str) -> tuple[str, float]:
    """Accuracy a production step must keep on a whiplash metric (issue 14): 0.5 deg for angles,
    0.5 mm for displacements, 1 % of the reference value for every other metric (forces, times,
    ratios). Returns (kind, value) with kind 'absolute' or 'relative'."""
    return ("absolute", 0.5) if unit in ("deg", "mm") else ("relative", 0.01)


def convergence_table(config: dict, steps_ms=CONVERGENCE_STEPS_MS) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every metric of the 8.5 g whiplash case without muscles at each step size ``steps_ms``
    against the run at the smallest one. Returns (per metric and step: value, reference, error,
    tolerance, within; per step: wall time, reference workload, Newton iterations, metrics outside
    their tolerance)."""
    model = model_for(config)
    runs = {}
    for step_ms in sorted(steps_ms):
        settings = solver_settings(config)
        settings.step_size = step_ms * 1e-3
        _, metrics, info = run_whiplash(model, triangular_pulse(8.5, 105.0), settings, case=f"whiplash_8.5g_h{step_ms:g}ms")
        runs[step_ms] = (metrics.set_index(["metric", "unit"])["value"], info,
                         reference_chain_seconds(int(info.steps), settings.end_time))
    reference_step = min(runs)
    reference = runs[reference_step][0]
    rows, summary = [], []
    for step_ms, (values, info, chain) in runs.items():
        outside = 0
        for (metric, unit), value in values.items():
            kind, tolerance = metric_tolerance(unit)
            error = float(value - reference[(metric, unit)])
            scale = abs(reference[(metric, unit)]) if kind == "relative" else 1.0
            within = abs(error) <= tolerance * scale
            outside += not within
            rows.append({"step_ms": step_ms, "metric": metric, "unit": unit, "value": float(value),
                         "reference_value": float(reference[(metric, unit)]), "error": error,
                         "relative_error": error / scale if kind == "relative" and scale > 0 else float("nan"),
                         "tolerance": tolerance, "tolerance_kind": kind, "within": bool(within)})
        summary.append({"step_ms": step_ms, "reference_step_ms": reference_step, "steps": int(info.steps),
                        "wall_s": round(info.wall_seconds, 3), "reference_s": round(chain, 3),
                        "ratio": round(info.wall_seconds / chain, 2),
                        "newton_per_step": round(info.newton_iterations / info.steps, 2),
                        "jacobians": info.jacobians, "metrics": len(values), "outside_tolerance": outside})
    return pd.DataFrame(rows), pd.DataFrame(summary)


def bench_pipeline() -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", "results", "logs", ".snakemake",
                                                                   "_build", "_generated", ".git"))
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "--quiet"], cwd=copy, check=True,
                       env={**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"})
        wall = time.perf_counter() - start
    return {"case": "pipeline (snakemake --cores 2, from clean, report included)", "simulated_s": float("nan"),
            "steps": float("nan"), "wall_s": round(wall, 1), "cores": 2, "note": "after installation"}


BENCHMARK_DIR = REPO / "results" / "benchmarks"


def pipeline_job_rows(directory: Path = BENCHMARK_DIR) -> list[dict]:
    """One row per job of the last pipeline run from Snakemake's ``benchmark:`` files
    (results/benchmarks/<case>.tsv: wall seconds ``s``, peak resident memory ``max_rss`` [MB]);
    the job's whole wall time (Python start, model build, static equilibria, solver, writing)."""
    rows = []
    for path in sorted(Path(directory).glob("*.tsv")):
        try:
            table = pd.read_csv(path, sep="\t")
            wall, rss = float(table["s"].iloc[-1]), float(table["max_rss"].iloc[-1])
        except (OSError, KeyError, IndexError, ValueError, pd.errors.ParserError) as error:
            raise SystemExit(f"{path}: not a Snakemake benchmark file (columns s, max_rss): {error}") from None
        rows.append({"case": f"pipeline job {path.stem}", "simulated_s": float("nan"), "steps": float("nan"),
                     "wall_s": round(wall, 2), "cores": 1,
                     "note": f"whole Snakemake job (benchmark: {path.relative_to(REPO) if path.is_relative_to(REPO) else path}); "
                             f"max RSS {rss:.0f} MB"})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=str(REPO / "results" / "benchmark.csv"))
    parser.add_argument("--skip-pipeline", action="store_true")
    parser.add_argument("--skip-convergence", action="store_true")
    parser.add_argument("--benchmarks", default=str(BENCHMARK_DIR),
                        help="folder of the pipeline's benchmark: files (default results/benchmarks; skipped if absent)")
    args = parser.parse_args()
    config = load_config(REPO / "config" / "config.yaml")
    if not args.skip_convergence:
        table, summary = convergence_table(config)
        out = Path(args.out)
        atomic_write_csv(out.with_name("benchmark_convergence.csv"), table)
        atomic_write_csv(out.with_name("benchmark_convergence_summary.csv"), summary)
        print(summary.to_string(index=False))
    rows = bench_cases(config)
    if not args.skip_pipeline:
        rows.append(bench_pipeline())
    rows += pipeline_job_rows(Path(args.benchmarks))
    table = pd.DataFrame(rows)
    atomic_write_csv(Path(args.out), table)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
