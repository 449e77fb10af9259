"""Snakemake adapter: calibrate to Panjabi 2001 (spine_model.calibration.writer.write_calibration)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.calibration.writer import write_calibration

with redirect_to_log(snakemake.log[0]):
    table = write_calibration(snakemake.params.config, Path(snakemake.output.calibrated).parent,
                              reference=Path(snakemake.input.reference), start_table=Path(snakemake.input.start),
                              nightingale=Path(snakemake.input.nightingale))
    print(table.to_string())
