# Shared helpers: config validation, case lists and target lists (no logic in rules or lambdas).
from pathlib import Path
from spine_model.cases.config import validate_workflow_config
from spine_model.cases.registry import CaseRegistry, rule_config, source_fingerprint

# --config values arrive as text: read by the schema's types; messages name the file or option of the key
validated = validate_workflow_config(config, workflow.config_settings.configfiles, workflow.config_settings.config)
config.clear()
config.update(validated)

CASES = CaseRegistry(config)  # every case of the run, built once (spine_model/cases/registry.py)
CALIBRATED = "results/calibration/calibrated_parameters.csv"  # the run's own cervical calibration
NODES = "results/calibration/articulation_nodes.csv"
PANJABI_2001 = "reference_data/panjabi2001_cervical_flexibility/flexibility.csv"
# the package data tables a model is built from; the packaged cervical calibration is not among
# them (every case uses the run's calibration, CALIBRATED and NODES), nor the uncertainty ranges,
# which only the sweep reads (a change of a range reruns the sweep, not every case)
NOT_MODEL_TABLES = ("calibrated_parameters.csv", "articulation_nodes.csv", "uncertainty_ranges.csv")
MODEL_TABLES = sorted(str(p) for p in Path("spine_model/model/data").glob("*")
                      if p.is_file() and p.name not in NOT_MODEL_TABLES)
# Memory per job [MB] for the scheduler (snakemake --resources mem_mb=N): the peak resident memory
# in the benchmark files of a test-config run (results/benchmarks/*.tsv, max_rss 160-195 MB per
# case job, 830 MB for the calibration; 2026-12-18, this machine), rounded up with a margin.
CASE_MEM_MB = 300
CALIBRATION_MEM_MB = 1000
MUSCLE_STATES = CASES.muscle_states
PAPER_PULSE = CASES.paper_pulse  # 8.5 g, or None when not configured
PAPER_CASES = CASES.muscle_cases(PAPER_PULSE) if PAPER_PULSE else []
MUSCLE_SENSITIVITY = ["results/summary/muscle_latency_sensitivity.csv"] if "active" in MUSCLE_STATES else []
SEGMENT_CASES = CASES.names("segment")
FLEXIBILITY_CASES = CASES.names("flexibility")
NBDL_CASES = CASES.names("nbdl_frontal")
# the dynamic cases whose time series give injury criteria (rule injury, spine_model.validation.injury)
INJURY_FAMILIES = ("whiplash", "nbdl_frontal", "rear_impact")
INJURY_CASES = [name for family in INJURY_FAMILIES for name in CASES.names(family)]
INJURY_CASES_REGEX = "|".join(CASES.names_regex(family) for family in INJURY_FAMILIES)
PANJABI_ROM = "reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv"
NBDL15G_CASES = [case.name for case in CASES.family("nbdl_frontal") if case.series == "15g"]
NBDL8G_CASES = [case.name for case in CASES.family("nbdl_frontal") if case.series == "8g"]
LATERAL_CASES = CASES.names("lateral")
VERTICAL_CASES = CASES.names("vertical")
REAR_IMPACT_CASES = CASES.names("rear_impact")
WHOLE_SPINE_VERTICAL_CASES = CASES.names("whole_spine_vertical")
WHOLE_SPINE_CASES = REAR_IMPACT_CASES + CASES.names("whole_spine_consistency") + WHOLE_SPINE_VERTICAL_CASES
REPORT_PAGES = ["report/_config.yml", "report/_toc.yml"] + sorted(str(p) for p in Path("report").glob("*.md"))
FIGURES = CASES.case_figures()
VALIDATION_FIGURES = CASES.validation_figures()


def case_files(cases, name):
    return [f"results/cases/{case}/{name}" for case in cases]


def case_output(name):
    """Output pattern of a file of the case {case} (rules match their family by wildcard_constraints)."""
    return f"results/cases/{{case}}/{name}"


def case_params(wildcards):
    """The registry entry of the job's case, as plain data (compared by Snakemake's params trigger)."""
    return CASES[wildcards.case].as_dict()


def config_of(rule):
    """The configuration slice a rule's script reads (spine_model.cases.registry.RULE_CONFIG)."""
    return rule_config(config, rule)


def code_of(script):
    """Fingerprint of the spine_model modules and data tables a rule script imports: a package change
    reruns the jobs whose code it changes (Snakemake's params trigger)."""
    return source_fingerprint(Path(workflow.basedir) / "workflow" / "scripts" / script)


def whiplash_config(wildcards):
    return config_of("whiplash" if CASES[wildcards.case].muscles == "none" else "whiplash_muscles")


def nbdl_t1_input(wildcards):
    """The measured T1 motion of an NBDL frontal case's volunteer series (15 g or 8 g)."""
    return f"reference_data/nbdl{CASES[wildcards.case].series}_frontal/t1.csv"


def measured_pulse_inputs(wildcards):
    pulse = CASES[wildcards.case].pulse
    return [pulse.file] if pulse.kind == "measured" else []


def all_targets():
    targets = case_files(CASES.names("whiplash"), "metrics.csv") + case_files(SEGMENT_CASES, "metrics.csv")
    targets += case_files(FLEXIBILITY_CASES, "errors.csv")
    targets += case_files(INJURY_CASES, "injury.csv")
    targets += case_files(NBDL_CASES + LATERAL_CASES + VERTICAL_CASES + WHOLE_SPINE_CASES, "metrics.csv")
    targets += ["results/summary/validation.csv", "results/summary/calibration_errors.csv",
                "results/tables/table1_disc_forces.csv", "results/summary/sensitivity.csv"]
    targets += MUSCLE_SENSITIVITY
    targets += [f"results/figures/{name}.png" for name in FIGURES + VALIDATION_FIGURES]
    # defined in injury.smk / uncertainty.smk (included after this file; called once all are read)
    targets += ["results/tables/injury_summary.csv"] + [f"results/figures/{name}.png" for name in INJURY_FIGURES]
    targets += uncertainty_targets()
    if config["report"]["build"]:
        targets.append("report/_build/html/index.html")
    return targets
