"""Reading MoorDyn input files into :class:`~pymoorfem.io.model.Model` and writing MoorDyn's output files."""
from .moordyn_input import read, read_text

__all__ = ["read", "read_text"]
