"""Builds the compiled kernels ``pymoorfem._kernels`` with cffi's out-of-line API mode.

Run by ``pip install`` through setuptools (``setup.py``: ``cffi_modules``), once, so that no compiler runs
when pymoorfem is imported. The C sources beside this file are compiled as ONE translation unit (the
module's source includes each ``.c`` file), which lets the compiler inline the quadrature-point functions
of ``loads.c`` and ``materials.c`` into the assembly of ``cable.c``. What Python sees of each header is the
part between the ``>>> python`` and ``<<< python`` markers (plain declarations that cffi parses); cffi
compiles those declarations against the headers, so a prototype or a struct that drifts from its header
does not build.

Flags: ``-O3`` without ``-ffast-math``: the results are IEEE (``isfinite`` checks hold, and round-off is that
of the expressions as written: ``-ffp-contract=off`` so that no target fuses a multiply and an add).
``-fno-math-errno`` only spares ``sqrt`` its errno branch (no value changes); ``-fvisibility=hidden`` and
``-fno-semantic-interposition`` let the compiler inline and call the kernels directly inside the shared
object (only the module's init function is exported). ``-O3`` rather than ``-O2``: the element matrix of a
quadrature point is three times faster to assemble (measured on the OC4 system).
"""
import importlib.util
import os
import re

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("_kernel_sources", os.path.join(HERE, "sources.py"))
sources = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sources)
HEADERS, SOURCES = sources.HEADERS, sources.SOURCES
_PYTHON_PART = re.compile(r"/\* >>> python \*/(.*?)/\* <<< python \*/", re.S)


def declarations() -> str:
    """The declarations Python sees: the marked part of every header."""
    parts = []
    for name in HEADERS:
        with open(os.path.join(HERE, name), encoding="utf-8") as f:
            parts += _PYTHON_PART.findall(f.read())
    return "\n".join(parts) + "\nconst char *kernels_source_digest(void);\n"


ffibuilder = FFI()
ffibuilder.cdef(declarations())
ffibuilder.set_source(
    "pymoorfem._kernels",
    "\n".join(f'#include "{name}"' for name in SOURCES)
    + f'\nconst char *kernels_source_digest(void) {{ return "{sources.source_digest(HERE)}"; }}\n',
    include_dirs=[HERE],
    depends=[os.path.join(HERE, name) for name in HEADERS + SOURCES],
    extra_compile_args=["-O3", "-ffp-contract=off", "-fno-math-errno", "-fvisibility=hidden",
                        "-fno-semantic-interposition", "-std=c99", "-Wall", "-Wno-unused-function"],
)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
