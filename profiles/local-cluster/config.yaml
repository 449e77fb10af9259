# A local stand-in for a cluster (snakemake-executor-plugin-cluster-generic): every job is submitted
# to submit.sh, which starts it as a separate process in a clean environment (env -i: only PATH, HOME,
# PYTHONPATH and the machine's OPENBLAS settings pass). A workflow that runs this way needs nothing
# from the Snakemake process that submitted its jobs, as on a cluster. From the repository root:
#
#   PYTHONPATH=$PWD .venv/bin/snakemake --profile profiles/local-cluster --configfile .test/config/config.yaml \
#       results/uncertainty/whiplash_8.5g_none/summary.csv
#
# tests/workflow/test_uncertainty_cluster.py runs a small sweep this way and checks the jobs' environments.
executor: cluster-generic
cluster-generic-submit-cmd: "profiles/local-cluster/submit.sh"
jobs: 2                        # this machine has 2 cores
latency-wait: 10
