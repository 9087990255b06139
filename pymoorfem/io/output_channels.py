"""The OUTPUTS section of a MoorDyn input file: channel names → :class:`~pymoorfem.io.model.OutputChannel`.

Every token is one channel, matched case-insensitively (ASCII case folding) and printed as typed
(reference §4.6): ``FairTen<n>``/``AnchTen<n>``; ``L<n>N<k><Q>``, ``L<n>NA<Q>``, ``L<n>NB<Q>`` (also
``Line<n>``); ``P<n><Q>`` (``Point``, ``Con``, ``Connect``); ``R<n><Q>``, ``R<n>N<k><Q>``; ``B<n><Q>``.
An object that does not exist, or a node out of range, is an error (as in MoorDyn); an unknown
quantity draws a warning and drops the channel (as in MoorDyn).
"""
from __future__ import annotations

import logging
import re
from dataclasses import dataclass

from pymoorfem.errors import InputError
from pymoorfem.io.lexer import Section, ascii_upper
from pymoorfem.io.model import OutputChannel, OutputObject, OutputQuantity, RodEnd

__all__ = ["ObjectCounts", "read_outputs"]

_log = logging.getLogger(__name__)

_QUANTITY_ALIASES = {q.value: q for q in OutputQuantity}
_QUANTITY_ALIASES.update({"T": OutputQuantity.TEN, "TA": OutputQuantity.TENA, "TB": OutputQuantity.TENB})
_TEN_RE = re.compile(r"(FAIRTEN|ANCHTEN)([0-9]+)")
_LINE_CH_RE = re.compile(r"(?:LINE|L)([0-9]+)(?:N([0-9]+|A|B))?([A-Z]*)")
_POINT_CH_RE = re.compile(r"(?:POINT|CONNECT|CON|P)([0-9]+)([A-Z]*)")
_ROD_CH_RE = re.compile(r"(?:ROD|R)([0-9]+)(?:N([0-9]+|A|B))?([A-Z]*)")
_BODY_CH_RE = re.compile(r"(?:BODY|B)([0-9]+)([A-Z]*)")


@dataclass(frozen=True)
class ObjectCounts:
    """What the OUTPUTS channels may refer to: line id → segments, points, rod id → segments, bodies."""

    lines: dict[int, int]  # line id → segments
    points: int
    rods: dict[int, int]
    bodies: int


def _node_spec(spec: str | None) -> tuple[int | None, RodEnd | None]:
    if spec is None:
        return None, None
    if spec in ("A", "B"):
        return None, RodEnd(spec)
    return int(spec), None


def _output_channel(token: str, line: int, counts: ObjectCounts, path) -> OutputChannel | None:
    t = ascii_upper(token)

    def missing(kind: str, oid: int, have: int) -> InputError:
        return InputError(f"output channel {token!r}: {kind} {oid} does not exist ({have} {kind}s)", path, line,
                          token)

    def unknown_quantity(q: str) -> None:
        _log.warning("%s:%d: output channel %r: unknown quantity %r; channel dropped (as MoorDyn does)",
                     path, line, token, q)

    m = _TEN_RE.fullmatch(t)
    if m:
        lid = int(m.group(2))
        if lid not in counts.lines:
            raise missing("line", lid, len(counts.lines))
        end = RodEnd.B if m.group(1) == "FAIRTEN" else RodEnd.A
        return OutputChannel(token, OutputObject.LINE, lid, None, end, OutputQuantity.TEN, line)
    for regex, kind in ((_LINE_CH_RE, OutputObject.LINE), (_POINT_CH_RE, OutputObject.POINT),
                        (_ROD_CH_RE, OutputObject.ROD), (_BODY_CH_RE, OutputObject.BODY)):
        m = regex.fullmatch(t)
        if not m:
            continue
        oid = int(m.group(1))
        node_text = m.group(2) if kind in (OutputObject.LINE, OutputObject.ROD) else None
        q_text = m.group(m.lastindex)
        node, end = _node_spec(node_text)
        if kind is OutputObject.LINE:
            if oid not in counts.lines:
                raise missing("line", oid, len(counts.lines))
            n_max = counts.lines[oid]
        elif kind is OutputObject.ROD:
            if oid not in counts.rods:
                raise missing("rod", oid, len(counts.rods))
            n_max = counts.rods[oid]
        elif kind is OutputObject.POINT:
            if not 1 <= oid <= counts.points:
                raise missing("point", oid, counts.points)
            n_max = None
        else:
            if not 1 <= oid <= counts.bodies:
                raise missing("body", oid, counts.bodies)
            n_max = None
        quantity = _QUANTITY_ALIASES.get(q_text)
        if kind is OutputObject.LINE and node is None and end is None and quantity in (
                OutputQuantity.TENA, OutputQuantity.TENB):
            end = RodEnd.A if quantity is OutputQuantity.TENA else RodEnd.B
            quantity = OutputQuantity.TEN
        if quantity is None:
            unknown_quantity(q_text)
            return None
        if kind is OutputObject.LINE and node is None and end is None:
            _log.warning("%s:%d: output channel %r: a line channel needs a node (N<k>, NA or NB); dropped",
                         path, line, token)
            return None
        if node is not None and not 0 <= node <= n_max:
            raise InputError(f"output channel {token!r}: node {node} is out of range 0..{n_max}", path, line,
                             token)
        return OutputChannel(token, kind, oid, node, end, quantity, line)
    _log.warning("%s:%d: cannot parse output channel %r; dropped", path, line, token)
    return None


def read_outputs(section: Section | None, counts: ObjectCounts, path) -> tuple[OutputChannel, ...]:
    """The channels of the OUTPUTS section, in file order (unknown quantities dropped with a warning)."""
    if section is None:
        return ()
    channels = []
    for row in section.data_rows(path):
        for token in row.tokens:
            if ascii_upper(token) == "END":
                return tuple(channels)
            channel = _output_channel(token, row.line, counts, path)
            if channel is not None:
                channels.append(channel)
    return tuple(channels)
