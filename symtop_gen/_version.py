"""The version of symtop-gen: the one place it is written.

pyproject.toml reads it (setuptools' dynamic version, without importing the package), and
``symtop_gen.__version__`` and ``symtop --version`` import it (this module imports nothing).
"""
__version__ = "0.1.0"
