"""Snakemake adapter: one whole-spine rear impact (spine_model.pipeline.write_rear_impact_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.pipeline import write_rear_impact_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    # rule rear_impact_muscles has a {state} wildcard ('passive'); rule rear_impact has none
    muscles = getattr(snakemake.wildcards, "state", "none")
    info = write_rear_impact_case(snakemake.config, snakemake.wildcards.pulse, out_dir, muscles=muscles)
    print(f"{out_dir.name}: {info['steps']} steps, {info['wall_seconds']:.2f} s wall")
