"""Snakemake adapter: bands, indices and failure count of one case (spine_model.studies.uncertainty.aggregate)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.studies.uncertainty import aggregate

with redirect_to_log(snakemake.log[0]):
    result = aggregate(snakemake.params.config, snakemake.wildcards.case, Path(snakemake.input.samples),
                       Path(snakemake.input.design), snakemake.input.outputs, snakemake.input.series,
                       Path(snakemake.output.summary).parent)
    print(result["summary"].to_string(index=False))
