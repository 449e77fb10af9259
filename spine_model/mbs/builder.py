"""Build an Exudyn multibody system from a :class:`~spine_model.model.parameters.ResolvedModel`.

Frames: global x anterior, y left, z superior, origin at the centre of the T1 superior end plate
(upright HYOID posture). Every free body's reference frame is parallel to the global frame with
its origin at the body CG, so initial body rotations are identity and local = global - CG; the
fixed body is the ground (origin at the global origin).

Elements
- discs C2-C3 ... C7-T1: 6-DOF linear viscoelastic bushings (Exudyn RigidBodySpringDamper,
  intrinsic large-rotation formulation) at a fixed offset from the upper vertebra (see
  :func:`disc_frame`);
- C0-C1, C1-C2: no disc; a 6-DOF bushing at the HYOID joint centre with stiff translations and a
  nonlinear moment-angle law per rotation axis (:func:`spine_model.laws.tissue.articulation_moment`);
- ligaments ALL, PLL, LF, ISL, SSL and left/right JC at C2-C3 ... C7-T1: point-to-point,
  tension-only, toe + linear, rate dependent (:func:`spine_model.laws.tissue.ligament_force`);
- thoracolumbar levels T1-T2 ... L5-S1 (whole-spine builds, any contiguous sub-list of
  WHOLE_SPINE_BODIES): one 6-DOF linear viscoelastic disc bushing per level at the disc centre of
  :func:`disc_frame`, plus at T1-T2 ... L4-L5 the ligaments ALL, PLL, LF, ISL, SSL with the cervical
  laws (no JC: :func:`ligament_kinds`) and at T2-T3 ... L4-L5 the facet contacts (:func:`has_facets`);
  the disc stiffnesses are fitted with these in place (spine_model.calibration.thoracolumbar). The rib cage adds (thoracic.rib_cage_factor - 1)
  x the fitted linear segment stiffness at T1-T2 ... T9-T10 (:func:`thoracolumbar_disc_stiffness`);
- facet joints (left/right) at C2-C3 ... C7-T1 and T2-T3 ... L4-L5: frictionless, compression-only contact normal to
  the lower vertebra's superior facet (:func:`spine_model.laws.tissue.facet_contact_force`), the element
  that stops extension (the paper's model has "frictionless facet joints", after van Lopik & Acar);
- posterior bony contacts at C0-C1 ... C7-T1 (:func:`bony_contact_definitions`, data/bony_contacts.csv
  from derivation/bony_contacts.py): the facet law on a plane fixed in the lower vertebra where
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

import dataclasses
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import exudyn as exu
import exudyn.utilities  # noqa: F401  (registers mbs.Create* helpers)

from spine_model.laws import tissue as laws
from spine_model.model.definition import (AXES, FacetContact, Ligament, ModelChoices, ModelDefinition, define)
from spine_model.model.parameters import BODIES, WHOLE_SPINE_BODIES, ModelParameterError, ResolvedModel

Vector3Function = Callable[[float], np.ndarray]


@dataclass
class BuildOptions:
    """What to build: the model choices (bodies, ligaments, rib_cage, level_rotational_stiffness:
    :meth:`model_choices`, from which :func:`spine_model.model.definition.define` declares the model),
    and the loading (the fixed or driven base and its motion, gravity, body loads, muscles,
    attachments)."""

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
    # spine, whose pelvis rests on the seat's contacts, spine_model.cases.seat)
    hold_base: bool = True
    gravity: float = 0.0  # [m/s^2] along -z
    # [N] at the CG / [Nm], global: a function of t (static solves: of the load factor), or a constant
    # 3-vector, applied without a user function (dynamic runs only: a static ramp needs a function)
    body_forces: dict[str, Vector3Function | np.ndarray] = field(default_factory=dict)
    body_torques: dict[str, Vector3Function | np.ndarray] = field(default_factory=dict)
    ligaments: bool = True  # ligaments and facet contacts (False: discs and articulations only)
    vertical_guide: str | None = None  # a body held to pure vertical translation (axial column tests)
    # muscles: an object with attach(mbs, body_index, cg, keep_alive) (spine_model.mbs.musculature),
    # called once after all other elements; bodies missing from body_index are ground-fixed
    musculature: object | None = None
    # further elements with the same attach(mbs, body_index, cg, keep_alive) (e.g. the seat back
    # of spine_model.cases.whole_spine), attached after the musculature
    attachments: tuple = ()
    # thoracic levels T1-T2 ... T9-T10: rotational stiffnesses x thoracic.rib_cage_factor (the rib
    # cage, not a body of the model); False for isolated motion segments as tested in vitro
    rib_cage: bool = True
    # extra rotational stiffness [Nm/rad] about the disc-frame x, y, z axes added to a thoracolumbar
    # bushing, per level (the trunk muscles' postural stiffness, spine_model.cases.whole_spine.postural_stiffness)
    level_rotational_stiffness: dict[str, np.ndarray] = field(default_factory=dict)
    # ligament, facet and articulation laws and the driven-base offset as Exudyn symbolic user
    # functions (evaluated in C++; the same expressions as spine_model.laws.tissue); False: Python user
    # functions calling spine_model.laws.tissue (and base_motion at every residual)
    symbolic_user_functions: bool = True

    def model_choices(self) -> ModelChoices:
        return ModelChoices(bodies=tuple(b for b in WHOLE_SPINE_BODIES if b in self.bodies), ligaments=self.ligaments,
                            rib_cage=self.rib_cage, level_rotational_stiffness=dict(self.level_rotational_stiffness))


@dataclass
class BuiltModel:
    system_container: exu.SystemContainer
    mbs: exu.MainSystem
    model: ResolvedModel | None  # the resolved model it was declared from (None: built from a definition)
    options: BuildOptions
    body_index: dict[str, int]  # free bodies: Exudyn object index; the fixed body is the ground
    ground: int
    cg: dict[str, np.ndarray]
    connectors: dict[str, int]  # level -> disc / articulation connector object index
    ligaments: list[Ligament]
    facets: list  # FacetContact
    keep_alive: list = field(default_factory=list)  # user functions must outlive the system
    bony_contacts: list = field(default_factory=list)  # FacetContact (posterior bone on bone)
    definition: ModelDefinition | None = None  # what was built


def _python_ligament_function(ligament: Ligament):
    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return laws.ligament_force(deltaL, deltaL_t, ligament.stiffness, ligament.toe_elongation, ligament.damping_time)

    return force


def _symbolic_ligament_force(elongation, elongation_rate, k: float, d_toe: float, tau: float):
    """:func:`spine_model.laws.tissue.ligament_force` written with exudyn.symbolic expressions (every branch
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
    """:func:`spine_model.laws.tissue.ligament_force` with these constants as an Exudyn *symbolic*
    springForceUserFunction: recorded once from the same expressions (exudyn.symbolic IfThenElse
    for every branch, as a plain Python ``if`` would be recorded as one branch) and evaluated in
    C++, which removes the Python call per ligament and evaluation (the whole spine has 110
    ligaments). tests/physics/test_model.py checks it equals the Python law."""
    k, d_toe, tau = float(stiffness), float(toe_elongation), float(damping_time)

    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return _symbolic_ligament_force(deltaL, deltaL_t, k, d_toe, tau)

    from exudyn.advancedUtilities import CreateSymbolicUserFunction
    return CreateSymbolicUserFunction(mbs, force, "springForceUserFunction",
                                      itemTypeName="ObjectConnectorSpringDamper")


def symbolic_facet_function(mbs, contact: FacetContact):
    """:func:`spine_model.laws.tissue.facet_contact_force` of ``contact`` as an Exudyn symbolic
    springForceTorqueUserFunction (normal force along the contact z axis only: frictionless), the
    same expressions as the Python law (tests/physics/test_model.py checks they agree)."""
    return symbolic_contact_function(mbs, contact.gap, contact.stiffness, contact.toe_closure, contact.damping_time)


def symbolic_contact_function(mbs, gap: float, stiffness: float, toe_closure: float, damping_time: float):
    """:func:`spine_model.laws.tissue.facet_contact_force` with these constants ([m], [N/m], [m], [s]) as an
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
    """Moment + tau * tangent * rate of :func:`spine_model.laws.tissue.articulation_moment` as an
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
    :func:`spine_model.laws.tissue.articulation_moment` per rotation axis with Kelvin-Voigt damping on the
    tangent) as an Exudyn symbolic springForceTorqueUserFunction, evaluated in C++: the Python
    version was the largest share of a whiplash case's time (one call per articulation and
    residual evaluation). tests/physics/test_model.py checks it equals the Python law."""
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


def build(model: ResolvedModel | ModelDefinition, options: BuildOptions) -> BuiltModel:
    """Create and assemble the Exudyn system of a model declaration (a :class:`ModelDefinition`, or
    a resolved model declared with the options' model choices) under the options' loading; returns
    handles for loads, sensors and outputs."""
    if isinstance(model, ModelDefinition):
        definition, resolved = model, None
        if list(definition.choices.bodies) != [b for b in WHOLE_SPINE_BODIES if b in options.bodies]:
            raise ModelParameterError(f"build options: bodies {list(options.bodies)} are not those of the model "
                                      f"definition {list(definition.choices.bodies)}")
    else:
        definition, resolved = define(model, options.model_choices()), model
    order = [body.name for body in definition.bodies]
    if options.fixed_body not in order:
        raise ModelParameterError(f"build options: fixed body '{options.fixed_body}' not among {order}")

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

    for body in definition.bodies:
        name = body.name
        cg[name] = body.cg.copy()
        if name == options.fixed_body and not options.driven_base:
            continue
        inertia = exu.utilities.RigidBodyInertia(mass=body.mass, inertiaTensor=body.inertia)
        body_index[name] = mbs.CreateRigidBody(inertia=inertia, referencePosition=list(body.cg),
                                               gravity=[0.0, 0.0, -options.gravity])
        force = options.body_forces.get(name)
        mass = body.mass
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
    articulations = {element.level: element for element in definition.articulations}
    discs = {element.level: element for element in definition.discs}
    for level in definition.levels:  # in level order (the connector numbering)
        if level in articulations:
            element = articulations[level]
            law = element.law()
            user_function = (symbolic_articulation_function(mbs, law) if options.symbolic_user_functions
                             else _articulation_user_function(law))
            keep_alive.append(user_function)
            stiffness = np.diag([law["k_translation"]] * 3 + [1.0] * 3)  # used only as metadata
            connectors[level] = mbs.CreateRigidBodySpringDamper(
                name=f"articulation_{level}", itemNumbers=[item(element.lower), item(element.upper)],
                localPosition0=local(element.lower, element.centre), localPosition1=local(element.upper, element.centre),
                stiffness=stiffness, damping=np.zeros((6, 6)), rotationMatrixJoint=np.eye(3),
                useGlobalFrame=False, springForceTorqueUserFunction=user_function)
        elif level in discs:
            element = discs[level]
            connectors[level] = mbs.CreateRigidBodySpringDamper(
                name=f"disc_{level}", itemNumbers=[item(element.lower), item(element.upper)],
                localPosition0=local(element.lower, element.centre), localPosition1=local(element.upper, element.centre),
                stiffness=element.stiffness, damping=element.damping, rotationMatrixJoint=element.frame,
                useGlobalFrame=False)
        else:
            raise ModelParameterError(f"model definition: no element at level {level}")

    # the built elements carry their Exudyn object numbers: copies, so the definition stays plain data
    ligaments = [dataclasses.replace(ligament) for ligament in definition.ligaments]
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

    facets = [dataclasses.replace(contact) for contact in definition.facets]
    bony_contacts = [dataclasses.replace(contact) for contact in definition.bony_contacts]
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
    return BuiltModel(system_container, mbs, resolved, options, body_index, int(ground), cg, connectors,
                      ligaments, facets, keep_alive, bony_contacts, definition)


def constant_loads(vectors: dict[str, np.ndarray]) -> dict:
    """Constant body loads (dynamic runs): the vectors themselves, which the builder applies as
    constant loads without a user function (a Python call per body and residual evaluation)."""
    return {body: np.array(v, dtype=float) for body, v in vectors.items()}


def ramped_loads(vectors: dict[str, np.ndarray]) -> dict:
    """Body load functions ramped with the static load factor (static solves see t = load factor)."""
    return {body: (lambda factor, v=v: factor * v) for body, v in vectors.items()}
