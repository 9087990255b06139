"""The OPTIONS rows of one file → :class:`~pymoorfem.io.options.Options`, with MoorDyn's warnings and ours.

Each row's name is looked up in :data:`~pymoorfem.io.options.OPTIONS` (unknown names warn and are kept
in ``Options.unknown``, as MoorDyn does) and its value converted and range-checked (an
:class:`~pymoorfem.errors.InputError` names file, line and option). Then, once per file:

* a MoorDyn-F spelling or option warns that MoorDyn-C does not read it, and makes the file a MoorDyn-F
  file (so do MoorDyn-F-only sections, told by the caller);
* in a MoorDyn-F file, a MoorDyn-C-only spelling warns that MoorDyn-F ignores it, and each of g, rho and
  WtrDpth the file does not set is noted: MoorDyn-F takes it from its host, pymoorfem uses MoorDyn-C's
  default;
* each setting of a NOT_HONOURED option whose value pymoorfem does not already match is noted.

Every note is logged once as a warning naming file:line and kept in ``Options.not_honoured``.
"""
from __future__ import annotations

import logging
import types
from typing import Iterable, Mapping

from pymoorfem.io.lexer import ascii_lower
from pymoorfem.io.options import (
    MOORDYN_F_NAMES, Dialect, OptionNote, Options, OptionSpec, OptionValue, Support, UnknownOption, lookup,
    parse_option_value, spec_by_name,
)

__all__ = ["read_options"]

_log = logging.getLogger(__name__)

#: what MoorDyn-F's host calls the quantities it hands to MoorDyn-F when the file does not set them
_HOST_NAMES = {"g": "Gravity", "rho": "rhoW (driver) or WtrDens (OpenFAST)", "WtrDpth": "WtrDpth"}


def _dialect_warnings(spec: OptionSpec, typed: str, path, line: int) -> bool:
    """Warn about a MoorDyn-F name; True when the row is MoorDyn-F's."""
    if spec.dialect is Dialect.MOORDYN_F:
        _log.warning("%s:%d: option %r is MoorDyn-F only (MoorDyn-C ignores it)", path, line, typed)
        return True
    if ascii_lower(typed) in spec.f_aliases:
        _log.warning("%s:%d: %r is MoorDyn-F's name of %s; MoorDyn-C does not recognise it and keeps its "
                     "default %s %s, so MoorDyn-C and MoorDyn-F read different systems from this file; "
                     "pymoorfem reads it as MoorDyn-F does", path, line, typed, spec.name, spec.default, spec.unit)
        return True
    return False


def _not_honoured(given: Mapping[str, OptionValue], path: str) -> list[OptionNote]:
    notes = []
    for ov in given.values():
        spec = ov.spec
        if spec.support is Support.NOT_HONOURED and not (spec.agrees is not None and spec.agrees(ov.value)):
            notes.append(OptionNote(spec.name, path, ov.line, ov.text, spec.note))
    return notes


def _moordyn_c_names_in_f_file(given: Mapping[str, OptionValue], path) -> None:
    for ov in given.values():
        typed = ascii_lower(ov.name_as_typed)
        if ov.spec.dialect is Dialect.MOORDYN and typed not in MOORDYN_F_NAMES:
            f_names = sorted(a for a in ov.spec.aliases if a in MOORDYN_F_NAMES)
            hint = f" (MoorDyn-F's name: {', '.join(f_names)})" if f_names else ""
            _log.warning("%s:%d: this is a MoorDyn-F file, but MoorDyn-F does not read option %r%s and ignores "
                         "it; pymoorfem reads it as MoorDyn-C does", path, ov.line, ov.name_as_typed, hint)


def _host_defaults(given: Mapping[str, OptionValue], path: str) -> list[OptionNote]:
    notes = []
    for name, host in _HOST_NAMES.items():
        if name not in given:
            spec = spec_by_name(name)
            default = "the deepest point" if name == "WtrDpth" else f"{spec.default} {spec.unit}"
            notes.append(OptionNote(name, path, None, "", f"MoorDyn-F takes {name} from its host ({host}) when "
                                    f"the file does not set it; pymoorfem uses MoorDyn-C's default, {default}; "
                                    f"set {name} in OPTIONS to make the file mean one system"))
    return notes


def read_options(entries: Iterable[tuple[int, str, str]], path, moordyn_f_file: bool = False) -> Options:
    """The :class:`Options` of a file from its option rows.

    Parameters
    ----------
    entries : iterable of (line, value text, name as typed)
        The option rows in file order.
    path : path-like
        The input file (messages and notes).
    moordyn_f_file : bool
        The file uses MoorDyn-F-only sections; with a MoorDyn-F option name it makes the file a MoorDyn-F
        file, whose unset g, rho and WtrDpth come from its host.

    Raises
    ------
    InputError
        A value that is not of its option's type or is out of range.
    """
    given: dict[str, OptionValue] = {}
    unknown: list[UnknownOption] = []
    for line, value_text, name in entries:
        spec = lookup(name)
        if spec is None:
            _log.warning("%s:%d: unrecognized option %r (ignored, as MoorDyn does)", path, line, name)
            unknown.append(UnknownOption(name, value_text, line))
            continue
        moordyn_f_file |= _dialect_warnings(spec, name, path, line)
        value = parse_option_value(spec, value_text, path, line)
        if spec.name in given:
            _log.warning("%s:%d: option %s set again (line %d); the later value %r is used", path, line,
                         spec.name, given[spec.name].line, value_text)
        given[spec.name] = OptionValue(spec, value, value_text, name, line)
    notes = _not_honoured(given, str(path))
    if moordyn_f_file:
        _moordyn_c_names_in_f_file(given, path)
        notes += _host_defaults(given, str(path))
    for note in notes:
        _log.warning("%s", note)
    return Options(types.MappingProxyType(given), tuple(unknown), tuple(notes))
