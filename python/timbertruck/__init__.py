"""Studies with the TimberTruck FMU: the vehicle–bridge helpers (`vbi`), the bridge study
(`bridge_study`), the Monte Carlo on Dask (`montecarlo`) and the study's plots (`plots`).

The physics lives in the FMUs and the `timbertruck` command (Rust); this package sets up
cases, runs them through those and writes tables, reports and figures.
"""

from timbertruck._version import __version__
from timbertruck.bundle import command_path, fmu_path

__all__ = ["__version__", "fmu_path", "command_path"]
