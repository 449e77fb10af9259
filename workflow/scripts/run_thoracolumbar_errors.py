"""Snakemake adapter: thoracolumbar segment model vs data (spine_model.calibration.writer.write_thoracolumbar_errors)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.calibration.writer import write_thoracolumbar_errors

with redirect_to_log(snakemake.log[0]):
    # the three declared reference files lie under <root>/reference_data/<data set>/
    root = Path(snakemake.input.yamamoto).parent.parent.parent
    print(write_thoracolumbar_errors(snakemake.params.config, snakemake.output.errors, root=root).to_string(index=False))
