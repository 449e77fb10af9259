"""Scale-out: a small uncertainty sweep through snakemake-executor-plugin-cluster-generic with the
local submit script of profiles/local-cluster, every job a separate process in a clean environment
(slow, run in CI). The jobs succeed with nothing from the submitting process: a variable set only in
the parent is absent from every job's environment, and only the variables the submit script passes
are there."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from spine_model import REPO

TARGET = "results/uncertainty/whiplash_8.5g_none/summary.csv"
PASSED = {"PATH", "HOME", "PYTHONPATH", "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"}
SET_BY_BASH = {"PWD", "SHLVL", "_", "OLDPWD"}


@pytest.mark.slow
def test_a_sweep_runs_as_clean_separate_processes_through_cluster_generic(tmp_path):
    copy = tmp_path / "repo"
    shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", "results", "logs", ".snakemake", "_build",
                                                               "_generated", ".git", "__pycache__"))
    # the run's calibration: the packaged tables (the calibration job takes minutes; the sweep's
    # jobs are what is tested); written after the copy, so newer than their inputs
    (copy / "results/calibration").mkdir(parents=True)
    for name in ("calibrated_parameters.csv", "articulation_nodes.csv"):
        shutil.copyfile(REPO / "spine_model/model/data" / name, copy / "results/calibration" / name)
    jobs = tmp_path / "jobs"
    env = {**os.environ, "PYTHONPATH": str(copy), "SPINE_MODEL_PARENT_ONLY": "1", "LOCAL_CLUSTER_LOGS": str(jobs),
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    run = subprocess.run([sys.executable, "-m", "snakemake", "--profile", "profiles/local-cluster", TARGET,
                          "--configfile", ".test/config/config.yaml"], cwd=copy, env=env, capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    # the design, the batches of the test config (4 samples + nominal, 3 per batch) and the aggregation
    environments = sorted(jobs.glob("*.env"))
    assert len(environments) == 1 + 2 + 1, [p.name for p in environments]
    for path in environments:
        names = {line.split("=", 1)[0] for line in path.read_text().splitlines() if "=" in line}
        assert "SPINE_MODEL_PARENT_ONLY" not in names, path.name
        assert names - SET_BY_BASH <= PASSED, f"{path.name}: {sorted(names - SET_BY_BASH - PASSED)}"
    ids = {p.stem for p in environments}
    assert len(ids) == len(environments)  # one process (one submission) per job
    summary = pd.read_csv(copy / TARGET).iloc[0]
    outputs = pd.read_csv(copy / "results/uncertainty/whiplash_8.5g_none/outputs.csv")
    assert summary["runs"] == 4 and len(outputs) == 5
    assert summary["failed"] == (outputs["status"] != "ok").sum()
    assert outputs.loc[outputs["role"] == "nominal", "status"].item() == "ok"
