# Injury criteria of every dynamic case (spine_model.injury): NIC, Nkm, IV-NIC, upper-neck loads.


rule injury:
    input:
        timeseries=case_output("timeseries.csv"),
        ranges=PANJABI_ROM,  # IV-NIC physiological ranges (spine_model.injury.physiological_ranges)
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
