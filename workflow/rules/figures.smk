# Figures named after the paper (results/figures/figNN_<what>.png and .svg).


rule figures:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        metrics=case_files(TRIANGULAR_CASES, "metrics.csv"),
        timeseries=case_files(TRIANGULAR_CASES, "timeseries.csv"),
        poses="results/cases/whiplash_8.5g_none/poses.csv",
        calibration="results/summary/calibration.csv",
        muscle_series=case_files(TABLE1_CASES, "timeseries.csv"),
    output:
        [f"results/figures/{name}.png" for name in FIGURES],
    params:
        cases=TRIANGULAR_CASES,
    log:
        "logs/figures.log",
    script:
        "../scripts/make_figures.py"


rule validation_figures:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        nbdl=case_files(NBDL_CASES, "timeseries.csv"),
        nbdl_head="reference_data/nbdl15g_frontal/head.csv",
        lateral=case_files(LATERAL_CASES, "timeseries.csv"),
        vertical=case_files(VERTICAL_CASES, "curve.csv"),
        segment=case_files(SEGMENT_CASES, "response.csv"),
        panjabi="reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv",
        mattucci="reference_data/mattucci2015_ligaments/provenance.yaml",
        validation="results/summary/validation.csv",
        rear_impact=case_files(REAR_IMPACT_CASES, "timeseries.csv"),
        rear_impact_poses=case_files(REAR_IMPACT_CASES[:1], "poses.csv"),
        whole_vertical=case_files(["whole_spine_vertical_compression", "whole_spine_vertical_tension"], "curve.csv"),
    output:
        [f"results/figures/{name}.png" for name in VALIDATION_FIGURES],
    log:
        "logs/validation_figures.log",
    script:
        "../scripts/make_validation_figures.py"
