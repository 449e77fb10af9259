"""The seat of the whole-spine rear impact (issue 17 section 2): a seat pan under the pelvis, a
hinged seat back across the back of the trunk and an optional head restraint, all frictionless
compression-only contacts (:func:`spine_model.laws.tissue.facet_contact_force`: quadratic toe, then
linear, Kelvin-Voigt damping), and the seated rear impact driven through them.

Frames. The model (occupant) frame is the one of the body tables: x anterior, y left, z superior,
the spine in its reference posture. The sled (world) frame is that frame turned back about y by
theta = recline - beta0, where beta0 is the tilt of the back line (least-squares line through the
T1 ... L5 spinous tips, top posterior +) in the model frame: the back line then stands at the
seat-back recline from the vertical. Gravity and the sled pulse are applied in the model frame,
turned by theta. The occupant is the reference posture turned rigidly with the seat (the head
reclines with the trunk: ASSUMPTION, no seated-posture data in ../shared).

The sled drives the seat: the model frame is the sled's frame (it translates with the sled), the
seat pan is fixed in it and the seat back is a rigid body hinged to it; every occupant body feels the
pulse as its d'Alembert load -m a(t) and is pushed by the seat only through the contacts. Nothing
holds the pelvis (the sacrum body, which carries the pelvis / iliac mass in MyoTorso) but the seat.

Contact geometry (every value a key of config ``whole_spine.seat``, the schema gives unit, source
or ASSUMPTION with range, see :func:`seat_parameter_table`):
- pan: four points under the pelvis (left / right ischial tuberosities, fore / aft), on a plane
  tilted by the pan angle (front up), fixed to the sled;
- seat back: at every thoracolumbar body T1 ... L5 two points on the posterior surface (the spinous
  tip shifted left / right by the half width) and two at the sacrum's posterior surface; a
  contoured seat back (foam and back tissue fill the back's curvature): every contact just
  touches the plane through its own point in the rest posture (zero force), normal = the back
  line's anterior normal; the seat back turns about a hinge at the pan height behind the pelvis
  against a rotational spring-damper;
- head restraint (optional): a plane on the seat back at the backset behind the posterior point of
  the head (head depth behind the head CG, along the seat-back normal).

Settling (issue 17 section 2): the seat is placed to touch the reference posture; the occupant
settles onto it under gravity in a settling run of ``settle_ms`` with a dynamic-relaxation damper
(:class:`SettlingDamper`, numerical); the impact run starts from the settled positions at rest, with
the head restraint placed at its backset behind the settled head; outputs start at the pulse onset
(t = 0) and all peaks are relative to the settled state. The head-neck is held by the postural
moments of the turned gravity; the trunk leans on the seat back.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from spine_model import G_STANDARD
from spine_model.model.parameters import WHOLE_SPINE_BODIES, ResolvedModel
from spine_model.cases.result import SeatedRun

BACK_BODIES = ("T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8", "T9", "T10", "T11", "T12",
               "L1", "L2", "L3", "L4", "L5", "S1")
"""Bodies with seat-back contacts (the sacrum at its posterior surface, the others at the spinous tip)."""
BACK_LINE_BODIES = BACK_BODIES[:-1]
PENETRATION_LIMIT_MM = 20.0
"""[mm] issue 17 section 2: the penetration of any seat contact stays below this (engineering limit)."""
MAX_SETTLED_SPEED = 0.05
"""[m/s] largest body speed accepted at the pulse onset after settling (a body still moving faster
has not settled: the settling phase is too short)."""


def seat_defaults() -> dict:
    """The defaults of config ``whole_spine.seat`` from the schema (the single source of the values)."""
    from spine_model.cases.config import load_schema
    properties = load_schema()["properties"]["whole_spine"]["properties"]["seat"]["properties"]
    return {key: spec["default"] for key, spec in properties.items()}


def seat_parameter_table() -> pd.DataFrame:
    """Parameter table of the seat (key, default value, unit, range, source) from the schema."""
    from spine_model.cases.config import load_schema
    properties = load_schema()["properties"]["whole_spine"]["properties"]["seat"]["properties"]
    rows = []
    for key, spec in properties.items():
        rows.append({"key": f"whole_spine.seat.{key}", "value": spec["default"], "unit": spec.get("x-unit", "-"),
                     "min": spec.get("minimum"), "max": spec.get("maximum"), "source": spec["description"]})
    return pd.DataFrame(rows)


def _rot_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _contact_frame(normal: np.ndarray) -> np.ndarray:
    """Joint frame (columns) whose z axis is ``normal`` (in the x-z plane), y = global y."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    e_y = np.array([0.0, 1.0, 0.0])
    return np.column_stack([np.cross(e_y, n), e_y, n])


@dataclass
class SeatContact:
    name: str
    body: str
    point: np.ndarray  # [m] on the body, global position in the reference posture
    on_back: bool  # the plane belongs to the seat back (True) or to the pan (sled-fixed)
    normal: np.ndarray  # plane normal at t = 0 (pointing toward the occupant)
    gap: float  # [m] the law's gap: touching at the rest posture
    stiffness: float  # [N/m]
    toe: float  # [m]
    damping_time: float  # [s]
    shear_stiffness: float = 0.0  # [N/m] tangential (pan: the cushion / tissue shear, no sliding)


def symbolic_pan_function(mbs, contact: SeatContact):
    """The seat-contact law (:func:`spine_model.mbs.builder.symbolic_contact_function`, normal along the
    joint z axis) plus a linear tangential spring-damper along x and y (the pan's shear: the pelvis
    sticks to the cushion; Kelvin-Voigt with the contact's damping time)."""
    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    from spine_model.mbs.builder import _symbolic_ligament_force
    gap, k, toe, tau = float(contact.gap), float(contact.stiffness), float(contact.toe), float(contact.damping_time)
    k_t = float(contact.shear_stiffness)

    def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                     stiffness, damping, rotJ0, rotJ1, offset):
        normal = -_symbolic_ligament_force(-displacement[2] - gap, -velocity[2], k, toe, tau)
        return [k_t * (displacement[0] + tau * velocity[0]), k_t * (displacement[1] + tau * velocity[1]), normal,
                0.0, 0.0, 0.0]

    return CreateSymbolicUserFunction(mbs, force_torque, "springForceTorqueUserFunction",
                                      itemTypeName="ObjectConnectorRigidBodySpringDamper")


def back_line_tilt(model: ResolvedModel) -> float:
    """beta0 [rad]: tilt from the model z axis of the least-squares line x(z) through the T1 ... L5
    spinous tips in the reference posture, top posterior positive."""
    tips = np.array([model.landmark(b, "spinous_tip") for b in BACK_LINE_BODIES])
    slope = np.polyfit(tips[:, 2], tips[:, 0], 1)[0]  # dx/dz
    return float(np.arctan(-slope))


@dataclass
class SeatFrames:
    theta: float  # [rad] the sled frame = model frame turned back about y by theta
    gravity: np.ndarray  # [m/s^2] gravity in the model frame
    sled_axis: np.ndarray  # unit vector of the sled's forward (+x world) acceleration, model frame
    back_normal: np.ndarray  # anterior normal of the seat back, model frame
    back_up: np.ndarray  # the seat back's upward direction, model frame
    pan_normal: np.ndarray


def seat_frames(model: ResolvedModel, seat: dict, gravity: float = G_STANDARD) -> SeatFrames:
    beta0 = back_line_tilt(model)
    theta = np.radians(seat["recline_deg"]) - beta0
    to_model = _rot_y(theta)  # world vector -> model frame (the occupant turned back by theta)
    alpha = np.radians(seat["pan_angle_deg"])
    return SeatFrames(theta=float(theta), gravity=to_model @ np.array([0.0, 0.0, -gravity]),
                      sled_axis=to_model @ np.array([1.0, 0.0, 0.0]),
                      back_normal=np.array([np.cos(beta0), 0.0, np.sin(beta0)]),
                      back_up=np.array([-np.sin(beta0), 0.0, np.cos(beta0)]),
                      pan_normal=to_model @ np.array([-np.sin(alpha), 0.0, np.cos(alpha)]))


def _rest_point(model: ResolvedModel, rest: dict, body: str, point: np.ndarray) -> np.ndarray:
    """Position [m] in the rest posture (static ``rest`` result) of a body point given in the reference."""
    return rest["positions"][body][-1] + rest["rotations"][body][-1] @ (point - model.body(body)["cg"])


class Seat:
    """The seat as a builder attachment (``BuildOptions.attachments``): pan, hinged seat back and
    optional head restraint, placed to touch the rest posture ``rest`` (a static result with the
    sacrum held, positions / rotations per body). ``seat``: config ``whole_spine.seat``."""

    def __init__(self, model: ResolvedModel, seat: dict, rest: dict, head_restraint: bool,
                 gravity: float = G_STANDARD):
        missing = sorted(set(seat_defaults()) - set(seat))
        if missing:
            raise ValueError(f"seat: config whole_spine.seat lacks {missing}")
        self.config = dict(seat)
        self.model = model
        self.frames = frames = seat_frames(model, seat, gravity)
        mm = 1e-3
        tau = seat["damping_time_ms"] * mm
        n_b, u_b, n_p = frames.back_normal, frames.back_up, frames.pan_normal
        contacts: list[SeatContact] = []

        def add(name, body, point, on_back, normal, offset, stiffness, toe, shear=0.0):
            rest_point = _rest_point(model, rest, body, point)
            plane_point = rest_point - offset * normal  # the plane at ``offset`` from the rest point
            gap = float(normal @ (point - plane_point))
            contacts.append(SeatContact(name, body, np.asarray(point, float), on_back, normal, gap,
                                        stiffness, toe, tau, shear))

        # pan: four points under the pelvis CG
        cg_pelvis = model.body("S1")["cg"]
        for fore, x in (("front", 1.0), ("rear", -1.0)):
            for side, y in (("left", 1.0), ("right", -1.0)):
                point = cg_pelvis + np.array([x * seat["pan_point_fore_aft_mm"], y * seat["pan_point_half_spacing_mm"],
                                              -seat["pan_point_depth_mm"]]) * mm
                add(f"pan_{fore}_{side}", "S1", point, False, n_p, 0.0, seat["pan_stiffness_N_per_mm"] / mm,
                    seat["pan_toe_mm"] * mm, seat["pan_shear_stiffness_N_per_mm"] / mm)
        # seat back: two points per body across the back's width
        half = seat["back_half_width_mm"] * mm
        for body in BACK_BODIES:
            base = model.landmark(body, "body_posterior_superior" if body == "S1" else "spinous_tip")
            for side, y in (("left", 1.0), ("right", -1.0)):
                add(f"back_{body}_{side}", body, base + np.array([0.0, y * half, 0.0]), True, n_b, 0.0,
                    seat["back_stiffness_N_per_mm"] / mm, seat["back_toe_mm"] * mm)
        # hinge: on the back line through the lowest back contact, at the pan's height
        low = _rest_point(model, rest, "S1", contacts[-1].point)
        pan_point = _rest_point(model, rest, "S1", contacts[0].point)
        s = float(n_p @ (pan_point - low) / (n_p @ u_b))
        self.hinge = low + s * u_b
        # the seat back's front surface (the plane of its frame): through the most posterior back contact
        back_rest = [_rest_point(model, rest, c.body, c.point) for c in contacts if c.on_back]
        self.back_surface_point = min(back_rest, key=lambda p: float(n_b @ p))
        self.top = self.hinge + seat["back_height_mm"] * mm * u_b
        # the posterior point of the head at the head CG height
        # the back of the head: two points at the head CG height +- head_restraint_half_height along the
        # seat back, head_depth behind the head CG (the head restraint's contact points)
        half_height = seat["head_restraint_half_height_mm"] * mm
        self.head_points = {f"head_restraint_{name}": model.body("C0")["cg"] - seat["head_depth_mm"] * mm * n_b
                            + sign * half_height * u_b for name, sign in (("upper", 1.0), ("lower", -1.0))}
        self._add = add
        self.contacts = contacts
        self.head_restraint = False
        if head_restraint:
            self.place_head_restraint(rest, np.eye(3))
        self.sensors: tuple[int, int] | None = None
        self.seat_body: int | None = None

    def place_head_restraint(self, settled: dict, seat_rotation: np.ndarray) -> None:
        """Add the head restraint at the backset behind the back of the head in the ``settled``
        posture (positions / rotations per body, last row) with the seat back turned by
        ``seat_rotation`` (3x3): the plane on the seat back, normal = the seat back's normal."""
        if self.head_restraint:
            raise ValueError("seat: the head restraint is placed already")
        seat, mm = self.config, 1e-3
        normal = self.frames.back_normal
        for name, point in self.head_points.items():
            head = _rest_point(self.model, settled, "C0", point)
            origin = self.hinge + seat_rotation @ (point - self.hinge)  # the seat-back marker at rest
            separation = float((seat_rotation @ normal) @ (head - origin))
            gap = seat["head_restraint_backset_mm"] * mm - separation  # clearance = separation + gap
            self.contacts.append(SeatContact(name, "C0", np.asarray(point, float), True, normal, gap,
                                             seat["head_restraint_stiffness_N_per_mm"] / mm,
                                             seat["head_restraint_toe_mm"] * mm, seat["damping_time_ms"] * mm))
        self.head_restraint = True

    # -- builder attachment ------------------------------------------------------------------------
    def attach(self, mbs, body_index: dict, cg: dict, keep_alive: list) -> None:
        import exudyn as exu
        from exudyn.itemInterface import SensorBody
        from spine_model.mbs.builder import symbolic_contact_function

        seat = self.config
        ground = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0])
        inertia_value = seat["back_inertia_kgm2"]
        inertia = exu.utilities.RigidBodyInertia(mass=seat["back_mass_kg"],
                                                 inertiaTensor=np.eye(3) * inertia_value)
        # the seat-back body's CG at the hinge (its own weight and inertial load carried by the hinge:
        # the hinge spring is preloaded to hold the design recline), its rotational inertia about it
        self.seat_body = body = mbs.CreateRigidBody(inertia=inertia, referencePosition=list(self.hinge),
                                                    gravity=[0.0, 0.0, 0.0])
        mbs.CreateGenericJoint(name="seat_hinge", itemNumbers=[ground, body], position=list(self.hinge),
                               useGlobalFrame=True, constrainedAxes=[1, 1, 1, 1, 0, 1], show=False)
        k_hinge = seat["hinge_stiffness_Nm_per_rad"]
        c_hinge = seat["hinge_damping_Nms_per_rad"]
        mbs.CreateRigidBodySpringDamper(name="seat_hinge_spring", itemNumbers=[ground, body],
                                        localPosition0=list(self.hinge), localPosition1=[0.0, 0.0, 0.0],
                                        stiffness=np.diag([0, 0, 0, 0, k_hinge, 0]),
                                        damping=np.diag([0, 0, 0, 0, c_hinge, 0]), useGlobalFrame=False)
        self.sensors = tuple(mbs.AddSensor(SensorBody(bodyNumber=body, storeInternal=True, outputVariableType=kind))
                             for kind in (exu.OutputVariableType.Position, exu.OutputVariableType.RotationMatrix))
        for contact in self.contacts:
            if contact.body not in body_index:
                continue
            function = (symbolic_pan_function(mbs, contact) if contact.shear_stiffness > 0 else
                        symbolic_contact_function(mbs, contact.gap, contact.stiffness, contact.toe,
                                                  contact.damping_time))
            keep_alive.append(function)
            owner, origin = (body, self.hinge) if contact.on_back else (ground, np.zeros(3))
            mbs.CreateRigidBodySpringDamper(
                name=f"seat_{contact.name}", itemNumbers=[owner, body_index[contact.body]],
                localPosition0=list(contact.point - origin), localPosition1=list(contact.point - cg[contact.body]),
                stiffness=np.diag([0, 0, contact.stiffness, 0, 0, 0]), damping=np.zeros((6, 6)),
                rotationMatrixJoint=_contact_frame(contact.normal), useGlobalFrame=False,
                springForceTorqueUserFunction=function)

    # -- outputs --------------------------------------------------------------------------------------
    def seat_back_rotation(self, mbs) -> np.ndarray:
        """[n,3,3] rotation matrices of the seat back at the output times."""
        return mbs.GetSensorStoredData(self.sensors[1])[:, 1:10].reshape(-1, 3, 3)

    def contact_penetrations(self, positions: dict, rotations: dict, cg: dict, seat_rotation: np.ndarray) -> dict:
        """{contact name: penetration [mm] at each output time} (> 0 pressing: closure beyond the gap)."""
        out = {}
        for contact in self.contacts:
            point = positions[contact.body] + np.einsum("nij,j->ni", rotations[contact.body], contact.point - cg[contact.body])
            if contact.on_back:
                origin = self.hinge + np.einsum("nij,j->ni", seat_rotation, contact.point - self.hinge)
                normal = np.einsum("nij,j->ni", seat_rotation, contact.normal)
            else:
                origin = np.tile(contact.point, (len(point), 1))
                normal = np.tile(contact.normal, (len(point), 1))
            separation = np.einsum("ni,ni->n", normal, point - origin)
            out[contact.name] = (-separation - contact.gap) * 1e3
        return out

    def head_clearances(self, positions: dict, rotations: dict, cg: dict, seat_rotation: np.ndarray) -> dict:
        """Signed distances [mm] of the head's posterior point in front of the seat-back surface
        (the plane through the most posterior back contact at rest) and of the head restraint
        (when fitted): < 0 = the head is behind it; and the head point's height above the seat-back
        top along the seat back (> 0: above the top, where no seat back can hold it)."""
        normal = np.einsum("nij,j->ni", seat_rotation, self.frames.back_normal)
        up = np.einsum("nij,j->ni", seat_rotation, self.frames.back_up)
        surface = self.hinge + np.einsum("nij,j->ni", seat_rotation, self.back_surface_point - self.hinge)
        top = self.hinge + np.einsum("nij,j->ni", seat_rotation, self.top - self.hinge)
        heads = {name: positions["C0"] + np.einsum("nij,j->ni", rotations["C0"], point - cg["C0"])
                 for name, point in self.head_points.items()}
        clearance = np.min([np.einsum("ni,ni->n", normal, head - surface) for head in heads.values()], axis=0)
        # the lower head point's height above the top edge (the head is behind the seat back only below it)
        lower = heads["head_restraint_lower"]
        out = {"head_clearance_seat_back_mm": clearance * 1e3,
               "head_above_seat_back_top_mm": np.einsum("ni,ni->n", up, lower - top) * 1e3}
        if self.head_restraint:
            values = []
            for contact in self.contacts:
                if contact.name in heads:
                    origin = self.hinge + np.einsum("nij,j->ni", seat_rotation, contact.point - self.hinge)
                    values.append(np.einsum("ni,ni->n", normal, heads[contact.name] - origin) + contact.gap)
            out["head_clearance_restraint_mm"] = np.min(values, axis=0) * 1e3
        return out


class SettlingDamper:
    """Dynamic relaxation of the settling phase (builder attachment): every occupant body gets a
    viscous damper to the sled, force -m v / tau and torque -I w / tau (tau = ``damping_time`` [s],
    I the body's largest principal inertia), acting only while t < ``until`` [s]; from then on it is
    exactly zero, so it changes no force of the rest state and none of the impact. A numerical
    device: it takes the occupant's kinetic energy out while it settles onto the seat."""

    def __init__(self, model: ResolvedModel, damping_time: float, until: float):
        if not damping_time > 0:
            raise ValueError(f"settling damper: the damping time must be > 0 s, got {damping_time}")
        self.model, self.tau, self.until = model, float(damping_time), float(until)

    def attach(self, mbs, body_index: dict, cg: dict, keep_alive: list) -> None:
        import exudyn as exu
        ground = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0])
        for body, index in body_index.items():
            data = self.model.body(body)
            c_t = data["mass"] / self.tau
            c_r = float(np.linalg.eigvalsh(data["inertia"]).max()) / self.tau
            function = self._function(mbs, c_t, c_r, exu)
            keep_alive.append(function)
            mbs.CreateRigidBodySpringDamper(
                name=f"settling_damper_{body}", itemNumbers=[ground, index], localPosition0=list(cg[body]),
                localPosition1=[0.0, 0.0, 0.0], stiffness=np.zeros((6, 6)), damping=np.diag([c_t] * 3 + [c_r] * 3),
                useGlobalFrame=False, springForceTorqueUserFunction=function)

    def _function(self, mbs, c_t: float, c_r: float, exu):
        from exudyn.advancedUtilities import CreateSymbolicUserFunction
        until = self.until

        def force_torque(mbs, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                         stiffness, damping, rotJ0, rotJ1, offset):
            on = exu.symbolic.IfThenElse(t < until, exu.symbolic.Real(1.0), exu.symbolic.Real(0.0))
            return [on * c_t * velocity[0], on * c_t * velocity[1], on * c_t * velocity[2],
                    on * c_r * angularVelocity[0], on * c_r * angularVelocity[1], on * c_r * angularVelocity[2]]

        return CreateSymbolicUserFunction(mbs, force_torque, "springForceTorqueUserFunction",
                                          itemTypeName="ObjectConnectorRigidBodySpringDamper")


# ---------------------------------------------------------------------------------------------
# The seated rear impact
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SledPulse:
    """The sled acceleration in the model frame: ``pulse`` (world x) starting at ``delay`` [s]."""
    pulse: object
    delay: float
    axis: np.ndarray

    def __call__(self, t: float) -> np.ndarray:
        return self.axis * self.pulse.value(t - self.delay)


def reference_rest(model: ResolvedModel) -> dict:
    """The reference posture as a one-step static result (positions / rotations per body)."""
    return {"positions": {b: model.body(b)["cg"][None] for b in WHOLE_SPINE_BODIES},
            "rotations": {b: np.eye(3)[None] for b in WHOLE_SPINE_BODIES}}


def run_seated_rear_impact(model: ResolvedModel, pulse, settings, seat: dict | None = None,
                           head_restraint: bool = True, gravity: float = G_STANDARD,
                           case: str = "seated_rear_impact", muscles: str = "none",
                           settle_ms: float | None = None) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Seated whole spine in a rear impact: the sled (seat) driven by ``pulse`` (world x), after a
    settling phase under gravity. ``seat``: config whole_spine.seat (default: the schema defaults).

    Two runs: (1) settling: the occupant, placed touching the seat in the reference posture, settles
    under gravity for ``settle_ms`` with the :class:`SettlingDamper` (no pulse, no head restraint);
    (2) the impact from the settled positions at rest (the settled speed, metric
    ``settled_max_speed_m_s``, is warned about above :data:`MAX_SETTLED_SPEED`), the head restraint
    placed at its backset behind the settled head, the sled pulse from t = 0 to ``settings.end_time``.

    Returns (time series, metrics, info). The time series follow
    :func:`spine_model.cases.whole_spine.run_rear_impact` (everything relative to the sacrum = pelvis, in the
    model frame; sled_accel_g the sled pulse) plus per seat contact ``seat_penetration_<name>_mm``,
    ``seat_back_rotation_deg`` (rearward +) and the head clearances (:meth:`Seat.head_clearances`)."""
    import exudyn as exu
    from spine_model.mbs.builder import BuildOptions, build
    from spine_model.mbs.builder import constant_loads
    from spine_model.cases.whiplash import pose_table
    from spine_model.loading.posture import postural_torques
    from spine_model.mbs.simulate import run_dynamic, timeseries
    from spine_model.cases.whole_spine import (BASE, REAR_IMPACT_MUSCLE_STATES, _sagittal_angle,
                                               check_whole_spine_series, postural_stiffness, rear_impact_metrics,
                                               rest_muscle_loads, thoracolumbar_musculature)
    if muscles not in REAR_IMPACT_MUSCLE_STATES:
        raise ValueError(f"rear impact muscles must be one of {REAR_IMPACT_MUSCLE_STATES}, got {muscles!r}")
    seat = seat_defaults() if seat is None else seat
    settle = (seat["settle_ms"] if settle_ms is None else settle_ms) * 1e-3
    if not settle > 0:
        raise ValueError(f"{case}: the settling phase must be > 0 ms, got {settle * 1e3} ms")
    frames = seat_frames(model, seat, gravity)
    weights = {b: model.body(b)["mass"] * frames.gravity for b in WHOLE_SPINE_BODIES}
    gravity_loads = {b: (w, np.zeros(3)) for b, w in weights.items()}

    def musculature_of_run():
        return thoracolumbar_musculature(model) if muscles == "passive" else None

    # the head-neck is held by the postural moments (for the turned gravity, base T1); the trunk is
    # not: it leans on the seat back, which carries its weight with the pan (the occupant relaxes into
    # the seat); with muscles the pairs also balance their resting moments at every level
    torques = postural_torques(model, 0.0, base="T1", extra_loads=gravity_loads)
    if muscles == "passive":
        held = postural_torques(model, 0.0, base=BASE, extra_loads=rest_muscle_loads(model, musculature_of_run()))
        torques = {b: torques.get(b, np.zeros(3)) + held.get(b, np.zeros(3)) for b in set(torques) | set(held)}
    # (1) settling: the seat placed to touch the reference posture, from which the occupant settles
    seat_attachment = Seat(model, seat, reference_rest(model), False, gravity)
    common = dict(bodies=list(WHOLE_SPINE_BODIES), fixed_body=BASE, driven_base=True, hold_base=False,
                  body_forces=constant_loads(weights), body_torques=constant_loads(torques),
                  level_rotational_stiffness=postural_stiffness(model, gravity))
    damper = SettlingDamper(model, seat["settle_damping_time_ms"] * 1e-3, np.inf)
    settling = build(model, BuildOptions(**common, musculature=musculature_of_run(),
                                         attachments=(seat_attachment, damper)))
    settle_settings = dataclasses.replace(settings, end_time=settle)
    settle_run = run_dynamic(settling, settle_settings, context=f"{case}: settling")
    settled_coordinates = np.array(settling.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Current))
    time_settle = settle_run["time_s"]
    speeds = max(float(np.linalg.norm(settle_run["positions"][b][-1] - settle_run["positions"][b][-2]))
                 for b in settling.body_index) / float(time_settle[-1] - time_settle[-2])
    if speeds > MAX_SETTLED_SPEED:
        import warnings
        from spine_model.mbs.simulate import PhysicalBoundWarning
        warnings.warn(f"{case}: NOT SETTLED: a body still moves at {speeds:.3f} m/s at the end of the "
                      f"{settle * 1e3:.0f} ms settling phase (> {MAX_SETTLED_SPEED} m/s); the impact starts from "
                      "this posture at rest (metric settled_max_speed_m_s)", PhysicalBoundWarning, stacklevel=2)
    settled = {"positions": {b: v[-1:] for b, v in settle_run["positions"].items()},
               "rotations": {b: v[-1:] for b, v in settle_run["rotations"].items()}}
    settled_seat_rotation = seat_attachment.seat_back_rotation(settling.mbs)[-1]
    # (2) the impact: the same seat (a new attachment) with the head restraint placed behind the settled head
    seat_attachment = Seat(model, seat, reference_rest(model), False, gravity)
    if head_restraint:
        seat_attachment.place_head_restraint(settled, settled_seat_rotation)
    sled = SledPulse(pulse, 0.0, frames.sled_axis)
    musculature = musculature_of_run()
    built = build(model, BuildOptions(**common, base_acceleration=sled, musculature=musculature,
                                      attachments=(seat_attachment,)))
    run = run_dynamic(built, settings, context=case, initial_coordinates=settled_coordinates,
                      acceleration_bodies=("C0",))
    seat_rotation = seat_attachment.seat_back_rotation(built.mbs)
    world_pulse = SledPulse(pulse, 0.0, np.array([1.0, 0.0, 0.0]))
    series = timeseries(built, run, base_acceleration=world_pulse).rename(columns={"t1_accel_g": "sled_accel_g"})
    positions, rotations = run["positions"], run["rotations"]
    t1 = (positions["T1"] - positions[BASE]) * 1e3
    head_t1 = (positions["C0"] - positions["T1"]) * 1e3
    linear, _ = run["accelerations"]["C0"]
    absolute = (linear + np.array([sled(t) for t in run["time_s"]])) / G_STANDARD
    extra_columns = {
        "t1_x_mm": t1[:, 0] - t1[0, 0], "t1_z_mm": t1[:, 2] - t1[0, 2],
        "t1_rotation_deg": _sagittal_angle(rotations, "T1", BASE),
        "head_rotation_t1_deg": _sagittal_angle(rotations, "C0", "T1"),
        "head_x_t1_mm": head_t1[:, 0] - head_t1[0, 0], "head_z_t1_mm": head_t1[:, 2] - head_t1[0, 2],
        "head_accel_x_g": absolute[:, 0], "head_accel_z_g": absolute[:, 2],
        "seat_back_rotation_deg": -np.degrees(np.arctan2(seat_rotation[:, 0, 2], seat_rotation[:, 0, 0])),
    }
    penetrations = seat_attachment.contact_penetrations(positions, rotations, built.cg, seat_rotation)
    extra_columns.update({f"seat_penetration_{name}_mm": values for name, values in penetrations.items()})
    extra_columns.update(seat_attachment.head_clearances(positions, rotations, built.cg, seat_rotation))
    series = pd.concat([series, pd.DataFrame(extra_columns)], axis=1)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    check_whole_spine_series(series, case)
    metrics = pd.concat([rear_impact_metrics(series), seat_metrics(series, seat_attachment),
                         pd.DataFrame([{"metric": "settled_max_speed_m_s", "value": speeds, "unit": "m/s"},
                                       {"metric": "seat_recline_theta_deg", "value": float(np.degrees(frames.theta)),
                                        "unit": "deg"}])], ignore_index=True)
    info = SeatedRun(wall_seconds=settle_run["wall_seconds"] + run["wall_seconds"],
                     steps=settle_run["steps"] + run["steps"], simulated_seconds=settle + settings.end_time,
                     poses=pose_table(built, run), definition=built.definition, equilibrium=settled,
                     wall_seconds_settling=settle_run["wall_seconds"], wall_seconds_impact=run["wall_seconds"],
                     settle_seconds=settle, seat=seat_attachment, theta_deg=float(np.degrees(frames.theta)),
                     settled_max_speed_m_s=speeds,
                     seat_geometry=pd.concat([seat_geometry_table(seat_attachment, rotation).assign(time_ms=t * 1e3)
                                              for t, rotation in zip(run["time_s"], seat_rotation)], ignore_index=True))
    return series, metrics, info


def seat_metrics(series: pd.DataFrame, seat: Seat) -> pd.DataFrame:
    """Max penetration of every contact over the run (from the pulse onset), the largest of all,
    the rest (settled) penetrations, the seat-back rotation and the head clearances (min over time)."""
    rows = []
    columns = [c for c in series.columns if c.startswith("seat_penetration_")]
    for column in columns:
        name = column[len("seat_penetration_"):-len("_mm")]
        rows.append({"metric": f"max_penetration_{name}_mm", "value": float(series[column].max()), "unit": "mm"})
        rows.append({"metric": f"rest_penetration_{name}_mm", "value": float(series[column].iloc[0]), "unit": "mm"})
    worst = series[columns].max()
    rows.append({"metric": "max_seat_penetration_mm", "value": float(worst.max()), "unit": "mm"})
    rotation = series["seat_back_rotation_deg"] - series["seat_back_rotation_deg"].iloc[0]
    rows.append({"metric": "max_seat_back_rotation_deg", "value": float(rotation.max()), "unit": "deg"})
    rows.append({"metric": "rest_seat_back_rotation_deg", "value": float(series["seat_back_rotation_deg"].iloc[0]),
                 "unit": "deg"})
    for column in ("head_clearance_seat_back_mm", "head_clearance_restraint_mm"):
        if column in series:
            rows.append({"metric": f"min_{column}", "value": float(series[column].min()), "unit": "mm"})
            rows.append({"metric": f"rest_{column}", "value": float(series[column].iloc[0]), "unit": "mm"})
    # the head behind the seat back counts only below its top edge
    below_top = series["head_above_seat_back_top_mm"] <= 0.0
    behind = series["head_clearance_seat_back_mm"].where(below_top, np.inf).min()
    rows.append({"metric": "min_head_clearance_seat_back_below_top_mm", "value": float(behind), "unit": "mm"})
    rows.append({"metric": "min_head_above_seat_back_top_mm", "value": float(series["head_above_seat_back_top_mm"].min()),
                 "unit": "mm"})
    return pd.DataFrame(rows)


def seat_geometry_table(seat: Seat, rotation0: np.ndarray) -> pd.DataFrame:
    """Seat outline for the posture figures (model frame, the seat back turned by ``rotation0``): the seat-back surface
    line from the hinge to its top, the pan line, the head restraint point; x_m, z_m per point."""
    def turn(p):
        return seat.hinge + rotation0 @ (p - seat.hinge)
    n_b = rotation0 @ seat.frames.back_normal
    surface = turn(seat.back_surface_point)
    offset = float(n_b @ (surface - seat.hinge))
    bottom, top = seat.hinge + offset * n_b, turn(seat.top) + offset * n_b
    pan_dir = np.cross(seat.frames.pan_normal, [0.0, 1.0, 0.0])  # anterior along the pan
    pan_dir = pan_dir if pan_dir[0] > 0 else -pan_dir
    rows = [("seat_back", 0, *bottom[[0, 2]]), ("seat_back", 1, *top[[0, 2]]),
            ("pan", 0, *seat.hinge[[0, 2]]), ("pan", 1, *(seat.hinge + 0.45 * pan_dir)[[0, 2]])]
    if seat.head_restraint:
        for contact in (c for c in seat.contacts if c.name.startswith("head_restraint")):
            plane = turn(contact.point) - contact.gap * n_b
            rows.append(("head_restraint", len(rows), *plane[[0, 2]]))
    return pd.DataFrame(rows, columns=["part", "index", "x_m", "z_m"])


