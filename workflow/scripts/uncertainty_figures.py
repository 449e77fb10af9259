"""Snakemake adapter: band and index figures of every swept case (spine_model.report.uncertainty_figures)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.report.uncertainty_figures import write_figures

with redirect_to_log(snakemake.log[0]):
    written = write_figures(snakemake.params.cases, Path(snakemake.params.results_dir),
                            Path(snakemake.params.figures_dir))
    print("\n".join(str(p) for p in written))
