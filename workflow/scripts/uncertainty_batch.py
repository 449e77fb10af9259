"""Snakemake adapter: one batch of samples of one case (spine_model.studies.uncertainty.run_batch)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.studies.uncertainty import run_batch

with redirect_to_log(snakemake.log[0]):
    frame = run_batch(snakemake.params.config, snakemake.params.case, Path(snakemake.input.samples),
                      int(snakemake.wildcards.batch), Path(snakemake.output.outputs), Path(snakemake.output.series),
                      Path(snakemake.input.calibrated), Path(snakemake.input.nodes), Path(snakemake.input.ranges),
                      out_units=Path(snakemake.output.units))
    print(f"batch {snakemake.wildcards.batch}: {len(frame)} samples, {(frame['status'] != 'ok').sum()} failed")
