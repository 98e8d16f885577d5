"""Importers this project did not write, run on our FMU as a user would run them, and the
comparison of their results with the FMU's own exact Co-Simulation run.

Third-party binaries (Linux x86-64 builds): fmusim of modelica/Reference-FMUs, the FMU
Compliance Checker (fmuCheck) and OpenModelica's OMSimulator. Each is looked up in the
environment variable FMUSIM, FMUCHECK or OMSIMULATOR, then in a `shared/tools` folder beside
the repository; where none is found, the tests that need it skip and say how to get it."""

import csv
import io
import os
import pathlib
import shutil
import subprocess
from dataclasses import dataclass

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOLS = ROOT.parent / "shared" / "tools"

BINARIES = {"fmusim": ("FMUSIM", "fmusim"), "fmucheck": ("FMUCHECK", "fmuCheck.linux64"),
            "omsimulator": ("OMSIMULATOR", "OMSimulator")}

HOW_TO_GET = {
    "fmusim": "fmusim of modelica/Reference-FMUs (v0.0.39 tested; github.com/modelica/Reference-FMUs releases)",
    "fmucheck": "the FMU Compliance Checker (github.com/modelica-tools/FMUComplianceChecker)",
    "omsimulator": "OMSimulator of OpenModelica (openmodelica.org; needs libicu)",
}


def binary(name):
    """The path of a third-party importer, or None."""
    var, file = BINARIES[name]
    path = os.environ.get(var) or str(TOOLS / file)
    return path if os.path.isfile(path) and os.access(path, os.X_OK) else None


def skip_reason(name):
    var, file = BINARIES[name]
    return (f"{name} not found: set {var} to its path or put {file} in shared/tools beside the "
            f"repository ({HOW_TO_GET[name]})")


@dataclass
class Run:
    """One importer's result: time (s) and, per axle group, force (N) and contact flag."""
    time: np.ndarray
    force: np.ndarray      # (4, n)
    contact: np.ndarray    # (4, n), 1.0 in contact

    def at(self, t):
        """Forces and contact flags at the times t: the importer's value at or just after each
        time (an event's right limit), linear in between."""
        f = np.array([np.interp(t, self.time, self.force[i]) for i in range(4)])
        c = np.array([np.interp(t, self.time, self.contact[i]) for i in range(4)])
        return f, np.round(c)


def read_csv(path, prefix=""):
    """A result CSV with a header row; keeps the last row of each repeated time (the state after
    an event); booleans as 0/1."""
    with open(path, newline="") as f:
        header = [h.strip().strip('"') for h in next(csv.reader([f.readline()]))]
        body = f.read()
    # numpy's C parser (a row at a time in Python took 8 s of an 11 s case on a 91 MB file)
    body = body.replace("true", "1").replace("false", "0")
    data = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2) if body.strip() else np.zeros((0, len(header)))
    assert data.shape[1] == len(header), f"{path}: {data.shape[1]} columns, {len(header)} named"
    col = {h: data[:, k] for k, h in enumerate(header)}
    t = col[header[0]]
    keep = np.r_[t[1:] != t[:-1], True]
    name = lambda v: prefix + v  # noqa: E731
    return Run(t[keep], np.array([col[name(f"F{i}")][keep] for i in range(1, 5)]),
               np.array([col[name(f"contact{i}")][keep] for i in range(1, 5)]))


def _run(cmd, cwd, timeout=600):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} exited with {p.returncode}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p.stdout + p.stderr


def _text(v):
    return ("true" if v else "false") if isinstance(v, bool) else repr(v) if isinstance(v, float) else str(v)


def fmusim(fmu, workdir, interface, start_values, stop, interval, solver="cvode", tolerance=None, extra=()):
    """fmusim, CS (`interval` is the communication step) or ME (`solver` cvode or euler; euler
    takes one step per output interval)."""
    out = pathlib.Path(workdir) / f"fmusim-{interface}-{solver}-{tolerance}.csv"
    # --set-stop-time: fmi2SetupExperiment with the stop time (an ISO road does not depend on it).
    cmd = [binary("fmusim"), "--interface-type", interface, "--stop-time", repr(stop), "--set-stop-time",
           "--output-interval", repr(interval), "--output-file", str(out)]
    if interface == "me":
        cmd += ["--solver", solver]
    if tolerance is not None:
        cmd += ["--tolerance", repr(tolerance)]
    for k, v in start_values.items():
        cmd += ["--start-value", k, _text(v)]
    # only what read_csv compares: the whole output set made Euler's 20 µs rows 91 MB a case
    for name in [f"F{i}" for i in range(1, 5)] + [f"contact{i}" for i in range(1, 5)]:
        cmd += ["--output-variable", name]
    _run(cmd + list(extra) + [fmu], workdir)
    return read_csv(out)


def fmucheck(fmu, workdir, kind, stop, step, input_csv=None, outputs=2000):
    """The FMU Compliance Checker: kind 'me' (its forward Euler with event handling, step
    `step`) or 'cs' (communication step `step`), its own start values, inputs from a CSV."""
    out = pathlib.Path(workdir) / f"fmucheck-{kind}.csv"
    cmd = [binary("fmucheck"), "-k", kind, "-h", repr(float(step)), "-s", repr(float(stop)), "-n", str(outputs),
           "-o", str(out), "-t", str(workdir), "-l", "3"]
    if input_csv is not None:
        cmd += ["-i", str(input_csv)]
    log = _run(cmd + [fmu], workdir)
    return read_csv(out), log


OMS_SCRIPT = """\
oms_setTempDirectory("{tmp}")
oms_setWorkingDirectory("{tmp}")
oms_newModel("m")
oms_addSystem("m.root", {system})
oms_addSubModel("m.root.tt", "{fmu}")
{sets}
oms_setResultFile("m", "{result}", 1)
oms_setStopTime("m", {stop!r})
{settings}
oms_instantiate("m")
{late_sets}
oms_initialize("m")
oms_simulate("m")
oms_terminate("m")
oms_delete("m")
"""


def omsimulator(fmu, workdir, interface, start_values, stop, tolerance=1e-8, step=1e-3):
    """OMSimulator from a Lua script: ME in a strongly coupled system (its CVODE, `tolerance`),
    CS in a weakly coupled one (communication step `step`). Results every 1 ms."""
    workdir = pathlib.Path(workdir)
    tmp = workdir / f"oms-{interface}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    result = tmp / "result.csv"
    sets, late_sets = [], []
    for k, v in start_values.items():
        if isinstance(v, str):
            # OMSimulator applies a String start value only once the FMU is instantiated.
            late_sets.append(f'oms_setString("m.root.tt.{k}", "{v}")')
            continue
        kind = "Boolean" if isinstance(v, bool) else "Integer" if isinstance(v, int) else "Real"
        sets.append(f'oms_set{kind}("m.root.tt.{k}", {_text(v)})')
    # ME: OMSimulator's CVODE with its own step control (a fixed step size would pin CVODE's
    # step and make it fail at the first road event); CS: the communication step.
    settings = [f"oms_setTolerance(\"m\", {tolerance!r})" if interface == "me" else f'oms_setFixedStepSize("m.root", {step!r})']
    script = OMS_SCRIPT.format(tmp=tmp.as_posix(), fmu=pathlib.Path(fmu).resolve().as_posix(),
                               system="oms_system_sc" if interface == "me" else "oms_system_wc",
                               sets="\n".join(sets), late_sets="\n".join(late_sets), result=result.as_posix(), stop=float(stop),
                               settings="\n".join(settings))
    lua = tmp / "run.lua"
    lua.write_text(script)
    log = _run([binary("omsimulator"), str(lua)], tmp)
    if "error:" in log.lower():
        raise RuntimeError(f"OMSimulator reported an error:\n{log[-3000:]}")
    return read_csv(result, prefix="m.root.tt.")


@dataclass
class Agreement:
    force: float        # largest |ΔF| / F_static outside ±3 ms of a contact change
    peak: float         # largest |Δ max F| / max F
    off: np.ndarray     # time without contact per axle group, s: (reference, run)
    changes: int        # contact changes in the reference

    def check(self, what):
        assert self.force <= FORCE_TOL, f"{what}: forces differ by {self.force:.3g} of the static load"
        assert self.peak <= PEAK_TOL, f"{what}: peaks differ by {self.peak:.3g}"
        ref, got = self.off
        bad = np.abs(got - ref) > OFF_ABS + OFF_REL * ref
        assert not bad.any(), f"{what}: time without contact {got} s against {ref} s"


# The acceptance bounds: forces within 1 % of the static load outside ±3 ms of a
# contact change, peaks within 1 %, time without contact within 5 ms + 5 %.
FORCE_TOL, PEAK_TOL, OFF_ABS, OFF_REL, NEAR_CHANGE = 0.01, 0.01, 5e-3, 0.05, 3e-3


def agreement(reference: Run, run: Run, f_static, t=None):
    """Compares `run` with `reference` on the reference's time grid (or `t`)."""
    t = reference.time if t is None else t
    # Within the run (an importer may stop one step short of a stop time it accumulates).
    t = t[t <= run.time[-1] + 1e-9]
    fr, cr = reference.at(t)
    fg, cg = run.at(t)
    changes = [t[np.nonzero(np.diff(cr[i]))[0] + 1] for i in range(4)]
    far = np.ones_like(t, dtype=bool)
    for tc in np.concatenate(changes):
        far &= np.abs(t - tc) > NEAR_CHANGE
    f0 = np.asarray(f_static)[:, None]
    force = float(np.max((np.abs(fg - fr) / f0)[:, far])) if far.any() else 0.0
    peak = float(np.max(np.abs(fg.max(axis=1) - fr.max(axis=1)) / fr.max(axis=1)))
    dt = np.diff(t, append=t[-1])
    off = np.array([((1 - cr) * dt).sum(axis=1), ((1 - cg) * dt).sum(axis=1)])
    return Agreement(force, peak, off, sum(len(c) for c in changes))
