"""Posture and equilibria under gravity: the postural moment pairs that stand in for tonic muscles,
the held upright rest state (with or without the neck muscles), and the tonic activation (static
optimisation) that holds the head with the muscles.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from spine_model.mbs.builder import BuildOptions, build, ramped_loads
from spine_model.model.definition import disc_frame
from spine_model.mbs.musculature import CONTROLLED, Musculature, equilibrate
from spine_model.mbs.simulate import (SimulationError, rotation_vector, run_static, static_coordinates,
                                      upright_deviation_deg)
from spine_model.model.parameters import BODIES, DISC_LEVELS, THORACOLUMBAR_LEVELS, WHOLE_SPINE_BODIES, ResolvedModel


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
    load, as :func:`spine_model.cases.whole_spine.whole_spine_equilibrium`: the held posture is within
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
    :func:`spine_model.loading.posture.tonic_activation`, with the controller's co-contraction), then
    the static equilibrium with the muscle loads following the pose
    (:func:`spine_model.mbs.musculature.equilibrate`). Raises if a level of the held posture deviates
    more than :data:`MAX_HELD_DEVIATION_DEG` from the reference. Returns (musculature, tonic,
    equilibrium). ``muscle_paths``: a path table (muscle_paths.csv layout, e.g. the curved paths of
    :func:`spine_model.mbs.muscle_via.model_curved_paths`); default the straight HYOID paths."""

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
    rest.level_rotation_deg = {f"{u}-{l}": float(np.degrees(rotation_vector(rest.rotations[l].T @ rest.rotations[u])[1]))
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


EQUILIBRIUM_LOAD_STEPS = 3
"""Load steps of the static equilibrium with the controlled muscles under gravity (1 step: Newton needs
about 5x longer from the reference at full load)."""


# ---------------------------------------------------------------------------------------------
# Tonic activation (static optimisation) and the closed-loop neck-muscle controller
# ---------------------------------------------------------------------------------------------
@dataclass
class TonicActivation:
    """Result of :func:`tonic_activation`."""

    activation: np.ndarray        # (M,) [-]
    extensor_sign: np.ndarray     # (M,) +1 extensor (its tension extends the levels it crosses), -1 flexor
    lateral_sign: np.ndarray      # (M,) +1 if its tension bends the neck to the left (-x moment), else -1
    residual_Nm: np.ndarray       # (levels, 3) moment left at each level C0-C1 ... C7-T1 [Nm, global]
    levels: list                  # level names of residual_Nm rows


def level_moments(model: ResolvedModel, loads: dict, gravity: float, base: str = "T1") -> np.ndarray:
    """(levels, 3) [Nm] moment that each level C0-C1 ... (base) would have to carry in the upright
    reference posture so that every body above it is in equilibrium under ``gravity`` and the
    CG loads ``loads`` ({body: (force, torque)}): the negative of the postural moment pairs
    (:func:`spine_model.loading.posture.postural_torques`), accumulated from the head down."""

    torques = postural_torques(model, gravity, base=base, extra_loads=loads)
    order = list(torques)
    # torques[upper] -= M_k and torques[lower] += M_k, so M_k = -sum of the torques above level k
    return -np.cumsum([torques[b] for b in order[:-1]], axis=0)


class _LevelMoments:
    """:func:`level_moments` as a linear map, for many load sets on the same model: the moment at
    level k of the loads on the bodies above it, M_k = sum_b (cg_b - c_k) x F_b + T_b. The level
    centres c_k are recovered from :func:`level_moments` itself (unit forces), so both agree."""

    def __init__(self, model: ResolvedModel, bodies: list[str], base: str):
        self.above = [b for b in bodies if b != base]
        self.cg = np.array([np.asarray(model.body(b)["cg"], dtype=float) for b in self.above])
        self.gravity_unit = level_moments(model, {}, 1.0, base=base)  # [Nm per m/s^2]
        n = len(self.above)
        # centre of level k from the moment of a unit z force on the top body: M = (cg - c) x e_z
        centres = []
        for k in range(n):
            body = self.above[k]
            mx = level_moments(model, {body: (np.array([0.0, 0.0, 1.0]), np.zeros(3))}, 0.0, base=base)[k]
            my = level_moments(model, {body: (np.array([1.0, 0.0, 0.0]), np.zeros(3))}, 0.0, base=base)[k]
            # (r x e_z) = (r_y, -r_x, 0), (r x e_x) = (0, r_z, -r_y) with r = cg - c
            r = np.array([-mx[1], mx[0], my[1]])
            centres.append(self.cg[k] - r)
        self.centres = np.array(centres)
        self.mask = np.tril(np.ones((n, n)))  # mask[k, j] = 1 if body j is at or above level k

    def __call__(self, forces: np.ndarray, torques: np.ndarray, gravity: float = 0.0) -> np.ndarray:
        """forces, torques (bodies above, 3) -> (levels, 3)."""
        arms = self.cg[None, :, :] - self.centres[:, None, :]               # (k, j, 3)
        per_body = np.cross(arms, forces[None, :, :]) + torques[None, :, :]  # (k, j, 3)
        return np.einsum("kj,kji->ki", self.mask, per_body) + gravity * self.gravity_unit


def upright_level_moments(model: ResolvedModel, musculature: Musculature, base: str, free: list[str]):
    """(passive (levels, 3), columns (levels * 3, M), level map) [Nm]: the level moments of the
    muscles in the upright reference posture at rest: of the passive fibre forces (zero
    activation), and per muscle the increase at full activation (isometric, linear in activation)."""
    cg = {b: np.asarray(model.body(b)["cg"], dtype=float) for b in free}
    musculature.bind(free, cg)
    rotations = {b: np.eye(3) for b in free}
    n = len(musculature.names)
    linear = _LevelMoments(model, free, base)

    def moments(activation) -> np.ndarray:
        loads = musculature.body_loads(cg, rotations, activation=activation)
        return linear(np.array([loads["force"][b] for b in linear.above]),
                      np.array([loads["torque"][b] for b in linear.above]))

    passive = moments(np.zeros(n))
    columns = np.empty((passive.size, n))
    for m in range(n):
        unit = np.zeros(n)
        unit[m] = 1.0
        columns[:, m] = (moments(unit) - passive).ravel()
    return passive, columns, linear


def tonic_activation(model: ResolvedModel, musculature: Musculature, gravity: float, co_contraction: float,
                     base: str = "T1", free_bodies: list[str] | None = None,
                     moment_scale_Nm: float = 0.01) -> TonicActivation:
    """Static optimisation of the tonic activation that holds the upright posture under gravity.

    The muscles are the only active load: at the reference posture (zero velocity) the level
    moments are linear in the activation, M(a) = M_0 + A a (M_0: gravity and the passive fibre
    forces, A: one column per muscle, the moment of its active isometric tension). Solved:
    minimise |M(a)|^2 / s^2 + |a - c|^2 over minimum activation <= a <= 1 (bounded linear least
    squares), c the pre-impact co-contraction level (every muscle), s = ``moment_scale_Nm``: the
    moment balance dominates (s = 0.01 Nm: a 0.01 Nm residual weighs as a 1 activation deviation
    from c), the activation stays closest to the co-contraction level among the balancing ones
    (the classical minimum-activation criterion, about c instead of 0). Sagittal role of each
    muscle: the sign of its summed y moment over the levels (extension = -y)."""
    from scipy.optimize import lsq_linear


    free = list(free_bodies or BODIES)
    n = len(musculature.names)
    passive, columns, linear = upright_level_moments(model, musculature, base, free)
    gravity_only = gravity * linear.gravity_unit
    constant = (passive + gravity_only).ravel()
    target = np.full(n, max(co_contraction, musculature.minimum_activation))
    matrix = np.vstack([columns / moment_scale_Nm, np.eye(n)])
    rhs = np.concatenate([-constant / moment_scale_Nm, target])
    result = lsq_linear(matrix, rhs, bounds=(musculature.minimum_activation, 1.0), method="bvls")
    if not result.success:
        raise SimulationError(f"tonic activation: the bounded least squares failed ({result.message})")
    activation = np.clip(result.x, musculature.minimum_activation, 1.0)
    residual = (constant + columns @ activation).reshape(passive.shape)
    summed = columns.reshape(passive.shape[0], 3, n).sum(axis=0)  # (3, M) moment per unit activation
    order = [b for b in free if b != base] + [base]
    levels = [f"{u}-{l}" for u, l in zip(order[:-1], order[1:])]
    return TonicActivation(activation, np.where(summed[1] < 0.0, 1.0, -1.0), np.where(summed[0] < 0.0, 1.0, -1.0),
                           residual, levels)
