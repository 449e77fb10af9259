# spine_model pipeline: calibration -> cases -> summaries and figures -> Jupyter Book report.
# Run: snakemake --cores 2   (config: config/config.yaml, validated by workflow/schemas/config.schema.yaml)
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/cases.smk"
include: "workflow/rules/validation_cases.smk"
include: "workflow/rules/whole_spine.smk"
include: "workflow/rules/summary.smk"
include: "workflow/rules/injury.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/uncertainty.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        all_targets(),
    default_target: True
