"""The host's wave kinematics through the FMU (issue 14): a WaveKin 1 deck's FMU takes the fluid velocity and
acceleration at MoorDyn's node list as inputs (FMI 3 arrays, FMI 2 scalars) and gives the nodes' positions as
outputs.  Driven by fmpy with an Airy wave on a current evaluated at those positions, it gives the fairlead
tensions of the ``moordyn`` module driven with the same field (ExternalWaveKinSet before each Step), to
round-off; a uniform current set through it drags the line to the equilibrium of the same current given as a
steady profile in the file."""
from __future__ import annotations

import math

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from scipy.optimize import brentq

from pymoorfem.abi.fmu_build import build_fmu

pm = pytest.importorskip("pymoorfem.moordyn")

DECK = """\
--------------------- MoorDyn Input File ---------------------------
a slack line from the seabed to a coupled point, in the host's water kinematics
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA  BA/-zeta EI Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N) (N-s/-)  (-) (-) (-) (-) (-)
rope     0.1  20.0   1e7 -0.8     0  1.2 1.0 0.0  0.0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-)       (m) (m) (m) (kg) (m^3) (m^2) (-)
1  Fixed      -60 0 -50 0 0 0 0
2  Coupled    0 0 -5 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  rope     1       2       85.0     8       -
---------------------- OPTIONS --------------------------------------
50.0   WtrDpth
{water}
1      disableOutput
---------------------- need this line -------------------------------
"""
HOST = "1      WaveKin"
PROFILE = "1      Currents"
CURRENT_PROFILE = """\
--------------------- MoorDyn steady currents File ----------------------------------
a uniform current of 1 m/s along x
z (m), ux (m/s), uy (m/s), uz (m/s)
-60.0 1.0 0 0
0.0   1.0 0 0
"""
N_NODES = 9 + 2 + 1          # the line's nodes 0..8, two points, the ground body
FAIRLEAD = [0.0, 0.0, -5.0]
DEPTH, G = 50.0, 9.80665


def airy_on_current(positions, t, amplitude=1.0, period=8.0, current=(0.3, 0.2, 0.0)):
    """U [m/s] and dU/dt [m/s²] at ``positions`` (n, 3) [m] and t [s]: a linear (Airy) wave along x in water of
    depth 50 m on a uniform current (the field both drivers are given)."""
    w = 2.0 * math.pi / period
    k = brentq(lambda k: G * k * math.tanh(k * DEPTH) - w * w, 1e-6, 10.0)
    p = np.asarray(positions, dtype=float).reshape(-1, 3)
    phase = k * p[:, 0] - w * t
    ch = np.cosh(k * (p[:, 2] + DEPTH)) / math.sinh(k * DEPTH)
    sh = np.sinh(k * (p[:, 2] + DEPTH)) / math.sinh(k * DEPTH)
    u = np.zeros_like(p)
    a = np.zeros_like(p)
    u[:, 0] = amplitude * w * ch * np.cos(phase) + current[0]
    u[:, 1] = current[1]
    u[:, 2] = amplitude * w * sh * np.sin(phase) + current[2]
    a[:, 0] = amplitude * w * w * ch * np.sin(phase)
    a[:, 2] = -amplitude * w * w * sh * np.cos(phase)
    return u, a


def uniform_current(positions, t):
    p = np.asarray(positions, dtype=float).reshape(-1, 3)
    return np.tile([1.0, 0.0, 0.0], (p.shape[0], 1)), np.zeros_like(p)


@pytest.fixture(scope="module")
def decks(tmp_path_factory):
    d = tmp_path_factory.mktemp("wavekin")
    (d / "host.dat").write_text(DECK.format(water=HOST))
    (d / "profile.dat").write_text(DECK.format(water=PROFILE))
    (d / "current_profile.txt").write_text(CURRENT_PROFILE)
    return d


@pytest.fixture(scope="module")
def host_fmus(decks):
    return {v: build_fmu(decks / "host.dat", decks / f"host{v}.fmu", v) for v in (2, 3)}


class Driver:
    """An FMU of the host deck driven by fmpy: set the field at the nodes' positions, then DoStep."""

    def __init__(self, fmu, version: int):
        self.version = version
        md = fmpy.read_model_description(str(fmu), validate=True)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.units = {v.name: v.unit for v in md.modelVariables}
        self.shapes = {v.name: [int(d.start) for d in v.dimensions] for v in md.modelVariables}
        unzipped = fmpy.extract(str(fmu))
        cls = FMU2Slave if version == 2 else FMU3Slave
        self.fmu = cls(guid=md.guid if version == 2 else md.instantiationToken, unzipDirectory=unzipped,
                       modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wk")
        self.fmu.instantiate()
        if version == 2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)

    def names(self, role: str) -> list[int]:
        """The value references of the wave kinematics ``role`` ("x", "u", "a")."""
        if self.version == 3:
            return [self.vr[{"x": "wavekin_position", "u": "wavekin_velocity", "a": "wavekin_acceleration"}[role]]]
        comps = {"x": "xyz", "u": ("ux", "uy", "uz"), "a": ("ax", "ay", "az")}[role]
        return [self.vr[f"wavekin{i}_{c}"] for i in range(1, N_NODES + 1) for c in comps]

    def get(self, vrs, n):
        return np.array(self.fmu.getReal(vrs) if self.version == 2 else self.fmu.getFloat64(vrs, n))

    def set(self, vrs, values):
        values = [float(x) for x in np.ravel(values)]
        (self.fmu.setReal if self.version == 2 else self.fmu.setFloat64)(vrs, values)

    def positions(self):
        return self.get(self.names("x"), 3 * N_NODES).reshape(-1, 3)

    def tension(self) -> float:
        return float(self.get([self.vr["line1_fairlead_tension"]], 1)[0])

    def run(self, field, times):
        """The fairlead tension and the nodes' positions at each of ``times`` (the first is 0)."""
        tensions, positions = [], []
        for k, t in enumerate(times):
            x = self.positions()
            u, a = field(x, t)
            self.set(self.names("u"), u)
            self.set(self.names("a"), a)
            if k == 0:
                self.fmu.exitInitializationMode()
            tensions.append(self.tension())
            positions.append(self.positions())
            if k + 1 < len(times):
                self.fmu.doStep(t, times[k + 1] - t)
        self.fmu.terminate()
        self.fmu.freeInstance()
        return np.array(tensions), np.array(positions)


def drive_module(path, field, times):
    """The same field through the ``moordyn`` module, the way the FMU calls it: Init, ExternalWaveKinInit,
    ExternalWaveKinSet then Step(t0, 0); then for every interval ExternalWaveKinSet at the start of it (the
    nodes' positions then) and Step(t, h)."""
    s = pm.Create(str(path))
    pm.Init(s, FAIRLEAD, [0.0] * 3)
    assert pm.ExternalWaveKinInit(s) == N_NODES
    line = pm.GetLine(s, 1)
    tensions, positions = [], []
    steps = [(times[0], 0.0)] + [(t0, t1 - t0) for t0, t1 in zip(times[:-1], times[1:])]
    for t, h in steps:
        x = np.array(pm.ExternalWaveKinGetCoordinates(s))
        pm.ExternalWaveKinSet(s, *field(x, t), t)
        pm.Step(s, FAIRLEAD, [0.0] * 3, t, h)
        tensions.append(pm.GetLineFairTen(line))
        positions.append(np.array(pm.ExternalWaveKinGetCoordinates(s)))
    pm.Close(s)
    return np.array(tensions), np.array(positions)


@pytest.mark.parametrize("version", [2, 3])
def test_model_description_lists_the_wave_kinematics_with_units(host_fmus, version):
    d = Driver(host_fmus[version], version)
    try:
        if version == 3:
            for name, unit in (("wavekin_position", "m"), ("wavekin_velocity", "m/s"),
                               ("wavekin_acceleration", "m/s2")):
                assert d.shapes[name] == [N_NODES, 3] and d.units[name] == unit
        else:
            for i in (1, N_NODES):
                assert d.units[f"wavekin{i}_z"] == "m" and d.units[f"wavekin{i}_uy"] == "m/s"
                assert d.units[f"wavekin{i}_ax"] == "m/s2"
            assert not any(name.startswith("wavekin") for name in d.vr if name.startswith(f"wavekin{N_NODES + 1}_"))
        assert len(d.names("u")) * (3 if version == 3 else 1) == len(d.names("a")) * (3 if version == 3 else 1)
    finally:
        d.fmu.freeInstance()


@pytest.mark.parametrize("version", [2, 3])
def test_fmu_in_an_airy_wave_on_a_current_matches_the_module(decks, host_fmus, monkeypatch, version):
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    times = [0.2 * k for k in range(21)]
    got, got_x = Driver(host_fmus[version], version).run(airy_on_current, times)
    expected, expected_x = drive_module(decks / "host.dat", airy_on_current, times)
    assert np.ptp(expected) > 0.02 * expected.mean()          # the wave moves the line
    np.testing.assert_allclose(got, expected, rtol=1e-10)
    np.testing.assert_allclose(got_x, expected_x, rtol=0, atol=1e-9)
    # the node list is MoorDyn's: line nodes 0..8 from anchor to fairlead, the two points, the ground body
    np.testing.assert_allclose(got_x[0, 0], [-60.0, 0.0, -50.0], atol=1e-9)
    np.testing.assert_allclose(got_x[0, 8], FAIRLEAD, atol=1e-9)
    np.testing.assert_allclose(got_x[0, 9:], [[-60.0, 0.0, -50.0], FAIRLEAD, [0.0, 0.0, 0.0]], atol=1e-9)


def test_a_uniform_current_through_the_fmu_drags_the_line_to_the_profile_equilibrium(decks, host_fmus,
                                                                                         monkeypatch):
    """1 m/s along x set at every node (FMI 3 arrays) for 30 s: the line settles where the same current given
    as a steady profile in the file (Currents 1) holds it statically; the drag raises the fairlead tension by
    more than 15 % over still water."""
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    times = [0.25 * k for k in range(121)]
    tensions, _ = Driver(host_fmus[3], 3).run(uniform_current, times)
    s = pm.Create(str(decks / "profile.dat"))
    pm.Init(s, FAIRLEAD, [0.0] * 3)
    in_profile = pm.GetLineFairTen(pm.GetLine(s, 1))
    pm.Close(s)
    still = tensions[0]              # the static solve is in still water; the current acts from the first step
    assert in_profile > 1.15 * still
    assert tensions[-1] == pytest.approx(in_profile, rel=1e-6)


def test_fmi3_array_with_the_wrong_number_of_values_is_an_error(host_fmus, monkeypatch):
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    d = Driver(host_fmus[3], 3)
    try:
        with pytest.raises(Exception, match="fmi3SetFloat64"):
            d.set(d.names("u"), np.zeros(3 * N_NODES - 1))
        with pytest.raises(Exception, match="fmi3GetFloat64"):
            d.get(d.names("x") + [d.vr["line1_fairlead_tension"]], 3 * N_NODES)
    finally:
        d.fmu.freeInstance()


def test_fmi3_state_round_trip_keeps_the_wave_kinematics_inputs(host_fmus, monkeypatch):
    """A serialized FMU state holds every element of the arrays: restored, the same steps repeat exactly."""
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    d = Driver(host_fmus[3], 3)
    try:
        u, a = airy_on_current(d.positions(), 0.0)
        d.set(d.names("u"), u)
        d.set(d.names("a"), a)
        d.fmu.exitInitializationMode()
        d.fmu.doStep(0.0, 0.2)
        state = d.fmu.deserializeFMUState(d.fmu.serializeFMUState(d.fmu.getFMUState()))
        kept = d.get(d.names("u"), 3 * N_NODES)
        d.fmu.doStep(0.2, 0.2)
        first = d.tension()
        d.set(d.names("u"), np.zeros(3 * N_NODES))
        d.fmu.setFMUState(state)
        np.testing.assert_array_equal(d.get(d.names("u"), 3 * N_NODES), kept)
        d.fmu.doStep(0.2, 0.2)
        assert d.tension() == first
        d.fmu.freeFMUState(state)
    finally:
        d.fmu.freeInstance()
