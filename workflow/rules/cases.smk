# Whiplash bench-top sled cases and motion-segment load cases (case names: spine_model/cases/registry.py).


rule whiplash:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        pulse=measured_pulse_inputs,
    output:
        metrics=case_output("metrics.csv"),
        timeseries=case_output("timeseries.csv"),
        poses=case_output("poses.csv"),
        model=case_output("model.yaml"),
        input=case_output("input.csv"),  # the T1 pulse of the case (spine_model.loading.pulses.pulse_table)
    params:
        case=case_params,
        config=whiplash_config,
        code=code_of("run_whiplash.py"),
    wildcard_constraints:
        case=CASES.names_regex("whiplash"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_whiplash.py"


rule segment:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        metrics=case_output("metrics.csv"),
        response=case_output("response.csv"),
    params:
        case=case_params,
        config=config_of("segment"),
        code=code_of("run_segment.py"),
    wildcard_constraints:
        case=CASES.names_regex("segment"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_segment.py"
