"""The Linux binaries we ship load on old systems: every linux64 binary in both FMUs, and the
co-simulation master the bridge study and the Monte Carlo run (and ship to Dask workers), asks
for glibc symbol versions up to 2.17 (manylinux2014: RHEL/CentOS 7 and newer) and needs no
library beyond glibc's own and libgcc_s — read from the ELF files as auditwheel reads a wheel."""

import os
import re
import subprocess
import tempfile
import zipfile

import pytest

MAX_GLIBC = (2, 17)
ALLOWED = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2", "librt.so.1",
           "ld-linux-x86-64.so.2"}


def elf_requirements(path):
    """(NEEDED libraries, versions of each library the binary asks for), from readelf."""
    dyn = subprocess.run(["readelf", "-d", "-W", path], capture_output=True, text=True, check=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dyn))
    ver = subprocess.run(["readelf", "-V", "-W", path], capture_output=True, text=True, check=True).stdout
    versions = {}
    lib = None
    for line in ver.splitlines():
        m = re.search(r"File: (\S+)\s+Cnt:", line)
        if m:
            lib = m.group(1)
            continue
        m = re.search(r"Name: (\S+)\s+Flags:", line)
        if m and lib:
            versions.setdefault(lib, set()).add(m.group(1))
    return needed, versions


def glibc_version(tag):
    m = re.fullmatch(r"GLIBC_(\d+)\.(\d+)(?:\.(\d+))?", tag)
    return tuple(int(x) for x in m.groups() if x is not None) if m else None


def problems(path):
    needed, versions = elf_requirements(path)
    out = [f"needs {lib}" for lib in sorted(needed - ALLOWED)]
    for lib, tags in versions.items():
        for tag in tags:
            v = glibc_version(tag)
            if tag.startswith("GLIBC_") and v is not None and v[:2] > MAX_GLIBC:
                out.append(f"{tag} from {lib}")
            if tag.startswith(("GLIBCXX_", "CXXABI_")):
                out.append(f"{tag} from {lib} (C++ runtime)")
    return out


def fmu_binaries(fmu):
    d = tempfile.mkdtemp(prefix="tt-elf-")
    with zipfile.ZipFile(fmu) as z:
        names = [n for n in z.namelist() if n.startswith("binaries/linux64/") and n.endswith(".so")]
        for n in names:
            z.extract(n, d)
    return [os.path.join(d, n) for n in names]


def shipped(fmu_path, our_bridge_fmu):
    files = fmu_binaries(fmu_path) + fmu_binaries(our_bridge_fmu)
    master = os.environ.get("TIMBERTRUCK_MASTER")
    if master:
        files.append(master)
    return files


def test_every_shipped_linux_binary_loads_with_glibc_2_17(fmu_path, our_bridge_fmu):
    files = shipped(fmu_path, our_bridge_fmu)
    assert len(files) >= 2, files
    found = {f: problems(f) for f in files}
    bad = {f: p for f, p in found.items() if p}
    assert not bad, f"binaries that do not load on glibc 2.17: {bad}"
    if not os.environ.get("TIMBERTRUCK_MASTER"):
        pytest.skip("TIMBERTRUCK_MASTER not set (cargo xtask test sets it): the master binary was not checked")


def test_the_check_sees_a_binary_linked_on_this_machine():
    # `cargo xtask` itself is linked the ordinary way, against this machine's glibc (2.36 on
    # Debian 12): the check must name what it needs, or it could pass anything.
    import pathlib
    target = pathlib.Path(__file__).resolve().parents[2] / "target"
    exe = next((p for p in (target / "debug" / "xtask", target / "release" / "xtask") if p.is_file()), None)
    if exe is None:
        pytest.skip(f"xtask is not built under {target} (cargo xtask builds it)")
    found = problems(str(exe))
    assert any(p.startswith("GLIBC_2.") for p in found), found
