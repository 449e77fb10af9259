"""Snakemake adapter: gather the per-level flexibility cases into the calibration summaries."""
from pathlib import Path

import pandas as pd

from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log

with redirect_to_log(snakemake.log[0]):
    errors = pd.concat([pd.read_csv(path) for path in snakemake.input.errors], ignore_index=True)
    points = pd.concat([pd.read_csv(Path(path).parent / "points.csv") for path in snakemake.input.errors],
                       ignore_index=True)
    atomic_write_csv(snakemake.output.errors, errors)
    atomic_write_csv(snakemake.output.points, points)
    print(errors.to_string())
