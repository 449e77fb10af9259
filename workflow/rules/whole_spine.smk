# Whole spine (C0 ... sacrum): thoracolumbar calibration check, rear impact, consistency with the
# cervical model, vertical loading of the thoracolumbar column. The cervical levels use the run's
# own calibration (CALIBRATED, NODES), the thoracolumbar ones the packaged fit (MODEL_TABLES).


rule thoracolumbar_errors:
    input:
        yamamoto="reference_data/yamamoto1989_lumbar_flexibility/flexibility.csv",
        wilke="reference_data/wilke2017_thoracic_axial_rotation/loading_curves.csv",
        wilke_rom="reference_data/wilke2017_thoracic_rom_abstract/ranges.csv",
        panjabi="reference_data/panjabi1976_thoracic_axial/axial_flexibility.csv",
        tables=MODEL_TABLES,
    output:
        errors="results/summary/thoracolumbar_calibration_errors.csv",
    params:
        config=config_of("thoracolumbar_errors"),
        code=code_of("run_thoracolumbar_errors.py"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/thoracolumbar_errors.tsv"
    log:
        "logs/thoracolumbar_errors.log",
    script:
        "../scripts/run_thoracolumbar_errors.py"


rule rear_impact:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        metrics=case_output("metrics.csv"),
        timeseries=case_output("timeseries.csv"),
        poses=case_output("poses.csv"),
        model=case_output("model.yaml"),
        seat=case_output("seat.csv"),
    params:
        case=case_params,
        config=config_of("rear_impact"),
        code=code_of("run_rear_impact.py"),
    wildcard_constraints:
        case=CASES.names_regex("rear_impact"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_rear_impact.py"


rule whole_spine_consistency:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        metrics="results/cases/whole_spine_whiplash_consistency/metrics.csv",
    params:
        config=config_of("whole_spine_consistency"),
        code=code_of("run_whole_spine_consistency.py"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/whole_spine_whiplash_consistency.tsv"
    log:
        "logs/whole_spine_whiplash_consistency.log",
    script:
        "../scripts/run_whole_spine_consistency.py"


rule whole_spine_vertical:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        metrics=case_output("metrics.csv"),
        curve=case_output("curve.csv"),
    params:
        case=case_params,
        config=config_of("whole_spine_vertical"),
        code=code_of("run_whole_spine_vertical.py"),
    wildcard_constraints:
        case=CASES.names_regex("whole_spine_vertical"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/{case}.tsv"
    log:
        "logs/{case}.log",
    script:
        "../scripts/run_whole_spine_vertical.py"
