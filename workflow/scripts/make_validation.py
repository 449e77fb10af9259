"""Snakemake adapter: results/summary/validation.csv from the findings and the calibration."""
from pathlib import Path

import pandas as pd

from spine_model import calibration, nbdl, validation
from spine_model.config import REPO
from spine_model.validation_figures import segment_comparison_rows
from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log
from spine_model.parameters import resolve_model

with redirect_to_log(snakemake.log[0]):
    config = snakemake.config
    tolerances = config["tolerances"]
    metrics = {Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.metrics}
    series = {Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.timeseries}
    peaks = {float(name.split("_")[1][:-1]): frame for name, frame in metrics.items()}
    rows = []
    if "whiplash_8.5g_none" in series:
        rows += validation.whiplash_findings(series["whiplash_8.5g_none"], metrics["whiplash_8.5g_none"],
                                             tolerances, "whiplash_8.5g_none", config["whiplash"]["duration_ms"])
        rows += validation.table1_findings(pd.read_csv(snakemake.input.table1), tolerances, "whiplash_8.5g_none")
    muscle_metrics = {Path(p).parent.name.rsplit("_", 1)[1]: pd.read_csv(p) for p in snakemake.input.muscle_metrics}
    rows += validation.muscle_findings(pd.read_csv(snakemake.input.table1), muscle_metrics, tolerances)
    rows += validation.pulse_level_findings(peaks, tolerances)
    rows += validation.calibration_rows(pd.read_csv(snakemake.input.calibration), tolerances)
    model = resolve_model(config["model_overrides"], calibrated=Path(snakemake.input.calibrated),
                          articulation_nodes=Path(snakemake.input.nodes))
    rows += validation.nightingale_rows(calibration.nightingale_check(model, REPO / calibration.NIGHTINGALE)[1])
    rows += validation.capsule_laxity_rows(model, pd.read_csv(snakemake.input.laxity), tolerances)
    rows += validation.published_peak_rows(peaks, pd.read_csv(snakemake.input.peaks), model, tolerances)
    for paths, head_path, dataset in ((snakemake.input.nbdl, snakemake.input.nbdl_head, "nbdl15g_frontal"),
                                      (snakemake.input.nbdl8g, snakemake.input.nbdl8g_head, "nbdl8g_frontal")):
        head_reference = pd.read_csv(head_path)
        for path in paths:
            case = Path(path).parent.name
            rows += validation.nbdl_rows(case, validation.nbdl_subject_of_case(case, dataset), pd.read_csv(path),
                                         head_reference, nbdl.subject_ids(head_reference), tolerances,
                                         dataset=dataset)
    def side_of(path):
        return Path(path).parent.name.removeprefix("nbdl7g_lateral_").removesuffix("_nomuscles")

    for suffix in ("", "_nomuscles"):
        def mine(paths, suffix=suffix):
            return [p for p in paths if Path(p).parent.name.endswith("_nomuscles") == (suffix == "_nomuscles")]
        rows += validation.lateral_rows({side_of(p): pd.read_csv(p) for p in mine(snakemake.input.lateral)},
                                        {side_of(p): pd.read_csv(p) for p in mine(snakemake.input.lateral_metrics)},
                                        tolerances, suffix=suffix)
    rows += validation.vertical_rows({Path(p).parent.name.removeprefix("vertical_"): pd.read_csv(p)
                                      for p in snakemake.input.vertical})
    segment_level = config["segment"]["level"]
    comparison = segment_comparison_rows(curve=pd.read_csv(snakemake.input.segment_curve), level=segment_level)
    rows += validation.segment_rows(comparison, tolerances)
    rows += validation.thoracolumbar_rows(pd.read_csv(snakemake.input.thoracolumbar), tolerances)
    rows += validation.whole_spine_rows({Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.whole_spine},
                                        tolerances)
    checked = {part for r in rows for part in r["source"].split(":")[0].split("/") if part.startswith("F")}
    rows += validation.findings_not_checked(pd.read_csv(snakemake.input.findings, keep_default_na=False), checked,
                                            "needs the muscle states none, passive and active at 8.5 g (config whiplash.muscles)")
    table = validation.to_frame(rows)
    atomic_write_csv(snakemake.output.validation, table, float_format="%.4g")
    print(table.to_string())
    print(table["status"].value_counts().to_string())
