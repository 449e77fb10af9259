"""Snakemake adapter: 8.5 g active muscles at several reflex latencies (spine_model.cases.writer)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_muscle_sensitivity

with redirect_to_log(snakemake.log[0]):
    table = write_muscle_sensitivity(snakemake.params.config, Path(snakemake.output.table),
                                     Path(snakemake.input.calibrated), Path(snakemake.input.nodes))
    print(table.to_string(index=False))
