"""MoorDyn-named output files (and the same numbers as arrays) from a running :class:`System`.

The main ``<base>.out`` carries the OUTPUTS channels; ``<base>_Line<n>.out`` the line's flag columns;
``<base>_Body<n>.out`` every body; ``<base>_Rod<n>.out`` the rod's node positions, velocities and the water's
velocity at them (:mod:`pymoorfem.io.rod_outputs`; :func:`rod_water_velocities`). Values follow MoorDyn's definitions (reference §4.6, §1.6):

* ``FairTen<n>``, ``AnchTen<n>``, ``L<n>NA/NB…T`` and end-node ``T``: the magnitude of the line's force
  on its end point (MoorDyn's end-node |Fnet|; here the support reaction);
* interior-node ``T``: the mean of the two neighbouring segment tensions;
* node positions/velocities/accelerations at MoorDyn's nodes (finite-element vertices);
* line-node forces ``FX…``: GetLineNodeForce (:mod:`pymoorfem.physics.lumped`): at the ends the line's force
  on the end point; inside the line the node lump's mass (with added mass) times its acceleration;
* point ``F…``: the net force on the point (lines, weight, buoyancy, constant force);
* body ``F…``/``M…``: the load on the body about its reference point; angles in degrees.

Line-file flags: p v U K (0: no bending stiffness) V (the VIV lift on the nodes, 0 without VIV) t c s d D b;
segment quantities are MoorDyn's: strain from the chord between nodes, |T| without damping, damping force BA·ε̇ along the
chord; the nodal drag (D) and seabed (b) forces are MoorDyn's lumps at the node states
(:mod:`pymoorfem.physics.lumped`).
"""
from __future__ import annotations

import gc
import logging
import weakref
from pathlib import Path

import numpy as np

from ..errors import OutputFileError, UnsupportedFeatureError
from ..io.model import OutputObject, RodEnd
from ..io.output_record import OutputRecorder
from ..io.outputs import (BodyOutputWriter, LineOutputWriter, MainOutputWriter,
                         line_file_wanted, output_paths)
from ..io.rod_outputs import RodOutputWriter, rod_file_wanted
from ..physics.viv import node_lift, vertex_phases
from .bending import line_vertex_bending

__all__ = ["ChannelEvaluator", "OutputFiles", "rod_water_velocities"]

log = logging.getLogger(__name__)

_XYZ = {"X": 0, "Y": 1, "Z": 2}
_ROD_QUANTITIES = ("PX", "PY", "PZ", "VX", "VY", "VZ")


class ChannelEvaluator:
    """Evaluates the model's OUTPUTS channels on a system."""

    def __init__(self, system):
        self.system = system
        self.channels = tuple(system.model.outputs)
        for c in self.channels:
            if c.object_kind is OutputObject.ROD and (c.quantity.value not in _ROD_QUANTITIES
                                                      or (c.node is None and c.end is None)):
                raise UnsupportedFeatureError(f"rod output channel {c.quantity.value}", system.model.path, c.line,
                                              c.name_as_typed, "rod channels: node positions and velocities "
                                              "(R<n>N<k>PX … VZ, NA, NB)")

        # line-end tensions (FairTen, AnchTen, L<n>NAT, …: the commonest channels) are read together
        # from the system's end reactions; every other channel goes through :meth:`value`
        ends = [(k, self._line_end(c)) for k, c in enumerate(self.channels)]
        #: the line-end tension channels and the line end (2·line + end) each reads
        self._end_channels = np.array([k for k, e in ends if e is not None], dtype=np.intp)
        self._end_index = np.array([2 * e[0] + e[1] for _, e in ends if e is not None], dtype=np.intp)
        self._others = [k for k, e in ends if e is None]

    def _line_end(self, c):
        """(line index, 0 | 1) when channel c is the tension at a line end, else None."""
        if c.object_kind is not OutputObject.LINE or c.quantity.value not in ("TEN", "TENA", "TENB"):
            return None
        i = c.object_id - 1
        if not 0 <= i < len(self.system.lines):
            return None  # value() reports it
        N = self.system.lines[i].n_segments
        node = c.node
        if c.end is not None:
            node = 0 if c.end is RodEnd.A else N
        if c.quantity.value == "TENA":
            node = 0
        elif c.quantity.value == "TENB":
            node = N
        return (i, 0 if node == 0 else 1) if node in (0, N) else None

    def values(self) -> np.ndarray:
        if not self._others:   # line-end tensions only (the commonest OUTPUTS)
            return self.system.end_force_magnitudes.take(self._end_index)
        out = np.empty(len(self.channels))
        if self._end_channels.size:
            out[self._end_channels] = self.system.end_force_magnitudes.take(self._end_index)
        for k in self._others:
            out[k] = self.value(self.channels[k])
        return out

    def value(self, c) -> float:
        s = self.system
        q = c.quantity.value
        if c.object_kind is OutputObject.LINE:
            i = c.object_id - 1
            sl = s.lines[i]
            N = sl.n_segments
            node = c.node
            if c.end is not None:
                node = 0 if c.end is RodEnd.A else N
            if q in ("TEN", "TENA", "TENB"):
                if q == "TENA":
                    node = 0
                elif q == "TENB":
                    node = N
                if node in (0, N):
                    return float(np.linalg.norm(s.line_end_forces(i)[0 if node == 0 else 1]))
                return float(np.linalg.norm(s.line_node_tensions(i)[node]))
            comp = _XYZ.get(q[-1])
            if q.startswith("P") and len(q) == 2:
                return float(s.line_positions(i)[node][comp])
            if q.startswith("V") and len(q) == 2:
                return float(s.line_velocities(i)[node][comp])
            if q.startswith("A") and len(q) == 2:
                return float(s.line_accelerations(i)[node][comp])
            if q.startswith("F") and len(q) == 2:
                return float(s.line_node_forces(i)[node][comp])
            raise UnsupportedFeatureError(f"line output quantity {q}", s.model.path, c.line, c.name_as_typed)
        if c.object_kind is OutputObject.POINT:
            p = s.points[c.object_id - 1]
            if q in ("PX", "PY", "PZ"):
                return float(p.position[_XYZ[q[1]]])
            if q in ("VX", "VY", "VZ"):
                return float(p.velocity[_XYZ[q[1]]])
            if q in ("AX", "AY", "AZ"):
                return float(p.acceleration[_XYZ[q[1]]])
            if q in ("FX", "FY", "FZ"):
                return float(p.net_force[_XYZ[q[1]]])
            if q == "TEN":
                return float(np.linalg.norm(p.net_force))
            raise UnsupportedFeatureError(f"point output quantity {q}", s.model.path, c.line, c.name_as_typed)
        if c.object_kind is OutputObject.ROD:   # a node 0…N from end A (NA, NB: the ends)
            rod = s.rods[c.object_id - 1]
            nodes = rod.node_positions() if q[0] == "P" else rod.node_velocities()
            node = c.node if c.end is None else (0 if c.end is RodEnd.A else len(nodes) - 1)
            return float(nodes[node][_XYZ[q[1]]])
        if c.object_kind is OutputObject.BODY:
            b = s.bodies[c.object_id - 1]
            table = {"PX": b.pose[0], "PY": b.pose[1], "PZ": b.pose[2],
                     "RX": np.degrees(b.pose[3]), "RY": np.degrees(b.pose[4]), "RZ": np.degrees(b.pose[5]),
                     "VX": b.rates[0], "VY": b.rates[1], "VZ": b.rates[2],
                     "RVX": np.degrees(b.rates[3]), "RVY": np.degrees(b.rates[4]), "RVZ": np.degrees(b.rates[5]),
                     "AX": b.accelerations[0], "AY": b.accelerations[1], "AZ": b.accelerations[2],
                     "RAX": np.degrees(b.accelerations[3]), "RAY": np.degrees(b.accelerations[4]),
                     "RAZ": np.degrees(b.accelerations[5]),
                     "FX": b.force[0], "FY": b.force[1], "FZ": b.force[2],
                     "MX": b.force[3], "MY": b.force[4], "MZ": b.force[5]}
            if q in table:
                return float(table[q])
            raise UnsupportedFeatureError(f"body output quantity {q}", s.model.path, c.line, c.name_as_typed)
        raise UnsupportedFeatureError(f"{c.object_kind.value} output", s.model.path, c.line, c.name_as_typed)


def line_node_viv(system, i: int) -> np.ndarray:
    """MoorDyn's ``V`` columns of line index i: the VIV lift on its nodes [N], (N+1, 3); 0 without VIV."""
    sl = system.lines[i]
    stack = system.problem.stack
    if sl.cable.viv is None:
        return np.zeros((sl.n_segments + 1, 3))
    first = stack.mesh.first_element
    phase = vertex_phases(stack.viv.phase[first[i]:first[i + 1]], sl.cable.basis.mesh.n_elements // sl.n_segments)
    return node_lift(stack.viv.laws[i], system.line_positions(i), system.line_velocities(i),
                     system.line_node_water(i)[0], phase, sl.unstretched_length / sl.n_segments)


def line_file_data(system, i: int, flags: str = "pvUKVtcsdDb") -> dict:
    """The per-node and per-segment quantities of MoorDyn's line file for line index i; only those the
    LineOutputs ``flags`` ask for."""
    sl = system.lines[i]
    out = {}
    pos = system.line_positions(i)
    if "p" in flags:
        out["positions"] = pos
    if "K" in flags:
        out["curvature"] = (line_vertex_bending(system, i).curvature if sl.cable.section.ei > 0
                            else np.zeros(sl.n_segments + 1))
    if "U" in flags:
        out["fluid_velocity"] = system.line_node_water(i)[0]
    if "V" in flags:
        out["viv"] = line_node_viv(system, i)
    if "D" in flags:
        out["drag"] = system.line_node_drag(i)
    if "b" in flags:
        out["seabed"] = system.line_node_seabed_forces(i)
    if not any(f in flags for f in "vtcsd"):
        return out
    vel = system.line_velocities(i)
    if "v" in flags:
        out["velocities"] = vel
    chord = np.diff(pos, axis=0)
    lengths = np.linalg.norm(chord, axis=1)
    l0 = sl.unstretched_length / sl.n_segments
    rate = np.sum(np.diff(vel, axis=0) * chord, axis=1) / lengths
    strain_rate = rate / l0
    ba = sl.cable.section.material.ba
    if "s" in flags:
        out["strain"] = lengths / l0 - 1.0
    if "d" in flags:
        out["strain_rate"] = strain_rate
    if "c" in flags:
        out["damping"] = (ba * strain_rate)[:, None] * (chord / lengths[:, None])
    if "t" in flags:
        T = system.line_segment_tensions(i)
        tension = np.linalg.norm(T, axis=1) - ba * strain_rate * np.sign(np.einsum("ij,ij->i", T, chord))
        out["segment_tension"] = np.abs(tension)
    return out


class OutputFiles:
    """The .out files of a system, created and written with MoorDyn's timing.

    MoorDyn creates the line and body files at Create and the main file at Init; a row follows Init
    (t = 0) and every Step, throttled by ``dtOut``. With ``enabled=False`` (or ``disableOutput 1``)
    nothing is evaluated or written.  Rows stream to the files and are not kept; :meth:`record` keeps the
    newest main-file rows in memory as well (:attr:`recorder`, bounded).

    Two live systems never write the same file.  Every file of a live OutputFiles is claimed when it is
    constructed (and released by :meth:`close`, or when the system is collected); a second system of the
    same input in this process writes ``<base>.2.out``, ``<base>.2_Line1.out`` … instead (``.3`` for a
    third …, up to :data:`MAX_COPIES`), and says so in :attr:`notice` (logged as a warning; the ``moordyn``
    module prints it).  A file another *process* writes (an advisory lock) is an
    :class:`~pymoorfem.errors.OutputFileError` (MoorDyn's ``MOORDYN_INVALID_OUTPUT_FILE``).
    """

    def __init__(self, system, enabled: bool = True):
        self.system = system
        model = system.model
        self.enabled = enabled and not int(model.options["disableOutput"])
        self.evaluator = ChannelEvaluator(system)
        self.dt_out = float(model.options["dtOut"])
        self.write_units = bool(int(model.options["WriteUnits"]))
        self.recorder: OutputRecorder | None = None
        self.main = None
        self.line_writers = {}
        self.body_writers = {}
        self.rod_writers = {}
        self._claim = None
        self.notice = ""
        if not self.enabled:
            return
        wanted = [ln for ln in model.lines if line_file_wanted(ln.output_flags)]
        rods = [r for r in model.rods if rod_file_wanted(r.output_flags)]
        paths, self._claim = _claim_outputs(model, wanted, rods)
        weakref.finalize(self, self._claim)
        self._main_path = paths["main"]
        if paths["main"].name != output_paths(model.path)["main"].name:
            self.notice = (f"{output_paths(model.path)['main']} and the other output files of {model.path} are "
                           f"written by another live system: this one writes {paths['main'].name} and its "
                           f"companions instead")
            log.warning("%s", self.notice)
        try:
            for ln in wanted:
                self.line_writers[ln.id - 1] = LineOutputWriter(paths["line"][ln.id], ln.id, ln.output_flags,
                                                                ln.n_segments, write_units=self.write_units,
                                                                dt_out=self.dt_out)
            for k, b in enumerate(model.bodies):
                self.body_writers[k] = BodyOutputWriter(paths["body"][b.id], b.id, dt_out=self.dt_out)
            for r in rods:
                k = model.rods.index(r)
                self.rod_writers[k] = RodOutputWriter(paths["rod"][r.id], r.output_flags,
                                                      len(system.rods[k].node_positions()),
                                                      write_units=self.write_units, dt_out=self.dt_out)
        except BaseException:
            self.close()
            raise

    def follow(self, system) -> None:
        """Write the channels of ``system`` from now on into the same files (a system rebuilt at run time,
        e.g. after a line broke: same model outputs, same objects)."""
        self.system = system
        self.evaluator = ChannelEvaluator(system)

    def record(self, max_rows: int) -> None:
        """Keep the newest ``max_rows`` main-file rows in memory too (:attr:`recorder`), from now on."""
        self.recorder = OutputRecorder(self.evaluator.channels, dt_out=self.dt_out, max_rows=max_rows)

    def start(self):
        """After Init: create the main file and write the t = 0 rows."""
        if self.enabled:
            if self.main is not None:
                self.main.close()
            self.main = MainOutputWriter(self._main_path, self.evaluator.channels, self.write_units, self.dt_out)
        self.write(0.0, 0.0)

    def write(self, t: float, dt: float):
        if not self.enabled:  # disableOutput: MoorDyn evaluates nothing either
            return
        values = self.evaluator.values()
        if self.recorder is not None:
            self.recorder.append(t, values, dt=dt)
        if self.main is not None:
            self.main.write(t, values, dt=dt)
        for i, w in self.line_writers.items():
            w.write(t, dt=dt, **line_file_data(self.system, i, w.flags))
        for k, w in self.body_writers.items():
            b = self.system.bodies[k]
            w.write(t, b.pose[:3], b.pose[3:], dt=dt)
        for k, w in self.rod_writers.items():
            rod = self.system.rods[k]
            water = rod_water_velocities(self.system, k, t) if "U" in w.flags else None
            w.write(t, rod.node_positions(), rod.node_velocities(), water, dt=dt)

    def close(self):
        """Close the files and release them; drop the record (everything this object holds)."""
        for w in [self.main, *self.line_writers.values(), *self.body_writers.values(), *self.rod_writers.values()]:
            if w is not None:
                w.close()
        self.main = None
        self.line_writers, self.body_writers, self.rod_writers = {}, {}, {}
        self.recorder = None
        if self._claim is not None:
            self._claim()
            self._claim = None


#: output files claimed by live OutputFiles of this process: resolved path -> the input that claimed it
_CLAIMED: dict[str, str] = {}
#: the most systems of one input that write files at once (``<base>.out`` … ``<base>.99.out``)
MAX_COPIES = 99


def _claim_outputs(model, wanted_lines, wanted_rods=()):
    """The output paths of ``model`` (its main file, the line files of ``wanted_lines``, every body file, the
    rod files of ``wanted_rods``)
    with the first suffix ("", ".2", ".3" …) none of whose files a live system claims, claimed; and the
    function releasing them.  OutputFileError when all are taken."""
    for k in range(1, MAX_COPIES + 1):
        paths = output_paths(model.path, [ln.id for ln in model.lines], [b.id for b in model.bodies],
                             [r.id for r in model.rods], suffix="" if k == 1 else f".{k}")
        files = [paths["main"], *(paths["line"][ln.id] for ln in wanted_lines),
                 *(paths["body"][b.id] for b in model.bodies), *(paths["rod"][r.id] for r in wanted_rods)]
        release = _claim(files, model.path)
        if release is None and k == 1:
            gc.collect()   # a system dropped without Close still holds its files until it is collected
            release = _claim(files, model.path)
        if release is not None:
            return paths, release
    raise OutputFileError(f"{MAX_COPIES} live systems of this input write output files already; Close some, or "
                          f"set disableOutput 1", output_paths(model.path)["main"])


def _claim(paths, owner: str):
    """Claim ``paths`` for the input ``owner``: the function releasing them, or None when one of them is
    claimed by a live system."""
    keys = [str(Path(p).parent.resolve() / Path(p).name) for p in paths]
    if any(k in _CLAIMED for k in keys):
        return None
    for k in keys:
        _CLAIMED[k] = str(owner)
    released = []

    def release():
        if not released:
            released.append(True)
            for k in keys:
                _CLAIMED.pop(k, None)
    return release


def rod_water_velocities(system, r: int, t: float) -> np.ndarray:
    """The water's velocity at rod r's nodes 0…N at time t [m/s], (N + 1, 3): the steady current profile at
    their depths and the file's waves and currents (:class:`pymoorfem.physics.water_kinematics.WaterKinematics`)
    at their positions (MoorDyn's rod ``U``; a host's kinematics reach no rod node, as in MoorDyn-C 2.7)."""
    nodes = system.rods[r].node_positions()
    u = np.array(system.environment.current.at(nodes[:, 2]), dtype=float).reshape(-1, 3)
    if system.water is not None:
        u = u + system.water.kinematics.kinematics_at(nodes, t).velocity
    return u
