"""Snakemake adapter: results/cases/<case>/injury.csv from its time series (spine_model.validation.injury)."""
from pathlib import Path

from spine_model.validation import injury
from spine_model.logs import redirect_to_log

with redirect_to_log(snakemake.log[0]):
    table = injury.write_case_injury(Path(snakemake.output.injury).parent,
                                     ranges=injury.physiological_ranges(Path(snakemake.input.ranges)))
    print(table.to_string(index=False))
