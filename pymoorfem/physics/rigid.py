"""Rigid-body kinematics of coupled bodies, in MoorDyn's conventions.

A body's pose is [x, y, z, roll, pitch, yaw] (m, rad) of its reference point in the global frame,
with the rotation R = Rx(roll)·Ry(pitch)·Rz(yaw). As in MoorDyn, the rates of the three angles are
used both to extrapolate the angles and as the angular velocity ω of attached points (the two agree
for small angles).
"""
from __future__ import annotations

import numpy as np

__all__ = ["rotation", "rotation_matrix", "rotation_vector", "euler_angles", "attached_point_kinematics", "moment_about"]


def _cross(a, b) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def rotation(angles) -> np.ndarray:
    """R = Rx(roll) Ry(pitch) Rz(yaw) for ``angles`` = (roll, pitch, yaw) [rad]."""
    r, p, y = angles
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


def rotation_matrix(theta) -> np.ndarray:
    """exp([θ]×): the rotation by the rotation vector θ [rad] (Rodrigues)."""
    t = np.asarray(theta, dtype=float)
    phi = float(np.linalg.norm(t))
    K = np.array([[0.0, -t[2], t[1]], [t[2], 0.0, -t[0]], [-t[1], t[0], 0.0]])
    if phi < 1e-8:
        return np.eye(3) + K + 0.5 * K @ K
    return np.eye(3) + np.sin(phi) / phi * K + (1.0 - np.cos(phi)) / phi ** 2 * K @ K


def rotation_vector(R) -> np.ndarray:
    """θ with exp([θ]×) = R, |θ| ≤ π [rad] (the inverse of :func:`rotation_matrix`)."""
    R = np.asarray(R, dtype=float)
    c = np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0)
    phi = float(np.arccos(c))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if phi < 1e-6:
        return 0.5 * w
    if np.pi - phi < 1e-6:
        axis = np.sqrt(np.maximum(np.diag(R) + 1.0, 0.0) / 2.0)
        k = int(np.argmax(axis))
        axis = (R[:, k] + np.eye(3)[k]) / (2.0 * axis[k])
        return phi * axis / np.linalg.norm(axis)
    return phi / (2.0 * np.sin(phi)) * w


def euler_angles(R) -> np.ndarray:
    """(roll, pitch, yaw) [rad] of R = Rx(roll) Ry(pitch) Rz(yaw), the inverse of :func:`rotation`."""
    R = np.asarray(R, dtype=float)
    pitch = float(np.arcsin(np.clip(R[0, 2], -1.0, 1.0)))
    return np.array([np.arctan2(-R[1, 2], R[2, 2]), pitch, np.arctan2(-R[0, 1], R[0, 0])])


def attached_point_kinematics(pose, rates, accelerations, r_body):
    """Position [m], velocity [m/s] and acceleration [m/s²] of a point fixed at ``r_body`` (body frame).

    ``pose`` (6,), ``rates`` (6,) = [v, ω], ``accelerations`` (6,) = [a, α].
    """
    pose = np.asarray(pose, dtype=float)
    rates = np.asarray(rates, dtype=float)
    acc = np.asarray(accelerations, dtype=float)
    arm = rotation(pose[3:6]) @ np.asarray(r_body, dtype=float)
    w, alpha = rates[3:6], acc[3:6]
    pos = pose[:3] + arm
    vel = rates[:3] + _cross(w, arm)
    a = acc[:3] + _cross(alpha, arm) + _cross(w, _cross(w, arm))
    return pos, vel, a


def moment_about(reference, position, force) -> np.ndarray:
    """(position − reference) × force [N·m]."""
    return _cross(np.asarray(position) - np.asarray(reference), np.asarray(force))
