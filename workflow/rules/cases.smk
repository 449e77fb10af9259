# Whiplash bench-top sled cases and motion-segment load cases.


rule whiplash:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
        pulse=measured_pulse_inputs,
    output:
        metrics="results/cases/whiplash_{pulse}_{muscles}/metrics.csv",
        timeseries="results/cases/whiplash_{pulse}_{muscles}/timeseries.csv",
        poses="results/cases/whiplash_{pulse}_{muscles}/poses.csv",
        model="results/cases/whiplash_{pulse}_{muscles}/model.yaml",
    wildcard_constraints:
        pulse="[A-Za-z0-9_.]+?",
        muscles="none|passive|active|controlled",
    log:
        "logs/whiplash_{pulse}_{muscles}.log",
    script:
        "../scripts/run_whiplash.py"


rule segment:
    input:
        calibrated=CALIBRATED,
        nodes=NODES,
    output:
        metrics="results/cases/segment_{tag}_{load}/metrics.csv",
        response="results/cases/segment_{tag}_{load}/response.csv",
    wildcard_constraints:
        tag=SEGMENT_LEVEL_TAG,
        load="|".join(SEGMENT_LOADS),
    log:
        "logs/segment_{tag}_{load}.log",
    script:
        "../scripts/run_segment.py"
