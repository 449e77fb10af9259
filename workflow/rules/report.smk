# The Jupyter Book (1.x, offline, warnings as errors). Pages only embed what the workflow wrote.


rule report_inputs:
    input:
        validation="results/summary/validation.csv",
        calibration="results/summary/calibration_errors.csv",
        table1="results/tables/table1_disc_forces.csv",
        sensitivity="results/summary/sensitivity.csv",
        muscle_sensitivity=MUSCLE_SENSITIVITY,
        figures=[f"results/figures/{name}.png" for name in FIGURES + VALIDATION_FIGURES],
        calibrated=CALIBRATED,  # quoted in the prose (spine_model.report_numbers)
    params:
        config=config,  # the prose quotes configured inputs (reflex latency, pulse peaks): rerun on change
    output:
        done="report/_generated/.complete",
    log:
        "logs/report_inputs.log",
    script:
        "../scripts/render_report_inputs.py"


rule report:
    input:
        generated="report/_generated/.complete",
        pages=REPORT_PAGES,
        extension="report/_ext/generated_numbers.py",
    output:
        index="report/_build/html/index.html",
    log:
        "logs/report.log",
    shell:
        "rm -rf report/_build && jupyter-book build report --warningiserror --nitpick --keep-going > {log} 2>&1"
