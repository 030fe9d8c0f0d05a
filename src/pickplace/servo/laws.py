"""Control laws of the servo loop: P, PI and PID on an error vector, with saturation and anti-windup.

The plant the servo loop drives is a velocity-controlled arm: the law's output ``u`` is a velocity
command (the tool's linear and angular velocity), the error ``e`` is what is left to go. A P law
converges on such an integrator plant; an I term removes a constant disturbance (a velocity bias the
arm adds to every command); a D term damps a plant with lag.

Saturation: ``u`` is limited group by group (e.g. the linear velocity to ``max_speed`` m/s and the
angular one to ``max_rot`` rad/s), keeping its direction. Anti-windup by conditional integration: the
integral does not grow in a group while that group is saturated, nor when the loop reports that the
command was scaled down further on the way to the joints (:meth:`ControlLaw.back_off`), and
``ki * integral`` is clamped to the group's limit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError

__all__ = ["LAWS", "Gains", "default_gains", "parse_gains", "ControlLaw"]

LAWS: tuple[str, ...] = ("p", "pi", "pid")
"""The laws :class:`ControlLaw` offers."""


@dataclass(frozen=True)
class Gains:
    """Gains of a P/PI/PID law (the same for every component of the error).

    Attributes
    ----------
    kp : float
        Proportional gain, 1/s (velocity per unit of error).
    ki : float
        Integral gain, 1/s^2.
    kd : float
        Derivative gain, dimensionless (velocity per unit of error rate).
    """

    kp: float = 8.0
    ki: float = 0.0
    kd: float = 0.0

    def to_dict(self) -> dict[str, float]:
        """The gains as ``{kp, ki, kd}``."""
        return {"kp": float(self.kp), "ki": float(self.ki), "kd": float(self.kd)}


_DEFAULTS = {"p": Gains(8.0), "pi": Gains(8.0, 4.0), "pid": Gains(8.0, 4.0, 0.05)}


def _check_law(law: str) -> str:
    if law not in LAWS:
        raise InputError(f"`law` '{law}': unknown control law; use one of {', '.join(LAWS)}")
    return law


def default_gains(law: str) -> Gains:
    """The default gains of a law (``p``: kp 8; ``pi``: kp 8, ki 4; ``pid``: kp 8, ki 4, kd 0.05)."""
    return _DEFAULTS[_check_law(law)]


def parse_gains(text: str, law: str = "p") -> Gains:
    """Gains from ``"kp=4,ki=0.5,kd=0.02"`` (any subset; the rest from :func:`default_gains`).

    Raises
    ------
    InputError
        Naming `gains` for an unknown key, a value that is not a finite number >= 0, or a gain the
        law does not use (``ki`` with ``p``, ``kd`` without ``pid``).
    """
    base = default_gains(law).to_dict()
    given: dict[str, float] = {}
    for part in (p.strip() for p in text.replace(";", ",").split(",")):
        if not part:
            continue
        key, sep, val = part.partition("=")
        key = key.strip().lower()
        if not sep or key not in base:
            raise InputError(f"`gains` '{text}': expected kp=..,ki=..,kd=.. (got '{part}')")
        try:
            v = float(val)
        except ValueError:
            raise InputError(f"`gains` '{text}': {key} must be a number, got '{val.strip()}'") from None
        if not (np.isfinite(v) and v >= 0):
            raise InputError(f"`gains` '{text}': {key} must be a finite number >= 0, got {val.strip()}")
        given[key] = v
    unused = [k for k in given if (k == "ki" and law == "p") or (k == "kd" and law != "pid")]
    if unused:
        raise InputError(f"`gains` '{text}': {', '.join(unused)} not used by the {law.upper()} law")
    if given.get("kp", base["kp"]) <= 0:
        raise InputError(f"`gains` '{text}': kp must be positive")
    return Gains(**{**base, **given})


class ControlLaw:
    """A discrete P, PI or PID law with output saturation and anti-windup.

    Parameters
    ----------
    law : {"p", "pi", "pid"}
    gains : Gains
        Terms the law does not use are ignored (``ki`` for P, ``kd`` for P and PI).
    dt : float
        Control period, s.
    groups : sequence of int
        Sizes of the groups of components saturated together (``(3, 3)``: linear, angular).
    u_max : sequence of float
        Largest norm of the output in each group (``inf``: no limit).
    anti_windup : bool
        Conditional integration and integral clamping (False: a plain integrator, for comparison).
    d_filter_s : float
        Time constant of the first-order filter on the derivative term, s.
    """

    def __init__(
        self,
        law: str,
        gains: Gains,
        dt: float,
        groups: Sequence[int] = (3, 3),
        u_max: Sequence[float] = (np.inf, np.inf),
        anti_windup: bool = True,
        d_filter_s: float = 0.1,
    ) -> None:
        self.law = _check_law(law)
        if not dt > 0:
            raise InputError(f"`dt`: the control period must be positive, got {dt}")
        if len(groups) != len(u_max):
            raise ValueError("groups and u_max differ in length")
        self.gains = gains
        self.dt = float(dt)
        self.kp = float(gains.kp)
        self.ki = float(gains.ki) if law in ("pi", "pid") else 0.0
        self.kd = float(gains.kd) if law == "pid" else 0.0
        edges = np.cumsum([0, *groups])
        self.slices = [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True)]
        self.u_max = np.asarray(u_max, float)
        self.n = int(edges[-1])
        self.anti_windup = anti_windup
        self.alpha = self.dt / (self.dt + max(d_filter_s, 0.0))
        self.reset()

    def reset(self) -> None:
        """Forget the integral and the previous error."""
        self.integral = np.zeros(self.n)
        self._last_di = np.zeros(self.n)
        self._prev: NDArray[np.float64] | None = None
        self._d = np.zeros(self.n)
        self.saturated = False

    def _limit(self, u: NDArray) -> tuple[NDArray, NDArray[np.bool_]]:
        out = u.copy()
        sat = np.zeros(len(self.slices), bool)
        for k, s in enumerate(self.slices):
            nrm = float(np.linalg.norm(u[s]))
            if nrm > self.u_max[k]:
                out[s] *= self.u_max[k] / nrm
                sat[k] = True
        return out, sat

    def update(self, e: ArrayLike) -> NDArray[np.float64]:
        """The command for error ``e`` (n,) at this step; advances the integral and derivative.

        Returns
        -------
        ndarray, shape (n,)
            The saturated command.
        """
        e = np.asarray(e, float).reshape(self.n)
        if self.kd and self._prev is not None:
            self._d += self.alpha * ((e - self._prev) / self.dt - self._d)
        self._prev = e.copy()
        di = e * self.dt if self.ki else np.zeros(self.n)
        u_raw = self.kp * e + self.ki * (self.integral + di) + self.kd * self._d
        u, sat = self._limit(u_raw)
        if self.anti_windup and self.ki:
            for k, s in enumerate(self.slices):
                if sat[k]:
                    di[s] = 0.0  # conditional integration: frozen while saturated
            new = self.integral + di
            for k, s in enumerate(self.slices):  # clamp: the I term alone never exceeds the limit
                nrm = float(np.linalg.norm(self.ki * new[s]))
                if nrm > self.u_max[k]:
                    new[s] *= self.u_max[k] / nrm
            di = new - self.integral
            u, sat = self._limit(self.kp * e + self.ki * new + self.kd * self._d)
        self.integral = self.integral + di
        self._last_di = di
        self.saturated = bool(sat.any())
        return u

    def back_off(self, fraction: float) -> None:
        """The loop applied only ``fraction`` (< 1) of the last command (joint-velocity limits): with
        anti-windup, undo that step's integration.
        """
        if self.anti_windup and fraction < 1.0:
            self.integral = self.integral - self._last_di
            self._last_di = np.zeros(self.n)
            self.saturated = True
