"""Snakemake adapter: one-at-a-time sensitivity of the 8.5 g case (spine_model.cases.writer.write_sensitivity)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_sensitivity

with redirect_to_log(snakemake.log[0]):
    table = write_sensitivity(snakemake.params.config, Path(snakemake.output.table), Path(snakemake.input.calibrated),
                              Path(snakemake.input.nodes))
    print(table.to_string())
