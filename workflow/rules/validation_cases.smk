# Validation cases against volunteer experiments: NBDL 15 g frontal (paper Fig 4), 7 g lateral
# (Fig 5), vertical loading of head-T1 (paper text).


rule nbdl_frontal:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        t1="reference_data/nbdl15g_frontal/t1.csv",
    output:
        metrics="results/cases/nbdl15g_frontal_{subject}/metrics.csv",
        timeseries="results/cases/nbdl15g_frontal_{subject}/timeseries.csv",
        model="results/cases/nbdl15g_frontal_{subject}/model.yaml",
    wildcard_constraints:
        subject="|".join(config["nbdl"]["subjects"]),
    log:
        "logs/nbdl15g_frontal_{subject}.log",
    script:
        "../scripts/run_nbdl.py"


rule lateral:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        t1="reference_data/nbdl15g_frontal/t1.csv",
    output:
        metrics="results/cases/nbdl7g_lateral_{side}/metrics.csv",
        timeseries="results/cases/nbdl7g_lateral_{side}/timeseries.csv",
        model="results/cases/nbdl7g_lateral_{side}/model.yaml",
    wildcard_constraints:
        side="left|right",
    log:
        "logs/nbdl7g_lateral_{side}.log",
    script:
        "../scripts/run_lateral.py"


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
