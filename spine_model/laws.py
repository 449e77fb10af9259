"""Constitutive laws of the model elements: small pure functions, SI units.

Each law is used by :mod:`spine_model.builder` inside Exudyn user functions and is unit tested
on its own in ``tests/test_laws.py``.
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
def articulation_moment(angle: float, angles: np.ndarray, moments: np.ndarray) -> float:
    """Moment [Nm] of a nonlinear rotational articulation at ``angle`` [rad].

    The law is the piecewise-linear curve through nodes (angles[i], moments[i]) that must be
    strictly increasing in both and pass through (0, 0); beyond the end nodes it continues with
    the slope of the last segment (the joint keeps stiffening, it never softens).
    """
    angles = np.asarray(angles, dtype=float)
    moments = np.asarray(moments, dtype=float)
    if angle <= angles[0]:
        slope = (moments[1] - moments[0]) / (angles[1] - angles[0])
        return float(moments[0] + slope * (angle - angles[0]))
    if angle >= angles[-1]:
        slope = (moments[-1] - moments[-2]) / (angles[-1] - angles[-2])
        return float(moments[-1] + slope * (angle - angles[-1]))
    return float(np.interp(angle, angles, moments))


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
