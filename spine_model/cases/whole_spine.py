"""Whole-spine cases (C0 ... T1, T2-T12, L1-L5, S1): seated rear impact, the T1-driven whiplash
consistency check against the cervical model, and vertical loading of the thoracolumbar column.

Thoracolumbar levels are one linear bushing each (see :mod:`spine_model.calibration.thoracolumbar`);
the cervical spine is the unchanged cervical model (discs, articulations, ligaments, facets).
No muscles; the tonic posture is held by the postural moment pairs of
:func:`spine_model.loading.posture.postural_torques` about the sacrum chain. No seat back, no belt, no
pelvis / thigh contact: the sacrum is the only body that is driven.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from spine_model import G_STANDARD
from spine_model.mbs.builder import BuildOptions, build, symbolic_contact_function
from spine_model.cases.segment import axial_load, guided_axial_curve
from spine_model.mbs.builder import constant_loads, ramped_loads
from spine_model.cases.whiplash import pose_table, run_whiplash
from spine_model.loading.posture import postural_torques
from spine_model.cases.result import CaseRun
from spine_model.model.parameters import BODIES, WHOLE_SPINE_BODIES, ResolvedModel
from spine_model.loading.pulses import Pulse
from spine_model.mbs.simulate import (SimulationError, SolverSettings, check_finite_and_bounded, run_dynamic,
                                      run_static, static_coordinates, timeseries)

BASE = "S1"
MAX_HEAD_DISPLACEMENT_FROM_SACRUM_MM = 1700.0  # about twice the head CG height above the sacrum
THORACOLUMBAR_COLUMN = WHOLE_SPINE_BODIES[WHOLE_SPINE_BODIES.index("T1"):]  # T1 ... S1


def postural_stiffness(model: ResolvedModel, gravity: float, base: str = BASE) -> dict[str, np.ndarray]:
    """Rotational stiffness [Nm/rad] about the disc-frame x, y, z axes per thoracolumbar level that
    stands for the tonic trunk muscles' stiffness (with the postural moments of
    :func:`spine_model.loading.posture.postural_torques`, which only balance the upright posture).

    The passive thoracolumbar column cannot carry the trunk: the gravitational (negative) stiffness
    of everything above a level against a rigid tilt about it, W_above x (z_CG,above - z_centre), exceeds
    the fitted segment stiffness at the lower levels, so the upright equilibrium is unstable and the
    static solve collapses. Each level gets trunk.postural_stiffness_factor x that value in flexion /
    extension and lateral bending (none in axial rotation, on which gravity has no such effect).
    ASSUMPTION (no trunk-muscle stiffness data in shared/)."""
    from spine_model.model.definition import disc_frame
    from spine_model.model.parameters import THORACOLUMBAR_LEVELS
    factor = model.value("trunk.postural_stiffness_factor")
    order = [b for b in WHOLE_SPINE_BODIES if WHOLE_SPINE_BODIES.index(b) <= WHOLE_SPINE_BODIES.index(base)]
    stiffness = {}
    for index in range(len(order) - 1):
        level = f"{order[index]}-{order[index + 1]}"
        if level not in THORACOLUMBAR_LEVELS:
            continue
        centre = disc_frame(model, order[index], order[index + 1])[0]
        above = order[:index + 1]
        mass = sum(model.body(b)["mass"] for b in above)
        height = sum(model.body(b)["mass"] * model.body(b)["cg"][2] for b in above) / mass - centre[2]
        k = factor * mass * gravity * max(height, 0.0)
        stiffness[level] = np.array([k, k, 0.0])
    return stiffness


def whole_spine_equilibrium(model: ResolvedModel, gravity: float = G_STANDARD, load_steps: int = 1,
                            context: str = "whole spine", attachments: tuple = ()):
    """Static equilibrium of the whole spine, sacrum held by the driven-base joint at its initial
    pose, under gravity and the postural moments about the sacrum chain. Returns (position
    coordinates, static result, built model): the rest state a dynamic run starts from.

    One load step (Newton from the reference posture at full load) by default: the upright
    posture is within about 0.5 deg of the reference, while a load ramp fails near load factor
    0.33 and its retries (run_static: 4x more steps) can land on a collapsed, flexed branch of the
    head-neck; :func:`upright_deviation_deg` checks the result. ``attachments`` (e.g. the
    :class:`SeatBack`) take part in the equilibrium as in the dynamic run."""
    torques = postural_torques(model, gravity, base=BASE)
    built = build(model, BuildOptions(bodies=list(WHOLE_SPINE_BODIES), fixed_body=BASE, driven_base=True,
                                      gravity=gravity, level_rotational_stiffness=postural_stiffness(model, gravity),
                                      body_torques=ramped_loads(torques),
                                      attachments=attachments))
    result = run_static(built, load_steps, context=f"{context}: static equilibrium under gravity")
    return static_coordinates(built), result, built


def _sagittal_angle(rotations: dict, upper: str, lower: str) -> np.ndarray:
    """Sagittal angle [deg] of ``upper`` relative to ``lower`` (flexion +), unwrapped."""
    matrices = np.einsum("nji,njk->nik", rotations[lower], rotations[upper])
    return np.degrees(np.unwrap(np.arctan2(matrices[:, 0, 2], matrices[:, 0, 0])))


REAR_IMPACT_MUSCLE_STATES = ("none", "passive")


def thoracolumbar_musculature(model: ResolvedModel, state: str = "passive", coupling: str = "explicit"):
    """The thoracolumbar erector spinae and multifidus (126 muscles, MyoTorso) as a
    :class:`spine_model.mbs.musculature.Musculature` in ``state`` (baseline excitation, the cervical
    muscle element and activation constants).

    ``coupling`` 'explicit' by default: the semi-implicit damping of the cervical muscles cures an
    instability on the light C1 (0.4 kg), which carries no thoracolumbar muscle; on the trunk bodies
    the explicit force is stable, 1.5x faster (no damper per muscle segment) and gives the same 4.5 g
    rear impact to within 0.001 deg (tests/physics/test_whole_spine.py compares the two)."""
    from spine_model.mbs.musculature import Musculature, load_thoracolumbar_muscle_tables
    muscles, paths = load_thoracolumbar_muscle_tables()
    return Musculature(model, state, muscles=muscles, paths=paths, coupling=coupling)


def rest_muscle_loads(model: ResolvedModel, musculature) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """{body: (force, torque)} [N, Nm, global, at the CG] of ``musculature`` at rest activation in the
    reference posture (every whole-spine body at its table CG, unrotated)."""
    cg = {b: model.body(b)["cg"] for b in WHOLE_SPINE_BODIES}
    musculature.bind(list(WHOLE_SPINE_BODIES), cg)
    loads = musculature.body_loads(cg, {b: np.eye(3) for b in WHOLE_SPINE_BODIES})
    return {b: (loads["force"][b], loads["torque"][b]) for b in loads["force"]}


def run_rear_impact(model: ResolvedModel, pulse: Pulse, settings: SolverSettings, gravity: float = G_STANDARD,
                    case: str = "whole_spine_rear_impact", seat_back: bool = True,
                    muscles: str = "none", muscle_coupling: str = "explicit") -> tuple[pd.DataFrame, pd.DataFrame, CaseRun]:
    """Seated whole spine, sacrum driven horizontally by ``pulse`` (d'Alembert base acceleration on a
    translating, non-rotating sacrum; the sacrum is the driven base held at its pose), gravity on
    with the postural moments, starting at rest from the static equilibrium; with ``seat_back``
    (default) the trunk is supported by :class:`SeatBack`, which takes part in the equilibrium.
    ``muscles`` 'passive': the thoracolumbar muscles (:func:`thoracolumbar_musculature`) act too;
    the postural moments also balance their resting moments in the reference posture
    (:func:`rest_muscle_loads`), and the rest state is the static equilibrium with the muscle loads
    following the pose (:func:`spine_model.mbs.musculature.equilibrate`). The cervical muscles are not
    part of this case.

    Time series: the results contract of :func:`spine_model.mbs.simulate.timeseries` relative to the
    sacrum (rotation_<upper>-<lower>_deg for every level C0-C1 ... L5-S1, head_* of C0 relative to
    S1; the base acceleration column is renamed sacrum_accel_g), plus T1 relative to the sacrum
    (t1_x_mm, t1_z_mm displacement of its CG, t1_rotation_deg sagittal angle, flexion +), the head
    relative to T1 (head_rotation_t1_deg, head_x_t1_mm, head_z_t1_mm, as in the cervical case) and
    the head CG absolute acceleration (head_accel_x_g, head_accel_z_g)."""
    if muscles not in REAR_IMPACT_MUSCLE_STATES:
        raise ValueError(f"rear impact muscles must be one of {REAR_IMPACT_MUSCLE_STATES}, got {muscles!r}")
    # the rest posture without the seat back places the seat: Newton from the reference pose with the
    # seat-back contacts in place (zero stiffness at their toe, the trunk pressing on them) can
    # converge on a forward-folded branch (it does with the three-plane thoracic laws); with the
    # plane touching the most posterior spinous tip AT REST, that rest posture is the equilibrium
    # with the seat too (every contact just touching, no force)
    rest_coordinates, rest, _ = whole_spine_equilibrium(model, gravity, context=case)
    attachments = (SeatBack(model, rest_tips=rest_spinous_tips(model, rest)),) if seat_back else ()
    musculature = thoracolumbar_musculature(model, coupling=muscle_coupling) if muscles == "passive" else None
    # with muscles the postural moments also balance their resting moment across each level in the
    # reference posture (the tonic hold stands for whatever keeps the seated posture; without it the
    # extensors' resting tension bends the trunk back and the neck flexes by about 30 deg)
    torques = postural_torques(model, gravity, base=BASE,
                               extra_loads=None if musculature is None else rest_muscle_loads(model, musculature))
    # the seated whole spine at rest (static loads ramp with the load factor); the dynamic run adds
    # the pulse, holds the postural moments constant and attaches the muscles
    rest_options = BuildOptions(bodies=list(WHOLE_SPINE_BODIES), fixed_body=BASE, driven_base=True,
                                gravity=gravity, body_torques=ramped_loads(torques),
                                level_rotational_stiffness=postural_stiffness(model, gravity),
                                attachments=attachments)
    if musculature is None:
        coordinates, equilibrium = rest_coordinates, rest
    else:
        from spine_model.mbs.musculature import equilibrate
        # one load step, as whole_spine_equilibrium (a ramp lands on a flexed branch of the neck),
        # Newton starting from the rest posture without muscles: the postural moments balance the
        # muscles' resting moments, so the two postures are close, and Newton from the reference
        # pose can overshoot into a diverging iterate (the soft thoracolumbar discs, slack-free
        # ligaments at their toe)
        start = rest_coordinates
        equilibrium = equilibrate(model, musculature, rest_options, load_steps=1, context=f"{case}: muscle equilibrium",
                                  initial_coordinates=start)
        coordinates = equilibrium.coordinates
    built = build(model, dataclasses.replace(rest_options, base_acceleration=pulse, body_torques=constant_loads(torques),
                                             musculature=musculature))
    run = run_dynamic(built, settings, context=case, initial_coordinates=coordinates, acceleration_bodies=("C0",))
    series = timeseries(built, run, base_acceleration=pulse).rename(columns={"t1_accel_g": "sacrum_accel_g"})
    positions, rotations = run["positions"], run["rotations"]
    t1 = (positions["T1"] - positions[BASE]) * 1e3
    head_t1 = (positions["C0"] - positions["T1"]) * 1e3
    linear, _ = run["accelerations"]["C0"]
    base = np.array([pulse(t) for t in run["time_s"]])
    absolute = (linear + base) / G_STANDARD  # the model frame moves with the sacrum
    extra = pd.DataFrame({
        "t1_x_mm": t1[:, 0] - t1[0, 0], "t1_z_mm": t1[:, 2] - t1[0, 2],
        "t1_rotation_deg": _sagittal_angle(rotations, "T1", BASE),
        "head_rotation_t1_deg": _sagittal_angle(rotations, "C0", "T1"),
        "head_x_t1_mm": head_t1[:, 0] - head_t1[0, 0], "head_z_t1_mm": head_t1[:, 2] - head_t1[0, 2],
        "head_accel_x_g": absolute[:, 0], "head_accel_z_g": absolute[:, 2]})
    series = pd.concat([series, extra], axis=1)
    if musculature is not None:
        series = pd.concat([series, musculature.timeseries_columns(run["time_s"])], axis=1)
    check_whole_spine_series(series, case)
    metrics = rear_impact_metrics(series)
    info = CaseRun(wall_seconds=run["wall_seconds"], steps=run["steps"], simulated_seconds=settings.end_time,
                   poses=pose_table(built, run), definition=built.definition, equilibrium=equilibrium)
    return series, metrics, info


def check_whole_spine_series(series: pd.DataFrame, case: str) -> None:
    """The divergence guards of a whole-spine time series. The cervical head-displacement guard
    (500 mm relative to T1) does not fit a head measured from the sacrum, 0.85 m below it: the level
    rotation guard applies, and a head displacement guard of twice that length (beyond it the chain
    would have to stretch)."""
    check_finite_and_bounded(series.drop(columns=["head_x_mm", "head_y_mm", "head_z_mm"]), case)
    reach = float(np.abs(series[["head_x_mm", "head_y_mm", "head_z_mm"]].to_numpy()).max())
    if reach > MAX_HEAD_DISPLACEMENT_FROM_SACRUM_MM:
        raise SimulationError(f"{case}: head displacement from the sacrum reached {reach:.0f} mm "
                              f"(> {MAX_HEAD_DISPLACEMENT_FROM_SACRUM_MM} mm): the simulation diverged")


def rear_impact_metrics(series: pd.DataFrame) -> pd.DataFrame:
    """Peaks from t = 0 (the equilibrium posture): head and T1 rotations / displacements and the
    largest extension / flexion per level."""
    rows = []
    time = series["time_ms"].to_numpy()

    def add(metric, values, unit, kind):
        values = np.asarray(values) - np.asarray(values)[0]
        index = int(np.argmin(values)) if kind == "min" else int(np.argmax(values))
        rows.append({"metric": metric, "value": float(values[index]), "unit": unit})
        rows.append({"metric": f"time_{metric}_ms", "value": float(time[index]), "unit": "ms"})

    add("min_head_rotation_deg", series["head_rotation_deg"], "deg", "min")
    add("min_head_rotation_t1_deg", series["head_rotation_t1_deg"], "deg", "min")
    add("min_t1_rotation_deg", series["t1_rotation_deg"], "deg", "min")
    add("min_t1_x_mm", series["t1_x_mm"], "mm", "min")
    add("min_head_x_mm", series["head_x_mm"], "mm", "min")
    for column in [c for c in series.columns if c.startswith("rotation_")]:
        level = column[len("rotation_"):-len("_deg")]
        values = series[column].to_numpy() - series[column].iloc[0]
        rows.append({"metric": f"max_extension_{level}_deg", "value": float(max(0.0, -values.min())), "unit": "deg"})
        rows.append({"metric": f"max_flexion_{level}_deg", "value": float(max(0.0, values.max())), "unit": "deg"})
    return pd.DataFrame(rows)


def pulse_displacement(pulse: Pulse):
    """Exact double integral of a (piecewise-linear) pulse from rest: t [s] -> [x, y, z, 0, 0, 0]
    (the base_motion of a driven base that translates with the pulse)."""
    times = np.asarray(pulse.time_s, float)
    accel = np.asarray(pulse.acceleration, float)
    velocity = np.zeros(len(times))
    position = np.zeros(len(times))
    for i in range(len(times) - 1):
        tau = times[i + 1] - times[i]
        slope = (accel[i + 1] - accel[i]) / tau
        velocity[i + 1] = velocity[i] + accel[i] * tau + slope * tau ** 2 / 2
        position[i + 1] = position[i] + velocity[i] * tau + accel[i] * tau ** 2 / 2 + slope * tau ** 3 / 6
    end_velocity = velocity[-1]  # the pulse is zero after its last sample

    def motion(t: float) -> np.ndarray:
        out = np.zeros(6)
        if t <= times[0]:
            value = 0.0
        elif t >= times[-1]:
            value = position[-1] + end_velocity * (t - times[-1])
        else:
            i = int(np.searchsorted(times, t, side="right") - 1)
            tau = t - times[i]
            slope = (accel[i + 1] - accel[i]) / (times[i + 1] - times[i])
            value = position[i] + velocity[i] * tau + accel[i] * tau ** 2 / 2 + slope * tau ** 3 / 6
        out[pulse.axis] = value
        return out

    return motion


def run_whole_spine_whiplash_consistency(model: ResolvedModel, pulse: Pulse, settings: SolverSettings,
                                         drive: str = "dalembert",
                                         case: str = "whole_spine_whiplash") -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    """The whole-spine model with T1 driven as in :func:`spine_model.cases.whiplash.run_whiplash` against the
    cervical model (no gravity; the bodies below T1 hang from it).

    ``drive``: 'dalembert' = exactly the cervical case (T1 the ground-fixed base, d'Alembert load
    -m a(t) on every free body); 'motion' = T1 a free body prescribed by the driven-base joint to
    the pulse's exact displacement (:func:`pulse_displacement`), outputs relative to T1.
    Returns (max |difference| of head_rotation_deg [deg], head_x_mm, head_z_mm [mm] and of every
    cervical level rotation [deg]; whole-spine series; cervical series)."""
    if drive not in ("dalembert", "motion"):
        raise ValueError(f"drive must be 'dalembert' or 'motion', got {drive!r}")
    cervical, _, _ = run_whiplash(model, pulse, settings, case=f"{case}: cervical")
    if drive == "dalembert":
        options = BuildOptions(bodies=list(WHOLE_SPINE_BODIES), fixed_body="T1", base_acceleration=pulse)
    else:
        options = BuildOptions(bodies=list(WHOLE_SPINE_BODIES), fixed_body="T1", driven_base=True,
                               base_motion=pulse_displacement(pulse))
    built = build(model, options)
    run = run_dynamic(built, settings, context=case)
    whole = timeseries(built, run, base_acceleration=pulse)
    check_finite_and_bounded(whole, case)
    difference = {f"max_abs_diff_{c}": float(np.abs(whole[c] - cervical[c]).max())
                  for c in ("head_rotation_deg", "head_x_mm", "head_z_mm")}
    levels = [f"rotation_{u}-{l}_deg" for u, l in zip(BODIES[:-1], BODIES[1:])]
    difference["max_abs_diff_level_rotation_deg"] = float(max(np.abs(whole[c] - cervical[c]).max() for c in levels))
    difference["wall_seconds_whole"] = run["wall_seconds"]
    return difference, whole, cervical


def whole_spine_vertical_loading(model: ResolvedModel, force_N: float, direction: str,
                                 load_steps: int = 20) -> pd.DataFrame:
    """Axial force at the T1 CG of the thoracolumbar column T1 ... S1, sacrum fixed (ground), T1
    guided so that it only translates vertically (as cases.vertical_loading guides the head). The
    cervical spine carries no load in this set-up (the load is applied at T1) and is left out.
    ``direction`` 'compression' (force down) or 'tension'. Returns per load step force_N
    (tension +), t1_z_mm (up +) and rotation_<upper>-<lower>_deg of every level T1-T2 ... L5-S1."""
    force = axial_load(force_N, direction, "whole-spine vertical loading")
    return guided_axial_curve(model, list(THORACOLUMBAR_COLUMN), BASE, "T1", force, load_steps, "t1_z_mm",
                              f"whole-spine vertical loading {direction}")


# ---------------------------------------------------------------------------------------------
# Seat back (rear impact)
# ---------------------------------------------------------------------------------------------
SEAT_BACK_BODIES = ("T2", "T3", "T4", "T5", "T6", "T7", "T8", "T9", "T10", "T11", "T12", "L1", "L2", "L3", "L4", "L5")


def rest_spinous_tips(model: ResolvedModel, result: dict, bodies=None) -> dict[str, np.ndarray]:
    """{body: spinous-tip position [m, global]} at the last step of a static ``result`` (positions /
    rotations of the body CGs, :func:`spine_model.mbs.simulate.run_static`)."""
    bodies = SEAT_BACK_BODIES if bodies is None else bodies
    return {body: result["positions"][body][-1] + result["rotations"][body][-1]
            @ (model.landmark(body, "spinous_tip") - model.body(body)["cg"]) for body in bodies}


class SeatBack:
    """A rigid, vertical seat back fixed to the sled (the sacrum's frame), touching the back.

    Each thoracic and lumbar vertebra pushes on it at its spinous-process tip through a frictionless,
    compression-only contact (:func:`spine_model.laws.tissue.facet_contact_force`: quadratic toe, then
    linear, with Kelvin-Voigt damping) that stands for the back's soft tissue and the seat
    padding. The plane is the vertical x = min(spinous-tip x) at t = 0 (it touches the most
    posterior tip; the others start at their distance from it): ``rest_tips`` {body: tip position
    [m, global]} in the rest posture (:func:`rest_spinous_tips`), else the reference posture. Parameters ``seat.*`` in
    parameters.csv: every value an ASSUMPTION (no seat or back-tissue data in ../shared).
    Used through ``BuildOptions.musculature``-style attachment (``attach``).
    """

    def __init__(self, model: ResolvedModel, bodies=SEAT_BACK_BODIES, symbolic: bool = True,
                 rest_tips: dict[str, np.ndarray] | None = None):
        # symbolic: the contact law as an Exudyn symbolic user function (C++, builder.symbolic_contact_function);
        # False: a Python user function calling spine_model.laws.tissue (the reference it is tested against)
        self.symbolic = symbolic
        self.points = {body: model.landmark(body, "spinous_tip") for body in bodies}
        # gaps are measured in the reference posture (the contact law sees the displacement from it)
        tips = self.points if rest_tips is None else {body: rest_tips[body] for body in bodies}
        self.plane_x = min(point[0] for point in tips.values())
        self.stiffness = model.value("seat.back_stiffness")
        self.toe_closure = model.value("seat.back_toe_closure")
        self.damping_time = model.value("seat.back_damping_time")
        # contact frame: z = +x global (the seat's normal, pointing anterior toward the back)
        self.frame = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])

    def gap(self, body: str) -> float:
        return float(self.points[body][0] - self.plane_x)

    def attach(self, mbs, body_index: dict, cg: dict, keep_alive: list) -> None:
        from spine_model.laws import tissue as laws  # the builder's laws, imported here to keep this module light

        seat = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0])
        for body, point in self.points.items():
            if body not in body_index:
                continue
            gap, stiffness, toe, tau = self.gap(body), self.stiffness, self.toe_closure, self.damping_time

            def force_torque(mbs_, t, itemNumber, displacement, rotation, velocity, angularVelocity,
                             stiffness_, damping, rotJ0, rotJ1, offset, gap=gap):
                # displacement[2]: the point's motion along +x (anterior) relative to the seat
                return [0.0, 0.0, laws.facet_contact_force(displacement[2], velocity[2], gap, stiffness, toe, tau),
                        0.0, 0.0, 0.0]

            if self.symbolic:
                force_torque = symbolic_contact_function(mbs, gap, stiffness, toe, tau)

            keep_alive.append(force_torque)
            mbs.CreateRigidBodySpringDamper(
                name=f"seat_back_{body}", itemNumbers=[seat, body_index[body]], localPosition0=list(point),
                localPosition1=list(point - cg[body]), stiffness=np.diag([0, 0, stiffness, 0, 0, 0]),
                damping=np.zeros((6, 6)), rotationMatrixJoint=self.frame, useGlobalFrame=False,
                springForceTorqueUserFunction=force_torque)
