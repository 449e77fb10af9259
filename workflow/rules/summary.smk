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
        metrics=case_files(TABLE1_CASES, "metrics.csv"),
        paper="reference_data/paper_table1/table1_disc_forces.csv",
    output:
        table="results/tables/table1_disc_forces.csv",
    log:
        "logs/table1.log",
    script:
        "../scripts/make_table1.py"


rule validation:
    input:
        metrics=case_files(TRIANGULAR_CASES, "metrics.csv"),
        timeseries=case_files(TRIANGULAR_CASES, "timeseries.csv"),
        calibration="results/summary/calibration_errors.csv",
        table1="results/tables/table1_disc_forces.csv",
        muscle_metrics=case_files(TABLE1_CASES, "metrics.csv"),
        findings="reference_data/paper_findings/findings.csv",
        laxity="reference_data/ivancic2008_capsular_laxity/elongation_at_5N.csv",
        peaks="reference_data/yale_benchtop_peaks/peaks.csv",
        calibrated=CALIBRATED,
        nodes=NODES,
        nbdl=case_files(NBDL_CASES, "timeseries.csv"),
        nbdl_head="reference_data/nbdl15g_frontal/head.csv",
        nbdl8g=case_files(NBDL8G_CASES, "timeseries.csv"),
        nbdl8g_head="reference_data/nbdl8g_frontal/head.csv",
        lateral_metrics=case_files(LATERAL_CASES, "metrics.csv"),
        lateral=case_files(LATERAL_CASES, "timeseries.csv"),
        vertical=case_files(VERTICAL_CASES, "metrics.csv"),
        segment_curve=f"results/cases/segment_{SEGMENT_LEVEL_TAG}_flexibility/curve.csv",
        thoracolumbar="results/summary/thoracolumbar_calibration_errors.csv",
        whole_spine=case_files(WHOLE_SPINE_CASES, "metrics.csv"),
    output:
        validation="results/summary/validation.csv",
    log:
        "logs/validation.log",
    script:
        "../scripts/make_validation.py"


rule sensitivity:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
    output:
        table="results/summary/sensitivity.csv",
    log:
        "logs/sensitivity.log",
    script:
        "../scripts/run_sensitivity.py"


rule muscle_sensitivity:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
    output:
        table="results/summary/muscle_latency_sensitivity.csv",
    log:
        "logs/muscle_sensitivity.log",
    script:
        "../scripts/run_muscle_sensitivity.py"
