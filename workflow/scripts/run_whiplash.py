"""Snakemake adapter: one whiplash case (spine_model.pipeline.write_whiplash_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.pipeline import write_whiplash_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    info = write_whiplash_case(snakemake.config, out_dir.name, out_dir, Path(snakemake.input.calibrated),
                               Path(snakemake.input.nodes))
    print(f"{out_dir.name}: {info['steps']} steps, {info['wall_seconds']:.2f} s wall")
