"""The planar equations of motion under thrust (Auelmann & Lane, Eqs. 3-4 ... 3-7), shared
by the escape spirals (:mod:`.escape`) and the capture guidance (:mod:`.capture`).

Normalised on a circular orbit (its radius, circular speed and 1/n): state
y = (v, phi, rho, theta), speed v, heading phi from the outward radial, radius rho, polar
angle theta; thrust acceleration alpha (over the circular orbit's gravity) at the angle
beta from the velocity. A steering law gives beta from the state.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

__all__ = ["ATOL", "HALF_PI", "RTOL", "energy", "first_event", "polar_rhs",
           "trajectory_fields"]

#: integration tolerances (DOP853) of every escape and capture run
RTOL = 1e-10
ATOL = 1e-12
HALF_PI = 0.5 * math.pi

#: a steering law: beta [rad] from (v, phi, rho)
Steering = Callable[[float, float, float], float]


def polar_rhs(alpha: float, steering: Steering | None):
    """Right-hand side of Eqs. (3-4)-(3-7) for ``solve_ivp``; ``steering`` None is
    tangential thrust (beta = 0).

    dv/dtau = -cos(phi)/rho^2 + alpha cos(beta), dphi/dtau = (1/rho^2 - v^2/rho) sin(phi)/v
    - alpha sin(beta)/v, drho/dtau = v cos(phi), dtheta/dtau = v sin(phi)/rho.

    >>> [round(x, 12) for x in polar_rhs(0.0, None)(0.0, [1.0, HALF_PI, 1.0, 0.0])]
    [-0.0, 0.0, 0.0, 1.0]
    """
    sin, cos = math.sin, math.cos

    def rhs(_t, y):
        v, phi, rho, _theta = y
        beta = 0.0 if steering is None else steering(v, phi, rho)
        sp, cp = sin(phi), cos(phi)
        return [
            -cp / rho**2 + alpha * cos(beta),
            (1.0 / rho**2 - v * v / rho) * sp / v - alpha * sin(beta) / v,
            v * cp,
            v * sp / rho,
        ]

    return rhs


def energy(y) -> float:
    """E = v^2/2 - 1/rho of a state (-1/2 on the circular orbit, 0 at escape/capture)."""
    return 0.5 * y[0] ** 2 - 1.0 / y[2]


def first_event(sol, index=0):
    """(tau, state) of the first occurrence of event ``index`` of a solution, or (None, None)."""
    if sol.t_events and len(sol.t_events[index]):
        return float(sol.t_events[index][0]), np.asarray(sol.y_events[index][0], dtype=float)
    return None, None


def trajectory_fields(sol, t_end, n_points) -> dict[str, np.ndarray]:
    """``n_points`` samples of a dense solution from 0 to ``t_end``: tau, rho, theta_deg, v,
    phi_deg, energy, momentum k = rho v sin(phi), x, y."""
    t = np.linspace(0.0, t_end, int(n_points))
    v, phi, rho, theta = sol.sol(t)
    return dict(
        tau=t,
        rho=rho,
        theta_deg=np.degrees(theta),
        v=v,
        phi_deg=np.degrees(phi),
        energy=0.5 * v * v - 1.0 / rho,
        momentum=rho * v * np.sin(phi),
        x=rho * np.cos(theta),
        y=rho * np.sin(theta),
    )
