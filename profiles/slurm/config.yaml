# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in requirements.txt).
# Documented here, not run on the development machine (it has no SLURM). Use from the repository root:
#
#   .venv/bin/snakemake --profile profiles/slurm                      # the whole pipeline
#   .venv/bin/snakemake --profile profiles/slurm --config 'uncertainty={"samples": 1024}' \
#       results/uncertainty/whiplash_8.5g_none/summary.csv            # a large sweep of one case
#
# Every job is self-contained: it reads its inputs from the shared file system (the repository
# checkout, results/), runs one rule and writes its own outputs; the sweep runs many samples per job
# (config uncertainty.batch_size), so the scheduler's overhead stays small against the ~3-5 s of a
# sample. The compute nodes need the same Python environment: the repository's .venv on the shared
# file system (make venv), with the repository on PYTHONPATH (the package is imported from it).
executor: slurm
jobs: 100                      # jobs queued or running at once
latency-wait: 60               # [s] shared file systems show a job's outputs with a delay
retries: 1                     # a job lost with its node is resubmitted once
rerun-incomplete: true
printshellcmds: true
default-resources:
  # your account and partition: uncomment, or give them on the command line
  # (--default-resources slurm_account=ACCOUNT slurm_partition=PARTITION)
  # slurm_account: ACCOUNT
  # slurm_partition: PARTITION
  runtime: 30                  # [min] the longest single jobs (calibration, muscle cases) take a few min here
  mem_mb: 1000                 # rules declare their own mem_mb (cases 300 MB, calibration 1000 MB)
  cpus_per_task: 1             # every rule is single-threaded
set-resources:
  uncertainty_batch:
    runtime: 60                # [min] batch_size samples x ~5 s (no muscles) or ~30 s (muscles) each, with margin
  calibrate:
    runtime: 60
