"""Snakemake adapter: +/-1 Nm flexibility case of one level (spine_model.calibration.writer.write_flexibility_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.calibration.writer import write_flexibility_case

with redirect_to_log(snakemake.log[0]):
    errors = write_flexibility_case(snakemake.params.config, snakemake.params.case["variant"],
                                    Path(snakemake.output.errors).parent, Path(snakemake.input.calibrated),
                                    Path(snakemake.input.nodes), reference=Path(snakemake.input.reference))
    print(errors.to_string())
