"""Uncertainty bands and global sensitivity of a case to the parameters nobody has measured.

The sampled parameters, their ranges and sources are ``data/uncertainty_ranges.csv`` (one row per
sampled variable; :func:`read_ranges` validates it against the parameter tables). A variable sets
one parameter or a group of parameters (``parameters`` column, separated by ``;``): ``kind`` value
(the sampled number is the parameter value, in its unit) or factor (the sampled number multiplies
the nominal value of each parameter of the group, e.g. the calibrated facet gaps of every level).
``distribution`` uniform or loguniform (uniform in the logarithm) between ``low`` and ``high``.

The steps (each a Snakemake rule, ``workflow/rules/uncertainty.smk``, and usable without it):

1. :func:`write_design`: the sample matrix (SALib): Latin hypercube (``method: lhs``, N runs) or
   Saltelli's scheme for Sobol indices (``method: sobol``, N (D + 2) runs, D variables), plus the
   nominal model as sample 0; ``samples.csv`` and ``design.yaml``.
2. :func:`run_batch`: one batch of samples of one case (self-contained: reads the sample file and
   the run's calibration, writes its own result). A sample that fails is recorded with its status
   and message, never dropped.
3. :func:`aggregate`: per case, 5-95 % bands over time (head rotation, head x and z), bands of the
   scalar outputs (per-level peak rotations, disc forces of Table 1, section loads, injury
   criteria), sensitivity indices (Sobol S1 and ST from the Saltelli design, or the first-order
   index by RBD-FAST from the Latin hypercube) and the failure count.
"""
from __future__ import annotations

import math
import re
import time
import traceback
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd
import yaml

from spine_model.cases.config import ConfigError
from spine_model import REPO
from spine_model.io import atomic_write_csv, atomic_write_text
from spine_model.logs import LoudWarning
from spine_model.model.parameters import DATA_DIR, ResolvedModel, _unknown_message, resolve_model

RANGES_FILE = DATA_DIR / "uncertainty_ranges.csv"
RANGE_COLUMNS = ["name", "parameters", "kind", "low", "high", "distribution", "source"]
KINDS = ("value", "factor")
DISTRIBUTIONS = ("uniform", "loguniform")
METHODS = ("lhs", "sobol")
FAMILIES = ("whiplash", "nbdl_frontal")
"""Case families a sweep can run (cases with a time series of the cervical model)."""
PERCENTILES = (5.0, 50.0, 95.0)
CHANNELS = ("head_rotation_deg", "head_x_mm", "head_z_mm")
"""Time-series channels with bands (head rotation from its value at t = 0, head CG relative to T1)."""
DESIGN_CONFIG_KEYS = ("model_overrides", "uncertainty")
"""The config keys the design and aggregation read (their ``params:`` slice)."""
_EXCITATION_KEYS = ("muscles.baseline", "muscles.latency_ms", "muscles.rise_time_ms", "muscles.level")
_FAMILY_KEYS = {"whiplash": ("solver", "whiplash.end_time_ms", "whiplash.gravity"),
                "nbdl_frontal": ("solver", "nbdl.end_time_ms", "nbdl.gravity", "nbdl.postural_hold", "nbdl.input_cfc")}


def config_keys(case) -> tuple[str, ...]:
    """The config keys a batch of ``case`` reads (its rule's ``params:`` slice): a change of any
    other key does not rerun it (muscle excitation and controller only for the muscle states)."""
    from spine_model.cases.registry import as_case
    case = as_case(case)
    keys = DESIGN_CONFIG_KEYS + _FAMILY_KEYS[case.family]
    if case.muscles in ("passive", "active"):
        keys += _EXCITATION_KEYS
    if case.muscles == "controlled" or (case.family == "nbdl_frontal" and case.muscles != "none"):
        keys += ("nbdl.controller",)
    return keys
KEY_OUTPUTS = ("peak_head_extension_deg", "peak_head_flexion_deg", "min_head_x_mm", "min_head_z_mm", "NIC_max", "Nkm_max",
               "upper_neck_Fx_min", "upper_neck_Fz_max", "upper_neck_My_min", "max_disc_tension_C2-C3_N",
               "max_disc_tension_C6-C7_N")
"""Outputs whose indices rank the assumptions (ranking.csv: the mean index over those present)."""
NBDL_REFERENCE = "reference_data/nbdl{series}_frontal"
RBD_SAMPLES_PER_HARMONIC = 8
"""RBD-FAST: at least this many successful samples per harmonic (M = min(10, N / 8)); fewer than 8
samples give no first-order indices (the table says so)."""


class UncertaintyError(ValueError):
    """A range table, sample file or batch result is invalid; the message names file, row and field."""


# ---------------------------------------------------------------------------------------------
# Ranges
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class UncertainVariable:
    name: str
    parameters: tuple[str, ...]
    kind: str
    low: float
    high: float
    distribution: str
    source: str

    def value(self, unit: float) -> float:
        """The variable at the unit-interval coordinate ``unit`` (0 = low, 1 = high)."""
        if self.distribution == "loguniform":
            return float(self.low * (self.high / self.low) ** unit)
        return float(self.low + unit * (self.high - self.low))

    def overrides(self, sampled: float, model: ResolvedModel) -> dict[str, float]:
        """The parameter overrides of one sampled value (factor: times the nominal of ``model``)."""
        if self.kind == "value":
            return {p: float(sampled) for p in self.parameters}
        return {p: float(sampled) * model.value(p) for p in self.parameters}


def read_ranges(path: Path = RANGES_FILE, model: ResolvedModel | None = None) -> list[UncertainVariable]:
    """The sampled variables of a range table, checked against the parameters of ``model`` (default:
    the packaged tables): known names, low < high, a source, a known kind and distribution, every
    sampled value within each parameter's allowed [min, max], no parameter in two rows."""
    path = Path(path)
    try:
        table = pd.read_csv(path, comment="#", dtype={"name": str, "parameters": str, "source": str})
    except FileNotFoundError:
        raise UncertaintyError(f"{path}: range table not found") from None
    missing = [c for c in RANGE_COLUMNS if c not in table.columns]
    if missing:
        raise UncertaintyError(f"{path}: missing columns {missing}; expected {RANGE_COLUMNS}")
    model = resolve_model() if model is None else model
    variables, owner = [], {}
    for index, row in table.iterrows():
        origin = f"{path}, data row {index + 1} ('{row['name']}')"
        name = str(row["name"]).strip()
        group = row["parameters"] if isinstance(row["parameters"], str) and row["parameters"].strip() else name
        parameters = tuple(p.strip() for p in group.split(";") if p.strip())
        for field, allowed in (("kind", KINDS), ("distribution", DISTRIBUTIONS)):
            if row[field] not in allowed:
                raise UncertaintyError(f"{origin}: field '{field}' = {row[field]!r} is not one of {list(allowed)}")
        if not isinstance(row["source"], str) or not row["source"].strip():
            raise UncertaintyError(f"{origin}: field 'source': every range needs a source (or a stated choice)")
        try:
            low, high = float(row["low"]), float(row["high"])
        except (TypeError, ValueError):
            raise UncertaintyError(f"{origin}: fields 'low' and 'high' must be numbers") from None
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise UncertaintyError(f"{origin}: expected finite low < high, got low = {low}, high = {high}")
        if row["distribution"] == "loguniform" and low <= 0:
            raise UncertaintyError(f"{origin}: a loguniform range needs low > 0, got {low}")
        if any(v.name == name for v in variables):
            raise UncertaintyError(f"{origin}: field 'name': duplicate variable name")
        for parameter in parameters:
            if parameter not in model.parameters:
                raise UncertaintyError(f"{origin}: field 'parameters': {_unknown_message(parameter, model.parameters)}")
            if parameter in owner:
                raise UncertaintyError(f"{origin}: parameter '{parameter}' is already sampled by '{owner[parameter]}'")
            owner[parameter] = name
            spec = model.parameters[parameter]
            nominal = spec.value
            ends = (low, high) if row["kind"] == "value" else (low * nominal, high * nominal)
            if min(ends) < spec.min or max(ends) > spec.max:
                raise UncertaintyError(
                    f"{origin}: the range of '{parameter}' ({min(ends):.6g} ... {max(ends):.6g} {spec.unit}) is "
                    f"outside its allowed range [{spec.min:g}, {spec.max:g}] {spec.unit} (parameter table)")
        variables.append(UncertainVariable(name, parameters, str(row["kind"]), low, high, str(row["distribution"]),
                                           row["source"].strip()))
    if not variables:
        raise UncertaintyError(f"{path}: no variables")
    return variables


def derived_ranges(root: Path = REPO) -> dict[str, tuple[float, float]]:
    """The ranges of ``uncertainty_ranges.csv`` that come from data (low, high), recomputed from the
    reference data under ``root`` (a test checks the table against them):

    - ``disc.k_axial``: smallest and largest axial compression stiffness of the 11 thoracic FSUs of
      Panjabi et al. 1976 (1000 N over the flexibility in mm per 1000 N), the data its nominal
      value (T1-T2) is a proxy from;
    - ``ligament.<type>.stiffness``: the law stiffness x (1 -/+ CV), CV the median of SD / mean of
      the Mattucci & Cronin 2015 force corridor between the toe and failure elongations of the law;
    - ``articulation.O-C2.y.stiffness_scale``: the scale that moves the O-C2 rotation at the largest
      moment (3.5 N m) by -/+ 1 SD of Nightingale et al. 2007: 1 / (1 + CV) ... 1 / (1 - CV), CV the
      mean of SD / |mean| in flexion and extension."""
    root = Path(root)
    out = {}
    axial = pd.read_csv(root / "reference_data/panjabi1976_thoracic_axial/axial_flexibility.csv")
    stiffness = 1.0e6 / axial.loc[axial["load"] == "compression", "flexibility_mm_per_1000N"].to_numpy(float)
    out["disc.k_axial"] = (float(stiffness.min()), float(stiffness.max()))
    corridors = pd.read_csv(root / "reference_data/mattucci2015_ligaments/corridors.csv")
    laws = pd.read_csv(root / "reference_data/mattucci2015_ligaments/ligament_laws.csv")
    for data_name, model_name in (("ALL", "ALL"), ("PLL", "PLL"), ("LF", "LF"), ("ISL", "ISL"), ("CL", "JC")):
        law = laws[laws["ligament"] == data_name].iloc[0]
        corridor = corridors[(corridors["ligament"] == data_name)
                             & (corridors["displacement_mm"] >= law["toe_elongation_mm"])
                             & (corridors["displacement_mm"] <= law["failure_elongation_mm"])]
        cv = float(np.median(corridor["force_sd_N"] / corridor["force_mean_N"]))
        k = float(law["stiffness_N_per_mm"]) * 1e3
        out[f"ligament.{model_name}.stiffness"] = (k * (1.0 - cv), k * (1.0 + cv))
    nightingale = pd.read_csv(root / "reference_data/nightingale2007_cervical_flexibility/flexibility.csv")
    oc2 = nightingale[nightingale["segment"] == "O-C2"]
    cvs = []
    for direction, group in oc2.groupby("direction"):
        last = group.loc[group["moment_Nm"].abs().idxmax()]
        cvs.append(float(last["sd_deg"]) / abs(float(last["mean_rotation_deg"])))
    cv = float(np.mean(cvs))
    out["articulation.O-C2.y.stiffness_scale"] = (1.0 / (1.0 + cv), 1.0 / (1.0 - cv))
    return out


# ---------------------------------------------------------------------------------------------
# Design
# ---------------------------------------------------------------------------------------------
def design_size(method: str, samples: int, variables: int) -> int:
    """Model runs of a design (without the nominal run): lhs N, sobol N (D + 2)."""
    if method == "lhs":
        return int(samples)
    if method == "sobol":
        return int(samples) * (variables + 2)
    raise ConfigError(f"config key 'uncertainty.method': '{method}' is not one of {list(METHODS)}")


def batch_count(method: str, samples: int, variables: int, batch_size: int) -> int:
    """Batches of a sweep: the design runs plus the nominal run (sample 0), ``batch_size`` each."""
    return math.ceil((design_size(method, samples, variables) + 1) / int(batch_size))


def _problem(variables: list[UncertainVariable]) -> dict:
    return {"num_vars": len(variables), "names": [v.name for v in variables], "bounds": [[0.0, 1.0]] * len(variables)}


def unit_samples(method: str, samples: int, variables: list[UncertainVariable], seed: int) -> np.ndarray:
    """The design on the unit hypercube [runs, D] (SALib)."""
    problem = _problem(variables)
    if method == "lhs":
        from SALib.sample import latin
        return latin.sample(problem, int(samples), seed=int(seed))
    if method == "sobol":
        import warnings
        from SALib.sample import sobol
        with warnings.catch_warnings():  # SALib warns when N is not a power of 2: said in design.yaml
            warnings.simplefilter("ignore")
            return sobol.sample(problem, int(samples), calc_second_order=False, scramble=True, seed=int(seed))
    raise ConfigError(f"config key 'uncertainty.method': '{method}' is not one of {list(METHODS)}")


def sample_table(settings: Mapping, variables: list[UncertainVariable]) -> pd.DataFrame:
    """The sample file: sample 0 the nominal model (role 'nominal', every value NaN = not set), then
    the design rows (role 'design'); one column per variable, the sampled value (value or factor)."""
    units = unit_samples(settings["method"], settings["samples"], variables, settings["seed"])
    values = np.array([[v.value(u) for v, u in zip(variables, row)] for row in units])
    table = pd.DataFrame(values, columns=[v.name for v in variables])
    table.insert(0, "role", "design")
    nominal = pd.DataFrame([{"role": "nominal", **{v.name: np.nan for v in variables}}])
    table = pd.concat([nominal, table], ignore_index=True)
    table.insert(0, "sample", np.arange(len(table)))
    return table


def write_design(config: Mapping, out_dir: Path, calibrated: Path | None = None,
                 articulation_nodes: Path | None = None, ranges: Path | None = None) -> pd.DataFrame:
    """``samples.csv`` and ``design.yaml`` of the config's ``uncertainty`` section in ``out_dir``."""
    settings = config["uncertainty"]
    model = resolve_model(config.get("model_overrides", {}), calibrated=calibrated,
                          articulation_nodes=articulation_nodes)
    ranges = ranges_path(config) if ranges is None else Path(ranges)
    variables = read_ranges(ranges, model)
    table = sample_table(settings, variables)
    out_dir = Path(out_dir)
    runs = design_size(settings["method"], settings["samples"], len(variables))
    design = {"method": settings["method"], "samples": int(settings["samples"]), "seed": int(settings["seed"]),
              "runs": runs, "nominal_sample": 0, "batch_size": int(settings["batch_size"]),
              "power_of_two": bool(settings["samples"] & (settings["samples"] - 1) == 0),
              "ranges": str(ranges.relative_to(REPO)) if ranges.is_relative_to(REPO) else str(ranges),
              "variables": [{"name": v.name, "parameters": list(v.parameters), "kind": v.kind, "low": v.low,
                             "high": v.high, "distribution": v.distribution, "source": v.source} for v in variables]}
    atomic_write_csv(out_dir / "samples.csv", table, float_format="%.9g")
    atomic_write_text(out_dir / "design.yaml", yaml.safe_dump(design, sort_keys=False, width=120))
    return table


def ranges_path(config: Mapping) -> Path:
    path = Path(config["uncertainty"]["ranges"])
    return path if path.is_absolute() else REPO / path


#: a triangular-pulse whiplash case: it exists only when its peak is in ``whiplash.peaks_g``
PULSE_CASE = re.compile(r"^whiplash_\d+(\.\d+)?g_(none|passive|active|controlled)$")


def check_cases(config: Mapping, registry) -> list:
    """The registry cases of ``uncertainty.cases`` (a ConfigError names the key and the bad entry).

    A triangular-pulse whiplash case whose peak this run does not configure (e.g. the default
    ``whiplash_8.5g_none`` when ``whiplash.peaks_g`` is ``[3.0]``) is skipped with a loud warning,
    as the paper's 8.5 g comparisons are: changing the pulses must not break the sweep's default."""
    cases = []
    for index, name in enumerate(config["uncertainty"]["cases"]):
        try:
            case = registry[name]
        except KeyError:
            if PULSE_CASE.match(name):
                warnings.warn(LoudWarning(
                    f"config key 'uncertainty.cases.{index}': '{name}' is not in this run's whiplash.peaks_g "
                    f"({config['whiplash']['peaks_g']}): the sweep skips it"), stacklevel=2)
                continue
            known = [c.name for f in FAMILIES for c in registry.family(f)]
            raise ConfigError(f"config key 'uncertainty.cases.{index}': '{name}' is not a case of this run; "
                              f"cases a sweep can run: {known}") from None
        if case.family not in FAMILIES:
            raise ConfigError(f"config key 'uncertainty.cases.{index}': case '{name}' is of family "
                              f"'{case.family}'; a sweep runs the families {list(FAMILIES)}")
        cases.append(case)
    return cases


# ---------------------------------------------------------------------------------------------
# Running samples
# ---------------------------------------------------------------------------------------------
def simulate_case(config: Mapping, case, model: ResolvedModel, root: Path = REPO) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run one case of the registry (dict or Case) with ``model``; returns (time series, metrics):
    the case's own metrics plus (NBDL) the whiplash peak metrics of its series (per-level peaks,
    disc and section loads) whose names the case's metrics do not already use."""
    from spine_model import G_STANDARD
    from spine_model.loading import nbdl
    from spine_model.cases import writer as pipeline
    from spine_model.cases.registry import as_case
    from spine_model.cases.volunteer import run_nbdl_frontal
    from spine_model.cases.whiplash import run_whiplash, whiplash_metrics
    case = as_case(case)
    if case.family == "whiplash":
        pulse = pipeline.pulse_of(case.pulse, Path(root) / case.pulse.file if case.pulse.file else None,
                                  config["whiplash"]["end_time_ms"])
        settings = pipeline.solver_settings(config)
        gravity = G_STANDARD if config["whiplash"]["gravity"] else 0.0
        if case.muscles == "none":
            series, metrics, _ = run_whiplash(model, pulse, settings, gravity=gravity, case=case.name)
        else:
            from spine_model.cases.whiplash import run_whiplash_muscles
            controller = pipeline.controller_for(config) if case.muscles == "controlled" else None
            series, metrics, _ = run_whiplash_muscles(model, pulse, settings, case.muscles,
                                                      pipeline.excitation_for(config), gravity=gravity,
                                                      case=case.name, controller=controller)
        return series, metrics
    if case.family == "nbdl_frontal":
        settings_nbdl = config["nbdl"]
        _, t1 = nbdl.read_nbdl(Path(root) / NBDL_REFERENCE.format(series=case.series))
        motion = nbdl.t1_motion(nbdl.subject_rows(t1, case.variant), case.variant, cfc=settings_nbdl["input_cfc"])
        settings = pipeline.solver_settings(config, settings_nbdl["end_time_ms"])
        controller = pipeline.controller_for(config) if case.muscles != "none" else None
        series, metrics, _ = run_nbdl_frontal(model, motion, settings,
                                              gravity=G_STANDARD if settings_nbdl["gravity"] else 0.0,
                                              case=case.name, postural_hold=settings_nbdl["postural_hold"],
                                              controller=controller,
                                              muscle_paths=pipeline.nbdl_muscle_paths(config, model) if controller else None)
        peaks = whiplash_metrics(series)  # the case's own metrics keep their names (head angle in the sled frame)
        return series, pd.concat([metrics, peaks[~peaks["metric"].isin(metrics["metric"])]], ignore_index=True)
    raise ConfigError(f"case '{case.name}': family '{case.family}' cannot be swept; families {list(FAMILIES)}")


def sample_outputs(series: pd.DataFrame, metrics: pd.DataFrame, ranges=None) -> dict[str, float]:
    """The scalar outputs of one run: its metrics (peaks, times, disc and section loads) and the
    injury criteria of :func:`spine_model.validation.injury.injury_table` (by criterion name)."""
    from spine_model.validation import injury
    values = {str(m): float(v) for m, v in zip(metrics["metric"], metrics["value"])}
    table = injury.injury_table(series, ranges, relative_x_column=injury.case_relative_x_column(series))
    values.update({str(c): float(v) for c, v in zip(table["criterion"], table["value"])})
    return values


def output_units(metrics: pd.DataFrame, injury_table: pd.DataFrame) -> dict[str, str]:
    units = dict(zip(metrics["metric"], metrics["unit"]))
    units.update(dict(zip(injury_table["criterion"], injury_table["unit"])))
    return units


def channels_of(series: pd.DataFrame) -> dict[str, np.ndarray]:
    """The band channels of a run: head rotation from t = 0, head x and z relative to T1 [mm]."""
    out = {}
    for channel in CHANNELS:
        values = series[channel].to_numpy(dtype=float)
        out[channel] = values - values[0] if channel == "head_rotation_deg" else values
    return out


def run_batch(config: Mapping, case, samples_csv: Path, batch: int, out_csv: Path, out_series: Path,
              calibrated: Path | None = None, articulation_nodes: Path | None = None,
              ranges: Path | None = None, root: Path = REPO, simulate=simulate_case,
              out_units: Path | None = None) -> pd.DataFrame:
    """Run the samples of batch ``batch`` (rows batch * batch_size ... of the sample file) of one
    case; write one row per sample (sample, status ok / failed, message, wall_s, outputs...) to
    ``out_csv``, the band channels to ``out_series`` (.npz; NaN rows for failed samples) and the
    unit of every output to ``out_units`` (default ``<out_csv stem>_units.csv``).

    Every sample's overrides are checked before the first run (a bad range stops the batch with the
    error); a sample whose simulation fails is recorded as failed with its message."""
    from spine_model.validation import injury
    from spine_model.cases.registry import as_case
    case = as_case(case)
    settings = config["uncertainty"]
    base = resolve_model(config.get("model_overrides", {}), calibrated=calibrated,
                         articulation_nodes=articulation_nodes)
    variables = read_ranges(ranges_path(config) if ranges is None else ranges, base)
    table = read_samples(samples_csv, variables)
    size = int(settings["batch_size"])
    rows = table.iloc[batch * size:(batch + 1) * size]
    if rows.empty:
        raise UncertaintyError(f"{samples_csv}: batch {batch} is empty ({len(table)} samples, {size} per batch)")
    physiological = injury.physiological_ranges(Path(root) / "reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv")
    models = []  # every sample's model first: a bad override stops the batch before any run
    for _, row in rows.iterrows():
        sample_overrides = dict(config.get("model_overrides", {}))
        if row["role"] != "nominal":
            for variable in variables:
                sample_overrides.update(variable.overrides(row[variable.name], base))
        models.append(resolve_model(sample_overrides, calibrated=calibrated, articulation_nodes=articulation_nodes))
    records, channels, time_ms, units = [], {c: [] for c in CHANNELS}, None, {}
    for (_, row), model in zip(rows.iterrows(), models):
        record = {"sample": int(row["sample"]), "role": row["role"], "status": "ok", "message": ""}
        start = time.perf_counter()
        try:
            series, metrics = simulate(config, case, model, root)
            outputs = sample_outputs(series, metrics, physiological)
            if not units:
                units = output_units(metrics, injury.injury_table(series, physiological,
                                                                  relative_x_column=injury.case_relative_x_column(series)))
            values = channels_of(series)
            if time_ms is None:
                time_ms = series["time_ms"].to_numpy(dtype=float)
            for channel in CHANNELS:
                channels[channel].append(np.interp(time_ms, series["time_ms"].to_numpy(dtype=float), values[channel]))
            record.update(outputs)
        except Exception as error:  # noqa: BLE001 - every failure of a sample is recorded, then counted
            record.update(status="failed", message=f"{type(error).__name__}: {error}".replace("\n", " ")[:500])
            traceback.print_exc()
            for channel in CHANNELS:
                channels[channel].append(None)
        record["wall_s"] = time.perf_counter() - start
        print(f"{case.name} sample {record['sample']}: {record['status']} ({record['wall_s']:.2f} s) {record['message']}")
        records.append(record)
    if time_ms is None:
        time_ms = np.zeros(0)
    arrays = {c: np.array([v if v is not None else np.full(len(time_ms), np.nan) for v in channels[c]])
              for c in CHANNELS}
    frame = pd.DataFrame(records)
    leading = ["sample", "role", "status", "message", "wall_s"]
    frame = frame[leading + [c for c in frame.columns if c not in leading]]
    atomic_write_csv(Path(out_csv), frame, float_format="%.9g")
    _write_npz(Path(out_series), time_ms=time_ms, sample=frame["sample"].to_numpy(), **arrays)
    out_units = units_path(out_csv) if out_units is None else Path(out_units)
    atomic_write_csv(out_units, pd.DataFrame({"output": list(units), "unit": list(units.values())},
                                             columns=["output", "unit"]), float_format=None)
    return frame


def units_path(batch_csv: Path) -> Path:
    """The unit table written beside a batch result."""
    return Path(batch_csv).with_name(Path(batch_csv).stem + "_units.csv")


def variable_count(path: Path = RANGES_FILE) -> int:
    """Rows of a range table (the number of sampled variables D; :func:`read_ranges` validates)."""
    try:
        return len(pd.read_csv(path, comment="#"))
    except FileNotFoundError:
        raise ConfigError(f"config key 'uncertainty.ranges': {path}: range table not found") from None


def _write_npz(path: Path, **arrays) -> None:
    """``arrays`` as a compressed .npz at ``path``, atomically (written in a hidden folder beside it)."""
    import os
    import shutil
    from spine_model.io import file_mode, temporary_directory
    path.parent.mkdir(parents=True, exist_ok=True)
    folder = temporary_directory(path.parent, path.name)
    try:
        np.savez_compressed(folder / path.name, **arrays)
        os.chmod(folder / path.name, file_mode())
        os.replace(folder / path.name, path)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def read_samples(path: Path, variables: list[UncertainVariable]) -> pd.DataFrame:
    path = Path(path)
    try:
        table = pd.read_csv(path)
    except FileNotFoundError:
        raise UncertaintyError(f"{path}: sample file not found (rule uncertainty_design)") from None
    missing = [c for c in ["sample", "role"] + [v.name for v in variables] if c not in table.columns]
    if missing:
        raise UncertaintyError(f"{path}: missing columns {missing}: the sample file does not match the range table")
    return table


# ---------------------------------------------------------------------------------------------
# Aggregation
# ---------------------------------------------------------------------------------------------
def bands(values: np.ndarray, axis: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(5 %, 50 %, 95 %) percentiles along ``axis``, ignoring NaN (failed samples)."""
    low, mid, high = np.nanpercentile(values, PERCENTILES, axis=axis)
    return low, mid, high


def output_group(name: str) -> str:
    """The report group of a scalar output."""
    if name.startswith(("NIC", "Nkm", "N", "upper_neck", "IV-NIC", "T1_accel", "head_rebound")) and \
            not name.startswith("max_"):
        return "injury"
    for prefix, group in (("max_section", "section load"), ("max_disc_tension", "disc force (Table 1)"),
                          ("max_disc_compression", "disc force (Table 1)"), ("max_flexion", "level rotation"),
                          ("max_extension", "level rotation")):
        if name.startswith(prefix):
            return group
    return "kinematics" if name.startswith(("peak_head", "min_head", "max_head", "final_head")) else "other"


def sensitivity_indices(method: str, variables: list[UncertainVariable], unit: np.ndarray, y: np.ndarray,
                        ok: np.ndarray, seed: int) -> pd.DataFrame:
    """Indices of one output: Sobol S1 and ST (``sobol``: Saltelli blocks of D + 2 rows, blocks with
    a failed run left out) or S1 by RBD-FAST (``lhs``: the successful rows). Rows: parameter,
    index, value, confidence (95 %), n (samples used)."""
    import warnings
    problem = _problem(variables)
    d = len(variables)
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if method == "sobol":
            from SALib.analyze import sobol
            block = d + 2
            blocks = len(y) // block
            keep = np.array([ok[b * block:(b + 1) * block].all() for b in range(blocks)], dtype=bool)
            if keep.sum() < 2:
                return pd.DataFrame(columns=["parameter", "index", "value", "confidence", "n"])
            y_kept = np.concatenate([y[b * block:(b + 1) * block] for b in range(blocks) if keep[b]])
            if np.ptp(y_kept) == 0:
                return pd.DataFrame(columns=["parameter", "index", "value", "confidence", "n"])
            result = sobol.analyze(problem, y_kept, calc_second_order=False, seed=int(seed))
            for i, v in enumerate(variables):
                rows.append({"parameter": v.name, "index": "S1", "value": result["S1"][i],
                             "confidence": result["S1_conf"][i], "n": int(keep.sum())})
                rows.append({"parameter": v.name, "index": "ST", "value": result["ST"][i],
                             "confidence": result["ST_conf"][i], "n": int(keep.sum())})
        else:
            from SALib.analyze import rbd_fast
            x, y_ok = unit[ok], y[ok]
            # M harmonics (SALib default 10); the bias correction needs N well above 2 M
            harmonics = min(10, len(y_ok) // RBD_SAMPLES_PER_HARMONIC)
            if harmonics < 1 or np.ptp(y_ok) == 0:
                return pd.DataFrame(columns=["parameter", "index", "value", "confidence", "n"])
            result = rbd_fast.analyze(problem, x, y_ok, M=harmonics, seed=int(seed))
            for i, v in enumerate(variables):
                rows.append({"parameter": v.name, "index": "S1", "value": result["S1"][i],
                             "confidence": result["S1_conf"][i], "n": int(ok.sum())})
    return pd.DataFrame(rows)


def unit_coordinates(table: pd.DataFrame, variables: list[UncertainVariable]) -> np.ndarray:
    """The unit-hypercube coordinates of the sampled values (inverse of :meth:`UncertainVariable.value`)."""
    columns = []
    for v in variables:
        x = table[v.name].to_numpy(dtype=float)
        columns.append(np.log(x / v.low) / np.log(v.high / v.low) if v.distribution == "loguniform"
                       else (x - v.low) / (v.high - v.low))
    return np.column_stack(columns)


def aggregate(config: Mapping, case_name: str, samples_csv: Path, design_yaml: Path, batch_csvs, batch_series,
              out_dir: Path) -> dict:
    """Collect the batches of one case and write into ``out_dir``: ``outputs.csv`` (every sample,
    failures included), ``bands_timeseries.csv``, ``bands.csv`` (scalar outputs), ``indices.csv``,
    ``ranking.csv`` and ``summary.csv`` (counts, failure fraction, seconds per sample)."""
    design = yaml.safe_load(Path(design_yaml).read_text())
    variables = [UncertainVariable(v["name"], tuple(v["parameters"]), v["kind"], v["low"], v["high"],
                                   v["distribution"], v["source"]) for v in design["variables"]]
    samples = read_samples(samples_csv, variables)
    frames = [pd.read_csv(p, keep_default_na=True) for p in batch_csvs]
    outputs = pd.concat(frames, ignore_index=True).sort_values("sample").reset_index(drop=True)
    if list(outputs["sample"]) != list(samples["sample"]):
        missing = sorted(set(samples["sample"]) - set(outputs["sample"]))
        raise UncertaintyError(f"case {case_name}: the batches hold samples {len(outputs)} of {len(samples)}; "
                               f"missing {missing[:10]}")
    outputs["message"] = outputs["message"].fillna("")
    units = {}
    for p in batch_csvs:
        unit_file = units_path(p)
        if unit_file.is_file():
            units.update(dict(pd.read_csv(unit_file).itertuples(index=False, name=None)))
    out_dir = Path(out_dir)
    design_rows = outputs["role"] == "design"
    ok = (outputs["status"] == "ok").to_numpy()
    ok_design = ok[design_rows.to_numpy()]
    nominal = outputs[outputs["role"] == "nominal"].iloc[0]
    # time-series bands
    loaded = [np.load(p) for p in batch_series]
    time_ms = next((f["time_ms"] for f in loaded if len(f["time_ms"])), np.zeros(0))
    series_rows = []
    if len(time_ms):
        order = np.concatenate([f["sample"] for f in loaded])
        for channel in CHANNELS:
            stacked = np.vstack([_on_grid(f, channel, time_ms) for f in loaded])[np.argsort(order)]
            design_values = stacked[design_rows.to_numpy()]
            low, mid, high = (bands(design_values[ok_design]) if ok_design.any()
                              else (np.full(len(time_ms), np.nan),) * 3)
            series_rows.append(pd.DataFrame({"time_ms": time_ms, "channel": channel, "p05": low, "p50": mid,
                                             "p95": high, "nominal": stacked[0]}))
    series_bands = pd.concat(series_rows, ignore_index=True) if series_rows else pd.DataFrame(
        columns=["time_ms", "channel", "p05", "p50", "p95", "nominal"])
    # scalar bands
    names = [c for c in outputs.columns if c not in ("sample", "role", "status", "message", "wall_s")
             and not c.startswith("time_") and pd.api.types.is_numeric_dtype(outputs[c])]
    design_outputs = outputs[design_rows & (outputs["status"] == "ok")]
    band_rows = []
    for name in names:
        values = design_outputs[name].to_numpy(dtype=float)
        low, mid, high = bands(values) if len(values) else (np.nan,) * 3
        band_rows.append({"output": name, "unit": units.get(name, ""), "group": output_group(name),
                          "nominal": float(nominal[name]) if nominal["status"] == "ok" else np.nan,
                          "p05": low, "p50": mid, "p95": high, "width": high - low,
                          "relative_width": (high - low) / abs(mid) if mid else np.nan, "n_ok": len(values)})
    band_table = pd.DataFrame(band_rows)
    # indices
    unit = unit_coordinates(samples[samples["role"] == "design"], variables)
    index_frames = []
    for name in names:
        y = outputs.loc[design_rows, name].to_numpy(dtype=float)
        frame = sensitivity_indices(design["method"], variables, unit, np.nan_to_num(y), ok_design, design["seed"])
        if len(frame):
            frame.insert(0, "output", name)
            index_frames.append(frame)
    indices = pd.concat(index_frames, ignore_index=True) if index_frames else pd.DataFrame(
        columns=["output", "parameter", "index", "value", "confidence", "n"])
    ranking = rank_parameters(indices, variables, "ST" if design["method"] == "sobol" else "S1")
    n_design = int(design_rows.sum())
    failed = int((~ok_design).sum())
    wall = outputs.loc[outputs["status"] == "ok", "wall_s"]
    summary = pd.DataFrame([{
        "case": case_name, "method": design["method"], "samples": design["samples"], "runs": n_design,
        "variables": len(variables), "failed": failed, "failure_fraction": failed / n_design if n_design else np.nan,
        "nominal_status": nominal["status"], "seconds_per_sample": float(wall.mean()) if len(wall) else np.nan,
        "index": "ST" if design["method"] == "sobol" else "S1",
        "estimator": ("Sobol (Saltelli 2010 / Jansen, SALib sobol.analyze)" if design["method"] == "sobol"
                      else "first-order Sobol index by RBD-FAST (Tarantola et al. 2006, SALib rbd_fast.analyze)")}])
    atomic_write_csv(out_dir / "outputs.csv", outputs, float_format="%.9g")
    atomic_write_csv(out_dir / "bands_timeseries.csv", series_bands)
    atomic_write_csv(out_dir / "bands.csv", band_table)
    atomic_write_csv(out_dir / "indices.csv", indices)
    atomic_write_csv(out_dir / "ranking.csv", ranking)
    atomic_write_csv(out_dir / "summary.csv", summary)
    return {"summary": summary, "bands": band_table, "ranking": ranking}


def _on_grid(loaded, channel: str, time_ms: np.ndarray) -> np.ndarray:
    values = loaded[channel]
    if len(loaded["time_ms"]) == len(time_ms) and np.allclose(loaded["time_ms"], time_ms):
        return values
    if not len(loaded["time_ms"]):
        return np.full((len(values), len(time_ms)), np.nan)
    return np.array([np.interp(time_ms, loaded["time_ms"], row) for row in values])


def rank_parameters(indices: pd.DataFrame, variables: list[UncertainVariable], index: str) -> pd.DataFrame:
    """Rank the variables by their mean ``index`` over the :data:`KEY_OUTPUTS` present (negative
    estimates count as 0); with the output where each matters most."""
    key = indices[(indices["index"] == index) & indices["output"].isin(KEY_OUTPUTS)] if len(indices) else indices
    rows = []
    for v in variables:
        mine = key[key["parameter"] == v.name] if len(key) else key
        values = mine["value"].clip(lower=0.0) if len(mine) else pd.Series(dtype=float)
        top = mine.loc[mine["value"].idxmax()] if len(mine) and mine["value"].notna().any() else None
        rows.append({"parameter": v.name, "index": index, "mean_index": float(values.mean()) if len(values) else np.nan,
                     "max_index": float(values.max()) if len(values) else np.nan,
                     "output_of_max": top["output"] if top is not None else "", "outputs": int(len(mine))})
    table = pd.DataFrame(rows).sort_values("mean_index", ascending=False, na_position="last").reset_index(drop=True)
    table.insert(0, "rank", np.arange(1, len(table) + 1))
    return table
