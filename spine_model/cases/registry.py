"""The cases of a run, defined once from the validated config.

Every case has a family (``whiplash``, ``segment``, ``nbdl_frontal``, ...), a name (its folder under
``results/cases/``), its pulse and muscle state where it has them, and the output files its rule
writes. The Snakemake rules, the case writers (:mod:`spine_model.cases.writer`), the figures, the
validation table and the report all take the cases from here, so a case name is built in one place
(:func:`CaseRegistry`) and never parsed apart.

The config slice each rule reads (:func:`rule_config`) and a fingerprint of the package source a
rule's script imports (:func:`source_fingerprint`) are given to the rules as ``params:``: Snakemake's
params rerun trigger then reruns exactly the jobs whose configuration or code changed.
"""
from __future__ import annotations

import ast
import copy
import hashlib
import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from spine_model import PACKAGE, REPO
from spine_model.cases.config import ConfigError
from spine_model.model.parameters import DATA_DIR

CASES_DIR = "results/cases"

PAPER_PEAK_G = 8.5
"""The pulse of the paper's detailed results: its Figs 8-10, Table 1 and findings F01-F18 are at 8.5 g."""

PAPER_FIGURES = {("posture", 8.5): "08", ("head_kinematics", 8.5): "09", ("intervertebral_rotations", 8.5): "10",
                 ("head_kinematics", 6.5): "11", ("head_kinematics", 4.5): "12", ("head_kinematics", 2.5): "13"}
"""Figure numbers of the paper for (figure kind, pulse peak [g]): a figure of a configured pulse that
the paper also shows carries the paper's number (paper: Figs 8-13). Other pulses get unnumbered names."""

MAX_ROTATION_FIGURES = {"C2-C3": "14", "C3-C4": "15", "C4-C5": "16", "C5-C6": "17", "C6-C7": "18"}
"""Paper Figs 14-18: maximum intervertebral angle against the pulse peak, one level each."""

PULSE_FIGURE_KINDS = ("head_kinematics", "posture", "intervertebral_rotations")
"""Figures drawn for every pulse of the run, muscles off (paper Figs 8-13 at its pulses)."""

FAMILY_OUTPUTS = {
    "whiplash": ("metrics.csv", "timeseries.csv", "poses.csv", "model.yaml", "input.csv"),
    "segment": ("metrics.csv", "response.csv"),
    "flexibility": ("errors.csv", "curve.csv"),
    "nbdl_frontal": ("metrics.csv", "timeseries.csv", "model.yaml"),
    "lateral": ("metrics.csv", "timeseries.csv", "model.yaml"),
    "vertical": ("metrics.csv", "curve.csv"),
    "rear_impact": ("metrics.csv", "timeseries.csv", "poses.csv", "model.yaml", "seat.csv"),
    "whole_spine_consistency": ("metrics.csv",),
    "whole_spine_vertical": ("metrics.csv", "curve.csv"),
}
"""Output files of each case family (the results contract, report/contract.md)."""


NBDL_MUSCLE_STATES = ("controlled", "none")


def nbdl_suffix(state: str) -> str:
    """Case-name suffix of an NBDL / lateral muscle state: '' (controlled muscles) or '_nomuscles'."""
    if state not in NBDL_MUSCLE_STATES:
        raise ConfigError(f"config key 'nbdl.muscles': '{state}' is not one of {list(NBDL_MUSCLE_STATES)}")
    return "" if state == "controlled" else "_nomuscles"


def peak_label(peak_g: float) -> str:
    """Case label of a pulse peak: 8.5 -> '8.5g', 4 -> '4.0g', 8.54 -> '8.54g'. One decimal where
    that is exact, else the shortest text that reads back as the same number, so two different
    peaks never share a label."""
    peak = float(peak_g)
    text = f"{peak:.1f}"
    if float(text) != peak:
        text = repr(peak)
    return f"{text}g"


GENERATED_SHAPES = ("half_sine", "trapezoid")
"""Pulse shapes generated from a velocity change (config ``generated_pulses``, spine_model.loading.pulses)."""


@dataclass(frozen=True)
class PulseSpec:
    """A whiplash input pulse: triangular (``peak_g``, ``duration_ms``, ``peak_time_ms``), measured
    (``file`` [CSV, relative to the repository], ``scale``) or generated from a velocity change
    (kind ``half_sine`` or ``trapezoid``: ``delta_v_kmh`` with ``peak_g`` or ``duration_ms``, and the
    trapezoid's ``rise_ms``, ``fall_ms``)."""

    label: str
    kind: str  # 'triangular' | 'measured' | 'half_sine' | 'trapezoid'
    peak_g: float | None = None
    duration_ms: float | None = None
    peak_time_ms: float | None = None
    file: str | None = None
    scale: float = 1.0
    delta_v_kmh: float | None = None
    rise_ms: float | None = None
    fall_ms: float | None = None

    def pulse(self, root: Path = REPO):
        from spine_model.loading.pulses import KMH, half_sine_pulse, read_pulse_csv, trapezoidal_pulse, triangular_pulse
        if self.kind == "triangular":
            return triangular_pulse(self.peak_g, self.duration_ms, self.peak_time_ms)
        context = f"generated pulse '{self.label}'"
        if self.kind == "half_sine":
            return half_sine_pulse(self.delta_v_kmh * KMH, self.peak_g, self.duration_ms, context=context)
        if self.kind == "trapezoid":
            return trapezoidal_pulse(self.delta_v_kmh * KMH, self.rise_ms, self.fall_ms, self.peak_g,
                                     self.duration_ms, context=context)
        return read_pulse_csv(Path(root) / self.file, self.scale)

    @property
    def is_generated(self) -> bool:
        return self.kind in GENERATED_SHAPES

    @property
    def text(self) -> str:
        """Human-readable name: '8.5 g' or the measured / generated pulse's name."""
        return f"{self.peak_g:g} g" if self.kind == "triangular" else self.label

    @property
    def is_paper_pulse(self) -> bool:
        return self.kind == "triangular" and math.isclose(self.peak_g, PAPER_PEAK_G, rel_tol=0, abs_tol=1e-12)

    def figure_name(self, kind: str) -> str:
        """File name (no suffix) of a per-pulse figure: ``fig09_head_kinematics_8.5g`` where the
        paper has the figure (:data:`PAPER_FIGURES`), else ``head_kinematics_<label>``."""
        number = PAPER_FIGURES.get((kind, self.peak_g)) if self.kind == "triangular" else None
        return (f"fig{number}_" if number else "") + f"{kind}_{self.label}"

    def paper_figure(self, kind: str) -> str | None:
        """The paper's figure number of this figure kind at this pulse, or None."""
        return PAPER_FIGURES.get((kind, self.peak_g)) if self.kind == "triangular" else None

    def as_dict(self) -> dict:
        return {"label": self.label, "kind": self.kind, "peak_g": self.peak_g, "duration_ms": self.duration_ms,
                "peak_time_ms": self.peak_time_ms, "file": self.file, "scale": self.scale,
                "delta_v_kmh": self.delta_v_kmh, "rise_ms": self.rise_ms, "fall_ms": self.fall_ms}


@dataclass(frozen=True)
class Case:
    """One case: ``name`` is its folder under results/cases/; ``variant`` is the family's own key
    (NBDL subject, lateral side, loading direction, segment load or level)."""

    name: str
    family: str
    pulse: PulseSpec | None = None
    muscles: str = "none"
    variant: str | None = None
    series: str | None = None  # NBDL frontal: the volunteer series of the T1 input ("15g", "8g")

    @property
    def directory(self) -> str:
        return f"{CASES_DIR}/{self.name}"

    @property
    def outputs(self) -> tuple[str, ...]:
        return FAMILY_OUTPUTS[self.family]

    def path(self, file: str) -> str:
        if file not in self.outputs:
            raise KeyError(f"case {self.name}: '{file}' is not an output of family {self.family} ({self.outputs})")
        return f"{self.directory}/{file}"

    def as_dict(self) -> dict:
        """Plain-data form (Snakemake params are compared by their repr)."""
        return {"name": self.name, "family": self.family, "muscles": self.muscles, "variant": self.variant,
                "series": self.series, "pulse": self.pulse.as_dict() if self.pulse else None}

    @classmethod
    def from_dict(cls, data: dict) -> "Case":
        pulse = PulseSpec(**data["pulse"]) if data.get("pulse") else None
        return cls(name=data["name"], family=data["family"], pulse=pulse, muscles=data.get("muscles", "none"),
                   variant=data.get("variant"), series=data.get("series"))


def as_case(case) -> Case:
    return case if isinstance(case, Case) else Case.from_dict(case)


@dataclass
class CaseRegistry:
    """Every case of a validated config, in a stable order (see the module docstring)."""

    config: dict
    cases: list[Case] = field(default_factory=list)

    def __post_init__(self):
        from spine_model.cases.segment import SEGMENT_LOADS
        from spine_model.model.parameters import LEVELS
        config = self.config
        whiplash = config["whiplash"]
        self.pulses = self._whiplash_pulses(config)
        self.muscle_states = list(whiplash["muscles"])
        for pulse in self.pulses:
            states = self.muscle_states if pulse.kind == "triangular" else ["none"]
            for state in states:
                self._add(Case(f"whiplash_{pulse.label}_{state}", "whiplash", pulse, state))
        level_tag = config["segment"]["level"].replace("-", "")
        for load in SEGMENT_LOADS:
            self._add(Case(f"segment_{level_tag}_{load}", "segment", variant=load))
        for level in LEVELS[:-1]:  # C0-C1 ... C6-C7: the levels with Panjabi 2001 data
            self._add(Case(f"segment_{level.replace('-', '')}_flexibility", "flexibility", variant=level))
        # NBDL volunteers: the closed-loop neck muscles ("controlled") are the case itself, the
        # no-muscle runs its sensitivity variant "<case>_nomuscles"
        nbdl_states = list(config["nbdl"]["muscles"])
        for series, subjects in (("15g", config["nbdl"]["subjects"]), ("8g", config["nbdl"]["subjects_8g"])):
            for subject in subjects:
                for state in nbdl_states:
                    self._add(Case(f"nbdl{series}_frontal_{subject}{nbdl_suffix(state)}", "nbdl_frontal",
                                   muscles=state, variant=subject, series=series))
        for side in config["lateral"]["sides"]:
            for state in nbdl_states:
                self._add(Case(f"nbdl7g_lateral_{side}{nbdl_suffix(state)}", "lateral", muscles=state, variant=side))
        for direction in ("compression", "tension"):
            self._add(Case(f"vertical_{direction}", "vertical", variant=direction))
        whole = config["whole_spine"]
        peaks = self._unique_peaks(whole["rear_impact_peaks_g"], "whole_spine.rear_impact_peaks_g")
        for peak in peaks:
            pulse = PulseSpec(peak_label(peak), "triangular", float(peak), whole["pulse_duration_ms"], None)
            for state in whole["rear_impact_muscles"]:
                suffix = "" if state == "none" else f"_{state}"
                # the seated occupant (spine_model.cases.seat) with and without the head restraint
                for restraint in whole["rear_impact_head_restraint"]:
                    tail = "" if restraint == "with" else "_nohr"
                    self._add(Case(f"rear_impact_whole_spine_{pulse.label}{suffix}{tail}", "rear_impact", pulse, state,
                                   variant=restraint))
        self._add(Case("whole_spine_whiplash_consistency", "whole_spine_consistency"))
        for direction in ("compression", "tension"):
            self._add(Case(f"whole_spine_vertical_{direction}", "whole_spine_vertical", variant=direction))

    # -- construction ------------------------------------------------------------------------
    @staticmethod
    def _unique_peaks(peaks, key: str) -> list[float]:
        labels = [peak_label(p) for p in peaks]
        duplicates = sorted({label for label in labels if labels.count(label) > 1})
        if duplicates:
            raise ConfigError(f"config key '{key}': duplicate peak(s) {', '.join(d[:-1] + ' g' for d in duplicates)} "
                              f"in {list(peaks)}; each peak may appear once")
        return [float(p) for p in peaks]

    def _whiplash_pulses(self, config: dict) -> list[PulseSpec]:
        whiplash = config["whiplash"]
        pulses = [PulseSpec(peak_label(p), "triangular", p, whiplash["duration_ms"], whiplash["peak_time_ms"])
                  for p in self._unique_peaks(whiplash["peaks_g"], "whiplash.peaks_g")]
        triangular = {p.label for p in pulses}
        for index, measured in enumerate(config["measured_pulses"]):
            if measured["name"] in triangular:
                raise ConfigError(f"config key 'measured_pulses.{index}.name': '{measured['name']}' is also the "
                                  "label of a triangular pulse of whiplash.peaks_g; choose another name")
            pulses.append(PulseSpec(measured["name"], "measured", file=measured["file"],
                                    scale=float(measured.get("scale", 1.0))))
        for index, generated in enumerate(config.get("generated_pulses", [])):
            pulses.append(self._generated_pulse(generated, f"generated_pulses.{index}",
                                                {p.label for p in pulses}))
        return pulses

    @staticmethod
    def _generated_pulse(entry: dict, key: str, taken: set[str]) -> PulseSpec:
        """The pulse of a ``generated_pulses`` entry, checked by building it once (spine_model.loading.pulses):
        a bad entry stops the run with a message naming its config key."""
        from spine_model.loading.pulses import PulseError
        name, shape = entry.get("name"), entry.get("shape")
        if name in taken:
            raise ConfigError(f"config key '{key}.name': '{name}' is also the label of another whiplash pulse "
                              "(whiplash.peaks_g, measured_pulses or generated_pulses); choose another name")
        if shape not in GENERATED_SHAPES:
            raise ConfigError(f"config key '{key}.shape': expected one of {list(GENERATED_SHAPES)}, got {shape!r}")
        delta_v = entry.get("delta_v_kmh")
        if isinstance(delta_v, bool) or not isinstance(delta_v, (int, float)) or not (math.isfinite(delta_v)
                                                                                     and delta_v > 0):
            raise ConfigError(f"config key '{key}.delta_v_kmh': expected the velocity change as a finite number "
                              f"> 0 [km/h], got {delta_v!r}")
        ramps = {k: entry.get(k) for k in ("rise_ms", "fall_ms")}
        if shape == "half_sine" and any(v is not None for v in ramps.values()):
            raise ConfigError(f"config key '{key}': rise_ms / fall_ms belong to shape 'trapezoid', not '{shape}'")
        if shape == "trapezoid" and any(v is None for v in ramps.values()):
            raise ConfigError(f"config key '{key}': shape 'trapezoid' needs rise_ms and fall_ms [ms] (0 for a step)")
        spec = PulseSpec(name, shape, peak_g=entry.get("peak_g"), duration_ms=entry.get("duration_ms"),
                         delta_v_kmh=entry.get("delta_v_kmh"), **ramps)
        try:
            spec.pulse()
        except PulseError as error:
            raise ConfigError(f"config key '{key}': {error}") from None
        return spec

    def _add(self, case: Case) -> None:
        if any(c.name == case.name for c in self.cases):
            raise ConfigError(f"two cases are named '{case.name}'; check the config's case lists")
        self.cases.append(case)

    # -- queries -----------------------------------------------------------------------------
    def __iter__(self):
        return iter(self.cases)

    def __getitem__(self, name: str) -> Case:
        for case in self.cases:
            if case.name == name:
                return case
        raise KeyError(f"no case '{name}' in this configuration")

    def names(self, family: str | None = None) -> list[str]:
        return [c.name for c in self.family(family)] if family else [c.name for c in self.cases]

    def family(self, family: str) -> list[Case]:
        if family not in FAMILY_OUTPUTS:
            raise KeyError(f"unknown case family '{family}'; known: {sorted(FAMILY_OUTPUTS)}")
        return [c for c in self.cases if c.family == family]

    def names_regex(self, family: str) -> str:
        """Wildcard constraint matching exactly the case names of a family (never matches if empty)."""
        names = self.names(family)
        return "|".join(re.escape(n) for n in names) if names else "(?!)"

    def paths(self, cases, file: str) -> list[str]:
        return [as_case(c).path(file) for c in cases]

    def variant_case(self, family: str, variant: str) -> Case:
        """The case of a family with the given variant (e.g. the flexibility case of a level)."""
        for case in self.family(family):
            if case.variant == variant:
                return case
        raise KeyError(f"no {family} case for '{variant}' in this configuration; "
                       f"known: {[c.variant for c in self.family(family)]}")

    def whiplash_case(self, pulse: PulseSpec, muscles: str = "none") -> Case | None:
        name = f"whiplash_{pulse.label}_{muscles}"
        return next((c for c in self.cases if c.name == name), None)

    @property
    def pulse_cases(self) -> list[Case]:
        """One case per pulse (triangular and measured), muscles off: the paper's Figs 7-13 cases."""
        return [self.whiplash_case(p) for p in self.pulses if self.whiplash_case(p) is not None]

    @property
    def triangular_cases(self) -> list[Case]:
        """Triangular pulses, muscles off (the pulse-level figures 14-18 and finding F11)."""
        return [c for c in self.pulse_cases if c.pulse.kind == "triangular"]

    @property
    def paper_pulse(self) -> PulseSpec | None:
        """The 8.5 g pulse of the paper's detailed results, or None when it is not configured."""
        return next((p for p in self.pulses if p.is_paper_pulse), None)

    def muscle_cases(self, pulse: PulseSpec) -> list[Case]:
        """The cases of one triangular pulse, one per configured muscle state."""
        return [c for c in (self.whiplash_case(pulse, s) for s in self.muscle_states) if c is not None]

    @property
    def table1_cases(self) -> list[Case]:
        """Every triangular pulse in every muscle state: the rows of Table 1 (max disc forces); the
        paper's values exist at 8.5 g only."""
        return [c for p in self.pulses if p.kind == "triangular" for c in self.muscle_cases(p)]

    def case_figures(self) -> list[str]:
        """The figures of the whiplash cases (rule ``figures``): model views, input pulses, one set
        of :data:`PULSE_FIGURE_KINDS` per pulse, Figs 14-18 when a triangular pulse is run, the
        calibration curves and, with two or more muscle states, one muscle comparison per pulse."""
        names = ["fig03_model_views", "fig07_input_pulses"]
        names += [pulse.figure_name(kind) for pulse in self.pulses for kind in PULSE_FIGURE_KINDS]
        if self.triangular_cases:
            names += [f"fig{number}_max_rotation_{level}" for level, number in MAX_ROTATION_FIGURES.items()]
        names += ["calibration_flexion_extension", "calibration_lateral_bending", "calibration_axial_rotation",
                  "calibration_nightingale2007"]
        if len(self.muscle_states) > 1:
            names += [p.figure_name("muscles_kinematics") for p in self.pulses if p.kind == "triangular"]
        return names

    def validation_figures(self) -> list[str]:
        """The figures of the validation and whole-spine cases (rule ``validation_figures``)."""
        return ["fig04_nbdl15g_frontal", "fig04_nbdl15g_frontal_subjects", "fig05_nbdl7g_lateral",
                f"fig06_segment_{self.config['segment']['level'].replace('-', '')}", "ligament_laws",
                "vertical_loading", "fig03_whole_spine_views", "whole_spine_rear_impact",
                "whole_spine_rear_impact_postures", "whole_spine_vertical_loading"]

    @property
    def paper_note(self) -> str | None:
        """Why the paper's 8.5 g results are not compared in this run, or None when they are."""
        if self.paper_pulse is None:
            return (f"The paper's detailed results (its Figs 8-10, Table 1 and findings F01-F18) are at "
                    f"{PAPER_PEAK_G:g} g, which is not in this run's whiplash.peaks_g "
                    f"({', '.join(p.text for p in self.pulses if p.kind == 'triangular')}); "
                    "they are not compared here.")
        return None


# ---------------------------------------------------------------------------------------------
# Configuration slices and package fingerprints (rule params: the rerun triggers)
# ---------------------------------------------------------------------------------------------
_EXCITATION = ("muscles.baseline", "muscles.latency_ms", "muscles.rise_time_ms", "muscles.level")
_TRIANGLE = ("whiplash.duration_ms", "whiplash.peak_time_ms", "whiplash.end_time_ms")
RULE_CONFIG = {
    "calibrate": ("model_overrides", "calibration", "tolerances.calibration_rom_error_deg"),
    "flexibility": ("model_overrides", "calibration"),
    "whiplash": ("model_overrides", "solver", "whiplash.end_time_ms", "whiplash.gravity"),
    "whiplash_muscles": ("model_overrides", "solver", "whiplash.end_time_ms", "whiplash.gravity", "nbdl.controller")
    + _EXCITATION,
    "segment": ("model_overrides", "segment"),
    "sensitivity": ("model_overrides", "solver", "sensitivity") + _TRIANGLE,
    "muscle_sensitivity": ("model_overrides", "solver", "muscles.latency_sensitivity_ms") + _EXCITATION + _TRIANGLE,
    "nbdl_frontal": ("model_overrides", "solver", "nbdl.end_time_ms", "nbdl.gravity", "nbdl.postural_hold",
                     "nbdl.input_cfc", "nbdl.controller", "nbdl.curved_muscle_paths"),
    "lateral": ("model_overrides", "solver", "lateral.peak_g", "lateral.end_time_ms", "lateral.gravity",
                "nbdl.controller", "nbdl.curved_muscle_paths"),
    "vertical": ("model_overrides", "vertical"),
    "thoracolumbar_errors": ("model_overrides",),
    "rear_impact": ("model_overrides", "solver", "whole_spine.end_time_ms", "whole_spine.seat"),
    "whole_spine_consistency": ("model_overrides", "solver", "whole_spine.consistency_peak_g") + _TRIANGLE,
    "whole_spine_vertical": ("model_overrides", "whole_spine.vertical_max_force_N", "whole_spine.vertical_load_steps"),
    "figures": ("model_overrides",),
    "validation_figures": ("model_overrides", "segment.level"),
    "validation": ("model_overrides", "tolerances", "whiplash.duration_ms", "segment.level"),
}
"""The config keys (dotted paths) each rule's script reads; the script gets only these."""


def config_slice(config: dict, paths) -> dict:
    """The parts of ``config`` named by dotted ``paths``, nested as in the config."""
    out: dict = {}
    for path in paths:
        source, target = config, out
        parts = path.split(".")
        for part in parts[:-1]:
            source = source[part]
            target = target.setdefault(part, {})
        target[parts[-1]] = copy.deepcopy(source[parts[-1]])
    return out


def rule_config(config: dict, rule: str) -> dict:
    """The configuration slice of a rule (:data:`RULE_CONFIG`)."""
    if rule not in RULE_CONFIG:
        raise KeyError(f"no configuration slice for rule '{rule}'; add it to RULE_CONFIG")
    return config_slice(config, RULE_CONFIG[rule])


def _module_file(module: str) -> Path | None:
    """The file of a dotted spine_model module name ('mbs.builder', 'cases', '__init__'), or None."""
    if module == "__init__":
        return PACKAGE / "__init__.py"
    path = PACKAGE.joinpath(*module.split("."))
    for candidate in (path.with_suffix(".py"), path / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imported_modules(path: Path) -> set[str]:
    """The spine_model modules (dotted names below the package) a Python file imports, also inside
    functions; a module inside a subpackage brings the subpackage's __init__ along."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found = {"__init__"}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name.partition(".")[2] for a in node.names if a.name.startswith("spine_model.")}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module == "spine_model":
                found |= {a.name for a in node.names}
            elif node.module.startswith("spine_model."):
                base = node.module.partition(".")[2]
                found.add(base)
                found |= {f"{base}.{a.name}" for a in node.names}
    parents = {".".join(m.split(".")[:k]) for m in found for k in range(1, m.count(".") + 1)}
    return {m for m in found | parents if _module_file(m) is not None}


@lru_cache(maxsize=None)
def _module_closure(module: str) -> frozenset[str]:
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        todo.extend(_imported_modules(_module_file(name)) - seen)
    return frozenset(seen)


def source_fingerprint(script: Path) -> str:
    """SHA-256 (first 16 hex digits) of the spine_model modules ``script`` imports, directly or
    through other modules, and of every package data table (spine_model/model/data/): a rule whose
    fingerprint param changed is rerun by Snakemake's params trigger. File contents only, so the
    value is the same on every machine and checkout."""
    modules = {"__init__"}
    for module in _imported_modules(Path(script)):
        modules |= _module_closure(module)
    files = sorted(_module_file(m) for m in modules)
    files += sorted(p for p in DATA_DIR.rglob("*") if p.is_file())
    digest = hashlib.sha256()
    for path in files:
        digest.update(path.relative_to(PACKAGE).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()[:16]
