"""Build an FMI 2.0 or 3.0 Co-Simulation FMU of a mooring system defined by a MoorDyn input file.

    from pymoorfem.abi.fmu_build import build_fmu
    build_fmu("OC4_MoorDyn.dat", "oc4.fmu", fmi_version=3)      # -> Path("oc4.fmu")

The FMU holds::

    modelDescription.xml                       generated from pymoorfem.abi.fmu_variables.variables(model)
    binaries/linux64/<id>.so                   FMI 2 (binaries/x86_64-linux/<id>.so for FMI 3)
    resources/<input file>                     the input file, byte for byte
    resources/<every file it refers to>        curve files of line types, Syrope files,
                                               current_profile.txt, fileIC / SeafloorFile when set

A model that takes the host's wave kinematics (``WaveKin 1``) also has the node positions as outputs
and the fluid velocity and acceleration at each node as inputs (FMI 3 arrays, FMI 2 scalars;
:mod:`pymoorfem.abi.fmu_variables`).

How the binary is put together (the recipe of ``embedding.md`` and :mod:`pymoorfem.abi.capi_build`)
----------------------------------------------------------------------------------------------
* cffi embedding mode with no cffi exports: the Python side is the ``extern "Python"`` callbacks of
  ``capi/fmu/callbacks.h``; the exports are written in C (``capi/fmu/fmi2.c`` or ``fmi3.c``), each
  gated by ``emb_ensure()`` of ``capi/embed_common.c`` (version guard, interpreter discovery,
  ``Py_InitializeFromConfig``), and the official headers (``capi/fmu/third_party``, vendored from
  fmpy with their BSD-2 licence) are included first so the compiler checks every signature.
* Every other function typedef'd in ``fmi2FunctionTypes.h`` / ``fmi3FunctionTypes.h`` gets a
  generated stub that logs "… is not supported" and returns Error: hosts such as fmpy look up all
  of them (34 FMI 2 CS functions, 75 FMI 3 functions; here all 44 / 75 typedefs are exported).
* The start-up code imports :mod:`pymoorfem.abi.fmu` (after putting ``$PYMOORFEM_FMU_PATH`` in front of
  ``sys.path``) and calls :func:`pymoorfem.abi.fmu.bind` with the FMI version, model identifier, token
  and input file name. Nothing of the building machine is used: when pymoorfem cannot be imported the
  FMU fails to instantiate with a message naming the interpreter it found and what to do.
* Compiled with ``$CC`` (default ``cc``), linked with libpython, ``-Wl,-rpath,<LIBDIR>`` and
  ``-Wl,-z,nodelete``. **Portability**: the FMU runs on any machine of the same platform with the
  same Python minor version (a shared libpython) and pymoorfem installed. In a Python host (fmpy) it
  uses the host's interpreter; in another host it looks for one where it runs (``capi/embed_common.c``):
  ``$PYMOORFEM_PYTHON``, the interpreter baked in with ``python=`` (none by default), a virtual
  environment above the unpacked binary, the active ``$VIRTUAL_ENV``, ``python3`` on ``PATH``
  (``needsExecutionTool="true"``).
"""
from __future__ import annotations

import argparse
import datetime
import os
import re
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import cffi

from pymoorfem import __version__
from pymoorfem.abi.capi_build import CAPI_SOURCE_DIR, c_string, compile_embedded
from pymoorfem.abi.fmu import LOG_CATEGORIES
from pymoorfem.abi.fmu_variables import Causality, token, variables
from pymoorfem.errors import OutputFileError
from pymoorfem.io.files import referenced_files
from pymoorfem.io.model import Model
from pymoorfem.io.moordyn_input import read

__all__ = ["build_fmu", "model_description", "referenced_files", "model_identifier_for", "c_source",
           "FMU_SOURCE_DIR", "FMI_HEADERS_DIR", "PLATFORM_DIR"]

#: ``capi/fmu``: callbacks.h, fmu_common.c, fmu_state.c, fmi2.c, fmi3.c, third_party/ (official FMI headers).
FMU_SOURCE_DIR = CAPI_SOURCE_DIR / "fmu"
#: The vendored FMI standard headers (Modelica Association, BSD-2-Clause).
FMI_HEADERS_DIR = FMU_SOURCE_DIR / "third_party"
#: Binary folder inside the FMU, per FMI version.
PLATFORM_DIR = {2: "linux64", 3: "x86_64-linux"}

_UNIT_BASE = {  # SI base-unit exponents of the units used by the variables
    "m": {"m": 1}, "s": {"s": 1}, "rad": {"rad": 1}, "m/s": {"m": 1, "s": -1},
    "m/s2": {"m": 1, "s": -2}, "rad/s": {"rad": 1, "s": -1}, "N": {"kg": 1, "m": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
}


# ================================================================================ model pieces
def model_identifier_for(input_path: str | os.PathLike) -> str:
    """A C identifier from the input file's stem (``NREL…_MoorDyn.dat`` → ``NREL…_MoorDyn``)."""
    ident = re.sub(r"\W", "_", Path(input_path).stem, flags=re.ASCII)
    if not ident or ident[0].isdigit():
        ident = "mooring_" + ident
    return ident


def _fmt(value) -> str:
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _units(vs) -> list[str]:
    return sorted({v.unit for v in vs if v.unit}, key=lambda u: list(_UNIT_BASE).index(u))


def _cosimulation(root: ET.Element, model_identifier: str, fmi_version: int) -> None:
    """The ``CoSimulation`` element: what the binary can do (FMU states yes, derivatives no)."""
    if fmi_version == 2:
        ET.SubElement(root, "CoSimulation", {
            "modelIdentifier": model_identifier, "needsExecutionTool": "true",
            "canHandleVariableCommunicationStepSize": "true", "canInterpolateInputs": "false",
            "maxOutputDerivativeOrder": "0", "canRunAsynchronuously": "false",
            "canBeInstantiatedOnlyOncePerProcess": "false", "canNotUseMemoryManagementFunctions": "true",
            "canGetAndSetFMUstate": "true", "canSerializeFMUstate": "true",
            "providesDirectionalDerivative": "false"})
    else:
        ET.SubElement(root, "CoSimulation", {
            "modelIdentifier": model_identifier, "needsExecutionTool": "true",
            "canBeInstantiatedOnlyOncePerProcess": "false", "canGetAndSetFMUState": "true",
            "canSerializeFMUState": "true", "providesDirectionalDerivatives": "false",
            "providesAdjointDerivatives": "false", "providesPerElementDependencies": "false",
            "maxOutputDerivativeOrder": "0", "providesIntermediateUpdate": "false",
            "mightReturnEarlyFromDoStep": "false", "canReturnEarlyAfterIntermediateUpdate": "false",
            "canHandleVariableCommunicationStepSize": "true", "hasEventMode": "false"})


def _model_variables(root: ET.Element, listed, fmi_version: int) -> None:
    """The ``ModelVariables`` element (FMI 2 ``ScalarVariable``s, FMI 3 typed elements)."""
    mv = ET.SubElement(root, "ModelVariables")
    for v in listed:
        attrs = {"name": v.name, "valueReference": str(v.vr), "description": v.description,
                 "causality": v.causality.value, "variability": v.variability}
        if v.initial is not None:
            attrs["initial"] = v.initial
        if fmi_version == 2:
            sv = ET.SubElement(mv, "ScalarVariable", attrs)
            t = {}
            if v.unit and v.type == "Real":
                t["unit"] = v.unit
            if v.start is not None:
                t["start"] = _fmt(v.start)
            ET.SubElement(sv, v.type, t)
        else:
            tag = {"Real": "Float64", "Integer": "Int32", "String": "String"}[v.type]
            if v.unit and v.type == "Real":
                attrs["unit"] = v.unit
            if v.start is not None and v.type != "String":
                attrs["start"] = " ".join(map(_fmt, v.start)) if v.shape else _fmt(v.start)
            el = ET.SubElement(mv, tag, attrs)
            for extent in v.shape:
                ET.SubElement(el, "Dimension", {"start": str(extent)})
            if v.type == "String" and v.start is not None:
                ET.SubElement(el, "Start", {"value": str(v.start)})


def _model_structure(root: ET.Element, vs, listed, fmi_version: int) -> None:
    """The ``ModelStructure``: every output, with no direct feedthrough (an output changes only in
    DoStep and at initialisation)."""
    ms = ET.SubElement(root, "ModelStructure")
    outputs = [v for v in vs if v.causality is Causality.OUTPUT]
    if fmi_version == 2:
        index = {v.vr: i + 1 for i, v in enumerate(listed)}
        out_el = ET.SubElement(ms, "Outputs")
        for v in outputs:
            ET.SubElement(out_el, "Unknown", {"index": str(index[v.vr]), "dependencies": ""})
        init_el = ET.SubElement(ms, "InitialUnknowns")
        for v in outputs:
            ET.SubElement(init_el, "Unknown", {"index": str(index[v.vr])})
    else:
        for v in outputs:
            ET.SubElement(ms, "Output", {"valueReference": str(v.vr), "dependencies": ""})
        for v in outputs:
            ET.SubElement(ms, "InitialUnknown", {"valueReference": str(v.vr)})


def model_description(model: Model, model_identifier: str, fmi_version: int,
                      step_size: float | None = None) -> str:
    """The text of ``modelDescription.xml`` (FMI 2.0 or 3.0) for ``model``."""
    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, got {fmi_version!r}")
    vs = variables(model, fmi_version)
    tok = token(model_identifier, fmi_version, vs)
    stamp = os.environ.get("SOURCE_DATE_EPOCH")
    now = (datetime.datetime.fromtimestamp(int(stamp), datetime.timezone.utc) if stamp
           else datetime.datetime.now(datetime.timezone.utc))
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0" if fmi_version == 2 else "3.0",
        "modelName": model_identifier,
        ("guid" if fmi_version == 2 else "instantiationToken"): tok,
        "description": f"pymoorfem finite-strain mooring system of {Path(model.path).name}"
                       + (f": {model.title}" if model.title else ""),
        "generationTool": f"pymoorfem {__version__}",
        "generationDateAndTime": now.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "variableNamingConvention": "flat",
    })
    if fmi_version == 2:
        root.set("numberOfEventIndicators", "0")
    _cosimulation(root, model_identifier, fmi_version)
    units = ET.SubElement(root, "UnitDefinitions")
    for u in _units(vs):
        unit = ET.SubElement(units, "Unit", {"name": u})
        ET.SubElement(unit, "BaseUnit", {k: str(e) for k, e in _UNIT_BASE[u].items()})
    cats = ET.SubElement(root, "LogCategories")
    for name, doc in LOG_CATEGORIES.items():
        ET.SubElement(cats, "Category", {"name": name, "description": doc})
    if step_size is None:
        dtm = model.options["dtM"]
        step_size = max(dtm, 0.01) if dtm else 0.01
    ET.SubElement(root, "DefaultExperiment", {"startTime": "0.0", "stepSize": _fmt(float(step_size))})
    listed = [v for v in vs if fmi_version == 3 or v.role != "time"]
    _model_variables(root, listed, fmi_version)
    _model_structure(root, vs, listed, fmi_version)
    ET.indent(root, "  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


# ================================================================================ C source
_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_TYPEDEF = re.compile(r"typedef\s+([\w\s\*]+?)\s*\b(fmi[23]\w+)TYPE\s*\(([^;]*?)\)\s*;", re.S)
_DEFINITION = re.compile(r"^[A-Za-z][\w \t\*]*?\b(fmi[23][A-Z]\w*)\s*\([^;{]*\)\s*\{", re.M | re.S)


def _typedefs(fmi_version: int) -> list[tuple[str, str, str]]:
    """(return type, name, parameter list) of every function typedef of the official header."""
    text = (FMI_HEADERS_DIR / f"fmi{fmi_version}FunctionTypes.h").read_text()
    text = _COMMENT.sub(" ", text)
    return [(" ".join(r.split()), n, " ".join(p.split())) for r, n, p in _TYPEDEF.findall(text)]


def _implemented(fmi_version: int) -> set[str]:
    return set(_DEFINITION.findall((FMU_SOURCE_DIR / f"fmi{fmi_version}.c").read_text()))


def _stubs(fmi_version: int) -> tuple[str, list[str]]:
    done = _implemented(fmi_version)
    out, names = [], []
    inst_type = "fmi2Component" if fmi_version == 2 else "fmi3Instance"
    for ret, name, params in _typedefs(fmi_version):
        names.append(name)
        if name in done:
            continue
        first = params.split(",")[0].split()
        target = first[-1] if len(first) >= 2 and first[0] == inst_type else "NULL"
        if ret == "void":
            body = f'    (void)pmf_unsupported({target}, "{name}");'
        elif ret.endswith("Status"):
            body = f'    return ({ret})pmf_unsupported({target}, "{name}");'
        else:
            raise RuntimeError(f"no stub rule for {ret} {name}(…): implement it in fmi{fmi_version}.c")
        out.append(f"{ret} {name}({params})\n{{\n{body}\n}}\n")
    missing = done - set(names)
    if missing:
        raise RuntimeError(f"fmi{fmi_version}.c defines functions the header does not know: {sorted(missing)}")
    return "\n".join(out), names


def _callback_declarations() -> list[str]:
    text = _COMMENT.sub(" ", (FMU_SOURCE_DIR / "callbacks.h").read_text())
    return [" ".join(line.split()) for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]


def _callback_name(decl: str) -> str:
    return re.search(r"(_pmf_\w+)\s*\(", decl).group(1)


_CDEF_STRUCT = """
typedef struct pmf_instance {
    uint64_t id;
    int logging_on;
    double last_successful_time;
    char *name;
    ...;
} pmf_instance;
void pmf_log(pmf_instance *inst, int status, const char *category, const char *message);
"""


def c_source(fmi_version: int, model_identifier: str, default_python: str) -> str:
    """The C source handed to cffi's ``set_source`` (the exports of one FMU binary)."""
    stubs, _ = _stubs(fmi_version)
    lines = [
        f"/* generated by pymoorfem.abi.fmu_build: FMI {fmi_version}.0 CS exports of {model_identifier} */",
        f'#include "fmi{fmi_version}Functions.h"',
        f"#define PMF_FMI_VERSION {fmi_version}",
        f"#define EMB_PRODUCT {c_string('pymoorfem FMU ' + model_identifier)}",
        '#define EMB_PYTHON_ENV "PYMOORFEM_PYTHON"',
        f"static const char EMB_DEFAULT_PYTHON[] = {c_string(default_python)};",
        f"static const char PMF_MODEL_IDENTIFIER[] = {c_string(model_identifier)};",
        '#include "embed_common.c"',
        '#include "fmu_common.c"',
        "",
        "/* cffi's extern \"Python\" callbacks are static: declare them before use */",
        *("static " + d for d in _callback_declarations()),
        '#include "fmu_state.c"',
        "",
        f'#include "fmi{fmi_version}.c"',
        "",
        "/* ---- generated stubs: exported because hosts look every function up ---- */",
        stubs,
    ]
    return "\n".join(lines)


def _init_code(module: str, fmi_version: int, model_identifier: str, tok: str, input_name: str) -> str:
    callbacks = [_callback_name(d) for d in _callback_declarations()]
    return f"""\
import os, sys
from {module} import ffi, lib
for _p in reversed([p for p in os.environ.get("PYMOORFEM_FMU_PATH", "").split(os.pathsep) if p]):
    if _p not in sys.path:
        sys.path.insert(0, _p)
try:
    import pymoorfem.abi.fmu as _fmu
except ImportError as _exc:
    raise ImportError(
        "pymoorfem FMU {model_identifier}: cannot import pymoorfem in the Python environment of "
        + sys.executable + " (prefix " + sys.prefix + "): " + str(_exc) + ". Install pymoorfem there "
        "(pip install pymoorfem), activate the virtual environment that has it, or set PYMOORFEM_PYTHON "
        "to its interpreter (or PYMOORFEM_FMU_PATH to the folder holding the package)") from None
_fmu.bind(ffi, lib, fmi_version={fmi_version}, model_identifier={model_identifier!r}, token={tok!r},
          input_name={input_name!r}, callbacks={callbacks!r})
"""


def _compile_binary(out: Path, fmi_version: int, model_identifier: str, tok: str, input_name: str,
                    python: str, cc: str | None, verbose: bool, keep_c: Path | None) -> Path:
    module = f"_pmf_fmu{fmi_version}_{model_identifier}"
    ffi = cffi.FFI()
    ffi.embedding_api("")
    decls = _callback_declarations()
    ffi.cdef(_CDEF_STRUCT + 'extern "Python" {\n' + "\n".join(decls) + "\n}\n")
    ffi.set_source(module, c_source(fmi_version, model_identifier, python))
    ffi.embedding_init_code(_init_code(module, fmi_version, model_identifier, tok, input_name))
    return compile_embedded(ffi, module, out, (FMI_HEADERS_DIR, FMU_SOURCE_DIR, CAPI_SOURCE_DIR), cc=cc,
                            verbose=verbose, keep_c=keep_c)


# ================================================================================ entry point
def build_fmu(input_path: str | os.PathLike, output_fmu: str | os.PathLike, fmi_version: int = 2, *,
              model_identifier: str | None = None, step_size: float | None = None,
              python: str | None = None, cc: str | None = None, keep_c: str | os.PathLike | None = None,
              verbose: bool = False) -> Path:
    """Build a Co-Simulation FMU of the mooring system in ``input_path``.

    Parameters
    ----------
    input_path : path
        MoorDyn input file (v1 or v2).  It is parsed here (no backend needed): the variables come
        from its coupled bodies and points, its lines and pymoorfem's options.
    output_fmu : path
        The ``.fmu`` to write (parent directories are created; an existing file is replaced).
    fmi_version : 2 or 3
    model_identifier : str, optional
        C identifier naming the binary; default: the input file's stem, sanitised.
    step_size : float, optional
        ``DefaultExperiment/@stepSize``; default ``max(dtM, 0.01)`` s.
    python : str, optional
        An interpreter to bake in, tried after ``$PYMOORFEM_PYTHON`` (default: none, so that the FMU
        finds its interpreter where it runs: a virtual environment above the unpacked binary, the
        active one, ``python3`` on ``PATH``; see ``capi/embed_common.c``).
    cc : str, optional
        C compiler (default ``$CC`` or ``cc``).
    keep_c : path, optional
        Also write the generated C source there.
    verbose : bool
        Echo the compiler command.

    Returns
    -------
    pathlib.Path
        ``output_fmu``.
    """
    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, got {fmi_version!r}")
    if not sys.platform.startswith("linux"):
        raise RuntimeError("build_fmu currently targets Linux x86_64")
    input_path = Path(input_path)
    model = read(input_path)
    ident = model_identifier or model_identifier_for(input_path)
    if not re.fullmatch(r"[A-Za-z_]\w*", ident, flags=re.ASCII):
        raise ValueError(f"model_identifier must be a C identifier, got {ident!r}")
    vs = variables(model, fmi_version)
    tok = token(ident, fmi_version, vs)
    xml = model_description(model, ident, fmi_version, step_size)
    extra = referenced_files(model)
    base = Path(model.path).parent
    default_python = python if python is not None else ""
    out = _output_path(output_fmu)
    with tempfile.TemporaryDirectory(prefix="pymoorfem-fmu-build-") as tmp:
        so = _compile_binary(Path(tmp) / f"{ident}.so", fmi_version, ident, tok, input_path.name,
                             default_python, cc, verbose, Path(keep_c) if keep_c else None)
        staged = Path(tmp) / out.name
        with zipfile.ZipFile(staged, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("modelDescription.xml", xml)
            z.write(so, f"binaries/{PLATFORM_DIR[fmi_version]}/{ident}.so")
            z.write(input_path, f"resources/{input_path.name}")
            for rel in extra:
                z.write(base / rel, "resources/" + rel.as_posix())
        try:
            os.replace(staged, out)
        except OSError:  # another file system: copy beside the target, then rename
            beside = out.with_name(f".{out.name}.{os.getpid()}.tmp")
            try:
                shutil.copyfile(staged, beside)
                os.replace(beside, out)
            except OSError as exc:
                beside.unlink(missing_ok=True)
                raise OutputFileError(f"cannot write the FMU {out}: {exc.strerror or exc}", out) from None
    return out


def _output_path(output_fmu) -> Path:
    """The FMU's absolute path, its folder created; :class:`OutputFileError` when it names a folder or its
    folder cannot be made (checked before anything is compiled)."""
    out = Path(output_fmu).absolute()
    if out.is_dir():
        raise OutputFileError(f"-o {output_fmu}: this is a folder; name the .fmu file to write, e.g. "
                              f"{out / 'model.fmu'}", out)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputFileError(f"cannot create the folder of the FMU {out}: {exc.strerror or exc}", out) from None
    if not os.access(out.parent, os.W_OK):
        raise OutputFileError(f"cannot write the FMU {out}: its folder is not writable", out)
    return out


def main(argv: list[str] | None = None) -> int:
    """``python -m pymoorfem.abi.fmu_build INPUT -o NAME.fmu [--fmi 2|3]``."""
    ap = argparse.ArgumentParser(prog="python -m pymoorfem.abi.fmu_build", description=__doc__.splitlines()[0])
    ap.add_argument("input", help="MoorDyn input file")
    ap.add_argument("-o", "--output", required=True, help="FMU file to write")
    ap.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="FMI version (default 2)")
    ap.add_argument("--model-identifier")
    ap.add_argument("--step-size", type=float)
    ap.add_argument("-v", "--verbose", action="store_true")
    ns = ap.parse_args(argv)
    print(build_fmu(ns.input, ns.output, ns.fmi, model_identifier=ns.model_identifier,
                    step_size=ns.step_size, verbose=ns.verbose))
    return 0


if __name__ == "__main__":
    sys.exit(main())
