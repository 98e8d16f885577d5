"""The FMUs and the `timbertruck` command that the wheel carries.

A wheel of a platform (`pip install timbertruck-VERSION-py3-none-PLATFORM.whl`) has them in
this package's `_bundle` folder, laid out as in the release archive: the command, and beside it
`TimberTruck.fmu` and `Bridge.fmu` (FMI 2.0) and `fmi3/` with the same two as FMI 3.0. A source
install (`pip install -e ./python`, as the developers' venv has it) has no bundle: there the
studies take --fmu, --bridge-fmu and --master, which `cargo xtask` passes.

    >>> import timbertruck
    >>> timbertruck.fmu_path("TimberTruck")          # FMI 2.0, Co-Simulation and Model Exchange
    >>> timbertruck.fmu_path("Bridge", fmi=3)        # FMI 3.0
"""

import os
import pathlib
import sys

BUNDLE = pathlib.Path(__file__).resolve().parent / "_bundle"
MODELS = ("TimberTruck", "Bridge")
COMMAND = "timbertruck.exe" if sys.platform == "win32" else "timbertruck"


class NotBundled(FileNotFoundError):
    """This install of the package carries no FMUs or command (a source install)."""


def _missing(what: str) -> NotBundled:
    return NotBundled(
        f"{what} is not bundled with this install of timbertruck ({BUNDLE} does not exist): "
        f"install a platform wheel of a release, or build it from the repository "
        f"(`cargo xtask fmu`, `cargo xtask cli`) and pass its path"
    )


def fmu_path(name: str = "TimberTruck", fmi: int = 2) -> pathlib.Path:
    """The path of a bundled FMU: `name` "TimberTruck" (the truck) or "Bridge" (the beam, or a
    bridge given by its modes), `fmi` 2 (FMI 2.0) or 3 (FMI 3.0). Each archive has Co-Simulation
    and Model Exchange and the binaries of the wheel's platform and of the other (x86_64 Linux
    and Windows)."""
    if name.endswith(".fmu"):
        name = name[:-4]
    if name not in MODELS:
        raise ValueError(f"fmu_path: {name!r} is not one of {', '.join(MODELS)}")
    if fmi not in (2, 3):
        raise ValueError(f"fmu_path: fmi={fmi!r}: 2 (FMI 2.0) or 3 (FMI 3.0)")
    path = BUNDLE / (f"{name}.fmu" if fmi == 2 else f"fmi3/{name}.fmu")
    if not path.is_file():
        raise _missing(f"{name}.fmu (FMI {fmi}.0)")
    return path


def command_path() -> pathlib.Path:
    """The bundled `timbertruck` command: the native co-simulation master and the study."""
    path = BUNDLE / COMMAND
    if not path.is_file():
        raise _missing("the timbertruck command")
    return path


def default(getter, *args):
    """A bundled file's path as text, or None without a bundle (then the option is required)."""
    try:
        return os.fspath(getter(*args))
    except NotBundled:
        return None
