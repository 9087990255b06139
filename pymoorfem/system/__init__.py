"""MoorDyn's nouns as one implicit problem: building a system from a Model, its unknowns (DofMap), the
one compiled generalised-α step, the life cycle and getters, output recording, and the single line."""
from .system import System, SystemBody, SystemLine, SystemPoint

__all__ = ["System", "SystemLine", "SystemPoint", "SystemBody"]
