"""Snakemake adapter: one whole-spine rear impact (spine_model.cases.writer.write_rear_impact_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_rear_impact_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    info = write_rear_impact_case(snakemake.params.config, snakemake.params.case, out_dir,
                                  Path(snakemake.input.calibrated), Path(snakemake.input.nodes))
    print(f"{out_dir.name}: {info.steps} steps, {info.wall_seconds:.2f} s wall")
