"""Runs on top of the library: the paper's cases, host-like drivers, comparisons with the real MoorDyn,
benchmarks, a batch executor of independent runs and the paper's tables and figures. Nothing in the
library imports it."""
