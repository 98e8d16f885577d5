"""The wheel's tag. Built from the source tree, the package is a pure wheel (py3-none-any)
without FMUs or command: its studies then take --fmu, --bridge-fmu and --master. `cargo xtask
dist` adds the bundle (timbertruck/_bundle: the command and the four FMUs) to a copy of this
folder and sets TIMBERTRUCK_WHEEL_PLATFORM (manylinux2014_x86_64, win_amd64): then it is a
platform wheel, py3-none-PLATFORM, installed into platlib. Any Python 3 may use it: the binaries
are a program and FMUs, not Python extension modules, so the wheel names no Python ABI."""

import os

from setuptools import Distribution, setup
from setuptools.command.bdist_wheel import bdist_wheel

PLATFORM = os.environ.get("TIMBERTRUCK_WHEEL_PLATFORM")


class BundleDistribution(Distribution):
    def has_ext_modules(self):
        # Binaries inside: not a pure wheel (Root-Is-Purelib: false, files in platlib).
        return bool(PLATFORM)


class PlatformWheel(bdist_wheel):
    def get_tag(self):
        if PLATFORM:
            return "py3", "none", PLATFORM
        return super().get_tag()


setup(distclass=BundleDistribution, cmdclass={"bdist_wheel": PlatformWheel})
