"""`cargo xtask study` — the report's sweep through the FMU: its amplification factors against
an independent scipy solution, the report's qualitative findings, refusal of bad options."""

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

import reference as ref
from test_roads import reference_run

ROOT = pathlib.Path(__file__).resolve().parents[2]
XTASK = ROOT / "target" / "release" / "xtask"
AXLES = ["truck front", "truck rear", "trailer front", "trailer rear"]


def study(fmu_path, out, *args):
    assert XTASK.is_file(), f"{XTASK} is missing: run the tests through `cargo xtask test`"
    return subprocess.run([str(XTASK), "study", "--fmu", fmu_path, "--out", str(out), *args],
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("study")


@pytest.fixture(scope="module")
def sweep(fmu_path, sweep_dir):
    out = sweep_dir
    r = study(fmu_path, out, "--no-plots", "--histories", "4")
    assert r.returncode == 0, r.stderr[-3000:]
    rows = list(csv.DictReader(open(out / "summary.csv")))
    assert len(rows) == 3 * 5 * 2 * 2 * 4
    assert (out / "report.md").read_text().count("|") > 100
    cases = list((out / "cases").glob("*.csv"))
    assert len(cases) == 60
    # Every 4th of the 8001 communication points.
    assert all(len(c.read_text().splitlines()) == 1 + 2001 for c in cases[:3])
    return rows


def value(rows, load, v, road, tyre, axle, key):
    for r in rows:
        if (r["load"], float(r["speed_m_s"]), r["road"], r["tyre"], r["axle_group"]) == (load, v, road, tyre, axle):
            return float(r[key])
    raise KeyError((load, v, road, tyre, axle))


@pytest.mark.parametrize("load,fraction,v", [("FullLoad", 1.0, 25.0), ("HalfLoad", 0.5, 15.0), ("NoLoad", 0.0, 5.0)])
def test_amplification_matches_an_independent_solution(sweep, load, fraction, v):
    p = ref.params(Vx=v, load_fraction=fraction)
    start = v * 0.5 - p["s1"]
    t = np.arange(8001) * 1e-3
    _, f = reference_run(p, lambda x: ref.bump(x, start), v, 8.0, False, t)
    lin = ref.Linear(p)
    static = lin.forces(lin.at_rest(), np.zeros(4))
    for i, axle in enumerate(AXLES):
        af = value(sweep, load, v, "bump", "linear", axle, "amplification")
        assert af == pytest.approx(f[:, i].max() / static[i], rel=5e-3), axle


def test_the_reports_findings_hold(sweep):
    speeds = [5.0, 10.0, 15.0, 20.0, 25.0]
    for load in ("FullLoad", "HalfLoad", "NoLoad"):
        for axle in AXLES:
            # Expansion joint: the peak is nearly independent of speed.
            peaks = [value(sweep, load, v, "step", "linear", axle, "peak_N") for v in speeds]
            assert (max(peaks) - min(peaks)) / np.mean(peaks) < 0.05, (load, axle, peaks)
            # Speed bump: amplification grows with speed.
            af = [value(sweep, load, v, "bump", "linear", axle, "amplification") for v in speeds]
            assert all(b > a for a, b in zip(af, af[1:])), (load, axle, af)
    for road in ("bump", "step"):
        for v in speeds:
            for axle in AXLES:
                # No load: the highest amplification and the lowest peak force.
                for key, better in (("amplification", max), ("peak_N", min)):
                    vals = {l: value(sweep, l, v, road, "linear", axle, key) for l in ("FullLoad", "HalfLoad", "NoLoad")}
                    assert better(vals, key=vals.get) == "NoLoad", (road, v, axle, key, vals)


def test_liftoff_removes_tension_that_the_linear_tyre_shows(sweep):
    tensile = [r for r in sweep if r["tyre"] == "linear" and float(r["min_N"]) < 0]
    assert tensile, "the linear model should pull some wheel down somewhere in the sweep"
    for r in tensile:
        lifted = value(sweep, r["load"], float(r["speed_m_s"]), r["road"], "liftoff", r["axle_group"], "min_N")
        assert lifted >= -1e-3
        assert value(sweep, r["load"], float(r["speed_m_s"]), r["road"], "liftoff", r["axle_group"], "time_without_contact_s") > 0


@pytest.mark.parametrize("args,needle", [(["--roads", "cobbles"], "cobbles"), (["--speeds", "-5"], "-5"),
                                         (["--loads", "2"], "'2'"), (["--liftoff", "maybe"], "maybe")])
def test_bad_options_fail_before_any_simulation(fmu_path, tmp_path, args, needle):
    out = tmp_path / "never"
    r = study(fmu_path, out, *args)
    assert r.returncode != 0 and needle in r.stderr, r.stderr
    assert not out.exists()


def test_plots_and_report_page(fmu_path, tmp_path):
    out = tmp_path / "small"
    r = study(fmu_path, out, "--loads", "full,none", "--speeds", "10,25", "--roads", "bump,plank", "--liftoff", "both")
    assert r.returncode == 0, r.stderr[-3000:]
    pngs = sorted(p.name for p in (out / "plots").glob("*.png"))
    assert "AF_vs_speed_bump_linear.png" in pngs and "peak_vs_speed_plank_liftoff.png" in pngs
    assert "settling_vs_speed_bump_linear.png" in pngs
    assert sum(p.endswith("_forces.png") for p in pngs) == 2 * 2 * 2 * 2
    assert any(p.endswith("_span.png") for p in pngs)
    for p in (out / "plots").glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5000
    report = (out / "report.md").read_text()
    assert "![AF_vs_speed_bump_linear.png](plots/AF_vs_speed_bump_linear.png)" in report
    # The page a browser opens: the same tables and every figure of report.md, which exist.
    page = (out / "report.html").read_text()
    assert page.startswith("<!DOCTYPE html>")
    assert page.count("<table>") == sum(1 for line in report.splitlines() if line.startswith("|---")) >= 2
    assert page.count("<tr>") == sum(1 for line in report.splitlines() if line.startswith("|") and "---" not in line)
    srcs = [part.split('"')[0] for part in page.split('<img src="')[1:]]
    assert srcs and all((out / s).is_file() for s in srcs)
    assert len(srcs) == report.count("![")
    # Histories only on request; the plots' binary data is removed.
    assert not (out / "cases").exists() and not (out / ".plot-data").exists()
    # Trafikverket eq. 8-1 (report eqs. 1-3) at v = 80 km/h, L = 11.267 m, computed here:
    # D = (180 + 8·(80 − 10)) / (20 + 11.267) per cent.
    d = (180 + 8 * (80 - 10)) / (20 + 11.267)
    assert f"D = 740 / 31.267 = {d:.2f} %" in report


def test_trafikverket_table_equals_the_product_formula_of_the_python_commands(sweep, sweep_dir):
    """Eq. 1 is written twice, in the study (Rust) and in xtask/vbi.py (the bridge and Monte
    Carlo commands): the study's table must equal the Python formula, so they cannot drift."""
    import sys
    sys.path.insert(0, str(ROOT / "xtask"))
    import vbi
    report = (sweep_dir / "report.md").read_text().splitlines()
    start = report.index("| V m/s | km/h | D % |")
    rows = [line.strip("|").split("|") for line in report[start + 2:] if line.startswith("|")]
    L = 1.3 * (8 + 10 + 8) / 3
    assert len(rows) == 5
    for v, _, d in rows:
        assert float(d) == pytest.approx(100 * vbi.trafikverket_daf(float(v), L), abs=0.005), (v, d)


def test_histories_on_request_decimated(fmu_path, tmp_path):
    small = ["--loads", "full", "--speeds", "20", "--roads", "bump", "--liftoff", "on", "--no-plots"]
    assert study(fmu_path, tmp_path / "a", *small, "--histories").returncode == 0
    assert study(fmu_path, tmp_path / "b", *small, "--histories", "5").returncode == 0
    full = (tmp_path / "a" / "cases" / "FullLoad_V20_bump_liftoff.csv").read_text().splitlines()
    every5 = (tmp_path / "b" / "cases" / "FullLoad_V20_bump_liftoff.csv").read_text().splitlines()
    assert full[0] == every5[0] and full[0].startswith("time,road1") and full[0].endswith("contact4")
    assert every5[1:] == full[1::5] and len(full) == 8002
    assert {v for line in full[1:] for v in line.split(",")[-4:]} == {"true", "false"}
    r = study(fmu_path, tmp_path / "c", *small, "--histories", "0")
    assert r.returncode != 0 and "at least 1" in r.stderr


def test_profile_file_road_from_the_resources(fmu_path, tmp_path):
    out = tmp_path / "file"
    r = study(fmu_path, out, "--loads", "full", "--speeds", "20", "--roads", "file",
              "--profile-file", "expansion_joint.csv", "--liftoff", "off", "--no-plots")
    assert r.returncode == 0, r.stderr[-3000:]
    rows = list(csv.DictReader(open(out / "summary.csv")))
    assert len(rows) == 4 and all(float(r["amplification"]) > 1.05 for r in rows)
    r = study(fmu_path, tmp_path / "x", "--roads", "file")
    assert r.returncode != 0 and "--profile-file" in r.stderr
