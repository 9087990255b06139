"""FMU semantics in-process (fmpy's FMU2Slave / FMU3Slave over ctypes): states, instances, modes,
parameters and every error path (logged through the host's logger, returned as Error/Fatal)."""
from __future__ import annotations

import ctypes
import shutil

import fmpy
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from fmu_helpers import surge


class Host:
    """One instance of an extracted FMU, with its log messages collected."""

    def __init__(self, extracted_dir, version, name="inst", guid=None, instantiate=True):
        self.md = fmpy.read_model_description(extracted_dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.version = version
        self.log = []
        kw = dict(guid=guid or self.md.guid, unzipDirectory=extracted_dir,
                  modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu = FMU2Slave(**kw) if version == 2 else FMU3Slave(**kw)
        if instantiate:
            self.instantiate()

    def instantiate(self):
        if self.version == 2:
            self.fmu.instantiate()          # default callbacks: formatted messages printed (capsys)
        else:
            def logger(env, status, category, message):
                self.log.append((status, category.decode(), message.decode()))
            self.fmu.instantiate(logMessage=logger)

    def messages(self, capsys=None):
        text = "\n".join(m for _, _, m in self.log)
        if capsys is not None:
            text += capsys.readouterr().out
        return text

    def init(self, **start):
        f = self.fmu
        if self.version == 2:
            f.setupExperiment(startTime=0.0)
            f.enterInitializationMode()
        else:
            f.enterInitializationMode(startTime=0.0)
        for k, v in start.items():
            self.set(k, v)
        f.exitInitializationMode()

    def set(self, name, value):
        vr = [self.vr[name]]
        if isinstance(value, str):
            self.fmu.setString(vr, [value])
        elif isinstance(value, int):
            self.fmu.setInteger(vr, [value]) if self.version == 2 else self.fmu.setInt32(vr, [value])
        else:
            self.fmu.setReal(vr, [value]) if self.version == 2 else self.fmu.setFloat64(vr, [value])

    def get(self, *names):
        vr = [self.vr[n] for n in names]
        return self.fmu.getReal(vr) if self.version == 2 else self.fmu.getFloat64(vr)

    def step(self, t, h, amplitude=True):
        a, b = surge(t)
        x0 = float(next(v.start for v in self.md.modelVariables if v.name == "point6_x"))
        self.set("point6_x", x0 + a)
        self.set("point6_vx", b)
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def outputs(self):
        return self.get(*[v.name for v in self.md.modelVariables if v.causality == "output"])


VERSIONS = [2, 3]


@pytest.mark.parametrize("version", VERSIONS)
def test_state_get_set_continues_bit_identically(extracted, version):
    h = Host(extracted[version], version)
    h.init()
    for k in range(7):
        h.step(0.1 * k, 0.1)
    state = h.fmu.getFMUState() if version == 3 else h.fmu.getFMUstate()
    first = []
    for k in range(7, 15):
        h.step(0.1 * k, 0.1)
        first.append(h.outputs())
    (h.fmu.setFMUState if version == 3 else h.fmu.setFMUstate)(state)
    assert h.get("time")[0] == pytest.approx(0.7) if version == 3 else True
    again = []
    for k in range(7, 15):
        h.step(0.1 * k, 0.1)
        again.append(h.outputs())
    assert first == again          # exact equality, element by element
    # serialize, deserialize into a second instance: same continuation
    ser = h.fmu.serializeFMUState(state) if version == 3 else h.fmu.serializeFMUstate(state)
    other = Host(extracted[version], version, name="other")
    other.init()
    st2 = other.fmu.deserializeFMUState(ser) if version == 3 else other.fmu.deSerializeFMUstate(ser)
    (other.fmu.setFMUState if version == 3 else other.fmu.setFMUstate)(st2)
    third = []
    for k in range(7, 15):
        other.step(0.1 * k, 0.1)
        third.append(other.outputs())
    assert third == first
    (h.fmu.freeFMUState if version == 3 else h.fmu.freeFMUstate)(state)
    for x in (h, other):
        x.fmu.terminate()
        x.fmu.freeInstance()


@pytest.mark.parametrize("version", VERSIONS)
def test_state_overwrite_and_foreign_or_corrupt_states(extracted, version, capsys):
    h = Host(extracted[version], version)
    h.init()
    get = h.fmu.getFMUState if version == 3 else h.fmu.getFMUstate
    setst = h.fmu.setFMUState if version == 3 else h.fmu.setFMUstate
    deser = h.fmu.deserializeFMUState if version == 3 else h.fmu.deSerializeFMUstate
    s = get()
    h.step(0.0, 0.1)
    ser = (h.fmu.serializeFMUState if version == 3 else h.fmu.serializeFMUstate)(s)
    with pytest.raises(Exception):
        deser(b"garbage" + bytes(ser[7:]))
    assert "bad magic" in h.messages(capsys)
    with pytest.raises(Exception):
        deser(bytes(ser[:-3]))
    with pytest.raises(Exception):
        setst(ctypes.c_void_p(987654))
    assert "unknown FMU state" in h.messages(capsys)
    h.fmu.freeInstance()


def test_several_instances_are_independent(extracted):
    a = Host(extracted[2], 2, name="a")
    b = Host(extracted[2], 2, name="b")
    c = Host(extracted[2], 2, name="c")
    a.init()
    b.fmu.setupExperiment(startTime=0.0)
    b.fmu.enterInitializationMode()
    b.set("pmf_rho_inf", 0.5)      # stiffer fake springs
    b.fmu.exitInitializationMode()
    c.init()
    for k in range(10):
        for x in (a, b, c):
            x.step(0.1 * k, 0.1)
    assert a.outputs() == c.outputs()
    assert a.get("point6_fx") != b.get("point6_fx")
    b.fmu.freeInstance()
    a.step(1.0, 0.1)               # the others are untouched by b's free
    c.step(1.0, 0.1)
    assert a.outputs() == c.outputs()
    a.fmu.freeInstance()
    c.fmu.freeInstance()


@pytest.mark.parametrize("version", VERSIONS)
def test_bad_token_returns_null_with_a_log(extracted, version, capsys):
    h = Host(extracted[version], version, guid="{deadbeef-0000-4000-8000-000000000000}", instantiate=False)
    with pytest.raises(Exception):
        h.instantiate()
    text = h.messages(capsys)
    assert "deadbeef" in text and "expects" in text


@pytest.mark.parametrize("version", VERSIONS)
def test_bad_resource_path_returns_null_with_a_log(extracted, version, tmp_path, capsys):
    d = tmp_path / "fmu"
    shutil.copytree(extracted[version], d)
    shutil.rmtree(d / "resources")
    h = Host(str(d), version, instantiate=False)
    with pytest.raises(Exception):
        h.instantiate()
    assert "does not exist" in h.messages(capsys)


@pytest.mark.parametrize("version", VERSIONS)
def test_backend_exception_in_do_step_is_an_error_with_the_message(extracted, version, capsys):
    h = Host(extracted[version], version)
    h.init()
    h.step(0.0, 0.1)
    state = h.fmu.getFMUState() if version == 3 else h.fmu.getFMUstate()
    good = h.outputs()
    h.set("body1_vx", 666.0)                        # the fake backend raises ZeroDivisionError
    with pytest.raises(FMICallException) as err:
        h.fmu.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)
    assert err.value.status == 3
    text = h.messages(capsys)
    assert "ZeroDivisionError" in text and "asked to explode" in text and "Traceback" in text
    # refuses to continue until a state is restored
    h.set("body1_vx", 0.0)
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)
    assert "previous step failed" in h.messages(capsys)
    assert h.outputs() == good                        # outputs of the last good step still readable
    (h.fmu.setFMUState if version == 3 else h.fmu.setFMUstate)(state)
    h.step(0.1, 0.1)
    h.set("point6_x", float("nan"))                   # a PymoorfemError (NaNError, code -4)
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.2, communicationStepSize=0.1)
    assert "NaNError (code -4)" in h.messages(capsys)
    if version == 2:
        assert h.fmu.getRealStatus(2) == pytest.approx(0.2)   # fmi2LastSuccessfulTime
    h.fmu.freeInstance()


@pytest.mark.parametrize("version", VERSIONS)
def test_variable_access_errors(extracted, version, capsys):
    h = Host(extracted[version], version)
    with pytest.raises(FMICallException):
        h.set("line1_fairlead_tension", 1.0)          # an output
    assert "cannot be set" in h.messages(capsys)
    with pytest.raises(FMICallException):
        h.set("pmf_rho_inf", 2.0)                     # out of the option table's range
    assert "invalid pmf_rho_inf = 2.0" in h.messages(capsys)
    with pytest.raises(FMICallException):
        h.set("pmf_material", "rubber")
    with pytest.raises(FMICallException):
        h.set("pmf_order", 0)
    with pytest.raises(FMICallException):
        (h.fmu.getReal if version == 2 else h.fmu.getFloat64)([100000])
    assert "no variable with value reference 100000" in h.messages(capsys)
    with pytest.raises(FMICallException):
        (h.fmu.getReal if version == 2 else h.fmu.getFloat64)([h.vr["pmf_order"]])   # an Integer
    with pytest.raises(FMICallException):
        h.fmu.getBoolean([1])
    assert "no Boolean variables" in h.messages(capsys)
    h.set("pmf_material", "svk")
    h.set("pmf_order", 4)
    assert (h.fmu.getInteger if version == 2 else h.fmu.getInt32)([h.vr["pmf_order"]]) == [4]
    got = h.fmu.getString([h.vr["pmf_material"]])
    assert [g.decode() if isinstance(g, bytes) else g for g in got] == ["svk"]
    # the fake backend accepts SetOption: initialisation passes these on
    h.init()
    with pytest.raises(FMICallException):
        h.set("pmf_order", 2)                          # fixed after initialisation
    assert "is fixed" in h.messages(capsys)
    h.fmu.freeInstance()


@pytest.mark.parametrize("version", VERSIONS)
def test_outputs_readable_in_initialization_mode_and_reset(extracted, version):
    h = Host(extracted[version], version)
    f = h.fmu
    if version == 2:
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
    else:
        f.enterInitializationMode(startTime=0.0)
    x0 = h.get("point6_x")[0]
    h.set("point6_vx", 3.0)
    assert h.get("point6_fx") == [-30.0]        # f = -c v at r = r0
    h.set("point6_x", x0 + 1.0)                # inputs changed: re-initialised on the next read
    assert h.get("point6_fx") == [-1000.0 - 30.0]
    f.exitInitializationMode()
    h.step(0.0, 0.1)
    f.reset()
    assert h.get("point6_x") == [x0] and h.get("point6_vx") == [0.0]
    h.init()
    assert h.get("point6_fx") == [0.0]
    f.freeInstance()


@pytest.mark.parametrize("version", VERSIONS)
def test_unsupported_functions_log_and_fail(extracted, version, capsys):
    h = Host(extracted[version], version)
    h.init()
    if version == 2:
        with pytest.raises(FMICallException) as err:
            h.fmu.fmi2CancelStep(h.fmu.component)
        assert "fmi2CancelStep is not supported" in capsys.readouterr().out
    else:
        with pytest.raises(FMICallException) as err:
            h.fmu.fmi3EnterEventMode(h.fmu.component)
        assert any("fmi3EnterEventMode is not supported" in m for _, _, m in h.log)
    assert err.value.status == 3
    h.fmu.freeInstance()


def test_mode_errors(extracted, capsys):
    h = Host(extracted[2], 2)
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert "DoStep is not allowed in instantiated" in capsys.readouterr().out
    h.init()
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.1)
    h.fmu.terminate()
    with pytest.raises(FMICallException):
        h.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    h.fmu.freeInstance()


def test_missing_set_option_is_reported(extracted, monkeypatch, tmp_path, capsys):
    """A backend without SetOption still runs with the file's options, and says so when a
    parameter is changed."""
    from fmu_helpers import FAKE_BACKEND

    src = FAKE_BACKEND.read_text().replace("def SetOption(", "def _no_SetOption(")
    (tmp_path / "no_setoption_backend.py").write_text(src)
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", str(tmp_path / "no_setoption_backend.py"))
    # a fresh copy of the binary, so that its binding imports this backend
    d = tmp_path / "fmu"
    shutil.copytree(extracted[2], d)
    h = Host(str(d), 2)
    h.fmu.setupExperiment(startTime=0.0)
    h.fmu.enterInitializationMode()
    h.set("pmf_rho_inf", 0.3)
    with pytest.raises(FMICallException):
        h.fmu.exitInitializationMode()
    assert "has no SetOption" in capsys.readouterr().out
    h.fmu.freeInstance()
