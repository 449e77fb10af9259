"""Snakemake adapter: Table 1 (max disc tension / compression at 8.5 g per muscle state) beside the paper's values."""
from pathlib import Path

import pandas as pd

from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log
from spine_model.validation import table1

with redirect_to_log(snakemake.log[0]):
    metrics = {Path(p).parent.name.rsplit("_", 1)[1]: pd.read_csv(p) for p in snakemake.input.metrics}
    table = table1(metrics, pd.read_csv(snakemake.input.paper))
    atomic_write_csv(snakemake.output.table, table, float_format="%.1f")
    print(table.to_string())
