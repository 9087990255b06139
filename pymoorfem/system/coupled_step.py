"""A coupling step in one compiled call, for the systems whose coupling step is one implicit step of lines
between fixed and coupled points.

Such a system (no bodies, rods or free points, no water kinematics, no materials with internal variables,
no reeling; one implicit step per coupling step, no error-estimate window under way) needs nothing of
Python between the host's motion and the forces it gets back but the bookkeeping of the states: the
coupled accelerations (ẋ − ẋ_prev)/Δt, the held values of the line ends on coupled points, the
generalised-α step and the forces on the line ends are ``coupled_step`` of
``pymoorfem/kernels/coupled_step.c``, the same arithmetic as the general path's
(:meth:`pymoorfem.system.system.System.step_motion`: ``_set_coupled_step``, ``_integrate``,
``_refresh_forces``), so that a run is bit for bit the same whichever path each of its steps takes.
A step whose Newton fails goes on as the general path does: two half steps
(:func:`pymoorfem.solvers.generalised_alpha.halve`).
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import ConvergenceError, NaNError
from ..kernels import ffi
from ..solvers.generalised_alpha import halve
from .sanity import check_results

__all__ = ["CoupledStep"]


def _started(system, rows, t_start: float) -> None:
    """What the general path sets before its implicit steps: the coupled motion over the coupling step from
    t_start [s] (``rows``: x₀, ẋ, acc), the step control's count, no halvings yet."""
    system._t_start = t_start
    system._x_start, system._xd, system._acc = rows
    system.step_control.count()
    system.integrator.last_halvings = 0


class CoupledStep:
    """The compiled coupling step of a :class:`~pymoorfem.system.system.System` (see the module)."""

    def __init__(self, system):
        problem, ends, forces = system.problem, system._direct_ends, system._end_forces
        self._struct = s = ffi.new("CoupledSystem *")
        s.problem, s.scheme = problem._c_problem, problem._c_scheme
        # the held values (the arrays held_at fills, which the step reads) and the coupled DOFs of the ends
        # on coupled points
        held, index = ffi.new("HeldValues *"), ffi.from_buffer("int64_t[]", ends.held.index)
        dofs, s.held_q, s.held_v, s.held_a = ends._pointers
        held.n, held.index, held.q, held.v, held.a = ends.held.index.size, index, s.held_q, s.held_v, s.held_a
        s.held, s.dofs, s.n_coupled_ends, s.n_dof = held, dofs, ends.dofs.size, system.n_coupled_dof
        s.loads, s.end_forces = problem._no_loads_values.struct, forces._struct
        s.low = s.high = ffi.NULL
        self._keep = (held, index, ends, forces)
        self._bounds = (None, None)
        self._forces_size = forces.size
        self._previous = (None, None)   # (ẋ of the coupling step before, a pointer to it)

    @staticmethod
    def suits(system) -> bool:
        """Whether ``system`` is one whose coupling steps this can take (decided once per system)."""
        problem = system.problem
        return (system._direct_ends is not None and not system._has_objects and system.water is None
                and not system._has_pins and not problem._rotating and not problem.stack.has_state
                and system._end_forces.n_coupled > 0)

    @staticmethod
    def due(system, dt: float) -> bool:
        """Whether the coupling step of dt [s] is one implicit step without a shadow run (else the general
        path takes it)."""
        control = system.step_control
        if system.line_properties.reeling or control.shadow is not None:
            return False
        fixed = not control.enabled or system.internal_dt > 0
        if fixed:
            if system.internal_dt > 0 and math.ceil(dt / system.internal_dt - 1e-9) > 1:
                return False
        elif control.substeps != 1:
            return False
        return not control.shadow_due(fixed)

    def step(self, system, motion: np.ndarray, dt: float):
        """The coupling step of dt [s] > 0 with the host's motion block ``motion`` (3, n): f (a new array),
        or None after a step that had to be halved (the state is then the system's, and the forces are the
        general path's to compute). A motion that is not finite raises NaNError, as the general path."""
        s, control = self._struct, system.step_control
        low, high = control.bounds_to_widen()
        if low is not self._bounds[0] or high is not self._bounds[1]:
            s.low, s.high = (ffi.from_buffer("double[]", low), ffi.from_buffer("double[]", high)) if low.size \
                else (ffi.NULL, ffi.NULL)
            self._bounds = (low, high)
        previous = self._previous
        xd_prev = system._xd_prev
        xd_prev_pointer = previous[1] if previous[0] is xd_prev else ffi.from_buffer("double[]", xd_prev)
        motion_pointer = ffi.from_buffer("double[]", motion)
        block = np.empty(self._forces_size)
        state, integrator, t_start = system.state, system.integrator, system.time
        try:
            end = system.problem.step_coupled(integrator, state, dt, s, motion_pointer, xd_prev_pointer,
                                              (state.t + dt) - t_start, ffi.from_buffer("double[]", block))
        except ConvergenceError:
            _started(system, (motion[0], motion[1], motion[2]), t_start)
            if integrator.max_halvings < 1:
                raise
            end = halve(system._implicit_step, state, dt, integrator)
            end.t = state.t + dt
            system.state, system.newton_iterations = end, integrator.last_iterations
            return None
        except Exception:   # (NaNError, LinAlgError: they leave the system as the general path's do)
            _started(system, (motion[0], motion[1], motion[2]), t_start)
            raise
        if end is None:
            raise NaNError("non-finite coupled state passed to Step", time=t_start)
        rows = motion[0], motion[1], motion[2]
        _started(system, rows, t_start)
        xd = rows[1]
        self._previous = (xd, motion_pointer + xd.size)
        t = system.time = t_start + dt
        end.t = t
        system.state, system.newton_iterations = end, integrator.last_iterations
        system._xd_prev = xd
        system.update_objects(t)
        f = system._take_end_forces(block, system.problem.coupled_result.forces).copy()
        if not system._ends_plausible:
            check_results(system)
        return f
