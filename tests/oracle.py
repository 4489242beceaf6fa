"""The tests' oracle lives in the package (the benchmark uses it too)."""
from glcompat.oracle import MesaOracle, agreement  # noqa: F401
