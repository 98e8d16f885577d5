"""Bridge.fmu given by the modes of a bridge (parameter modes_file, the design's JSON): the
report's simply supported beam written as a modes file equals the analytic Bridge.fmu in
fmpy (Co-Simulation and Model Exchange), and a bad file is refused at initialization with a
message that names the problem."""

import json
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import coupling as cp


def beam_modes_file(path, beam, dx=0.01):
    """The beam's modes: mass-normalised upward shapes √(2/(μL))·sin(jπx/L) (∫μφ² dx = 1)."""
    n = int(round(beam.L / dx))
    x = [i * beam.L / n for i in range(n + 1)]
    amp = math.sqrt(2 / (beam.mu * beam.L))
    modes = [{"f_hz": (j * math.pi / beam.L) ** 2 * math.sqrt(beam.EI / beam.mu) / (2 * math.pi), "zeta": beam.zeta,
              "shape": [amp * math.sin(j * math.pi * xi / beam.L) for xi in x]} for j in range(1, beam.modes + 1)]
    path.write_text(json.dumps({"x_m": x, "modes": modes, "source": "the report's beam, analytic"}))
    return str(path)


LOADS = {"F1": 1.2e5, "F2": 8e4}


def crossing(fmu, fmi_type, interval=1e-3, rtol=1e-10, **start):
    # two loads moving at 20 m/s across the span, as inputs (fmpy interpolates them linearly;
    # in Model Exchange it holds them over each output `interval`); `rtol`: CVode's
    t = np.linspace(0.0, 1.2, 1201)
    sig = np.zeros(len(t), dtype=[("time", float), ("F1", float), ("F2", float), ("x1", float), ("x2", float)])
    sig["time"], sig["F1"], sig["F2"] = t, LOADS["F1"], LOADS["F2"]
    sig["x1"], sig["x2"] = 18.0 + 20.0 * t, 14.0 + 20.0 * t
    extra = dict(solver="CVode", relative_tolerance=rtol) if fmi_type == "ModelExchange" else {}
    return simulate_fmu(fmu, fmi_type=fmi_type, stop_time=1.2, output_interval=interval, input=sig, start_values=start,
                        output=["w_mid", "w_out", "w1", "w2"], **extra)


def test_validates_and_equals_the_analytic_beam(our_bridge_fmu, tmp_path):
    assert validate_fmu(our_bridge_fmu) == []
    f = beam_modes_file(tmp_path / "ss10.json", cp.Beam())
    for kind in ("CoSimulation", "ModelExchange"):
        a = crossing(our_bridge_fmu, kind, x_out=3.3)
        b = crossing(our_bridge_fmu, kind, x_out=3.3, modes_file=f)
        peak = np.max(np.abs(a["w_mid"]))
        err = max(np.max(np.abs(a[n] - b[n])) for n in ("w_mid", "w_out", "w1", "w2")) / peak
        print(f"\n{kind}: modes file vs analytic beam {err:.1e} of the peak {peak * 1e3:.3f} mm")
        assert peak > 1e-3
        # CS: both exact per mode, rounding apart; ME: CVode on two systems with the same
        # eigenvalues and a different state scaling, at rtol 1e-10 (1.1e-7 measured)
        assert err < (1e-12 if kind == "CoSimulation" else 5e-7), (kind, err)


@pytest.mark.parametrize("content,needle", [
    ('{"x_m": [0, 1, 1], "modes": [{"f_hz": 2, "zeta": 0.02, "shape": [0, 1, 0]}]}', "x_m must increase strictly"),
    ('{"x_m": [0, 1, 2], "modes": [{"f_hz": 2, "zeta": 0.02, "shape": [0, 1]}]}', "shape has 2 values but x_m has 3"),
    ('{"x_m": [0, 1, 2], "modes": [{"f_hz": -2, "zeta": 0.02, "shape": [0, 1, 0]}]}', "f_hz = -2: a frequency must be > 0"),
    ('{"x_m": [0, 1, 2], "modes": [{"f_hz": 2, "zeta": 1.5, "shape": [0, 1, 0]}]}', "zeta = 1.5: must lie in [0, 1)"),
    ('{"x_m": [0, 1, 2], "modes": [{"f_hz": 2, "zeta": 0.02, "shape": [0, NaN, 0]}]}', "not JSON"),
    ('{"modes": []}', "missing key x_m"),
    (None, "cannot read"),
])
def test_a_bad_file_is_refused_with_the_problem_named(our_bridge_fmu, tmp_path, content, needle):
    path = tmp_path / "bridge.json"
    if content is not None:
        path.write_text(content)
    messages = []
    with pytest.raises(Exception):
        simulate_fmu(our_bridge_fmu, stop_time=0.01, start_values={"modes_file": str(path)},
                     logger=lambda env, name, status, category, message: messages.append(message.decode()))
    assert any("modes_file" in m and needle in m for m in messages), messages


def test_the_bridge_command_on_modes_equals_the_beam(master, fmu_path, our_bridge_fmu, tmp_path):
    """`timbertruck bridge --bridge-modes FILE [--section X]` on the report's beam written as a
    modes file (40 modes) against the same command on the beam with 40 modes: the dynamics are
    the same modes (equal to rounding), the static references the closed form against the
    modal static sum, whose terms fall as 1/j⁴: after 40 modes Σ_{j>40} 1/j⁴ ≈ 5e-6 of the
    first term is missing (2.8e-6 measured on the DAF), so 1e-5."""
    import csv
    import os
    import subprocess
    import sys
    f = beam_modes_file(tmp_path / "ss40.json", cp.Beam(modes=40))
    common = ["--loads", "full", "--speeds", "20", "--decks", "joint", "--liftoff", "off", "--no-plots", "--jobs", "1",
              "--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu]
    env = {**os.environ, "TIMBERTRUCK_PYTHON": sys.executable}

    def run(name, *extra):
        r = subprocess.run([master, "bridge", "--out", str(tmp_path / name), *common, *extra], capture_output=True, text=True, env=env)
        assert r.returncode == 0, r.stderr[-3000:]
        return next(csv.DictReader(open(tmp_path / name / "daf.csv")))

    for section in (None, 3.3):
        extra = [] if section is None else ["--section", str(section)]
        beam = run(f"beam{section}", "--modes", "40", *extra)
        modes = run(f"modes{section}", "--bridge-modes", f, *extra)
        assert beam["section_m"] == modes["section_m"] == ("5" if section is None else "3.3")
        for col in ("daf", "max_dynamic_midspan_mm", "max_static_midspan_mm"):
            assert abs(float(beam[col]) - float(modes[col])) <= 1e-5 * abs(float(beam[col])), (section, col, beam[col], modes[col])
        assert float(modes["daf"]) > 1.0
    md = (tmp_path / "modes3.3" / "daf.md").read_text()
    assert "the modes of" in md and "at 3.3 m along x_m" in md and "modal static sum of the file's 40 modes" in md
    # eq. 1 at the path's length, said to be that, unless the engineer gives the determinant length
    assert "L = 10 m, the path's length" in md
    run("modesL", "--bridge-modes", f, "--determinant-length", "7.5")
    md = (tmp_path / "modesL" / "daf.md").read_text()
    # (180 + 8·(72 − 10)) / (20 + 7.5) % at 20 m/s = 24.582 %
    assert "L = 7.5 m, as given" in md and "20 m/s: 1.246" in md, md
