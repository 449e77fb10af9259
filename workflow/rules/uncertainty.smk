# Uncertainty sweeps (spine_model.studies.uncertainty): the sample matrix of uncertainty_ranges.csv, batches of
# samples per case (many samples per job, each job self-contained), bands, indices and failure count per
# case, then their figures (the report chapter report/uncertainty.md: rule report_inputs).
import json
import re

from spine_model.studies import uncertainty as UNCERTAINTY
from spine_model.cases.registry import config_slice

UNCERTAINTY_SETTINGS = config["uncertainty"]
UNCERTAINTY_CASES = [case.name for case in UNCERTAINTY.check_cases(config, CASES)]
UNCERTAINTY_RANGES = UNCERTAINTY_SETTINGS["ranges"]
UNCERTAINTY_BATCHES = [f"{index:04d}" for index in range(UNCERTAINTY.batch_count(
    UNCERTAINTY_SETTINGS["method"], UNCERTAINTY_SETTINGS["samples"],
    UNCERTAINTY.variable_count(UNCERTAINTY.ranges_path(config)), UNCERTAINTY_SETTINGS["batch_size"]))]
UNCERTAINTY_DIR = "results/uncertainty"
UNCERTAINTY_TABLES = ("summary", "bands", "bands_timeseries", "indices", "ranking", "outputs")
UNCERTAINTY_FIGURES = [f"uncertainty_{kind}_{case}" for case in UNCERTAINTY_CASES for kind in ("bands", "indices")]
# what the report's quoted numbers and chapter fragment read (rule report_inputs)
UNCERTAINTY_REPORT_INPUTS = [f"{UNCERTAINTY_DIR}/{case}/{table}.csv" for case in UNCERTAINTY_CASES
                             for table in UNCERTAINTY_TABLES] + [f"{UNCERTAINTY_DIR}/design.yaml"]


def sorted_slice(keys):
    """The config slice of ``keys`` with every mapping in key order: the params trigger compares the
    slice's text, which must not depend on the order the keys were written in the config file."""
    return json.loads(json.dumps(config_slice(config, keys), sort_keys=True))


def uncertainty_config():
    """The configuration slice of the design and aggregation (spine_model.studies.uncertainty.DESIGN_CONFIG_KEYS)."""
    return sorted_slice(UNCERTAINTY.DESIGN_CONFIG_KEYS)


def uncertainty_batch_config(wildcards):
    """The configuration slice of a batch of the case (spine_model.studies.uncertainty.config_keys)."""
    return sorted_slice(UNCERTAINTY.config_keys(CASES[wildcards.case]))


def uncertainty_case_inputs(wildcards):
    """Files a swept case reads besides the model: the NBDL T1 motion or a measured pulse."""
    case = CASES[wildcards.case]
    if case.family == "nbdl_frontal":
        return [f"reference_data/nbdl{case.series}_frontal/t1.csv"]
    return [case.pulse.file] if case.pulse is not None and case.pulse.kind == "measured" else []


def uncertainty_batch_files(wildcards, suffix):
    return [f"{UNCERTAINTY_DIR}/{wildcards.case}/batches/{batch}{suffix}" for batch in UNCERTAINTY_BATCHES]


def uncertainty_targets():
    """The sweep results of every configured case and their figures."""
    return UNCERTAINTY_REPORT_INPUTS + [f"results/figures/{name}.png" for name in UNCERTAINTY_FIGURES]


rule uncertainty_design:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        ranges=UNCERTAINTY_RANGES,
    output:
        samples=f"{UNCERTAINTY_DIR}/samples.csv",
        design=f"{UNCERTAINTY_DIR}/design.yaml",
    params:
        config=uncertainty_config(),
        code=code_of("uncertainty_design.py"),
    threads: 1
    log:
        "logs/uncertainty/design.log",
    script:
        "../scripts/uncertainty_design.py"


rule uncertainty_batch:
    input:
        samples=f"{UNCERTAINTY_DIR}/samples.csv",
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        ranges=UNCERTAINTY_RANGES,
        ivnic_ranges=PANJABI_ROM,
        case_inputs=uncertainty_case_inputs,
    output:
        outputs=f"{UNCERTAINTY_DIR}/{{case}}/batches/{{batch}}.csv",
        units=f"{UNCERTAINTY_DIR}/{{case}}/batches/{{batch}}_units.csv",
        series=f"{UNCERTAINTY_DIR}/{{case}}/batches/{{batch}}.npz",
    params:
        case=case_params,
        config=uncertainty_batch_config,
        code=code_of("uncertainty_batch.py"),
    wildcard_constraints:
        case="|".join(re.escape(name) for name in UNCERTAINTY_CASES) or "(?!)",
        batch=r"\d{4}",
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/uncertainty_{case}_{batch}.tsv"
    log:
        "logs/uncertainty/{case}_{batch}.log",
    script:
        "../scripts/uncertainty_batch.py"


rule uncertainty_aggregate:
    input:
        samples=f"{UNCERTAINTY_DIR}/samples.csv",
        design=f"{UNCERTAINTY_DIR}/design.yaml",
        outputs=lambda wildcards: uncertainty_batch_files(wildcards, ".csv"),
        units=lambda wildcards: uncertainty_batch_files(wildcards, "_units.csv"),
        series=lambda wildcards: uncertainty_batch_files(wildcards, ".npz"),
    output:
        **{table: f"{UNCERTAINTY_DIR}/{{case}}/{table}.csv" for table in UNCERTAINTY_TABLES},
    params:
        config=uncertainty_config(),
        code=code_of("uncertainty_aggregate.py"),
    wildcard_constraints:
        case="|".join(re.escape(name) for name in UNCERTAINTY_CASES) or "(?!)",
    threads: 1
    log:
        "logs/uncertainty/{case}_aggregate.log",
    script:
        "../scripts/uncertainty_aggregate.py"


rule uncertainty_figures:
    input:
        tables=UNCERTAINTY_REPORT_INPUTS,
    output:
        [f"results/figures/{name}.png" for name in UNCERTAINTY_FIGURES],
    params:
        cases=UNCERTAINTY_CASES,
        results_dir="results",
        figures_dir="results/figures",
        code=code_of("uncertainty_figures.py"),
    threads: 1
    log:
        "logs/uncertainty/figures.log",
    script:
        "../scripts/uncertainty_figures.py"
