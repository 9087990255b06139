"""MoorDyn input files for the system tests, built from the rows of their sections.

:func:`moordyn_deck` writes the sections in MoorDyn's order, each with its dashed title and its two header
rows, then the rows given; a section given as ``None`` is left out of the file (``""``: the section with no
rows). MoorDyn (the ``moordyn`` package) reads these files as pymoorfem does.
"""
from pathlib import Path

__all__ = ["SECTIONS", "moordyn_deck"]

#: section keyword -> (title line, column names, units), in MoorDyn's order
SECTIONS = {
    "line_types": ("---------------------- LINE TYPES -----------------------------------",
                   "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
                   "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)"),
    "rod_types": ("---------------------- ROD TYPES ------------------------------------",
                  "TypeName Diam Mass/m Cd Ca CdEnd CaEnd",
                  "(name) (m) (kg/m) (-) (-) (-) (-)"),
    "bodies": ("---------------------- BODIES ---------------------------------------",
               "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca",
               "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)"),
    "rods": ("---------------------- RODS -----------------------------------------",
             "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs",
             "(#) (name) (#/key) (m) (m) (m) (m) (m) (m) (-) (-)"),
    "points": ("---------------------- POINTS ---------------------------------------",
               "ID Attachment X Y Z Mass Volume CdA Ca",
               "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)"),
    "lines": ("---------------------- LINES ----------------------------------------",
              "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
              "(#) (name) (#) (#) (m) (-) (-)"),
    "options": ("---------------------- OPTIONS --------------------------------------",),
}


def moordyn_deck(path, title: str = "test", *, line_types: str | None = "", rod_types: str | None = "",
                 bodies: str | None = "", rods: str | None = "", points: str | None = "", lines: str | None = "",
                 options: str | None = "") -> Path:
    """Write a MoorDyn input file to ``path`` (returned as a Path): ``title`` on its first line, then each
    section with these rows (lines of text; ``None`` leaves the section out), then MoorDyn's closing line."""
    rows = dict(line_types=line_types, rod_types=rod_types, bodies=bodies, rods=rods, points=points, lines=lines,
                options=options)
    text = [title]
    for name, header in SECTIONS.items():
        if rows[name] is not None:
            text += [*header, rows[name]]
    text.append("--------------------- need this line --------------------------------\n")
    path = Path(path)
    path.write_text("\n".join(text))
    return path
