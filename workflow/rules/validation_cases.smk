# Validation cases against volunteer experiments: NBDL 15 g and 8 g frontal (paper Fig 4), 7 g lateral
# (Fig 5), vertical loading of head-T1 (paper text).


rule nbdl_frontal:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        t1="reference_data/nbdl{pulse}_frontal/t1.csv",
    output:
        metrics="results/cases/nbdl{pulse}_frontal_{subject}/metrics.csv",
        timeseries="results/cases/nbdl{pulse}_frontal_{subject}/timeseries.csv",
        model="results/cases/nbdl{pulse}_frontal_{subject}/model.yaml",
    params:
        muscles=True,
    wildcard_constraints:
        pulse="15g|8g",
        subject="|".join(NBDL_SUBJECTS),
    log:
        "logs/nbdl{pulse}_frontal_{subject}.log",
    script:
        "../scripts/run_nbdl.py"


use rule nbdl_frontal as nbdl_frontal_nomuscles with:
    output:
        metrics="results/cases/nbdl{pulse}_frontal_{subject}_nomuscles/metrics.csv",
        timeseries="results/cases/nbdl{pulse}_frontal_{subject}_nomuscles/timeseries.csv",
        model="results/cases/nbdl{pulse}_frontal_{subject}_nomuscles/model.yaml",
    params:
        muscles=False,
    log:
        "logs/nbdl{pulse}_frontal_{subject}_nomuscles.log",


rule lateral:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        t1="reference_data/nbdl15g_frontal/t1.csv",
    output:
        metrics="results/cases/nbdl7g_lateral_{side}/metrics.csv",
        timeseries="results/cases/nbdl7g_lateral_{side}/timeseries.csv",
        model="results/cases/nbdl7g_lateral_{side}/model.yaml",
    params:
        muscles=True,
    wildcard_constraints:
        side="left|right",
    log:
        "logs/nbdl7g_lateral_{side}.log",
    script:
        "../scripts/run_lateral.py"


use rule lateral as lateral_nomuscles with:
    output:
        metrics="results/cases/nbdl7g_lateral_{side}_nomuscles/metrics.csv",
        timeseries="results/cases/nbdl7g_lateral_{side}_nomuscles/timeseries.csv",
        model="results/cases/nbdl7g_lateral_{side}_nomuscles/model.yaml",
    params:
        muscles=False,
    log:
        "logs/nbdl7g_lateral_{side}_nomuscles.log",


rule vertical:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
    output:
        metrics="results/cases/vertical_{direction}/metrics.csv",
        curve="results/cases/vertical_{direction}/curve.csv",
    wildcard_constraints:
        direction="compression|tension",
    log:
        "logs/vertical_{direction}.log",
    script:
        "../scripts/run_vertical.py"
