# Whole spine (C0 ... sacrum): thoracolumbar calibration check, rear impact, consistency with the
# cervical model, vertical loading of the thoracolumbar column.


rule thoracolumbar_errors:
    input:
        yamamoto="reference_data/yamamoto1989_lumbar_flexibility/flexibility.csv",
        wilke="reference_data/wilke2017_thoracic_axial_rotation/loading_curves.csv",
        panjabi="reference_data/panjabi1976_thoracic_axial/axial_flexibility.csv",
    output:
        errors="results/summary/thoracolumbar_calibration_errors.csv",
    log:
        "logs/thoracolumbar_errors.log",
    script:
        "../scripts/run_thoracolumbar_errors.py"


rule rear_impact:
    output:
        metrics="results/cases/rear_impact_whole_spine_{pulse}/metrics.csv",
        timeseries="results/cases/rear_impact_whole_spine_{pulse}/timeseries.csv",
        poses="results/cases/rear_impact_whole_spine_{pulse}/poses.csv",
    wildcard_constraints:
        pulse="[0-9.]+g",
    log:
        "logs/rear_impact_whole_spine_{pulse}.log",
    script:
        "../scripts/run_rear_impact.py"


rule rear_impact_muscles:
    output:
        metrics="results/cases/rear_impact_whole_spine_{pulse}_{state}/metrics.csv",
        timeseries="results/cases/rear_impact_whole_spine_{pulse}_{state}/timeseries.csv",
        poses="results/cases/rear_impact_whole_spine_{pulse}_{state}/poses.csv",
    wildcard_constraints:
        pulse="[0-9.]+g",
        state="passive",
    log:
        "logs/rear_impact_whole_spine_{pulse}_{state}.log",
    script:
        "../scripts/run_rear_impact.py"


rule whole_spine_consistency:
    output:
        metrics="results/cases/whole_spine_whiplash_consistency/metrics.csv",
    log:
        "logs/whole_spine_whiplash_consistency.log",
    script:
        "../scripts/run_whole_spine_consistency.py"


rule whole_spine_vertical:
    output:
        metrics="results/cases/whole_spine_vertical_{direction}/metrics.csv",
        curve="results/cases/whole_spine_vertical_{direction}/curve.csv",
    wildcard_constraints:
        direction="compression|tension",
    log:
        "logs/whole_spine_vertical_{direction}.log",
    script:
        "../scripts/run_whole_spine_vertical.py"
