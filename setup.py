"""Only what pyproject.toml cannot say: the compiled kernels, built by cffi at install
(pymoorfem/kernels/build.py). Everything else is in pyproject.toml."""
from setuptools import setup

setup(cffi_modules=["pymoorfem/kernels/build.py:ffibuilder"])
