"""Snakemake adapter: results/summary/validation.csv from the findings and the calibration."""
from pathlib import Path

import pandas as pd

from spine_model.calibration import cervical as calibration
from spine_model.loading import nbdl
from spine_model.validation import rows as validation
from spine_model.cases.registry import Case, nbdl_suffix
from spine_model.report.validation_figures import segment_comparison_rows
from spine_model.io import atomic_write_csv
from spine_model.logs import redirect_to_log
from spine_model.model.parameters import resolve_model

with redirect_to_log(snakemake.log[0]):
    config = snakemake.params.config
    tolerances = config["tolerances"]
    variant = {c["name"]: c["variant"] for c in snakemake.params.cases}
    # triangular pulses, muscles off: finding F11 and the published peaks, keyed by peak [g]
    triangular = [Case.from_dict(c) for c in snakemake.params.cases
                  if c["family"] == "whiplash" and c["muscles"] == "none" and c["pulse"]["kind"] == "triangular"]
    peaks = {case.pulse.peak_g: pd.read_csv(case.path("metrics.csv")) for case in triangular}
    paper_cases = {c["muscles"]: Case.from_dict(c) for c in snakemake.params.paper_cases}  # 8.5 g, if configured
    table1 = pd.read_csv(snakemake.input.table1)
    rows = []
    if "none" in paper_cases:
        case = paper_cases["none"]
        rows += validation.whiplash_findings(pd.read_csv(case.path("timeseries.csv")),
                                             pd.read_csv(case.path("metrics.csv")), tolerances, case.name,
                                             config["whiplash"]["duration_ms"])
        rows += validation.table1_findings(table1, tolerances, {s: c.name for s, c in paper_cases.items()})
    muscle_metrics = {state: pd.read_csv(case.path("metrics.csv")) for state, case in paper_cases.items()}
    rows += validation.muscle_findings(table1, muscle_metrics, tolerances)
    rows += validation.pulse_level_findings(peaks, tolerances)
    rows += validation.calibration_rows(pd.read_csv(snakemake.input.calibration), tolerances)
    model = resolve_model(config["model_overrides"], calibrated=Path(snakemake.input.calibrated),
                          articulation_nodes=Path(snakemake.input.nodes))
    rows += validation.nightingale_rows(calibration.nightingale_check(model, Path(snakemake.input.nightingale))[1])
    rows += validation.capsule_laxity_rows(model, pd.read_csv(snakemake.input.laxity), tolerances)
    rows += validation.published_peak_rows(peaks, pd.read_csv(snakemake.input.peaks), model, tolerances)
    for paths, head_path, dataset in ((snakemake.input.nbdl, snakemake.input.nbdl_head, "nbdl15g_frontal"),
                                      (snakemake.input.nbdl8g, snakemake.input.nbdl8g_head, "nbdl8g_frontal")):
        head_reference, _ = nbdl.read_nbdl(Path(head_path).parent)  # head displacements relative to the sled
        for path in paths:
            case = Path(path).parent.name
            rows += validation.nbdl_rows(case, variant[case], pd.read_csv(path), head_reference,
                                         nbdl.subject_ids(head_reference), tolerances, dataset=dataset)
    state_of = {c["name"]: c["muscles"] for c in snakemake.params.cases}
    for state in dict.fromkeys(state_of[Path(p).parent.name] for p in snakemake.input.lateral):
        def by_side(paths, state=state):
            return {variant[Path(p).parent.name]: pd.read_csv(p) for p in paths
                    if state_of[Path(p).parent.name] == state}
        rows += validation.lateral_rows(by_side(snakemake.input.lateral), by_side(snakemake.input.lateral_metrics),
                                        tolerances, suffix=nbdl_suffix(state))
    rows += validation.vertical_rows({variant[Path(p).parent.name]: pd.read_csv(p) for p in snakemake.input.vertical})
    segment_level = config["segment"]["level"]
    comparison = segment_comparison_rows(Path(snakemake.input.panjabi_rom), curve=pd.read_csv(snakemake.input.segment_curve),
                                         level=segment_level)
    rows += validation.segment_rows(comparison, tolerances)
    rows += validation.thoracolumbar_rows(pd.read_csv(snakemake.input.thoracolumbar), tolerances)
    rows += validation.whole_spine_rows({Path(p).parent.name: pd.read_csv(p) for p in snakemake.input.whole_spine},
                                        tolerances)
    checked = {part for r in rows for part in r["source"].split(":")[0].split("/") if part.startswith("F")}
    reason = snakemake.params.paper_note or ("needs the muscle states none, passive and active at 8.5 g "
                                             "(config whiplash.muscles)")
    if len(peaks) < 2:
        reason += " The pulse-level finding F11 needs two or more peaks in whiplash.peaks_g."
    rows += validation.findings_not_checked(pd.read_csv(snakemake.input.findings, keep_default_na=False), checked,
                                            reason)
    table = validation.to_frame(rows)
    atomic_write_csv(snakemake.output.validation, table, float_format="%.4g")
    print(table.to_string())
    print(table["status"].value_counts().to_string())
