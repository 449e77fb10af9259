# Injury criteria of every dynamic case (spine_model.validation.injury): NIC, Nkm, IV-NIC, upper-neck loads;
# the run's summary table and the figures of the "Injury criteria" chapter.
from spine_model.report.figures import INJURY_FIGURES


rule injury:
    input:
        timeseries=case_output("timeseries.csv"),
        ranges=PANJABI_ROM,  # IV-NIC physiological ranges (spine_model.validation.injury.physiological_ranges)
        tables=MODEL_TABLES,  # the OC offset from the head CG (joints.csv, bodies.csv: spine_model.validation.injury.head_oc_offset)
    output:
        injury=case_output("injury.csv"),
    params:
        case=case_params,
        code=code_of("write_injury.py"),
    wildcard_constraints:
        case=INJURY_CASES_REGEX,
    threads: 1
    log:
        "logs/{case}_injury.log",
    script:
        "../scripts/write_injury.py"


rule injury_summary:
    input:
        injury=case_files(INJURY_CASES, "injury.csv"),
        timeseries=CASES.paths(CASES.table1_cases, "timeseries.csv"),  # the curves of the whiplash pulse series
        tables=MODEL_TABLES,
    output:
        table="results/tables/injury_summary.csv",
        figures=[f"results/figures/{name}.png" for name in INJURY_FIGURES],
    params:
        cases=[CASES[name].as_dict() for name in INJURY_CASES],
        curve_cases=[case.as_dict() for case in CASES.table1_cases],
        code=code_of("make_injury_summary.py"),
    log:
        "logs/injury_summary.log",
    script:
        "../scripts/make_injury_summary.py"
