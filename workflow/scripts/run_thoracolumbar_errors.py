"""Snakemake adapter: thoracolumbar segment model vs data (spine_model.pipeline.write_thoracolumbar_errors)."""
from spine_model.logs import redirect_to_log
from spine_model.pipeline import write_thoracolumbar_errors

with redirect_to_log(snakemake.log[0]):
    print(write_thoracolumbar_errors(snakemake.config, snakemake.output.errors).to_string(index=False))
