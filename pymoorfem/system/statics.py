"""The static equilibrium of a mooring system: where its unknowns start and how
:func:`pymoorfem.solvers.static.solve_static` is posed for it.

Start: every line on its analytic elastic catenary between its end points, straight where there is none
(:func:`pymoorfem.system.start.line_start`); free points where the file puts them.

Strategy: Newton on the system's static problem with the coupled objects held. Its warm starts are the
same system with the Saint Venant–Kirchhoff law (which resists compression); when the start holds lines
in compression (straight over a chord shorter than the line: a slack neutrally buoyant line, a line
hanging vertically) they go first, the first one with those lines shortened to their chords and taut with
the largest load in play, so that a free point hanging from them has the transverse stiffness Newton
needs to swing it (a stress-free line has none). The fallback is the dynamic relaxation of the system
itself, with implicit steps of dtIC/4 (at least 0.05 s) for at most TmaxIC (120 s when 0); with rotating
objects for up to :data:`RIGID_RELAX_TIME`, its steps growing from :data:`RIGID_RELAX_DT` to
:data:`RIGID_RELAX_DT_MAX` and a Newton tried from its state every few steps, which ends it once it
converges (a floating body on slack lines and a slack line piled on the seabed need thousands of seconds
of relaxation, and Newton cannot start from the pile: its compressed elements have no stiffness, and its
step past their kink stretches them). The forces in play
include the objects' own loads (:meth:`pymoorfem.system.border.RigidData.load_scale`), so that a relaxed
state within 1e-3 of a floating body's weight is accepted.
"""
from __future__ import annotations

import dataclasses
import logging

import numpy as np

from ..errors import ConvergenceError
from ..physics.rigid import rotation_vector
from ..solvers.generalised_alpha import GeneralisedAlpha, State, advance
from ..solvers.newton import NewtonOptions, damped_newton
from ..solvers.static import StaticResult, StaticSettings, StaticTimeLimit, solve_static
from .problem import Problem, StaticView
from .bending import orient_joints
from .start import line_start


__all__ = ["starting_positions", "equilibrium"]

log = logging.getLogger(__name__)

#: the relaxation of a system with rotating objects (bodies, rods) lasts up to this long [s], with steps of at
#: least this [s] growing up to the last [s]: a slack line piled on the seabed straightens only as fast as its
#: internal damping lets its elements' strain change (mdc_BodiesAndRods' cable, BA some 1e6 N·s: its pile is
#: gone after some 2700 s of relaxation, and MoorDyn's own dynamics still creeps after an hour), and a floating
#: body on slack lines swings for minutes; the implicit scheme is stable at any step
RIGID_RELAX_TIME, RIGID_RELAX_DT, RIGID_RELAX_DT_MAX = 6000.0, 0.25, 8.0
#: Newton iterations a relaxed state is given to converge in (tried every few relaxation steps)
SETTLED_ITERATIONS = 40

#: the tightest tension of the taut warm start, as a strain (a line is never stretched more to start)
MAX_START_STRAIN = 1e-3
#: rounds of sampling the water at the positions and solving with the samples held
MAX_WATER_ROUNDS = 30
log = logging.getLogger(__name__)


def starting_positions(system) -> tuple[np.ndarray, list]:
    """The unknowns' starting values and the indices of the lines they hold in compression."""
    q = np.zeros(system.n_unknowns)
    d = system.dofmap
    for pi in d.free_points:
        q[d.point_slice(pi)] = system.points[pi].position
    system.motion.initial_unknowns(q)
    compressed = []
    for i, sl in enumerate(system.lines):
        start = line_start(system.points[sl.point_a].position, system.points[sl.point_b].position,
                           sl.unstretched_length, np.linspace(0.0, sl.unstretched_length, sl.n_nodes),
                           -sl.cable.body_force_per_length[2], sl.cable.section.material.ea,
                           system.environment.seabed_z, name=f"line {sl.id}")
        q[d.line_slice(i)] = start.positions.ravel()
        if start.compressed:
            compressed.append(i)
    orient_joints(system, q, system.motion.frames0)
    return q, compressed


def equilibrium(system, q0, compressed=()) -> StaticResult:
    """The static equilibrium of ``system`` from ``q0`` (held unknowns already in place), the coupled
    objects held where they are at t = 0; ``compressed``: the lines ``q0`` holds in compression.

    In moving water (``system.water``) the water of t = 0 is sampled at the nodes and held while a
    consistent Newton solves, then sampled again at its solution, until the positions settle (the
    samples' dependence on the positions is not in the tangent). When no equilibrium is found in it, the
    still water's is taken (MoorDyn-C generates its initial conditions in still water), with a warning.

    Rotating objects (bodies, rods) keep their file orientations as the reference of their rotation
    unknowns (rotation vectors) throughout. A system with free bodies or rods that has no equilibrium
    within the relaxation (one that sinks without bound) starts its dynamics from ``q0``, as MoorDyn runs
    on from where its IC stage stops."""
    if system.water is None:
        return _equilibrium_held_water(system, q0, compressed)
    try:
        return _equilibrium_in_moving_water(system, q0, compressed)
    except ConvergenceError as exc:
        log.warning("%s; solved again in still water, as MoorDyn-C generates its initial conditions", exc)
        system.water.still()
        return _equilibrium_held_water(system, q0, compressed)


def _equilibrium_in_moving_water(system, q0, compressed) -> StaticResult:
    """Rounds of :func:`_equilibrium_held_water` with the water of t = 0 sampled at the last positions."""
    zero = np.zeros(system.n_unknowns)
    scale = max([sl.unstretched_length for sl in system.lines] + [1.0])   # [m]; 1 m without lines
    iterations, moved = 0, np.inf
    for _ in range(MAX_WATER_ROUNDS):
        system._sample_water(State(0.0, q0, zero, zero), 0.0)
        result = _equilibrium_held_water(system, q0, compressed)
        iterations += result.iterations
        moved = float(np.max(np.abs(result.q - q0))) if q0.size else 0.0
        q0, compressed = result.q, ()
        if moved <= 1e-7 * scale:
            break
    else:
        log.warning("%s: the static equilibrium in moving water moved %.3g m in its last round", system.model.path,
                    moved)
    return dataclasses.replace(result, iterations=iterations)


def _equilibrium_held_water(system, q0, compressed) -> StaticResult:
    """:func:`equilibrium` with the water's samples held as they are."""
    opts = system.model.options
    p = system.problem
    held = system._held_at(0.0)
    relax_integrator = GeneralisedAlpha(0.0, rtol=1e-4, max_iterations=2 * system.integrator.max_iterations)
    system.motion.set_static_pins(0.0)
    frames0 = system._frames0()
    if frames0 is not None:
        p.border.rigid.frames[:] = frames0

    def relax_once(st, hh):
        if frames0 is None:
            return p.step(relax_integrator, st, hh, held)
        out = p.step(relax_integrator, State(st.t, st.q, st.v, st.a, frames0), hh, held)
        for o, u in p.rotation_starts():
            out.q[u:u + 3] = rotation_vector(out.frames[o].reshape(3, 3) @ frames0[o].reshape(3, 3).T)
        p.border.rigid.frames[:] = frames0
        return State(out.t, out.q, out.v, out.a)

    def relax_step(state, h):
        return advance(relax_once, state, h, relax_integrator)

    def resisting(lengths=None):
        return StaticView(Problem(p.stack.compression_resisting(lengths), p.prescribed, p.border,
                                  element_load=p.element_load, step_tolerance=p.step_tolerance))

    def stages():
        first = [resisting(taut_lengths(system, q0, compressed))] if compressed else []
        return first + [resisting()]

    relax_time, relax_dt = float(opts["TmaxIC"]) or 120.0, max(float(opts["dtIC"]) / 4.0, 0.05)
    relax_dt_max, settled = None, None
    if frames0 is not None:
        relax_time, relax_dt = max(relax_time, RIGID_RELAX_TIME), max(relax_dt, RIGID_RELAX_DT)
        relax_dt_max, settled = RIGID_RELAX_DT_MAX, lambda q: _newton_converges(StaticView(p), q)
    try:
        settings = StaticSettings(NewtonOptions(rtol=1e-10, max_iterations=200), warm_start_first=bool(compressed),
                                  relax_time=relax_time, relax_dt=relax_dt, relax_dt_max=relax_dt_max,
                                  what=str(system.model.path), wall_time=opts.pmf_static_wall_time)
        return solve_static(StaticView(p), q0, settings, warm_start=stages, relax_step=relax_step,
                            relax_settled=settled)
    except StaticTimeLimit:
        raise
    except ConvergenceError as exc:
        if not system.motion.any:
            raise
        log.warning("%s; the dynamics start from the file's positions", exc)
        return StaticResult(q0, -1)


def _newton_converges(view: StaticView, q) -> bool:
    """Whether the static Newton converges from ``q`` within :data:`SETTLED_ITERATIONS` (the relaxation
    stops there: its Newton then takes over)."""
    try:
        damped_newton(view, q, NewtonOptions(rtol=1e-10, max_iterations=SETTLED_ITERATIONS))
    except ConvergenceError:
        return False
    return True


def taut_lengths(system, q0, compressed) -> dict:
    """Reference lengths [m] that make the lines ``compressed`` in ``q0`` taut along their chords, with
    the tension of the largest load in play (a line's weight, a free point's weight and buoyancy), at
    most a strain of :data:`MAX_START_STRAIN`."""
    load = max([abs(float(sl.cable.body_force_per_length[2])) * sl.unstretched_length for sl in system.lines]
               + [float(np.linalg.norm(f)) for f in system.problem.border.rigid.lump_load] + [1.0])
    lengths = {}
    for i in compressed:
        sl = system.lines[i]
        x = system.dofmap.line_nodes(q0, i)
        chord = float(np.linalg.norm(x[-1] - x[0]))
        strain = min(load / sl.cable.section.material.ea, MAX_START_STRAIN)
        lengths[i] = max(chord, 1e-6 * sl.unstretched_length) / (1.0 + strain)
    return lengths
