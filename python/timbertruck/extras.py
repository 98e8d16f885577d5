"""The package's optional parts (pip extras) and what a command says when one is missing.

`pip install timbertruck` brings what every command needs (numpy, fmpy); the figures need
`plots` (matplotlib), a Dask cluster needs `dask`, the modes of an OpenSees model need
`opensees`; `all` is all three."""

import importlib
import importlib.util
import sys

# extra -> what it installs (the names of pyproject.toml's optional dependencies)
EXTRAS = {"plots": ("matplotlib",), "dask": ("dask", "distributed"), "opensees": ("openseespy",)}


class MissingExtra(ImportError):
    """An optional dependency is not installed; the message names the extra that brings it."""


def message(module: str, extra: str, what: str) -> str:
    return f'{what} need {module}, which the \'{extra}\' extra installs: pip install "timbertruck[{extra}]" (or "timbertruck[all]")'


def require(module: str, extra: str, what: str, exit_code=None):
    """Imports `module`, or fails with a message that names the extra: raises MissingExtra, or,
    with `exit_code`, prints the message and exits with that code (the commands' way)."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        text = message(module, extra, what)
        if exit_code is None:
            raise MissingExtra(text) from e
        print(f"error: {text}", file=sys.stderr)
        sys.exit(exit_code)


def installed(module: str, extra: str, what: str):
    """Fails as `require` does (MissingExtra) if `module` is not installed, without importing it:
    matplotlib's import takes 0.2-0.6 s, which a serial Monte Carlo then does on the idle core
    beside its cases."""
    try:
        found = importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        found = False
    if not found:
        raise MissingExtra(message(module, extra, what))
