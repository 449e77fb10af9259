"""Snakemake adapter: whole-spine vs cervical model, T1 driven alike (spine_model.cases.writer.write_consistency_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_consistency_case

with redirect_to_log(snakemake.log[0]):
    print(write_consistency_case(snakemake.params.config, Path(snakemake.output.metrics).parent,
                                 Path(snakemake.input.calibrated), Path(snakemake.input.nodes)))
