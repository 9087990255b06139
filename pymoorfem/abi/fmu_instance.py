"""One FMU instance: its mode machine, its values (one list by value reference) and its backend system.

The FMI callbacks (:mod:`pymoorfem.abi.fmu`) find the instance of a component and call one method
here; a method raises :class:`FmuError` (or lets a backend exception through) on failure.  The
coupling semantics are those stated in :mod:`pymoorfem.abi.fmu`.
"""
from __future__ import annotations

import enum
import math
from pathlib import Path
from typing import Callable

from pymoorfem.abi import fmu_state
from pymoorfem.abi.embedding import Backend
from pymoorfem.abi.fmu_state import Snapshot
from pymoorfem.abi.fmu_variables import Layout, VarKind, check_parameter, option_value

__all__ = ["Status", "FmuError", "Mode", "Instance"]


class Status(enum.IntEnum):
    """FMI status values (identical in FMI 2 and FMI 3)."""

    OK = 0
    WARNING = 1
    DISCARD = 2
    ERROR = 3
    FATAL = 4


class FmuError(Exception):
    """An error detected by the FMU layer; ``status`` is what the FMI call returns."""

    def __init__(self, message: str, status: Status = Status.ERROR):
        self.status = Status(status)
        super().__init__(message)


class Mode(enum.IntEnum):
    INSTANTIATED = 0
    INITIALIZATION = 1
    STEP = 2
    TERMINATED = 3
    FAILED = 4        # a step failed: only Get*, SetFMUstate, Reset, Terminate, Free


MODE_TEXT = {Mode.INSTANTIATED: "instantiated", Mode.INITIALIZATION: "initialization mode",
             Mode.STEP: "step mode", Mode.TERMINATED: "terminated", Mode.FAILED: "failed (after an error)"}


def _check_status(result, what: str) -> None:
    if isinstance(result, int) and not isinstance(result, bool) and result != 0:
        raise FmuError(f"backend {what} returned error code {result}")


class Instance:
    """One instance of an FMU.

    Parameters
    ----------
    backend : Backend
        The binary's backend.
    log : callable
        ``log(cdata, status, message, category)``, the host's logger.
    cdata : cffi pointer
        The C ``pmf_instance`` (its ``last_successful_time`` is kept up to date).
    layout : Layout
        The FMU's variables and value-reference tables.
    input_path : Path
        The MoorDyn input file in the FMU's resources.
    """

    def __init__(self, backend: Backend, log: Callable, iid: int, cdata, layout: Layout, input_path: Path):
        self.backend = backend
        self._log = log
        self.id = iid
        self.cdata = cdata
        self.L = layout
        self.input_path = input_path
        self.values = list(layout.starts)
        self.mode = Mode.INSTANTIATED
        self.start_time = 0.0
        self.stop_time = None
        self.system = None
        self.system_params = None     # parameter values the system was created with
        self.dirty = True             # inputs or parameters changed since the system was initialised
        self.lines = []
        self.free_bodies = []
        self.strings = []             # keeps GetString results alive
        self.states: set[int] = set()

    def params(self) -> dict:
        return {v.option: self.values[v.vr] for v in self.L.params}

    def log(self, status: Status, message: str, category: str | None = None) -> None:
        self._log(self.cdata, status, message, category)

    # -------------------------------------------------------------- the backend system
    def close_system(self) -> None:
        s, self.system, self.lines, self.system_params = self.system, None, [], None
        self.free_bodies = []
        if s is not None:
            try:
                self.backend.fn("Close")(s)
            except Exception as exc:   # closing must not fail a Reset/Free
                self.log(Status.WARNING, f"backend Close failed: {type(exc).__name__}: {exc}")

    def _configure(self, s, params: dict) -> None:
        """Check the new system against the FMU and apply the parameters that differ from the file."""
        fn, L = self.backend.fn, self.L
        ndof = int(fn("NCoupledDOF")(s))
        if ndof != L.n:
            raise FmuError(f"the backend reports {ndof} coupled DOFs, the FMU was built for {L.n}")
        changed = {k: v for k, v in params.items() if v != L.file_values[k]}
        if changed:
            set_option = self.backend.optional("SetOption")
            if set_option is None:
                raise FmuError(f"parameters {sorted(changed)} differ from the input file, but the backend "
                               f"{self.backend.name} has no SetOption(system, name, value)")
            for k, v in changed.items():
                set_option(s, k, option_value(L.spec[k], v))
        nl = int(fn("GetNumberLines")(s))
        if nl != L.nlines:
            raise FmuError(f"the backend reports {nl} lines, the FMU was built for {L.nlines}")

    def create_system(self, params: dict):
        """Create the backend system with ``params``; the caller initialises it."""
        fn = self.backend.fn
        self.close_system()
        self.log(Status.OK, f"creating the mooring system from {self.input_path}", "logEvents")
        s = fn("Create")(str(self.input_path))
        if s is None:
            raise FmuError(f"the backend returned no system for {self.input_path}")
        try:
            self._configure(s, params)
        except BaseException:
            try:
                fn("Close")(s)
            except Exception:
                pass
            raise
        self.system = s
        self.system_params = dict(params)
        get_line = fn("GetLine")
        self.lines = [get_line(s, i) for i in range(1, self.L.nlines + 1)]
        self.free_bodies = [fn("GetBody")(s, i) for i in self.L.free_bodies]
        return s

    def ensure_initialized(self) -> None:
        """Create/initialise the system with the current inputs and parameters if needed."""
        if self.system is not None and not self.dirty:
            return
        L, v, fn = self.L, self.values, self.backend.fn
        s = self.create_system(self.params())
        x, xd = v[L.x0:L.xd0], v[L.xd0:L.f0]
        _check_status(fn("Init")(s, x, xd), "Init")
        self.start_wave_kinematics()
        self.set_wave_kinematics(v[0])
        self.refresh(fn("Step")(s, x, xd, v[0], 0.0))
        self.dirty = False

    def start_wave_kinematics(self) -> None:
        """``ExternalWaveKinInit`` after ``Init`` when the model takes the host's kinematics; its node count
        must be the FMU's."""
        L = self.L
        if L.nwave == 0:
            return
        n = int(self.backend.fn("ExternalWaveKinInit")(self.system))
        if n != L.nwave:
            raise FmuError(f"the backend reports {n} nodes of the host's wave kinematics, the FMU was built "
                           f"for {L.nwave}")

    def set_wave_kinematics(self, t: float) -> None:
        """``ExternalWaveKinSet(s, U, dU/dt, t)`` with the inputs as set (before each Step)."""
        L, v = self.L, self.values
        if L.nwave:
            n3 = 3 * L.nwave
            _check_status(self.backend.fn("ExternalWaveKinSet")(
                self.system, v[L.wave_u0:L.wave_u0 + n3], v[L.wave_a0:L.wave_a0 + n3], t), "ExternalWaveKinSet")

    def refresh(self, forces) -> None:
        """Store the loads returned by Step and read the line tensions."""
        L, v, fn = self.L, self.values, self.backend.fn
        f = list(forces)
        if len(f) != L.n:
            raise FmuError(f"the backend returned {len(f)} loads, expected {L.n}")
        if not math.isfinite(math.fsum(f)):
            raise FmuError(f"non-finite load returned by the backend: {f}")
        v[L.f0:L.fair0] = f
        if L.nlines:
            fair, node_ten, hypot = fn("GetLineFairTen"), fn("GetLineNodeTen"), math.hypot
            lines = self.lines
            v[L.fair0:L.anch0] = [float(fair(ln)) for ln in lines]
            v[L.anch0:L.anch0 + L.nlines] = [hypot(*node_ten(ln, 0)) for ln in lines]
        if self.free_bodies:
            state = fn("GetBodyState")
            v[L.body0:L.body0 + 12 * len(self.free_bodies)] = [float(c) for b in self.free_bodies
                                                              for part in state(b) for c in part]
        if L.nwave:
            v[L.wave_x0:L.wave_x0 + 3 * L.nwave] = [float(c) for node in
                                                    fn("ExternalWaveKinGetCoordinates")(self.system) for c in node]

    # -------------------------------------------------------------- the mode machine
    def setup_experiment(self, start: float, stop: float | None, fname: str) -> None:
        if self.mode is not Mode.INSTANTIATED:
            raise FmuError(f"{fname} is not allowed in {MODE_TEXT[self.mode]}")
        self.start_time, self.stop_time = float(start), stop
        self.values[0] = float(start)
        self.cdata.last_successful_time = float(start)

    def enter_initialization_mode(self) -> None:
        if self.mode is not Mode.INSTANTIATED:
            raise FmuError(f"cannot enter initialization mode from {MODE_TEXT[self.mode]}")
        self.mode = Mode.INITIALIZATION

    def exit_initialization_mode(self) -> None:
        if self.mode is not Mode.INITIALIZATION:
            raise FmuError(f"cannot exit initialization mode from {MODE_TEXT[self.mode]}")
        self.ensure_initialized()
        self.mode = Mode.STEP
        self.cdata.last_successful_time = self.values[0]

    def terminate(self) -> None:
        if self.mode not in (Mode.STEP, Mode.FAILED, Mode.TERMINATED):
            raise FmuError(f"cannot terminate from {MODE_TEXT[self.mode]}")
        self.mode = Mode.TERMINATED

    def reset(self) -> None:
        self.close_system()
        self.values = list(self.L.starts)
        self.mode = Mode.INSTANTIATED
        self.start_time, self.stop_time = 0.0, None
        self.dirty = True
        self.cdata.last_successful_time = 0.0

    def do_step(self, t: float, h: float) -> None:
        """``Step(s, x, xd, t, h)`` with the inputs as set, then the outputs; time becomes t + h."""
        if self.mode is not Mode.STEP:
            if self.mode is Mode.FAILED:
                raise FmuError("a previous step failed: restore a state (SetFMUstate) or Reset first")
            raise FmuError(f"DoStep is not allowed in {MODE_TEXT[self.mode]}")
        if not h >= 0.0:
            raise FmuError(f"communicationStepSize must be >= 0, got {h!r}")
        L, v = self.L, self.values
        try:
            self.set_wave_kinematics(t)
            self.refresh(self.backend.fn("Step")(self.system, v[L.x0:L.xd0], v[L.xd0:L.f0], t, h))
        except BaseException:
            self.mode = Mode.FAILED
            self.cdata.last_successful_time = v[0]
            raise
        v[0] = t + h
        self.cdata.last_successful_time = v[0]

    # -------------------------------------------------------------- values
    def check_references(self, vrs, want_type: str, fname: str) -> None:
        L = self.L
        for r in vrs:
            if r >= L.nvr:
                raise FmuError(f"{fname}: no variable with value reference {r}")
            if L.type[r] != want_type:
                raise FmuError(f"{fname}: value reference {r} ({L.variables[r].name}) is a {L.type[r]}, "
                               f"not a {want_type}")

    def _slots(self, vrs: list, nvalues: int | None, want_type: str, fname: str) -> list[int]:
        """The slots of ``vrs`` (checked); FmuError unless they hold ``nvalues`` values (FMI 3's nValues)."""
        L = self.L
        if not L.by_type[want_type].issuperset(vrs):
            self.check_references(vrs, want_type, fname)
        slots = L.slots(vrs)
        if nvalues is not None and nvalues != len(slots):
            raise FmuError(f"{fname}: nValues = {nvalues}, but the {len(vrs)} value references hold "
                           f"{len(slots)} values")
        return slots

    def read(self, vrs: list, want_type: str, fname: str, nvalues: int | None = None) -> list:
        """The values of ``vrs`` (outputs read in initialisation mode initialise the system first)."""
        slots = self._slots(vrs, nvalues, want_type, fname)
        if self.mode is Mode.INITIALIZATION and self.dirty and not self.L.outputs.isdisjoint(vrs):
            self.ensure_initialized()
        v = self.values
        return [v[r] for r in slots]

    def write(self, vrs: list, vals: list, want_type: str, fname: str) -> None:
        """Set inputs (any time before Terminate) and parameters (before initialisation ends); ``vals`` holds
        every element of an array."""
        L, v, mode = self.L, self.values, self.mode
        slots = self._slots(vrs, len(vals), want_type, fname)
        if mode is Mode.STEP and want_type == "Real" and L.inputs.issuperset(vrs):
            for r, x in zip(slots, vals):        # the per-step fast path
                v[r] = x
            return
        pos = 0
        for r in vrs:
            kind, var = L.kind[r], L.variables[r]
            first, size = L.slot[r], var.size
            if kind is VarKind.INPUT:
                if mode is Mode.TERMINATED:
                    raise FmuError(f"{fname}: cannot set {var.name} after Terminate")
                v[first:first + size] = vals[pos:pos + size]
                if mode is not Mode.STEP and mode is not Mode.FAILED:
                    self.dirty = True
            elif kind is VarKind.PARAMETER:
                if mode is not Mode.INSTANTIATED and mode is not Mode.INITIALIZATION:
                    raise FmuError(f"{fname}: parameter {var.name} is fixed; it can only be set before "
                                   f"initialization ends ({MODE_TEXT[mode]})")
                try:
                    v[first] = check_parameter(var, vals[pos])
                except ValueError as exc:
                    raise FmuError(str(exc)) from None
                self.dirty = True
            else:
                raise FmuError(f"{fname}: {var.name} is {var.causality.value} and cannot be set")
            pos += size

    # -------------------------------------------------------------- FMU states
    def snapshot(self) -> Snapshot:
        blob = None
        if self.system is not None:
            blob = bytes(self.backend.fn("Serialize")(self.system))
        return Snapshot(int(self.mode), self.values[0], self.start_time, self.stop_time, list(self.values), blob)

    def restore(self, snap: Snapshot) -> None:
        self.values = list(snap.values)
        self.start_time, self.stop_time = snap.start_time, snap.stop_time
        if snap.blob is None:
            self.close_system()
            self.dirty = True
        else:
            L, v, fn = self.L, self.values, self.backend.fn
            params = self.params()
            if self.system is None or self.system_params != params:
                s = self.create_system(params)
                init = self.backend.optional("Init_NoIC") or fn("Init")
                _check_status(init(s, v[L.x0:L.xd0], v[L.xd0:L.f0]), "Init")
                self.start_wave_kinematics()
            _check_status(fn("Deserialize")(self.system, snap.blob), "Deserialize")
            self.dirty = False
        mode = Mode(snap.mode)
        self.mode = Mode.STEP if mode is Mode.FAILED else mode
        self.log(Status.OK, f"state restored at t = {self.values[0]!r}", "logEvents")

    def encode(self, snap: Snapshot) -> bytes:
        return fmu_state.encode(self.L, snap)

    def decode(self, data: bytes) -> Snapshot:
        try:
            return fmu_state.decode(self.L, data)
        except ValueError as exc:
            raise FmuError(str(exc)) from None
