"""Building: variables from the Model, modelDescription.xml (fmpy validate), zip layout, exports."""
from __future__ import annotations

import subprocess
import zipfile

import fmpy
import fmpy.validation
import pytest

from fmu_helpers import OC4
from pymoorfem.abi.fmu_variables import variables
from pymoorfem.abi.fmu_build import build_fmu, model_identifier_for, referenced_files
from pymoorfem.errors import InputFileError
from pymoorfem.io.moordyn_input import read

FMI2_CS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives
fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus
fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus""".split()


def test_oc4_variables():
    vs = variables(read(OC4))
    by_causality = {}
    for v in vs:
        by_causality.setdefault(v.causality.value, []).append(v.name)
    assert by_causality["input"] == [f"point{i}_{c}" for i in (4, 5, 6) for c in "xyz"] + \
        [f"point{i}_v{c}" for i in (4, 5, 6) for c in "xyz"]
    assert by_causality["output"] == [f"point{i}_f{c}" for i in (4, 5, 6) for c in "xyz"] + \
        [f"line{i}_fairlead_tension" for i in (1, 2, 3)] + [f"line{i}_anchor_tension" for i in (1, 2, 3)]
    assert by_causality["parameter"] == ["pmf_order", "pmf_elements_per_segment", "pmf_rho_inf", "pmf_material",
                                         "pmf_newton_tol", "pmf_newton_maxit", "pmf_dt", "pmf_time_tol",
                                         "pmf_seabed_smoothing", "pmf_seabed_contact", "pmf_static_wall_time"]
    start = {v.name: v.start for v in vs}
    assert (start["point4_x"], start["point4_y"], start["point4_z"]) == (20.434, 35.393, -14.0)
    assert start["pmf_order"] == 2 and start["pmf_material"] == "moordyn" and start["pmf_newton_tol"] == 1e-8
    assert [v.vr for v in vs] == list(range(len(vs)))


def test_fake_variables_take_file_values(fake_input):
    vs = {v.name: v for v in variables(read(fake_input))}
    assert vs["body1_yaw"].start == pytest.approx(0.08726646259971647)   # 5 deg, in rad
    assert vs["body1_z"].start == -10.0 and vs["point6_y"].start == 30.0
    assert vs["pmf_order"].start == 3 and vs["pmf_newton_tol"].start == 1e-9   # from the file's OPTIONS
    assert vs["body1_mpitch"].unit == "N.m" and vs["body1_vroll"].unit == "rad/s"
    assert model_identifier_for(fake_input) == "fmu_test_system"


@pytest.mark.parametrize("version", [2, 3])
def test_validate_and_layout(fmus, version):
    path = fmus[version]
    assert fmpy.validation.validate_fmu(str(path)) == []
    names = set(zipfile.ZipFile(path).namelist())
    plat = "linux64" if version == 2 else "x86_64-linux"
    assert names == {"modelDescription.xml", f"binaries/{plat}/fmu_test_system.so",
                     "resources/fmu_test_system.dat", "resources/curves/poly_ea.txt"}
    md = fmpy.read_model_description(str(path))
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.modelIdentifier == "fmu_test_system"


@pytest.mark.parametrize("version", [2, 3])
def test_oc4_fmu_validates(tmp_path, version):
    path = build_fmu(OC4, tmp_path / "oc4.fmu", version)
    assert fmpy.validation.validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path))
    assert len([v for v in md.modelVariables if v.causality == "input"]) == 18


def _exports(extracted_dir, version):
    plat = "linux64" if version == 2 else "x86_64-linux"
    so = f"{extracted_dir}/binaries/{plat}/fmu_test_system.so"
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.split()[-1].startswith(f"fmi{version}")}


def test_fmi2_exports(extracted):
    assert set(FMI2_CS) <= _exports(extracted[2], 2)


def test_fmi3_exports_everything_fmpy_looks_up(extracted):
    import inspect
    import re

    import fmpy.fmi3

    src = inspect.getsource(fmpy.fmi3)
    wanted = set(re.findall(r"['\"](fmi3[A-Z]\w+)['\"]", src)) | set(re.findall(r"\bself\.(fmi3[A-Z]\w+)\(", src))
    exports = _exports(extracted[3], 3)
    assert len(exports) == 75
    assert wanted <= exports, sorted(wanted - exports)


def test_referenced_files_outside_dir_are_refused(tmp_path, monkeypatch):
    from fmu_helpers import FAKE_INPUT, POLY_CURVE

    (tmp_path / "a").mkdir()
    (tmp_path / "poly_ea.txt").write_text(POLY_CURVE)
    p = tmp_path / "a" / "sys.dat"
    p.write_text(FAKE_INPUT.replace("curves/poly_ea.txt", "../poly_ea.txt"))
    with pytest.raises(InputFileError, match="outside the input file's folder"):
        read(p)  # an input reads only inside its folder tree ...
    monkeypatch.setenv("PYMOORFEM_INPUT_ROOT", str(tmp_path))
    model = read(p)  # ... unless PYMOORFEM_INPUT_ROOT allows more, but an FMU cannot carry it
    with pytest.raises(InputFileError, match="outside the input file's folder"):
        referenced_files(model)
