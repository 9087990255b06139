"""The pieces of :mod:`pymoorfem.moordyn`, the ``moordyn`` PyPI module's names over pymoorfem's system:
:mod:`~pymoorfem.facade.core` (constants, the error type, handles, the error guards) and
:mod:`~pymoorfem.facade.objects` (the per-object getters of MoorDyn's Line.h, Point.h and Body.h).
Scripts import :mod:`pymoorfem.moordyn`, which holds the system functions and re-exports these."""
