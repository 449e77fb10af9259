"""Run a built model: dynamic (implicit generalized-alpha) or static; extract the results contract.

A solve that fails, or whose states become non-finite or leave physically possible bounds,
raises :class:`SimulationError`; nothing is returned that could pass for a result.
"""
from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
import exudyn as exu
from exudyn.itemInterface import SensorBody, SensorObject

from spine_model import G_STANDARD
from spine_model.laws import tissue as laws
from spine_model.mbs.builder import BuiltModel
from spine_model.logs import LoudWarning
from spine_model.model.parameters import ARTICULATION_LEVELS, DISC_LEVELS, THORACOLUMBAR_LEVELS


class SimulationError(RuntimeError):
    """The simulation diverged, did not converge, or produced non-physical states."""


# Divergence guards, far beyond any physiological motion (intervertebral ranges are < 25 deg):
# beyond them the solution has diverged, or the model left any range where its laws mean anything.
# 150 deg, not 90: the ligamentous model without muscles reaches about 90 deg at C1-C2 in the
# NBDL 15 g frontal case, a result to be reported as a failed validation, not an error; the
# rotation vector used for the level angles is unique only below 180 deg.
MAX_LEVEL_ROTATION_DEG = 150.0
MAX_HEAD_DISPLACEMENT_MM = 500.0


# Non-physical but reported results: beyond this the head has turned more than half a turn relative
# to T1 (about any axis), i.e. through the chest (flexion) or the upper back (extension); the model has
# no head-trunk contact to stop it. The ligamentous NBDL 15 g frontal case reaches about 190 deg (a
# failed validation, reported as such), so this is a loud warning, not an error.
MAX_PLAUSIBLE_HEAD_ROTATION_DEG = 180.0


class PhysicalBoundWarning(LoudWarning):
    """A result left the physically possible range but is still returned (and reported)."""


class SolverSettingsError(ValueError):
    """A solver setting is not a finite positive number (or out of its range)."""


@dataclass
class SolverSettings:
    """Time integration settings; every value is checked when set (also after construction)."""

    end_time: float = 0.3  # [s]
    step_size: float = 1e-4  # [s]
    output_period: float = 5e-4  # [s]
    spectral_radius: float = 0.8  # [-] generalized-alpha rho_inf, 0 ... 1
    newton_tolerance: float = 1e-7  # [-] relative residual reduction per step (see MODIFIED_NEWTON_CONTRACTIVITY)

    # name: (unit, lower bound, lower bound allowed, upper bound or None)
    _BOUNDS = {"end_time": ("s", 0.0, False, None), "step_size": ("s", 0.0, False, None),
               "output_period": ("s", 0.0, False, None), "spectral_radius": ("-", 0.0, True, 1.0),
               "newton_tolerance": ("-", 0.0, False, None)}

    def __setattr__(self, name, value):
        if name in self._BOUNDS:
            value = self._checked(name, value)
        super().__setattr__(name, value)
        if all(hasattr(self, key) for key in self._BOUNDS) and self.step_size > self.end_time:
            raise SolverSettingsError(f"SolverSettings: step_size {self.step_size} s is longer than end_time "
                                      f"{self.end_time} s")

    def _checked(self, name: str, value) -> float:
        unit, lower, inclusive, upper = self._BOUNDS[name]
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise SolverSettingsError(f"SolverSettings: {name} must be a number [{unit}], got {value!r}")
        value = float(value)
        if not np.isfinite(value):
            raise SolverSettingsError(f"SolverSettings: {name} must be a finite number [{unit}], got {value}")
        if value < lower or (value == lower and not inclusive) or (upper is not None and value > upper):
            expected = (f"{'>=' if inclusive else '>'} {lower:g}" if upper is None
                        else f"in [{lower:g}, {upper:g}]")
            raise SolverSettingsError(f"SolverSettings: {name} must be {expected} [{unit}], got {value:g}")
        return value


def rotation_vector(matrix: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle, rad) of a rotation matrix; valid for any angle < pi."""
    cos_angle = np.clip(0.5 * (np.trace(matrix) - 1.0), -1.0, 1.0)
    angle = np.arccos(cos_angle)
    skew = np.array([matrix[2, 1] - matrix[1, 2], matrix[0, 2] - matrix[2, 0], matrix[1, 0] - matrix[0, 1]])
    if angle < 1e-8:
        return 0.5 * skew
    return angle / (2.0 * np.sin(angle)) * skew


def _add_body_sensors(built: BuiltModel) -> dict[str, tuple[int, int]]:
    sensors = {}
    for name, index in built.body_index.items():
        position = built.mbs.AddSensor(SensorBody(bodyNumber=index, storeInternal=True,
                                                      outputVariableType=exu.OutputVariableType.Position))
        rotation = built.mbs.AddSensor(SensorBody(bodyNumber=index, storeInternal=True,
                                                      outputVariableType=exu.OutputVariableType.RotationMatrix))
        sensors[name] = (position, rotation)
    return sensors


def _add_connector_sensors(built: BuiltModel) -> dict[str, int]:
    return {level: built.mbs.AddSensor(SensorObject(objectNumber=index, storeInternal=True,
                                                        outputVariableType=exu.OutputVariableType.ForceLocal))
            for level, index in built.connectors.items()}


# Modified Newton: the Jacobian is recomputed when the residual contracts by less than this factor
# per iteration (Exudyn's default 0.5). With the default and the relative tolerance 1e-8 the stale
# Jacobians needed 6.4 iterations per step at 8.5 g (h = 0.1 ms); with 0.1 and 1e-7 it needs 4.3
# (1.5x the Jacobians, each about 13 residual evaluations), and the 8.5 g metrics move by < 1e-6 deg
# / 1e-6 mm / 1e-6 relative. 1e-6 (3.7 iterations) let round-off break the sagittal symmetry of
# the muscle cases by 2e-6 deg (tests/physics/test_musculature.py allows 1e-6).
MODIFIED_NEWTON_CONTRACTIVITY = 0.1


# ---------------------------------------------------------------------------------------------
# Section loads: the load that the tissues of a level carry across the cut between its vertebrae
# ---------------------------------------------------------------------------------------------
UPPER_NECK_LEVEL = "C0-C1"
#: levels whose section load is written to the time series (the cervical ones present in a build)
SECTION_LEVELS = tuple(ARTICULATION_LEVELS) + tuple(DISC_LEVELS)


def level_frame(built: BuiltModel, level: str) -> tuple[np.ndarray, np.ndarray]:
    """Centre (global, t = 0) [m] and joint frame J (columns = axes, fixed in the upper vertebra from
    t = 0) of a level's section: the HYOID joint centre with the global axes at C0-C1 / C1-C2 (the
    articulation's own frame; at C0-C1 the centre is the occipital condyles), the disc centre and
    frame of :func:`spine_model.model.definition.disc_frame` at the disc levels (z normal to the upper
    vertebra's inferior end plate): those of the built model's declaration."""
    return built.definition.level_frame(level)


def section_elements(built: BuiltModel, level: str) -> tuple[list[tuple[int, np.ndarray, np.ndarray]], list]:
    """The passive elements joining the two vertebrae of ``level``: (rigid-body spring-dampers as
    (object index, joint rotation J, marker point [m, global at t = 0]): the disc or articulation
    first, then the facets and posterior bony contacts; the ligaments). Empty if the level is not
    in the build. Muscles are not included (they cross several levels; see muscle_load_on_head)."""
    if level not in built.connectors:
        return [], []
    centre, frame = level_frame(built, level)
    rigid = [(built.connectors[level], frame, centre)]
    rigid += [(contact.object_index, contact.frame, contact.point)
              for contact in (*built.facets, *built.bony_contacts) if contact.level == level]
    return rigid, [ligament for ligament in built.ligaments if ligament.level == level]


def upper_neck_elements(built: BuiltModel) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """(object index, joint rotation J, head-marker point [m, global at t = 0]) of every element
    joining the head (C0) to C1: the C0-C1 articulation (J = I, at the joint centre = occipital
    condyles) and the C0-C1 posterior bony contacts (the model has no C0-C1 ligaments or facets).
    The muscles' share is added by :func:`muscle_load_on_head` (run_dynamic)."""
    return section_elements(built, UPPER_NECK_LEVEL)[0]


def _force_torque_sensors(built: BuiltModel, index: int) -> tuple[int, int]:
    return tuple(built.mbs.AddSensor(SensorObject(objectNumber=index, storeInternal=True, outputVariableType=kind))
                 for kind in (exu.OutputVariableType.ForceLocal, exu.OutputVariableType.TorqueLocal))


def add_upper_neck_sensors(built: BuiltModel) -> list[tuple[int, int]]:
    """ForceLocal and TorqueLocal sensors of :func:`upper_neck_elements` (before Assemble)."""
    return [_force_torque_sensors(built, index) for index, _, _ in upper_neck_elements(built)]


@dataclass
class SectionSensors:
    """Sensors of one level's :func:`section_elements` (added before Assemble)."""

    level: str
    rigid: list[tuple[int, int]]  # (ForceLocal, TorqueLocal) per rigid-body spring-damper
    ligaments: list[int]  # Force (global vector) per ligament


def add_section_sensors(built: BuiltModel, levels=SECTION_LEVELS) -> dict[str, SectionSensors]:
    """:class:`SectionSensors` of each of ``levels`` that the build has."""
    sensors = {}
    for level in levels:
        rigid, ligaments = section_elements(built, level)
        if not rigid:
            continue
        sensors[level] = SectionSensors(
            level, [_force_torque_sensors(built, index) for index, _, _ in rigid],
            [built.mbs.AddSensor(SensorObject(objectNumber=ligament.object_index, storeInternal=True,
                                              outputVariableType=exu.OutputVariableType.Force))
             for ligament in ligaments])
    return sensors


def _loads_on_upper(built: BuiltModel, level: str, rigid, rigid_sensors, ligaments, ligament_sensors,
                    positions, rotations, reference_point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Force [N] and moment about ``reference_point`` (a point of the upper vertebra, global at
    t = 0) [N m] of the given elements on the upper vertebra of ``level``, [n, 3] each, in the upper
    vertebra's body frame.

    A rigid-body spring-damper (Exudyn RigidBodySpringDamper, intrinsic formulation): its local
    force f and torque m are those on the lower body, in the mid frame A = R_lower R_half J (R_half:
    half of the upper-in-lower relative rotation), and the force acts at the midpoint of its two
    markers; so the load on the upper body, upper frame, is F = -R_half^T J f and
    M = -R_half^T J m + r x F, r the lever from the reference point to the marker midpoint.
    A ligament (SpringDamper): its Force output is the global force vector f u, u the unit vector
    from the lower to the upper attachment, f > 0 in tension; the load on the upper body is -f u at
    the upper attachment (tests/physics/test_section_loads.py checks both by static equilibrium)."""
    upper, lower = level.split("-")
    relative = np.einsum("nji,njk->nik", rotations[lower], rotations[upper])  # upper in lower
    half = rotation_matrices(0.5 * rotation_vectors(relative))
    reference = point_trajectory(positions, rotations, built, upper, reference_point)
    to_upper_frame = lambda vectors: np.einsum("nji,nj->ni", rotations[upper], vectors)  # noqa: E731
    force_total = np.zeros((len(reference), 3))
    moment_total = np.zeros((len(reference), 3))
    for (_, joint, point), (force_sensor, torque_sensor) in zip(rigid, rigid_sensors):
        to_upper = -np.einsum("nji,jk->nik", half, joint)  # -R_half^T J
        force = np.einsum("nij,nj->ni", to_upper, built.mbs.GetSensorStoredData(force_sensor)[:, 1:4])
        torque = np.einsum("nij,nj->ni", to_upper, built.mbs.GetSensorStoredData(torque_sensor)[:, 1:4])
        midpoint = 0.5 * (point_trajectory(positions, rotations, built, upper, point)
                          + point_trajectory(positions, rotations, built, lower, point))
        force_total += force
        moment_total += torque + np.cross(to_upper_frame(midpoint - reference), force)
    for ligament, sensor in zip(ligaments, ligament_sensors):
        force = to_upper_frame(-built.mbs.GetSensorStoredData(sensor)[:, 1:4])
        top = point_trajectory(positions, rotations, built, upper, ligament.upper_point)
        force_total += force
        moment_total += np.cross(to_upper_frame(top - reference), force)
    return force_total, moment_total


def upper_neck_load(built: BuiltModel, sensors: list[tuple[int, int]], positions: dict[str, np.ndarray],
                    rotations: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Force [N] and moment about the occipital condyles [N m] of the neck on the head, [n, 3] each,
    in the head (C0) frame, model axes (x anterior, y left, z superior), summed over the first
    ``len(sensors)`` of :func:`upper_neck_elements` (see :func:`_loads_on_upper`); the OC is the
    C0-C1 joint centre as a point of the head (tests/unit/test_injury.py checks static equilibrium)."""
    elements = upper_neck_elements(built)[:len(sensors)]
    return _loads_on_upper(built, UPPER_NECK_LEVEL, elements, sensors, [], [], positions, rotations,
                           built.definition.level_frame(UPPER_NECK_LEVEL)[0])


def section_load(built: BuiltModel, sensors: SectionSensors, positions: dict[str, np.ndarray],
                 rotations: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Section load of a level: force [N] and moment about the level centre [N m] that its passive
    tissues (disc or articulation, ligaments, facets, bony contacts; no muscles) apply to the upper
    vertebra, [n, 3] each, in the level's joint frame fixed in the upper vertebra (R_upper J of
    :func:`level_frame`; at C0-C1 the head frame, as the upper-neck load). Signs: +z pushes the
    upper vertebra up (compression), -z pulls it down (tension); +x pushes it anteriorly (it resists
    a posterior shear of the upper vertebra); +y moment flexes it (it resists extension)."""
    rigid, ligaments = section_elements(built, sensors.level)
    centre, frame = level_frame(built, sensors.level)
    force, moment = _loads_on_upper(built, sensors.level, rigid, sensors.rigid, ligaments, sensors.ligaments,
                                    positions, rotations, centre)
    return force @ frame, moment @ frame  # upper body frame -> joint frame: J^T v, row-wise


def muscle_load_on_head(musculature, time_s, positions: dict[str, np.ndarray], rotations: dict[str, np.ndarray],
                        cg: dict[str, np.ndarray], oc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Force [N] and moment about the OC [N m] of the muscles on the head, [n, 3] each, head frame:
    per muscle with path points on C0, the path point forces (:func:`spine_model.laws.muscle_paths.path_point_forces`,
    the recorded tension interpolated to the output times) at its head points. The tension is the
    musculature's per-step record (the Exudyn load lags it by one step)."""
    from spine_model.laws.muscle_paths import path_point_forces

    tensions = musculature.timeseries_columns(time_s)
    # point -> muscle, in path order (the musculature has no public accessor for it)
    owners = np.array(musculature._point_muscle_names())
    bodies = np.array(musculature.point_body)

    def on_body(body, point):
        return positions[body] + np.einsum("nij,j->ni", rotations[body], point - cg[body])

    oc_global = on_body("C0", oc)
    force, moment = np.zeros((len(time_s), 3)), np.zeros((len(time_s), 3))
    for name in musculature.names:
        index = np.nonzero(owners == name)[0]
        if "C0" not in bodies[index] or np.all(bodies[index] == "C0"):
            continue
        points = np.stack([on_body(bodies[i], musculature.point_global0[i]) for i in index], axis=1)  # [n, p, 3]
        tension = tensions[f"muscle_force_{name}_N"].to_numpy()
        point_forces = path_point_forces(points, tension)  # [n, p, 3]: every output time at once
        on_head = bodies[index] == "C0"
        force += point_forces[:, on_head].sum(axis=1)
        moment += np.cross(points[:, on_head] - oc_global[:, None], point_forces[:, on_head]).sum(axis=1)
    to_head = lambda vectors: np.einsum("nji,nj->ni", rotations["C0"], vectors)  # noqa: E731
    return to_head(force), to_head(moment)


def rotation_matrices(vectors: np.ndarray) -> np.ndarray:
    """Rotation matrices [n,3,3] of rotation vectors [n,3] (Rodrigues), the inverse of
    :func:`rotation_vectors`."""
    angle = np.linalg.norm(vectors, axis=1)
    safe = np.where(angle < 1e-12, 1.0, angle)
    axis = vectors / safe[:, None]
    skew = np.zeros((len(vectors), 3, 3))
    skew[:, 0, 1], skew[:, 0, 2], skew[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    skew[:, 1, 0], skew[:, 2, 0], skew[:, 2, 1] = axis[:, 2], -axis[:, 1], axis[:, 0]
    sine, versine = np.sin(angle)[:, None, None], (1.0 - np.cos(angle))[:, None, None]
    return np.eye(3) + sine * skew + versine * np.einsum("nij,njk->nik", skew, skew)


def _dynamic_settings(settings: SolverSettings) -> exu.SimulationSettings:
    ss = exu.SimulationSettings()
    ss.timeIntegration.numberOfSteps = int(round(settings.end_time / settings.step_size))
    ss.timeIntegration.endTime = settings.end_time
    ss.timeIntegration.generalizedAlpha.spectralRadius = settings.spectral_radius
    ss.timeIntegration.newton.useModifiedNewton = True
    ss.timeIntegration.newton.relativeTolerance = settings.newton_tolerance
    ss.timeIntegration.newton.modifiedNewtonContractivity = MODIFIED_NEWTON_CONTRACTIVITY
    ss.timeIntegration.verboseMode = 0
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = settings.output_period
    ss.parallel.numberOfThreads = 1
    ss.show.computationTime = False
    ss.show.statistics = False
    return ss


def body_poses(built: BuiltModel, sensors) -> tuple[np.ndarray, dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Time [s], CG positions [n,3] and rotation matrices [n,3,3] per body (the fixed body included)."""
    positions, rotations = {}, {}
    time_s = None
    for name, (position_sensor, rotation_sensor) in sensors.items():
        position = built.mbs.GetSensorStoredData(position_sensor)
        rotation = built.mbs.GetSensorStoredData(rotation_sensor)
        time_s = position[:, 0]
        positions[name] = position[:, 1:4]
        rotations[name] = rotation[:, 1:10].reshape(-1, 3, 3)
    fixed = built.options.fixed_body
    if fixed not in positions:  # a ground-fixed base
        n = len(time_s)
        positions[fixed] = np.tile(built.cg[fixed], (n, 1))
        rotations[fixed] = np.tile(np.eye(3), (n, 1, 1))
    return time_s, positions, rotations


def rotation_vectors(matrices: np.ndarray) -> np.ndarray:
    """:func:`rotation_vector` of each of ``matrices`` [n,3,3] at once: [n,3] (rad)."""
    cos_angle = np.clip(0.5 * (np.trace(matrices, axis1=1, axis2=2) - 1.0), -1.0, 1.0)
    angle = np.arccos(cos_angle)
    skew = np.stack([matrices[:, 2, 1] - matrices[:, 1, 2], matrices[:, 0, 2] - matrices[:, 2, 0],
                     matrices[:, 1, 0] - matrices[:, 0, 1]], axis=1)
    small = angle < 1e-8
    with np.errstate(divide="ignore", invalid="ignore"):
        factor = np.where(small, 0.5, angle / (2.0 * np.sin(angle)))
    return factor[:, None] * skew


def relative_rotations(rotations: dict[str, np.ndarray], upper: str, lower: str) -> np.ndarray:
    """Rotation vector [n,3] (rad) of upper relative to lower, in the lower body's frame."""
    relative = np.einsum("nji,njk->nik", rotations[lower], rotations[upper])
    return rotation_vectors(relative)


def point_trajectory(positions, rotations, built: BuiltModel, body: str, point_global0: np.ndarray) -> np.ndarray:
    local = point_global0 - built.cg[body]
    return positions[body] + np.einsum("nij,j->ni", rotations[body], local)


def check_finite_and_bounded(frame: pd.DataFrame, context: str) -> None:
    values = frame.to_numpy(dtype=float)
    if not np.all(np.isfinite(values)):
        bad = frame.columns[~np.all(np.isfinite(values), axis=0)].tolist()
        raise SimulationError(f"{context}: non-finite results in {bad[:5]}: the simulation diverged")
    rotation_columns = [c for c in frame.columns if c.startswith(("rotation_", "lateral_bending_", "axial_rotation_"))]
    if rotation_columns:
        peak = frame[rotation_columns].abs().to_numpy().max()
        if peak > MAX_LEVEL_ROTATION_DEG:
            raise SimulationError(f"{context}: an intervertebral rotation reached {peak:.0f} deg "
                                  f"(> {MAX_LEVEL_ROTATION_DEG} deg): the simulation diverged")
    head_columns = [c for c in ("head_x_mm", "head_y_mm", "head_z_mm") if c in frame.columns]
    if head_columns:
        peak = frame[head_columns].abs().to_numpy().max()
        if peak > MAX_HEAD_DISPLACEMENT_MM:
            raise SimulationError(f"{context}: head displacement reached {peak:.0f} mm: the simulation diverged")
    # the head relative to T1: head_rotation_* are relative to the fixed body, which is T1 in the cervical
    # cases, the sacrum in the whole-spine rear impact (there head_rotation_t1_deg is the head on T1)
    head_rotation = (["head_rotation_t1_deg"] if "head_rotation_t1_deg" in frame.columns else
                     [c for c in ("head_rotation_deg", "head_lateral_bending_deg", "head_axial_rotation_deg")
                      if c in frame.columns])
    if head_rotation:
        peaks = frame[head_rotation].abs().max()
        if peaks.max() > MAX_PLAUSIBLE_HEAD_ROTATION_DEG:
            warnings.warn(f"{context}: NON-PHYSICAL RESULT: {peaks.idxmax()} reached {peaks.max():.0f} deg "
                          f"(> {MAX_PLAUSIBLE_HEAD_ROTATION_DEG:.0f} deg: the head turned through the trunk, "
                          "which the model has no contact to prevent); the result is kept, but it describes no "
                          "possible motion", PhysicalBoundWarning, stacklevel=2)


def run_dynamic(built: BuiltModel, settings: SolverSettings, context: str = "simulation",
                initial_coordinates: np.ndarray | None = None, acceleration_bodies: tuple[str, ...] = ()) -> dict:
    """Integrate in time; returns poses, connector forces and run statistics. Raises on failure.

    ``initial_coordinates``: position coordinates (ODE2) to start from, e.g. a static equilibrium
    of the same model (:func:`static_coordinates`), at rest. ``acceleration_bodies``: bodies whose
    CG linear acceleration and angular acceleration (global frame) are recorded as
    ``accelerations[body] = (linear [n,3] m/s^2, angular [n,3] rad/s^2)``.
    """
    sensors = _add_body_sensors(built)
    connector_sensors = _add_connector_sensors(built)
    section_sensors = add_section_sensors(built)
    neck_sensors = section_sensors[UPPER_NECK_LEVEL].rigid if UPPER_NECK_LEVEL in section_sensors else []
    acceleration_sensors = {
        body: tuple(built.mbs.AddSensor(SensorBody(bodyNumber=built.body_index[body], storeInternal=True,
                                                   outputVariableType=kind))
                    for kind in (exu.OutputVariableType.Acceleration, exu.OutputVariableType.AngularAcceleration))
        for body in acceleration_bodies}
    built.mbs.Assemble()
    if initial_coordinates is not None:
        current = built.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
        if len(current) != len(initial_coordinates):
            raise SimulationError(f"{context}: {len(initial_coordinates)} initial coordinates for a system "
                                  f"with {len(current)}")
        built.mbs.systemData.SetODE2Coordinates(list(initial_coordinates), configuration=exu.ConfigurationType.Initial)
    ss = _dynamic_settings(settings)
    start = time.perf_counter()
    try:
        success = built.mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    except Exception as error:  # Exudyn raises on Newton failure / user-function errors
        raise SimulationError(f"{context}: the solver stopped: {error}") from error
    wall = time.perf_counter() - start
    iterations = built.mbs.sys["dynamicSolver"].it  # stored by SolveDynamic (storeSolver=True)
    if success is False:
        raise SimulationError(f"{context}: the solver did not converge")
    time_s, positions, rotations = body_poses(built, sensors)
    if abs(time_s[-1] - settings.end_time) > 0.5 * settings.output_period:
        raise SimulationError(f"{context}: the solver stopped at t = {time_s[-1]:.4f} s before "
                              f"the end time {settings.end_time} s")
    forces = {level: built.mbs.GetSensorStoredData(sensor)[:, 1:7] for level, sensor in connector_sensors.items()}
    accelerations = {body: tuple(built.mbs.GetSensorStoredData(sensor)[:, 1:4] for sensor in pair)
                     for body, pair in acceleration_sensors.items()}
    sections = {level: section_load(built, sensors, positions, rotations) for level, sensors in section_sensors.items()}
    # the upper-neck load: the C0-C1 section (articulation + bony contacts) plus the head muscles
    upper_neck = sections[UPPER_NECK_LEVEL] if neck_sensors else None
    musculature = built.options.musculature
    if upper_neck is not None and musculature is not None and "C0" in getattr(musculature, "point_body", ()):
        muscles = muscle_load_on_head(musculature, time_s, positions, rotations, built.cg,
                                      built.definition.level_frame(UPPER_NECK_LEVEL)[0])
        upper_neck = (upper_neck[0] + muscles[0], upper_neck[1] + muscles[1])
    return {"time_s": time_s, "positions": positions, "rotations": rotations, "connector_forces": forces,
            "accelerations": accelerations, "upper_neck": upper_neck, "sections": sections, "wall_seconds": wall,
            "steps": ss.timeIntegration.numberOfSteps,
            "newton_iterations": int(iterations.newtonStepsCount), "jacobians": int(iterations.newtonJacobiCount)}


def ligament_elongations(built: BuiltModel, positions, rotations) -> list[tuple]:
    """(ligament, elongation [m] beyond its reference length over time) for every ligament."""
    out = []
    for ligament in built.ligaments:
        top = point_trajectory(positions, rotations, built, ligament.upper, ligament.upper_point)
        bottom = point_trajectory(positions, rotations, built, ligament.lower, ligament.lower_point)
        out.append((ligament, np.linalg.norm(top - bottom, axis=1) - ligament.reference_length))
    return out


def facet_closures(built: BuiltModel, positions, rotations, contacts: list | None = None) -> list[tuple]:
    """(contact, closure [m] over time): approach of the two surfaces along the lower vertebra's
    contact normal at the contact point (positive = closing; the contact engages once the closure
    exceeds its gap). ``contacts``: default the facets (built.bony_contacts for the bony contacts)."""
    out = []
    for facet in (built.facets if contacts is None else contacts):
        top = point_trajectory(positions, rotations, built, facet.upper, facet.point)
        bottom = point_trajectory(positions, rotations, built, facet.lower, facet.point)
        normal = np.einsum("nij,j->ni", rotations[facet.lower], facet.frame[:, 2])
        out.append((facet, -np.einsum("ni,ni->n", top - bottom, normal)))
    return out


def timeseries(built: BuiltModel, run: dict, base_acceleration=None, head_body: str = "C0") -> pd.DataFrame:
    """The results-contract time series (see report/contract.md) from a dynamic run."""
    time_s, positions, rotations = run["time_s"], run["positions"], run["rotations"]
    fixed = built.options.fixed_body
    columns: dict[str, np.ndarray] = {"time_ms": time_s * 1e3}
    if base_acceleration is not None:
        base = np.array([base_acceleration(t) for t in time_s]) / G_STANDARD
        columns["t1_accel_g"] = base[:, 0]
        if np.any(base[:, 1] != 0.0):
            columns["t1_accel_y_g"] = base[:, 1]
    if head_body in positions:
        relative = relative_rotations(rotations, head_body, fixed)
        # sagittal head angle from the relative rotation matrix, unwrapped in time: equal to the
        # rotation vector's y component for planar motion below 180 deg, and still honest beyond it
        matrices = np.einsum("nji,njk->nik", rotations[fixed], rotations[head_body])
        columns["head_rotation_deg"] = np.degrees(np.unwrap(np.arctan2(matrices[:, 0, 2], matrices[:, 0, 0])))
        columns["head_lateral_bending_deg"] = np.degrees(relative[:, 0])
        columns["head_axial_rotation_deg"] = np.degrees(relative[:, 2])
        # head CG relative to the base, along the base's initial axes (the global axes)
        relative_position = positions[head_body] - positions[fixed]
        displacement = (relative_position - relative_position[0]) * 1e3
        columns["head_x_mm"], columns["head_y_mm"], columns["head_z_mm"] = displacement.T
    bodies = [b for b in built.cg]
    for upper, lower in zip(bodies[:-1], bodies[1:]):
        level = f"{upper}-{lower}"
        relative = relative_rotations(rotations, upper, lower)
        columns[f"rotation_{level}_deg"] = np.degrees(relative[:, 1])
        columns[f"lateral_bending_{level}_deg"] = np.degrees(relative[:, 0])
        columns[f"axial_rotation_{level}_deg"] = np.degrees(relative[:, 2])
    for level, force in run["connector_forces"].items():
        if level in DISC_LEVELS or level in THORACOLUMBAR_LEVELS:
            columns[f"disc_axial_{level}_N"] = force[:, 2]
            columns[f"disc_shear_x_{level}_N"] = force[:, 0]
        else:  # articulations: joint frame = global axes at t = 0
            columns[f"articulation_axial_{level}_N"] = force[:, 2]
    if run.get("upper_neck") is not None:
        # the neck's load on the head at the occipital condyles, head frame (spine_model.validation.injury: SAE J211)
        for name, values, unit in (("force", run["upper_neck"][0], "N"), ("moment", run["upper_neck"][1], "Nm")):
            for axis, component in zip("xyz", values.T):
                columns[f"upper_neck_{name}_{axis}_{unit}"] = component
    for level, (force, moment) in run.get("sections", {}).items():
        # passive tissues of the level on the upper vertebra, its joint frame (section_load); no muscles
        for name, values, unit in (("force", force, "N"), ("moment", moment, "Nm")):
            for axis, component in zip("xyz", values.T):
                columns[f"section_{name}_{axis}_{level}_{unit}"] = component
    for facet, closure in facet_closures(built, positions, rotations):
        columns[f"facet_closure_{facet.side}_{facet.level}_mm"] = closure * 1e3
    for contact, closure in facet_closures(built, positions, rotations, built.bony_contacts):
        # closure beyond the gap: > 0 while bone presses on bone
        columns[f"bony_contact_penetration_{contact.side}_{contact.level}_mm"] = (closure - contact.gap) * 1e3
    for ligament, elongation in ligament_elongations(built, positions, rotations):
        columns[f"ligament_ratio_{ligament.kind}_{ligament.level}"] = np.array(
            [laws.ligament_failure_ratio(e, ligament.failure_elongation) for e in elongation])
    return pd.DataFrame(columns)



def static_coordinates(built: BuiltModel) -> np.ndarray:
    """The position coordinates (ODE2) of the last solve, to start a dynamic run from."""
    return np.array(built.mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Current))


def static_settings(load_steps: int) -> exu.SimulationSettings:
    """Static solver settings of every static solve (load ramp over ``load_steps``)."""
    ss = exu.SimulationSettings()
    ss.staticSolver.numberOfLoadSteps = load_steps
    # residuals are forces [N] / moments [Nm]: 1e-8 is far below any load of interest, and above
    # the round-off floor (~1e-12) that a purely relative goal can fall under after step reduction
    ss.staticSolver.newton.relativeTolerance = 1e-8
    ss.staticSolver.newton.absoluteTolerance = 1e-8
    ss.staticSolver.newton.maxIterations = 50
    ss.staticSolver.verboseMode = 0
    ss.solution.file.write = False
    ss.show.computationTime = False
    ss.show.statistics = False
    return ss


def upright_deviation_deg(built: BuiltModel, result: dict) -> float:
    """Largest |intervertebral rotation| [deg] (any axis) of a static result, relative to the reference."""
    order = list(built.cg)
    rotations = result["rotations"]
    return float(max(np.abs(np.degrees(relative_rotations(rotations, u, l)[-1])).max()
                     for u, l in zip(order[:-1], order[1:])))


MAX_STATIC_ROTATION_STEP = np.radians(60.0)
"""[rad] largest rotation of a body between two converged load steps of a static ramp that is still
taken as one loading path (the upper cervical neutral zones give up to about 20 deg in the first step)."""


def largest_rotation_step(rotations: dict[str, np.ndarray]) -> float:
    """Largest rotation angle [rad] of any body between consecutive stored poses."""
    largest = 0.0
    for matrices in rotations.values():
        if len(matrices) < 2:
            continue
        relative = np.einsum("nji,njk->nik", matrices[:-1], matrices[1:])
        cosine = np.clip((np.trace(relative, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
        largest = max(largest, float(np.arccos(cosine).max()))
    return largest


def run_static(built: BuiltModel, load_steps: int, context: str = "static solve", retries: int = 2) -> dict:
    """Static equilibrium under loads ramped by the load factor (user-function loads see t = factor).

    Newton can cycle where a ligament engages within a load step (the laws are only C1), or
    converge on a distant, folded equilibrium (a body turning by more than
    MAX_STATIC_ROTATION_STEP within one load step), so such a solve is repeated from the unloaded
    state with 4x more load steps, ``retries`` times; then it raises. Returns the load factors and
    the poses at every converged load step.
    """
    sensors = _add_body_sensors(built)
    built.mbs.Assemble()
    error_text = ""
    for attempt in range(retries + 1):
        ss = static_settings(load_steps * 4 ** attempt)
        try:
            if built.mbs.SolveStatic(ss) is False:
                error_text = "did not converge"
                continue
        except Exception as error:  # Exudyn raises SolverError when Newton fails at the minimum step
            error_text = str(error)
            continue
        factors, positions, rotations = body_poses(built, sensors)
        jump = largest_rotation_step(rotations)
        if jump <= MAX_STATIC_ROTATION_STEP:
            break
        # a converged but distant equilibrium (e.g. a segment folded over its stiff bony contact):
        # Newton jumped branches within one load step; smaller steps follow the loading path
        error_text = f"a body rotated {np.degrees(jump):.0f} deg within one load step (branch jump)"
    else:
        raise SimulationError(f"{context}: the static solver failed with {load_steps}..{ss.staticSolver.numberOfLoadSteps} "
                              f"load steps: {error_text}")
    # the solver may insert intermediate load steps (step reduction): keep every converged step
    if abs(factors[-1] - 1.0) > 1e-9:
        raise SimulationError(f"{context}: the static solver stopped at load factor {factors[-1]:.3f}")
    return {"load_factor": factors, "positions": positions, "rotations": rotations}
