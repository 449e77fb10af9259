"""Multi-point muscle paths on rigid bodies: small pure numpy functions, SI units.

A muscle path is an ordered polyline of n >= 2 points, each fixed in one rigid body (origin, via
points, insertion; several consecutive points may share a body). The musculotendon (MTU) length is
the sum of the straight segment lengths, as in an OpenSim GeometryPath without wrap objects. The
tension T >= 0 [N] is the same in every segment (frictionless via points), so point i receives

    F_i = T (e_i - e_{i-1}),   e_i = (p_{i+1} - p_i) / |p_{i+1} - p_i|  (unit vector, segment i),

with e_{-1} = e_{n-1} = 0: the origin is pulled towards the second point, the insertion towards
the second-to-last one, and a via point by T times the sum of the unit vectors towards its two
neighbours. The forces sum to zero (a closed internal force system; their moments about any point
also cancel), and their power is sum_i F_i . v_i = -T dL/dt, i.e. a tensile muscle does positive
work while it shortens. The point forces are meant to be applied as point loads on the bodies that
carry the points.

Shapes: ``n`` points, ``(n, 3)`` arrays of global coordinates [m]; rotations ``(n, 3, 3)`` map a
body-frame vector to global axes (v_global = R v_local). Conventions of spine_model: global frame x
anterior, y left, z superior; lengths m, velocities m/s, forces N. Velocity of the path:
dL/dt > 0 when the muscle lengthens (the sign convention of :mod:`spine_model.laws.muscle`).
"""
from __future__ import annotations

import numpy as np

#: Segments shorter than this [m] are treated as degenerate (their direction is undefined).
MIN_SEGMENT_LENGTH = 1e-9


def path_points(points_local, body_positions, body_rotations) -> np.ndarray:
    """Global positions [m] of path points fixed in rigid bodies: p_i = r_i + R_i s_i.

    points_local: (n, 3) point i in the frame of the body that carries it [m];
    body_positions: (n, 3) global position of that body frame's origin r_i [m] (repeat a body's pose
    for every point it carries); body_rotations: (n, 3, 3) rotation matrices R_i (body -> global)
    or a single (3, 3) shared by all points. Returns (n, 3).
    """
    s = np.asarray(points_local, dtype=float)
    r = np.asarray(body_positions, dtype=float)
    R = np.asarray(body_rotations, dtype=float)
    if s.ndim != 2 or s.shape[1] != 3:
        raise ValueError(f"points_local must have shape (n, 3), got {s.shape}")
    return r + np.einsum("...ij,...j->...i", R, s)


def path_point_velocities(points_local, body_rotations, body_velocities, body_angular_velocities) -> np.ndarray:
    """Global velocities [m/s] of body-fixed path points: v_i = u_i + omega_i x (R_i s_i).

    points_local: (n, 3) [m]; body_rotations: (n, 3, 3) or (3, 3) (body -> global);
    body_velocities: (n, 3) velocity of the body frame origin u_i [m/s]; body_angular_velocities:
    (n, 3) angular velocity omega_i in GLOBAL axes [rad/s]. Returns (n, 3).
    """
    s = np.asarray(points_local, dtype=float)
    R = np.asarray(body_rotations, dtype=float)
    arm = np.einsum("...ij,...j->...i", R, s)
    return np.asarray(body_velocities, dtype=float) + np.cross(np.asarray(body_angular_velocities, dtype=float), arm)


def _segments(points) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segment vectors d_i = p_{i+1} - p_i (..., n-1, 3), lengths (..., n-1), unit vectors (..., n-1, 3)
    of paths (..., n, 3) (leading dimensions: several poses of one path)."""
    p = np.asarray(points, dtype=float)
    if p.ndim < 2 or p.shape[-1] != 3 or p.shape[-2] < 2:
        raise ValueError(f"a path needs an (n, 3) array with n >= 2 points, got shape {p.shape}")
    d = p[..., 1:, :] - p[..., :-1, :]
    lengths = np.sqrt(np.add.reduce(d * d, axis=-1))  # np.linalg.norm(d, axis=-1)
    if np.any(lengths < MIN_SEGMENT_LENGTH):
        k = int(np.argmin(lengths.min(axis=tuple(range(lengths.ndim - 1)))))
        raise ValueError(f"path segment {k} (points {k} and {k + 1}) has length {lengths.min():.3e} m: "
                         "its direction is undefined")
    return d, lengths, d / lengths[..., None]


def path_length(points) -> float:
    """Length [m] of the polyline through ``points`` (n, 3) [m]: sum of the segment lengths."""
    return float(np.sum(_segments(points)[1]))


def path_length_and_velocity(points, point_velocities) -> tuple[float, float]:
    """Path length L [m] and its rate dL/dt [m/s] (positive when lengthening).

    points: (n, 3) global positions [m]; point_velocities: (n, 3) their global velocities [m/s].
    dL/dt = sum_i e_i . (v_{i+1} - v_i) with e_i the unit vector of segment i.
    """
    _, lengths, e = _segments(points)
    v = np.asarray(point_velocities, dtype=float)
    if v.shape != np.shape(points):
        raise ValueError(f"point_velocities shape {v.shape} differs from points shape {np.shape(points)}")
    return float(np.sum(lengths)), float(np.sum(e * np.diff(v, axis=0)))


def path_point_forces(points, tension) -> np.ndarray:
    """Force [N] on each path point for a path tension ``tension`` [N] (>= 0 for a muscle).

    F_0 = T e_0, F_i = T (e_i - e_{i-1}) for via points, F_{n-1} = -T e_{n-2}, with e_i the unit vector
    from point i to point i + 1: every point is pulled along the path towards its neighbours.
    Returns (n, 3) in global axes; the rows sum to zero. Consecutive points on the same body give
    forces whose sum on that body is what the body feels (their segment is internal to it).
    Several poses at once: points (..., n, 3) and tension (...) give (..., n, 3).
    """
    _, _, e = _segments(points)
    forces = np.zeros(e.shape[:-2] + (e.shape[-2] + 1, 3))
    forces[..., :-1, :] += e
    forces[..., 1:, :] -= e
    return np.asarray(tension, dtype=float)[..., None, None] * forces
