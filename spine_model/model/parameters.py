"""Model parameters as data: tables with unit, range and source per value, overrides by name.

A model is the union of
- ``data/parameters.csv``: scalar parameters (name, value, unit, min, max, source),
- ``data/calibrated_parameters.csv``: the calibrated scalars written by :mod:`spine_model.calibration.cervical`,
- ``data/articulation_nodes.csv``: the moment-angle nodes of the upper cervical articulations,
- ``data/bodies.csv``, ``data/landmarks.csv``, ``data/joints.csv``: inertia and geometry derived
  from the OpenSim HYOID model by ``derivation/geometry.py``.

:func:`resolve_model` applies overrides (``{"disc.C3-C4.k_flexion": 2.0, ...}``), rejects unknown
names and out-of-range values, and returns a :class:`ResolvedModel`, which can be written to YAML
beside the results so every result traces to the exact parameters that made it.
"""
from __future__ import annotations

import copy
import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

DATA_DIR = Path(__file__).resolve().parent / "data"

BODIES = ["C0", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1"]
LEVELS = [f"{u}-{l}" for u, l in zip(BODIES[:-1], BODIES[1:])]  # C0-C1 ... C7-T1
DISC_LEVELS = LEVELS[2:]  # C2-C3 ... C7-T1: no disc at C0-C1 and C1-C2
# whole spine: the cervical list plus T2-T12, L1-L5 and the sacrum, named S1 in the model (the
# thoracolumbar tables call it 'sacrum'; resolve_model renames it so that the level is L5-S1)
THORACIC_BODIES = [f"T{i}" for i in range(2, 13)]
LUMBAR_BODIES = [f"L{i}" for i in range(1, 6)]
WHOLE_SPINE_BODIES = BODIES + THORACIC_BODIES + LUMBAR_BODIES + ["S1"]
WHOLE_SPINE_LEVELS = [f"{u}-{l}" for u, l in zip(WHOLE_SPINE_BODIES[:-1], WHOLE_SPINE_BODIES[1:])]
# T1-T2 ... L5-S1: one 6-DOF linear viscoelastic disc bushing per level plus the ligaments where
# their landmarks exist (THORACOLUMBAR_LIGAMENT_LEVELS) and, at thoracic levels, the rib cage
THORACOLUMBAR_LEVELS = WHOLE_SPINE_LEVELS[len(LEVELS):]
# T1-T2 ... L4-L5: ALL, PLL, LF, ISL, SSL (and JC where facet landmarks exist); not L5-S1, whose
# sacrum landmarks are the S1 end plate only (coarse mesh, see thoracolumbar_provenance.yaml)
THORACOLUMBAR_LIGAMENT_LEVELS = THORACOLUMBAR_LEVELS[:-1]
THORACIC_LEVELS = THORACOLUMBAR_LEVELS[:11]  # T1-T2 ... T11-T12
# levels whose two vertebrae both carry a rib joined to the sternum (ribs 1-10): the rib-cage factor
RIB_CAGE_LEVELS = THORACOLUMBAR_LEVELS[:9]  # T1-T2 ... T9-T10
SACRUM_TABLE_NAME = "sacrum"
ARTICULATION_LEVELS = LEVELS[:2]
LIGAMENT_TYPES = ["ALL", "PLL", "LF", "JC", "ISL", "SSL"]
DIRECTIONS = ["flexion_extension", "lateral_bending", "axial_rotation"]

PARAMETER_COLUMNS = ["name", "value", "unit", "min", "max", "source"]
THORACOLUMBAR_CALIBRATED = "thoracolumbar_calibrated_parameters.csv"


class ModelParameterError(ValueError):
    """A parameter table or override is invalid; the message names the file / key and the expectation."""


@dataclass
class Parameter:
    name: str
    value: float
    unit: str
    min: float
    max: float
    source: str

    def check(self, origin: str) -> None:
        if not (isinstance(self.value, (int, float)) and math.isfinite(self.value)):
            raise ModelParameterError(f"{origin}: parameter '{self.name}' must be a finite number, got {self.value!r}")
        if not (self.min <= self.value <= self.max):
            raise ModelParameterError(
                f"{origin}: parameter '{self.name}' = {self.value} {self.unit} is outside its allowed range "
                f"[{self.min}, {self.max}] {self.unit}")


def read_parameter_table(path: Path) -> dict[str, Parameter]:
    """Read a parameter CSV; every row needs name, finite value, unit, min, max and a non-empty source."""
    path = Path(path)
    try:
        table = pd.read_csv(path, comment="#", dtype={"name": str, "unit": str, "source": str})
    except FileNotFoundError:
        raise ModelParameterError(f"{path}: parameter table not found") from None
    missing = [c for c in PARAMETER_COLUMNS if c not in table.columns]
    if missing:
        raise ModelParameterError(f"{path}: missing columns {missing}; expected {PARAMETER_COLUMNS}")
    parameters: dict[str, Parameter] = {}
    for row_index, row in table.iterrows():
        origin = f"{path}, data row {row_index + 1} ('{row['name']}')"
        if not isinstance(row["source"], str) or not row["source"].strip():
            raise ModelParameterError(f"{origin}: every parameter needs a source")
        if not isinstance(row["unit"], str) or not row["unit"].strip():
            raise ModelParameterError(f"{origin}: every parameter needs a unit ('-' if dimensionless)")
        try:
            parameter = Parameter(str(row["name"]), float(row["value"]), row["unit"].strip(),
                                  float(row["min"]), float(row["max"]), row["source"].strip())
        except (TypeError, ValueError):
            raise ModelParameterError(f"{origin}: value, min and max must be numbers") from None
        parameter.check(origin)
        if parameter.name in parameters:
            raise ModelParameterError(f"{origin}: duplicate parameter name")
        parameters[parameter.name] = parameter
    return parameters


OVERRIDDEN = " [overridden]"
"""Appended to the source of an overridden parameter in a model file."""


@dataclass
class ResolvedModel:
    """All parameters after overrides, plus the geometric tables; what the builder consumes."""

    parameters: dict[str, Parameter]
    bodies: pd.DataFrame
    landmarks: pd.DataFrame
    joints: pd.DataFrame
    articulation_nodes: pd.DataFrame
    overrides: dict[str, float] = field(default_factory=dict)
    # posterior bony contact sites (data/bony_contacts.csv, derivation/bony_contacts.py);
    # empty: no bony contacts
    bony_contacts: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=BONY_CONTACT_COLUMNS))

    def value(self, name: str) -> float:
        try:
            return self.parameters[name].value
        except KeyError:
            raise ModelParameterError(_unknown_message(name, self.parameters)) from None

    def __post_init__(self):
        # point lookups by key: the builder asks for dozens of them per build, and the
        # calibration builds the model hundreds of times
        self._landmark_points = _unique_points(self.landmarks, ["body", "landmark"], "landmarks.csv")
        self._joint_points = _unique_points(self.joints, ["level"], "joints.csv")
        # body rows by name (a DataFrame filter per lookup was 2.5 ms; the whole-spine cases ask
        # thousands of times): table mass [kg], CG [m], inertia [kg m^2]; None marks a duplicate name
        self._body_rows: dict[str, tuple | None] = {}
        for row in self.bodies.itertuples(index=False):
            inertia = np.array([[row.Ixx_kgm2, row.Ixy_kgm2, row.Ixz_kgm2],
                                [row.Ixy_kgm2, row.Iyy_kgm2, row.Iyz_kgm2],
                                [row.Ixz_kgm2, row.Iyz_kgm2, row.Izz_kgm2]], dtype=float)
            entry = (float(row.mass_kg), np.array([row.cg_x_m, row.cg_y_m, row.cg_z_m], dtype=float), inertia)
            self._body_rows[row.body] = None if row.body in self._body_rows else entry

    def landmark(self, body: str, landmark: str) -> np.ndarray:
        try:
            return self._landmark_points[(body, landmark)].copy()
        except KeyError:
            raise ModelParameterError(f"landmarks.csv: no landmark '{landmark}' on {body}") from None

    def has_landmark(self, body: str, landmark: str) -> bool:
        return (body, landmark) in self._landmark_points

    def joint_centre(self, level: str) -> np.ndarray:
        try:
            return self._joint_points[(level,)].copy()
        except KeyError:
            raise ModelParameterError(f"joints.csv: no row for level {level}") from None

    def body(self, name: str) -> dict:
        entry = self._body_rows.get(name)
        if entry is None:
            raise ModelParameterError(f"bodies.csv: expected exactly one row for body {name}")
        table_mass, cg, inertia = entry
        mass_name = f"body.{name}.mass"
        mass = self.value(mass_name) if mass_name in self.parameters else table_mass
        # an overridden mass scales the inertia with it (same shape, same density distribution)
        return {"mass": mass, "cg": cg.copy(), "inertia": inertia * (mass / table_mass)}

    def articulation_law(self, level: str, axis: str) -> tuple[np.ndarray, np.ndarray]:
        rows = self.articulation_nodes[(self.articulation_nodes["level"] == level)
                                       & (self.articulation_nodes["axis"] == axis)].sort_values("angle_rad")
        if len(rows) < 3:
            raise ModelParameterError(f"articulation_nodes.csv: no law for level {level}, axis {axis}")
        scale = self.value(f"articulation.{level}.{axis}.stiffness_scale")
        return rows["angle_rad"].to_numpy(float), scale * rows["moment_Nm"].to_numpy(float)

    def to_dict(self) -> dict:
        """Plain-data view (for YAML): every parameter with value, unit, source; overrides marked."""
        return {
            "overrides": dict(self.overrides),
            "parameters": {n: {"value": p.value, "unit": p.unit, "min": p.min, "max": p.max,
                               "source": p.source + (OVERRIDDEN if n in self.overrides else "")}
                           for n, p in sorted(self.parameters.items())},
            "bodies": self.bodies.to_dict(orient="records"),
            "joints": self.joints.to_dict(orient="records"),
            "landmarks": self.landmarks.to_dict(orient="records"),
            "articulation_nodes": self.articulation_nodes.to_dict(orient="records"),
            "bony_contacts": self.bony_contacts.to_dict(orient="records"),
        }

    def with_values(self, values: Mapping[str, "float | Parameter"]) -> "ResolvedModel":
        """A copy with the named parameters set (the calibrations' trial models): a number keeps the
        parameter's unit, range and source; a :class:`Parameter` is set as it is (added if new). The
        copy shares the geometry tables and lookups with this model."""
        updated = copy.copy(self)
        updated.parameters = dict(self.parameters)
        for name, value in values.items():
            if isinstance(value, Parameter):
                updated.parameters[name] = value
            else:
                parameter = copy.copy(updated.parameters[name])
                parameter.value = float(value)
                updated.parameters[name] = parameter
        return updated

    @classmethod
    def from_dict(cls, data: dict, origin: str = "model file") -> "ResolvedModel":
        """The model of :meth:`to_dict` (a case's model.yaml): the same parameters and tables."""
        try:
            parameters = {}
            for name, entry in data["parameters"].items():
                source = str(entry["source"])
                if name in data["overrides"] and source.endswith(OVERRIDDEN):
                    source = source[:-len(OVERRIDDEN)]
                parameters[name] = Parameter(name, float(entry["value"]), str(entry["unit"]), float(entry["min"]),
                                             float(entry["max"]), source)
            contacts = pd.DataFrame(data["bony_contacts"])
            return cls(parameters=parameters, bodies=pd.DataFrame(data["bodies"]),
                       landmarks=pd.DataFrame(data["landmarks"]), joints=pd.DataFrame(data["joints"]),
                       articulation_nodes=pd.DataFrame(data["articulation_nodes"]),
                       overrides={k: float(v) for k, v in data["overrides"].items()},
                       bony_contacts=contacts if len(contacts) else pd.DataFrame(columns=BONY_CONTACT_COLUMNS))
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise ModelParameterError(f"{origin}: not a resolved model ({type(exc).__name__}: {exc})") from None



def _unique_points(table: pd.DataFrame, keys: list[str], origin: str) -> dict[tuple, np.ndarray]:
    """{key tuple: xyz [m]}; a duplicated key is an error naming the table."""
    points: dict[tuple, np.ndarray] = {}
    for row in table.itertuples(index=False):
        key = tuple(getattr(row, k) for k in keys)
        if key in points:
            raise ModelParameterError(f"{origin}: duplicate row for {key}")
        points[key] = np.array([row.x_m, row.y_m, row.z_m], dtype=float)
    return points


def _unknown_message(name: str, known: Mapping) -> str:
    close = difflib.get_close_matches(name, list(known), n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return f"unknown model parameter '{name}'{hint}"


def load_base_parameters(data_dir: Path = DATA_DIR, calibrated: Path | None = None) -> dict[str, Parameter]:
    """Base table plus the calibrated table (``calibrated`` path, default the packaged one)."""
    parameters = read_parameter_table(Path(data_dir) / "parameters.csv")
    calibrated_path = Path(calibrated) if calibrated is not None else Path(data_dir) / "calibrated_parameters.csv"
    # the thoracolumbar fit (spine_model.calibration.thoracolumbar) is its own table: the cervical
    # calibration step of the pipeline writes the cervical table only
    for path in (calibrated_path, Path(data_dir) / THORACOLUMBAR_CALIBRATED):
        if path.exists():
            for name, parameter in read_parameter_table(path).items():
                if name in parameters:
                    raise ModelParameterError(f"{path}: '{name}' is also defined in an earlier parameter table")
                parameters[name] = parameter
    return parameters


def read_articulation_nodes(source: Path | pd.DataFrame) -> pd.DataFrame:
    """Read (or check, if given a DataFrame) the articulation node table."""
    from spine_model.laws import tissue as laws
    if isinstance(source, pd.DataFrame):
        path, nodes = "articulation nodes", source
    else:
        path = Path(source)
        if not path.exists():
            raise ModelParameterError(f"{path}: articulation node table not found (run the calibration step)")
        nodes = pd.read_csv(path, comment="#")
    for column in ["level", "axis", "angle_rad", "moment_Nm", "source"]:
        if column not in nodes.columns:
            raise ModelParameterError(f"{path}: missing column '{column}'")
    for (level, axis), group in nodes.groupby(["level", "axis"]):
        group = group.sort_values("angle_rad")
        try:
            laws.check_articulation_nodes(group["angle_rad"], group["moment_Nm"], f"{path}: {level} {axis}")
        except ValueError as error:
            raise ModelParameterError(str(error)) from None
    return nodes


BONY_CONTACT_COLUMNS = ["level", "upper", "lower", "side", "x_m", "y_m", "z_m", "normal_x", "normal_y", "normal_z",
                        "gap_m"]


def read_bony_contacts(path: Path) -> pd.DataFrame:
    """The posterior bony contact table (one row per contact site), checked: required columns, finite
    numbers, unit normals, gaps >= 0, one row per (level, side). A missing file means no contacts."""
    path = Path(path)
    if not path.exists():
        return pd.DataFrame(columns=BONY_CONTACT_COLUMNS)
    table = pd.read_csv(path)
    missing = [c for c in BONY_CONTACT_COLUMNS if c not in table.columns]
    if missing:
        raise ModelParameterError(f"{path}: missing columns {missing}")
    numbers = table[BONY_CONTACT_COLUMNS[4:]]
    for line, row in enumerate(numbers.itertuples(index=False), start=2):
        values = np.array(row, dtype=float)
        if not np.all(np.isfinite(values)):
            raise ModelParameterError(f"{path}: line {line}: non-finite value")
        if abs(np.linalg.norm(values[3:6]) - 1.0) > 1e-5:
            raise ModelParameterError(f"{path}: line {line}: normal_x/y/z must be a unit vector")
        if values[6] < 0.0:
            raise ModelParameterError(f"{path}: line {line}: gap_m must be >= 0, got {values[6]}")
    duplicated = table.duplicated(["level", "side"])
    if duplicated.any():
        raise ModelParameterError(f"{path}: line {int(np.argmax(duplicated)) + 2}: duplicate (level, side)")
    return table


def read_geometry_tables(data_dir: Path = DATA_DIR) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Bodies and landmarks of the whole spine: the cervical tables (bodies.csv, landmarks.csv)
    followed by the thoracolumbar ones (T2-T12, L1-L5, sacrum renamed S1), if present."""
    data_dir = Path(data_dir)
    bodies = pd.read_csv(data_dir / "bodies.csv")
    landmarks = pd.read_csv(data_dir / "landmarks.csv")
    tl_bodies_path = data_dir / "thoracolumbar_bodies.csv"
    tl_landmarks_path = data_dir / "thoracolumbar_landmarks.csv"
    if tl_bodies_path.exists() and tl_landmarks_path.exists():
        tl_bodies = pd.read_csv(tl_bodies_path).replace({"body": {SACRUM_TABLE_NAME: "S1"}})
        tl_landmarks = pd.read_csv(tl_landmarks_path).replace({"body": {SACRUM_TABLE_NAME: "S1"}})
        clash = sorted(set(tl_bodies["body"]) & set(bodies["body"]))
        if clash:
            raise ModelParameterError(f"{tl_bodies_path}: bodies {clash} are also in bodies.csv")
        bodies = pd.concat([bodies, tl_bodies[bodies.columns]], ignore_index=True)
        landmarks = pd.concat([landmarks, tl_landmarks[landmarks.columns]], ignore_index=True)
    return bodies, landmarks


def resolve_model(overrides: Mapping[str, float] | None = None, data_dir: Path = DATA_DIR,
                  calibrated: Path | None = None,
                  articulation_nodes: Path | pd.DataFrame | None = None) -> ResolvedModel:
    """Load the model tables, apply ``overrides`` by parameter name and validate the result."""
    parameters = copy.deepcopy(load_base_parameters(data_dir, calibrated))
    applied: dict[str, float] = {}
    for name, value in (overrides or {}).items():
        if name not in parameters:
            raise ModelParameterError(_unknown_message(name, parameters) + " (in model overrides)")
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise ModelParameterError(f"model override '{name}': expected a number, got {value!r}") from None
        parameters[name].value = value
        parameters[name].check("model overrides")
        applied[name] = value
    data_dir = Path(data_dir)
    nodes_source = articulation_nodes if articulation_nodes is not None else data_dir / "articulation_nodes.csv"
    bodies, landmarks = read_geometry_tables(data_dir)
    model = ResolvedModel(
        parameters=parameters,
        bodies=bodies,
        landmarks=landmarks,
        joints=pd.read_csv(data_dir / "joints.csv"),
        articulation_nodes=read_articulation_nodes(nodes_source),
        overrides=applied,
        bony_contacts=read_bony_contacts(data_dir / "bony_contacts.csv"),
    )
    return model
