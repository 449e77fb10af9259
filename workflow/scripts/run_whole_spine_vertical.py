"""Snakemake adapter: axial loading of the thoracolumbar column (spine_model.cases.writer.write_whole_spine_vertical_case)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.cases.writer import write_whole_spine_vertical_case

with redirect_to_log(snakemake.log[0]):
    out_dir = Path(snakemake.output.metrics).parent
    print(write_whole_spine_vertical_case(snakemake.params.config, snakemake.params.case["variant"], out_dir,
                                          Path(snakemake.input.calibrated), Path(snakemake.input.nodes))
          .to_string(index=False))
