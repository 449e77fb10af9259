# Figures named after the paper (results/figures/figNN_<what>.png and .svg); one set per pulse of the
# run (spine_model.cases.registry: the paper's number where the paper has that figure).


rule figures:
    input:
        # the model as the first pulse case built it (the same for every whiplash case): no rebuild, no Exudyn
        model=CASES.paths(CASES.pulse_cases[:1], "model.yaml"),
        metrics=CASES.paths(CASES.pulse_cases, "metrics.csv"),
        timeseries=CASES.paths(CASES.pulse_cases, "timeseries.csv"),
        poses=CASES.paths(CASES.pulse_cases, "poses.csv"),
        calibration="results/summary/calibration.csv",
        muscle_series=CASES.paths(CASES.table1_cases, "timeseries.csv"),
    output:
        [f"results/figures/{name}.png" for name in FIGURES],
    params:
        pulse_cases=[case.as_dict() for case in CASES.pulse_cases],
        muscle_cases=[case.as_dict() for case in CASES.table1_cases],
        config=config_of("figures"),
        code=code_of("make_figures.py"),
    log:
        "logs/figures.log",
    script:
        "../scripts/make_figures.py"


rule validation_figures:
    input:
        # the whole-spine model as the first rear-impact case built it
        model=case_files(REAR_IMPACT_CASES[:1], "model.yaml"),
        nbdl=case_files(NBDL15G_CASES, "timeseries.csv"),
        nbdl_head="reference_data/nbdl15g_frontal/head.csv",
        nbdl_t1="reference_data/nbdl15g_frontal/t1.csv",  # read_nbdl: the 15 g head displacements are relative to T1
        lateral=case_files(LATERAL_CASES, "timeseries.csv"),
        vertical=case_files(VERTICAL_CASES, "curve.csv"),
        segment=case_files(SEGMENT_CASES, "response.csv"),
        panjabi="reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv",
        mattucci="reference_data/mattucci2015_ligaments/provenance.yaml",
        mattucci_data=sorted(str(p) for p in Path("reference_data/mattucci2015_ligaments").glob("*.csv")),
        validation="results/summary/validation.csv",
        rear_impact=case_files(REAR_IMPACT_CASES, "timeseries.csv"),
        rear_impact_poses=case_files(REAR_IMPACT_CASES[:1], "poses.csv"),
        rear_impact_seat=case_files(REAR_IMPACT_CASES[:1], "seat.csv"),
        whole_vertical=case_files(WHOLE_SPINE_VERTICAL_CASES, "curve.csv"),
    output:
        [f"results/figures/{name}.png" for name in VALIDATION_FIGURES],
    params:
        cases=[case.as_dict() for case in CASES.cases if case.family != "whiplash"],
        config=config_of("validation_figures"),
        code=code_of("make_validation_figures.py"),
    log:
        "logs/validation_figures.log",
    script:
        "../scripts/make_validation_figures.py"
