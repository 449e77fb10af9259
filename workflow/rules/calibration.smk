# Calibration of the cervical levels to Panjabi 2001 (+/-1 Nm) and the per-level flexibility cases.


rule calibrate:
    input:
        reference=PANJABI_2001,
        nightingale="reference_data/nightingale2007_cervical_flexibility/flexibility.csv",
        start="spine_model/model/data/calibration_start.csv",
        tables=MODEL_TABLES,
    output:
        calibrated=CALIBRATED,
        nodes=NODES,
    params:
        config=config_of("calibrate"),
        code=code_of("calibrate.py"),
    threads: 1
    resources:
        mem_mb=CALIBRATION_MEM_MB,
    benchmark:
        "results/benchmarks/calibrate.tsv"
    log:
        "logs/calibrate.log",
    script:
        "../scripts/calibrate.py"


rule flexibility:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        reference=PANJABI_2001,
        nightingale="reference_data/nightingale2007_cervical_flexibility/flexibility.csv",
        tables=MODEL_TABLES,
    output:
        errors=case_output("errors.csv"),
        curve=case_output("curve.csv"),
    params:
        case=case_params,
        config=config_of("flexibility"),
        code=code_of("run_flexibility.py"),
    wildcard_constraints:
        case=CASES.names_regex("flexibility"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_flexibility.py"
