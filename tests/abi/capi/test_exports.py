"""The library exports MoorDyn's C functions, with MoorDyn's SONAME, and ships the headers."""
import re
import shutil
import subprocess

import pytest

from pymoorfem.abi import capi as capi_py
from pymoorfem.abi.capi_build import HEADERS, SONAME, parse_prototypes

# moordyn-reference.md section 3: the unmangled functions of MoorDyn 2.7's libmoordyn
MOORDYN_FUNCTIONS = """
BreakLine Close Create Deserialize ExternalWaveKinGetCoordinates ExternalWaveKinGetN ExternalWaveKinInit
ExternalWaveKinSet GetAverageDepth GetBody GetBodyAngVel GetBodyAngle GetBodyForce GetBodyID GetBodyM GetBodyPos GetBodyState
GetBodyType GetBodyVel GetCFL GetDepthAt GetDt GetFASTtens GetLine GetLineConstantEA GetLineFairTen GetLineID GetLineMaxTen
GetLineN GetLineNodeBendStiff GetLineNodeCurv GetLineNodeDrag GetLineNodeForce GetLineNodeFroudeKrilov GetLineNodeM
GetLineNodePos GetLineNodeSeabedForce GetLineNodeTen GetLineNodeVel GetLineNodeWeight GetLineNumberNodes
GetLineUnstretchedLength GetMinDepth GetNumberBodies GetNumberLines GetNumberPoints GetNumberRods GetPoint GetPointAttached
GetPointForce GetPointID GetPointM GetPointNAttached GetPointPos GetPointType GetPointVel GetRod GetRodForce GetRodID GetRodM
GetRodN GetRodNodePos GetRodNodeVel GetRodNumberNodes GetRodType GetSeafloor GetTimeScheme GetWaves GetWavesKin Init Init_NoIC
IsLineConstantEA IsLinePressBend Load LoadState Log NCoupledDOF Save SaveBodyVTK SaveLineVTK SavePointVTK SaveRodVTK SaveState
SaveVTK Serialize SetCFL SetDt SetLineConstantEA SetLinePressBend SetLinePressInt SetLineUnstretchedLength
SetLineUnstretchedLengthVel SetLogFile SetLogLevel SetTimeScheme SetVerbosity Step
""".split()
LEGACY_FUNCTIONS = """AllOutput GetFASTtens GetFairTen GetNodePos GetPointForce GetPointPos MoorDynClose MoorDynInit
MoorDynStep SetDisableConsole externalWaveKinInit getWaveKinCoordinates setWaveKin""".split()
#: pymoorfem's own extensions (pymoorfem_ext.h), under our prefix
EXTENSIONS = {"PMF_GetCoupledStiffness", "PMF_GetCoupledDamping", "PMF_GetCoupledMass"}
EXPECTED = {"MoorDyn_" + n for n in MOORDYN_FUNCTIONS} | set(LEGACY_FUNCTIONS) | {"WaveNumber"} | EXTENSIONS


def dynamic_symbols(path):
    if shutil.which("nm") is None:
        pytest.skip("nm not available")
    out = subprocess.run(["nm", "-D", "--defined-only", str(path)], capture_output=True, text=True,
                         check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def test_every_moordyn_function_is_exported(capi):
    ours = dynamic_symbols(capi["lib"])
    assert EXPECTED - ours == set()


def test_nothing_else_is_exported(capi):
    """Only MoorDyn's functions, our PMF_ extensions (and cffi's module init) leave the library."""
    extra = dynamic_symbols(capi["lib"]) - EXPECTED
    assert extra <= {"PyInit__moordyn_embed"}


def test_same_function_exports_as_the_reference_library(capi, real_lib):
    real = {s for s in dynamic_symbols(real_lib)
            if not s.startswith(("_Z", "kiss_fft", "__"))}
    data = {"disableConsole", "md_singleton", "longwinded"}      # data symbols, not API
    assert real - data - dynamic_symbols(capi["lib"]) == set()


def test_inline_deprecated_helpers_are_not_exported(capi):
    ours = dynamic_symbols(capi["lib"])
    assert "MoorDyn_GetWaveKinCoordinates" not in ours
    assert "MoorDyn_SetWaveKin" not in ours


def test_soname_nodelete_and_layout(capi):
    dyn = subprocess.run(["readelf", "-d", str(capi["lib"])], capture_output=True, text=True,
                         check=True).stdout
    assert f"Library soname: [{SONAME}]" in dyn
    assert "NODELETE" in dyn
    assert re.search(r"R(UN)?PATH", dyn)
    link = capi["libdir"] / "libmoordyn.so"
    assert link.is_symlink() and link.resolve() == capi["lib"].resolve()
    assert sorted(p.name for p in capi["include"].iterdir()) == sorted(HEADERS)


def test_headers_declare_exactly_the_exports():
    names = {p.name for p in parse_prototypes()}
    assert names == EXPECTED


def test_the_entry_point_table_is_exactly_the_forwarded_exports():
    """One row per forwarded export, no row without an export (WaveNumber is plain C)."""
    assert set(capi_py.ENTRY_POINTS) == {p.name for p in parse_prototypes()} - {"WaveNumber"}


def test_every_implementation_takes_the_arguments_of_its_prototype():
    """The generated and hand-written implementations accept exactly the C parameters."""
    import inspect

    import cffi

    binding = capi_py.Binding(cffi.FFI())
    for proto in parse_prototypes():
        if proto.name == "WaveNumber":
            continue
        impl = binding.implementation(proto.name)
        assert len(inspect.signature(impl).parameters) == len(proto.args), proto.name
        assert capi_py.ENTRY_POINTS[proto.name].arity in (None, len(proto.args)), proto.name
