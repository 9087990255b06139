"""The C sources of the compiled kernels and their digest (read by ``build.py`` at install and by the
package at import, to recognise a build older than its sources)."""
import hashlib
import os

HERE = os.path.dirname(os.path.abspath(__file__))
#: in dependency order
HEADERS = ["inline.h", "vec3.h", "materials.h", "syrope.h", "viscoelastic.h", "loads.h", "viv.h", "surface.h",
           "cable.h", "kinematics.h", "bending_law.h", "bending.h", "banded.h", "dense.h", "rigid.h", "border.h",
           "step.h", "coupled_step.h"]
SOURCES = ["materials.c", "syrope.c", "viscoelastic.c", "loads.c", "viv.c", "surface.c", "cable.c", "bending_law.c",
           "bending.c", "banded.c", "dense.c", "rigid.c", "border.c", "step.c",
           "coupled_step.c"]


def source_digest(folder: str = HERE) -> str | None:
    """SHA-256 of the C sources and headers in ``folder``, or None when they are not there."""
    h = hashlib.sha256()
    for name in HEADERS + SOURCES:
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            return None
        with open(path, "rb") as f:
            h.update(name.encode() + b"\0" + f.read() + b"\0")
    return h.hexdigest()
