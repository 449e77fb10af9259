# Validation cases against volunteer experiments: NBDL 15 g and 8 g frontal (paper Fig 4), 7 g lateral
# (Fig 5), vertical loading of head-T1 (paper text).


rule nbdl_frontal:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        t1=nbdl_t1_input,
    output:
        metrics=case_output("metrics.csv"),
        timeseries=case_output("timeseries.csv"),
        model=case_output("model.yaml"),
    params:
        case=case_params,
        config=config_of("nbdl_frontal"),
        code=code_of("run_nbdl.py"),
    wildcard_constraints:
        case=CASES.names_regex("nbdl_frontal"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_nbdl.py"


rule lateral:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        t1="reference_data/nbdl15g_frontal/t1.csv",
    output:
        metrics=case_output("metrics.csv"),
        timeseries=case_output("timeseries.csv"),
        model=case_output("model.yaml"),
    params:
        case=case_params,
        config=config_of("lateral"),
        code=code_of("run_lateral.py"),
    wildcard_constraints:
        case=CASES.names_regex("lateral"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_lateral.py"


rule vertical:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        metrics=case_output("metrics.csv"),
        curve=case_output("curve.csv"),
    params:
        case=case_params,
        config=config_of("vertical"),
        code=code_of("run_vertical.py"),
    wildcard_constraints:
        case=CASES.names_regex("vertical"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_vertical.py"
