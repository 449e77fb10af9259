"""Snakemake adapter: results/tables/injury_summary.csv (every injury.csv of the run with its case) and the
injury figures of the whiplash pulse series (spine_model.validation.injury, spine_model.report.figures)."""
from pathlib import Path

import pandas as pd

from spine_model.report import figures
from spine_model.validation import injury
from spine_model.cases.registry import Case
from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log

with redirect_to_log(snakemake.log[0]):
    cases = [Case.from_dict(c) for c in snakemake.params.cases]
    summary = injury.summary_table({case.name: (case.as_dict(), pd.read_csv(f"{case.directory}/injury.csv"))
                                    for case in cases})
    atomic_write_csv(Path(snakemake.output.table), summary)
    curves = {}
    for case in (Case.from_dict(c) for c in snakemake.params.curve_cases):
        curves.setdefault(case.muscles, {})[case.pulse.text] = injury.injury_curves(
            pd.read_csv(case.path("timeseries.csv")), context=case.path("timeseries.csv"))
    out = Path(snakemake.output.figures[0]).parent
    for name, figure in figures.injury_figures(curves, injury.figure_references()).items():
        figures.save_figure(figure, out / name)
    print(f"{len(summary)} rows of {len(cases)} cases; figures of {sum(len(v) for v in curves.values())} series")
