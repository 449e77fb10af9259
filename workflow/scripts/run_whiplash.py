"""Snakemake adapter: one whiplash case (spine_model.cases.writer.write_whiplash_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_whiplash_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    pulse_file = Path(snakemake.input.pulse[0]) if snakemake.input.pulse else None
    info = write_whiplash_case(snakemake.params.config, snakemake.params.case, out_dir,
                               Path(snakemake.input.calibrated), Path(snakemake.input.nodes), pulse_file=pulse_file)
    print(f"{out_dir.name}: {info.steps} steps, {info.wall_seconds:.2f} s wall")
