import os
import pathlib
import shutil
import tempfile

import pytest
from fmpy import extract, read_model_description

from helpers import Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def master() -> str:
    """The `timbertruck` command (the native master, the study): TIMBERTRUCK_MASTER, set by
    `cargo xtask test`, or the one `cargo xtask cli` built."""
    path = os.environ.get("TIMBERTRUCK_MASTER") or str(ROOT / "target" / "cli" / "x86_64-unknown-linux-gnu" / "command" / "timbertruck")
    if not os.path.isfile(path):
        pytest.skip(f"the timbertruck command ({path}) is not built: run the tests through `cargo xtask test`")
    return path


@pytest.fixture(scope="session")
def fmu_path() -> str:
    path = os.environ.get("TIMBERTRUCK_FMU", str(ROOT / "target" / "fmu" / "TimberTruck.fmu"))
    assert os.path.isfile(path), f"{path} is missing: run `cargo xtask fmu` first"
    return path


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipped(fmu_path):
    d = tempfile.mkdtemp(prefix="timbertruck-")
    extract(fmu_path, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture
def slave(model_description, unzipped):
    made = []

    def make(name="test"):
        s = Slave(model_description, unzipped, name)
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.close()
        except Exception:
            pass


@pytest.fixture(scope="session")
def lib(unzipped):
    import helpers
    return helpers.Lib(os.path.join(unzipped, "binaries", "linux64", "TimberTruck.so"))


@pytest.fixture
def inst(lib, model_description):
    import helpers
    made = []

    def make(**kw):
        i = helpers.Instance(lib, model_description, **kw)
        made.append(i)
        return i

    yield make
    for i in made:
        i.free()


@pytest.fixture(scope="session")
def bridge_fmu(tmp_path_factory) -> str:
    """The bridge FMU fixture (tests/bridge/Bridge.py) built with pythonfmu: its path."""
    import coupling
    return coupling.build_bridge(tmp_path_factory.mktemp("bridge"))


@pytest.fixture(scope="session")
def bridge(bridge_fmu, tmp_path_factory):
    """The bridge fixture: (model description, unzip directory)."""
    return read_model_description(bridge_fmu), extract(bridge_fmu, str(tmp_path_factory.mktemp("bridge-x")))


@pytest.fixture(scope="session")
def our_bridge_fmu(fmu_path) -> str:
    """The project's own Bridge.fmu (src/bridge), written by `cargo xtask fmu` beside the truck."""
    path = os.environ.get("TIMBERTRUCK_BRIDGE_FMU", os.path.join(os.path.dirname(fmu_path), "Bridge.fmu"))
    assert os.path.isfile(path), f"{path} is missing: run `cargo xtask fmu` first"
    return path


@pytest.fixture(scope="session")
def our_bridge(our_bridge_fmu, tmp_path_factory):
    """Our Bridge.fmu: (model description, unzip directory)."""
    return read_model_description(our_bridge_fmu), extract(our_bridge_fmu, str(tmp_path_factory.mktemp("our-bridge-x")))


@pytest.fixture(scope="session", params=["pythonfmu fixture", "our Bridge.fmu"])
def any_bridge(request):
    """Each bridge in turn: (model description, unzip directory)."""
    return request.getfixturevalue("bridge" if request.param == "pythonfmu fixture" else "our_bridge")


@pytest.fixture(scope="session")
def truck_on_bridge_ssp(fmu_path, bridge_fmu, tmp_path_factory) -> str:
    """tests/bridge/SystemStructure.ssd packed with both FMUs as an .ssp archive."""
    import coupling
    return coupling.build_ssp(fmu_path, bridge_fmu, tmp_path_factory.mktemp("ssp") / "TruckOnBridge.ssp")
