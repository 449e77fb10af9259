"""Snakemake adapter: band and index figures and the chapter's tables (spine_model.uncertainty_figures)."""
from pathlib import Path

from spine_model.logs import redirect_to_log
from spine_model.uncertainty_figures import write_report_inputs

with redirect_to_log(snakemake.log[0]):
    written = write_report_inputs(snakemake.params.cases, Path(snakemake.input.design), Path("results"),
                                  Path(snakemake.output.fragment).parent, Path(snakemake.params.figures_dir))
    print("\n".join(str(p) for p in written))
