"""Snakemake adapter: the sample matrix of the uncertainty sweeps (spine_model.studies.uncertainty.write_design)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.studies.uncertainty import write_design

with redirect_to_log(snakemake.log[0]):
    table = write_design(snakemake.params.config, Path(snakemake.output.samples).parent,
                         Path(snakemake.input.calibrated), Path(snakemake.input.nodes), Path(snakemake.input.ranges))
    print(f"{len(table)} samples (sample 0 = nominal) -> {snakemake.output.samples}")
