"""Constitutive laws of the model elements: small pure functions, SI units.

Each law is used by :mod:`spine_model.mbs.builder` inside Exudyn user functions and is unit tested
on its own in ``tests/unit/test_laws.py``.
"""
from __future__ import annotations

import numpy as np


# ---------------------------------------------------------------------------------------------
# Ligaments: tension-only, quadratic toe region then linear, Kelvin-Voigt rate dependence.
# ---------------------------------------------------------------------------------------------
def ligament_elastic_force(elongation: float, stiffness: float, toe_elongation: float) -> float:
    """Quasi-static ligament force [N] for an elongation [m] beyond the reference length.

    Toe region (0 < d < d_toe): F = k d^2 / (2 d_toe), whose slope rises linearly from 0 to k;
    linear region (d >= d_toe): F = k (d - d_toe / 2). Force and slope are continuous at d_toe.
    Slack (d <= 0): F = 0 (tension only).

    stiffness: linear-region stiffness k [N/m]; toe_elongation: d_toe [m] (> 0).
    """
    if elongation <= 0.0:
        return 0.0
    if elongation < toe_elongation:
        return stiffness * elongation * elongation / (2.0 * toe_elongation)
    return stiffness * (elongation - 0.5 * toe_elongation)


def ligament_elongation_at_force(force: float, stiffness: float, toe_elongation: float) -> float:
    """Inverse of :func:`ligament_elastic_force`: the elongation [m] at which the law carries ``force`` [N]."""
    if force <= 0.0:
        return 0.0
    if force < stiffness * toe_elongation / 2.0:
        return float(np.sqrt(2.0 * toe_elongation * force / stiffness))
    return force / stiffness + toe_elongation / 2.0


def ligament_tangent_stiffness(elongation: float, stiffness: float, toe_elongation: float) -> float:
    """Slope dF/dd [N/m] of :func:`ligament_elastic_force`."""
    if elongation <= 0.0:
        return 0.0
    if elongation < toe_elongation:
        return stiffness * elongation / toe_elongation
    return stiffness


def ligament_force(elongation: float, elongation_rate: float, stiffness: float,
                   toe_elongation: float, damping_time: float) -> float:
    """Ligament force [N], tension positive, never compressive.

    Kelvin-Voigt rate dependence scaled by the current tangent stiffness:
    F = F_el(d) + tau * k_t(d) * d_dot, clipped at 0. A slack ligament (d <= 0) carries no force
    whatever its rate; the viscous term stiffens a ligament that is being stretched fast and lets
    it unload faster than quasi-static when it shortens (but never pushes).

    damping_time tau [s]: ratio of viscous to elastic stiffness.
    """
    elastic = ligament_elastic_force(elongation, stiffness, toe_elongation)
    if elastic <= 0.0:
        return 0.0
    viscous = damping_time * ligament_tangent_stiffness(elongation, stiffness, toe_elongation) * elongation_rate
    return max(0.0, elastic + viscous)


def facet_contact_force(separation: float, separation_rate: float, gap: float, stiffness: float,
                        toe_closure: float, damping_time: float) -> float:
    """Normal force [N] of a frictionless facet contact, signed as a spring force (<= 0 pushes).

    ``separation`` [m] is the relative normal displacement of the two articular surfaces at the
    contact point (0 in the neutral posture, positive when they open). The surfaces touch once
    the closure -separation exceeds ``gap``; beyond it the ligament law, mirrored, applies:
    quadratic toe (cartilage) over ``toe_closure`` then linear with ``stiffness``.
    """
    return -ligament_force(-separation - gap, -separation_rate, stiffness, toe_closure, damping_time)


def ligament_failure_ratio(elongation: float, failure_elongation: float) -> float:
    """Elongation / failure elongation [-] (0 when slack); >= 1 means the failure elongation is reached."""
    return max(0.0, elongation) / failure_elongation


# ---------------------------------------------------------------------------------------------
# Intervertebral disc: 6-DOF linear viscoelastic bushing.
# ---------------------------------------------------------------------------------------------
def disc_stiffness_matrix(k_shear_x: float, k_shear_y: float, k_axial: float,
                          k_lateral_bending: float, k_flexion: float, k_axial_rotation: float) -> np.ndarray:
    """6x6 diagonal stiffness in the disc frame (x anterior, y left, z along the disc axis).

    Order: translations x, y, z [N/m], rotations about x (lateral bending), y (flexion-extension),
    z (axial rotation) [Nm/rad]. Off-diagonal coupling is not modelled (no data to calibrate it).
    """
    values = [k_shear_x, k_shear_y, k_axial, k_lateral_bending, k_flexion, k_axial_rotation]
    if min(values) <= 0.0:
        raise ValueError(f"disc stiffness values must be > 0, got {values}")
    return np.diag(values)


def disc_damping_matrix(stiffness_matrix: np.ndarray, damping_time: float) -> np.ndarray:
    """Kelvin-Voigt damping D = tau * K [N s/m, Nm s/rad]: every mode gets the same time constant."""
    if damping_time < 0.0:
        raise ValueError(f"disc damping time must be >= 0, got {damping_time}")
    return damping_time * np.asarray(stiffness_matrix)


def bushing_force(stiffness_matrix: np.ndarray, damping_matrix: np.ndarray,
                  deflection: np.ndarray, deflection_rate: np.ndarray) -> np.ndarray:
    """Generalised bushing force [N, Nm] = K q + D q_dot for the 6-vector deflection q."""
    return stiffness_matrix @ np.asarray(deflection) + damping_matrix @ np.asarray(deflection_rate)


# ---------------------------------------------------------------------------------------------
# Upper cervical articulations (C0-C1, C1-C2): no disc; a nonlinear rotational law per axis.
# ---------------------------------------------------------------------------------------------
def articulation_node_slopes(angles: np.ndarray, moments: np.ndarray) -> np.ndarray:
    """Node slopes [Nm/rad] of the monotone C1 cubic (Fritsch-Carlson) through the law's nodes.

    Interior slopes: harmonic mean of the adjacent secants (0 where a secant is 0), which keeps the
    cubic monotone; end slopes: the end secants, so the linear continuation is C1.
    """
    angles = np.asarray(angles, dtype=float)
    moments = np.asarray(moments, dtype=float)
    secants = np.diff(moments) / np.diff(angles)
    slopes = np.empty_like(angles)
    slopes[0], slopes[-1] = secants[0], secants[-1]
    left, right = secants[:-1], secants[1:]
    h_left, h_right = np.diff(angles)[:-1], np.diff(angles)[1:]
    w1, w2 = 2 * h_right + h_left, h_right + 2 * h_left
    with np.errstate(divide="ignore", invalid="ignore"):
        harmonic = (w1 + w2) / (w1 / left + w2 / right)
    slopes[1:-1] = np.where(left * right > 0, harmonic, 0.0)
    return slopes


def articulation_moment(angle: float, angles: np.ndarray, moments: np.ndarray,
                        slopes: np.ndarray | None = None) -> tuple[float, float]:
    """Moment [Nm] and tangent stiffness [Nm/rad] of a nonlinear rotational articulation.

    The law passes through the nodes (angles[i], moments[i]) (strictly increasing, through the
    origin) as a monotone C1 cubic (:func:`articulation_node_slopes`); beyond the end nodes it
    continues linearly with the end secant slope (the joint keeps stiffening, it never softens).
    C1 continuity keeps Newton iterations on the law well behaved.
    """
    angles = np.asarray(angles, dtype=float)
    moments = np.asarray(moments, dtype=float)
    if slopes is None:
        slopes = articulation_node_slopes(angles, moments)
    if not np.isfinite(angle):
        # a diverging Newton iterate: pass NaN on, so the solver rejects the step (an exception
        # here would abort the solve instead of letting it reduce the load step)
        return float("nan"), float("nan")
    if angle <= angles[0]:
        return float(moments[0] + slopes[0] * (angle - angles[0])), float(slopes[0])
    if angle >= angles[-1]:
        return float(moments[-1] + slopes[-1] * (angle - angles[-1])), float(slopes[-1])
    i = int(np.searchsorted(angles, angle)) - 1
    h = angles[i + 1] - angles[i]
    s = (angle - angles[i]) / h
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    moment = h00 * moments[i] + h10 * h * slopes[i] + h01 * moments[i + 1] + h11 * h * slopes[i + 1]
    d00, d10, d01, d11 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
    stiffness = (d00 * moments[i] + d01 * moments[i + 1]) / h + d10 * slopes[i] + d11 * slopes[i + 1]
    return float(moment), float(stiffness)


def check_articulation_nodes(angles, moments, name: str = "articulation") -> None:
    """Raise ValueError unless the nodes describe a monotone law through the origin."""
    angles = np.asarray(angles, dtype=float)
    moments = np.asarray(moments, dtype=float)
    if angles.shape != moments.shape or angles.size < 3:
        raise ValueError(f"{name}: need >= 3 (angle, moment) nodes of equal count")
    if np.any(np.diff(angles) <= 0) or np.any(np.diff(moments) <= 0):
        raise ValueError(f"{name}: angles and moments must both be strictly increasing")
    if not np.any(np.isclose(angles, 0.0)) or abs(np.interp(0.0, angles, moments)) > 1e-12:
        raise ValueError(f"{name}: the law must pass through (0 rad, 0 Nm)")
