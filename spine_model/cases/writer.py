"""Case-level entry points used by the Snakemake scripts (and usable without Snakemake).

Each function runs one case from a validated config and writes its results directory atomically:
files appear only after the whole case succeeded, so a failed case leaves nothing half-written.
"""
from __future__ import annotations

import shutil
import time
from pathlib import Path

import numpy as np
import pandas as pd

from spine_model import G_STANDARD, REPO
from spine_model.loading import nbdl
from spine_model.cases import seat, whole_spine
from spine_model.cases.segment import SEGMENT_LOAD_LABELS, segment_response, vertical_loading
from spine_model.cases.volunteer import run_lateral, run_nbdl_frontal
from spine_model.cases.whiplash import run_whiplash
from spine_model.cases.result import CaseRun
from spine_model.cases.registry import PAPER_PEAK_G, Case, CaseRegistry, PulseSpec, as_case
from spine_model.io import atomic_write_csv, temporary_directory
from spine_model.mbs.musculature import MUSCLE_STATES, ExcitationProfile
from spine_model.cases.whiplash import run_whiplash_muscles
from spine_model.model.definition import ModelDefinition, write_model_file
from spine_model.model.parameters import DISC_LEVELS, ResolvedModel, resolve_model
from spine_model.loading.pulses import Pulse, pulse_table, read_pulse_csv, triangular_pulse, warn_if_implausible
from spine_model.mbs.simulate import SolverSettings



def model_for(config: dict, calibrated: Path | None = None, articulation_nodes: Path | None = None) -> ResolvedModel:
    return resolve_model(config.get("model_overrides", {}), calibrated=calibrated,
                         articulation_nodes=articulation_nodes)


def solver_settings(config: dict, end_time_ms: float | None = None) -> SolverSettings:
    """The config's solver section; the end time is ``end_time_ms`` or else whiplash.end_time_ms."""
    solver = config["solver"]
    end_time_ms = config["whiplash"]["end_time_ms"] if end_time_ms is None else end_time_ms
    return SolverSettings(end_time=end_time_ms * 1e-3, step_size=solver["step_size_ms"] * 1e-3,
                          output_period=solver["output_period_ms"] * 1e-3,
                          spectral_radius=solver["spectral_radius"])


def _case(config: dict, case) -> Case:
    """A case given as :class:`~spine_model.cases.registry.Case`, its dict form (Snakemake params)
    or its name (looked up in the registry of the full ``config``)."""
    return CaseRegistry(config)[case] if isinstance(case, str) else as_case(case)


def pulse_for(config: dict, pulse_label: str) -> Pulse:
    """The pulse of a whiplash pulse label of the config: '<peak>g' (triangular) or a measured
    pulse name (the registry's pulses, :class:`spine_model.cases.registry.CaseRegistry`)."""
    spec = next((p for p in CaseRegistry(config).pulses if p.label == pulse_label), None)
    if spec is None:
        raise KeyError(f"no pulse '{pulse_label}' in the config (peaks_g or measured_pulses)")
    return pulse_of(spec, end_time_ms=config["whiplash"]["end_time_ms"])


def pulse_of(spec: PulseSpec, pulse_file: Path | None = None, end_time_ms: float | None = None) -> Pulse:
    """The pulse of a whiplash pulse definition; a measured one is read from ``pulse_file`` (default:
    its config path under the repository) and flagged when it extends past ``end_time_ms``."""
    if spec.is_generated:  # checked when the registry was built; here: plausible for a sled, and not too long?
        pulse = spec.pulse(REPO)
        warn_if_implausible(pulse, None if end_time_ms is None else end_time_ms * 1e-3,
                            context=f"generated pulse '{spec.label}'")
        return pulse
    if spec.kind != "measured":
        return spec.pulse(REPO)
    pulse = read_pulse_csv(Path(pulse_file) if pulse_file is not None else REPO / spec.file, spec.scale)
    # read_pulse_csv warned of its implausible duration or peak; here: longer than the run?
    if end_time_ms is not None:
        warn_if_implausible(pulse, end_time_ms * 1e-3, context=f"measured pulse '{spec.label}'", intrinsic=False)
    return pulse


class CaseDirectory:
    """Write into a temporary sibling directory; move it into place only on success."""

    def __init__(self, out_dir: Path):
        self.out_dir = Path(out_dir)

    def __enter__(self) -> Path:
        self.out_dir.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = temporary_directory(self.out_dir.parent, self.out_dir.name)
        return self.tmp

    def __exit__(self, kind, value, traceback):
        if kind is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            return False
        if self.out_dir.exists():
            shutil.rmtree(self.out_dir)
        self.tmp.rename(self.out_dir)
        return False


def write_case(out_dir: Path, model: ResolvedModel, tables: dict[str, pd.DataFrame | tuple[pd.DataFrame, str]],
               run: dict | None = None, definition: ModelDefinition | None = None) -> None:
    """Write one case directory atomically: each of ``tables`` as ``<name>`` (a frame, or a frame and
    its float format; default %.6g), ``run.csv`` from ``run`` (one row), and ``model.yaml``: the
    resolved model and, where the run built one, the model declaration (``definition``,
    :func:`spine_model.model.definition.write_model_file`)."""
    with CaseDirectory(out_dir) as tmp:
        for name, table in tables.items():
            frame, float_format = table if isinstance(table, tuple) else (table, "%.6g")
            atomic_write_csv(tmp / name, frame, float_format=float_format)
        if run is not None:
            atomic_write_csv(tmp / "run.csv", pd.DataFrame([run]))
        write_model_file(tmp / "model.yaml", model, definition)


def write_whiplash_case(config: dict, case, out_dir: Path, calibrated: Path | None = None,
                        articulation_nodes: Path | None = None, pulse_file: Path | None = None) -> CaseRun:
    """Run a whiplash case (a registry case, its dict or its name) and write timeseries, metrics,
    poses, run info, model and its input pulse (``input.csv``: time_ms, accel_g, velocity_m_per_s at
    the pulse's samples, readable as a measured pulse, :func:`spine_model.loading.pulses.pulse_table`). A measured pulse is read from ``pulse_file`` (default: its config path
    relative to the repository).

    Muscle states 'passive' and 'active' start from the static equilibrium with the muscle loads
    (:func:`spine_model.mbs.musculature.equilibrate`); the excitation comes from the config's
    ``muscles`` section (``latency_ms`` overrides its latency)."""
    spec = _case(config, case)
    case, muscles = spec.name, spec.muscles
    if muscles not in MUSCLE_STATES + ("controlled",):
        raise ValueError(f"case '{case}': muscle state '{muscles}' is not one of {MUSCLE_STATES + ('controlled',)}")
    model = model_for(config, calibrated, articulation_nodes)
    pulse = pulse_of(spec.pulse, pulse_file, config["whiplash"]["end_time_ms"])
    settings = solver_settings(config)
    gravity = G_STANDARD if config["whiplash"]["gravity"] else 0.0
    if muscles == "none":
        series, metrics, info = run_whiplash(model, pulse, settings, gravity=gravity, case=case)
    else:
        series, metrics, info = run_whiplash_muscles(model, pulse, settings, muscles, excitation_for(config),
                                                     gravity=gravity, case=case,
                                                     controller=controller_for(config) if muscles == "controlled" else None)
        metrics = pd.concat([metrics, muscle_metrics(series, info)], ignore_index=True)
    write_case(out_dir, model, {"timeseries.csv": series, "metrics.csv": metrics, "poses.csv": info.poses,
                                "input.csv": (pulse_table(pulse), "%.17g")},  # exact: reread = same pulse
               run={"case": case, "pulse": pulse.label, "simulated_s": info.simulated_seconds, "steps": info.steps,
                    "step_size_s": settings.step_size, "wall_s": info.wall_seconds},
               definition=info.definition)
    return info


def excitation_for(config: dict, latency_ms: float | None = None) -> ExcitationProfile:
    """The muscle excitation of the config (``muscles`` section; times in ms there)."""
    muscles = config["muscles"]
    return ExcitationProfile(baseline=muscles["baseline"], onset_s=0.0,
                             latency_s=(muscles["latency_ms"] if latency_ms is None else latency_ms) * 1e-3,
                             rise_time_s=muscles["rise_time_ms"] * 1e-3, level=muscles["level"])


def muscle_metrics(series: pd.DataFrame, info: CaseRun) -> pd.DataFrame:
    """Rest posture with the muscles (the equilibrium the run starts from) and muscle peaks."""
    forces = series.filter(regex="^muscle_force_.*_N$")
    activations = series.filter(regex="^muscle_activation_")
    rows = [
        {"metric": "rest_head_rotation_deg", "value": float(series["head_rotation_deg"].iloc[0]), "unit": "deg"},
        {"metric": "rest_total_muscle_force_N", "value": float(forces.iloc[0].sum()), "unit": "N"},
        {"metric": "max_total_muscle_force_N", "value": float(forces.sum(axis=1).max()), "unit": "N"},
        {"metric": "max_muscle_force_N", "value": float(forces.to_numpy().max()), "unit": "N"},
        {"metric": "max_muscle_activation", "value": float(activations.to_numpy().max()), "unit": "-"},
    ]
    equilibrium = info.equilibrium
    if equilibrium is not None:
        rows.append({"metric": "equilibrium_wall_s", "value": float(equilibrium.wall_seconds), "unit": "s"})
    return pd.DataFrame(rows)


def write_muscle_sensitivity(config: dict, out: Path, calibrated: Path | None = None,
                             articulation_nodes: Path | None = None) -> pd.DataFrame:
    """The paper's 8.5 g pulse with active muscles once per latency of ``muscles.latency_sensitivity_ms``."""
    model = model_for(config, calibrated, articulation_nodes)
    pulse = triangular_pulse(PAPER_PEAK_G, config["whiplash"]["duration_ms"], config["whiplash"]["peak_time_ms"])
    settings = solver_settings(config)
    rows = []
    for latency in config["muscles"]["latency_sensitivity_ms"]:
        _, metrics, _ = run_whiplash_muscles(model, pulse, settings, "active", excitation_for(config, latency),
                                             case=f"muscle latency {latency:g} ms")
        values = dict(zip(metrics["metric"], metrics["value"]))
        rows.append({"latency_ms": latency, **{m: values[m] for m in SENSITIVITY_METRICS},
                     **{f"max_disc_{kind}_{level}_N": values[f"max_disc_{kind}_{level}_N"]
                        for kind in ("tension", "compression") for level in DISC_LEVELS[:-1]}})
    table = pd.DataFrame(rows)
    atomic_write_csv(Path(out), table)
    return table


def write_segment_case(config: dict, load: str, out_dir: Path, calibrated: Path | None = None,
                       articulation_nodes: Path | None = None) -> pd.DataFrame:
    """Motion-segment case (paper Fig 6) for one load; writes response, metrics and model."""
    segment = config["segment"]
    model = model_for(config, calibrated, articulation_nodes)
    start = time.perf_counter()
    response = segment_response(model, segment["level"], load, force_N=segment["shear_force_N"]
                                if "shear" in load else segment["axial_force_N"],
                                moment_Nm=segment["moment_Nm"], load_steps=segment["load_steps"])
    wall = time.perf_counter() - start
    final = response.iloc[-1]
    metrics = pd.DataFrame(
        [{"metric": f"translation_{a}_mm", "value": final[f"translation_{a}_mm"], "unit": "mm"} for a in "xyz"]
        + [{"metric": f"rotation_{a}_deg", "value": final[f"rotation_{a}_deg"], "unit": "deg"} for a in "xyz"]
        + [{"metric": "load", "value": final["load_value"], "unit": final["load_unit"]},
           {"metric": "wall_time", "value": wall, "unit": "s"}])
    write_case(out_dir, model, {"response.csv": response, "metrics.csv": metrics},
               run={"case": out_dir.name, "load": SEGMENT_LOAD_LABELS[load], "load_steps": segment["load_steps"],
                    "wall_s": wall})
    return metrics


SENSITIVITY_METRICS = ["peak_head_extension_deg", "time_peak_head_extension_ms", "min_head_x_mm", "min_head_z_mm"]


def write_sensitivity(config: dict, out: Path, calibrated: Path | None = None,
                      articulation_nodes: Path | None = None) -> pd.DataFrame:
    """The paper's 8.5 g case once per config ``sensitivity`` entry (plus the baseline); one row per run."""
    pulse = triangular_pulse(PAPER_PEAK_G, config["whiplash"]["duration_ms"], config["whiplash"]["peak_time_ms"])
    settings = solver_settings(config)
    rows = []
    for entry in [{"label": "baseline", "overrides": {}}] + config["sensitivity"]:
        overrides = {**config.get("model_overrides", {}), **entry["overrides"]}
        model = resolve_model(overrides, calibrated=calibrated, articulation_nodes=articulation_nodes)
        _, metrics, _ = run_whiplash(model, pulse, settings, case=f"sensitivity {entry['label']}")
        values = dict(zip(metrics["metric"], metrics["value"]))
        levels = [m for m in values if m.startswith("max_extension_")]
        rows.append({"label": entry["label"],
                     "overrides": "; ".join(f"{k} = {v:g}" for k, v in entry["overrides"].items()) or "-",
                     **{m: values[m] for m in SENSITIVITY_METRICS},
                     "max_level_extension_deg": max(values[m] for m in levels)})
    table = pd.DataFrame(rows)
    atomic_write_csv(Path(out), table)
    return table


# ---------------------------------------------------------------------------------------------
# Validation cases: NBDL 15 g frontal, 7 g lateral, vertical loading (paper Figs 4, 5, text)
# ---------------------------------------------------------------------------------------------
NBDL_DIR = REPO / "reference_data" / "nbdl15g_frontal"


def controller_for(config: dict):
    """The closed-loop neck-muscle controller of the config (``nbdl.controller``; delay in ms there)."""
    from spine_model.mbs.musculature import NeckController

    gains = config["nbdl"]["controller"]
    return NeckController(head_angle_gain=gains["head_angle_gain"], head_rate_gain=gains["head_rate_gain"],
                          length_gain=gains["length_gain"], delay_s=gains["delay_ms"] * 1e-3,
                          co_contraction=gains["co_contraction"],
                          head_acceleration_gain=gains["head_acceleration_gain"])


def nbdl_muscle_paths(config: dict, model):
    """The muscle path table of the NBDL and lateral cases: the curved paths of
    :mod:`spine_model.mbs.muscle_via` when ``nbdl.curved_muscle_paths`` (default), else None (the
    straight HYOID paths)."""
    if not config["nbdl"].get("curved_muscle_paths", True):
        return None
    from spine_model.mbs.muscle_via import model_curved_paths
    return model_curved_paths(model)


def _nbdl_settings(config: dict, end_time_ms: float) -> SolverSettings:
    return solver_settings(config, end_time_ms)


def write_nbdl_case(config: dict, subject: str, out_dir: Path, calibrated: Path | None = None,
                    articulation_nodes: Path | None = None, reference_dir: Path = NBDL_DIR,
                    muscles: bool = True) -> CaseRun:
    """NBDL frontal (15 g or 8 g: ``reference_dir``) with the T1 motion of one volunteer run (or of
    the mean); ``muscles``: the closed-loop controlled muscles (else none, with the postural
    moments of ``nbdl.postural_hold``). Writes timeseries, metrics, the T1 input actually applied
    (input.csv), run info and the model."""
    nbdl_config = config["nbdl"]
    model = model_for(config, calibrated, articulation_nodes)
    _, t1 = nbdl.read_nbdl(reference_dir)
    motion = nbdl.t1_motion(nbdl.subject_rows(t1, subject), subject, cfc=nbdl_config["input_cfc"])
    settings = _nbdl_settings(config, nbdl_config["end_time_ms"])
    controller = controller_for(config) if muscles else None
    series, metrics, info = run_nbdl_frontal(model, motion, settings, gravity=G_STANDARD if nbdl_config["gravity"] else 0.0,
                                             case=out_dir.name, postural_hold=nbdl_config["postural_hold"],
                                             controller=controller,
                                             muscle_paths=nbdl_muscle_paths(config, model) if muscles else None)
    if muscles:
        metrics = pd.concat([metrics, muscle_metrics(series, info), controlled_rest_metrics(info)], ignore_index=True)
    time_s = series["time_ms"].to_numpy() * 1e-3
    applied = np.array([motion(t) for t in time_s])
    inputs = pd.DataFrame({"time_ms": series["time_ms"], "t1_x_inertial_mm": applied[:, 0] * 1e3,
                           "t1_z_mm": applied[:, 2] * 1e3, "t1_rotation_y_deg": np.degrees(applied[:, 4]),
                           "sled_x_mm": motion.sled_position(time_s) * 1e3})
    write_case(out_dir, model, {"timeseries.csv": series, "metrics.csv": metrics, "input.csv": inputs,
                                "poses.csv": info.poses},
               run={"case": out_dir.name, "subject": subject, "simulated_s": info.simulated_seconds,
                    "steps": info.steps, "step_size_s": settings.step_size, "wall_s": info.wall_seconds},
               definition=info.definition)
    return info


def controlled_rest_metrics(info: CaseRun) -> pd.DataFrame:
    """The muscle-held rest posture under gravity and its tonic activation."""
    rest, tonic = info.rest, info.tonic
    rows = [{"metric": "rest_head_pitch_deg", "value": rest.head_pitch_deg, "unit": "deg"},
            {"metric": "rest_max_abs_level_rotation_deg", "value": max(abs(v) for v in rest.level_rotation_deg.values()),
             "unit": "deg"},
            {"metric": "tonic_mean_activation", "value": float(np.mean(tonic.activation)), "unit": "-"},
            {"metric": "tonic_max_activation", "value": float(np.max(tonic.activation)), "unit": "-"},
            {"metric": "tonic_max_residual_moment_Nm", "value": float(np.abs(tonic.residual_Nm).max()), "unit": "Nm"},
            {"metric": "max_muscle_force_ratio", "value": info.max_force_ratio, "unit": "-"}]
    return pd.DataFrame(rows)


def write_lateral_case(config: dict, side: str, out_dir: Path, calibrated: Path | None = None,
                       articulation_nodes: Path | None = None, reference_dir: Path = NBDL_DIR,
                       muscles: bool = True) -> CaseRun:
    """The 7 g lateral case toward one side (pulse shape: a labelled assumption, see
    :func:`spine_model.loading.nbdl.lateral_pulse_shape`); writes timeseries, metrics, pulse, model."""
    lateral = config["lateral"]
    model = model_for(config, calibrated, articulation_nodes)
    _, t1 = nbdl.read_nbdl(reference_dir)
    pulse = nbdl.lateral_pulse_shape(nbdl.subject_rows(t1, nbdl.MEAN), lateral["peak_g"], side)
    settings = _nbdl_settings(config, lateral["end_time_ms"])
    series, metrics, info = run_lateral(model, pulse, settings, gravity=G_STANDARD if lateral["gravity"] else 0.0,
                                        case=out_dir.name, controller=controller_for(config) if muscles else None,
                                        muscle_paths=nbdl_muscle_paths(config, model) if muscles else None)
    if muscles:
        metrics = pd.concat([metrics, muscle_metrics(series, info), controlled_rest_metrics(info)], ignore_index=True)
    write_case(out_dir, model, {"timeseries.csv": series, "metrics.csv": metrics,
                                "pulse.csv": pd.DataFrame({"time_ms": pulse.time_s * 1e3,
                                                           "accel_y_g": pulse.acceleration / G_STANDARD})},
               run={"case": out_dir.name, "pulse": pulse.label, "simulated_s": info.simulated_seconds,
                    "steps": info.steps, "step_size_s": settings.step_size, "wall_s": info.wall_seconds},
               definition=info.definition)
    return info


def vertical_metrics(curve: pd.DataFrame, displacement_column: str, displacement_metric: str) -> pd.DataFrame:
    """Metrics of an axial loading curve: the largest force, the displacement there, the secant
    stiffness and the largest level rotation."""
    final = curve.iloc[-1]
    return pd.DataFrame([
        {"metric": "max_force_N", "value": abs(final["force_N"]), "unit": "N"},
        {"metric": displacement_metric, "value": final[displacement_column], "unit": "mm"},
        {"metric": "secant_stiffness_N_per_mm", "value": abs(final["force_N"] / final[displacement_column]),
         "unit": "N/mm"},
        {"metric": "max_abs_level_rotation_deg", "value": curve.filter(like="rotation_").abs().to_numpy().max(),
         "unit": "deg"},
    ])


def write_vertical_case(config: dict, direction: str, out_dir: Path, calibrated: Path | None = None,
                        articulation_nodes: Path | None = None) -> pd.DataFrame:
    """Axial compression or tension of head-T1 (T1 fixed, head guided vertically): the
    force-displacement curve and the secant stiffness at the maximum force."""
    vertical = config["vertical"]
    model = model_for(config, calibrated, articulation_nodes)
    curve = vertical_loading(model, vertical["max_force_N"], direction, vertical["load_steps"])
    return _write_axial_case(model, curve, "head_z_mm", out_dir)


def _write_axial_case(model, curve: pd.DataFrame, displacement_column: str, out_dir: Path) -> pd.DataFrame:
    """curve.csv, metrics.csv (:func:`vertical_metrics`) and model.yaml of an axial loading case."""
    metrics = vertical_metrics(curve, displacement_column, displacement_column.replace("_mm", "_at_max_force_mm"))
    write_case(out_dir, model, {"curve.csv": curve, "metrics.csv": metrics})
    return metrics


# ---------------------------------------------------------------------------------------------
# Whole spine: thoracolumbar calibration check, rear impact, T1-driven consistency, vertical loading
# ---------------------------------------------------------------------------------------------
def _whole_spine_settings(config: dict) -> SolverSettings:
    return solver_settings(config, config["whole_spine"]["end_time_ms"])


def write_rear_impact_case(config: dict, case, out_dir: Path, calibrated: Path | None = None,
                           articulation_nodes: Path | None = None) -> CaseRun:
    """A rear-impact case of the registry (``rear_impact_whole_spine_<peak>g`` without muscles,
    ``..._passive`` with the thoracolumbar muscles, ``..._nohr`` without the head restraint): the
    seated occupant of :func:`spine_model.cases.seat.run_seated_rear_impact` (config whole_spine.seat),
    the sled driven by a triangular pulse after a settling phase under gravity; the cervical levels
    use the run's calibration. Writes also seat.csv (the seat outline per output time) and
    seat_parameters.csv (the seat's parameter table with units and sources)."""
    spec = _case(config, case)
    model = model_for(config, calibrated, articulation_nodes)
    pulse = spec.pulse.pulse()
    settings = _whole_spine_settings(config)
    series, metrics, info = seat.run_seated_rear_impact(
        model, pulse, settings, seat=config["whole_spine"]["seat"], head_restraint=spec.variant != "without",
        case=out_dir.name, muscles=spec.muscles)
    parameters = seat.seat_parameter_table()
    parameters["value"] = [config["whole_spine"]["seat"][k.rsplit(".", 1)[1]] for k in parameters["key"]]
    write_case(out_dir, model, {"timeseries.csv": series, "metrics.csv": metrics, "poses.csv": info.poses,
                                "seat.csv": info.seat_geometry, "seat_parameters.csv": parameters},
               run={"case": out_dir.name, "pulse": pulse.label, "simulated_s": info.simulated_seconds,
                    "settle_s": info.settle_seconds, "steps": info.steps, "step_size_s": settings.step_size,
                    "wall_s": info.wall_seconds},
               definition=info.definition)
    return info


def write_consistency_case(config: dict, out_dir: Path, calibrated: Path | None = None,
                           articulation_nodes: Path | None = None) -> dict:
    """The whiplash pulse at T1 of the whole-spine model vs the T1-driven cervical model."""
    model = model_for(config, calibrated, articulation_nodes)
    whole = config["whole_spine"]
    pulse = triangular_pulse(whole["consistency_peak_g"], config["whiplash"]["duration_ms"],
                             config["whiplash"]["peak_time_ms"])
    difference, series, _ = whole_spine.run_whole_spine_whiplash_consistency(model, pulse, solver_settings(config),
                                                                             drive="motion", case=out_dir.name)
    metrics = pd.DataFrame([{"metric": name, "value": value, "unit": "s" if "wall" in name else
                             ("deg" if name.endswith("deg") else "mm")} for name, value in difference.items()])
    write_case(out_dir, model, {"metrics.csv": metrics, "timeseries.csv": series})
    return difference


def write_whole_spine_vertical_case(config: dict, direction: str, out_dir: Path, calibrated: Path | None = None,
                                    articulation_nodes: Path | None = None) -> pd.DataFrame:
    """Axial load at T1 of the thoracolumbar column, sacrum fixed."""
    whole = config["whole_spine"]
    model = model_for(config, calibrated, articulation_nodes)
    curve = whole_spine.whole_spine_vertical_loading(model, whole["vertical_max_force_N"], direction,
                                                     whole["vertical_load_steps"])
    return _write_axial_case(model, curve, "t1_z_mm", out_dir)
