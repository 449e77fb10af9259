#!/usr/bin/env bash
# Submit command of profiles/local-cluster (snakemake-executor-plugin-cluster-generic): runs the job
# script (the last argument) as its own background process in a clean environment and prints a job
# id. Only PATH, HOME, PYTHONPATH and, where the machine sets them, OPENBLAS_CORETYPE /
# OPENBLAS_L2_SIZE (the machine's OpenBLAS kernel choice, as a cluster node would set its own) pass.
# The job's environment is written to <logdir>/<id>.env and its output to <logdir>/<id>.log
# (logdir: $LOCAL_CLUSTER_LOGS, default .snakemake/local-cluster). The plugin sees the job end by the
# marker files the job script writes.
set -euo pipefail
jobscript="${!#}"
logdir="${LOCAL_CLUSTER_LOGS:-.snakemake/local-cluster}"
mkdir -p "$logdir"
id="local-$$-${RANDOM}"
keep=(PATH="$PATH" HOME="${HOME:-/tmp}" PYTHONPATH="${PYTHONPATH:-}")
for name in OPENBLAS_CORETYPE OPENBLAS_L2_SIZE; do
    if [[ -n "${!name:-}" ]]; then keep+=("$name=${!name}"); fi
done
env -i "${keep[@]}" bash -c 'env > "$1.env"; exec bash "$2"' job "$logdir/$id" "$jobscript" \
    > "$logdir/$id.log" 2>&1 < /dev/null &
echo "$id"
