"""The force manipulability ellipsoid and its projection on the task direction (paper 2, Eq. 5-9).

``(J J^T)^-1 = U S V*`` (Eq. 5-8, :func:`force_manipulability`) with J the wrist Jacobian of the
arm model (:mod:`repro.manipulability.arm`), and ``m = sum_i |u_i . d| sqrt(sigma_i)`` (Eq. 9,
:func:`directional_manipulability`).

Eq. (9) sums signed components ``u_i,z``; singular vectors have arbitrary signs, so we sum
magnitudes, ``m = sum_i |u_i . d| sqrt(sigma_i)``.  With ``s_i`` the singular values of ``J``,
``sigma_i = 1 / s_i^2`` and ``U`` are its left singular vectors, so ``m = sum_i |u_i . d| / s_i``:
computed from the SVD of ``J`` with ``s_i`` floored at ``floor`` (m/rad) it stays finite at the
straight-elbow singularity, where ``(J J^T)^-1`` is unbounded along the arm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro._checks import as_float_array, as_positive_float
from repro._constraints import Interval, validate_params
from repro.manipulability._params import P as _P

__all__ = [
    "DEFAULT_FLOOR",
    "ForceManipulability",
    "force_manipulability",
    "DirectionalTerms",
    "directional_terms",
    "directional_manipulability",
]

#: Floor on the singular values of J, m/rad: each term of Eq. (9) is at most 1 / floor = 10 rad/m.
#: Near a straight elbow the smallest singular value is ~ l_u l_f / (l_u + l_f) times the elbow
#: angle; Kinect noise of a few mm makes that angle a few hundredths of a rad, so a smaller floor
#: turns position noise into large swings of m (tested on the synthetic stream).
DEFAULT_FLOOR = 0.1


def _jacobians(J) -> tuple[np.ndarray, bool]:
    arr = as_float_array(J, "J", ndim=(2, 3))
    if arr.shape[-2] != 3:
        raise ValueError(f"J must have 3 rows (task-space x, y, z), got shape {arr.shape}")
    return (arr[None], True) if arr.ndim == 2 else (arr, False)


#: Smallest singular value of J (m/rad) whose 1 / s^2 is finite with room to spare; the relative
#: test (rcond) cannot see a J that is uniformly tiny (e.g. given in km/rad by mistake).
_MIN_SINGULAR = 1e-150


@dataclass(frozen=True)
class ForceManipulability:
    """Force manipulability ellipsoid ``(J J^T)^-1 = U S V*`` (paper 2, Eq. 5-8).

    Attributes
    ----------
    matrix : (frames, 3, 3) ``(J J^T)^-1``, N^2 per (N m)^2 (1/m^2 per rad^2 of the joint space).
    singular_values : (frames, 3) ``sigma_1 >= sigma_2 >= sigma_3`` (Eq. 6).
    axes : (frames, 3, 3) ``U``; column i is the unit axis ``u_i`` (Eq. 7).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import MMP_Q, arm_jacobian, force_manipulability
    >>> fm = force_manipulability(arm_jacobian(np.array(MMP_Q)))
    >>> fm.matrix.shape, fm.singular_values.shape, fm.axes.shape
    ((1, 3, 3), (1, 3), (1, 3, 3))
    >>> bool(np.all(np.diff(fm.singular_values) <= 0))
    True
    """

    matrix: np.ndarray
    singular_values: np.ndarray
    axes: np.ndarray

    @property
    def projections(self) -> np.ndarray:
        """``U S^(1/2)`` (Eq. 8): (frames, 3, 3), column i is ``sqrt(sigma_i) u_i``."""
        return self.axes * np.sqrt(self.singular_values)[:, None, :]


@validate_params({"J": _P["J"], "rcond": Interval(float, 0.0, 1.0)})
def force_manipulability(J, rcond=1e-8) -> ForceManipulability:
    """Force manipulability matrix ``(J J^T)^-1`` and its SVD (paper 2, Eq. 5-8).

    Parameters
    ----------
    J : (3, n) or (frames, 3, n) Jacobians of the wrist position, m/rad.
    rcond : frames with ``s_min / s_max < rcond`` (singular values of J) are singular: ``J J^T``
        cannot be inverted, and a ``ValueError`` names them (use
        :func:`directional_manipulability`, which survives singularities).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import force_manipulability
    >>> J = np.diag([2.0, 1.0, 0.5])  # a toy Jacobian, m/rad
    >>> fm = force_manipulability(J)
    >>> fm.singular_values  # (J J^T)^-1 = diag(1/4, 1, 4)
    array([[4.  , 1.  , 0.25]])
    >>> np.round(fm.matrix, 3)
    array([[[0.25, 0.  , 0.  ],
            [0.  , 1.  , 0.  ],
            [0.  , 0.  , 4.  ]]])
    """
    jj, _ = _jacobians(J)
    rcond = as_positive_float(rcond, "rcond")
    u, s, _ = np.linalg.svd(jj, full_matrices=False)
    if u.shape[-1] < 3:
        raise ValueError(f"J has only {u.shape[-1]} columns: J J^T (3 x 3) is singular")
    ratio = s[:, -1] / np.where(s[:, 0] > 0, s[:, 0], 1.0)
    bad = np.flatnonzero(ratio < rcond)
    if bad.size:
        raise ValueError(
            f"J J^T is singular at {bad.size} frame(s) (first: frame {int(bad[0])}, "
            f"s_min/s_max = {ratio[bad[0]]:.3g} < rcond={rcond:g}): the force ellipsoid is "
            "unbounded there (straight elbow?); use directional_manipulability"
        )
    tiny = np.flatnonzero(s[:, -1] < _MIN_SINGULAR)
    if tiny.size:
        raise ValueError(
            f"J is too small at {tiny.size} frame(s) (first: frame {int(tiny[0])}, s_min = "
            f"{s[tiny[0], -1]:.3g} m/rad < {_MIN_SINGULAR:g}): 1 / s^2 would overflow; check the units"
        )
    # (J J^T)^-1 = U diag(1/s^2) U^T: the largest sigma is along the smallest s.
    sigma = 1.0 / s[:, ::-1] ** 2
    axes = u[:, :, ::-1]
    matrix = np.einsum("nik,nk,njk->nij", axes, sigma, axes)
    return ForceManipulability(matrix, sigma, axes)


@dataclass(frozen=True)
class DirectionalTerms:
    """The terms of Eq. (9) from the floored SVD of J (see :func:`directional_terms`).

    Attributes
    ----------
    axes : (frames, 3, 3) left singular vectors of J; column i is ``u_i``, the axis of the force
        ellipsoid with semi-axis ``sqrt(sigma_i)`` (Eq. 7), in the order of decreasing ``s_i``.
    singular_values : (frames, 3) ``s_i`` of J, m/rad, decreasing (zero-padded for fewer joints).
    sqrt_sigma : (frames, 3) ``1 / max(s_i, floor)``, rad/m: the floored ``sqrt(sigma_i)``.
    terms : (frames, 3) ``|u_i . d| / max(s_i, floor)``, rad/m.
    m : (frames,) the sum of the terms, raw m of Eq. (9), rad/m.

    One frame in gives the same fields without the leading frames axis.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import directional_terms
    >>> dt = directional_terms(np.diag([2.0, 1.0, 0.5]), direction=(0.0, 0.0, 1.0))
    >>> np.round(dt.terms, 3), round(float(dt.m), 3)
    (array([0., 0., 2.]), 2.0)
    """

    axes: np.ndarray
    singular_values: np.ndarray
    sqrt_sigma: np.ndarray
    terms: np.ndarray
    m: np.ndarray


@validate_params({k: _P[k] for k in ("J", "direction", "floor")})
def directional_terms(J, direction=(0.0, 0.0, 1.0), floor=DEFAULT_FLOOR) -> DirectionalTerms:
    """Force manipulability along a task direction, term by term (paper 2, Eq. 7-9).

    ``m = sum_i |u_i . d| sqrt(sigma_i)`` computed from the SVD of ``J``: ``sqrt(sigma_i) = 1 / s_i``
    with ``s_i`` floored at ``floor``, so a singular arm (straight elbow) gives a finite value;
    magnitudes ``|u_i . d|`` make the result independent of the arbitrary signs of singular vectors.

    Parameters
    ----------
    J : (3, n) or (frames, 3, n) wrist Jacobians, m/rad.
    direction : task direction (3,), normalised here (paper: z, the pressing direction).
    floor : lower bound on the singular values of J, m/rad (> 0); each term is at most 1 / floor.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import directional_terms
    >>> dt = directional_terms(np.diag([2.0, 1.0, 0.05]), direction=(0.0, 0.0, 1.0), floor=0.1)
    >>> dt.singular_values, dt.sqrt_sigma  # J's singular values s; sqrt(sigma) = 1 / max(s, floor)
    (array([2.  , 1.  , 0.05]), array([ 0.5,  1. , 10. ]))
    >>> float(dt.m)
    10.0
    """
    jj, single = _jacobians(J)
    d = as_float_array(direction, "direction", ndim=1)
    if d.shape != (3,):
        raise ValueError(f"direction must have 3 components, got shape {d.shape}")
    norm = np.linalg.norm(d)
    if norm == 0:
        raise ValueError("direction must not be the zero vector")
    floor = as_positive_float(floor, "floor")
    u, s, _ = np.linalg.svd(jj, full_matrices=True)
    s_full = np.zeros((len(jj), 3))
    s_full[:, : s.shape[1]] = s
    comp = np.abs(np.einsum("nij,i->nj", u, d / norm))
    floored = np.maximum(s_full, floor)
    terms = comp / floored
    out = DirectionalTerms(u, s_full, 1.0 / floored, terms, np.sum(terms, axis=1))
    if single:
        return DirectionalTerms(*(getattr(out, f)[0] for f in out.__dataclass_fields__))
    return out


@validate_params({k: _P[k] for k in ("J", "direction", "floor")})
def directional_manipulability(J, direction=(0.0, 0.0, 1.0), floor=DEFAULT_FLOOR) -> np.ndarray:
    """Force manipulability along a task direction, ``m = sum_i |u_i . d| sqrt(sigma_i)`` (Eq. 9).

    The sum of :func:`directional_terms` (floored SVD of ``J``, finite at a straight elbow).

    Parameters
    ----------
    J : (3, n) or (frames, 3, n) wrist Jacobians, m/rad.
    direction : task direction (3,), normalised here (paper: z, the pressing direction).
    floor : lower bound on the singular values of J, m/rad (> 0); each term is at most 1 / floor.

    Returns
    -------
    float or (frames,) raw m, rad/m (Newton of wrist force per N m of joint torque).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.manipulability import LMP_Q, MMP_Q, arm_jacobian, directional_manipulability
    >>> J = np.stack([arm_jacobian(np.array(MMP_Q)), arm_jacobian(np.array(LMP_Q))])  # two poses
    >>> np.round(directional_manipulability(J, direction=(0.0, 0.0, 1.0)), 3)
    array([2.561, 1.818])
    """
    m = directional_terms(J, direction, floor).m
    return float(m) if np.ndim(m) == 0 else m
