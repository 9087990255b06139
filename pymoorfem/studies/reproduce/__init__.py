"""Reproductions of the paper's tables and figures, one module per `pymoorfem reproduce NAME`.

Each module exposes ``run(out=None, quick=False) -> dict``: it computes the figures' data, writes
CSV (and PNG when matplotlib is available) into ``out`` when given, and returns a JSON-ready dict.
"""
