"""MoorDyn's legacy v1 C API (``MoorDyn.h``): one process-wide system, the "singleton".

Semantics (item 10 of the ABI document in :mod:`pymoorfem.abi.capi`; ``moordyn-reference.md`` §2):
``MoorDynInit(x, xd, file)`` is Create + Init, -255 if Create fails; if Init fails its code is
returned and the new system is closed (MoorDyn leaks it); on success any previous singleton is
closed and replaced.  ``MoorDynStep`` is ``MoorDyn_Step`` on the singleton and ``MoorDynClose``
closes it, both -6 without one.  ``externalWaveKinInit()`` returns the number of points, 0
without a system or on error.  ``GetFairTen(line)`` returns -1.0 without a system or for a bad
line.  ``GetFASTtens``, ``GetPointPos``, ``GetPointForce`` and ``GetNodePos`` return -5
(``MOORDYN_MEM_ERROR``) without a system, -6 for bad indices.  ``getWaveKinCoordinates`` and
``setWaveKin`` log and do nothing without a system.  ``AllOutput`` is a no-op (one message),
``SetDisableConsole`` is a no-op.  The coupled-state layout is the v2 one.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from pymoorfem.abi.embedding import EdgeError
from pymoorfem.abi.handles import Kind, SystemRecord
from pymoorfem.errors import MoorDynCode

if TYPE_CHECKING:
    from pymoorfem.abi.capi import Binding

__all__ = ["Legacy"]

SUCCESS = int(MoorDynCode.SUCCESS)


class Legacy:
    """The v1 entry points of one :class:`~pymoorfem.abi.capi.Binding` (rows ``legacy.*`` of the table)."""

    def __init__(self, binding: "Binding"):
        self.b = binding
        self.singleton: SystemRecord | None = None
        self._alloutput_said = False
        self._point_pos = binding.implementation("MoorDyn_GetPointPos")
        self._point_force = binding.implementation("MoorDyn_GetPointForce")
        self._line_node_pos = binding.implementation("MoorDyn_GetLineNodePos")

    def forget(self, e: SystemRecord) -> None:
        """Called when ``e`` is closed (by either API)."""
        if self.singleton is e:
            self.singleton = None

    def _system(self, code_without: MoorDynCode = MoorDynCode.MEM_ERROR) -> SystemRecord:
        e = self.singleton
        if e is None or e.closed:
            raise EdgeError(code_without, "no MoorDyn system: call MoorDynInit first")
        return e

    def init(self, x, xd, infilename):
        b = self.b
        h = b.create(infilename)
        if h == b.NULL:
            return int(MoorDynCode.UNHANDLED_ERROR)
        e = b.registry.system(h)
        try:
            rc = b.initialize(e, x, xd, "Init")
        except BaseException as exc:
            rc = b.report("MoorDynInit", exc, e)
        if rc != SUCCESS:
            try:
                b.shut(e)
            except BaseException:
                pass
            return rc
        old, self.singleton = self.singleton, e
        if old is not None and not old.closed:
            try:
                b.shut(old)
            except BaseException as exc:
                b.report("MoorDynInit (closing the previous system)", exc)
        return SUCCESS

    def step(self, x, xd, f, t, dt):
        return self.b.advance(self._system(MoorDynCode.INVALID_VALUE), x, xd, f, t, dt)

    def close(self):
        return self.b.shut(self._system(MoorDynCode.INVALID_VALUE))

    def external_wavekin_init(self):
        e = self.singleton
        if e is None or e.closed:
            return 0
        return int(self.b.fn("ExternalWaveKinInit")(e.s))

    def wavekin_coordinates(self, r_out):
        self.b.wavekin_coordinates(self._system(), r_out)

    def set_wavekin(self, U_in, Ud_in, t_in):
        self.b.wavekin_set(self._system(), U_in, Ud_in, t_in)

    def fair_tension(self, line):
        e = self.singleton
        if e is None or e.closed:
            return -1.0
        return float(self.b.fn("GetLineFairTen")(self.b.registry.child(e, Kind.LINE, line).obj))

    def fast_tensions(self, numLines, FairHTen, FairVTen, AnchHTen, AnchVTen):
        return self.b.fast_tensions(self._system(), numLines, FairHTen, FairVTen, AnchHTen, AnchVTen)

    def point_pos(self, point, pos):
        return self._point_pos(self.b.registry.child(self._system(), Kind.POINT, point).cdata, pos)

    def point_force(self, point, force):
        return self._point_force(self.b.registry.child(self._system(), Kind.POINT, point).cdata, force)

    def node_pos(self, LineNum, NodeNum, pos):
        return self._line_node_pos(self.b.registry.child(self._system(), Kind.LINE, LineNum).cdata,
                                   NodeNum, pos)

    def all_output(self, t, dt):
        if not self._alloutput_said:
            self._alloutput_said = True
            self.b.log("AllOutput: outputs are written by MoorDynInit and MoorDynStep; nothing to do")

    def set_disable_console(self, disable):
        return None
