# Calibration of the cervical levels to Panjabi 2001 (+/-1 Nm) and the per-level flexibility cases.


rule calibrate:
    input:
        reference="reference_data/panjabi2001_cervical_flexibility/flexibility.csv",
        nightingale="reference_data/nightingale2007_cervical_flexibility/flexibility.csv",
        start="spine_model/data/calibration_start.csv",
    output:
        calibrated=CALIBRATED,
        nodes=NODES,
    log:
        "logs/calibrate.log",
    script:
        "../scripts/calibrate.py"


rule flexibility:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        reference="reference_data/panjabi2001_cervical_flexibility/flexibility.csv",
    output:
        errors="results/cases/segment_{level}_flexibility/errors.csv",
        curve="results/cases/segment_{level}_flexibility/curve.csv",
    params:
        level=level_of_flexibility_case,
    wildcard_constraints:
        level="C[0-7][CT][0-9]",
    log:
        "logs/segment_{level}_flexibility.log",
    script:
        "../scripts/run_flexibility.py"
