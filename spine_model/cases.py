"""Case definitions and runners: whiplash bench-top sled, motion segment loads, segment flexibility.

Each runner takes a :class:`~spine_model.parameters.ResolvedModel` and plain settings and returns
pandas tables of the results contract (see ``report/contract.md``); writing files is left to the
caller (the Snakemake scripts), which writes them atomically.
"""
from __future__ import annotations


import numpy as np
import pandas as pd

from spine_model.builder import BuildOptions, build, disc_frame
from spine_model.parameters import (BODIES, DISC_LEVELS, LEVELS, THORACOLUMBAR_LEVELS, WHOLE_SPINE_BODIES,
                                    ResolvedModel)
from spine_model.pulses import Pulse, warn_if_implausible
from spine_model import G_STANDARD
from spine_model.simulate import (SimulationError, SolverSettings, check_finite_and_bounded, relative_rotations,
                                  point_trajectory, run_dynamic, run_static, static_coordinates, timeseries,
                                  upright_deviation_deg)

# Motion-segment loads of the paper's Fig 6: name -> (kind, axis index, sign). Signs per the
# paper's caption: +AS anterior shear (+x), +LLS left lateral shear (+y), +TNS tension (+z),
# +RLB right lateral bending (+x moment), +FLX flexion (+y moment), +LAR left axial rotation (+z).
SEGMENT_LOADS = {
    "anterior_shear": ("force", 0, +1), "posterior_shear": ("force", 0, -1),
    "left_lateral_shear": ("force", 1, +1), "right_lateral_shear": ("force", 1, -1),
    "tension": ("force", 2, +1), "compression": ("force", 2, -1),
    "right_lateral_bending": ("moment", 0, +1), "left_lateral_bending": ("moment", 0, -1),
    "flexion": ("moment", 1, +1), "extension": ("moment", 1, -1),
    "left_axial_rotation": ("moment", 2, +1), "right_axial_rotation": ("moment", 2, -1),
}
SEGMENT_LOAD_LABELS = {
    "anterior_shear": "+AS", "posterior_shear": "-AS", "left_lateral_shear": "+LLS",
    "right_lateral_shear": "-LLS", "tension": "+TNS", "compression": "-TNS",
    "right_lateral_bending": "+RLB", "left_lateral_bending": "-RLB", "flexion": "+FLX",
    "extension": "-FLX", "left_axial_rotation": "+LAR", "right_axial_rotation": "-LAR",
}
# rotation axis of each flexibility direction in the project frame and the sign that maps the
# project's positive rotation onto Panjabi's positive (flexion, LEFT bending, LEFT axial rotation)
DIRECTION_AXIS = {"flexion_extension": (1, +1), "lateral_bending": (0, -1), "axial_rotation": (2, +1)}


# ---------------------------------------------------------------------------------------------
# Whiplash bench-top sled (paper Figs 7-18)
# ---------------------------------------------------------------------------------------------
def run_whiplash(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = 0.0,
                 case: str = "whiplash") -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """T1 translates along x with the pulse; no muscles. Returns (timeseries, metrics, run info)."""
    if isinstance(pulse, Pulse):
        warn_if_implausible(pulse, settings.end_time, context=case)
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", base_acceleration=pulse,
                                      gravity=gravity))
    run = run_dynamic(built, settings, context=case)
    series = timeseries(built, run, base_acceleration=pulse)
    check_finite_and_bounded(series, case)
    info = {"wall_seconds": run["wall_seconds"], "steps": run["steps"], "simulated_seconds": settings.end_time,
            "newton_iterations": run["newton_iterations"], "jacobians": run["jacobians"],
            "poses": pose_table(built, run)}
    return series, whiplash_metrics(series), info


def constant_loads(vectors: dict[str, np.ndarray]) -> dict:
    """Constant body loads (dynamic runs): the vectors themselves, which the builder applies as
    constant loads without a user function (a Python call per body and residual evaluation)."""
    return {body: np.array(v, dtype=float) for body, v in vectors.items()}


def ramped_loads(vectors: dict[str, np.ndarray]) -> dict:
    """Body load functions ramped with the static load factor (static solves see t = load factor)."""
    return {body: (lambda factor, v=v: factor * v) for body, v in vectors.items()}


def axial_load(force_N: float, direction: str, what: str = "vertical loading") -> np.ndarray:
    """The vertical force vector [N] of an axial loading case: 'compression' (down) or 'tension'."""
    if direction not in ("compression", "tension"):
        raise ValueError(f"{what} direction must be 'compression' or 'tension', got {direction!r}")
    if not force_N > 0:
        raise ValueError(f"{what} force must be > 0 N, got {force_N}")
    return np.array([0.0, 0.0, (-1.0 if direction == "compression" else 1.0) * force_N])


def postural_torques(model: ResolvedModel, gravity: float, base: str = "T1",
                     extra_loads: dict[str, tuple[np.ndarray, np.ndarray]] | None = None) -> dict[str, np.ndarray]:
    """Constant torques [Nm, global] per body that hold the upright posture against gravity.

    A ligamentous neck cannot carry the head: under gravity alone the model's static equilibrium
    has the head hanging in about 70 deg of flexion. The volunteers hold it upright with tonic
    muscle activity, which is not modelled in the cases without muscles; it is represented here as
    a pure moment pair at every level (on the upper body +M, on the lower body -M) equal to the
    gravity moment of all bodies above that level about the level's element centre (disc centre or
    articulation centre) in the upright posture. With these, the upright posture is (nearly) a
    static equilibrium: only the elements' small axial / shear deflections remain. No parameter is
    added: the moments follow from the masses, CGs and element centres.

    ``base``: the lowest body of the chain C0 ... base (any body of the whole spine, e.g. S1 for
    the seated whole spine: then every thoracolumbar bushing gets its pair too, the trunk's tonic
    muscles standing in the same way). The cervical result (base T1) is unchanged.

    ``extra_loads``: {body: (force [N], torque [Nm])} at the CG, global, in the upright posture (e.g.
    the resting muscle loads): their moment about each level centre is balanced by the same pairs.
    Internal load systems (muscles) only leave a moment at the levels they cross.
    """
    if base not in WHOLE_SPINE_BODIES:
        raise ValueError(f"postural_torques: unknown base body {base!r}")
    order = [b for b in WHOLE_SPINE_BODIES if WHOLE_SPINE_BODIES.index(b) <= WHOLE_SPINE_BODIES.index(base)]
    weight = np.array([0.0, 0.0, -gravity])
    torques = {body: np.zeros(3) for body in order}
    for index in range(len(order) - 1):
        upper, lower = order[index], order[index + 1]
        level = f"{upper}-{lower}"
        centre = (disc_frame(model, upper, lower)[0] if level in DISC_LEVELS or level in THORACOLUMBAR_LEVELS
                  else model.joint_centre(level))
        above = order[:index + 1]
        gravity_moment = sum(np.cross(model.body(b)["cg"] - centre, model.body(b)["mass"] * weight) for b in above)
        for body, (force, torque) in (extra_loads or {}).items():
            if body in above:
                gravity_moment = gravity_moment + np.cross(model.body(body)["cg"] - centre, force) + torque
        torques[upper] -= gravity_moment  # the pair cancels the gravity moment the level would carry
        torques[lower] += gravity_moment
    return torques


def gravity_equilibrium(model: ResolvedModel, gravity: float, load_steps: int | None = None, context: str = "gravity",
                        postural_hold: bool = True):
    """Static equilibrium of the head-neck (T1 held by the driven-base joint at its initial pose)
    under gravity, with the postural moments (:func:`postural_torques`) unless ``postural_hold`` is
    False: the posture a dynamic run with gravity starts from, at rest. Returns
    (position coordinates, static result, built model).

    ``load_steps`` default: 1 with the postural moments (Newton from the reference posture at full
    load, as :func:`spine_model.whole_spine.whole_spine_equilibrium`: the held posture is within
    about 1 deg of the reference, while a load ramp through the soft upper cervical neutral zones
    can overshoot onto the stiff bony contacts and land on a flexed or extended branch), 10
    without them (the head hangs far from the reference)."""
    if load_steps is None:
        load_steps = 1 if postural_hold else 10
    torques = postural_torques(model, gravity) if postural_hold else {}
    # static solve: user-function loads see t = load factor and ramp with gravity
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True, gravity=gravity,
                                      body_torques=ramped_loads(torques)))
    result = run_static(built, load_steps, context=f"{context}: static equilibrium under gravity")
    if postural_hold:
        deviation = upright_deviation_deg(built, result)
        if deviation > MAX_HELD_DEVIATION_DEG:
            raise SimulationError(f"{context}: the held posture under gravity deviates {deviation:.1f} deg from the "
                                  f"reference at one level (> {MAX_HELD_DEVIATION_DEG} deg): the static solve "
                                  "landed on another branch")
    return static_coordinates(built), result, built


MAX_HELD_DEVIATION_DEG = 3.0
"""[deg] largest intervertebral rotation of the held posture under gravity accepted as the upright
rest state (found: 0.7 deg, from the axial / shear deflections); beyond it the solve is wrong."""


def muscle_rest_state(model: ResolvedModel, controller, gravity: float, case: str, muscle_paths=None):
    """The 72 HYOID muscles under the closed-loop controller, holding the upright posture under
    gravity (T1 held by the driven-base joint): the tonic activation (static optimisation,
    :func:`spine_model.musculature.tonic_activation`, with the controller's co-contraction), then
    the static equilibrium with the muscle loads following the pose
    (:func:`spine_model.musculature.equilibrate`). Raises if a level of the held posture deviates
    more than :data:`MAX_HELD_DEVIATION_DEG` from the reference. Returns (musculature, tonic,
    equilibrium). ``muscle_paths``: a path table (muscle_paths.csv layout, e.g. the curved paths of
    :func:`spine_model.muscle_via.model_curved_paths`); default the straight HYOID paths."""
    from spine_model.musculature import CONTROLLED, Musculature, equilibrate, tonic_activation

    musculature = Musculature(model, CONTROLLED, controller=controller, paths=muscle_paths)
    tonic = tonic_activation(model, musculature, gravity, controller.co_contraction)
    musculature.set_tonic_activation(tonic.activation, tonic.extensor_sign, tonic.lateral_sign)
    options = BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True, gravity=gravity)
    rest = equilibrate(model, musculature, options, load_steps=EQUILIBRIUM_LOAD_STEPS, context=f"{case}: muscle equilibrium")
    head_pitch = float(np.degrees(np.arctan2(rest.rotations["C0"][0, 2], rest.rotations["C0"][0, 0])))
    if abs(head_pitch) > MAX_HELD_HEAD_PITCH_DEG:
        raise SimulationError(f"{case}: the head held by the muscles under gravity is pitched {head_pitch:.1f} deg "
                              f"from the upright reference (> {MAX_HELD_HEAD_PITCH_DEG} deg)")
    order = list(BODIES)
    rest.level_rotation_deg = {f"{u}-{l}": float(np.degrees(_rotation_vector(rest.rotations[l].T @ rest.rotations[u])[1]))
                               for u, l in zip(order[:-1], order[1:])}
    rest.head_pitch_deg = head_pitch
    # the controller's activation at this rest state is the starting activation of the dynamic run
    R = np.array([rest.rotations[b] for b in musculature._free] + [np.eye(3)])
    musculature.set_tonic_activation(controller.static_activation(musculature, R), tonic.extensor_sign,
                                     tonic.lateral_sign)
    return musculature, tonic, rest


MAX_HELD_HEAD_PITCH_DEG = 3.0
"""[deg] largest head pitch of the muscle-held rest posture accepted as the volunteers' upright initial
posture (the NBDL head angle is measured from t = 0; ASSUMPTION: they sat with the head upright as in
the HYOID reference geometry)."""


def _rotation_vector(rotation: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation
    return Rotation.from_matrix(rotation).as_rotvec()


def run_nbdl_frontal(model: ResolvedModel, motion, settings: SolverSettings, gravity: float = G_STANDARD,
                     case: str = "nbdl", postural_hold: bool = True,
                     controller=None, muscle_paths=None) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """NBDL frontal: T1 driven by the measured T1 motion (:class:`spine_model.nbdl.T1Motion`), gravity
    on, starting at rest.

    ``controller`` None: no muscles; the static equilibrium under gravity with the postural moments
    that stand in for the volunteers' tonic neck muscles (:func:`postural_torques`) unless
    ``postural_hold`` is False. A :class:`spine_model.musculature.NeckController`: the 72 HYOID
    muscles hold the head (:func:`muscle_rest_state`, no postural moments) and react under the
    controller during the impact; ``muscle_paths``: their path table (:func:`muscle_rest_state`).

    The time series holds the results contract plus sled-frame channels compared with the
    volunteers: head CG and occipital-condyle (C0-C1 joint centre, on the head) displacements,
    head angle, head CG absolute accelerations (sled axes) and head angular acceleration.
    """
    musculature, tonic, rest = None, None, None
    if controller is None:
        coordinates, equilibrium, _ = gravity_equilibrium(model, gravity, context=case, postural_hold=postural_hold)
        torques = postural_torques(model, gravity) if postural_hold else {}
    else:
        musculature, tonic, rest = muscle_rest_state(model, controller, gravity, case, muscle_paths=muscle_paths)
        coordinates, torques = rest.coordinates, {}
        equilibrium = {"rotations": {"C0": rest.rotations["C0"][None]}, "positions": {"C0": rest.positions["C0"][None]}}
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True, base_motion=motion,
                                      gravity=gravity, body_torques=constant_loads(torques), musculature=musculature))
    run = run_dynamic(built, settings, context=case, initial_coordinates=coordinates, acceleration_bodies=("C0",))
    series = timeseries(built, run)
    time_s, positions, rotations = run["time_s"], run["positions"], run["rotations"]
    sled = np.column_stack([motion.sled_position(time_s), np.zeros_like(time_s), np.zeros_like(time_s)])
    condyle = point_trajectory(positions, rotations, built, "C0", model.joint_centre("C0-C1"))
    extra = {}
    for name, track in (("head", positions["C0"]), ("oc", condyle), ("t1", positions["T1"])):
        in_sled = (track - sled - (track[0] - sled[0])) * 1e3
        extra[f"{name}_x_sled_mm"], extra[f"{name}_z_sled_mm"] = in_sled[:, 0], in_sled[:, 2]
    head_angle = np.unwrap(np.arctan2(rotations["C0"][:, 0, 2], rotations["C0"][:, 0, 0]))
    t1_angle = np.arctan2(rotations["T1"][:, 0, 2], rotations["T1"][:, 0, 0])
    extra["head_angle_deg"] = np.degrees(head_angle - head_angle[0])
    extra["t1_angle_deg"] = np.degrees(t1_angle - t1_angle[0])
    linear, angular = run["accelerations"]["C0"]
    # the model frame is inertial, gravity is a load: the CG acceleration is the absolute one
    extra["head_accel_x_g"], extra["head_accel_z_g"] = linear[:, 0] / G_STANDARD, linear[:, 2] / G_STANDARD
    extra["head_angular_accel_y_rad_per_s2"] = angular[:, 1]
    series = pd.concat([series, pd.DataFrame(extra)], axis=1)
    check_finite_and_bounded(series, case)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    equilibrium_angle = np.degrees(np.arctan2(equilibrium["rotations"]["C0"][-1, 0, 2],
                                              equilibrium["rotations"]["C0"][-1, 0, 0]))
    head_drop = (equilibrium["positions"]["C0"][-1] - model.body("C0")["cg"]) * 1e3
    metrics = pd.DataFrame([
        {"metric": "gravity_head_flexion_deg", "value": float(equilibrium_angle), "unit": "deg"},
        {"metric": "gravity_head_x_mm", "value": float(head_drop[0]), "unit": "mm"},
        {"metric": "gravity_head_z_mm", "value": float(head_drop[2]), "unit": "mm"},
        {"metric": "peak_head_flexion_deg", "value": float(extra["head_angle_deg"].max()), "unit": "deg"},
        {"metric": "time_peak_head_flexion_ms", "value": float(series["time_ms"].iloc[np.argmax(extra["head_angle_deg"])]), "unit": "ms"},
        {"metric": "max_head_x_sled_mm", "value": float(extra["head_x_sled_mm"].max()), "unit": "mm"},
        {"metric": "min_head_z_sled_mm", "value": float(extra["head_z_sled_mm"].min()), "unit": "mm"},
        {"metric": "min_head_accel_x_g", "value": float(extra["head_accel_x_g"].min()), "unit": "g"},
    ])
    info = {"wall_seconds": run["wall_seconds"], "steps": run["steps"], "simulated_seconds": settings.end_time,
            "poses": pose_table(built, run), "tonic": tonic, "rest": rest,
            "max_force_ratio": max_muscle_force_ratio(musculature, series, case)}
    return series, metrics, info


MAX_MUSCLE_FORCE_RATIO = 1.8
"""[-] physiological bound of the Hill element's tension over its maximum isometric force (eccentric
force plateau of the Millard force-velocity curve, about 1.8 in lengthening; the issue's bound)."""


def max_muscle_force_ratio(musculature, series: pd.DataFrame, case: str) -> float:
    """Largest tension / max isometric force of any muscle over the run (nan without muscles);
    raises beyond :data:`MAX_MUSCLE_FORCE_RATIO` (a diverging or non-physical muscle state)."""
    if musculature is None:
        return float("nan")
    force = series[[f"muscle_force_{n}_N" for n in musculature.names]].to_numpy()
    ratio = float((force / np.array([p.max_isometric_force for p in musculature.parameters])).max())
    if not ratio <= MAX_MUSCLE_FORCE_RATIO:
        raise SimulationError(f"{case}: a muscle force reaches {ratio:.2f} x its maximum isometric force "
                              f"(> {MAX_MUSCLE_FORCE_RATIO})")
    return ratio


def run_lateral(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = G_STANDARD,
                case: str = "lateral", controller=None, muscle_paths=None) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Lateral sled: T1 translates (no rotation) with a pulse along y, gravity on, from rest: with
    the postural moments (:func:`postural_torques`) and no muscles (``controller`` None), or with
    the muscles held and controlled as in :func:`run_nbdl_frontal`. The time series adds the head
    CG absolute acceleration (global axes) in g. ``muscle_paths``: as :func:`run_nbdl_frontal`."""
    musculature, tonic, rest = None, None, None
    if controller is None:
        coordinates, _, _ = gravity_equilibrium(model, gravity, context=case)
        torques = postural_torques(model, gravity)
    else:
        musculature, tonic, rest = muscle_rest_state(model, controller, gravity, case, muscle_paths=muscle_paths)
        coordinates, torques = rest.coordinates, {}
    built = build(model, BuildOptions(bodies=list(BODIES), fixed_body="T1", driven_base=True,
                                      base_acceleration=pulse, gravity=gravity,
                                      body_torques=constant_loads(torques), musculature=musculature))
    run = run_dynamic(built, settings, context=case, initial_coordinates=coordinates, acceleration_bodies=("C0",))
    series = timeseries(built, run, base_acceleration=pulse)
    linear, _ = run["accelerations"]["C0"]
    # the model frame moves with T1 (d'Alembert loads): absolute = relative + T1 acceleration
    base = np.array([pulse(t) for t in run["time_s"]])
    absolute = (linear + base) / G_STANDARD
    series = pd.concat([series, pd.DataFrame({"head_accel_x_g": absolute[:, 0], "head_accel_y_g": absolute[:, 1],
                                              "head_accel_z_g": absolute[:, 2]})], axis=1)
    check_finite_and_bounded(series, case)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    time_ms = series["time_ms"].to_numpy()
    metrics = pd.DataFrame([
        {"metric": "peak_abs_head_accel_y_g", "value": float(np.abs(absolute[:, 1]).max()), "unit": "g"},
        {"metric": "time_peak_abs_head_accel_y_ms", "value": float(time_ms[np.argmax(np.abs(absolute[:, 1]))]), "unit": "ms"},
        {"metric": "peak_abs_head_y_mm", "value": float(series["head_y_mm"].abs().max()), "unit": "mm"},
        {"metric": "peak_abs_head_lateral_bending_deg", "value": float(series["head_lateral_bending_deg"].abs().max()), "unit": "deg"},
        {"metric": "max_abs_head_rotation_deg", "value": float(series["head_rotation_deg"].abs().max()), "unit": "deg"},
    ])
    info = {"wall_seconds": run["wall_seconds"], "steps": run["steps"], "simulated_seconds": settings.end_time,
            "poses": pose_table(built, run), "tonic": tonic, "rest": rest,
            "max_force_ratio": max_muscle_force_ratio(musculature, series, case)}
    return series, metrics, info


def vertical_loading(model: ResolvedModel, max_force_N: float, direction: str, load_steps: int = 20) -> pd.DataFrame:
    """Axial loading of the whole cervical spine, T1 fixed: a vertical force at the head CG, the head
    guided so that it only translates vertically (no rotation, no horizontal motion: the
    end condition of axial column tests with a constrained head). ``direction`` 'compression'
    (force down) or 'tension'. Returns load steps: force [N] (tension +), head z displacement [mm]
    (up +), and per level the sagittal rotation [deg] (the curvature change)."""
    force = axial_load(max_force_N, direction)
    return guided_axial_curve(model, list(BODIES), "T1", "C0", force, load_steps, "head_z_mm",
                              f"vertical loading {direction}")


def guided_axial_curve(model: ResolvedModel, bodies: list[str], fixed_body: str, loaded_body: str,
                       force: np.ndarray, load_steps: int, displacement_column: str, context: str) -> pd.DataFrame:
    """Static axial column test: ``force`` [N, global] ramped at the CG of ``loaded_body``, which is
    guided to pure vertical translation, ``fixed_body`` fixed. Returns per load step force_N (the z
    component, tension +), ``displacement_column`` (the loaded body's z displacement [mm], up +)
    and rotation_<upper>-<lower>_deg (sagittal) of every level of ``bodies``."""
    built = build(model, BuildOptions(bodies=list(bodies), fixed_body=fixed_body, vertical_guide=loaded_body,
                                      body_forces={loaded_body: lambda factor: factor * force}))
    result = run_static(built, load_steps, context=context)
    loaded = result["positions"][loaded_body]
    frame = {"force_N": result["load_factor"] * force[2], displacement_column: (loaded[:, 2] - loaded[0, 2]) * 1e3}
    for upper, lower in zip(bodies[:-1], bodies[1:]):
        frame[f"rotation_{upper}-{lower}_deg"] = np.degrees(relative_rotations(result["rotations"], upper, lower)[:, 1])
    frame = pd.DataFrame(frame)
    check_finite_and_bounded(frame, context)
    return frame


def whiplash_metrics(series: pd.DataFrame) -> pd.DataFrame:
    """Peak values and their times from a whiplash time series (metric, value, unit).

    Rotations are measured from the posture at t = 0 (the rest posture the run starts from:
    the reference geometry without muscles, the static equilibrium with them), as the paper's
    kinematics start from zero; head translations are displacements from t = 0 already.
    """
    rows = []
    time = series["time_ms"].to_numpy()
    series = series.copy()
    for column in [c for c in series.columns if c == "head_rotation_deg" or c.startswith("rotation_")]:
        series[column] = series[column] - series[column].iloc[0]

    def add(metric, value, unit):
        rows.append({"metric": metric, "value": float(value), "unit": unit})

    head = series["head_rotation_deg"].to_numpy()
    add("peak_head_extension_deg", max(0.0, -head.min()), "deg")
    add("time_peak_head_extension_ms", time[np.argmin(head)], "ms")
    add("peak_head_flexion_deg", max(0.0, head.max()), "deg")
    add("min_head_x_mm", series["head_x_mm"].min(), "mm")
    add("time_min_head_x_ms", time[np.argmin(series["head_x_mm"].to_numpy())], "ms")
    add("min_head_z_mm", series["head_z_mm"].min(), "mm")
    add("time_min_head_z_ms", time[np.argmin(series["head_z_mm"].to_numpy())], "ms")
    add("final_head_rotation_deg", head[-1], "deg")
    add("max_abs_head_lateral_mm", series["head_y_mm"].abs().max(), "mm")
    for level in LEVELS:
        rotation = series[f"rotation_{level}_deg"].to_numpy()
        add(f"max_flexion_{level}_deg", max(0.0, rotation.max()), "deg")
        add(f"max_extension_{level}_deg", max(0.0, -rotation.min()), "deg")
        add(f"time_max_extension_{level}_ms", time[np.argmin(rotation)], "ms")
        add(f"max_abs_lateral_bending_{level}_deg", series[f"lateral_bending_{level}_deg"].abs().max(), "deg")
        add(f"max_abs_axial_rotation_{level}_deg", series[f"axial_rotation_{level}_deg"].abs().max(), "deg")
    for level in DISC_LEVELS:
        force = series[f"disc_axial_{level}_N"].to_numpy()
        add(f"max_disc_tension_{level}_N", max(0.0, force.max()), "N")
        add(f"max_disc_compression_{level}_N", max(0.0, -force.min()), "N")
    for level in DISC_LEVELS:
        shear = series[f"disc_shear_x_{level}_N"].to_numpy()
        add(f"max_disc_anterior_shear_{level}_N", max(0.0, shear.max()), "N")
        add(f"max_disc_posterior_shear_{level}_N", max(0.0, -shear.min()), "N")
        closures = series.filter(regex=f"^facet_closure_.*_{level}_mm$").to_numpy()
        add(f"max_facet_closure_{level}_mm", max(0.0, closures.max()), "mm")
    for level in ("C0-C1", "C1-C2"):
        force = series[f"articulation_axial_{level}_N"].to_numpy()
        add(f"max_articulation_tension_{level}_N", max(0.0, force.max()), "N")
        add(f"max_articulation_compression_{level}_N", max(0.0, -force.min()), "N")
    for level in ("C0-C1", "C1-C2", *DISC_LEVELS):
        penetration = series.filter(regex=f"^bony_contact_penetration_.*_{level}_mm$").to_numpy()
        if penetration.size:
            add(f"max_bony_contact_penetration_{level}_mm", max(0.0, penetration.max()), "mm")
    for level in LEVELS:
        if f"section_force_z_{level}_N" not in series.columns:  # a time series without section loads
            continue
        # section load of the level's passive tissues on the upper vertebra (simulate.section_load)
        axial, shear = series[f"section_force_z_{level}_N"].to_numpy(), series[f"section_force_x_{level}_N"].to_numpy()
        moment = series[f"section_moment_y_{level}_Nm"].to_numpy()
        add(f"max_section_tension_{level}_N", max(0.0, -axial.min()), "N")
        add(f"max_section_compression_{level}_N", max(0.0, axial.max()), "N")
        add(f"max_section_posterior_shear_{level}_N", max(0.0, shear.max()), "N")
        add(f"max_section_anterior_shear_{level}_N", max(0.0, -shear.min()), "N")
        add(f"max_section_extension_moment_{level}_Nm", max(0.0, moment.max()), "Nm")
        add(f"time_max_section_extension_moment_{level}_ms", time[np.argmax(moment)], "ms")
        add(f"max_section_flexion_moment_{level}_Nm", max(0.0, -moment.min()), "Nm")
    ratios = [c for c in series.columns if c.startswith("ligament_ratio_")]
    if ratios:
        add("max_ligament_failure_ratio", series[ratios].to_numpy().max(), "-")
    return pd.DataFrame(rows)


def pose_table(built, run) -> pd.DataFrame:
    """Body CG positions and sagittal angles at every output time (for posture figures)."""
    rows = []
    time_ms = run["time_s"] * 1e3
    for body in built.cg:
        positions = run["positions"][body]
        rotations = run["rotations"][body]
        angle = np.degrees(np.arctan2(rotations[:, 0, 2], rotations[:, 0, 0]))  # about +y
        for i in range(len(time_ms)):
            rows.append((time_ms[i], body, *positions[i], angle[i]))
    return pd.DataFrame(rows, columns=["time_ms", "body", "x_m", "y_m", "z_m", "sagittal_angle_deg"])


# ---------------------------------------------------------------------------------------------
# Motion segment (paper Fig 6) and flexibility (calibration)
# ---------------------------------------------------------------------------------------------
def segment_response(model: ResolvedModel, level: str, load: str, force_N: float, moment_Nm: float,
                     load_steps: int = 10) -> pd.DataFrame:
    """Static response of a motion segment, lower vertebra fixed, to one of the Fig 6 loads.

    Returns one row per load step: load factor, applied load, the translations [mm] of the upper
    vertebra's disc-centre point and its rotations [deg] (rotation vector relative to the lower
    vertebra: x = right lateral bending, y = flexion, z = left axial rotation).
    """
    if load not in SEGMENT_LOADS:
        raise KeyError(f"unknown segment load '{load}'; expected one of {sorted(SEGMENT_LOADS)}")
    kind, axis, sign = SEGMENT_LOADS[load]
    upper, lower = level.split("-")
    vector = np.zeros(3)
    vector[axis] = sign * (force_N if kind == "force" else moment_Nm)
    if level in DISC_LEVELS:
        centre, _ = disc_frame(model, upper, lower)
    else:
        centre = model.joint_centre(level)
    options = BuildOptions(bodies=[upper, lower], fixed_body=lower)
    if kind == "force":
        # a force through the upper vertebra's CG is shifted to the disc centre by adding its moment
        lever = centre - model.body(upper)["cg"]
        options.body_forces[upper] = lambda factor: factor * vector
        options.body_torques[upper] = lambda factor: factor * np.cross(lever, vector)
    else:
        options.body_torques[upper] = lambda factor: factor * vector
    built = build(model, options)
    result = run_static(built, load_steps, context=f"segment {level} {load}")
    point = point_trajectory(result["positions"], result["rotations"], built, upper, centre)
    translation = (point - centre) * 1e3
    rotation = np.degrees(relative_rotations(result["rotations"], upper, lower))
    frame = pd.DataFrame({
        "load_factor": result["load_factor"],
        "load_value": result["load_factor"] * sign * (force_N if kind == "force" else moment_Nm),
        "load_unit": "N" if kind == "force" else "Nm",
        "translation_x_mm": translation[:, 0], "translation_y_mm": translation[:, 1],
        "translation_z_mm": translation[:, 2],
        "rotation_x_deg": rotation[:, 0], "rotation_y_deg": rotation[:, 1], "rotation_z_deg": rotation[:, 2],
    })
    check_finite_and_bounded(frame.select_dtypes("number"), f"segment {level} {load}")
    return frame


def flexibility_curve(model: ResolvedModel, level: str, direction: str, moment_Nm: float = 1.0,
                      load_steps: int = 12) -> pd.DataFrame:
    """Moment-rotation curve for +/- pure moments in Panjabi's sign convention.

    ``level`` is a motion segment (C4-C5) or a multi-level unit (C0-C2: C0, C1 and C2, the
    intermediate vertebra free, as Nightingale 2007 tested O-C2); the moment acts on the upper
    body, the lower is fixed, the rotation is that of the upper relative to the lower body.
    Columns: level, direction, moment_Nm, rotation_deg (flexion / left bending / left axial rotation +).
    """
    axis, panjabi_sign = DIRECTION_AXIS[direction]
    upper, lower = level.split("-")
    if upper not in BODIES or lower not in BODIES or BODIES.index(lower) <= BODIES.index(upper):
        raise ValueError(f"flexibility unit '{level}': expected <upper>-<lower> with bodies of {BODIES}, upper first")
    bodies = BODIES[BODIES.index(upper):BODIES.index(lower) + 1]
    rows = []
    for sign in (+1, -1):
        vector = np.zeros(3)
        vector[axis] = sign * panjabi_sign * moment_Nm
        options = BuildOptions(bodies=bodies, fixed_body=lower,
                               body_torques={upper: (lambda factor, v=vector: factor * v)})
        built = build(model, options)
        result = run_static(built, load_steps, context=f"flexibility {level} {direction}")
        rotation = np.degrees(relative_rotations(result["rotations"], upper, lower)[:, axis])
        for factor, angle in zip(result["load_factor"][1:], rotation[1:]):
            rows.append({"level": level, "direction": direction,
                         "moment_Nm": sign * factor * moment_Nm, "rotation_deg": panjabi_sign * angle})
    curve = pd.DataFrame(rows).sort_values("moment_Nm").reset_index(drop=True)
    if not np.all(np.isfinite(curve["rotation_deg"])) or curve["rotation_deg"].abs().max() > 90:
        raise SimulationError(f"flexibility {level} {direction}: non-physical rotation; the solve diverged")
    return curve


EQUILIBRIUM_LOAD_STEPS = 3
"""Load steps of the static equilibrium with the controlled muscles under gravity (1 step: Newton needs
about 5x longer from the reference at full load)."""
