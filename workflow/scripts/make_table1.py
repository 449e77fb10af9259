"""Snakemake adapter: Table 1 (max disc tension / compression per pulse and muscle state) beside the paper's 8.5 g values."""
import pandas as pd

from spine_model.cases.registry import Case
from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log
from spine_model.validation.rows import table1

with redirect_to_log(snakemake.log[0]):
    cases = [Case.from_dict(c) for c in snakemake.params.cases]
    metrics = {(case.pulse.peak_g, case.muscles): pd.read_csv(case.path("metrics.csv")) for case in cases}
    table = table1(metrics, pd.read_csv(snakemake.input.paper))
    atomic_write_csv(snakemake.output.table, table, float_format="%.1f")
    print(table.to_string())
