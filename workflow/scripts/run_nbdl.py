"""Snakemake adapter: one NBDL 15 g or 8 g frontal case (with or without muscles) (spine_model.cases.writer.write_nbdl_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_nbdl_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    info = write_nbdl_case(snakemake.params.config, snakemake.params.case["variant"], out_dir,
                           Path(snakemake.input.calibrated), Path(snakemake.input.nodes),
                           reference_dir=Path(snakemake.input.t1).parent,
                           muscles=snakemake.params.case["muscles"] != "none")
    print(f"{out_dir.name}: {info.steps} steps, {info.wall_seconds:.2f} s wall")
