"""Build an Exudyn multibody system from a :class:`~spine_model.parameters.ResolvedModel`.

Frames: global x anterior, y left, z superior, origin at the centre of the T1 superior end plate
(upright HYOID posture). Every free body's reference frame is parallel to the global frame with
its origin at the body CG, so initial body rotations are identity and local = global - CG; the
fixed body is the ground (origin at the global origin).

Elements
- discs C2-C3 ... C7-T1: 6-DOF linear viscoelastic bushings (Exudyn RigidBodySpringDamper,
  intrinsic large-rotation formulation) at a fixed offset from the upper vertebra (see
  :func:`disc_frame`);
- C0-C1, C1-C2: no disc; a 6-DOF bushing at the HYOID joint centre with stiff translations and a
  nonlinear moment-angle law per rotation axis (:func:`spine_model.laws.articulation_moment`);
- ligaments ALL, PLL, LF, ISL, SSL and left/right JC at C2-C3 ... C7-T1: point-to-point,
  tension-only, toe + linear, rate dependent (:func:`spine_model.laws.ligament_force`);
- thoracolumbar levels T1-T2 ... L5-S1 (whole-spine builds, any contiguous sub-list of
  WHOLE_SPINE_BODIES): one 6-DOF linear viscoelastic disc bushing per level at the disc centre of
  :func:`disc_frame`, plus at T1-T2 ... L4-L5 the ligaments ALL, PLL, LF, ISL, SSL with the cervical
  laws (no JC: :func:`ligament_kinds`) and at T2-T3 ... L4-L5 the facet contacts (:func:`has_facets`);
  the disc stiffnesses are fitted with these in place (spine_model.calibration_thoracolumbar). The rib cage adds (thoracic.rib_cage_factor - 1)
  x the fitted linear segment stiffness at T1-T2 ... T9-T10 (:func:`thoracolumbar_disc_stiffness`);
- facet joints (left/right) at C2-C3 ... C7-T1 and T2-T3 ... L4-L5: frictionless, compression-only contact normal to
  the lower vertebra's superior facet (:func:`spine_model.laws.facet_contact_force`), the element
  that stops extension (the paper's model has "frictionless facet joints", after van Lopik & Acar);
- posterior bony contacts at C0-C1 ... C7-T1 (:func:`bony_contact_definitions`, data/bony_contacts.csv
  from scripts/derive_bony_contacts.py): the facet law on a plane fixed in the lower vertebra where
  the laminae / spinous processes / posterior arch of the meshes meet in extension; they stop the
  unlimited sliding of the infinite-plane facets (included with the ligaments).

The base body (``fixed_body``: T1 in whiplash cases, the lower vertebra in segment cases) is
either the ground or, with ``driven_base``, a free rigid body whose pose is prescribed by a generic
joint to the ground (``base_motion``: displacement and rotation relative to its initial pose), used
when the base must rotate (NBDL T1 motion). A base acceleration a(t) of a translating base is
applied instead as the d'Alembert load -m a(t) on every free body, which is exact for a
non-rotating base: all outputs are then relative to the base.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import exudyn as exu
import exudyn.utilities  # noqa: F401  (registers mbs.Create* helpers)

from spine_model import laws
from spine_model.parameters import (BODIES, DISC_LEVELS, ARTICULATION_LEVELS, RIB_CAGE_LEVELS, THORACOLUMBAR_LEVELS,
                                    THORACOLUMBAR_LIGAMENT_LEVELS, WHOLE_SPINE_BODIES, ResolvedModel,
                                    ModelParameterError)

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

Vector3Function = Callable[[float], np.ndarray]


@dataclass
class BuildOptions:
    """What to build: which bodies, which is fixed, and the loads."""

    bodies: list[str] = field(default_factory=lambda: list(BODIES))
    fixed_body: str = "T1"  # the base: ground-fixed, or driven (driven_base)
    base_acceleration: Vector3Function | None = None  # [m/s^2] of the fixed body, global frame
    # driven base: the base body is free and held by a generic joint at its CG whose offsets are
    # base_motion(t) = [x, y, z, rot_x, rot_y, rot_z] ([m], [rad], global axes, relative to t = 0;
    # None = held at its initial pose). The rotation offsets are the joint's Tait-Bryan angles, exact
    # for rotation about one axis (the NBDL T1 sagittal rotation).
    driven_base: bool = False
    base_motion: Callable[[float], np.ndarray] | None = None
    # driven base only: False leaves the base a free body without the drive joint (the seated whole
    # spine, whose pelvis rests on the seat's contacts, spine_model.seat)
    hold_base: bool = True
    gravity: float = 0.0  # [m/s^2] along -z
    # [N] at the CG / [Nm], global: a function of t (static solves: of the load factor), or a constant
    # 3-vector, applied without a user function (dynamic runs only: a static ramp needs a function)
    body_forces: dict[str, Vector3Function | np.ndarray] = field(default_factory=dict)
    body_torques: dict[str, Vector3Function | np.ndarray] = field(default_factory=dict)
    ligaments: bool = True  # ligaments and facet contacts (False: discs and articulations only)
    vertical_guide: str | None = None  # a body held to pure vertical translation (axial column tests)
    # muscles: an object with attach(mbs, body_index, cg, keep_alive) (spine_model.musculature),
    # called once after all other elements; bodies missing from body_index are ground-fixed
    musculature: object | None = None
    # further elements with the same attach(mbs, body_index, cg, keep_alive) (e.g. the seat back
    # of spine_model.whole_spine), attached after the musculature
    attachments: tuple = ()
    # thoracic levels T1-T2 ... T9-T10: rotational stiffnesses x thoracic.rib_cage_factor (the rib
    # cage, not a body of the model); False for isolated motion segments as tested in vitro
    rib_cage: bool = True
    # extra rotational stiffness [Nm/rad] about the disc-frame x, y, z axes added to a thoracolumbar
    # bushing, per level (the trunk muscles' postural stiffness, spine_model.whole_spine.postural_stiffness)
    level_rotational_stiffness: dict[str, np.ndarray] = field(default_factory=dict)
    # ligament, facet and articulation laws and the driven-base offset as Exudyn symbolic user
    # functions (evaluated in C++; the same expressions as spine_model.laws); False: Python user
    # functions calling spine_model.laws (and base_motion at every residual)
    symbolic_user_functions: bool = True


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


@dataclass
class BuiltModel:
    system_container: exu.SystemContainer
    mbs: exu.MainSystem
    model: ResolvedModel
    options: BuildOptions
    body_index: dict[str, int]  # free bodies: Exudyn object index; the fixed body is the ground
    ground: int
    cg: dict[str, np.ndarray]
    connectors: dict[str, int]  # level -> disc / articulation connector object index
    ligaments: list[Ligament]
    facets: list  # FacetContact
    keep_alive: list = field(default_factory=list)  # user functions must outlive the system
    bony_contacts: list = field(default_factory=list)  # FacetContact (posterior bone on bone)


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
    """Posterior bony contacts (data/bony_contacts.csv, scripts/derive_bony_contacts.py) between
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


def _python_ligament_function(ligament: Ligament):
    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return laws.ligament_force(deltaL, deltaL_t, ligament.stiffness, ligament.toe_elongation, ligament.damping_time)

    return force


def _symbolic_ligament_force(elongation, elongation_rate, k: float, d_toe: float, tau: float):
    """:func:`spine_model.laws.ligament_force` written with exudyn.symbolic expressions (every branch
    an IfThenElse: a plain Python ``if`` would be recorded as one branch)."""
    esym = exu.symbolic
    zero = esym.Real(0.0)
    elastic = esym.IfThenElse(elongation <= 0.0, zero, esym.IfThenElse(
        elongation < d_toe, k * elongation * elongation / (2.0 * d_toe), k * (elongation - 0.5 * d_toe)))
    tangent = esym.IfThenElse(elongation <= 0.0, zero, esym.IfThenElse(elongation < d_toe, k * elongation / d_toe,
                                                                       esym.Real(k)))
    total = elastic + tau * tangent * elongation_rate
    return esym.IfThenElse(elastic <= 0.0, zero, esym.IfThenElse(total > 0.0, total, zero))


def symbolic_ligament_function(mbs, stiffness: float, toe_elongation: float, damping_time: float):
    """:func:`spine_model.laws.ligament_force` with these constants as an Exudyn *symbolic*
    springForceUserFunction: recorded once from the same expressions (exudyn.symbolic IfThenElse
    for every branch, as a plain Python ``if`` would be recorded as one branch) and evaluated in
    C++, which removes the Python call per ligament and evaluation (the whole spine has 110
    ligaments). tests/test_model.py checks it equals the Python law."""
    k, d_toe, tau = float(stiffness), float(toe_elongation), float(damping_time)

    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return _symbolic_ligament_force(deltaL, deltaL_t, k, d_toe, tau)

    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    return CreateSymbolicUserFunction(mbs, force, "springForceUserFunction",
                                      itemTypeName="ObjectConnectorSpringDamper")


def symbolic_facet_function(mbs, contact: FacetContact):
    """:func:`spine_model.laws.facet_contact_force` of ``contact`` as an Exudyn symbolic
    springForceTorqueUserFunction (normal force along the contact z axis only: frictionless), the
    same expressions as the Python law (tests/test_model.py checks they agree)."""
    return symbolic_contact_function(mbs, contact.gap, contact.stiffness, contact.toe_closure, contact.damping_time)


def symbolic_contact_function(mbs, gap: float, stiffness: float, toe_closure: float, damping_time: float):
    """:func:`spine_model.laws.facet_contact_force` with these constants ([m], [N/m], [m], [s]) as an
    Exudyn symbolic springForceTorqueUserFunction of a RigidBodySpringDamper: the normal force along
    its joint z axis only (frictionless), no moment."""
    gap, k, toe, tau = float(gap), float(stiffness), float(toe_closure), float(damping_time)

    def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     stiffness, damping, rotJ0, rotJ1, offset):
        # laws.facet_contact_force: minus the ligament law of the closure beyond the gap
        normal = -_symbolic_ligament_force(-displacement[2] - gap, -velocity[2], k, toe, tau)
        return [0.0, 0.0, normal, 0.0, 0.0, 0.0]

    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    return CreateSymbolicUserFunction(mbs, force_torque, "springForceTorqueUserFunction",
                                      itemTypeName="ObjectConnectorRigidBodySpringDamper")


def _facet_user_function(contact: FacetContact):
    def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     stiffness, damping, rotJ0, rotJ1, offset):
        normal = laws.facet_contact_force(displacement[2], velocity[2], contact.gap, contact.stiffness,
                                          contact.toe_closure, contact.damping_time)
        return [0.0, 0.0, normal, 0.0, 0.0, 0.0]  # frictionless: no tangential force, no moment

    return force_torque


def articulation_laws(model: ResolvedModel, level: str) -> dict:
    laws_by_axis = {axis: model.articulation_law(level, axis) for axis in AXES}
    return {"laws": laws_by_axis,
            "k_translation": model.value("articulation.k_translation"),
            "damping_time": model.value("articulation.damping_time")}


def _articulation_user_function(law: dict):
    nodes = [(*law["laws"][axis], laws.articulation_node_slopes(*law["laws"][axis])) for axis in AXES]
    k_translation = law["k_translation"]
    tau = law["damping_time"]

    def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     stiffness, damping, rotJ0, rotJ1, offset):
        out = [0.0] * 6
        for i in range(3):
            out[i] = k_translation * (displacement[i] + tau * velocity[i])
        for i, (angles, moments, slopes) in enumerate(nodes):
            moment, tangent = laws.articulation_moment(rotation[i], angles, moments, slopes)
            out[3 + i] = moment + tau * tangent * angularVelocity[i]  # Kelvin-Voigt on the tangent
        return out

    return force_torque


def _symbolic_articulation_axis(angle, angular_velocity, angles, moments, slopes, tau: float):
    """Moment + tau * tangent * rate of :func:`spine_model.laws.articulation_moment` as an
    exudyn.symbolic expression: the same Hermite basis per interval, the intervals and the linear
    continuations selected by nested IfThenElse (the Python law's searchsorted branches)."""
    esym = exu.symbolic
    angles = [float(a) for a in angles]
    moments = [float(m) for m in moments]
    slopes = [float(k) for k in slopes]

    def linear(node: int):
        return moments[node] + slopes[node] * (angle - angles[node]) + tau * slopes[node] * angular_velocity

    def cubic(i: int):
        h = angles[i + 1] - angles[i]
        s = (angle - angles[i]) / h
        s2, s3 = s * s, s * s * s
        moment = ((2.0 * s3 - 3.0 * s2 + 1.0) * moments[i] + (s3 - 2.0 * s2 + s) * (h * slopes[i])
                  + (-2.0 * s3 + 3.0 * s2) * moments[i + 1] + (s3 - s2) * (h * slopes[i + 1]))
        tangent = (((6.0 * s2 - 6.0 * s) * moments[i] + (-6.0 * s2 + 6.0 * s) * moments[i + 1]) / h
                   + (3.0 * s2 - 4.0 * s + 1.0) * slopes[i] + (3.0 * s2 - 2.0 * s) * slopes[i + 1])
        return moment + tau * tangent * angular_velocity

    expression = linear(len(angles) - 1)  # angle >= the last node
    for i in reversed(range(len(angles) - 1)):
        expression = esym.IfThenElse(angle <= angles[i + 1], cubic(i), expression)
    return esym.IfThenElse(angle <= angles[0], linear(0), expression)


def symbolic_articulation_function(mbs, law: dict):
    """The articulation law of :func:`_articulation_user_function` (stiff Kelvin-Voigt translations,
    :func:`spine_model.laws.articulation_moment` per rotation axis with Kelvin-Voigt damping on the
    tangent) as an Exudyn symbolic springForceTorqueUserFunction, evaluated in C++: the Python
    version was the largest share of a whiplash case's time (one call per articulation and
    residual evaluation). tests/test_model.py checks it equals the Python law."""
    nodes = [(*law["laws"][axis], laws.articulation_node_slopes(*law["laws"][axis])) for axis in AXES]
    k_translation = float(law["k_translation"])
    tau = float(law["damping_time"])

    def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     stiffness, damping, rotJ0, rotJ1, offset):
        out = [k_translation * (displacement[i] + tau * velocity[i]) for i in range(3)]
        for i, (angles, moments, slopes) in enumerate(nodes):
            out.append(_symbolic_articulation_axis(rotation[i], angularVelocity[i], angles, moments, slopes, tau))
        return out

    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    return CreateSymbolicUserFunction(mbs, force_torque, "springForceTorqueUserFunction",
                                      itemTypeName="ObjectConnectorRigidBodySpringDamper")


def _dalembert_update(loads: list[tuple[int, float, np.ndarray]], base_acceleration: Vector3Function):
    """Pre-step update that sets the load vectors F - m a(t) (F a constant force, d'Alembert load
    -m a(t)) for the step to come."""
    def update(mbs_, t):
        a = np.asarray(base_acceleration(t), dtype=float)
        for load, mass, force in loads:
            mbs_.SetLoadParameter(load, "loadVector", [force[0] - mass * a[0], force[1] - mass * a[1],
                                                       force[2] - mass * a[2]])

    return update


def symbolic_parameter_offset(mbs):
    """A symbolic offsetUserFunction of a generic joint that returns its offsetUserFunctionParameters
    (set once per step by a pre-step update): the driven-base motion without a Python call per
    residual evaluation."""
    def offset(mbs, t, itemNumber, offsetUserFunctionParameters):
        return [offsetUserFunctionParameters[i] for i in range(6)]

    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    return CreateSymbolicUserFunction(mbs, offset, "offsetUserFunction", itemTypeName="ObjectJointGeneric")


def _set_pre_step_updates(mbs, updates: list, keep_alive: list) -> None:
    """One pre-step user function that runs ``updates`` (functions of (mbs, t)) for the step to come
    (Exudyn calls it with t = the end time of that step, where generalized-alpha evaluates loads
    and constraints, so a value set here equals a user function evaluated at every residual), then
    a pre-step function already set (the musculature's)."""
    previous = mbs.GetPreStepUserFunction()  # Exudyn returns 0 when unset, else {'function': f, 'type': ...}
    if isinstance(previous, dict):
        previous = previous.get("function")
    if previous in (None, 0):
        previous = None
    elif not callable(previous):
        raise ModelParameterError(f"build: cannot chain the system's pre-step user function {previous!r}")

    def pre_step(mbs_, t):
        for update in updates:
            update(mbs_, t)
        return True if previous is None else previous(mbs_, t)

    keep_alive.append(pre_step)
    mbs.SetPreStepUserFunction(pre_step)


def build(model: ResolvedModel, options: BuildOptions) -> BuiltModel:
    """Create and assemble the Exudyn system; returns handles for loads, sensors and outputs."""
    bodies = list(options.bodies)
    unknown = [b for b in bodies if b not in WHOLE_SPINE_BODIES]
    if unknown or options.fixed_body not in bodies:
        raise ModelParameterError(f"build options: unknown bodies {unknown} or fixed body "
                                  f"'{options.fixed_body}' not among {bodies}")
    order = [b for b in WHOLE_SPINE_BODIES if b in bodies]
    for upper, lower in zip(order[:-1], order[1:]):
        if WHOLE_SPINE_BODIES.index(lower) != WHOLE_SPINE_BODIES.index(upper) + 1:
            raise ModelParameterError(f"build options: bodies must be contiguous, got {order}")

    wrong = [lv for lv in options.level_rotational_stiffness if lv not in THORACOLUMBAR_LEVELS]
    if wrong:
        raise ModelParameterError(f"build options: level_rotational_stiffness for non-thoracolumbar levels {wrong}")

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    ground = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0])
    body_index: dict[str, int] = {}
    cg: dict[str, np.ndarray] = {}
    keep_alive: list = []
    base_acceleration = options.base_acceleration
    # d'Alembert loads -m a(t) of the bodies without further forces (or with a constant one):
    # constant load vectors that one pre-step function sets once per time step (a Python call per
    # body and residual evaluation was a large share of a case's time); (load number, mass,
    # constant force) per body
    dalembert_loads: list[tuple[int, float, np.ndarray]] = []
    last_acceleration = {"t": None, "value": np.zeros(3)}

    def acceleration_at(t: float) -> np.ndarray:
        if last_acceleration["t"] != t:
            last_acceleration["value"] = np.asarray(base_acceleration(t), dtype=float)
            last_acceleration["t"] = t
        return last_acceleration["value"]

    for name in order:
        data = model.body(name)
        cg[name] = data["cg"]
        if name == options.fixed_body and not options.driven_base:
            continue
        inertia = exu.utilities.RigidBodyInertia(mass=data["mass"], inertiaTensor=data["inertia"])
        body_index[name] = mbs.CreateRigidBody(inertia=inertia, referencePosition=list(data["cg"]),
                                               gravity=[0.0, 0.0, -options.gravity])
        force = options.body_forces.get(name)
        mass = data["mass"]
        constant_force = None if force is None or callable(force) else np.asarray(force, dtype=float)
        if base_acceleration is not None and (force is None or constant_force is not None):
            offset = np.zeros(3) if constant_force is None else constant_force
            load = mbs.CreateForce(itemNumber=body_index[name], loadVector=list(offset - mass * acceleration_at(0.0)))
            dalembert_loads.append((int(load), mass, offset))
        elif constant_force is not None:
            mbs.CreateForce(itemNumber=body_index[name], loadVector=list(constant_force))
        elif force is not None:
            def body_load(mbs_, t, load_vector, mass=mass, force=force):
                total = np.asarray(force(t), dtype=float).copy()
                if base_acceleration is not None:
                    total -= mass * acceleration_at(t)  # d'Alembert load
                return list(total)

            keep_alive.append(body_load)
            mbs.CreateForce(itemNumber=body_index[name], loadVector=[0.0, 0.0, 0.0],
                            loadVectorUserFunction=body_load)
        torque = options.body_torques.get(name)
        if torque is not None and not callable(torque):  # a constant torque: no user function
            mbs.CreateTorque(itemNumber=body_index[name], loadVector=list(np.asarray(torque, dtype=float)))
        elif torque is not None:
            def body_torque(mbs_, t, load_vector, torque=torque):
                return list(np.asarray(torque(t), dtype=float))

            keep_alive.append(body_torque)
            mbs.CreateTorque(itemNumber=body_index[name], loadVector=[0.0, 0.0, 0.0],
                             loadVectorUserFunction=body_torque)

    pre_step_updates = []  # functions (mbs, t) run once per step (_set_pre_step_updates)
    if options.driven_base and not options.hold_base:
        if options.base_motion is not None:
            raise ModelParameterError("build options: base_motion needs the base held (hold_base=True)")
    elif options.driven_base:
        base_motion = options.base_motion
        drive = mbs.CreateGenericJoint(name="base_drive", itemNumbers=[ground, body_index[options.fixed_body]],
                                       position=list(cg[options.fixed_body]), useGlobalFrame=True,
                                       constrainedAxes=[1] * 6, show=False)
        if base_motion is not None and options.symbolic_user_functions:
            offset_function = symbolic_parameter_offset(mbs)
            keep_alive.append(offset_function)
            mbs.SetObjectParameter(drive, "offsetUserFunctionParameters", [float(v) for v in base_motion(0.0)])
            mbs.SetObjectParameter(drive, "offsetUserFunction", offset_function)

            def drive_update(mbs_, t):
                mbs_.SetObjectParameter(drive, "offsetUserFunctionParameters", [float(v) for v in base_motion(t)])

            pre_step_updates.append(drive_update)
        elif base_motion is not None:
            def base_offset(mbs_, t, itemNumber, parameters):
                return [float(v) for v in base_motion(t)]

            keep_alive.append(base_offset)
            mbs.SetObjectParameter(drive, "offsetUserFunction", base_offset)
    elif options.base_motion is not None:
        raise ModelParameterError("build options: base_motion needs driven_base=True")
    if options.vertical_guide is not None:
        if options.vertical_guide not in body_index or options.vertical_guide == options.fixed_body:
            raise ModelParameterError(f"build options: vertical_guide '{options.vertical_guide}' is not a free body")
        mbs.CreateGenericJoint(name="vertical_guide", itemNumbers=[ground, body_index[options.vertical_guide]],
                               position=list(cg[options.vertical_guide]), useGlobalFrame=True,
                               constrainedAxes=[1, 1, 0, 1, 1, 1], show=False)

    def item(name: str) -> int:
        return body_index[name] if name in body_index else ground

    def local(name: str, point: np.ndarray) -> list:
        """Marker position in the body frame: free bodies have their origin at the CG, the ground
        (a ground-fixed base) at the global origin."""
        return list(point - cg[name] if name in body_index else point)

    connectors: dict[str, int] = {}
    levels = [f"{u}-{l}" for u, l in zip(order[:-1], order[1:])]
    for level in levels:
        upper, lower = level.split("-")
        if level in ARTICULATION_LEVELS:
            centre, frame = model.joint_centre(level), np.eye(3)
            law = articulation_laws(model, level)
            user_function = (symbolic_articulation_function(mbs, law) if options.symbolic_user_functions
                             else _articulation_user_function(law))
            keep_alive.append(user_function)
            stiffness = np.diag([law["k_translation"]] * 3 + [1.0] * 3)  # used only as metadata
            connectors[level] = mbs.CreateRigidBodySpringDamper(
                name=f"articulation_{level}", itemNumbers=[item(lower), item(upper)],
                localPosition0=local(lower, centre), localPosition1=local(upper, centre),
                stiffness=stiffness, damping=np.zeros((6, 6)), rotationMatrixJoint=frame,
                useGlobalFrame=False, springForceTorqueUserFunction=user_function)
        elif level in DISC_LEVELS:
            centre, frame = disc_frame(model, upper, lower)
            stiffness = laws.disc_stiffness_matrix(
                model.value("disc.k_shear_x"), model.value("disc.k_shear_y"), model.value("disc.k_axial"),
                model.value(f"disc.{level}.k_lateral_bending"), model.value(f"disc.{level}.k_flexion"),
                model.value(f"disc.{level}.k_axial_rotation"))
            damping = laws.disc_damping_matrix(stiffness, model.value("disc.damping_time"))
            connectors[level] = mbs.CreateRigidBodySpringDamper(
                name=f"disc_{level}", itemNumbers=[item(lower), item(upper)],
                localPosition0=local(lower, centre), localPosition1=local(upper, centre),
                stiffness=stiffness, damping=damping, rotationMatrixJoint=frame, useGlobalFrame=False)
        elif level in THORACOLUMBAR_LEVELS:
            centre, frame = disc_frame(model, upper, lower)
            stiffness = thoracolumbar_disc_stiffness(model, level, options.rib_cage)
            if level in options.level_rotational_stiffness:
                stiffness[3:, 3:] += np.diag(np.asarray(options.level_rotational_stiffness[level], dtype=float))
            damping = laws.disc_damping_matrix(stiffness, model.value("disc.damping_time"))
            connectors[level] = mbs.CreateRigidBodySpringDamper(
                name=f"disc_{level}", itemNumbers=[item(lower), item(upper)],
                localPosition0=local(lower, centre), localPosition1=local(upper, centre),
                stiffness=stiffness, damping=damping, rotationMatrixJoint=frame, useGlobalFrame=False)
        else:  # pragma: no cover - WHOLE_SPINE_LEVELS is the union of the three
            raise ModelParameterError(f"no element defined for level {level}")

    ligament_levels = [lv for lv in levels if lv in DISC_LEVELS or lv in THORACOLUMBAR_LIGAMENT_LEVELS]
    ligaments = ligament_definitions(model, ligament_levels) if options.ligaments else []
    for ligament in ligaments:
        user_function = (symbolic_ligament_function(mbs, ligament.stiffness, ligament.toe_elongation,
                                                    ligament.damping_time)
                         if options.symbolic_user_functions else _python_ligament_function(ligament))
        keep_alive.append(user_function)  # the expression tree must outlive the system
        index = mbs.CreateSpringDamper(
            name=f"ligament_{ligament.kind}_{ligament.level}",
            itemNumbers=[item(ligament.lower), item(ligament.upper)],
            localPosition0=local(ligament.lower, ligament.lower_point),
            localPosition1=local(ligament.upper, ligament.upper_point),
            referenceLength=ligament.reference_length, stiffness=ligament.stiffness, damping=0.0,
            springForceUserFunction=user_function)
        ligament.object_index = int(index)

    facets = facet_definitions(model, [lv for lv in levels if has_facets(model, lv)]) if options.ligaments else []
    bony_contacts = bony_contact_definitions(model, levels) if options.ligaments else []
    for prefix, contacts in (("facet", facets), ("bony_contact", bony_contacts)):
        for contact in contacts:
            # one frictionless plane contact: normal force along the frame's z axis only
            user_function = (symbolic_facet_function(mbs, contact) if options.symbolic_user_functions
                             else _facet_user_function(contact))
            keep_alive.append(user_function)
            contact.object_index = int(mbs.CreateRigidBodySpringDamper(
                name=f"{prefix}_{contact.side}_{contact.level}", itemNumbers=[item(contact.lower), item(contact.upper)],
                localPosition0=local(contact.lower, contact.point), localPosition1=local(contact.upper, contact.point),
                stiffness=np.diag([0, 0, contact.stiffness, 0, 0, 0]), damping=np.zeros((6, 6)),
                rotationMatrixJoint=contact.frame, useGlobalFrame=False, springForceTorqueUserFunction=user_function))

    if options.musculature is not None:
        options.musculature.attach(mbs, body_index, cg, keep_alive)
    for attachment in options.attachments:
        attachment.attach(mbs, body_index, cg, keep_alive)

    if dalembert_loads:
        pre_step_updates.append(_dalembert_update(dalembert_loads, base_acceleration))
    if pre_step_updates:
        _set_pre_step_updates(mbs, pre_step_updates, keep_alive)
    mbs.Assemble()
    return BuiltModel(system_container, mbs, model, options, body_index, int(ground), cg, connectors,
                      ligaments, facets, keep_alive, bony_contacts)
