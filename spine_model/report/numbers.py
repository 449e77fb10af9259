"""The numbers quoted in the report's prose, read from the results of the run.

The pages under ``report/`` never type a result: where the text quotes one ("the head extends
101° at 131.5 ms") it writes a MyST substitution (``{{w85_peak_head_extension}}``) and this module
supplies its text. ``workflow/scripts/render_report_inputs.py`` writes them to
``report/_generated/numbers.yml`` (read by the book's Sphinx extension :mod:`spine_model.report.book_numbers`) and a
table of every quoted number with its source to ``report/_generated/report_numbers.md``.

Each quoted number is a small pure function of the results tree (``results/``), of the run's
configuration (for the configured inputs the prose restates, such as the reflex latency) and of
the package data (``spine_model/model/data``, for derived geometry). A number whose input is absent from
the run (a case that was not configured, a file not yet written) gets the text ``n/a`` and is
listed as unavailable; a present but malformed file raises :class:`NumberInputError` naming the
file.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping

import pandas as pd
import yaml

from spine_model.cases.registry import peak_label

NOT_AVAILABLE = "n/a"
PAPER_PEAK_G = 8.5  # the pulse level of the paper's findings and Table 1 (paper, Figs 8-10)
LOWER_CERVICAL = ("C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7")
UPPER_CERVICAL = ("C0-C1", "C1-C2")
THORACIC = tuple(f"T{i}-T{i + 1}" for i in range(1, 12))
LUMBAR_WITH_LIGAMENTS = ("L1-L2", "L2-L3", "L3-L4", "L4-L5")
CALIBRATED_DISC_LEVELS = ("C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7")

# validation.csv rows quoted in the text: paper findings (reference_data/paper_findings), by their id
F_HEAD_DROP = "F01"  # minimum head z (vertical) displacement
F_C_SHAPE_TRANSITION = "F05"  # time the upper levels (C0-C3) turn from flexion to extension
F_PEAK_TIME = "F06"  # time of maximum head extension
F_REBOUND = "F07"  # head rotation remaining at the end / peak extension


class NumberInputError(RuntimeError):
    """A present results file that cannot be read as expected (the message names the file)."""


class Unavailable(LookupError):
    """The input of a quoted number is not part of this run (message: what is missing)."""


class NoSuchRun(Unavailable):
    """The results exist but hold no run of the kind the text refers to."""


@dataclass(frozen=True)
class QuotedNumber:
    key: str
    text: str
    source: str
    available: bool


# ---------------------------------------------------------------------------------------------
# Formatting (pure)
# ---------------------------------------------------------------------------------------------
MINUS = "\u2212"
EN_DASH = "\u2013"


def number_text(value: float, decimals: int = 0) -> str:
    """``value`` rounded to ``decimals``, with a typographic minus; never "-0"."""
    if value is None or not math.isfinite(float(value)):
        raise Unavailable(f"non-finite value {value!r}")
    text = f"{float(value):.{decimals}f}"
    if float(text) == 0.0:
        text = text.lstrip("-")
    return text.replace("-", MINUS)


def with_unit(value: float, unit: str, decimals: int = 0) -> str:
    """``101°``, ``131.5 ms``: degrees attach to the number, other units follow a space."""
    text = number_text(value, decimals)
    return f"{text}{unit}" if unit in ("°", "%") else f"{text} {unit}"


def range_text(values, unit: str, decimals: int = 0) -> str:
    """The span of ``values``: ``6–10°`` (a single value when both ends round alike)."""
    values = [float(v) for v in values]
    if not values:
        raise Unavailable("no values")
    low, high = number_text(min(values), decimals), number_text(max(values), decimals)
    span = low if low == high else f"{low}{EN_DASH}{high}"
    return f"{span}{unit}" if unit in ("°", "%") else f"{span} {unit}"


def force_text(newton: float) -> str:
    """A force in N below 1 kN, else in kN with one decimal."""
    return with_unit(newton / 1000.0, "kN", 1) if abs(newton) >= 1000.0 else with_unit(newton, "N", 0)


def sagittal_text(rotation_deg: float, decimals: int = 0) -> str:
    """A head rotation (flexion positive) in words: ``38° of flexion``."""
    word = "flexion" if rotation_deg >= 0 else "extension"
    return f"{with_unit(abs(rotation_deg), '°', decimals)} of {word}"


def status_text(status: str) -> str:
    """The row status of validation.csv as a word for prose."""
    return {"pass": "passes", "fail": "fails", "no-data": "has no reference"}.get(str(status), str(status))


def list_text(items) -> str:
    """``A, B and C``."""
    items = list(items)
    if not items:
        return "none"
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


# ---------------------------------------------------------------------------------------------
# Reading the results tree (cached per tree)
# ---------------------------------------------------------------------------------------------
class ResultsTree:
    """Lazy, cached access to the files of one results folder; missing files raise Unavailable."""

    def __init__(self, results_dir, config: Mapping | None = None, data_dir=None):
        from spine_model.model.parameters import DATA_DIR
        self.root = Path(results_dir)
        self.config = config
        self.data_dir = Path(data_dir) if data_dir is not None else DATA_DIR
        self._cache: dict = {}

    def rel(self, *parts) -> str:
        return "results/" + "/".join(str(p) for p in parts)

    def csv(self, path: Path, label: str, required=()) -> pd.DataFrame:
        if path not in self._cache:
            if not path.is_file():
                raise Unavailable(f"{label} not in this run")
            try:
                frame = pd.read_csv(path, comment="#")
            except Exception as exc:  # noqa: BLE001 - re-raised with the file name
                raise NumberInputError(f"{path}: cannot be read as CSV ({exc})") from exc
            missing = [c for c in required if c not in frame.columns]
            if missing:
                raise NumberInputError(f"{path}: missing column(s) {missing}; found {list(frame.columns)}")
            self._cache[path] = frame
        return self._cache[path]

    def result_csv(self, *parts, required=()) -> pd.DataFrame:
        return self.csv(self.root.joinpath(*parts), self.rel(*parts), required)

    def metrics(self, case: str) -> dict[str, float]:
        frame = self.result_csv("cases", case, "metrics.csv", required=("metric", "value"))
        return dict(zip(frame["metric"], frame["value"].astype(float)))

    def metric(self, case: str, name: str) -> float:
        values = self.metrics(case)
        if name not in values:
            raise Unavailable(f"{self.rel('cases', case, 'metrics.csv')} has no metric {name}")
        return values[name]

    def timeseries(self, case: str) -> pd.DataFrame:
        return self.result_csv("cases", case, "timeseries.csv", required=("time_ms",))

    def validation_row(self, case: str, finding: str) -> pd.Series:
        """The row of ``case`` that checks paper finding ``finding`` (its id, e.g. 'F01'): exactly one."""
        frame = self.result_csv("summary", "validation.csv", required=("case", "quantity", "model", "lower",
                                                                        "upper", "status", "finding"))
        rows = frame[(frame["case"] == case) & (frame["finding"] == finding)]
        if rows.empty:
            raise Unavailable(f"results/summary/validation.csv has no row {case!r} / finding {finding!r}")
        if len(rows) > 1:
            raise NumberInputError(f"results/summary/validation.csv: {len(rows)} rows of {case!r} check finding "
                                   f"{finding!r}; a quoted row must be unique")
        return rows.iloc[0]

    def resolved_parameter(self, case: str, name: str) -> float:
        path = self.root / "cases" / case / "model.yaml"
        if path not in self._cache:
            if not path.is_file():
                raise Unavailable(f"{self.rel('cases', case, 'model.yaml')} not in this run")
            try:
                self._cache[path] = yaml.safe_load(path.read_text(encoding="utf-8"))
            except yaml.YAMLError as exc:
                raise NumberInputError(f"{path}: invalid YAML ({exc})") from exc
        parameters = (self._cache[path] or {}).get("parameters", {})
        if name not in parameters or "value" not in parameters[name]:
            raise Unavailable(f"{self.rel('cases', case, 'model.yaml')} has no parameter {name}")
        return float(parameters[name]["value"])

    def config_value(self, *keys):
        if self.config is None:
            raise Unavailable("the run's configuration was not given")
        value = self.config
        for key in keys:
            if not isinstance(value, Mapping) or key not in value:
                raise Unavailable(f"config key {'.'.join(keys)} not set")
            value = value[key]
        return value

    def data_csv(self, name: str, required=()) -> pd.DataFrame:
        return self.csv(self.data_dir / name, f"spine_model/model/data/{name}", required)

    def glob_cases(self, pattern: str) -> list[str]:
        return sorted(p.name for p in (self.root / "cases").glob(pattern) if (p / "metrics.csv").is_file())


def paper_case(muscles: str = "none") -> str:
    return f"whiplash_{peak_label(PAPER_PEAK_G)}_{muscles}"


# ---------------------------------------------------------------------------------------------
# The quoted numbers: key -> (source, function of the tree)
# ---------------------------------------------------------------------------------------------
NUMBERS: dict[str, tuple[str, Callable[[ResultsTree], str]]] = {}


def quoted(key: str, source: str):
    """Register the function that gives the text of substitution ``key`` (``source``: where from)."""
    def register(fn):
        if key in NUMBERS:
            raise ValueError(f"quoted number {key!r} defined twice")
        NUMBERS[key] = (source, fn)
        return fn
    return register


_W85 = paper_case()
_W85_METRICS = f"results/cases/{_W85}/metrics.csv"
_VALIDATION = "results/summary/validation.csv"


# --- whiplash at 8.5 g (whiplash.md, intro.md) -------------------------------------------------
@quoted("w85_missing_note", f"{_W85_METRICS}: present or not")
def _w85_missing_note(tree):
    """Empty when the run has the paper's 8.5 g case; else says why its numbers read n/a."""
    if (tree.root / "cases" / _W85 / "metrics.csv").is_file():
        return ""
    return (f"*This run has no {peak_label(PAPER_PEAK_G).replace('g', ' g')} case (config `whiplash.peaks_g`): "
            f"its numbers below read {NOT_AVAILABLE}.*")


@quoted("w85_peak_head_extension", f"{_W85_METRICS}: peak_head_extension_deg")
def _w85_peak(tree):
    return with_unit(tree.metric(_W85, "peak_head_extension_deg"), "°")


@quoted("w85_time_peak_head_extension", f"{_W85_METRICS}: time_peak_head_extension_ms")
def _w85_peak_time(tree):
    return with_unit(tree.metric(_W85, "time_peak_head_extension_ms"), "ms", 1)


@quoted("w85_head_drop", f"{_W85_METRICS}: -min_head_z_mm")
def _w85_drop(tree):
    return with_unit(-tree.metric(_W85, "min_head_z_mm"), "mm")


@quoted("w85_head_drop_band", f"{_VALIDATION}: {_W85} / {F_HEAD_DROP}, lower..upper")
def _w85_drop_band(tree):
    row = tree.validation_row(_W85, F_HEAD_DROP)
    return f"{number_text(row['lower'])} to {number_text(row['upper'])} mm"


@quoted("w85_head_drop_status", f"{_VALIDATION}: {_W85} / {F_HEAD_DROP}, status")
def _w85_drop_status(tree):
    return status_text(tree.validation_row(_W85, F_HEAD_DROP)["status"])


@quoted("w85_c_shape_transition", f"{_VALIDATION}: {_W85} / {F_C_SHAPE_TRANSITION}, model")
def _w85_transition(tree):
    return with_unit(tree.validation_row(_W85, F_C_SHAPE_TRANSITION)["model"], "ms")


@quoted("w85_c_shape_transition_status", f"{_VALIDATION}: {_W85} / {F_C_SHAPE_TRANSITION}, status")
def _w85_transition_status(tree):
    return status_text(tree.validation_row(_W85, F_C_SHAPE_TRANSITION)["status"])


@quoted("w85_time_peak_head_extension_status", f"{_VALIDATION}: {_W85} / {F_PEAK_TIME}, status")
def _w85_peak_time_status(tree):
    return status_text(tree.validation_row(_W85, F_PEAK_TIME)["status"])


@quoted("whiplash_pulse_duration", "the run's configuration: whiplash.duration_ms")
def _pulse_duration(tree):
    return with_unit(float(tree.config_value("whiplash", "duration_ms")), "ms")


def _peaks(tree, conjunction: str) -> str:
    peaks = [f"{float(p):g}" for p in tree.config_value("whiplash", "peaks_g")]
    if not peaks:
        raise Unavailable("config whiplash.peaks_g is empty")
    text = peaks[0] if len(peaks) == 1 else ", ".join(peaks[:-1]) + f" {conjunction} " + peaks[-1]
    return f"{text} g"


@quoted("whiplash_peaks_or", "the run's configuration: whiplash.peaks_g")
def _peaks_or(tree):
    return _peaks(tree, "or")


@quoted("whiplash_peaks_and", "the run's configuration: whiplash.peaks_g")
def _peaks_and(tree):
    return _peaks(tree, "and")


@quoted("w85_upper_cervical_extension", f"{_W85_METRICS}: max_extension_C0-C1_deg + max_extension_C1-C2_deg")
def _w85_upper(tree):
    return with_unit(sum(tree.metric(_W85, f"max_extension_{level}_deg") for level in UPPER_CERVICAL), "°")


@quoted("w85_end_head_rotation", f"results/cases/{_W85}/timeseries.csv: head_rotation_deg, last row")
def _w85_end_rotation(tree):
    series = tree.timeseries(_W85)
    if "head_rotation_deg" not in series.columns:
        raise NumberInputError(f"{tree.root / 'cases' / _W85 / 'timeseries.csv'}: no column head_rotation_deg")
    return sagittal_text(float(series["head_rotation_deg"].iloc[-1]))


@quoted("w85_end_time", f"results/cases/{_W85}/timeseries.csv: time_ms, last row")
def _w85_end_time(tree):
    return with_unit(float(tree.timeseries(_W85)["time_ms"].iloc[-1]), "ms")


@quoted("w85_rebound_fraction", f"{_VALIDATION}: {_W85} / {F_REBOUND}, model")
def _w85_rebound(tree):
    return number_text(tree.validation_row(_W85, F_REBOUND)["model"], 2)


@quoted("w85_rebound_limit", f"{_VALIDATION}: {_W85} / {F_REBOUND}, upper")
def _w85_rebound_limit(tree):
    return f"{float(tree.validation_row(_W85, F_REBOUND)['upper']):g}"


@quoted("w85_rebound_status", f"{_VALIDATION}: {_W85} / {F_REBOUND}, status")
def _w85_rebound_status(tree):
    return status_text(tree.validation_row(_W85, F_REBOUND)["status"])


@quoted("w85_lower_cervical_extension_range", f"{_W85_METRICS}: max_extension_<C2-C3..C6-C7>_deg, min-max")
def _w85_lower_range(tree):
    return range_text([tree.metric(_W85, f"max_extension_{level}_deg") for level in LOWER_CERVICAL], "°")


@quoted("w85_c7t1_extension", f"{_W85_METRICS}: max_extension_C7-T1_deg")
def _w85_c7t1(tree):
    return with_unit(tree.metric(_W85, "max_extension_C7-T1_deg"), "°")


@quoted("w85_c0c1_tension", f"{_W85_METRICS}: max_section_tension_C0-C1_N (the upper-neck section, passive tissues)")
def _w85_c0c1(tree):
    return force_text(tree.metric(_W85, "max_section_tension_C0-C1_N"))


@quoted("w85_c0c1_articulation_tension", f"{_W85_METRICS}: max_articulation_tension_C0-C1_N")
def _w85_c0c1_articulation(tree):
    return force_text(tree.metric(_W85, "max_articulation_tension_C0-C1_N"))


def _contacts_off_row(tree) -> pd.Series:
    """The sensitivity run that opens every posterior bony contact by 1 cm or more (contacts off)."""
    table = tree.result_csv("summary", "sensitivity.csv", required=("label", "overrides", "peak_head_extension_deg"))
    for _, row in table.iterrows():
        match = re.search(r"bony_contact\.extra_gap = ([0-9.eE+-]+)", str(row["overrides"]))
        if match and float(match.group(1)) >= 0.01:
            return row
    raise NoSuchRun("no sensitivity run with bony_contact.extra_gap >= 0.01 m in results/summary/sensitivity.csv")


@quoted("w85_contacts_off",
        "results/summary/sensitivity.csv: label and peak_head_extension_deg of the run with bony_contact.extra_gap >= 0.01 m")
def _w85_contacts_off(tree):
    try:
        row = _contacts_off_row(tree)
    except NoSuchRun:
        return "not configured"
    return f"“{row['label']}”: peak head extension {with_unit(row['peak_head_extension_deg'], '°')}"


@quoted("disc_flexion_stiffness_range",
        "results/calibration/calibrated_parameters.csv: disc.<C2-C3..C6-C7>.k_flexion, min-max")
def _disc_flexion_range(tree):
    table = tree.result_csv("calibration", "calibrated_parameters.csv", required=("name", "value"))
    values = table.set_index("name")["value"]
    names = [f"disc.{level}.k_flexion" for level in CALIBRATED_DISC_LEVELS]
    missing = [n for n in names if n not in values.index]
    if missing:
        raise NumberInputError(f"results/calibration/calibrated_parameters.csv: no rows {missing}")
    return range_text([float(values[n]) for n in names], "N m/rad", 1)


def _calibrated_discs(tree) -> pd.DataFrame:
    table = tree.result_csv("calibration", "calibrated_parameters.csv", required=("name", "value", "min"))
    names = [f"disc.{level}.k_{mode}" for level in CALIBRATED_DISC_LEVELS
             for mode in ("flexion", "lateral_bending", "axial_rotation")]
    rows = table[table["name"].isin(names)]
    if len(rows) != len(names):
        raise NumberInputError(f"results/calibration/calibrated_parameters.csv: expected the rows {names}")
    return rows


@quoted("cal_discs_at_lower_bound",
        "results/calibration/calibrated_parameters.csv: disc.<C2-C3..C6-C7>.k_<mode> within 1 % of their min")
def _discs_at_bound(tree):
    rows = _calibrated_discs(tree)
    at_bound = int((rows["value"].astype(float) <= 1.01 * rows["min"].astype(float)).sum())
    return f"{at_bound} of the {len(rows)}"


@quoted("cal_disc_lower_bound", "results/calibration/calibrated_parameters.csv: min of disc.<level>.k_<mode>")
def _disc_bound(tree):
    bounds = _calibrated_discs(tree)["min"].astype(float).unique()
    if len(bounds) != 1:
        raise Unavailable("the disc stiffness fits have different lower bounds")
    return with_unit(float(bounds[0]), "N m/rad", 1)


# --- musculature (musculature.md, contract.md) ---------------------------------------------------
_W85_PASSIVE = paper_case("passive")


@quoted("muscle_rest_total_force", f"results/cases/{_W85_PASSIVE}/metrics.csv: rest_total_muscle_force_N")
def _rest_force(tree):
    return with_unit(tree.metric(_W85_PASSIVE, "rest_total_muscle_force_N"), "N")


@quoted("muscle_rest_head_rotation", f"results/cases/{_W85_PASSIVE}/metrics.csv: rest_head_rotation_deg")
def _rest_head(tree):
    return sagittal_text(tree.metric(_W85_PASSIVE, "rest_head_rotation_deg"))


@quoted("muscle_rest_head_rotation_signed", f"results/cases/{_W85_PASSIVE}/metrics.csv: rest_head_rotation_deg")
def _rest_head_signed(tree):
    return with_unit(tree.metric(_W85_PASSIVE, "rest_head_rotation_deg"), "°")


@quoted("solver_step", f"results/cases/{_W85_PASSIVE}/run.csv: step_size_s")
def _solver_step(tree):
    run = tree.result_csv("cases", _W85_PASSIVE, "run.csv", required=("step_size_s",))
    step_ms = float(run["step_size_s"].iloc[0]) * 1e3
    return with_unit(step_ms, "ms", 2 if step_ms < 0.1 else 1)


@quoted("muscle_latency", "the run's configuration: muscles.latency_ms")
def _latency(tree):
    return with_unit(float(tree.config_value("muscles", "latency_ms")), "ms")


@quoted("muscle_rise_time", "the run's configuration: muscles.rise_time_ms")
def _rise(tree):
    return with_unit(float(tree.config_value("muscles", "rise_time_ms")), "ms")


@quoted("muscle_level", "the run's configuration: muscles.level")
def _level(tree):
    return f"{float(tree.config_value('muscles', 'level')):g}"


@quoted("vertical_max_force", "results/cases/vertical_compression/metrics.csv: max_force_N")
def _vertical_force(tree):
    return with_unit(tree.metric("vertical_compression", "max_force_N"), "N")


@quoted("consistency_pulse", "the run's configuration: whole_spine.consistency_peak_g, whiplash.duration_ms")
def _consistency_pulse(tree):
    peak = float(tree.config_value("whole_spine", "consistency_peak_g"))
    return f"{peak:g} g, {with_unit(float(tree.config_value('whiplash', 'duration_ms')), 'ms')}"


def _segment_load(key: str, unit: str) -> Callable[[ResultsTree], str]:
    def text(tree):
        return f"{float(tree.config_value('segment', key)):g} {unit}"
    return text


for _key, _config_key, _unit in (("segment_moment", "moment_Nm", "N m"), ("segment_shear", "shear_force_N", "N"),
                                 ("segment_axial", "axial_force_N", "N")):
    quoted(_key, f"the run's configuration: segment.{_config_key}")(_segment_load(_config_key, _unit))


# --- model (model.md): the posterior bony contacts, package data ---------------------------------
@quoted("bony_contact_c7t1_offset", "spine_model/model/data/bony_contacts.csv: |y_m| of the C7-T1 pair")
def _c7t1_offset(tree):
    table = tree.data_csv("bony_contacts.csv", required=("level", "y_m"))
    rows = table[table["level"] == "C7-T1"]
    if rows.empty:
        raise NumberInputError("spine_model/model/data/bony_contacts.csv: no C7-T1 contact")
    return with_unit(float(rows["y_m"].abs().max()) * 1e3, "mm", 1)


@quoted("bony_contact_data_set_levels",
        "spine_model/model/data/bony_contacts.csv: levels whose reference_extension_deg exceeds mesh_contact_angle_deg")
def _data_set_levels(tree):
    table = tree.data_csv("bony_contacts.csv", required=("level", "mesh_contact_angle_deg", "reference_extension_deg"))
    measured = table.dropna(subset=["reference_extension_deg"])
    levels = measured[measured["reference_extension_deg"] > measured["mesh_contact_angle_deg"]]["level"]
    return list_text([level.replace("-", EN_DASH) for level in dict.fromkeys(levels)])


# --- whole spine (whole_spine.md) ----------------------------------------------------------------
_TL_ERRORS = "results/summary/thoracolumbar_calibration_errors.csv"


def _tl_rms(tree, levels, direction) -> list[float]:
    table = tree.result_csv("summary", "thoracolumbar_calibration_errors.csv",
                            required=("level", "direction", "rms_error"))
    rows = table[table["level"].isin(levels) & (table["direction"] == direction)]
    if len(rows) != len(levels):
        raise Unavailable(f"{_TL_ERRORS}: {direction} rows of {list(levels)} incomplete")
    return rows["rms_error"].astype(float).tolist()


@quoted("tl_lumbar_fe_rms_range", f"{_TL_ERRORS}: rms_error, L1-L2..L4-L5 flexion_extension, min-max")
def _tl_lumbar(tree):
    return range_text(_tl_rms(tree, LUMBAR_WITH_LIGAMENTS, "flexion_extension"), "°", 1)


@quoted("tl_l5s1_fe_rms", f"{_TL_ERRORS}: rms_error, L5-S1 flexion_extension")
def _tl_l5s1(tree):
    return with_unit(_tl_rms(tree, ("L5-S1",), "flexion_extension")[0], "°", 1)


def _rear_impact_cases(tree) -> tuple[str, str]:
    """The first configured rear impact without muscles and its passive-muscle twin."""
    cases = [c for c in tree.glob_cases("rear_impact_whole_spine_*g")]
    if not cases:
        raise Unavailable("no results/cases/rear_impact_whole_spine_<peak>g in this run")
    return cases[0], f"{cases[0]}_passive"


@quoted("rear_pulse", "results/cases/rear_impact_whole_spine_<peak>g: the peak of the first rear-impact case")
def _rear_pulse(tree):
    case, _ = _rear_impact_cases(tree)
    return case.removeprefix("rear_impact_whole_spine_").replace("g", " g")


@quoted("rear_disc_flexion_L4L5", "results/cases/rear_impact_whole_spine_<peak>g/model.yaml: disc.L4-L5.k_flexion")
def _rear_k_l4l5(tree):
    return with_unit(tree.resolved_parameter(_rear_impact_cases(tree)[0], "disc.L4-L5.k_flexion"), "N m/rad", 1)


@quoted("rear_disc_flexion_T5T6", "results/cases/rear_impact_whole_spine_<peak>g/model.yaml: disc.T5-T6.k_flexion")
def _rear_k_t5t6(tree):
    return with_unit(tree.resolved_parameter(_rear_impact_cases(tree)[0], "disc.T5-T6.k_flexion"), "N m/rad", 1)


@quoted("tl_facet_gap", "results/cases/rear_impact_whole_spine_<peak>g/model.yaml: facet.thoracolumbar.gap")
def _tl_gap(tree):
    return with_unit(tree.resolved_parameter(_rear_impact_cases(tree)[0], "facet.thoracolumbar.gap") * 1e3, "mm", 2)


@quoted("rear_t1t2_extension", "results/cases/rear_impact_whole_spine_<peak>g/metrics.csv: max_extension_T1-T2_deg")
def _rear_t1t2(tree):
    return with_unit(tree.metric(_rear_impact_cases(tree)[0], "max_extension_T1-T2_deg"), "°")


@quoted("rear_thoracic_extension_range",
        "results/cases/rear_impact_whole_spine_<peak>g/metrics.csv: max_extension_<T2-T3..T11-T12>_deg, min-max")
def _rear_thoracic(tree):
    case = _rear_impact_cases(tree)[0]
    return range_text([tree.metric(case, f"max_extension_{level}_deg") for level in THORACIC[1:]], "°")


def _rear_rotation(metric: str, passive: bool, decimals: int) -> Callable[[ResultsTree], str]:
    """A signed peak rotation of the rear impact without (or with passive) trunk muscles."""
    def text(tree):
        case = _rear_impact_cases(tree)[1 if passive else 0]
        return with_unit(tree.metric(case, metric), "°", decimals)
    return text


for _key, _metric, _passive, _decimals in (
        ("rear_t1_rotation", "min_t1_rotation_deg", False, 0),
        ("rear_head_rotation_t1", "min_head_rotation_t1_deg", False, 0),
        ("rear_t1_rotation_precise", "min_t1_rotation_deg", False, 1),
        ("rear_t1_rotation_passive", "min_t1_rotation_deg", True, 1),
        ("rear_head_rotation_t1_precise", "min_head_rotation_t1_deg", False, 1),
        ("rear_head_rotation_t1_passive", "min_head_rotation_t1_deg", True, 1)):
    quoted(_key, f"results/cases/rear_impact_whole_spine_<peak>g{'_passive' if _passive else ''}/metrics.csv: "
                 f"{_metric}")(_rear_rotation(_metric, _passive, _decimals))


def _rear_parameter(name: str, scale: float, unit: str, decimals: int) -> Callable[[ResultsTree], str]:
    """A resolved parameter of the rear-impact model (overridable: read from the case's model.yaml)."""
    def text(tree):
        return with_unit(tree.resolved_parameter(_rear_impact_cases(tree)[0], name) * scale, unit, decimals)
    return text


for _key, _name, _scale, _unit, _decimals in (
        ("rib_cage_factor", "thoracic.rib_cage_factor", 1.0, "×", 1),):
    quoted(_key, f"results/cases/rear_impact_whole_spine_<peak>g/model.yaml: {_name}")(
        _rear_parameter(_name, _scale, _unit, _decimals))


def _rest_t1_x_mm(tree, case: str) -> float:
    poses = tree.result_csv("cases", case, "poses.csv", required=("time_ms", "body", "x_m"))
    rows = poses[(poses["body"] == "T1") & (poses["time_ms"] == poses["time_ms"].min())]
    if rows.empty:
        raise NumberInputError(f"results/cases/{case}/poses.csv: no T1 pose at the first time")
    return float(rows["x_m"].iloc[0]) * 1e3


@quoted("rear_rest_t1_shift",
        "results/cases/rear_impact_whole_spine_<peak>g{,_passive}/poses.csv: T1 x_m at t = 0, passive minus none")
def _rear_t1_shift(tree):
    none, passive = _rear_impact_cases(tree)
    shift = _rest_t1_x_mm(tree, passive) - _rest_t1_x_mm(tree, none)
    return f"{with_unit(abs(shift), 'mm', 1)} {'further back' if shift < 0 else 'further forward'}"


# --- injury criteria (injury.md) ---------------------------------------------------------------
_INJURY = "results/tables/injury_summary.csv"


def _injury_row(tree, case: str, criterion: str) -> pd.Series:
    frame = tree.result_csv("tables", "injury_summary.csv", required=("case", "criterion", "value", "time_ms"))
    rows = frame[(frame["case"] == case) & (frame["criterion"] == criterion)]
    if rows.empty:
        raise Unavailable(f"{_INJURY} has no row {case!r} / {criterion!r}")
    return rows.iloc[0]


def _injury_value(case: str, criterion: str, unit: str, decimals: int) -> Callable[[ResultsTree], str]:
    def text(tree):
        row = _injury_row(tree, case, criterion)
        return f"{with_unit(float(row['value']), unit, decimals)} at {with_unit(float(row['time_ms']), 'ms', 1)}"
    return text


for _key, _criterion in (("inj_w85_nic_cg", "NIC_max"), ("inj_w85_nic_oc", "NIC_OC_max"),
                         ("inj_w85_nic_oc_pulse", "NIC_OC_pulse_max")):
    quoted(_key, f"{_INJURY}: {_W85} {_criterion}")(_injury_value(_W85, _criterion, "m²/s²", 1))


@quoted("inj_w85_nkm", f"{_INJURY}: {_W85} Nkm_max and the largest of Nfa, Nfp, Nea, Nep")
def _inj_w85_nkm(tree):
    row = _injury_row(tree, _W85, "Nkm_max")
    combination = max(("Nfa", "Nfp", "Nea", "Nep"), key=lambda c: float(_injury_row(tree, _W85, c)["value"]))
    return f"{number_text(float(row['value']), 2)} ({combination}) at {with_unit(float(row['time_ms']), 'ms', 1)}"


@quoted("inj_w85_my_min", f"{_INJURY}: {_W85} upper_neck_My_min")
def _inj_w85_my(tree):
    return _injury_value(_W85, "upper_neck_My_min", "N m", 1)(tree)


@quoted("inj_late_oc_cases", f"{_INJURY}: whiplash cases whose NIC_OC_max lies after the T1 pulse (NIC_OC_pulse_max lower)")
def _inj_late_oc(tree):
    frame = tree.result_csv("tables", "injury_summary.csv", required=("case", "group", "criterion", "value"))
    rows = frame[frame["group"] == "whiplash"].pivot_table(index="case", columns="criterion", values="value")
    if rows.empty or not {"NIC_OC_max", "NIC_OC_pulse_max"} <= set(rows.columns):
        raise NoSuchRun(f"{_INJURY} has no whiplash NIC_OC_max / NIC_OC_pulse_max rows")
    late = int((rows["NIC_OC_max"] > rows["NIC_OC_pulse_max"] * (1 + 1e-9)).sum())
    return f"{late} of {len(rows)}"


@quoted("inj_oc_offset", "spine_model/model/data/joints.csv (C0-C1) minus spine_model/model/data/bodies.csv (C0 CG)")
def _inj_oc_offset(tree):
    joints = tree.data_csv("joints.csv", required=("level", "x_m", "z_m"))
    bodies = tree.data_csv("bodies.csv", required=("body", "cg_x_m", "cg_z_m"))
    joint, head = joints[joints["level"] == "C0-C1"], bodies[bodies["body"] == "C0"]
    if len(joint) != 1 or len(head) != 1:
        raise Unavailable("no single C0-C1 joint / C0 body row in the data tables")
    dx = (float(joint["x_m"].iloc[0]) - float(head["cg_x_m"].iloc[0])) * 1e3
    dz = (float(joint["z_m"].iloc[0]) - float(head["cg_z_m"].iloc[0])) * 1e3
    return (f"{with_unit(abs(dx), 'mm', 1)} {'behind' if dx < 0 else 'in front of'} and "
            f"{with_unit(abs(dz), 'mm', 1)} {'below' if dz < 0 else 'above'}")


# --- uncertainty bands (uncertainty.md): results/uncertainty/<case>/ ----------------------------
_UNC_CASES = {"w85": paper_case(), "nbdl": "nbdl15g_frontal_mean_nomuscles"}
_UNC_CORES = 2  # the cores of the machine the sweep time is extrapolated to (the development machine)


def _unc_design(tree) -> dict:
    path = tree.root / "uncertainty" / "design.yaml"
    if not path.is_file():
        raise Unavailable("results/uncertainty/design.yaml not in this run")
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise NumberInputError(f"{path}: invalid YAML ({exc})") from exc


def _unc_table(tree, which: str, name: str, required=()) -> pd.DataFrame:
    return tree.result_csv("uncertainty", _UNC_CASES[which], f"{name}.csv", required=required)


@quoted("unc_band", "spine_model.studies.uncertainty.PERCENTILES: the percentiles of the bands")
def _unc_band(tree):
    from spine_model.studies.uncertainty import PERCENTILES
    return f"{number_text(PERCENTILES[0])}{EN_DASH}{number_text(PERCENTILES[-1])} %"


@quoted("unc_design", "results/uncertainty/design.yaml: method, samples, runs, variables")
def _unc_design_text(tree):
    design = _unc_design(tree)
    method = {"lhs": "a Latin hypercube", "sobol": "Saltelli's Sobol scheme"}.get(design["method"], design["method"])
    return (f"{method} of {design['runs']} runs per case (base sample size {design['samples']}, "
            f"seed {design['seed']}) over {len(design['variables'])} variables")


def _unc_failures(which: str) -> Callable[[ResultsTree], str]:
    def text(tree):
        row = _unc_table(tree, which, "summary", ("failed", "runs", "failure_fraction")).iloc[0]
        return f"{int(row['failed'])} of {int(row['runs'])} ({with_unit(100.0 * row['failure_fraction'], '%', 1)})"
    return text


def _unc_top(which: str) -> Callable[[ResultsTree], str]:
    def text(tree):
        ranking = _unc_table(tree, which, "ranking", ("parameter", "mean_index", "index"))
        ranking = ranking[ranking["mean_index"].notna()]
        if ranking.empty:
            raise Unavailable(f"results/uncertainty/{_UNC_CASES[which]}/ranking.csv: no indices (too few samples)")
        top = ranking.head(3)
        return list_text([f"`{r.parameter}` (mean {r.index} {number_text(r.mean_index, 2)})"
                          for r in top.itertuples()])
    return text


_UNC_UNITS = {"deg": "°", "-": "", "m^2/s^2": "m²/s²", "N m": "N m", "Nm": "N m"}


def _unc_sig(value: float, digits: int = 3) -> str:
    """``value`` to ``digits`` significant figures (a typographic minus)."""
    value = float(value)
    decimals = 0 if value == 0 else max(0, digits - 1 - math.floor(math.log10(abs(value))))
    return number_text(value, decimals)


def _unc_span(low: float, high: float, unit: str) -> str:
    """``96–114°``, ``−304 to −38 N m`` (a negative end: "to"), ``2.13–10.2`` (no unit)."""
    unit = _UNC_UNITS.get(unit, unit)
    joiner = " to " if min(low, high) < 0 else EN_DASH
    span = f"{_unc_sig(low)}{joiner}{_unc_sig(high)}"
    return span + (unit if unit in ("°", "%", "") else f" {unit}")


def _unc_widest(which: str) -> Callable[[ResultsTree], str]:
    """The three key outputs (spine_model.studies.uncertainty.KEY_OUTPUTS) with the widest band relative to
    their median (small loads, such as a flexion moment of a fraction of a newton metre in an
    extension case, would otherwise lead the list with large relative widths)."""
    from spine_model.studies.uncertainty import KEY_OUTPUTS

    def text(tree):
        bands = _unc_table(tree, which, "bands", ("output", "unit", "group", "p05", "p50", "p95", "relative_width"))
        bands = bands[bands["output"].isin(KEY_OUTPUTS) & bands["relative_width"].notna()
                      & (bands["p50"].abs() > 0)]
        if bands.empty:
            raise Unavailable(f"results/uncertainty/{_UNC_CASES[which]}/bands.csv: no bands")
        top = bands.sort_values("relative_width", ascending=False).head(3)
        return list_text([f"`{r.output}` ({_unc_span(r.p05, r.p95, r.unit)}, "
                          f"{with_unit(100.0 * r.relative_width, '%', 0)} of the median)" for r in top.itertuples()])
    return text


def _unc_band_of(which: str, output: str) -> Callable[[ResultsTree], str]:
    def text(tree):
        bands = _unc_table(tree, which, "bands", ("output", "unit", "nominal", "p05", "p95"))
        rows = bands[bands["output"] == output]
        if rows.empty:
            raise Unavailable(f"results/uncertainty/{_UNC_CASES[which]}/bands.csv has no output {output}")
        r = rows.iloc[0]
        unit = _UNC_UNITS.get(r["unit"], r["unit"])
        nominal = _unc_sig(r["nominal"]) + (unit if unit in ("°", "%", "") else f" {unit}")
        return f"{_unc_span(r['p05'], r['p95'], r['unit'])} (nominal {nominal})"
    return text


@quoted("unc_w85_seconds", f"results/uncertainty/{_UNC_CASES['w85']}/summary.csv: seconds_per_sample")
def _unc_w85_seconds(tree):
    return with_unit(_unc_table(tree, "w85", "summary", ("seconds_per_sample",)).iloc[0]["seconds_per_sample"], "s", 1)


def _unc_cpu_seconds(tree, which: str) -> float:
    """CPU seconds per sample of a case's sweep: the cpu_time of its batch jobs (Snakemake's
    benchmark files results/benchmarks/uncertainty_<case>_<batch>.tsv) over the runs, nominal included."""
    case = _UNC_CASES[which]
    files = sorted((tree.root / "benchmarks").glob(f"uncertainty_{case}_[0-9]*.tsv"))
    if not files:
        raise Unavailable(f"results/benchmarks/uncertainty_{case}_*.tsv not in this run")
    cpu = 0.0
    for path in files:
        try:
            cpu += float(pd.read_csv(path, sep="\t")["cpu_time"].iloc[0])
        except Exception as exc:  # noqa: BLE001 - re-raised with the file name
            raise NumberInputError(f"{path}: cannot read cpu_time ({exc})") from exc
    runs = len(_unc_table(tree, which, "outputs", ("sample",)))
    return cpu / runs


@quoted("unc_w85_cpu_seconds", f"results/benchmarks/uncertainty_{_UNC_CASES['w85']}_*.tsv: cpu_time / runs")
def _unc_w85_cpu_seconds(tree):
    return with_unit(_unc_cpu_seconds(tree, "w85"), "s", 1)


@quoted("unc_w85_1000", f"results/benchmarks/uncertainty_{_UNC_CASES['w85']}_*.tsv: cpu_time / runs x 1000 / "
                        f"{_UNC_CORES} cores")
def _unc_w85_1000(tree):
    return with_unit(_unc_1000_minutes(tree), "min", 0)


def _unc_1000_minutes(tree) -> float:
    return 1000.0 * _unc_cpu_seconds(tree, "w85") / _UNC_CORES / 60.0


_UNC_TARGET_MIN = 10.0  # issue 16: a 1000-sample cervical sweep in at most 10 min on the 2-core machine


@quoted("unc_w85_speed_target", f"results/benchmarks/uncertainty_{_UNC_CASES['w85']}_*.tsv against the "
                                f"{_UNC_TARGET_MIN:g} min target of issue 16")
def _unc_w85_speed_target(tree):
    within = _unc_1000_minutes(tree) <= _UNC_TARGET_MIN
    return ("within the speed target of ten minutes" if within
            else "longer than the speed target of ten minutes: this model version does not meet it")


for _which in _UNC_CASES:
    _case_csv = f"results/uncertainty/{_UNC_CASES[_which]}"
    quoted(f"unc_{_which}_failures", f"{_case_csv}/summary.csv: failed, runs")(_unc_failures(_which))
    quoted(f"unc_{_which}_top3", f"{_case_csv}/ranking.csv: the three highest mean indices")(_unc_top(_which))
    quoted(f"unc_{_which}_widest", f"{_case_csv}/bands.csv: the three largest (p95 - p05) / |p50| of the key "
                                   "outputs")(
        _unc_widest(_which))
quoted("unc_w85_head_extension", f"results/uncertainty/{_UNC_CASES['w85']}/bands.csv: peak_head_extension_deg")(
    _unc_band_of("w85", "peak_head_extension_deg"))
quoted("unc_w85_nic", f"results/uncertainty/{_UNC_CASES['w85']}/bands.csv: NIC_max")(
    _unc_band_of("w85", "NIC_max"))
quoted("unc_w85_nkm", f"results/uncertainty/{_UNC_CASES['w85']}/bands.csv: Nkm_max")(
    _unc_band_of("w85", "Nkm_max"))
quoted("unc_nbdl_head_flexion", f"results/uncertainty/{_UNC_CASES['nbdl']}/bands.csv: peak_head_flexion_deg")(
    _unc_band_of("nbdl", "peak_head_flexion_deg"))


# ---------------------------------------------------------------------------------------------
# Entry points
# ---------------------------------------------------------------------------------------------
def quoted_numbers(results_dir, config: Mapping | None = None, data_dir=None) -> dict[str, QuotedNumber]:
    """Every quoted number of the report, from the results folder ``results_dir`` (and the run's
    ``config`` for the configured inputs the text restates). Unavailable inputs give ``n/a``."""
    tree = ResultsTree(results_dir, config, data_dir)
    out = {}
    for key, (source, fn) in NUMBERS.items():
        try:
            out[key] = QuotedNumber(key, fn(tree), source, True)
        except Unavailable as why:
            out[key] = QuotedNumber(key, NOT_AVAILABLE, f"{source} ({why})", False)
    return out


def substitutions(numbers: Mapping[str, QuotedNumber]) -> dict[str, str]:
    """The ``myst_substitutions`` mapping: key -> text."""
    return {key: n.text for key, n in numbers.items()}


def substitutions_yaml(numbers: Mapping[str, QuotedNumber]) -> str:
    header = ("# Generated by workflow/scripts/render_report_inputs.py (spine_model.report.numbers) from the\n"
              "# results of this run; read by spine_model/report/book_numbers.py. Do not edit.\n")
    return header + yaml.safe_dump(substitutions(numbers), allow_unicode=True, sort_keys=True)


def numbers_table(numbers: Mapping[str, QuotedNumber]) -> pd.DataFrame:
    """One row per quoted number: the substitution key, its text and its source."""
    return pd.DataFrame([{"key": n.key, "text": n.text, "source": n.source} for n in numbers.values()],
                        columns=["key", "text", "source"])


SUBSTITUTION_RE = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")


def substitute(markdown: str, texts: Mapping[str, str]) -> str:
    """``markdown`` with every ``{{key}}`` replaced by its text (what MyST does when it renders the
    page); an unknown key raises KeyError naming it."""
    def replace(match):
        key = match.group(1)
        if key not in texts:
            raise KeyError(f"substitution {{{{{key}}}}} has no generated number")
        return texts[key]
    return SUBSTITUTION_RE.sub(replace, markdown)
