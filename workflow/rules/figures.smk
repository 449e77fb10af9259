# Figures named after the paper (results/figures/figNN_<what>.png and .svg).


rule figures:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        metrics=case_files(TRIANGULAR_CASES, "metrics.csv"),
        timeseries=case_files(TRIANGULAR_CASES, "timeseries.csv"),
        poses="results/cases/whiplash_8.5g_none/poses.csv",
        calibration="results/summary/calibration.csv",
    output:
        [f"results/figures/{name}.png" for name in FIGURES],
    params:
        cases=TRIANGULAR_CASES,
    log:
        "logs/figures.log",
    script:
        "../scripts/make_figures.py"
