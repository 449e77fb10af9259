"""Snakemake adapter: one motion-segment load case (spine_model.cases.writer.write_segment_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_segment_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    metrics = write_segment_case(snakemake.params.config, snakemake.params.case["variant"], out_dir,
                                 Path(snakemake.input.calibrated), Path(snakemake.input.nodes))
    print(metrics.to_string())
