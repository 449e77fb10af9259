"""Validation rows (results/summary/validation.csv): the paper's findings and the calibration.

Each row: case, quantity, unit, model, reference, lower, upper, source, status, score,
relative_error, where status is ``pass`` (lower <= model <= upper), ``fail`` or ``no-data`` (no
reference exists; model value reported alone); ``score`` is the ISO/TS 18571 score of a
time-history comparison (the row's model value, judged against the band), ``relative_error`` is
(model - reference) / reference for a scalar comparison with a numeric reference. Bands come from
the config's ``tolerances`` section (each with its source).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from spine_model.cases.registry import PAPER_PEAK_G, peak_label
from spine_model.model.parameters import LEVELS

COLUMNS = ["case", "quantity", "unit", "model", "reference", "lower", "upper", "source", "status", "score",
           "relative_error", "finding"]
"""``finding``: the paper finding(s) a row checks (reference_data/paper_findings, e.g. 'F01', 'F03/F04'),
empty for the other rows: the stable key of a paper-finding row, where ``quantity`` is prose."""
UPPER_LEVELS = ["C0-C1", "C1-C2", "C2-C3"]  # paper: "upper levels of the spine (C0-C3)"
LOWER_LEVELS = ["C5-C6", "C6-C7", "C7-T1"]  # paper: "lower levels (C5-T1)"
TABLE1_LEVELS = ["C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7"]


def status(model: float, lower: float, upper: float) -> str:
    if model is None or (isinstance(model, float) and math.isnan(model)):
        return "fail"
    if lower is None or upper is None or (isinstance(lower, float) and math.isnan(lower)):
        return "no-data"
    return "pass" if lower <= model <= upper else "fail"


def row(case, quantity, unit, model, reference, band, finding="", source=None) -> dict:
    lower, upper = (band["lower"], band["upper"]) if band else (float("nan"), float("nan"))
    text = source if source is not None else band["source"]
    if finding:
        text = f"{finding}: {text}"
    return {"case": case, "quantity": quantity, "unit": unit, "model": float(model),
            "reference": reference, "lower": lower, "upper": upper, "source": text,
            "status": status(float(model), lower, upper) if band else "no-data", "finding": finding}


def value_at(series: pd.DataFrame, column: str, time_ms: float) -> float:
    return float(np.interp(time_ms, series["time_ms"], series[column]))


def net_rotation(series: pd.DataFrame, levels: list[str]) -> np.ndarray:
    return series[[f"rotation_{level}_deg" for level in levels]].sum(axis=1).to_numpy()


def flexion_to_extension_time(series: pd.DataFrame, levels: list[str], after_ms: float) -> float:
    """First time after ``after_ms`` at which the net rotation of ``levels`` turns from + to -."""
    time = series["time_ms"].to_numpy()
    net = net_rotation(series, levels)
    for i in range(1, len(time)):
        if time[i] > after_ms and net[i - 1] > 0 >= net[i]:
            return float(np.interp(0.0, [net[i], net[i - 1]], [time[i], time[i - 1]]))
    return float("nan")


def whiplash_findings(series: pd.DataFrame, metrics: pd.DataFrame, tolerances: dict, case: str,
                      pulse_end_ms: float) -> list[dict]:
    """The paper's testable statements about the 8.5 g response (reference_data/paper_findings F01-F10)."""
    metric = dict(zip(metrics["metric"], metrics["value"]))
    rows = [
        row(case, "minimum head z (vertical) displacement", "mm", metric["min_head_z_mm"], -60.0,
            tolerances["head_drop_8.5g_mm"], "F01"),
        row(case, "head x at the end of the pulse", "mm", value_at(series, "head_x_mm", pulse_end_ms), "< 0",
            tolerances["head_x_at_pulse_end_mm"], "F02"),
        row(case, "head z at the end of the pulse", "mm", value_at(series, "head_z_mm", pulse_end_ms), "< 0",
            tolerances["head_z_at_pulse_end_mm"], "F02"),
        row(case, "net rotation C0-C1..C2-C3 at 60 ms (S-shape, upper flexed)", "deg",
            float(np.interp(60.0, series["time_ms"], net_rotation(series, UPPER_LEVELS))), "> 0",
            tolerances["s_shape_upper_flexion_deg"], "F03/F04"),
        row(case, "net rotation C5-C6..C7-T1 at 60 ms (S-shape, lower extended)", "deg",
            float(np.interp(60.0, series["time_ms"], net_rotation(series, LOWER_LEVELS))), "< 0",
            tolerances["s_shape_lower_extension_deg"], "F03/F04"),
        row(case, "time the upper levels (C0-C3) turn from flexion to extension", "ms",
            flexion_to_extension_time(series, UPPER_LEVELS, 30.0), "75..100",
            tolerances["c_shape_transition_ms"], "F05"),
    ]
    peak_index = int(np.argmin(series["head_rotation_deg"].to_numpy()))
    extended = sum(series[f"rotation_{level}_deg"].iloc[peak_index] < 0 for level in LEVELS)
    rows.append(row(case, "levels in extension at peak head extension (C-shape)", "levels", extended, 8,
                    tolerances["c_shape_levels_extended"], "F05/F08"))
    rows.append(row(case, "time of maximum head extension", "ms", metric["time_peak_head_extension_ms"], 130.0,
                    tolerances["time_peak_head_extension_ms"], "F06"))
    peak = metric["peak_head_extension_deg"]
    remaining = abs(series["head_rotation_deg"].iloc[-1]) / peak if peak > 0 else float("nan")
    rows.append(row(case, "head rotation remaining at the end / peak extension", "-", remaining, "almost 0",
                    tolerances["head_rebound_fraction"], "F07"))
    retracted = np.nonzero(series["head_x_mm"].to_numpy() <= -10.0)[0]
    rotation_at_retraction = series["head_rotation_deg"].iloc[retracted[0]] if len(retracted) else float("nan")
    rows.append(row(case, "head rotation when head x first reaches -10 mm", "deg", rotation_at_retraction, 0.0,
                    tolerances["initial_head_rotation_deg"], "F09"))
    flexed_first = series["rotation_C2-C3_deg"].to_numpy()
    first_sign = np.sign(flexed_first[np.argmax(np.abs(flexed_first) > 0.1)]) if np.any(np.abs(flexed_first) > 0.1) else 0
    rows.append(row(case, "sign of the first C2-C3 rotation beyond 0.1 deg (+1 = flexion)", "-", first_sign, 1,
                    {"lower": 1, "upper": 1, "source": "paper: C2-C3 is initially forced into flexion"}, "F10"))
    return rows


def monotonic_fraction(values: list[float]) -> float:
    steps = [b > a for a, b in zip(values[:-1], values[1:])]
    return sum(steps) / len(steps) if steps else float("nan")


def pulse_level_findings(metrics_by_peak: dict[float, pd.DataFrame], tolerances: dict) -> list[dict]:
    """F11: peaks grow with the pulse level (head rotation, head x and z translation, per level)."""
    peaks = sorted(metrics_by_peak)
    if len(peaks) < 2:
        return []
    case = "whiplash_" + "/".join(peak_label(p) for p in peaks) + "_none"
    quantities = [("peak_head_extension_deg", 1, "peak head extension"),
                  ("min_head_x_mm", -1, "peak posterior head translation"),
                  ("min_head_z_mm", -1, "peak head drop")]
    quantities += [(f"max_extension_{level}_deg", 1, f"max extension {level}") for level in LEVELS]
    rows = []
    for metric, sign, label in quantities:
        values = [sign * float(metrics_by_peak[p].set_index("metric").loc[metric, "value"]) for p in peaks]
        rows.append(row(case, f"fraction of pulse steps increasing: {label}", "-", monotonic_fraction(values),
                        "1", tolerances["monotonic_fraction"], "F11"))
    return rows


def paper_rows(table1: pd.DataFrame) -> pd.DataFrame:
    """The rows of Table 1 at the paper's pulse (8.5 g); a table without ``peak_g`` is all 8.5 g."""
    if "peak_g" not in table1.columns:
        return table1
    return table1[np.isclose(table1["peak_g"].astype(float), PAPER_PEAK_G)]


def table1_findings(table1: pd.DataFrame, tolerances: dict, cases: dict[str, str]) -> list[dict]:
    """F12 on our model at 8.5 g: maximum disc tension non-increasing from C2-C3 to C6-C7, per
    muscle state run (``cases``: muscle state -> case name)."""
    rows = []
    table1 = paper_rows(table1)
    for state in [s for s in ("none", "passive", "active") if s in set(table1["muscles"]) and s in cases]:
        ours = table1[(table1["muscles"] == state) & (table1["quantity"] == "max_tension")].set_index("level")
        values = [ours.loc[level, "model_N"] for level in TABLE1_LEVELS]
        if any(math.isnan(v) for v in values):
            continue  # state not run
        fraction = sum(b <= a for a, b in zip(values[:-1], values[1:])) / (len(values) - 1)
        rows.append(row(cases[state],
                        "fraction of level steps C2-C3..C6-C7 with non-increasing max disc tension", "-",
                        fraction, "1", tolerances["tension_trend_fraction"], "F12"))
    return rows


def calibration_rows(errors: pd.DataFrame, tolerances: dict) -> list[dict]:
    """Rotation at +1 and -1 Nm per level and direction vs Panjabi 2001, plus the RMS error."""
    band = tolerances["calibration_rom_error_deg"]
    rows = []
    for _, error in errors.iterrows():
        case = f"segment_{error['level'].replace('-', '')}_flexibility"
        for sign, label in (("pos", "+1 Nm"), ("neg", "-1 Nm")):
            reference = error[f"reference_rom_{sign}_deg"]
            rows.append({"case": case, "quantity": f"rotation at {label} ({error['direction']})", "unit": "deg",
                         "model": error[f"model_rom_{sign}_deg"], "reference": reference,
                         "lower": reference + band["lower"], "upper": reference + band["upper"],
                         "source": f"Panjabi et al. 2001 (reference_data/panjabi2001_cervical_flexibility); band: {band['source']}",
                         "status": status(error[f"model_rom_{sign}_deg"], reference + band["lower"],
                                          reference + band["upper"])})
        rows.append({"case": case, "quantity": f"RMS rotation error over the loading points ({error['direction']})",
                     "unit": "deg", "model": error["rms_error_deg"], "reference": 0.0, "lower": 0.0,
                     "upper": band["upper"], "source": f"Panjabi et al. 2001; band: {band['source']}",
                     "status": status(error["rms_error_deg"], 0.0, band["upper"])})
    return rows


NIGHTINGALE_SOURCE = "Nightingale et al. 2007 (reference_data/nightingale2007_cervical_flexibility)"


def nightingale_rows(errors: pd.DataFrame) -> list[dict]:
    """Per Nightingale 2007 segment (O-C2 = model unit C0-C2, C4-C5, C6-C7) and side: the rotation at
    3.5 Nm against the mean +-1 SD, and the RMS error over the 0.5 Nm steps against the mean SD
    (issue 11 targets; ``errors`` from :func:`spine_model.calibration.cervical.nightingale_check`)."""
    from spine_model.calibration.cervical import NIGHTINGALE_UNITS
    rows = []
    for _, error in errors.iterrows():
        case = f"segment_{NIGHTINGALE_UNITS[error['segment']].replace('-', '')}_flexibility"
        label = f"Nightingale 2007 {error['segment']} {error['direction']}"
        rows.append(row(case, f"rotation at {error['moment_Nm']:+g} Nm ({label})", "deg", error["model_rotation_deg"],
                        error["mean_rotation_deg"],
                        {"lower": error["lower_rotation_deg"], "upper": error["upper_rotation_deg"],
                         "source": f"{NIGHTINGALE_SOURCE}; band: mean +-1 SD at that moment"}))
        rows.append(row(case, f"RMS rotation error over the 0.5 Nm steps ({label})", "deg", error["rms_error_deg"],
                        0.0, {"lower": 0.0, "upper": error["mean_sd_deg"],
                              "source": f"{NIGHTINGALE_SOURCE}; band: 0 to the mean SD over the steps"}))
    return rows


def capsule_laxity_rows(model, laxity: pd.DataFrame, tolerances: dict) -> list[dict]:
    """Capsule (JC) elongation at 5 N in the model (slack + law) vs Ivancic et al. 2008 Table 2."""
    from spine_model.laws import tissue as laws
    law_elongation = laws.ligament_elongation_at_force(5.0, model.value("ligament.JC.stiffness"),
                                                       model.value("ligament.JC.toe_elongation"))
    rows = []
    for _, ref in laxity.iterrows():
        level = ref["level"]
        model_mm = (model.value(f"ligament.{level}.slack") + law_elongation) * 1e3
        band = {"lower": 0.0, "upper": ref["elongation_mean_mm"] + 2 * ref["elongation_sd_mm"],
                "source": "Ivancic et al. 2008 Table 2 (reference_data/ivancic2008_capsular_laxity); band: 0 to "
                          "mean + 2 SD (engineering choice)"}
        rows.append(row(f"segment_{level.replace('-', '')}_flexibility",
                        "capsular ligament elongation at 5 N (calibrated slack + JC law)", "mm", model_mm,
                        ref["elongation_mean_mm"], band))
    return rows


def published_peak_rows(metrics_by_peak: dict[float, pd.DataFrame], peaks: pd.DataFrame, model,
                        tolerances: dict) -> list[dict]:
    """Model peaks beside the Yale bench-top peak loads (different set-up: indicative only).

    Ivancic 2006 values (highest over T1 3.5-8 g) are compared with the 8.5 g case; Pearson 2004
    (5 g) with the case nearest to 5 g. Ivancic's loads are intervertebral (section) loads, so the
    model quantity is the section load of the level's passive tissues (disc or articulation,
    ligaments, facets, bony contacts: simulate.section_load), not the disc bushing's own force, which
    is one member of an internal couple with the posterior stops (docs/diagnosis_internal_forces.md);
    the "head" tension is the C0-C1 section (the upper neck without muscles), "C5" the larger of the
    C4-C5 and C5-C6 sections and "T1" the C7-T1 section (ASSUMPTION: the abstract names a vertebra,
    not a level).
    """
    band_factor = tolerances["published_peak_factor"]
    reference = peaks.set_index("quantity")
    by_peak = {p: dict(zip(m["metric"], m["value"])) for p, m in metrics_by_peak.items()}
    if PAPER_PEAK_G not in by_peak:
        return []
    high = by_peak[PAPER_PEAK_G]
    nearest_5g = min(by_peak, key=lambda p: abs(p - 5.0))
    gap_c4c5 = model.value("facet.C4-C5.gap") * 1e3

    def section(metric: str, *levels: str) -> float:
        values = [high.get(f"max_section_{metric}_{level}_{'Nm' if 'moment' in metric else 'N'}") for level in levels]
        return float("nan") if any(v is None for v in values) else max(values)

    comparisons = [
        ("axial_tension_peak", "max upper neck (C0-C1 section, passive tissues) tension", section("tension", "C0-C1"), 8.5),
        ("axial_compression_peak", "max section compression at C5 (max of the C4-C5, C5-C6 sections)",
         section("compression", "C4-C5", "C5-C6"), 8.5),
        ("posterior_shear_peak", "max posterior shear, C7-T1 section", section("posterior_shear", "C7-T1"), 8.5),
        ("extension_moment_peak", "max extension moment, C7-T1 section", section("extension_moment", "C7-T1"), 8.5),
        ("facet_compression_peak", "max facet penetration beyond the gap, C4-C5",
         max(0.0, by_peak[nearest_5g]["max_facet_closure_C4-C5_mm"] - gap_c4c5), nearest_5g),
    ]
    rows = []
    for quantity, label, value, pulse in comparisons:
        ref = reference.loc[quantity]
        band = {"lower": float(ref["value"]) / band_factor["upper"], "upper": float(ref["value"]) * band_factor["upper"],
                "source": f"{ref['source']} ({ref['condition']}); band: {band_factor['source']}"}
        rows.append(row(f"whiplash_{peak_label(pulse)}_none", label, ref["unit"], value, float(ref["value"]), band,
                        "published peak"))
    return rows


TABLE1_COLUMNS = ["peak_g", "muscles", "quantity", "level", "model_N", "paper_N"]


def table1(metrics: dict[tuple[float, str], pd.DataFrame], paper: pd.DataFrame) -> pd.DataFrame:
    """Our maximum disc tension / compression per pulse peak [g] and muscle state (``metrics`` keyed
    by (peak_g, state)), in the layout of the paper's Table 1. The paper's values (its own model)
    exist at 8.5 g only: ``paper_N`` is NaN at other peaks; at 8.5 g a state that was not run gives
    a NaN model value beside the paper's."""
    values = {key: dict(zip(m["metric"], m["value"])) for key, m in metrics.items()}
    rows = []
    for peak in sorted({peak for peak, _ in values}):
        at_paper_pulse = math.isclose(peak, PAPER_PEAK_G, rel_tol=0, abs_tol=1e-12)
        for _, ref in paper.iterrows():
            if (peak, ref["muscles"]) not in values and not at_paper_pulse:
                continue
            level, quantity = ref["level"], ref["quantity"]
            name = "max_disc_tension" if quantity == "max_tension" else "max_disc_compression"
            model = values.get((peak, ref["muscles"]), {}).get(f"{name}_{level}_N", float("nan"))
            rows.append({"peak_g": peak, "muscles": ref["muscles"], "quantity": quantity, "level": level,
                         "model_N": model, "paper_N": ref["force_N"] if at_paper_pulse else float("nan")})
    return pd.DataFrame(rows, columns=TABLE1_COLUMNS)


def muscle_findings(table: pd.DataFrame, metrics_by_state: dict[str, pd.DataFrame], tolerances: dict) -> list[dict]:
    """The paper's statements about the muscle states at 8.5 g (F13-F18), on our model
    (``metrics_by_state``: the 8.5 g cases)."""
    rows = []
    if not {"none", "passive", "active"} <= set(metrics_by_state):
        return rows
    case = f"whiplash_{peak_label(PAPER_PEAK_G)}_muscles"
    table = paper_rows(table)

    def forces(state, quantity):
        part = table[(table["muscles"] == state) & (table["quantity"] == quantity)].set_index("level")
        return np.array([part.loc[level, "model_N"] for level in TABLE1_LEVELS])

    none_t, passive_t, active_t = (forces(s, "max_tension") for s in ("none", "passive", "active"))
    none_c, passive_c, active_c = (forces(s, "max_compression") for s in ("none", "passive", "active"))
    band = tolerances["muscle_trend_fraction"]
    rows.append(row(case, "fraction of levels C2-C3..C6-C7 where passive muscles raise the max disc tension", "-",
                    float(np.mean(passive_t >= none_t)), "1", band, "F13"))
    rows.append(row(case, "fraction of levels where active muscles bring the max tension back toward none "
                          "(|active - none| < |passive - none|)", "-",
                    float(np.mean(np.abs(active_t - none_t) < np.abs(passive_t - none_t))), "1", band, "F14"))
    rows.append(row(case, "fraction of levels where the max disc compression is highest with active muscles", "-",
                    float(np.mean((active_c >= passive_c) & (active_c >= none_c))), "1", band, "F15"))
    similar = np.abs(passive_c - none_c) <= tolerances["compression_similar_fraction"]["upper"] * np.maximum(none_c, 1.0)
    rows.append(row(case, "fraction of levels where the max compression of passive is similar to none", "-",
                    float(np.mean(similar)), "1", band, "F16",
                    source=f"{band['source']}; similar = within {tolerances['compression_similar_fraction']['upper']:g} x "
                           f"the no-muscle value ({tolerances['compression_similar_fraction']['source']})"))
    head = {s: dict(zip(m["metric"], m["value"]))["peak_head_extension_deg"] for s, m in metrics_by_state.items()}
    for state in ("passive", "active"):
        rows.append(row(case, f"change of the peak head extension with {state} muscles vs none (from the rest posture)",
                        "deg", head[state] - head["none"], "0", tolerances["muscle_head_rotation_change_deg"], "F17"))
    change = float(np.max(np.abs(np.concatenate([passive_t - none_t, active_t - none_t]))))
    rows.append(row(case, "largest change of a max disc tension with muscles vs none", "N", change, "> 0",
                    tolerances["muscle_disc_force_change_N"], "F18"))
    return rows


def findings_not_checked(findings: pd.DataFrame, checked: set[str], reason: str) -> list[dict]:
    """A no-data row for every paper finding not checked in this run, so none is dropped silently."""
    rows = []
    for _, finding in findings.iterrows():
        if finding["finding_id"] in checked:
            continue
        rows.append({"case": finding["case"], "quantity": finding["statement"], "unit": "", "model": float("nan"),
                     "reference": finding["stated_value"] if isinstance(finding["stated_value"], str) else "",
                     "lower": float("nan"), "upper": float("nan"),
                     "source": f"{finding['finding_id']}: paper (reference_data/paper_findings); not checked: {reason}",
                     "status": "no-data", "finding": finding["finding_id"]})
    return rows


def to_frame(rows: list[dict]) -> pd.DataFrame:
    """The validation table: every row, with ``score`` (ISO 18571 rows) and ``relative_error``."""
    frame = with_errors(pd.DataFrame(rows, columns=COLUMNS))
    frame["finding"] = frame["finding"].fillna("")
    return frame


# ---------------------------------------------------------------------------------------------
# Time-history comparisons (NBDL 15 g frontal), lateral symmetry, vertical loading
# ---------------------------------------------------------------------------------------------
# model channel -> sign of the peak compared (+1 maximum, -1 minimum)
NBDL_PEAK_SIGN = {"head_x_sled_mm": +1, "head_z_sled_mm": -1, "head_angle_deg": +1, "head_accel_x_g": -1,
                  "head_accel_z_g": -1, "head_angular_accel_y_rad_per_s2": +1}
NBDL_CITATION = "Ewing & Thomas 1972, NBDL 15 g frontal volunteers (reference_data/nbdl15g_frontal)"
NBDL_CITATIONS = {"nbdl15g_frontal": NBDL_CITATION,
                  "nbdl8g_frontal": "Ewing & Thomas 1972, NBDL 8 g frontal volunteer runs (reference_data/nbdl8g_frontal)"}


def subject_peak_band(reference: pd.DataFrame, subjects: list[str], column: str, sign: int, k_sd: dict) -> tuple:
    """Mean and the band mean + k SD (k from the config band) of the subjects' peaks and peak times."""
    peaks, times = [], []
    for subject in subjects:
        rows = reference[reference["subject"] == subject]
        index = int(np.argmax(sign * rows[column].to_numpy()))
        peaks.append(float(rows[column].iloc[index]))
        times.append(float(rows["time_ms"].iloc[index]))
    peaks, times = np.array(peaks), np.array(times)
    value_band = {"lower": peaks.mean() + k_sd["lower"] * peaks.std(ddof=1),
                  "upper": peaks.mean() + k_sd["upper"] * peaks.std(ddof=1), "source": k_sd["source"]}
    time_band = {"lower": times.mean() + k_sd["lower"] * times.std(ddof=1),
                 "upper": times.mean() + k_sd["upper"] * times.std(ddof=1), "source": k_sd["source"]}
    return peaks.mean(), value_band, times.mean(), time_band


def nbdl_rows(case: str, subject: str, series: pd.DataFrame, head_reference: pd.DataFrame, subjects: list[str],
              tolerances: dict, dataset: str = "nbdl15g_frontal") -> list[dict]:
    """ISO 18571 scores of every compared head channel against the volunteer (the mean curve for the
    mean input), and the peak value and peak time against the volunteers' scatter."""
    from spine_model.validation import rating  # lazy: the ISO package loads numba
    from spine_model.loading.nbdl import COMPARED_CHANNELS

    citation = NBDL_CITATIONS[dataset]
    rows = []
    target = head_reference[head_reference["subject"] == subject]
    band_iso = tolerances["iso18571_overall"]
    for channel, (_, column, unit, what) in COMPARED_CHANNELS.items():
        sign = NBDL_PEAK_SIGN[channel]
        scores = rating.iso18571_scores(target["time_ms"].to_numpy() * 1e-3, target[column].to_numpy(),
                                        series["time_ms"].to_numpy() * 1e-3, series[channel].to_numpy())
        for component in ("overall", "corridor", "phase", "magnitude", "slope"):
            item = row(case, f"ISO 18571 {component}: {what}", "-", scores[component], "1 (identical)", band_iso,
                       source=f"{band_iso['source']}; against {subject} of {citation}")
            item["score"] = scores[component]
            rows.append(item)
        peaks = rating.peak_errors(target["time_ms"].to_numpy(), target[column].to_numpy(),
                                   series["time_ms"].to_numpy(), series[channel].to_numpy(), sign=sign)
        mean_peak, value_band, mean_time, time_band = subject_peak_band(head_reference, subjects, column, sign,
                                                                        tolerances["nbdl_peak_sd"])
        kind = "maximum" if sign > 0 else "minimum"
        item = row(case, f"{kind} {what}", unit, peaks["model_peak"], round(peaks["reference_peak"], 4), value_band,
                   source=f"{value_band['source']} ({len(subjects)} volunteer runs' peaks, mean {mean_peak:.4g} {unit}); "
                          f"reference = {subject}, {citation}")
        item["relative_error"] = peaks["relative_peak_error"]
        rows.append(item)
        item = row(case, f"time of the {kind} {what}", "ms", peaks["model_peak_time"],
                   round(peaks["reference_peak_time"], 1), time_band,
                   source=f"{time_band['source']} ({len(subjects)} volunteer runs' peak times, mean {mean_time:.4g} ms); "
                          f"reference = {subject}, {citation}")
        item["relative_error"] = peaks["peak_time_error"] / peaks["reference_peak_time"] if peaks["reference_peak_time"] else float("nan")
        rows.append(item)
    return rows


def lateral_rows(series_by_side: dict[str, pd.DataFrame], metrics_by_side: dict[str, pd.DataFrame],
                 tolerances: dict, suffix: str = "") -> list[dict]:
    """7 g lateral: model-only peaks (no public data) and the mirror symmetry of left and right.
    ``suffix``: the case-name suffix of the variant ('' with muscles, '_nomuscles')."""
    rows = []
    for side, metrics in metrics_by_side.items():
        values = dict(zip(metrics["metric"], metrics["value"]))
        case = f"nbdl7g_lateral_{side}{suffix}"
        source = "no public NBDL 7 g lateral data in ../shared: model only (paper Fig 5 overlays experiment)"
        rows.append(row(case, "peak |head CG lateral acceleration|", "g", values["peak_abs_head_accel_y_g"],
                        "no data", None, source=source))
        rows.append(row(case, "peak |head lateral displacement| relative to T1", "mm", values["peak_abs_head_y_mm"],
                        "no data", None, source=source))
    if {"left", "right"} <= set(series_by_side):
        left, right = series_by_side["left"], series_by_side["right"]
        mirror_error = float(max(np.abs(left["head_y_mm"] + right["head_y_mm"]).max(),
                                 np.abs(left["head_x_mm"] - right["head_x_mm"]).max(),
                                 np.abs(left["head_z_mm"] - right["head_z_mm"]).max()))
        rows.append(row(f"nbdl7g_lateral{suffix}", "mirror error: left vs mirrored right head CG path", "mm", mirror_error, 0.0,
                        tolerances["lateral_mirror_error_mm"]))
    return rows


def vertical_rows(metrics_by_direction: dict[str, pd.DataFrame]) -> list[dict]:
    """Vertical loading: model-only stiffness (no public head-T1 axial data in ../shared)."""
    rows = []
    for direction, metrics in metrics_by_direction.items():
        values = dict(zip(metrics["metric"], metrics["value"]))
        rows.append(row(f"vertical_{direction}", f"secant axial stiffness at {values['max_force_N']:g} N {direction}",
                        "N/mm", values["secant_stiffness_N_per_mm"], "no data", None,
                        source="no public whole-cervical-spine axial force-displacement data in ../shared: model only"))
    return rows


def segment_rows(comparison: pd.DataFrame, tolerances: dict) -> list[dict]:
    """Paper Fig 6 chapter: rotation of the motion segment at the Panjabi 2001 +/-1 Nm moments, model
    vs experiment (:func:`spine_model.report.validation_figures.segment_comparison_rows`); the 1.8 Nm
    responses of Fig 6 have no public experimental counterpart here."""
    band = tolerances["calibration_rom_error_deg"]
    rows = []
    for _, item in comparison.iterrows():
        reference = float(item["panjabi_rotation_deg"])
        entry = row(f"segment_{item['level'].replace('-', '')}",
                    f"rotation at {item['moment_Nm']:+g} Nm, {item['direction']} ({item['load_label']}; Panjabi signs)",
                    "deg", item["model_rotation_deg"], round(reference, 3),
                    {"lower": reference + band["lower"], "upper": reference + band["upper"], "source": band["source"]},
                    source=f"Panjabi et al. 2001 (reference_data/panjabi2001_cervical_flexibility), model from the "
                           f"{item['model_source']}; band: {band['source']}")
        entry["relative_error"] = item["relative_error"]
        rows.append(entry)
    return rows


def with_errors(table: pd.DataFrame) -> pd.DataFrame:
    """Fill ``relative_error`` (model - reference) / reference for every scalar row with a numeric,
    non-zero reference that has none yet; ``score`` stays empty except for ISO 18571 rows."""
    table = table.copy()
    for column in ("score", "relative_error"):
        if column not in table:
            table[column] = np.nan
    for index, item in table.iterrows():
        if not math.isnan(item["relative_error"]) or item["quantity"].startswith("ISO 18571"):
            continue
        try:
            reference = float(item["reference"])
        except (TypeError, ValueError):
            continue
        if reference != 0.0 and math.isfinite(reference):
            table.at[index, "relative_error"] = (float(item["model"]) - reference) / reference
    return table


# ---------------------------------------------------------------------------------------------
# Whole spine
# ---------------------------------------------------------------------------------------------
def thoracolumbar_rows(errors: pd.DataFrame, tolerances: dict) -> list[dict]:
    """Thoracic / lumbar segment model vs data at the largest measured load, per level and direction
    (:func:`spine_model.calibration.thoracolumbar.error_table`); a full range of motion (thoracic
    flexion/extension, lateral bending) against the band its source states (Wilke 2017)."""
    rows = []
    for _, item in errors.iterrows():
        if item.get("quantity") == "range_of_motion":
            rows.append(row(f"segment_{item['level'].replace('-', '')}_thoracolumbar",
                            f"range of motion at +/-{item['max_load']:g} {item['load_unit']}, {item['direction']}",
                            item["unit"], item["model_at_max_load"], round(float(item["reference_at_max_load"]), 4),
                            {"lower": float(item["reference_lower"]), "upper": float(item["reference_upper"]),
                             "source": "the range or value stated by the source (see its provenance.yaml)"},
                            source=(f"{item['source']}; model {item['model_at_positive_load']:+.2f} / "
                                    f"{item['model_at_negative_load']:+.2f} {item['unit']} at +/-{item['max_load']:g} "
                                    f"{item['load_unit']}; reference = band midpoint (the fit target); band: the "
                                    "full range stated in the Wilke 2017 abstract (a value +-0.5 deg rounding)")))
            continue
        band = tolerances["thoracolumbar_rotation_error_deg" if item["unit"] == "deg" else "thoracolumbar_axial_error_mm"]
        reference = float(item["reference_at_max_load"])
        quantity = ("rotation" if item["unit"] == "deg" else "displacement") + \
            f" at {item['max_load']:+g} {item['load_unit']}, {item['direction']}"
        entry = row(f"segment_{item['level'].replace('-', '')}_thoracolumbar", quantity, item["unit"],
                    item["model_at_max_load"], round(reference, 4),
                    {"lower": reference + band["lower"], "upper": reference + band["upper"], "source": band["source"]},
                    source=f"{item['source']}; RMS over {int(item['n_points'])} points {item['rms_error']:.3g} "
                           f"{item['unit']}; band: {band['source']}")
        rows.append(entry)
    return rows


def rotation_multiples(metrics: pd.DataFrame, ranges: pd.DataFrame) -> pd.DataFrame:
    """Peak sagittal rotation of every thoracolumbar level of a rear impact (metrics
    max_<flexion|extension>_<level>_deg) as a multiple of the level's measured one-direction range of
    motion (``ranges``: :func:`spine_model.calibration.thoracolumbar.sagittal_range_of_motion`) and
    of its full range: level, direction, peak_deg, range_deg, multiple, full_range_deg,
    full_range_multiple, moment_Nm, source. Missing metrics raise, naming them."""
    values = dict(zip(metrics["metric"], metrics["value"]))
    names = [f"max_{item.direction}_{item.level}_deg" for item in ranges.itertuples()]
    missing = [name for name in names if name not in values]
    if missing:
        raise KeyError(f"rear-impact metrics lack {missing}")
    table = ranges.rename(columns={"rotation_deg": "range_deg"}).copy()
    table["peak_deg"] = [float(values[name]) for name in names]
    table["multiple"] = table["peak_deg"] / table["range_deg"]
    table["full_range_multiple"] = table["peak_deg"] / table["full_range_deg"]
    return table[["level", "direction", "peak_deg", "range_deg", "multiple", "full_range_deg",
                  "full_range_multiple", "moment_Nm", "source"]]


def whole_spine_rows(metrics_by_case: dict[str, pd.DataFrame], tolerances: dict) -> list[dict]:
    """Consistency of the whole-spine and cervical models, and the model-only whole-spine cases."""
    rows = []
    no_data = "no public whole-spine rear-impact / axial data in ../shared: model only"
    for case, metrics in metrics_by_case.items():
        values = dict(zip(metrics["metric"], metrics["value"]))
        if case == "whole_spine_whiplash_consistency":
            band = tolerances["whole_spine_consistency"]
            for name, unit in (("head_rotation_deg", "deg"), ("head_x_mm", "mm"), ("head_z_mm", "mm"),
                               ("level_rotation_deg", "deg")):
                rows.append(row(case, f"max |whole spine - cervical model| of {name.removesuffix('_deg').removesuffix('_mm')}",
                                unit, values[f"max_abs_diff_{name}"], 0.0, band))
        elif case.startswith("rear_impact"):
            for metric, unit in (("min_t1_rotation_deg", "deg"), ("min_head_rotation_t1_deg", "deg"),
                                 ("min_head_x_mm", "mm")):
                rows.append(row(case, metric, unit, values[metric], "no data", None,
                                source=f"{no_data}; the seat (spine_model.cases.seat) and its contact laws are assumptions"))
        elif case.startswith("whole_spine_vertical"):
            rows.append(row(case, f"secant axial stiffness at {values['max_force_N']:g} N", "N/mm",
                            values["secant_stiffness_N_per_mm"], "no data", None, source=no_data))
    return rows
