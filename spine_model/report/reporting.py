"""Turn results tables into MyST markdown fragments for the Jupyter Book report.

Pure functions: DataFrames / dicts in, markdown strings out, no file access. The fragments are
written by ``workflow/scripts/render_report_inputs.py`` into ``report/_generated/`` and pulled into
the pages with ``{include}``. Fragments never contain headings above level 2 (``##``) so they can
be included under a page title without breaking the heading hierarchy.

Text taken from the data is escaped so that a pipe, an asterisk or a dollar sign in a cell can
neither break a table nor start emphasis / maths; URLs are kept clickable as autolinks.
"""
from __future__ import annotations

import math
import re
from typing import Iterable, Mapping

import numpy as np
import pandas as pd

NA_REP = "–"
"""Shown for missing values (en dash)."""

NOT_AVAILABLE = "not available in this run"

VALIDATION_COLUMNS = ["case", "quantity", "unit", "model", "reference", "lower", "upper", "source",
                      "status"]
OPTIONAL_VALIDATION_COLUMNS = ["score", "relative_error"]  # shown when present
STATUSES = ("pass", "fail", "no-data")

LEVEL_ORDER = ("C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1")
MUSCLE_ORDER = ("none", "passive", "active")

_URL_RE = re.compile(r"(https?://[^\s<>)\]]+[^\s<>)\].,;:])")
_SPECIAL = set("\\`*_$<>[]|{}~#")


# ---------------------------------------------------------------------------------------------
# Escaping and formatting
# ---------------------------------------------------------------------------------------------
def _escape_plain(text: str) -> str:
    return "".join("\\" + ch if ch in _SPECIAL else ch for ch in text)


def escape_markdown(text) -> str:
    """Escape markdown / MyST syntax in ``text`` (one line; newlines become spaces).

    Every character that could start emphasis, code, maths, a role, HTML or a table cell boundary
    is backslash-escaped; ``http(s)://`` URLs become ``<...>`` autolinks.
    """
    text = " ".join(str(text).split("\n")).strip()
    out = []
    pos = 0
    for m in _URL_RE.finditer(text):
        out.append(_escape_plain(text[pos:m.start()]))
        out.append(f"<{m.group(1)}>")
        pos = m.end()
    out.append(_escape_plain(text[pos:]))
    return "".join(out)


def _is_missing(value) -> bool:
    if value is None:
        return True
    try:
        return bool(pd.isna(value))
    except (TypeError, ValueError):
        return False


def format_value(value, float_format="{:.4g}", na_rep: str = NA_REP) -> str:
    """Format one cell: floats with ``float_format`` (``"{:.3f}"``, ``"%.3f"`` or a callable),
    integers as integers, booleans as ``yes`` / ``no``, missing as ``na_rep``, text escaped."""
    if _is_missing(value):
        return na_rep
    if isinstance(value, (bool, np.bool_)):
        return "yes" if bool(value) else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, np.floating):
        value = float(value)
    if isinstance(value, float):
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        if callable(float_format):
            return escape_markdown(float_format(value))
        if "{" in float_format:
            return escape_markdown(float_format.format(value))
        return escape_markdown(float_format % value)
    return escape_markdown(value)


def markdown_table(df: pd.DataFrame, float_format="{:.4g}", na_rep: str = NA_REP,
                   raw_columns: Iterable[str] = (), empty_text: str = "*No rows.*") -> str:
    """A pipe table (MyST / CommonMark-GFM) of ``df`` (index not shown).

    ``float_format``: a ``str.format`` pattern (``"{:.2f}"``), a %-pattern (``"%.2f"``), a callable,
    or a dict column -> any of these. Numeric columns are right-aligned. Cells are escaped
    (``|`` -> ``\\|`` ...), except in ``raw_columns`` which already hold markdown.
    Returns ``empty_text`` for a table without rows.
    """
    if df is None or len(df) == 0:
        return empty_text + "\n"
    raw = set(raw_columns)
    columns = list(df.columns)
    header = "| " + " | ".join(escape_markdown(c) for c in columns) + " |"
    aligns = []
    for c in columns:
        numeric = pd.api.types.is_numeric_dtype(df[c]) and not pd.api.types.is_bool_dtype(df[c])
        aligns.append("---:" if numeric else ":---")
    sep = "| " + " | ".join(aligns) + " |"
    lines = [header, sep]
    for _, row in df.iterrows():
        cells = []
        for c in columns:
            v = row[c]
            if c in raw:
                cells.append(NA_REP if _is_missing(v) else " ".join(str(v).split("\n")))
                continue
            ff = float_format.get(c, "{:.4g}") if isinstance(float_format, Mapping) else float_format
            cells.append(format_value(v, ff, na_rep))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def note(text: str, kind: str = "note") -> str:
    """A MyST admonition (``note``, ``warning``, ...) holding escaped ``text``."""
    return f"```{{{kind}}}\n{escape_markdown(text)}\n```\n"


def not_available(what: str) -> str:
    """Placeholder fragment for an optional input that this run did not produce."""
    return note(f"{what}: {NOT_AVAILABLE}.")


# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------
def check_validation_columns(df: pd.DataFrame, where: str = "validation table") -> None:
    missing = [c for c in VALIDATION_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{where}: missing column(s) {missing}; expected {VALIDATION_COLUMNS}")


def status_markup(status, style: str = "badge") -> str:
    """Markdown for a status: ``pass`` (green), ``FAIL`` (red), ``no-data`` (grey).

    style ``"badge"`` uses sphinx-design badges (loaded by Jupyter Book); ``"bold"`` gives plain
    **pass** / **FAIL** / *no-data*. Text only, no emoji.
    """
    s = "" if _is_missing(status) else str(status).strip().lower()
    if style == "bold":
        return {"pass": "**pass**", "fail": "**FAIL**", "no-data": "*no-data*"}.get(
            s, escape_markdown(status))
    return {"pass": "{bdg-success}`pass`", "fail": "{bdg-danger}`FAIL`",
            "no-data": "{bdg-secondary}`no-data`"}.get(s, escape_markdown(status))


def validation_table(validation_df: pd.DataFrame, case: str | None = None,
                     float_format="{:.4g}", style: str = "badge") -> str:
    """Markdown table of the validation rows (of one ``case`` if given; the case column is then
    dropped), status coloured: pass / FAIL / no-data."""
    check_validation_columns(validation_df)
    df = validation_df
    if case is not None:
        df = df[df["case"] == case]
    cols = [c for c in VALIDATION_COLUMNS + OPTIONAL_VALIDATION_COLUMNS
            if c in df.columns and not (case is not None and c == "case")]
    df = df[cols].copy()
    df["status"] = df["status"].map(lambda s: status_markup(s, style))
    return markdown_table(df, float_format=float_format, raw_columns=["status"],
                          empty_text="*No validation rows.*")


def pass_fail_counts(validation_df: pd.DataFrame) -> pd.DataFrame:
    """Counts per case: columns ``case, pass, fail, no-data, total`` plus a final ``all`` row.
    Any other status value is counted in an extra column named after it."""
    check_validation_columns(validation_df)
    status = validation_df["status"].astype(str).str.strip().str.lower()
    table = pd.crosstab(validation_df["case"], status)
    for s in STATUSES:
        if s not in table.columns:
            table[s] = 0
    extra = [c for c in table.columns if c not in STATUSES]
    table = table[list(STATUSES) + sorted(extra)]
    table["total"] = table.sum(axis=1)
    table = table.reset_index()
    table.columns.name = None
    totals = {c: int(table[c].sum()) for c in table.columns if c != "case"}
    table = pd.concat([table, pd.DataFrame([{"case": "all", **totals}])], ignore_index=True)
    for c in table.columns:
        if c != "case":
            table[c] = table[c].astype(int)
    return table


def pass_fail_summary(validation_df: pd.DataFrame) -> str:
    """Markdown: one sentence with the overall counts and a table of counts per case."""
    counts = pass_fail_counts(validation_df)
    if len(counts) == 1:  # only the "all" row
        return "*No validation rows.*\n"
    total = counts.iloc[-1]
    sentence = (f"{int(total['total'])} compared quantities: **{int(total['pass'])} pass**, "
                f"**{int(total['fail'])} FAIL**, {int(total['no-data'])} no-data.")
    return sentence + "\n\n" + markdown_table(counts)


def validation_groups(validation_df: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """Split the validation rows into report groups (a row may be in several):

    - ``whiplash``: case starts with ``whiplash``;
    - ``calibration``: case mentions calibration, flexibility or a motion segment;
    - ``segment``: a motion-segment case (``segment_...``) that is not a flexibility case;
    - ``nbdl``: an NBDL 15 g or 8 g frontal case (``nbdl15g...``, ``nbdl8g...``);
    - ``lateral``: a lateral impact case (case mentions ``lateral``);
    - ``vertical``: a vertical loading case (``vertical...``);
    - ``whole_spine``: the whole-spine cases and the thoracolumbar segment checks;
    - ``findings``: the source cites the paper (``paper``, ``finding``, ``stated``), i.e. the
      paper's stated findings and its own model values;
    - ``other``: none of the above;
    - plus every name listed (comma separated) in an optional ``group`` column.
    Always returns the fixed keys (possibly empty frames).
    """
    check_validation_columns(validation_df)
    df = validation_df
    case = df["case"].astype(str).str.lower()
    source = df["source"].fillna("").astype(str)
    masks = {
        "whiplash": case.str.startswith("whiplash"),
        "calibration": case.str.contains(r"calib|flexib|segment", regex=True),
        "segment": case.str.startswith("segment") & ~case.str.contains("flexib|thoracolumbar", regex=True),
        "whole_spine": case.str.contains("whole_spine|thoracolumbar", regex=True),
        "nbdl": case.str.startswith("nbdl15g") | case.str.startswith("nbdl8g"),
        "lateral": case.str.contains("lateral", regex=False),
        "vertical": case.str.startswith("vertical"),
        "findings": source.str.contains(r"(?i)paper|finding|stated", regex=True),
    }
    groups = {name: df[m] for name, m in masks.items()}
    any_mask = pd.concat(list(masks.values()), axis=1).any(axis=1)
    if "group" in df.columns:
        extra = df["group"].fillna("").astype(str)
        names = sorted({g.strip() for cell in extra for g in cell.split(",") if g.strip()})
        for g in names:
            m = extra.map(lambda cell, g=g: g in [x.strip() for x in cell.split(",")])
            groups[g] = pd.concat([groups.get(g, df.iloc[0:0]), df[m]]).drop_duplicates()
            any_mask |= m
    groups["other"] = df[~any_mask]
    return groups


# ---------------------------------------------------------------------------------------------
# Other result tables
# ---------------------------------------------------------------------------------------------
def _level_key(level) -> tuple:
    order = {lv: i for i, lv in enumerate(LEVEL_ORDER)}
    return (order.get(str(level), len(order)), str(level))


def calibration_errors_table(errors_df: pd.DataFrame) -> str:
    """Markdown table of ``calibration_errors.csv`` ordered by direction and level."""
    df = errors_df.copy()
    if {"direction", "level"} <= set(df.columns):
        df["_k"] = df["level"].map(_level_key)
        df = df.sort_values(["direction", "_k"]).drop(columns="_k")
    fmt = {c: "{:.2f}" for c in ("rms_error_deg", "rom_error_pos_deg", "rom_error_neg_deg")}
    fmt["value"] = "{:.4g}"
    return markdown_table(df, float_format=fmt)


def nightingale_before_after(validation_df: pd.DataFrame, previous_df: pd.DataFrame,
                             conflict: dict | None = None) -> str:
    """Markdown: Nightingale 2007 per segment and side, the previous model (``previous_df``, the
    stored nightingale_check of the model before the calibration beyond the neutral zone) beside this
    run's validation rows; the Panjabi 2001 pass rate of this run; and, if given, the O-C2 data
    conflict at -1 Nm (``conflict``: panjabi_deg, nightingale_mean_deg, nightingale_lower_deg)."""
    check_validation_columns(validation_df)
    rows = []
    for _, prev in previous_df.iterrows():
        label = f"Nightingale 2007 {prev['segment']} {prev['direction']}"
        at = validation_df[validation_df["quantity"].astype(str).str.endswith(f"({label})")]
        end = at[at["quantity"].str.startswith("rotation at")]
        rms = at[at["quantity"].str.startswith("RMS")]
        if end.empty or rms.empty:
            continue
        end, rms = end.iloc[0], rms.iloc[0]
        rows.append({"segment": prev["segment"], "direction": prev["direction"],
                     "mean (−1 SD … +1 SD) at 3.5 Nm [deg]":
                         f"{prev['mean_rotation_deg']:.1f} ({prev['lower_rotation_deg']:.1f} … {prev['upper_rotation_deg']:.1f})",
                     "previous model [deg]": f"{prev['model_rotation_deg']:.1f}",
                     "this model [deg]": f"{end['model']:.1f}", "3.5 Nm status": end["status"],
                     "RMS previous / this / mean SD [deg]":
                         f"{prev['rms_error_deg']:.1f} / {rms['model']:.1f} / {rms['upper']:.1f}",
                     "RMS status": rms["status"]})
    if not rows:
        return not_available("Nightingale 2007 validation rows")
    text = markdown_table(pd.DataFrame(rows))
    panjabi = validation_df[validation_df["case"].astype(str).str.endswith("_flexibility")
                            & validation_df["source"].astype(str).str.startswith("Panjabi")]
    if not panjabi.empty:
        passed = int((panjabi["status"] == "pass").sum())
        text += (f"\nPanjabi 2001 (±1 N m, 7 levels × 3 directions × 3 quantities): {passed} of {len(panjabi)} "
                 f"rows pass ({100.0 * passed / len(panjabi):.0f} %).\n")
    if conflict:
        text += (f"\nO-C2 extension at −1 N m: Panjabi 2001 C0-C1 + C1-C2 {conflict['panjabi_deg']:.1f}°, "
                 f"Nightingale 2007 {conflict['nightingale_mean_deg']:.1f}° (mean − 1 SD "
                 f"{conflict['nightingale_lower_deg']:.1f}°).\n")
    return text


def whiplash_before_after(previous_df: pd.DataFrame, metrics_by_state: dict[str, pd.DataFrame]) -> str:
    """Markdown: the stored 8.5 g metrics of the previous model (``previous_df``: metric, unit and one
    column per muscle state) beside this run's ``metrics.csv`` per state, as 'previous → this'."""
    states = [s for s in MUSCLE_ORDER if s in previous_df.columns and s in metrics_by_state]
    if not states:
        return not_available("8.5 g whiplash metrics (results/cases/whiplash_8.5g_<state>/metrics.csv)")
    now = {s: dict(zip(m["metric"], m["value"])) for s, m in metrics_by_state.items()}
    rows = []
    for _, prev in previous_df.iterrows():
        row = {"metric": prev["metric"], "unit": prev["unit"]}
        for s in states:
            value = now[s].get(prev["metric"])
            row[f"{s}: previous → this"] = (f"{prev[s]:.4g} → " + (NA_REP if _is_missing(value) else f"{float(value):.4g}"))
        rows.append(row)
    return markdown_table(pd.DataFrame(rows))


SECTION_QUANTITIES = (("tension", "N"), ("compression", "N"), ("posterior_shear", "N"), ("extension_moment", "Nm"))


def section_load_table(metrics_by_state: Mapping[str, pd.DataFrame]) -> str:
    """Markdown: the maximum section loads of the 8.5 g cases per level (columns) and quantity x
    muscle state (rows), from each case's metrics.csv (``max_section_<quantity>_<level>_<unit>``)."""
    now = {s: dict(zip(m["metric"], m["value"])) for s, m in metrics_by_state.items()}
    states = [s for s in MUSCLE_ORDER if s in now]
    levels = sorted({metric.rsplit("_", 2)[-2] for values in now.values() for metric in values
                     if metric.startswith("max_section_tension_")}, key=_level_key)
    if not states or not levels:
        return not_available("Section loads (max_section_* in results/cases/whiplash_8.5g_<state>/metrics.csv)")
    rows = []
    for quantity, unit in SECTION_QUANTITIES:
        for state in states:
            row = {"quantity": f"max {quantity.replace('_', ' ')} [{unit}]", "muscles": state}
            for level in levels:
                value = now[state].get(f"max_section_{quantity}_{level}_{unit}")
                row[level] = NA_REP if _is_missing(value) else f"{float(value):.0f}"
            rows.append(row)
    return markdown_table(pd.DataFrame(rows))


def table1_markdown(table1_df: pd.DataFrame) -> str:
    """The paper's Table 1 layout (rows: quantity x muscles, columns: levels); each cell reads
    ``this model / paper's model`` in N."""
    required = ["muscles", "quantity", "level", "model_N", "paper_N"]
    missing = [c for c in required if c not in table1_df.columns]
    if missing:
        raise ValueError(f"table1: missing column(s) {missing}; expected {required}")
    df = table1_df.copy()
    levels = sorted(df["level"].astype(str).unique(), key=_level_key)

    def cell(v):
        return NA_REP if _is_missing(v) else f"{float(v):.0f}"

    def q_key(q):
        q = str(q).lower()
        return (0 if "tens" in q else 1 if "comp" in q else 2, q)

    def m_key(m):
        m = str(m).lower()
        return (MUSCLE_ORDER.index(m) if m in MUSCLE_ORDER else len(MUSCLE_ORDER), m)

    if "peak_g" not in df.columns:  # a table of the paper's pulse only
        from spine_model.cases.registry import PAPER_PEAK_G
        df["peak_g"] = PAPER_PEAK_G
    rows = []
    for peak in sorted(df["peak_g"].astype(float).unique()):
        dp = df[df["peak_g"].astype(float) == peak]
        for q in sorted(dp["quantity"].astype(str).unique(), key=q_key):
            dq = dp[dp["quantity"].astype(str) == q]
            for m in sorted(dq["muscles"].astype(str).unique(), key=m_key):
                dm = dq[dq["muscles"].astype(str) == m]
                row = {"pulse": f"{peak:g} g", "quantity": q.replace("_", " "), "muscles": m}
                for lv in levels:
                    r = dm[dm["level"].astype(str) == lv]
                    row[lv] = (f"{cell(r['model_N'].iloc[0])} / {cell(r['paper_N'].iloc[0])}"
                               if len(r) else f"{NA_REP} / {NA_REP}")
                rows.append(row)
    intro = ("Maximum disc force (N) per pulse, each cell **this model / the paper's model** "
             "(Table 1 of the paper is the paper's own model output at 8.5 g, not an experiment; it "
             f"has no values at other pulses). {NA_REP} = not computed in this run or not in the paper.\n\n")
    return intro + markdown_table(pd.DataFrame(rows))


def metrics_table(metrics_df: pd.DataFrame) -> str:
    """Markdown table of one case's ``metrics.csv`` (metric, value, unit)."""
    cols = [c for c in ("metric", "value", "unit") if c in metrics_df.columns]
    return markdown_table(metrics_df[cols], float_format="{:.4g}")


def metrics_comparison(metrics_by_label: Mapping[str, pd.DataFrame]) -> str:
    """One table with a column per case label (e.g. ``2.5 g``), a row per metric."""
    if not metrics_by_label:
        return "*No metrics.*\n"
    frames = []
    units = {}
    for label, df in metrics_by_label.items():
        d = df.drop_duplicates("metric").set_index("metric")
        frames.append(d["value"].rename(str(label)))
        if "unit" in d.columns:
            for k, u in d["unit"].items():
                units.setdefault(k, u)
    wide = pd.concat(frames, axis=1)
    wide.insert(0, "unit", [units.get(k, "") for k in wide.index])
    wide = wide.reset_index().rename(columns={"index": "metric"})
    return markdown_table(wide, float_format="{:.4g}")


# ---------------------------------------------------------------------------------------------
# Parameters (resolved model YAML) and provenance records
# ---------------------------------------------------------------------------------------------
_LEAF_KEYS = ("value", "unit", "source")


def _scalar_text(v) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def flatten_parameters(obj, prefix: str = "") -> list[dict]:
    """Flatten a nested parameter structure into rows ``parameter, value, unit, source``.

    A mapping holding a ``value`` key is one parameter (its ``unit`` / ``source`` / ``note`` are
    picked up); other mappings and lists of mappings are walked (list items named by their
    ``name`` / ``level`` / ``id`` key when present, else by index); lists of scalars are joined.
    """
    rows: list[dict] = []
    if isinstance(obj, Mapping):
        if "value" in obj and not isinstance(obj["value"], (Mapping, list)):
            src = obj.get("source", obj.get("sources", ""))
            if isinstance(src, list):
                src = "; ".join(map(str, src))
            rows.append({"parameter": prefix or "value", "value": _scalar_text(obj["value"]),
                         "unit": obj.get("unit", obj.get("units", "")) or "",
                         "source": src or obj.get("note", "") or ""})
            return rows
        for k, v in obj.items():
            rows.extend(flatten_parameters(v, f"{prefix}.{k}" if prefix else str(k)))
        return rows
    if isinstance(obj, list):
        if all(not isinstance(x, (Mapping, list)) for x in obj):
            rows.append({"parameter": prefix, "value": ", ".join(_scalar_text(x) for x in obj),
                         "unit": "", "source": ""})
            return rows
        for i, item in enumerate(obj):
            name = str(i)
            if isinstance(item, Mapping):
                for key in ("name", "level", "id", "type"):
                    if key in item and not isinstance(item[key], (Mapping, list)):
                        name = str(item[key])
                        break
            rows.extend(flatten_parameters(item, f"{prefix}[{name}]"))
        return rows
    rows.append({"parameter": prefix or "value", "value": "" if obj is None else _scalar_text(obj),
                 "unit": "", "source": ""})
    return rows


def _is_records(value) -> bool:
    scalar = (str, int, float, bool, type(None))
    return (isinstance(value, list) and bool(value) and all(isinstance(x, Mapping) for x in value)
            and all(isinstance(v, scalar) for x in value for v in x.values()))


def parameters_markdown(resolved: Mapping, source_name: str = "") -> str:
    """Markdown tables of a resolved model.

    Top-level scalars and ``{value, unit, source}`` entries form a first table; each other
    top-level key gets a bold title and a table: lists of flat records (geometry tables) as they
    are, folded in a dropdown when long; nested mappings flattened to ``parameter, value, unit,
    source`` rows (:func:`flatten_parameters`).
    """
    if not isinstance(resolved, Mapping) or not resolved:
        return note("The resolved model file is empty or not a mapping.", "warning")

    def is_leaf(v):
        return not isinstance(v, (Mapping, list)) or (
            isinstance(v, Mapping) and "value" in v and not isinstance(v["value"], (Mapping, list)))

    parts = []
    if source_name:
        parts.append(f"Parameters as resolved for this run, read from `{source_name}`.\n")
    scalars = {k: v for k, v in resolved.items() if is_leaf(v)}
    if scalars:
        parts.append(_param_rows_table(flatten_parameters(scalars)))
    for key, value in resolved.items():
        if key in scalars:
            continue
        parts.append(f"**{escape_markdown(key)}**\n")
        if not value:
            parts.append("*none*\n")
        elif _is_records(value):
            cols = list(dict.fromkeys(k for x in value for k in x))
            table = markdown_table(pd.DataFrame([{c: x.get(c) for c in cols} for x in value]))
            parts.append(_fold(table.rstrip(), str(key), len(value)) + "\n")
        else:
            parts.append(_param_rows_table(flatten_parameters(value)))
    return "\n".join(parts)


def _param_rows_table(rows: list[dict]) -> str:
    df = pd.DataFrame(rows, columns=["parameter", "value", "unit", "source"]).astype(str)
    for c in ("unit", "source"):
        if (df[c].str.strip() == "").all():
            df = df.drop(columns=c)
    return markdown_table(df)


_PROVENANCE_ORDER = ("dataset", "title", "name", "description", "citation", "citation_note",
                     "citation_data", "citation_secondary", "reference", "doi", "url",
                     "figure", "table", "figure_table", "obtained", "how_obtained", "method", "kind",
                     "units", "sign_convention", "signs", "frame", "licence", "license",
                     "script", "derived_by", "derivation_script", "derivation_function",
                     "derivation_command", "files", "source_files", "sources", "notes")
_ACRONYMS = {"url": "URL", "doi": "DOI", "sha1": "SHA-1", "sha256": "SHA-256", "md5": "MD5"}
_CODE_TOKENS = {"script", "scripts", "function", "command", "file", "files", "path", "paths"}
_LONG_BLOCK = 12
"""Nested values longer than this (lines / rows) are folded into a dropdown."""


def _humanise(key: str) -> str:
    k = str(key).strip()
    return _ACRONYMS.get(k.lower(), k.replace("_", " ").capitalize())


def _is_code_key(key: str) -> bool:
    return any(t in _CODE_TOKENS for t in str(key).lower().split("_"))


def _inline(x, code: bool) -> str:
    s = " ".join(str(x).split())
    if code and s and "`" not in s and not _URL_RE.fullmatch(s):
        return f"`{s}`"
    return escape_markdown(s)


def _indent(text: str, n: int = 2) -> str:
    return "\n".join((" " * n + ln) if ln else "" for ln in text.splitlines())


def _fold(body: str, title: str, n_items: int) -> str:
    """``body`` as is when short, else inside a collapsed sphinx-design dropdown."""
    if n_items <= _LONG_BLOCK:
        return body
    return f"````{{dropdown}} {escape_markdown(title)} ({n_items} entries)\n{body}\n````"


def _provenance_value(key: str, value) -> str:
    """Markdown for one field of a provenance record, to follow ``- **Key:**``."""
    code = _is_code_key(key)
    scalar = (str, int, float, bool, type(None))
    if isinstance(value, Mapping) and all(isinstance(v, scalar) for v in value.values()):
        if not value:
            return NA_REP
        items = "\n".join(f"- {_inline(k, True)}: {_inline(v, _is_code_key(k))}"
                          for k, v in value.items())
        return "\n\n" + _indent(_fold(items, _humanise(key), len(value)))
    if isinstance(value, list) and value and all(isinstance(x, Mapping) for x in value) and all(
            isinstance(v, scalar) for x in value for v in x.values()):
        cols = list(dict.fromkeys(k for x in value for k in x))
        table = markdown_table(pd.DataFrame([{c: x.get(c) for c in cols} for x in value]).astype(object))
        return "\n\n" + _indent(_fold(table.rstrip(), _humanise(key), len(value)))
    if isinstance(value, (Mapping, list)) and any(isinstance(x, (Mapping, list)) for x in
                                                   (value.values() if isinstance(value, Mapping) else value)):
        import yaml
        dumped = yaml.safe_dump(value, sort_keys=False, allow_unicode=True, width=100).rstrip()
        block = f"```yaml\n{dumped}\n```"
        return "\n\n" + _indent(_fold(block, _humanise(key), len(dumped.splitlines())))
    if isinstance(value, list):
        if not value:
            return NA_REP
        items = "\n".join(f"- {_inline(x, code)}" for x in value)
        return "\n\n" + _indent(_fold(items, _humanise(key), len(value)))
    if _is_missing(value) or value == "":
        return NA_REP
    return _inline(value, code)


def provenance_markdown(records: Mapping[str, Mapping]) -> str:
    """One ``##`` section per dataset (key = dataset folder name, value = its provenance record),
    listing citation, how the data were obtained, licence, derivation script and every other
    field of the record."""
    if not records:
        return not_available("Provenance records (reference_data/*/provenance.yaml)")
    parts = []
    for name in sorted(records):
        rec = records[name]
        parts.append(f"## {escape_markdown(name)}\n")
        if not isinstance(rec, Mapping):
            parts.append(note(f"provenance.yaml of {name} is not a mapping.", "warning"))
            continue
        keys = [k for k in _PROVENANCE_ORDER if k in rec] + [k for k in rec if k not in _PROVENANCE_ORDER]
        items = [f"- **{escape_markdown(_humanise(k))}:** {_provenance_value(k, rec[k])}" for k in keys]
        lacking = [w for w, alts in (("citation", ("citation", "reference")),
                                     ("licence", ("licence", "license")),
                                     ("script", ("script", "derived_by", "derivation_script")))
                   if not any(a in rec for a in alts)]
        parts.append("\n".join(items) + "\n")
        if lacking:
            parts.append(note(f"Record of {name} lacks: {', '.join(lacking)}.", "warning"))
    return "\n".join(parts)


def figure_status_table(status: Mapping[str, bool]) -> str:
    """Markdown table figure name -> produced / placeholder."""
    df = pd.DataFrame([{"figure": k, "status": "produced" if v else "placeholder (not produced in this run)"}
                       for k, v in status.items()])
    return markdown_table(df)



ISO_COMPONENTS = ("corridor", "phase", "magnitude", "slope", "overall")


def iso_score_table(validation_df: pd.DataFrame) -> pd.DataFrame:
    """The ISO 18571 rows of the validation table pivoted: one row per case and compared channel,
    one column per score component, plus the ISO grade of the overall score."""
    from spine_model.validation.rating import iso18571_rating

    rows = validation_df[validation_df["quantity"].astype(str).str.startswith("ISO 18571 ")]
    if rows.empty:
        return pd.DataFrame(columns=["case", "channel", *ISO_COMPONENTS, "grade"])
    split = rows["quantity"].str.removeprefix("ISO 18571 ").str.split(": ", n=1, expand=True)
    table = pd.DataFrame({"case": rows["case"].to_numpy(), "component": split[0].to_numpy(),
                          "channel": split[1].to_numpy(), "score": rows["model"].astype(float).to_numpy()})
    pivot = table.pivot_table(index=["case", "channel"], columns="component", values="score", sort=False)
    pivot = pivot.reindex(columns=[c for c in ISO_COMPONENTS if c in pivot.columns]).reset_index()
    pivot["grade"] = pivot["overall"].map(iso18571_rating) if "overall" in pivot else ""
    return pivot


def iso_score_summary(validation_df: pd.DataFrame, mean_case: str = "nbdl15g_frontal_mean") -> pd.DataFrame:
    """Per channel: overall ISO score of the mean-input case, and the worst and best subject case."""
    table = iso_score_table(validation_df)
    if table.empty or "overall" not in table:
        return pd.DataFrame(columns=["channel", "mean input", "worst subject", "worst score", "best subject",
                                     "best score"])
    rows = []
    for channel, group in table.groupby("channel", sort=False):
        mean = group[group["case"] == mean_case]["overall"]
        subjects = group[group["case"] != mean_case]
        item = {"channel": channel, "mean input": float(mean.iloc[0]) if len(mean) else float("nan")}
        if len(subjects):
            worst, best = subjects.loc[subjects["overall"].idxmin()], subjects.loc[subjects["overall"].idxmax()]
            item.update({"worst subject": worst["case"], "worst score": worst["overall"],
                         "best subject": best["case"], "best score": best["overall"]})
        rows.append(item)
    return pd.DataFrame(rows)


NBDL_SERIES = (("15 g, muscles", "nbdl15g_frontal_", ""), ("15 g, no muscles", "nbdl15g_frontal_", "_nomuscles"),
               ("8 g, muscles", "nbdl8g_frontal_", ""), ("8 g, no muscles", "nbdl8g_frontal_", "_nomuscles"))


def nbdl_iso_summary(validation_df: pd.DataFrame) -> pd.DataFrame:
    """:func:`iso_score_summary` of each NBDL series (pulse level x with / without muscles), stacked,
    with a first column naming the series; series without rows are left out."""
    table_all = validation_df[validation_df["case"].astype(str).str.startswith("nbdl")]
    parts = []
    for label, prefix, suffix in NBDL_SERIES:
        case = table_all["case"].astype(str)
        mine = case.str.startswith(prefix) & (case.str.endswith("_nomuscles") == (suffix == "_nomuscles"))
        if not mine.any():
            continue
        summary = iso_score_summary(table_all[mine], mean_case=f"{prefix}mean{suffix}")
        summary.insert(0, "series", label)
        parts.append(summary)
    return pd.concat(parts, ignore_index=True) if parts else iso_score_summary(validation_df.iloc[:0])


# ---------------------------------------------------------------------------------------------
# Per-pulse sections of the whiplash and musculature chapters (cases: spine_model.cases.registry)
# ---------------------------------------------------------------------------------------------
def _figure_block(name: str, label: str, alt: str, width: str, caption: str) -> str:
    return (f"```{{figure}} _generated/figures/{name}.png\n:name: {label}\n:alt: {alt}\n:width: {width}\n\n"
            f"{caption}\n```\n")


def _paper_figure_text(pulse, kind: str, comment: str = "") -> str:
    number = pulse.paper_figure(kind)
    return f" This corresponds to Fig {int(number)} of the paper{comment}." if number else ""


def pulse_sections(cases) -> str:
    """One section per pulse of the run (muscles off): posture, head kinematics and
    intervertebral rotations, with the paper's figure number where the paper has that figure."""
    parts = []
    for case in cases:
        pulse, key = case.pulse, case.pulse.label
        if pulse.kind == "triangular":
            heading = f"## Response at {pulse.text}"
        elif pulse.is_generated:
            heading = f"## Response to the generated pulse `{pulse.label}` ({escape_markdown(pulse.pulse().label)})"
        else:
            heading = f"## Response to the measured pulse `{pulse.label}`"
        source = f" Source: this model, case `{case.name}`."
        parts.append(heading + "\n")
        parts.append(_figure_block(
            pulse.figure_name("posture"), f"fig-posture-{key}", f"Model posture at 0, 60 and 120 ms, {pulse.text}",
            "100%", f"Posture of the model at 0, 60 and 120 ms under the {pulse.text} pulse, muscles off (vertebrae "
            "drawn from their landmarks; the head as a circle of its sagittal radius of gyration around its CG, with "
            "its occipital landmarks)." + _paper_figure_text(pulse, "posture") + source))
        experiments = (" The paper compares this case with the experiments of the Panjabi group; those curves are "
                       "not public and are not shown." if pulse.paper_figure("head_kinematics") == "09" else "")
        parts.append(_figure_block(
            pulse.figure_name("head_kinematics"), f"fig-head-{key}", f"Head rotation and translations, {pulse.text}",
            "85%", f"Head rotation (top) and head x and z translation (bottom) relative to T1 at {pulse.text}."
            + _paper_figure_text(pulse, "head_kinematics", "" if experiments else ", which shows model results only")
            + source + experiments))
        windows = (" The shaded windows mark the paper's S-shape (about 60 ms: upper levels in flexion, lower levels "
                   "in extension) and the C-shape transition (75-100 ms: upper levels turn to extension)."
                   if pulse.is_paper_pulse else "")
        parts.append(_figure_block(
            pulse.figure_name("intervertebral_rotations"), f"fig-ivr-{key}", f"Intervertebral rotations, {pulse.text}",
            "95%", f"Intervertebral rotations, C0-C1 to C7-T1, at {pulse.text}, with flexion positive."
            + _paper_figure_text(pulse, "intervertebral_rotations") + windows + source))
    return "\n".join(parts) if parts else "*No whiplash pulse in this run.*\n"


def max_rotation_section(cases) -> str:
    """Figs 14-18 (maximum angle per level against the pulse peak) when a triangular pulse was run."""
    from spine_model.cases.registry import MAX_ROTATION_FIGURES
    triangular = [c for c in cases if c.pulse.kind == "triangular"]
    if not triangular:
        return "*No triangular pulse in this run: the maximum angles against the pulse peak are not drawn.*\n"
    names = ", ".join(f"`{c.name}`" for c in triangular)
    parts = [f"The maximum flexion and the maximum extension of each level against the pulse peak, both as positive "
             f"magnitudes. Source: this model, from the `metrics.csv` of {names}. The paper compares these angles "
             "with the experiments of the Panjabi group; those values are not public and are not shown.\n"]
    for level, number in MAX_ROTATION_FIGURES.items():
        parts.append(_figure_block(
            f"fig{number}_max_rotation_{level}", f"fig-max-{level.replace('-', '').lower()}",
            f"Maximum intervertebral angles, {level}", "70%",
            f"Maximum flexion and extension at {level} against the pulse peak. This corresponds to Fig {int(number)} "
            "of the paper."))
    return "\n".join(parts)


def muscle_figure_sections(cases) -> str:
    """One muscle-state comparison figure per triangular pulse run with two or more muscle states."""
    parts = []
    for pulse in dict.fromkeys(c.pulse for c in cases):
        states = [c.muscles for c in cases if c.pulse == pulse]
        if len(states) < 2:
            continue
        parts.append(f"## Kinematics with and without muscles, {pulse.text}\n")
        parts.append(_figure_block(
            pulse.figure_name("muscles_kinematics"), f"fig-muscles-{pulse.label}",
            f"Head kinematics and maximum extension per level, muscle states {', '.join(states)}", "100%",
            "Head rotation (from the rest posture), head x and z translation relative to T1, and the maximum "
            f"extension per level, for the muscle states {', '.join(states)} at {pulse.text}. Source: this model, "
            f"cases {', '.join(f'`{c.name}`' for c in cases if c.pulse == pulse)}."))
    return "\n".join(parts) if parts else "*Fewer than two muscle states in this run (config whiplash.muscles).*\n"


def paper_note_markdown(note: str | None) -> str:
    """An admonition saying which of the paper's 8.5 g comparisons this run skips (empty if none)."""
    return f"```{{note}}\n{note}\n```\n" if note else "\n"


# ---------------------------------------------------------------------------------------------
# Injury criteria chapter (results/tables/injury_summary.csv, spine_model.validation.injury)
# ---------------------------------------------------------------------------------------------
INJURY_GROUPS = {"whiplash": "whiplash sled (T1 pulse)", "nbdl15g": "NBDL 15 g frontal", "nbdl8g": "NBDL 8 g frontal",
                 "rear_impact": "whole-spine rear impact"}
"""Report groups of the injury cases (spine_model.validation.injury.case_group) and their names."""
INJURY_TABLES = ("nic", "nkm", "loads", "ivnic", "kinematics", "references")
INJURY_SUMMARY_COLUMNS = ["case", "family", "group", "pulse", "muscles", "criterion", "value", "unit", "time_ms"]
REAR_IMPACT_GROUPS = ("whiplash", "rear_impact")  # the groups the rear-impact NIC / IV-NIC values apply to


def injury_fragment_names() -> list[str]:
    """Every fragment :func:`injury_fragments` writes (placeholders use the same names)."""
    return ["injury_references.md"] + [f"injury_{g}_{t}.md" for g in INJURY_GROUPS for t in INJURY_TABLES]


def _injury_wide(summary: pd.DataFrame, group: str) -> pd.DataFrame:
    """One row per case of ``group`` (case order of the summary), columns ``<criterion>`` (value)
    and ``<criterion>@t`` (time of the maximum, ms)."""
    rows = summary[summary["group"] == group]
    cases = list(dict.fromkeys(rows["case"]))
    values = rows.pivot_table(index="case", columns="criterion", values="value", aggfunc="first")
    times = rows.pivot_table(index="case", columns="criterion", values="time_ms", aggfunc="first")
    wide = values.join(times.add_suffix("@t"))
    info = rows.drop_duplicates("case").set_index("case")[["pulse", "muscles"]]
    return info.join(wide).loc[cases].reset_index()


def _pick(wide: pd.DataFrame, columns: Mapping[str, str]) -> pd.DataFrame:
    """``wide`` with the renamed ``columns`` (source -> header), missing ones as NaN."""
    return pd.DataFrame({header: _column(wide, name) for name, header in columns.items()})


def _column(wide: pd.DataFrame, name: str) -> pd.Series:
    """Column ``name`` of ``wide``, or NaN rows where the run lacks that criterion."""
    return wide[name] if name in wide.columns else pd.Series(np.nan, index=wide.index)


def _versus(value, reference: float, lower=None, upper=None) -> str:
    if _is_missing(value):
        return NA_REP
    if lower is not None and upper is not None:
        return "above" if value > upper else ("below" if value < lower else "within")
    return "above" if value > reference else "below"


def injury_reference_values_table(references) -> str:
    """The published values of :data:`spine_model.validation.injury.REFERENCE_VALUES` as a table."""
    units = {"m^2/s^2": "m²/s²"}
    rows = [{"reference": r.label,
             "value": f"{r.lower:g}–{r.upper:g}" if r.lower is not None and r.lower == r.value
             else f"{r.value:g}" + (f" ({r.lower:g}–{r.upper:g})" if r.lower is not None else ""),
             "unit": units.get(r.unit, r.unit), "what it is": r.kind, "source": r.source} for r in references]
    return markdown_table(pd.DataFrame(rows))


def injury_fragments(summary: pd.DataFrame | None, references=()) -> dict[str, str]:
    """{fragment name: markdown} of the injury chapter: per group of :data:`INJURY_GROUPS` the NIC,
    Nkm, upper-neck load, IV-NIC, T1 peak / rebound and reference-comparison tables, and the table of
    reference values.
    ``summary`` None (not in this run): every fragment says so."""
    out = {"injury_references.md": injury_reference_values_table(references) if references
           else not_available("Reference values")}
    if summary is None:
        for name in injury_fragment_names()[1:]:
            out[name] = not_available("Injury criteria (results/tables/injury_summary.csv)")
        return out
    missing = [c for c in INJURY_SUMMARY_COLUMNS if c not in summary.columns]
    if missing:
        raise ValueError(f"results/tables/injury_summary.csv: missing column(s) {missing}")
    by_label = {r.label: r for r in references}
    for group, title in INJURY_GROUPS.items():
        if not (summary["group"] == group).any():
            for table in INJURY_TABLES:
                out[f"injury_{group}_{table}.md"] = f"*No {title} case in this run.*\n"
            continue
        wide = _injury_wide(summary, group)
        # the whiplash cases are named by pulse and muscle state, the others by their case name
        head = {"pulse": "pulse", "muscles": "muscles"} if group == "whiplash" else {"case": "case"}
        nic = _pick(wide, {**head, "NIC_max": "NIC, head CG [m²/s²]", "NIC_max@t": "CG, at [ms]",
                           "NIC_OC_max": "NIC, OC [m²/s²]", "NIC_OC_max@t": "OC, at [ms]",
                           "NIC_pulse_max": "NIC, head CG, T1 pulse [m²/s²]",
                           "NIC_OC_pulse_max": "NIC, OC, T1 pulse [m²/s²]", "NIC_OC_pulse_max@t": "OC pulse, at [ms]"})
        out[f"injury_{group}_nic.md"] = markdown_table(nic.dropna(axis=1, how="all"), float_format="{:.3g}")
        # the rebound (forward head velocity after its largest rearward displacement) is a rear-impact quantity
        rebound = ({"head_rebound_velocity": "head rebound [m/s]", "head_rebound_velocity@t": "at [ms] "}
                   if group in REAR_IMPACT_GROUPS else {})
        kinematics = _pick(wide, {**head, "T1_accel_x_peak": "T1 x-acceleration peak [g]",
                                  "T1_accel_x_peak@t": "at [ms]", **rebound}).dropna(axis=1, how="all")
        out[f"injury_{group}_kinematics.md"] = (
            markdown_table(kinematics, float_format="{:.3g}") if len(kinematics.columns) > len(head) else
            "*No T1 input pulse (T1 follows a measured motion) and no rear-impact rebound in a frontal case: "
            "nothing to tabulate.*\n")
        nkm = _pick(wide, {**head, "Nfa": "Nfa", "Nfp": "Nfp", "Nea": "Nea", "Nep": "Nep", "Nkm_max": "Nkm max",
                           "Nkm_max@t": "at [ms]"})
        combination = [min(("Nfa", "Nfp", "Nea", "Nep"), key=lambda c: -row.get(c, -np.inf)) for _, row in
                       wide.iterrows()]
        nkm.insert(len(nkm.columns) - 1, "largest", combination)
        out[f"injury_{group}_nkm.md"] = markdown_table(nkm, float_format={"at [ms]": "{:g}", **{
            c: "{:.3f}" for c in ("Nfa", "Nfp", "Nea", "Nep", "Nkm max")}})
        loads = _pick(wide, {**head, "upper_neck_Fx_min": "Fx min [N]", "upper_neck_Fx_max": "Fx max [N]",
                             "upper_neck_Fz_min": "Fz min [N]", "upper_neck_Fz_max": "Fz max [N]",
                             "upper_neck_My_min": "My min [N m]", "upper_neck_My_max": "My max [N m]"})
        out[f"injury_{group}_loads.md"] = markdown_table(loads, float_format="{:.0f}")
        levels = [lv for lv in LEVEL_ORDER if f"IV-NIC_extension_{lv}" in wide.columns]
        ivnic = wide[list(head)].copy()
        for level in levels:
            ivnic[f"{level} ext / flex"] = [
                f"{format_value(e, '{:.2f}')}/{format_value(f, '{:.2f}')}"
                for e, f in zip(wide[f"IV-NIC_extension_{level}"], _column(wide, f"IV-NIC_flexion_{level}"))]
        out[f"injury_{group}_ivnic.md"] = markdown_table(ivnic)
        if group in REAR_IMPACT_GROUPS and by_label:
            proposed = by_label["NIC threshold, proposed"]
            found = by_label["NIC threshold, rear impact on the bench-top model"]
            c5c6 = by_label["IV-NIC rear-impact threshold, C5-C6"]
            compare = wide[list(head)].copy()
            for column, label in (("NIC_max", "head CG"), ("NIC_OC_max", "OC"), ("NIC_OC_pulse_max", "OC, T1 pulse")):
                if column not in wide.columns:
                    continue
                values = wide[column]
                compare[f"NIC {label} vs {proposed.value:g}"] = [_versus(v, proposed.value) for v in values]
                compare[f"NIC {label} vs {found.value:g} ({found.lower:g}–{found.upper:g})"] = [
                    _versus(v, found.value, found.lower, found.upper) for v in values]
            compare["Nkm max vs 1"] = [_versus(v, 1.0) for v in _column(wide, "Nkm_max")]
            compare[f"IV-NIC C5-C6 ext. vs {c5c6.value:g}"] = [
                _versus(v, c5c6.value) for v in _column(wide, "IV-NIC_extension_C5-C6")]
            out[f"injury_{group}_references.md"] = markdown_table(compare)
        else:
            out[f"injury_{group}_references.md"] = (
                "*The published NIC and IV-NIC thresholds are for rear impact; this frontal case is not compared "
                "with them. Nkm above 1 means a load beyond an intercept (Schmitt et al. 2002).*\n")
    return out
