"""Mutants of the r-test-cases inputs for the fuzz test (``tests/test_fuzz.py``).

A mutant is the text of a MoorDyn input file with one hostile edit: a number replaced by an extreme, a
non-finite, a non-ASCII or a malformed value; a keyword or a reference replaced; a row deleted, repeated
or swapped; the file cut short; raw bytes inserted; a pymoorfem or MoorDyn option added that asks for
absurd work; a curve file named outside the case folder. Everything is drawn from one
``random.Random(seed)``, so a seed names the same mutants on every machine.
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CASES", "SOURCES", "Mutant", "mutants"]

CASES = Path(__file__).resolve().parents[1] / "r-test-cases"

#: the inputs mutated: every r-test case pymoorfem builds, and a few it refuses (their parse paths)
SOURCES = (
    "paper_catenary/catenary.dat",
    "md_case2/moordyn.dat",
    "md_case5/moordyn.dat",
    "md_cable/moordyn.dat",
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat",
    "mdc_lines_OC3Hywind/lines.txt",
    "mdc_polyester/simple.txt",
    "mdc_quasi_static_chain/WD0050_Chain.txt",
    "mdc_example_driver/body.txt",
    "moorpy_cases/case6.dat",
    "wecsim_RM3_v2/lines.txt",
    "md_lineFail/moordyn.dat",
    "mdc_BodiesAndRods/BodiesAndRods.dat",
)

_NUMBER = re.compile(r"^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$")
_HOSTILE_NUMBERS = ("0", "-0", "-1", "1e300", "-1e300", "1e-300", "1e308", "nan", "inf", "-inf", "1e400",
                    "\u0667\u0669\u0666.\u0667", "\uff11\u0660\u0660", "1_000", "1.0D9", "0x10", "1e9",
                    "123456789012", "2.5", "abc", "-", "1e-12", "3e15", "-200000")
_HOSTILE_WORDS = ("Fixed", "Coupled", "Free", "Body1", "Body9", "Vessel", "Point99", "R1A", "0", "-", "xyz",
                  "Turbine1", "../outside.txt", "/etc/hostname", "FairTen99", "L1N999PX", "\u00e9t\u00e9")
_OPTIONS = ("1e-12 pmf_dt", "50 pmf_order", "0 dtM", "1e9 TmaxIC", "-1 WtrDpth", "100000 pmf_elements_per_segment",
            "1e-30 pmf_newton_tol", "1 pmf_newton_maxit", "0 g", "1e300 rho", "1e-9 dtOut", "3 WriteUnits",
            "1e12 kBot", "0 TmaxIC", "1 pmf_rho_inf", "svk pmf_material", "12 pmf_order", "1e-6 pmf_dt")
_OUTSIDE = ("/etc/hostname", "../../outside_curve.txt", "../" * 12 + "etc/hostname")


@dataclass(frozen=True)
class Mutant:
    """One mutated input: which source, which edit (``operator``: what was done), and the text."""

    source: str
    operator: str
    text: str


def _numeric_spots(lines: list[str]) -> list[tuple[int, int]]:
    spots = []
    for i, line in enumerate(lines):
        for j, tok in enumerate(line.split()):
            if _NUMBER.match(tok):
                spots.append((i, j))
    return spots


def _word_spots(lines: list[str]) -> list[tuple[int, int]]:
    spots = []
    for i, line in enumerate(lines):
        if "---" in line:
            continue
        for j, tok in enumerate(line.split()):
            if not _NUMBER.match(tok):
                spots.append((i, j))
    return spots


def _replace_token(lines: list[str], spot: tuple[int, int], new: str) -> list[str]:
    i, j = spot
    toks = lines[i].split()
    toks[j] = new
    return lines[:i] + [" ".join(toks)] + lines[i + 1:]


def _section_end(lines: list[str], keyword: str) -> int | None:
    """The index of the '---' line after the first section header holding ``keyword``."""
    start = next((i for i, ln in enumerate(lines) if "---" in ln and keyword in ln.upper()), None)
    if start is None:
        return None
    return next((i for i in range(start + 1, len(lines)) if "---" in lines[i]), None)


def _mutate(rng: random.Random, text: str) -> tuple[str, str]:
    lines = text.splitlines()
    op = rng.choice(("number", "number", "number", "scale", "word", "delete", "repeat", "swap", "truncate",
                     "bytes", "option", "option", "segments", "outside"))
    if op in ("number", "scale", "segments"):
        spots = _numeric_spots(lines)
        if op == "segments":
            row = next((i for i, ln in enumerate(lines) if "LINES" in ln.upper() and "---" in ln), None)
            spots = [s for s in spots if row is not None and s[0] > row + 2] or spots
        i, j = rng.choice(spots)
        old = lines[i].split()[j]
        if op == "number":
            new = rng.choice(_HOSTILE_NUMBERS)
        elif op == "scale":
            new = repr(float(old) * rng.choice((1e3, 1e-3, -1.0, 1e6)))
        else:
            new = str(rng.choice((10**7, 10**9, 2**31, 20000, 300)))
        return "\n".join(_replace_token(lines, (i, j), new)), f"{op} {old!r}->{new!r} at line {i + 1}"
    if op in ("word", "outside"):
        spots = _word_spots(lines)
        i, j = rng.choice(spots)
        new = rng.choice(_OUTSIDE if op == "outside" else _HOSTILE_WORDS)
        return "\n".join(_replace_token(lines, (i, j), new)), f"{op} {lines[i].split()[j]!r}->{new!r} at line {i + 1}"
    if op == "delete":
        i = rng.randrange(len(lines))
        return "\n".join(lines[:i] + lines[i + 1:]), f"delete line {i + 1}"
    if op == "repeat":
        i = rng.randrange(len(lines))
        return "\n".join(lines[:i + 1] + lines[i:]), f"repeat line {i + 1}"
    if op == "swap":
        i, k = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[k] = lines[k], lines[i]
        return "\n".join(lines), f"swap lines {i + 1} and {k + 1}"
    if op == "truncate":
        cut = rng.randrange(len(text))
        return text[:cut], f"truncate at {cut}"
    if op == "bytes":
        cut = rng.randrange(len(text))
        junk = "".join(chr(rng.choice((0, 7, 0xFFFD, 0x2028, 0x85, 0xA0, 0x1F600, rng.randrange(32, 127))))
                       for _ in range(rng.randrange(1, 6)))
        return text[:cut] + junk + text[cut:], f"bytes {junk!r} at {cut}"
    end = _section_end(lines, "OPTIONS")
    opt = rng.choice(_OPTIONS)
    if end is None:
        return text, "option (no OPTIONS section)"
    return "\n".join(lines[:end] + [opt] + lines[end:]), f"option {opt!r}"


def mutants(seed: int, count: int, sources=SOURCES) -> list[Mutant]:
    """``count`` mutants drawn with ``random.Random(seed)`` from the ``sources`` (paths under
    r-test-cases); a mutant may hold two edits (one in five)."""
    rng = random.Random(seed)
    texts = {s: (CASES / s).read_text(encoding="utf-8", errors="replace") for s in sources}
    out = []
    for _ in range(count):
        source = rng.choice(sources)
        text, op = _mutate(rng, texts[source])
        if rng.random() < 0.2:
            text, op2 = _mutate(rng, text)
            op = f"{op}; {op2}"
        out.append(Mutant(source, op, text))
    return out
