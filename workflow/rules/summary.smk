# Summaries: calibration errors, validation table (paper findings, calibration), Table 1.


rule calibration_summary:
    input:
        errors=case_files(FLEXIBILITY_CASES, "errors.csv"),
    output:
        errors="results/summary/calibration_errors.csv",
        points="results/summary/calibration.csv",
    log:
        "logs/calibration_summary.log",
    script:
        "../scripts/summarise_calibration.py"


rule table1:
    input:
        metrics=CASES.paths(CASES.table1_cases, "metrics.csv"),
        paper="reference_data/paper_table1/table1_disc_forces.csv",
    output:
        table="results/tables/table1_disc_forces.csv",
    params:
        cases=[case.as_dict() for case in CASES.table1_cases],
        code=code_of("make_table1.py"),
    log:
        "logs/table1.log",
    script:
        "../scripts/make_table1.py"


rule validation:
    input:
        metrics=CASES.paths(CASES.triangular_cases, "metrics.csv"),
        timeseries=CASES.paths(CASES.triangular_cases, "timeseries.csv"),
        calibration="results/summary/calibration_errors.csv",
        table1="results/tables/table1_disc_forces.csv",
        muscle_metrics=CASES.paths(PAPER_CASES, "metrics.csv"),
        findings="reference_data/paper_findings/findings.csv",
        laxity="reference_data/ivancic2008_capsular_laxity/elongation_at_5N.csv",
        peaks="reference_data/yale_benchtop_peaks/peaks.csv",
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
        nbdl=case_files(NBDL15G_CASES, "timeseries.csv"),
        nbdl_head="reference_data/nbdl15g_frontal/head.csv",
        nbdl_t1="reference_data/nbdl15g_frontal/t1.csv",  # read_nbdl: the 15 g head displacements are relative to T1
        nbdl8g=case_files(NBDL8G_CASES, "timeseries.csv"),
        nbdl8g_head="reference_data/nbdl8g_frontal/head.csv",
        nbdl8g_t1="reference_data/nbdl8g_frontal/t1.csv",
        lateral_metrics=case_files(LATERAL_CASES, "metrics.csv"),
        lateral=case_files(LATERAL_CASES, "timeseries.csv"),
        vertical=case_files(VERTICAL_CASES, "metrics.csv"),
        segment_curve=CASES.variant_case("flexibility", config["segment"]["level"]).path("curve.csv"),
        panjabi_rom="reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv",
        nightingale="reference_data/nightingale2007_cervical_flexibility/flexibility.csv",
        thoracolumbar="results/summary/thoracolumbar_calibration_errors.csv",
        whole_spine=case_files(WHOLE_SPINE_CASES, "metrics.csv"),
    output:
        validation="results/summary/validation.csv",
    params:
        config=config_of("validation"),
        cases=[case.as_dict() for case in CASES.cases],
        paper_cases=[case.as_dict() for case in PAPER_CASES],
        paper_note=CASES.paper_note,
        code=code_of("make_validation.py"),
    log:
        "logs/validation.log",
    script:
        "../scripts/make_validation.py"


rule sensitivity:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        table="results/summary/sensitivity.csv",
    params:
        config=config_of("sensitivity"),
        code=code_of("run_sensitivity.py"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/sensitivity.tsv"
    log:
        "logs/sensitivity.log",
    script:
        "../scripts/run_sensitivity.py"


rule muscle_sensitivity:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        tables=MODEL_TABLES,
    output:
        table="results/summary/muscle_latency_sensitivity.csv",
    params:
        config=config_of("muscle_sensitivity"),
        code=code_of("run_muscle_sensitivity.py"),
    threads: 1
    resources:
        mem_mb=CASE_MEM_MB,
    benchmark:
        "results/benchmarks/muscle_latency_sensitivity.tsv"
    log:
        "logs/muscle_sensitivity.log",
    script:
        "../scripts/run_muscle_sensitivity.py"
