"""The model declaration: every body and element of a model as plain data, independent of Exudyn.

:func:`define` turns a resolved model (parameter tables and geometry, :mod:`spine_model.model.parameters`)
and the model choices of a case (:class:`ModelChoices`: which bodies, ligaments and facets on or off,
the rib cage, extra postural stiffness) into a :class:`ModelDefinition`: the bodies (mass, CG,
inertia) and, per level, the disc bushing (centre, frame, 6x6 stiffness and damping) or the
upper-cervical articulation (centre, tabulated laws), the ligaments, facet contacts and posterior
bony contacts with their resolved law parameters. :func:`spine_model.mbs.builder.build` builds the
Exudyn system from it and nothing else; a case writes it, with the resolved model it came from, to
its ``model.yaml`` (:func:`write_model_file`), which post-processing reads back
(:func:`read_model_file`) without Exudyn. The muscles are not part of it yet: they are declared by
their tables (spine_model/model/data/muscles.csv, muscle_paths.csv) and built by
:class:`spine_model.mbs.musculature.Musculature`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from spine_model.io import atomic_write_text
from spine_model.laws import tissue as laws
from spine_model.model.parameters import (ARTICULATION_LEVELS, BODIES, DISC_LEVELS, RIB_CAGE_LEVELS,
                                          THORACOLUMBAR_LEVELS, THORACOLUMBAR_LIGAMENT_LEVELS, WHOLE_SPINE_BODIES,
                                          ModelParameterError, ResolvedModel)


# (type, upper landmark, lower landmark) per ligament; JC is one capsule per side
LIGAMENT_ATTACHMENTS = [
    ("ALL", "body_anterior_inferior", "body_anterior_superior"),
    ("PLL", "body_posterior_inferior", "posterior_wall_superior"),
    ("LF", "lamina_middle", "lamina_superior"),
    ("ISL", "spinous_inferior", "spinous_superior"),
    ("SSL", "spinous_tip", "spinous_tip"),
    ("JC_left", "facet_inferior_left", "facet_superior_left"),
    ("JC_right", "facet_inferior_right", "facet_superior_right"),
]


# facet joints: frictionless contact at the midpoint of the facet centres, normal = the lower
# vertebra's superior facet normal (landmarks facet_superior_normal_<side>)
FACET_SIDES = ["left", "right"]


AXES = ["x", "y", "z"]


# lower end-plate landmark of disc_frame where it is not endplate_superior_centre: the sacrum's
# coarse-mesh end-plate midpoint lies anterior of L5 (thoracolumbar provenance), so the L5-S1 disc
# uses the foot of the perpendicular from L5's inferior end-plate centre on the S1 end-plate line
LOWER_ENDPLATE_LANDMARK = {"S1": "endplate_superior_below_L5"}  # rotation axes: x lateral bending (+ = right), y flexion (+), z axial rotation (+ = left)


@dataclass
class Ligament:
    level: str
    kind: str  # ALL, PLL, LF, ISL, SSL, JC_left, JC_right
    law_type: str  # ALL ... JC (parameter family)
    upper: str
    lower: str
    upper_point: np.ndarray  # global position at t = 0 [m]
    lower_point: np.ndarray
    reference_length: float  # [m], geometric length at t = 0 plus the level's slack (ALL: all_slack)
    stiffness: float  # [N/m] linear region
    toe_elongation: float  # [m]
    damping_time: float  # [s]
    failure_elongation: float  # [m]
    object_index: int = -1


def disc_frame(model: ResolvedModel, upper: str, lower: str) -> tuple[np.ndarray, np.ndarray]:
    """Disc centre and frame, defined relative to the upper vertebra (as in the paper).

    z axis: normal (sagittal plane, pointing up) to the upper vertebra's inferior end-plate line
    (posterior-inferior -> anterior-inferior rim); centre: half the end-plate gap below the
    upper inferior end-plate centre along z. The upper vertebra's inferior end plate is used
    because the coarse HYOID meshes truncate the posterior-superior corners (geometry provenance).
    """
    top = model.landmark(upper, "endplate_inferior_centre")
    bottom = model.landmark(lower, LOWER_ENDPLATE_LANDMARK.get(lower, "endplate_superior_centre"))
    plate = model.landmark(upper, "body_anterior_inferior") - model.landmark(upper, "body_posterior_inferior")
    plate[1] = 0.0
    plate /= np.linalg.norm(plate)
    axis_z = np.array([-plate[2], 0.0, plate[0]])
    gap = float((top - bottom) @ axis_z)
    if gap <= 0.0:
        raise ModelParameterError(f"landmarks.csv: the end plates of {upper}-{lower} overlap (gap {gap * 1e3:.2f} mm)")
    axis_y = np.array([0.0, 1.0, 0.0])
    axis_x = np.cross(axis_y, axis_z)
    return top - 0.5 * gap * axis_z, np.column_stack([axis_x, axis_y, axis_z])


def thoracolumbar_disc_stiffness(model: ResolvedModel, level: str, rib_cage: bool = True) -> np.ndarray:
    """6x6 stiffness of a thoracolumbar disc bushing (T1-T2 ... L5-S1) in its disc frame.

    Per-level rotational and axial disc stiffnesses from the thoracolumbar calibration
    (data/thoracolumbar_calibrated_parameters.csv: fitted so that disc + ligaments reproduce the
    segment data), shear = disc.thoracolumbar.shear_fraction x axial. At RIB_CAGE_LEVELS the rib
    cage (``rib_cage``; the fitted values are those of isolated segments) adds
    (thoracic.rib_cage_factor - 1) x the level's linear whole-segment stiffness segment.<level>.k_*
    to the rotational stiffnesses, i.e. the whole segment becomes about factor x stiffer.
    """
    if level not in THORACOLUMBAR_LEVELS:
        raise ModelParameterError(f"{level} is not a thoracolumbar level")
    k_axial = model.value(f"disc.{level}.k_axial")
    k_shear = model.value("disc.thoracolumbar.shear_fraction") * k_axial
    rib_share = model.value("thoracic.rib_cage_factor") - 1.0 if (rib_cage and level in RIB_CAGE_LEVELS) else 0.0
    rotational = [model.value(f"disc.{level}.{name}") + rib_share * model.value(f"segment.{level}.{name}")
                  if rib_share else model.value(f"disc.{level}.{name}")
                  for name in ("k_lateral_bending", "k_flexion", "k_axial_rotation")]
    return laws.disc_stiffness_matrix(k_shear, k_shear, k_axial, *rotational)


def ligament_kinds(level: str) -> list[tuple[str, str, str]]:
    """The (kind, upper landmark, lower landmark) ligaments of a level: all of LIGAMENT_ATTACHMENTS at
    the cervical disc levels; at T1-T2 ... L4-L5 the five midline ligaments ALL, PLL, LF, ISL, SSL;
    none elsewhere. No thoracolumbar JC: in the registered MyoTorso meshes the paired facet centres
    lie 0.2-3.7 mm apart (the articular processes overlap by up to 4 mm), too close to give capsule
    fibres a length (thoracolumbar_provenance.yaml, facets)."""
    if level in DISC_LEVELS:
        return list(LIGAMENT_ATTACHMENTS)
    if level not in THORACOLUMBAR_LIGAMENT_LEVELS:
        return []
    return [attachment for attachment in LIGAMENT_ATTACHMENTS if not attachment[0].startswith("JC")]


def ligament_definitions(model: ResolvedModel, levels: list[str]) -> list[Ligament]:
    """All ligaments of the given disc levels with their resolved law parameters."""
    ligaments = []
    for level in levels:
        upper, lower = level.split("-")
        # thoracolumbar levels: one assumed stiffness scale (parameters.csv ligament.thoracolumbar.*);
        # the slacks are calibrated where the data identify them (lumbar flexion/extension), else assumed
        key = level if level in DISC_LEVELS else "thoracolumbar"
        scale = model.value(f"ligament.{key}.stiffness_scale")
        calibrated = f"ligament.{level}.slack" in model.parameters
        slack = model.value(f"ligament.{level}.slack" if calibrated else "ligament.thoracolumbar.slack")
        anterior_slack = model.value(f"ligament.{level}.all_slack") if calibrated else slack
        for kind, upper_landmark, lower_landmark in ligament_kinds(level):
            law_type = kind.split("_")[0]
            p_upper = model.landmark(upper, upper_landmark)
            p_lower = model.landmark(lower, lower_landmark)
            length = float(np.linalg.norm(p_upper - p_lower))
            if length < 5e-4:
                raise ModelParameterError(f"landmarks.csv: {kind} of {level} has a reference length of "
                                          f"{length * 1e3:.2f} mm; attachments must be >= 0.5 mm apart")
            ligaments.append(Ligament(
                level=level, kind=kind, law_type=law_type, upper=upper, lower=lower,
                upper_point=p_upper, lower_point=p_lower,
                reference_length=length + (anterior_slack if law_type == "ALL" else slack),
                stiffness=scale * model.value(f"ligament.{law_type}.stiffness"),
                toe_elongation=model.value(f"ligament.{law_type}.toe_elongation"),
                damping_time=model.value("ligament.damping_time"),
                failure_elongation=model.value(f"ligament.{law_type}.failure_elongation")))
    return ligaments


@dataclass
class FacetContact:
    level: str
    side: str
    upper: str
    lower: str
    point: np.ndarray  # contact point (global, t = 0) [m]
    frame: np.ndarray  # 3x3, columns = contact axes (z = facet normal of the lower vertebra)
    gap: float  # [m] closure before the surfaces touch
    stiffness: float  # [N/m]
    toe_closure: float  # [m]
    damping_time: float  # [s]
    object_index: int = -1


# [m] paired facet centres farther apart than this are not one joint in the geometry tables: T1's
# inferior facets (cervical method, landmarks.csv) lie 14 mm from T2's superior ones (contact method)
FACET_PAIR_MAX_DISTANCE = 0.005


def has_facets(model: ResolvedModel, level: str) -> bool:
    """Facet contacts exist at the cervical disc levels and at the thoracolumbar levels whose
    landmark table has both facet centres and the lower facet normal on each side, with the paired
    centres within FACET_PAIR_MAX_DISTANCE (T2-T3 ... L4-L5; not T1-T2, not L5-S1)."""
    if level in DISC_LEVELS:
        return True
    if level not in THORACOLUMBAR_LEVELS:
        return False
    upper, lower = level.split("-")
    for side in FACET_SIDES:
        names = [(upper, f"facet_inferior_{side}"), (lower, f"facet_superior_{side}"),
                 (lower, f"facet_superior_normal_{side}")]
        if not all(model.has_landmark(*name) for name in names):
            return False
        distance = np.linalg.norm(model.landmark(*names[0]) - model.landmark(*names[1]))
        if distance > FACET_PAIR_MAX_DISTANCE:
            return False
    return True


def facet_definitions(model: ResolvedModel, levels: list[str]) -> list[FacetContact]:
    contacts = []
    for level in levels:
        upper, lower = level.split("-")
        # thoracolumbar levels: one assumed gap (parameters.csv facet.thoracolumbar.gap)
        gap_name = f"facet.{level}.gap" if level in DISC_LEVELS else "facet.thoracolumbar.gap"
        for side in FACET_SIDES:
            point = 0.5 * (model.landmark(upper, f"facet_inferior_{side}") + model.landmark(lower, f"facet_superior_{side}"))
            normal = model.landmark(lower, f"facet_superior_normal_{side}")
            normal = normal / np.linalg.norm(normal)
            axis_x = np.cross([0.0, 1.0, 0.0], normal)
            axis_x /= np.linalg.norm(axis_x)
            frame = np.column_stack([axis_x, np.cross(normal, axis_x), normal])
            contacts.append(FacetContact(
                level=level, side=side, upper=upper, lower=lower, point=point, frame=frame,
                gap=model.value(gap_name), stiffness=model.value("facet.stiffness"),
                toe_closure=model.value("facet.toe_closure"), damping_time=model.value("facet.damping_time")))
    return contacts


def bony_contact_definitions(model: ResolvedModel, levels: list[str]) -> list[FacetContact]:
    """Posterior bony contacts (data/bony_contacts.csv, derivation/bony_contacts.py) between
    the bodies of ``levels``: where the laminae / spinous processes (C7-T1: articular
    processes) of the meshes meet in extension. Each is a compression-only contact on a plane fixed
    in the lower vertebra, with the facet law (facet.stiffness, toe_closure, damping_time) and the
    table's gap plus ``bony_contact.extra_gap``. They stop the unlimited sliding that the
    infinite-plane facets allow in extension."""
    extra_gap = model.value("bony_contact.extra_gap")
    contacts = []
    for row in model.bony_contacts.itertuples(index=False):
        if row.level not in levels:
            continue
        normal = np.array([row.normal_x, row.normal_y, row.normal_z], dtype=float)
        normal /= np.linalg.norm(normal)
        # in-plane axes: any pair orthogonal to the normal (the contact is frictionless)
        helper = np.array([0.0, 1.0, 0.0]) if abs(normal[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
        axis_x = np.cross(helper, normal)
        axis_x /= np.linalg.norm(axis_x)
        contacts.append(FacetContact(
            level=row.level, side=row.side, upper=row.upper, lower=row.lower,
            point=np.array([row.x_m, row.y_m, row.z_m], dtype=float),
            frame=np.column_stack([axis_x, np.cross(normal, axis_x), normal]),
            gap=float(row.gap_m) + extra_gap, stiffness=model.value("facet.stiffness"),
            toe_closure=model.value("facet.toe_closure"), damping_time=model.value("facet.damping_time")))
    return contacts


def articulation_laws(model: ResolvedModel, level: str) -> dict:
    laws_by_axis = {axis: model.articulation_law(level, axis) for axis in AXES}
    return {"laws": laws_by_axis,
            "k_translation": model.value("articulation.k_translation"),
            "damping_time": model.value("articulation.damping_time")}


# ---------------------------------------------------------------------------------------------
# The declaration
# ---------------------------------------------------------------------------------------------
@dataclass
class ModelChoices:
    """The model choices of a case (the rest of a build is loading: spine_model.mbs.builder.BuildOptions)."""

    bodies: tuple[str, ...] = tuple(BODIES)  # contiguous, head first
    ligaments: bool = True  # ligaments, facets and bony contacts (False: discs and articulations only)
    # thoracic levels T1-T2 ... T9-T10: rotational stiffnesses x thoracic.rib_cage_factor (the rib
    # cage, not a body of the model); False for isolated motion segments as tested in vitro
    rib_cage: bool = True
    # extra rotational stiffness [Nm/rad] about the disc-frame x, y, z axes added to a thoracolumbar
    # bushing, per level (the trunk muscles' postural stiffness, spine_model.cases.whole_spine.postural_stiffness)
    level_rotational_stiffness: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class BodyDefinition:
    name: str
    mass: float  # [kg]
    cg: np.ndarray  # [m], global, reference posture
    inertia: np.ndarray  # 3x3 [kg m^2] about the CG, global axes


@dataclass
class DiscDefinition:
    """A linear viscoelastic 6-DOF bushing (cervical or thoracolumbar disc) in its disc frame."""

    level: str
    upper: str
    lower: str
    centre: np.ndarray  # [m], global
    frame: np.ndarray  # 3x3, columns = disc axes (z along the upper vertebra's end-plate normal)
    stiffness: np.ndarray  # 6x6 [N/m, Nm/rad]
    damping: np.ndarray  # 6x6 [N s/m, Nm s/rad]


@dataclass
class ArticulationDefinition:
    """An upper cervical articulation (C0-C1, C1-C2): tabulated moment-angle laws per axis."""

    level: str
    upper: str
    lower: str
    centre: np.ndarray  # [m], global joint centre
    angles: dict[str, np.ndarray]  # axis x / y / z -> nodes [rad]
    moments: dict[str, np.ndarray]  # axis -> nodes [Nm] (stiffness scale applied)
    k_translation: float  # [N/m]
    damping_time: float  # [s]

    def law(self) -> dict:
        """The law in the form of :func:`articulation_laws`."""
        return {"laws": {axis: (self.angles[axis], self.moments[axis]) for axis in AXES},
                "k_translation": self.k_translation, "damping_time": self.damping_time}


@dataclass
class ModelDefinition:
    """Everything the builder creates, as plain data (see the module docstring)."""

    choices: ModelChoices
    bodies: list[BodyDefinition]
    discs: list[DiscDefinition]
    articulations: list[ArticulationDefinition]
    ligaments: list[Ligament]
    facets: list[FacetContact]
    bony_contacts: list[FacetContact]

    @property
    def levels(self) -> list[str]:
        names = [b.name for b in self.bodies]
        return [f"{u}-{l}" for u, l in zip(names[:-1], names[1:])]

    def body(self, name: str) -> BodyDefinition:
        for body in self.bodies:
            if body.name == name:
                return body
        raise ModelParameterError(f"model definition: no body {name}")

    def level_frame(self, level: str) -> tuple[np.ndarray, np.ndarray]:
        """(centre, frame) of a level's element: the disc frame, or the articulation centre with the
        global axes."""
        for element in self.discs:
            if element.level == level:
                return element.centre.copy(), element.frame.copy()
        for element in self.articulations:
            if element.level == level:
                return element.centre.copy(), np.eye(3)
        raise ModelParameterError(f"model definition: no element at level {level}")

    def to_dict(self) -> dict:
        return _plain(dataclasses.asdict(self))

    @classmethod
    def from_dict(cls, data: dict, origin: str = "model definition") -> "ModelDefinition":
        try:
            choices = ModelChoices(bodies=tuple(data["choices"]["bodies"]), ligaments=bool(data["choices"]["ligaments"]),
                                   rib_cage=bool(data["choices"]["rib_cage"]),
                                   level_rotational_stiffness={k: np.asarray(v, dtype=float) for k, v in
                                                               data["choices"]["level_rotational_stiffness"].items()})
            return cls(
                choices=choices,
                bodies=[_array_fields(BodyDefinition, b, ("cg", "inertia")) for b in data["bodies"]],
                discs=[_array_fields(DiscDefinition, d, ("centre", "frame", "stiffness", "damping")) for d in data["discs"]],
                articulations=[ArticulationDefinition(
                    level=a["level"], upper=a["upper"], lower=a["lower"], centre=np.asarray(a["centre"], dtype=float),
                    angles={k: np.asarray(v, dtype=float) for k, v in a["angles"].items()},
                    moments={k: np.asarray(v, dtype=float) for k, v in a["moments"].items()},
                    k_translation=float(a["k_translation"]), damping_time=float(a["damping_time"]))
                    for a in data["articulations"]],
                ligaments=[_array_fields(Ligament, g, ("upper_point", "lower_point")) for g in data["ligaments"]],
                facets=[_array_fields(FacetContact, f, ("point", "frame")) for f in data["facets"]],
                bony_contacts=[_array_fields(FacetContact, f, ("point", "frame")) for f in data["bony_contacts"]])
        except (KeyError, TypeError, ValueError) as exc:
            raise ModelParameterError(f"{origin}: not a model definition ({type(exc).__name__}: {exc})") from None


def _plain(value):
    """numpy arrays and scalars -> lists and floats (YAML keeps every float exactly: repr round-trips)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def _array_fields(kind, data: dict, arrays: tuple[str, ...]):
    values = {k: (np.asarray(v, dtype=float) if k in arrays else v) for k, v in data.items()}
    return kind(**values)


def define(model: ResolvedModel, choices: ModelChoices | None = None) -> ModelDefinition:
    """The declaration of ``model`` for the bodies and choices of a case."""
    choices = choices or ModelChoices()
    bodies = list(choices.bodies)
    unknown = [b for b in bodies if b not in WHOLE_SPINE_BODIES]
    if unknown:
        raise ModelParameterError(f"model choices: unknown bodies {unknown}")
    order = [b for b in WHOLE_SPINE_BODIES if b in bodies]
    for upper, lower in zip(order[:-1], order[1:]):
        if WHOLE_SPINE_BODIES.index(lower) != WHOLE_SPINE_BODIES.index(upper) + 1:
            raise ModelParameterError(f"model choices: bodies must be contiguous, got {order}")
    wrong = [lv for lv in choices.level_rotational_stiffness if lv not in THORACOLUMBAR_LEVELS]
    if wrong:
        raise ModelParameterError(f"model choices: level_rotational_stiffness for non-thoracolumbar levels {wrong}")
    body_definitions = []
    for name in order:
        data = model.body(name)
        body_definitions.append(BodyDefinition(name, float(data["mass"]), data["cg"], data["inertia"]))
    levels = [f"{u}-{l}" for u, l in zip(order[:-1], order[1:])]
    discs, articulations = [], []
    for level in levels:
        upper, lower = level.split("-")
        if level in ARTICULATION_LEVELS:
            law = articulation_laws(model, level)
            articulations.append(ArticulationDefinition(
                level, upper, lower, model.joint_centre(level),
                angles={axis: law["laws"][axis][0] for axis in AXES}, moments={axis: law["laws"][axis][1] for axis in AXES},
                k_translation=float(law["k_translation"]), damping_time=float(law["damping_time"])))
        elif level in DISC_LEVELS:
            centre, frame = disc_frame(model, upper, lower)
            stiffness = laws.disc_stiffness_matrix(
                model.value("disc.k_shear_x"), model.value("disc.k_shear_y"), model.value("disc.k_axial"),
                model.value(f"disc.{level}.k_lateral_bending"), model.value(f"disc.{level}.k_flexion"),
                model.value(f"disc.{level}.k_axial_rotation"))
            discs.append(DiscDefinition(level, upper, lower, centre, frame, stiffness,
                                        laws.disc_damping_matrix(stiffness, model.value("disc.damping_time"))))
        elif level in THORACOLUMBAR_LEVELS:
            centre, frame = disc_frame(model, upper, lower)
            stiffness = thoracolumbar_disc_stiffness(model, level, choices.rib_cage)
            if level in choices.level_rotational_stiffness:
                stiffness[3:, 3:] += np.diag(np.asarray(choices.level_rotational_stiffness[level], dtype=float))
            discs.append(DiscDefinition(level, upper, lower, centre, frame, stiffness,
                                        laws.disc_damping_matrix(stiffness, model.value("disc.damping_time"))))
        else:  # pragma: no cover - WHOLE_SPINE_LEVELS is the union of the three
            raise ModelParameterError(f"no element defined for level {level}")
    ligament_levels = [lv for lv in levels if lv in DISC_LEVELS or lv in THORACOLUMBAR_LIGAMENT_LEVELS]
    on = choices.ligaments
    return ModelDefinition(
        choices=choices, bodies=body_definitions, discs=discs, articulations=articulations,
        ligaments=ligament_definitions(model, ligament_levels) if on else [],
        facets=facet_definitions(model, [lv for lv in levels if has_facets(model, lv)]) if on else [],
        bony_contacts=bony_contact_definitions(model, levels) if on else [])


# ---------------------------------------------------------------------------------------------
# The model file of a case
# ---------------------------------------------------------------------------------------------
def write_model_file(path: Path, model: ResolvedModel, definition: ModelDefinition | None = None) -> None:
    """``model.yaml`` of a case: the resolved model (every parameter with value, unit and source;
    overrides marked; the geometry tables) and, where the case built one, its declaration."""
    data = model.to_dict()
    if definition is not None:
        data["definition"] = definition.to_dict()
    atomic_write_text(path, yaml.safe_dump(data, sort_keys=False, width=120))


def read_model_file(path: Path) -> tuple[ResolvedModel, ModelDefinition | None]:
    """The resolved model and the declaration (None if the file has none) of a case's model.yaml."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ModelParameterError(f"{path}: cannot read the model file ({exc})") from None
    if not isinstance(data, dict):
        raise ModelParameterError(f"{path}: expected a mapping (a case's model.yaml)")
    model = ResolvedModel.from_dict(data, origin=str(path))
    definition = (ModelDefinition.from_dict(data["definition"], origin=f"{path}: definition")
                  if "definition" in data else None)
    return model, definition
