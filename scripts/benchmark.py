"""Benchmark: seconds per case (one whiplash, one segment case) and the whole pipeline from clean.

Usage: python scripts/benchmark.py [--out results/benchmark.csv] [--skip-pipeline]
Writes rows: case, simulated_s, steps, wall_s, cores, note. The whole-pipeline row runs
`snakemake --cores 2` in a temporary copy of the repository (so results/ here is untouched). The
jobs of the last pipeline run in this tree are added from their Snakemake benchmark files
(results/benchmarks/*.tsv), where present.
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

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from spine_model import nbdl  # noqa: E402
from spine_model.cases import run_lateral, run_nbdl_frontal, run_whiplash, segment_response, vertical_loading  # noqa: E402
from spine_model.config import load_config  # noqa: E402
from spine_model.io import atomic_write_csv  # noqa: E402
from spine_model.musculature import run_whiplash_muscles  # noqa: E402
from spine_model.whole_spine import run_rear_impact  # noqa: E402
from spine_model.pipeline import excitation_for, model_for, solver_settings  # noqa: E402
from spine_model.pulses import triangular_pulse  # noqa: E402


def bench_cases(config: dict) -> list[dict]:
    model = model_for(config)
    settings = solver_settings(config)
    rows = []
    _, _, info = run_whiplash(model, triangular_pulse(8.5, 105.0), settings, case="whiplash_8.5g_none")
    rows.append({"case": "whiplash_8.5g_none", "simulated_s": settings.end_time, "steps": info["steps"],
                 "wall_s": round(info["wall_seconds"], 3), "cores": 1,
                 "note": f"solver only, h = {settings.step_size * 1e3:g} ms, generalized-alpha, one thread"})
    for state in ("passive", "active"):
        start = time.perf_counter()
        _, _, info = run_whiplash_muscles(model, triangular_pulse(8.5, 105.0), settings, state, excitation_for(config),
                                          case=f"whiplash_8.5g_{state}")
        total = time.perf_counter() - start
        rows.append({"case": f"whiplash_8.5g_{state}", "simulated_s": settings.end_time, "steps": info["steps"],
                     "wall_s": round(info["wall_seconds"], 3), "cores": 1,
                     "note": f"solver only, 72 muscles; {total:.1f} s with the static muscle equilibrium and set-up"})
    start = time.perf_counter()
    segment = config["segment"]
    segment_response(model, segment["level"], "extension", segment["shear_force_N"], segment["moment_Nm"],
                     segment["load_steps"])
    rows.append({"case": f"segment_{segment['level'].replace('-', '')}_extension", "simulated_s": 0.0,
                 "steps": segment["load_steps"], "wall_s": round(time.perf_counter() - start, 3), "cores": 1,
                 "note": "static, build + solve"})
    _, t1 = nbdl.read_nbdl(REPO / "reference_data" / "nbdl15g_frontal")
    mean_rows = nbdl.subject_rows(t1, nbdl.MEAN)
    nbdl_settings = solver_settings(config)
    nbdl_settings.end_time = config["nbdl"]["end_time_ms"] * 1e-3
    _, _, info = run_nbdl_frontal(model, nbdl.t1_motion(mean_rows, nbdl.MEAN), nbdl_settings, case="nbdl15g_frontal_mean")
    rows.append({"case": "nbdl15g_frontal_mean", "simulated_s": nbdl_settings.end_time, "steps": info["steps"],
                 "wall_s": round(info["wall_seconds"], 3), "cores": 1,
                 "note": "solver only (after the static gravity equilibrium), driven T1, one thread"})
    lateral_settings = solver_settings(config)
    lateral_settings.end_time = config["lateral"]["end_time_ms"] * 1e-3
    _, _, info = run_lateral(model, nbdl.lateral_pulse_shape(mean_rows, config["lateral"]["peak_g"], "left"),
                             lateral_settings, case="nbdl7g_lateral_left")
    rows.append({"case": "nbdl7g_lateral_left", "simulated_s": lateral_settings.end_time, "steps": info["steps"],
                 "wall_s": round(info["wall_seconds"], 3), "cores": 1, "note": "solver only, one thread"})
    rear_settings = solver_settings(config)
    rear_settings.end_time = config["whole_spine"]["end_time_ms"] * 1e-3
    _, _, info = run_rear_impact(model, triangular_pulse(4.5, config["whole_spine"]["pulse_duration_ms"]),
                                 rear_settings, case="rear_impact_whole_spine_4.5g")
    rows.append({"case": "rear_impact_whole_spine_4.5g", "simulated_s": rear_settings.end_time, "steps": info["steps"],
                 "wall_s": round(info["wall_seconds"], 3), "cores": 1,
                 "note": "whole spine C0-S1 (25 bodies), solver only, one thread"})
    start = time.perf_counter()
    _, _, info = run_rear_impact(model, triangular_pulse(4.5, config["whole_spine"]["pulse_duration_ms"]),
                                 rear_settings, case="rear_impact_whole_spine_4.5g_passive", muscles="passive")
    rows.append({"case": "rear_impact_whole_spine_4.5g_passive", "simulated_s": rear_settings.end_time,
                 "steps": info["steps"], "wall_s": round(info["wall_seconds"], 3), "cores": 1,
                 "note": ("whole spine with 126 thoracolumbar muscles, solver only, one thread; "
                          f"{time.perf_counter() - start:.1f} s with the static muscle equilibrium and set-up")})
    start = time.perf_counter()
    vertical_loading(model, config["vertical"]["max_force_N"], "compression", config["vertical"]["load_steps"])
    rows.append({"case": "vertical_compression", "simulated_s": 0.0, "steps": config["vertical"]["load_steps"],
                 "wall_s": round(time.perf_counter() - start, 3), "cores": 1, "note": "static, build + solve"})
    return rows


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
    parser.add_argument("--benchmarks", default=str(BENCHMARK_DIR),
                        help="folder of the pipeline's benchmark: files (default results/benchmarks; skipped if absent)")
    args = parser.parse_args()
    config = load_config(REPO / "config" / "config.yaml")
    rows = bench_cases(config)
    if not args.skip_pipeline:
        rows.append(bench_pipeline())
    rows += pipeline_job_rows(Path(args.benchmarks))
    table = pd.DataFrame(rows)
    atomic_write_csv(Path(args.out), table)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
