# The Jupyter Book (1.x, offline, warnings as errors). Pages only embed what the workflow wrote.


rule report_inputs:
    input:
        validation="results/summary/validation.csv",
        calibration="results/summary/calibration_errors.csv",
        thoracolumbar="results/summary/thoracolumbar_calibration_errors.csv",
        table1="results/tables/table1_disc_forces.csv",
        sensitivity="results/summary/sensitivity.csv",
        muscle_sensitivity=MUSCLE_SENSITIVITY,
        figures=[f"results/figures/{name}.png" for name in FIGURES + VALIDATION_FIGURES + list(INJURY_FIGURES)],
        injury="results/tables/injury_summary.csv",  # the injury chapter (rule injury_summary)
        metrics=CASES.paths([c for c in CASES if "metrics.csv" in c.outputs], "metrics.csv"),
        resolved_model=CASES.paths(CASES.pulse_cases[:1], "model.yaml"),
        tables=MODEL_TABLES,
        provenance=sorted(str(p) for p in Path("reference_data").glob("*/provenance.yaml")),
        calibrated=CALIBRATED,  # quoted in the prose (spine_model.report.numbers)
        uncertainty=UNCERTAINTY_REPORT_INPUTS + [f"results/figures/{name}.png" for name in UNCERTAINTY_FIGURES],
    output:
        done="report/_generated/.complete",
    params:
        config=config,  # the prose quotes configured inputs (reflex latency, pulse peaks): rerun on change
        pulse_cases=[case.as_dict() for case in CASES.pulse_cases],
        muscle_cases=[case.as_dict() for case in CASES.table1_cases],
        paper_note=CASES.paper_note,
        figures=FIGURES + VALIDATION_FIGURES + list(INJURY_FIGURES),
        code=code_of("render_report_inputs.py"),
    log:
        "logs/report_inputs.log",
    script:
        "../scripts/render_report_inputs.py"


rule report:
    input:
        generated="report/_generated/.complete",
        pages=REPORT_PAGES,
        extension="spine_model/report/book_numbers.py",
    output:
        index="report/_build/html/index.html",
    log:
        "logs/report.log",
    shell:
        "rm -rf report/_build && jupyter-book build report --warningiserror --nitpick --keep-going > {log} 2>&1"
