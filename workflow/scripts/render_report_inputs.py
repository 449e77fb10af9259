"""Write the report's generated inputs: markdown fragments and figures in ``report/_generated/``.

Thin wrapper around :mod:`spine_model.report.reporting` (fragments) and :mod:`spine_model.report.figures`
(placeholder images). Reads the results contract; every input is optional: a missing file gives a
fragment saying "not available in this run" and a missing figure a placeholder PNG, so the book
always builds. A present but malformed file stops the run with an error naming the file.

Snakemake (``script:`` directive), all optional::

    params: results_dir="results", reference_dir="reference_data", figures_dir="results/figures",
            out_dir="report/_generated"
    output: "report/_generated/.complete"   # out_dir defaults to the folder of output[0]; a stamp
                                            # output is written with a one-line summary
    log: "logs/report_inputs.log"           # optional

Manual run::

    python workflow/scripts/render_report_inputs.py --results results \
        --reference-data reference_data --out report/_generated
"""

# No `from __future__` import here: Snakemake prepends its preamble to this file.
import argparse
import json
import sys
from pathlib import Path

import pandas as pd
import yaml

from spine_model.io import atomic_copy, atomic_write_text
from spine_model.report import reporting as R

VALIDATION_GROUPS = ("whiplash", "calibration", "segment", "nbdl", "lateral", "vertical", "whole_spine", "findings",
                     "other")
CASE_METRICS = {  # fragment name -> case directories whose metrics.csv it tabulates
    "metrics_nbdl.md": "nbdl15g_frontal_*",
    "metrics_nbdl8g.md": "nbdl8g_frontal_*",
    "metrics_lateral.md": "nbdl7g_lateral_*",
    "metrics_vertical.md": "vertical_*",
    "metrics_whole_spine.md": "*whole_spine*",
}
MUSCLE_TABLE_COLUMNS = ["name", "group", "side", "max_isometric_force_N", "optimal_fibre_length_m",
                        "tendon_slack_length_m", "pennation_at_optimal_rad", "normalised_fibre_length_rest",
                        "passive_force_rest_N", "included", "source"]
BONY_CONTACT_TABLE_COLUMNS = ["level", "side", "x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z", "gap_m",
                              "mesh_contact_angle_deg", "reference_extension_deg", "engagement_angle_deg"]


class InputError(RuntimeError):
    """A present input file that cannot be read (names the file)."""


# ---------------------------------------------------------------------------------------------
# I/O helpers
# ---------------------------------------------------------------------------------------------
def read_csv(path: Path, required: list[str] | None = None) -> pd.DataFrame | None:
    """The table at ``path``, or None when the file does not exist."""
    if not path.is_file():
        return None
    try:
        df = pd.read_csv(path)
    except Exception as exc:  # noqa: BLE001 - re-raised with the file name
        raise InputError(f"{path}: cannot be read as CSV ({exc})") from exc
    if required:
        missing = [c for c in required if c not in df.columns]
        if missing:
            raise InputError(f"{path}: missing column(s) {missing}; found {list(df.columns)}")
    return df


def read_yaml(path: Path):
    try:
        with open(path, encoding="utf-8") as fh:
            return yaml.safe_load(fh)
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: invalid YAML ({exc})") from exc


# ---------------------------------------------------------------------------------------------
# Fragments
# ---------------------------------------------------------------------------------------------
def render(results_dir, reference_dir, out_dir, figures_dir=None, config=None, pulse_cases=None, muscle_cases=None,
           paper_note=None, figure_names=None) -> dict:
    """Write every fragment and figure; returns the manifest (also written as manifest.json).

    ``config``: the run's configuration (the numbers the prose restates from it, see
    :func:`render_quoted_numbers`); None leaves those numbers "n/a". ``pulse_cases`` /
    ``muscle_cases`` (spine_model.cases.registry dicts: one case per pulse, muscles off / every pulse
    and muscle state), ``paper_note`` and ``figure_names`` come from the Snakemake rule; without
    them the cases of ``config`` (or of config/config.yaml) are used."""
    from spine_model.cases.registry import Case, CaseRegistry
    if pulse_cases is None or figure_names is None:
        registry = CaseRegistry(config) if config else _default_registry()
        if pulse_cases is None:
            pulse_cases = [c.as_dict() for c in registry.pulse_cases]
            muscle_cases = [c.as_dict() for c in registry.table1_cases]
            paper_note = registry.paper_note
        if figure_names is None:
            from spine_model.report.figures import INJURY_FIGURES
            figure_names = registry.case_figures() + registry.validation_figures() + list(INJURY_FIGURES)
    pulse_cases = [Case.from_dict(c) for c in pulse_cases]
    muscle_cases = [Case.from_dict(c) for c in (muscle_cases or [])]
    results_dir, reference_dir, out_dir = Path(results_dir), Path(reference_dir), Path(out_dir)
    figures_dir = Path(figures_dir) if figures_dir else results_dir / "figures"
    manifest: dict = {"fragments": {}, "figures": {}}

    def put(name: str, text: str, available: bool) -> None:
        atomic_write_text(out_dir / name, text)
        manifest["fragments"][name] = "generated" if available else "placeholder"

    # validation ---------------------------------------------------------------------------
    vpath = results_dir / "summary" / "validation.csv"
    validation = read_csv(vpath, R.VALIDATION_COLUMNS)
    if validation is None:
        missing = R.not_available("Validation results (results/summary/validation.csv)")
        put("validation_summary.md", missing, False)
        put("validation_all.md", missing, False)
        for g in VALIDATION_GROUPS:
            put(f"validation_{g}.md", missing, False)
    else:
        put("validation_summary.md", R.pass_fail_summary(validation), True)
        put("validation_all.md", R.validation_table(validation), True)
        groups = R.validation_groups(validation)
        for g, df in groups.items():
            put(f"validation_{g}.md", R.validation_table(df), True)
            if g not in VALIDATION_GROUPS:
                manifest.setdefault("extra_groups", []).append(g)

        put("iso_scores.md", R.markdown_table(R.iso_score_table(validation), float_format="{:.3f}",
                                              empty_text="*No ISO 18571 scores in this run.*"), True)
        put("iso_summary.md", R.markdown_table(R.nbdl_iso_summary(validation), float_format="{:.3f}",
                                               empty_text="*No ISO 18571 scores in this run.*"), True)
    if validation is None:
        for name in ("iso_scores.md", "iso_summary.md"):
            put(name, R.not_available("ISO 18571 scores (results/summary/validation.csv)"), False)

    # metrics of the validation cases, one column per case -----------------------------------
    for fragment, pattern in CASE_METRICS.items():
        tables = {}
        for case_dir in sorted((results_dir / "cases").glob(pattern)):
            df = read_csv(case_dir / "metrics.csv", ["metric", "value"])
            if df is not None:
                tables[case_dir.name] = df
        put(fragment, R.metrics_comparison(tables) if tables
            else R.not_available(f"Metrics of the cases results/cases/{pattern}"), bool(tables))

    # the seated rear impact: checks per case and the seat's parameter table ------------------
    from spine_model.cases import seat as seat_module
    from spine_model.validation.seat_checks import seat_checks_table
    checks = seat_checks_table(results_dir / "cases")
    put("seat_checks.md", R.markdown_table(checks, float_format="{:.3g}") if len(checks)
        else R.not_available("The seated rear-impact cases results/cases/rear_impact_whole_spine_*"), bool(len(checks)))
    put("seat_parameters.md", R.markdown_table(seat_module.seat_parameter_table(), float_format="{:.4g}"), True)

    # musculature: the muscle set (package data) and the latency sensitivity ------------------
    from spine_model.model.parameters import DATA_DIR
    muscles = read_csv(DATA_DIR / "muscles.csv", MUSCLE_TABLE_COLUMNS)
    put("muscle_table.md", R.markdown_table(muscles[MUSCLE_TABLE_COLUMNS], float_format="{:.4g}")
        if muscles is not None else R.not_available("The muscle set (spine_model/model/data/muscles.csv)"),
        muscles is not None)
    contacts = read_csv(DATA_DIR / "bony_contacts.csv", BONY_CONTACT_TABLE_COLUMNS)
    put("bony_contacts.md", R.markdown_table(contacts[BONY_CONTACT_TABLE_COLUMNS], float_format="{:.4g}")
        if contacts is not None else R.not_available("The bony contacts (spine_model/model/data/bony_contacts.csv)"),
        contacts is not None)
    calibration = read_csv(Path(DATA_DIR) / "nbdl_controller_calibration.csv", ["iso_mean", "status"])
    put("controller_calibration.md", R.markdown_table(calibration, float_format="{:.3g}") if calibration is not None
        else R.not_available("The controller calibration (spine_model/model/data/nbdl_controller_calibration.csv)"),
        calibration is not None)
    lpath = results_dir / "summary" / "muscle_latency_sensitivity.csv"
    latency = read_csv(lpath, ["latency_ms", "peak_head_extension_deg"])
    put("muscle_sensitivity.md", R.markdown_table(latency, float_format="{:.1f}") if latency is not None
        else R.not_available("Latency sensitivity (results/summary/muscle_latency_sensitivity.csv)"),
        latency is not None)

    # thoracolumbar segments against their data ------------------------------------------------
    tpath_tl = results_dir / "summary" / "thoracolumbar_calibration_errors.csv"
    tl_errors = read_csv(tpath_tl, ["level", "direction", "unit", "rms_error", "error_at_max_load"])
    put("thoracolumbar_errors.md",
        R.markdown_table(tl_errors[[c for c in ("level", "direction", "quantity", "unit", "n_points", "rms_error",
                                                "max_load", "load_unit", "model_at_max_load", "reference_at_max_load",
                                                "reference_lower", "reference_upper", "error_at_max_load")
                                    if c in tl_errors]],
                         float_format="{:.3g}") if tl_errors is not None
        else R.not_available("Thoracolumbar errors (results/summary/thoracolumbar_calibration_errors.csv)"),
        tl_errors is not None)

    # calibration --------------------------------------------------------------------------
    epath = results_dir / "summary" / "calibration_errors.csv"
    errors = read_csv(epath, ["level", "direction", "rms_error_deg"])
    put("calibration_errors.md",
        R.calibration_errors_table(errors) if errors is not None
        else R.not_available("Calibration errors (results/summary/calibration_errors.csv)"),
        errors is not None)

    # calibration beyond the neutral zone (Nightingale 2007), before / after ------------------
    if validation is not None:
        from spine_model.calibration import cervical as calibration
        from spine_model.model.parameters import DATA_DIR
        previous = pd.read_csv(DATA_DIR / "previous_model_nightingale2007.csv", comment="#")
        panjabi_path = reference_dir / "panjabi2001_cervical_flexibility" / "flexibility.csv"
        nightingale_path = reference_dir / "nightingale2007_cervical_flexibility" / "flexibility.csv"
        conflict = None
        if panjabi_path.is_file() and nightingale_path.is_file():
            # the O-C2 extension at -1 Nm of both data sets (the conflict the chapter explains)
            panjabi_deg = calibration.panjabi_oc2_rotation(calibration.load_reference(panjabi_path), "extension")
            ng = calibration.load_nightingale(nightingale_path)
            ng_1Nm = ng[(ng["segment"] == "O-C2") & (ng["moment_Nm"] == -calibration.CONFLICT_MOMENT)].iloc[0]
            conflict = {"panjabi_deg": panjabi_deg, "nightingale_mean_deg": ng_1Nm["mean_rotation_deg"],
                        "nightingale_lower_deg": ng_1Nm["lower_rotation_deg"]}
        put("calibration_nightingale.md", R.nightingale_before_after(validation, previous, conflict), True)
    else:
        put("calibration_nightingale.md", R.not_available("Validation results (results/summary/validation.csv)"), False)

    # 8.5 g whiplash before / after the calibration beyond the neutral zone ---------------------
    from spine_model.model.parameters import DATA_DIR as _data_dir
    previous_whiplash = pd.read_csv(_data_dir / "previous_model_whiplash_8.5g.csv", comment="#")
    whiplash_metrics = {}
    for state in ("none", "passive", "active"):
        frame = read_csv(results_dir / "cases" / f"whiplash_8.5g_{state}" / "metrics.csv", ["metric", "value"])
        if frame is not None:
            whiplash_metrics[state] = frame
    put("whiplash_before_after.md", R.whiplash_before_after(previous_whiplash, whiplash_metrics), bool(whiplash_metrics))
    put("section_loads.md", R.section_load_table(whiplash_metrics), bool(whiplash_metrics))

    # table 1 ------------------------------------------------------------------------------
    tpath = results_dir / "tables" / "table1_disc_forces.csv"
    table1 = read_csv(tpath, ["muscles", "quantity", "level", "model_N", "paper_N"])
    put("table1.md",
        R.table1_markdown(table1) if table1 is not None
        else R.not_available("Disc force table (results/tables/table1_disc_forces.csv)"),
        table1 is not None)

    # sensitivity of the 8.5 g case ------------------------------------------------------------
    spath = results_dir / "summary" / "sensitivity.csv"
    sensitivity = read_csv(spath, ["label", "overrides", "peak_head_extension_deg"])
    put("sensitivity.md",
        R.markdown_table(sensitivity, float_format="{:.1f}") if sensitivity is not None
        else R.not_available("Sensitivity runs (results/summary/sensitivity.csv)"), sensitivity is not None)

    # motion segment C3-C4 (Fig 6 loads) ---------------------------------------------------------
    segment_rows = []
    for case_dir in sorted((results_dir / "cases").glob("segment_*_*")):
        if case_dir.name.endswith("_flexibility"):
            continue
        df = read_csv(case_dir / "metrics.csv", ["metric", "value"])
        if df is not None:
            values = dict(zip(df["metric"], df["value"]))
            segment_rows.append({"case": case_dir.name, **{k: values.get(k) for k in (
                "load", "translation_x_mm", "translation_y_mm", "translation_z_mm",
                "rotation_x_deg", "rotation_y_deg", "rotation_z_deg")}})
    put("segment_loads.md",
        R.markdown_table(pd.DataFrame(segment_rows), float_format="{:.3g}") if segment_rows
        else R.not_available("Motion segment cases (results/cases/segment_*)"), bool(segment_rows))

    # metrics and sections per whiplash pulse (the pulses of the run) ---------------------------
    metrics = {}
    for case in pulse_cases:
        df = read_csv(results_dir / "cases" / case.name / "metrics.csv", ["metric", "value"])
        if df is not None:
            metrics[case.pulse.text] = df
        put(f"metrics_{case.pulse.label}.md",
            R.metrics_table(df) if df is not None
            else R.not_available(f"Metrics of {case.name} (results/cases/{case.name}/metrics.csv)"),
            df is not None)
    put("metrics_whiplash.md",
        R.metrics_comparison(metrics) if metrics
        else R.not_available("Metrics of the whiplash cases"), bool(metrics))
    put("whiplash_pulses.md", R.pulse_sections(pulse_cases), bool(pulse_cases))
    put("whiplash_max_rotation.md", R.max_rotation_section(pulse_cases), True)
    put("muscles_kinematics.md", R.muscle_figure_sections(muscle_cases), True)
    put("paper_note.md", R.paper_note_markdown(paper_note), True)
    muscle_pulse = next((c.pulse for c in muscle_cases if c.pulse.is_paper_pulse),
                        muscle_cases[0].pulse if muscle_cases else None)
    muscle_tables = {}
    for case in muscle_cases:
        df = read_csv(results_dir / "cases" / case.name / "metrics.csv", ["metric", "value"])
        if case.pulse == muscle_pulse and df is not None:
            muscle_tables[case.name] = df
    put("metrics_muscles.md", R.metrics_comparison(muscle_tables) if muscle_tables
        else R.not_available("Metrics of the muscle states"), bool(muscle_tables))

    # injury criteria of every dynamic case (results/tables/injury_summary.csv) ----------------
    from spine_model.validation.injury import REFERENCE_VALUES
    injury_summary = read_csv(results_dir / "tables" / "injury_summary.csv", R.INJURY_SUMMARY_COLUMNS)
    for name, text in R.injury_fragments(injury_summary, REFERENCE_VALUES).items():
        put(name, text, injury_summary is not None or name == "injury_references.md")

    # parameters: the resolved model of the paper's case (8.5 g) or else of the first pulse -------
    resolved = next((c for c in pulse_cases if c.pulse.is_paper_pulse), pulse_cases[0] if pulse_cases else None)
    rel = f"cases/{resolved.name}/model.yaml" if resolved else None
    if rel and (results_dir / rel).is_file():
        put("parameters.md", R.parameters_markdown(read_yaml(results_dir / rel), f"results/{rel}"), True)
    else:
        put("parameters.md", R.not_available(f"Resolved model parameters (results/{rel})"), False)

    # provenance ----------------------------------------------------------------------------
    records = {}
    if reference_dir.is_dir():
        for rec in sorted(reference_dir.glob("*/provenance.yaml")):
            records[rec.parent.name] = read_yaml(rec)
    put("provenance.md", R.provenance_markdown(records), bool(records))

    # figures -------------------------------------------------------------------------------
    fig_out = out_dir / "figures"
    fig_out.mkdir(parents=True, exist_ok=True)
    status = {}
    placeholder_needed = []
    for name in figure_names:
        src = figures_dir / f"{name}.png"
        if src.is_file():
            atomic_copy(src, fig_out / f"{name}.png")
            status[name] = True
        else:
            placeholder_needed.append(name)
            status[name] = False
    if placeholder_needed:
        from spine_model.report import figures as F  # matplotlib only when needed
        for name in placeholder_needed:
            F.save_figure(F.placeholder_figure(name), fig_out / name, formats=("png",))
    manifest["figures"] = {k: ("copied" if v else "placeholder") for k, v in status.items()}
    put("figures_status.md", R.figure_status_table(status), True)

    render_quoted_numbers(results_dir, out_dir, config, put, manifest)

    # uncertainty chapter: its tables and figures (report/_generated/uncertainty/)
    from spine_model.report.uncertainty_figures import write_fragment
    write_fragment(results_dir, out_dir, (config or {}).get("uncertainty", {}).get("cases"), figures_dir)

    atomic_write_text(out_dir / "manifest.json", json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return manifest


def render_quoted_numbers(results_dir: Path, out_dir: Path, config, put, manifest: dict) -> None:
    """The numbers the prose quotes (``{{key}}`` in report/*.md): ``numbers.yml`` for the book's
    substitutions and ``report_numbers.md``, the table of every quoted number with its source.
    Numbers whose input is not in this run are "n/a" and listed in the manifest."""
    from spine_model.report import numbers as N
    try:
        numbers = N.quoted_numbers(results_dir, config)
    except N.NumberInputError as exc:
        raise InputError(str(exc)) from exc
    atomic_write_text(out_dir / "numbers.yml", N.substitutions_yaml(numbers))
    unavailable = sorted(key for key, n in numbers.items() if not n.available)
    put("report_numbers.md", R.markdown_table(N.numbers_table(numbers)), True)  # n/a rows are listed in it
    manifest["numbers"] = {"quoted": len(numbers), "unavailable": unavailable}


# ---------------------------------------------------------------------------------------------
# Entry points
# ---------------------------------------------------------------------------------------------
def _from_snakemake(sm) -> dict:
    """Run from a Snakemake ``script:`` rule.

    The output folder is ``params.out_dir`` if given, else the folder of ``output[0]`` (a stamp
    such as ``report/_generated/.complete`` or ``manifest.json``), or ``output[0]`` itself when it
    is a ``directory()`` output. Declared output files that rendering did not write (stamps) are
    written afterwards with a short summary. Messages go to ``log[0]`` when a log is declared.
    """
    params = sm.params
    cases = dict(pulse_cases=getattr(params, "pulse_cases", None), muscle_cases=getattr(params, "muscle_cases", None),
                 paper_note=getattr(params, "paper_note", None), figure_names=getattr(params, "figures", None))
    results_dir = getattr(params, "results_dir", "results")
    reference_dir = getattr(params, "reference_dir", "reference_data")
    figures_dir = getattr(params, "figures_dir", None)
    out_dir = getattr(params, "out_dir", None)
    config = getattr(params, "config", None) or getattr(sm, "config", None)
    outputs = [Path(p) for p in sm.output]
    if out_dir is None:
        if outputs:
            first = outputs[0]
            out_dir = first if (first.is_dir() or first.name == "_generated") else first.parent
        else:
            out_dir = Path("report") / "_generated"

    def run() -> dict:
        manifest = render(results_dir, reference_dir, out_dir, figures_dir, config, **cases)
        summary = _summary(manifest, out_dir)
        print(summary)
        for path in outputs:
            if not path.exists():
                atomic_write_text(path, summary + "\n")
        return manifest

    if len(sm.log):
        try:
            from spine_model.logs import redirect_to_log
        except ImportError:  # pragma: no cover - older package layout
            return run()
        with redirect_to_log(sm.log[0]):
            return run()
    return run()


def _default_registry():
    """The cases of the default configuration (config/config.yaml), for a run without Snakemake."""
    from spine_model.cases.registry import CaseRegistry
    from spine_model.cases.config import REPO, load_config
    return CaseRegistry(load_config(REPO / "config" / "config.yaml"))


def _load_run_config(configfile) -> dict:
    """config/config.yaml with ``configfile`` merged over it, as Snakemake does (validated)."""
    from spine_model.cases.config import ConfigError, REPO, validate_config
    merged = read_yaml(REPO / "config" / "config.yaml") or {}
    if configfile:
        if not Path(configfile).is_file():
            raise InputError(f"{configfile}: configuration file not found")
        _merge(merged, read_yaml(Path(configfile)) or {})
    try:
        return validate_config(merged, origin=str(configfile or REPO / "config" / "config.yaml"))
    except ConfigError as exc:
        raise InputError(str(exc)) from exc


def _merge(base: dict, update: dict) -> dict:
    for key, value in update.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value)
        else:
            base[key] = value
    return base


def _summary(manifest: dict, out_dir) -> str:
    n_ph = sum(v == "placeholder" for v in manifest["fragments"].values())
    n_fig = sum(v == "placeholder" for v in manifest["figures"].values())
    numbers = manifest.get("numbers", {})
    return (f"render_report_inputs: {len(manifest['fragments'])} fragments ({n_ph} placeholders), "
            f"{len(manifest['figures'])} figures ({n_fig} placeholders), "
            f"{numbers.get('quoted', 0)} quoted numbers ({len(numbers.get('unavailable', []))} n/a) -> {out_dir}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default="results", help="results folder (default: results)")
    ap.add_argument("--reference-data", default="reference_data",
                    help="folder with <dataset>/provenance.yaml (default: reference_data)")
    ap.add_argument("--figures", default=None, help="figure folder (default: <results>/figures)")
    ap.add_argument("--out", default="report/_generated",
                    help="output folder (default: report/_generated)")
    ap.add_argument("--configfile", default=None,
                    help="the run's configuration, merged over config/config.yaml (default: config/config.yaml)")
    args = ap.parse_args(argv)
    try:
        config = _load_run_config(args.configfile)
        manifest = render(args.results, args.reference_data, args.out, args.figures, config)
    except InputError as exc:
        print(f"render_report_inputs: {exc}", file=sys.stderr)
        return 2
    print(_summary(manifest, args.out))
    return 0


if "snakemake" in globals():
    _from_snakemake(globals()["snakemake"])
elif __name__ == "__main__":
    sys.exit(main())
