"""The FMU on the real backend under an impossible input (issue 17): the step returns fmi3Error (not OK)
with a log message naming the failure, never a traceback, and a second instance of the same FMU runs
beside the first (it writes its own output files)."""
from __future__ import annotations

import shutil

import fmpy
import pytest
from fmpy.fmi3 import FMU3Slave

from fmu_helpers import OC4
from pymoorfem.abi.fmu_build import build_fmu


@pytest.fixture(scope="module")
def oc4_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("oc4")
    shutil.copy(OC4, d / OC4.name)
    fmu = build_fmu(d / OC4.name, d / "oc4.fmu", 3)
    return fmpy.extract(str(fmu), unzipdir=str(d / "x"))


def _instance(extracted, name, log):
    md = fmpy.read_model_description(extracted)
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extracted, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate(logMessage=lambda env, status, category, message: log.append((status, message.decode())))
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: float(v.start) for v in md.modelVariables if v.name == "point4_x"}
    return fmu, vr, start["point4_x"]


def test_an_impossible_input_is_an_error_status_with_a_message(oc4_fmu, monkeypatch):
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    log_a, log_b = [], []
    a, vr, x0 = _instance(oc4_fmu, "a", log_a)
    b, _, _ = _instance(oc4_fmu, "b", log_b)    # the same FMU twice: both run
    a.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    b.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    a.setFloat64([vr["point4_x"]], [x0 + 1000.0])   # the fairlead jumps 1 km in 0.1 s
    a.setFloat64([vr["point4_vx"]], [1e4])
    with pytest.raises(Exception, match=r"status 3 \(error\)"):
        a.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)
    text = "\n".join(m for _, m in log_a)
    assert "above 10 EA" in text and "code -4" in text and "Traceback" not in text
    b.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)   # the other instance goes on
    assert b.getFloat64([vr["line1_fairlead_tension"]])[0] > 0
    for fmu in (a, b):
        fmu.terminate()
        fmu.freeInstance()
