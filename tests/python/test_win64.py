"""The FMU carries a Linux and a Windows binary. Both export exactly the fmi2 and fmi3 functions
(one binary serves the FMI 2.0 and the FMI 3.0 archives), the DLL needs nothing beyond what
Windows provides, and the DLL really runs: a C master compiled with mingw-w64 drives it under
Wine and gets the same forces as the same master on Linux; its FMI 3.0 twin
(tests/c/harness3.c) does the same with the FMI 3.0 archive's binaries and gets the FMI 2.0
master's figures bit for bit.

Missing tools are a failure, not a skip: an FMU without binaries/win64 is useless to most users."""

import os
import pathlib
import re
import shutil
import subprocess
import zipfile

import pytest

HERE = pathlib.Path(__file__).resolve().parent
CSRC = HERE.parent / "c"

FMI2_FUNCTIONS = sorted("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep
fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives fmi2GetEventIndicators
fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())

# FMI 3.0's functions (fmi3FunctionTypes.h), all of them: an importer may look any of them up.
FMI3_FUNCTIONS = sorted("""
fmi3GetVersion fmi3SetDebugLogging fmi3InstantiateModelExchange fmi3InstantiateCoSimulation
fmi3InstantiateScheduledExecution fmi3FreeInstance fmi3EnterInitializationMode fmi3ExitInitializationMode
fmi3EnterEventMode fmi3Terminate fmi3Reset
fmi3GetFloat32 fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8 fmi3GetInt16 fmi3GetUInt16 fmi3GetInt32 fmi3GetUInt32
fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString fmi3GetBinary fmi3GetClock
fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt8 fmi3SetUInt8 fmi3SetInt16 fmi3SetUInt16 fmi3SetInt32 fmi3SetUInt32
fmi3SetInt64 fmi3SetUInt64 fmi3SetBoolean fmi3SetString fmi3SetBinary fmi3SetClock
fmi3GetNumberOfVariableDependencies fmi3GetVariableDependencies
fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState fmi3SerializedFMUStateSize fmi3SerializeFMUState
fmi3DeserializeFMUState fmi3GetDirectionalDerivative fmi3GetAdjointDerivative
fmi3EnterConfigurationMode fmi3ExitConfigurationMode
fmi3GetIntervalDecimal fmi3GetIntervalFraction fmi3GetShiftDecimal fmi3GetShiftFraction
fmi3SetIntervalDecimal fmi3SetIntervalFraction fmi3SetShiftDecimal fmi3SetShiftFraction
fmi3EvaluateDiscreteStates fmi3UpdateDiscreteStates
fmi3EnterContinuousTimeMode fmi3CompletedIntegratorStep fmi3SetTime fmi3SetContinuousStates
fmi3GetContinuousStateDerivatives fmi3GetEventIndicators fmi3GetContinuousStates
fmi3GetNominalsOfContinuousStates fmi3GetNumberOfEventIndicators fmi3GetNumberOfContinuousStates
fmi3EnterStepMode fmi3GetOutputDerivatives fmi3DoStep fmi3ActivateModelPartition
""".split())

FUNCTIONS = sorted(FMI2_FUNCTIONS + FMI3_FUNCTIONS)

# DLLs every Windows 10/11 installation has.
SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll",
    "bcryptprimitives.dll", "bcrypt.dll", "api-ms-win-core-synch-l1-2-0.dll", "user32.dll",
}


def tool(name):
    path = shutil.which(name)
    assert path, f"{name} is not installed: run `bash .ci/setup` (it installs the win64 tool chain and Wine)"
    return path


@pytest.fixture(scope="module")
def binaries(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("win64")
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert "binaries/win64/TimberTruck.dll" in names, (
            "the FMU has no binaries/win64/TimberTruck.dll: build it with `cargo xtask fmu` "
            "(needs `rustup target add x86_64-pc-windows-gnu` and gcc-mingw-w64-x86-64)")
        assert "binaries/linux64/TimberTruck.so" in names
        z.extractall(d)
    return d


def test_shared_object_exports_only_fmi2_and_fmi3(binaries):
    out = subprocess.run([tool("nm"), "-D", "--defined-only", str(binaries / "binaries/linux64/TimberTruck.so")],
                         check=True, capture_output=True, text=True).stdout
    symbols = sorted(line.split()[-1] for line in out.splitlines() if line.strip())
    assert symbols == FUNCTIONS, (sorted(set(symbols) - set(FUNCTIONS)), sorted(set(FUNCTIONS) - set(symbols)))


def pe_info(dll):
    out = subprocess.run([tool("x86_64-w64-mingw32-objdump"), "-p", str(dll)],
                         check=True, capture_output=True, text=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", out)}
    table = out.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "the DLL has no export name table"
    exports = sorted(re.findall(r"\]\s+(\w+)\s*$", table[1].split("\n\n", 1)[0], re.M))
    return imports, exports


def test_dll_needs_only_windows_and_exports_only_fmi2_and_fmi3(binaries):
    imports, exports = pe_info(binaries / "binaries/win64/TimberTruck.dll")
    assert imports, "no import table found"
    runtime = [d for d in imports if re.match(r"lib(gcc|winpthread|stdc\+\+|ssp)", d)]
    assert not runtime, f"mingw runtime DLLs would be needed at load time: {runtime}"
    assert imports <= SYSTEM_DLLS, f"imports beyond Windows' own DLLs: {sorted(imports - SYSTEM_DLLS)}"
    assert exports == FUNCTIONS


def test_dll_carries_no_link_time_stamp(binaries):
    """A time stamp in the PE header would make every build's archive differ."""
    out = subprocess.run([tool("x86_64-w64-mingw32-objdump"), "-p", str(binaries / "binaries/win64/TimberTruck.dll")],
                         check=True, capture_output=True, text=True).stdout
    stamp = re.search(r"^Time/Date\s+(.+)$", out, re.M).group(1)
    assert "1970" in stamp, f"the DLL has a link time stamp: {stamp}"


def vr(model_description, name):
    return next(v.valueReference for v in model_description.modelVariables if v.name == name)


def run_harness(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    out = r.stdout
    assert r.returncode == 0 and "FAILED" not in out, f"{cmd[0]} failed ({r.returncode}):\n{out}\n{r.stderr[-2000:]}"
    forces = [float(x) for x in re.search(r"^forces (.+)$", out, re.M).group(1).split()]
    total = float(re.search(r"^sum (.+)$", out, re.M).group(1))
    me_forces = [float(x) for x in re.search(r"^me_forces (.+)$", out, re.M).group(1).split()]
    me_total = float(re.search(r"^me_sum (.+)$", out, re.M).group(1))
    bridge = [float(re.search(rf"^bridge_{k} (.+)$", out, re.M).group(1)) for k in ("w", "sum")]
    return forces, total, me_forces, me_total, bridge


def test_windows_binary_runs_under_wine_and_matches_linux(binaries, model_description, our_bridge, tmp_path):
    z1, f1 = vr(model_description, "z1"), vr(model_description, "F1")
    # The harness takes consecutive value references.
    assert [vr(model_description, f"z{i}") for i in range(1, 5)] == list(range(z1, z1 + 4))
    assert [vr(model_description, f"F{i}") for i in range(1, 5)] == list(range(f1, f1 + 4))
    guid = model_description.guid
    steps = "1000"
    bmd = our_bridge[0]
    bvr = {v.name: v.valueReference for v in bmd.modelVariables}
    # The same binary serves the bridge (picked by its GUID).
    bridge_args = [bmd.guid, str(bvr["F1"]), str(bvr["x1"]), str(bvr["w1"])]

    linux_exe = tmp_path / "harness"
    subprocess.run([tool("gcc"), "-O1", "-o", str(linux_exe), str(CSRC / "harness.c"), "-ldl"], check=True)
    linux = run_harness([str(linux_exe), str(binaries / "binaries/linux64/TimberTruck.so"), guid,
                         (binaries / "resources").as_uri(), str(z1), str(f1), steps, *bridge_args])

    win = tmp_path / "win"
    win.mkdir()
    cc = tool("x86_64-w64-mingw32-gcc")
    subprocess.run([cc, "-O1", "-o", str(win / "harness.exe"), str(CSRC / "harness.c")], check=True)
    subprocess.run([cc, "-shared", "-O1", "-o", str(win / "bcryptprimitives.dll"), str(CSRC / "processprng_shim.c")], check=True)
    shutil.copy(binaries / "binaries/win64/TimberTruck.dll", win / "TimberTruck.dll")
    env = dict(os.environ, WINEPREFIX=str(tmp_path / "prefix"), WINEDEBUG="-all",
               WINEDLLOVERRIDES="bcryptprimitives=n,b")
    # A resource URI with a Windows drive letter and a percent-escaped space.
    windows = run_harness([tool("wine"), str(win / "harness.exe"), "TimberTruck.dll", guid,
                           "file:///C:/Program%20Files/TimberTruck/resources", str(z1), str(f1), steps, *bridge_args], env=env)

    for a, b in zip(linux[0], windows[0]):
        assert a == pytest.approx(b, rel=1e-12)
    assert linux[1] == pytest.approx(windows[1], rel=1e-12)
    # Model Exchange: the same Euler integration through either binary gives the same forces.
    for a, b in zip(linux[2], windows[2]):
        assert a == pytest.approx(b, rel=1e-12)
    assert linux[3] == pytest.approx(windows[3], rel=1e-12)
    # The bridge under a moving load, through the DLL and the .so.
    assert linux[4] == pytest.approx(windows[4], rel=1e-12)
    assert linux[4][0] < -1e-4, "the load pressing down moves the deck down (w is upward)"
    # Euler at 0.1 ms follows the exact CS step closely (first order: within 1 % of static).
    for a, b in zip(linux[0], linux[2]):
        assert abs(a - b) < 0.01 * 29196.97
    # And the step did something: the front axle's force moved away from its static value.
    assert abs(linux[0][0] - 29196.97) > 100


@pytest.fixture(scope="module")
def binaries3(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3")
    path = os.path.join(os.path.dirname(fmu_path), "fmi3", "TimberTruck.fmu")
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        assert {"binaries/x86_64-windows/TimberTruck.dll", "binaries/x86_64-linux/TimberTruck.so"} <= set(names), names
        z.extractall(d)
    return d


def test_fmi3_binaries_run_under_wine_and_equal_fmi2(binaries, binaries3, model_description, our_bridge, tmp_path):
    """harness3.c (FMI 3.0) on the FMI 3.0 archive's binaries, on Linux and under Wine, against
    harness.c (FMI 2.0) on the FMI 2.0 archive's: the same runs through the other standard's
    functions give the same figures, bit for bit on Linux."""
    z1, f1 = vr(model_description, "z1"), vr(model_description, "F1")
    guid, steps = model_description.guid, "1000"
    bmd = our_bridge[0]
    bvr = {v.name: v.valueReference for v in bmd.modelVariables}
    bridge_args = [bmd.guid, str(bvr["F1"]), str(bvr["x1"]), str(bvr["w1"])]
    exe2, exe3 = tmp_path / "harness", tmp_path / "harness3"
    subprocess.run([tool("gcc"), "-O1", "-o", str(exe2), str(CSRC / "harness.c"), "-ldl"], check=True)
    subprocess.run([tool("gcc"), "-O1", "-o", str(exe3), str(CSRC / "harness3.c"), "-ldl"], check=True)
    fmi2 = run_harness([str(exe2), str(binaries / "binaries/linux64/TimberTruck.so"), guid, (binaries / "resources").as_uri(),
                        str(z1), str(f1), steps, *bridge_args])
    # FMI 3.0 passes the resource folder as a native path with a trailing separator
    linux = run_harness([str(exe3), str(binaries3 / "binaries/x86_64-linux/TimberTruck.so"), guid, str(binaries3 / "resources") + os.sep,
                         str(z1), str(f1), steps, *bridge_args])
    assert linux == fmi2

    win = tmp_path / "win"
    win.mkdir()
    cc = tool("x86_64-w64-mingw32-gcc")
    subprocess.run([cc, "-O1", "-o", str(win / "harness3.exe"), str(CSRC / "harness3.c")], check=True)
    subprocess.run([cc, "-shared", "-O1", "-o", str(win / "bcryptprimitives.dll"), str(CSRC / "processprng_shim.c")], check=True)
    shutil.copy(binaries3 / "binaries/x86_64-windows/TimberTruck.dll", win / "TimberTruck.dll")
    env = dict(os.environ, WINEPREFIX=str(tmp_path / "prefix"), WINEDEBUG="-all", WINEDLLOVERRIDES="bcryptprimitives=n,b")
    windows = run_harness([tool("wine"), str(win / "harness3.exe"), "TimberTruck.dll", guid, "C:\\Program Files\\TimberTruck\\resources\\",
                           str(z1), str(f1), steps, *bridge_args], env=env)
    for a, b in zip(linux[0] + [linux[1]] + linux[2] + [linux[3]] + linux[4], windows[0] + [windows[1]] + windows[2] + [windows[3]] + windows[4]):
        assert a == pytest.approx(b, rel=1e-12)
    assert abs(linux[0][0] - 29196.97) > 100 and linux[4][0] < -1e-4
