"""MoorDyn's time-scheme names (the ``tScheme`` option, ``MoorDyn_SetTimeScheme``), read as MoorDyn 2.7
reads them.

MoorDyn-C 2.7 accepts, ASCII case-insensitively, the explicit schemes ``Euler``, ``LEuler`` (local-time-step
Euler), ``Heun``, ``RK2``, ``RK4``, ``AB2``…``AB4`` and ``LAB2``…``LAB4`` (Adams–Bashforth), and the implicit
families ``BEuler<N>`` (backward Euler), ``Midpoint<N>``, ``ACA<N>`` (Newmark average constant acceleration)
and ``Wilson<N>`` (Wilson θ), N being the number of fixed-point iterations per step, read as C's ``stoi``
reads it (leading white space, an optional sign, at least one digit; what follows is ignored). Any other
name is refused with ``MOORDYN_INVALID_VALUE``; in an input file, MoorDyn warns and keeps RK2.

pymoorfem integrates with its implicit generalised-α scheme whatever the name; the name is kept so that
``GetTimeScheme`` can say what was asked for.
"""
from __future__ import annotations

import re
from typing import NamedTuple

from ..errors import ParameterError

__all__ = ["SchemeName", "parse_time_scheme", "TIME_SCHEMES", "DEFAULT_TIME_SCHEME"]

#: MoorDyn-C's default scheme
DEFAULT_TIME_SCHEME = "RK2"

#: the names MoorDyn accepts as they are (lower case) and what they are
_FIXED = {
    "euler": "1st order Euler", "leuler": "1st order local-time-step Euler", "heun": "2nd order Heun",
    "rk2": "2nd order Runge-Kutta", "rk4": "4th order Runge-Kutta",
    "ab2": "2nd order Adams-Bashforth", "ab3": "3rd order Adams-Bashforth", "ab4": "4th order Adams-Bashforth",
    "lab2": "2nd order local-time-step Adams-Bashforth", "lab3": "3rd order local-time-step Adams-Bashforth",
    "lab4": "4th order local-time-step Adams-Bashforth",
}
#: the families with an iteration count, in MoorDyn's order of lookup, and how MoorDyn names their errors
_FAMILIES = (("beuler", "implicit backward Euler", "Backward Euler"), ("midpoint", "implicit midpoint", "Midpoint"),
             ("aca", "implicit Newmark average constant acceleration", "Average Constant Acceleration"),
             ("wilson", "implicit Wilson theta", "Wilson"))

TIME_SCHEMES = "Euler, LEuler, Heun, RK2, RK4, AB2..4, LAB2..4, BEuler<N>, Midpoint<N>, ACA<N>, Wilson<N>"

#: C's stoi: leading white space, an optional sign, digits
_STOI = re.compile(r"[ \t\n\v\f\r]*([+-]?[0-9]+)")
_INT_RANGE = (-2 ** 31, 2 ** 31 - 1)


class SchemeName(NamedTuple):
    """A time-scheme name MoorDyn accepts: as given, what MoorDyn would integrate with, and its iteration
    count (None for the explicit schemes)."""

    name: str
    description: str
    iterations: int | None


def parse_time_scheme(name: str) -> SchemeName:
    """The scheme ``name`` names, or ParameterError (MoorDyn's INVALID_VALUE) when MoorDyn refuses it."""
    text = str(name)
    lower = text.lower() if text.isascii() else ""
    if lower in _FIXED:
        return SchemeName(text, _FIXED[lower], None)
    for prefix, description, label in _FAMILIES:
        if lower.startswith(prefix):
            match = _STOI.match(text[len(prefix):])
            if match is None:
                raise ParameterError("time scheme", text, f"a valid {label} name: {prefix}<N>, N iterations")
            n = int(match.group(1))
            if not _INT_RANGE[0] <= n <= _INT_RANGE[1]:
                raise ParameterError("time scheme", text, f"an iteration count that fits an int ({label})")
            return SchemeName(text, f"{description} ({n % 2 ** 32} iterations)", n % 2 ** 32)
    raise ParameterError("time scheme", text, f"one of MoorDyn's schemes ({TIME_SCHEMES})")
