"""The C-facing edges over :mod:`pymoorfem.moordyn`: MoorDyn's C ABI (``libmoordyn.so.2``) and the FMI
co-simulation FMUs, with their builders."""
