"""Build ``libmoordyn.so.2``: MoorDyn's C ABI, embedded-Python edition (cffi embedding).

The public entry point is :func:`build_capi` (the CLI's ``pymoorfem build-capi --out DIR`` calls it)::

    from pymoorfem.abi.capi_build import build_capi
    lib = build_capi("dist/capi")      # -> dist/capi/lib/libmoordyn.so.2

It writes::

    DIR/lib/libmoordyn.so.2     SONAME libmoordyn.so.2, exports MoorDyn's C functions
    DIR/lib/libmoordyn.so       symlink -> libmoordyn.so.2 (for ``-lmoordyn``)
    DIR/include/*.h             MoorDyn2.h, MoorDyn.h, MoorDynAPI.h, Line.h, Point.h, Body.h,
                                Rod.h, Waves.h, Seafloor.h, Config.h (MoorDyn's public C headers)
                                and pymoorfem_ext.h (PMF_GetCoupledStiffness, ...: our extensions)

How the library is put together
-------------------------------
* The headers in ``capi/include`` are the single source of truth: :func:`parse_prototypes` reads
  every ``DECLDIR`` prototype from them.  For each one the build declares a cffi
  ``extern "Python"`` callback ``_pymd_<name>`` with the same signature and writes the exported C
  function by hand: it calls ``emb_ensure()`` (``capi/embed_common.c``: version guard, interpreter
  discovery, ``Py_InitializeFromConfig``) and returns ``MOORDYN_UNHANDLED_ERROR`` / ``NULL`` /
  ``-1.0`` / nothing when the embedded Python is unusable, else forwards to the callback.  The C
  file includes the headers, so the compiler checks every export against its prototype.
* ``WaveNumber`` is the only export written in plain C (``capi/wave_number.c``, included at the end
  of the generated source; it needs no model).
* The embedded init code imports :mod:`pymoorfem.abi.capi` and calls :func:`pymoorfem.abi.capi.bind`, which
  attaches a Python implementation to every callback (and fails loudly if one is missing).
  Before that import, the entries of ``$PYMOORFEM_CAPI_PATH`` (``os.pathsep``-separated) are put in
  front of ``sys.path``; if ``pymoorfem`` still cannot be imported, the source tree the library was
  built from is appended as a fallback.
* The C code is emitted with ``ffi.emit_c_code`` and compiled with the C compiler directly (``$CC``,
  default ``cc``; no setuptools needed), linked with ``-lpythonX.Y``, ``-Wl,-rpath,<LIBDIR>``,
  ``-Wl,-z,nodelete`` (hosts dlclose us while Python keeps our module) and
  ``-Wl,-soname,libmoordyn.so.2``.
* The interpreter path baked in is ``os.path.abspath(sys.executable)`` of the building Python
  (abspath, not realpath, so a venv's ``bin/python`` symlink keeps the venv).
"""
from __future__ import annotations

import argparse
import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cffi

from pymoorfem.abi.handles import C_TYPE

__all__ = ["build_capi", "compile_embedded", "c_string", "parse_prototypes", "Prototype", "CAPI_SOURCE_DIR",
           "HEADERS", "EXTENSION_MODULE", "SONAME"]


def _capi_source_dir() -> Path:
    """``capi/`` (headers, embed_common.c, examples, fmu/): ``pymoorfem/_capi`` inside the package,
    a symlink to ``../capi`` in the source tree whose files a wheel (package data) holds as copies;
    ``capi/`` next to the package when the link is missing."""
    here = Path(__file__).resolve().parent.parent   # the package folder
    for cand in (here / "_capi", here.parent / "capi"):
        if (cand / "include" / "MoorDyn2.h").is_file():
            return cand.resolve()
    return (here / "_capi").resolve()


#: The ``capi/`` directory (headers, embed_common.c, examples, fmu/), see :func:`_capi_source_dir`.
CAPI_SOURCE_DIR = _capi_source_dir()
#: MoorDyn's public C headers, in the order they are searched for prototypes, and our extension header
#: (``PMF_`` functions: the coupled stiffness, damping and mass).
HEADERS = ("Config.h", "MoorDynAPI.h", "Waves.h", "Seafloor.h", "Line.h", "Point.h", "Rod.h", "Body.h",
           "MoorDyn2.h", "MoorDyn.h", "pymoorfem_ext.h")
#: Name of the cffi module living inside the library (unique per embedded product).
EXTENSION_MODULE = "_moordyn_embed"
SONAME = "libmoordyn.so.2"
#: Exports implemented in C, not forwarded to Python.
PURE_C = frozenset({"WaveNumber"})
#: Handle types returned by value (the C layer returns NULL when Python is unusable).
HANDLE_TYPES = tuple(C_TYPE.values())


@dataclass(frozen=True)
class Prototype:
    """One exported C function as declared in a header."""

    ret: str          # return type, e.g. "int", "MoorDynLine", "void", "double"
    name: str         # C name, e.g. "MoorDyn_Step"
    params: str       # parameter list as written, "void" when empty
    args: tuple       # parameter names, in order
    header: str       # header file it was read from

    def declaration(self, name: str | None = None, storage: str = "") -> str:
        return f"{storage}{self.ret} {name or self.name}({self.params})"


_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_PROTO = re.compile(r"^(?P<ret>[A-Za-z_][\w \t\*]*?)\s+DECLDIR\s+(?P<name>\w+)\s*\((?P<params>[^)]*)\)$", re.S)
_ARGNAME = re.compile(r"(\w+)\s*(?:\[[^\]]*\]\s*)*$")


def parse_prototypes(include_dir: str | os.PathLike | None = None) -> list[Prototype]:
    """Read every ``DECLDIR`` function prototype of MoorDyn's headers in ``include_dir``.

    Header-only inline helpers (``MoorDyn_GetWaveKinCoordinates``, ``MoorDyn_SetWaveKin``) carry no
    ``DECLDIR`` and are therefore not exports.  Raises ``ValueError`` on a prototype it cannot read
    and on duplicates.
    """
    include_dir = Path(include_dir) if include_dir is not None else CAPI_SOURCE_DIR / "include"
    found: dict[str, Prototype] = {}
    for header in HEADERS:
        text = _COMMENT.sub(" ", (include_dir / header).read_text())
        text = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
        text = text.replace('extern "C"', " ")
        for stmt in text.replace("{", ";").replace("}", ";").split(";"):
            stmt = " ".join(stmt.split())
            if "DECLDIR" not in stmt or stmt.startswith("typedef"):
                continue
            m = _PROTO.match(stmt)
            if m is None:
                raise ValueError(f"{header}: cannot read prototype {stmt!r}")
            params = m["params"].strip() or "void"
            args = ()
            if params != "void":
                names = []
                for p in params.split(","):
                    a = _ARGNAME.search(p.strip())
                    if a is None:
                        raise ValueError(f"{header}: cannot find the parameter name in {p!r}")
                    names.append(a.group(1))
                args = tuple(names)
            proto = Prototype(" ".join(m["ret"].split()), m["name"], params, args, header)
            if proto.name in found:
                raise ValueError(f"{header}: {proto.name} declared twice")
            found[proto.name] = proto
    return list(found.values())


def _error_return(proto: Prototype) -> str:
    if proto.ret == "void":
        return "return;"
    if proto.ret == "double":
        return "return -1.0;"
    if proto.ret in HANDLE_TYPES:
        return "return NULL;"
    if proto.name == "externalWaveKinInit":       # returns a count, 0 meaning "nothing"
        return "return 0;"
    return "return MOORDYN_UNHANDLED_ERROR;"


def c_string(s: str) -> str:
    """``s`` as a C string literal."""
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _c_source(protos: list[Prototype], default_python: str) -> str:
    lines = [
        "/* generated by pymoorfem.abi.capi_build: MoorDyn C ABI forwarding to pymoorfem.abi.capi */",
        "#define MoorDyn_EXPORTS 1",
        '#include "MoorDyn.h"',
        '#include "pymoorfem_ext.h"',
        '#define EMB_PRODUCT "pymoorfem libmoordyn"',
        '#define EMB_PYTHON_ENV "PYMOORFEM_PYTHON"',
        f"static const char EMB_DEFAULT_PYTHON[] = {c_string(default_python)};",
        '#include "embed_common.c"',
        "",
        "/* cffi's extern \"Python\" callbacks are static: declare them before use */",
    ]
    py = [p for p in protos if p.name not in PURE_C]
    lines += [p.declaration("_pymd_" + p.name, "static ") + ";" for p in py]
    lines.append("")
    for p in py:
        call = f"_pymd_{p.name}({', '.join(p.args)})"
        body = f"return {call};" if p.ret != "void" else f"{call};"
        lines.append(f"{p.ret} DECLDIR {p.name}({p.params})\n{{\n"
                     f"    if (emb_ensure() != 0)\n        {_error_return(p)}\n    {body}\n}}\n")
    lines.append('#include "wave_number.c"')
    return "\n".join(lines)


def _cdef(protos: list[Prototype]) -> str:
    out = [f"typedef struct __{t}* {t};" for t in HANDLE_TYPES]
    out.append('extern "Python" {')
    out += ["    " + p.declaration("_pymd_" + p.name) + ";" for p in protos if p.name not in PURE_C]
    out.append("}")
    return "\n".join(out)


def _init_code(protos: list[Prototype], source_root: str) -> str:
    sigs = [(p.name, p.ret) for p in protos if p.name not in PURE_C]
    return f"""\
import os, sys
from {EXTENSION_MODULE} import ffi, lib
for _p in reversed([p for p in os.environ.get("PYMOORFEM_CAPI_PATH", "").split(os.pathsep) if p]):
    sys.path.insert(0, _p)
try:
    import pymoorfem.abi.capi as _capi
except ImportError:
    sys.path.append({source_root!r})
    import pymoorfem.abi.capi as _capi
_capi.bind(ffi, {sigs!r})
"""


def _python_link_flags() -> tuple[list[str], list[str]]:
    cfg = sysconfig.get_config_vars()
    if not cfg.get("Py_ENABLE_SHARED"):
        raise RuntimeError(
            "this Python has no shared libpython (Py_ENABLE_SHARED=0); a C host cannot load it. "
            "Use a Python built with --enable-shared (pyenv: PYTHON_CONFIGURE_OPTS=--enable-shared).")
    libdir = cfg["LIBDIR"]
    pylib = f"python{cfg['VERSION']}{getattr(sys, 'abiflags', '')}"
    includes = [f"-I{sysconfig.get_path('include')}"]
    plat = sysconfig.get_path("platinclude")
    if plat and plat != sysconfig.get_path("include"):
        includes.append(f"-I{plat}")
    link = [f"-L{libdir}", f"-l{pylib}", f"-Wl,-rpath,{libdir}"]
    return includes, link


def compile_embedded(ffi, module: str, output: Path, include_dirs, *, soname: str | None = None,
                     cc: str | None = None, verbose: bool = False, keep_c: Path | None = None) -> Path:
    """Emit the C code of the embedding ``ffi`` (module ``module``) and compile it into ``output``.

    The flags are those of ``embedding.md`` §1.2: ``-fvisibility=hidden`` (only ``DECLDIR`` exports
    leave), libpython with its rpath, ``-Wl,-z,nodelete`` (hosts dlclose us while Python keeps our
    module), ``-Wl,-z,defs``, and the SONAME when given.  ``output`` is replaced atomically (a
    process may have the old file mapped); ``keep_c`` receives a copy of the C file.
    """
    includes, link = _python_link_flags()
    compiler = (cc or os.environ.get("CC") or "cc").split()
    output.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pymoorfem-embed-") as tmp:
        c_file = Path(tmp) / f"{module}.c"
        with contextlib.redirect_stdout(io.StringIO()):   # cffi prints "generating ..."
            ffi.emit_c_code(str(c_file))
        built = Path(tmp) / output.name
        cmd = [*compiler, "-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-Wall", "-Wno-unused-function",
               *includes, *(f"-I{d}" for d in include_dirs), str(c_file), "-o", str(built), *link,
               "-ldl", "-lpthread", "-lm", "-Wl,-z,nodelete", "-Wl,-z,defs"]
        if soname:
            cmd.append(f"-Wl,-soname,{soname}")
        if verbose:
            print(" ".join(cmd), file=sys.stderr)
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"compiling {output.name} failed ({' '.join(cmd)}):\n{proc.stderr}")
        if keep_c is not None:
            keep_c.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(c_file, keep_c)
        staged = output.with_name(output.name + ".tmp")
        shutil.copy2(built, staged)
        os.replace(staged, output)
    return output


def build_capi(out_dir: str | os.PathLike, *, python: str | None = None, cc: str | None = None,
               source_dir: str | os.PathLike | None = None, keep_c: bool = False,
               verbose: bool = False) -> Path:
    """Build ``libmoordyn.so.2`` and install it with MoorDyn's headers under ``out_dir``.

    Parameters
    ----------
    out_dir : path
        Output directory; ``lib/`` and ``include/`` are created in it.
    python : str, optional
        Interpreter baked in as the default for the embedded Python (``PYMOORFEM_PYTHON`` still
        overrides it at run time).  Default: ``os.path.abspath(sys.executable)``.
    cc : str, optional
        C compiler; default ``$CC`` or ``cc``.
    source_dir : path, optional
        The ``capi/`` directory holding ``include/`` and ``embed_common.c``.
    keep_c : bool
        Also write the generated C file to ``out_dir/src/_moordyn_embed.c``.
    verbose : bool
        Echo the compiler command line.

    Returns
    -------
    pathlib.Path
        The path of ``out_dir/lib/libmoordyn.so.2``.
    """
    if not sys.platform.startswith("linux"):
        raise RuntimeError("build_capi currently targets Linux (ELF shared object)")
    src = Path(source_dir) if source_dir is not None else CAPI_SOURCE_DIR
    include_dir = src / "include"
    out = Path(out_dir).resolve()
    protos = parse_prototypes(include_dir)
    default_python = python if python is not None else os.path.abspath(sys.executable)

    ffi = cffi.FFI()
    ffi.embedding_api("")
    ffi.cdef(_cdef(protos))
    ffi.set_source(EXTENSION_MODULE, _c_source(protos, default_python))
    ffi.embedding_init_code(_init_code(protos, str(Path(__file__).resolve().parents[2])))

    target = compile_embedded(ffi, EXTENSION_MODULE, out / "lib" / SONAME, (include_dir, src), soname=SONAME,
                              cc=cc, verbose=verbose,
                              keep_c=out / "src" / f"{EXTENSION_MODULE}.c" if keep_c else None)
    (out / "include").mkdir(parents=True, exist_ok=True)
    link_name = out / "lib" / "libmoordyn.so"
    if link_name.is_symlink() or link_name.exists():
        link_name.unlink()
    link_name.symlink_to(SONAME)
    for header in HEADERS:
        shutil.copy2(include_dir / header, out / "include" / header)
    return target


def main(argv: list[str] | None = None) -> int:
    """``python -m pymoorfem.abi.capi_build --out DIR``: build the library (see :func:`build_capi`)."""
    ap = argparse.ArgumentParser(prog="python -m pymoorfem.abi.capi_build", description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output directory (lib/ and include/ are created)")
    ap.add_argument("--python", help="interpreter to bake in (default: this one)")
    ap.add_argument("--keep-c", action="store_true", help="also write the generated C source")
    ap.add_argument("-v", "--verbose", action="store_true")
    ns = ap.parse_args(argv)
    path = build_capi(ns.out, python=ns.python, keep_c=ns.keep_c, verbose=ns.verbose)
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
