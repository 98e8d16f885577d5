"""`timbertruck study` — the report's sweep through the FMU: its amplification factors against
an independent scipy solution, the report's qualitative findings, refusal of bad options."""

import csv
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import reference as ref
from test_roads import reference_run

ROOT = pathlib.Path(__file__).resolve().parents[2]
AXLES = ["truck front", "truck rear", "trailer front", "trailer rear"]


@pytest.fixture(scope="module")
def study(master, fmu_path):
    def run(_fmu, out, *args):
        return subprocess.run([master, "study", "--fmu", fmu_path, "--python", sys.executable, "--out", str(out), *args],
                              capture_output=True, text=True, timeout=900)
    return run


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("study")


@pytest.fixture(scope="module")
def sweep(study, fmu_path, sweep_dir):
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
    _, f = reference_run(p, lambda x: ref.bump(x, start), v, 8.0, False, t, breaks=(start, start + 0.5))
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
def test_bad_options_fail_before_any_simulation(study, fmu_path, tmp_path, args, needle):
    out = tmp_path / "never"
    r = study(fmu_path, out, *args)
    assert r.returncode != 0 and needle in r.stderr, r.stderr
    assert not out.exists()


def test_plots_and_report_page(study, fmu_path, tmp_path):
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
    # It opens with what an engineer asks first: the largest amplification per load, road and
    # tyre (the largest of the summary), then its figures; the table of every case last.
    rows = list(csv.DictReader(open(out / "summary.csv")))
    worst = max((r for r in rows if r["load"] == "NoLoad" and r["road"] == "bump" and r["tyre"] == "linear"), key=lambda r: float(r["amplification"]))
    assert f"| NoLoad | bump | linear | **{float(worst['amplification']):.3f}** | {worst['axle_group']} |" in report
    assert page.index("Largest amplification") < page.index('<img src="plots/AF_vs_speed_') < page.index("Every case")
    # Histories only on request; the plots' binary data is removed.
    assert not (out / "cases").exists() and not (out / ".plot-data").exists()
    # Trafikverket eq. 8-1 (report eqs. 1-3) at v = 80 km/h, L = 11.267 m, computed here:
    # D = (180 + 8·(80 − 10)) / (20 + 11.267) per cent.
    d = (180 + 8 * (80 - 10)) / (20 + 11.267)
    assert f"D = 740 / 31.267 = {d:.2f} %" in report


def test_trafikverket_table_against_eq_1_and_the_command(sweep, sweep_dir, master):
    """Eq. 1 (report eqs. 1-3), written here: D = (180 + 8·(v_kmh − 10)) / (20 + L) %. The
    study's table and `timbertruck trafikverket` (what the Python studies call) give it."""
    report = (sweep_dir / "report.md").read_text().splitlines()
    start = report.index("| V m/s | km/h | D % |")
    import itertools
    rows = [line.strip("|").split("|") for line in itertools.takewhile(lambda x: x.startswith("|"), report[start + 2:])]
    L = 1.3 * (8 + 10 + 8) / 3
    assert len(rows) == 5
    from timbertruck import vbi
    for v, _, d in rows:
        eq1 = (180 + 8 * (float(v) * 3.6 - 10)) / (20 + L)
        # (the table has 2 decimals)
        assert float(d) == pytest.approx(eq1, abs=0.005), (v, d)
        assert 100 * vbi.trafikverket_daf(master, float(v), L) == pytest.approx(eq1, rel=1e-14)


def test_dlc_and_time_without_contact_are_the_fmus_statistics_of_the_history(study, fmu_path, tmp_path):
    """summary.csv's DLC and time without contact against the same definition (time weighted,
    the force linear between the 1 ms points, both ends without contact for a flight) computed
    here in numpy from the written history."""
    out = tmp_path / "dlc"
    r = study(fmu_path, out, "--loads", "none", "--speeds", "25", "--roads", "bump", "--liftoff", "on", "--no-plots", "--histories")
    assert r.returncode == 0, r.stderr[-3000:]
    rows = {r["axle_group"]: r for r in csv.DictReader(open(out / "summary.csv"))}
    h = list(csv.DictReader(open(out / "cases" / "NoLoad_V25_bump_liftoff.csv")))
    t = np.array([float(x["time"]) for x in h])
    p = ref.params(Vx=25.0, load_fraction=0.0)
    for i, axle in enumerate(AXLES):
        f = np.array([float(x[f"F{i + 1}"]) for x in h])
        c = np.array([x[f"contact{i + 1}"] == "true" for x in h])
        static = float(rows[axle]["static_equilibrium_N"])
        # after the axle reaches the bump: x_i(t) = Vx t − s_i ≥ bump start (Vx·0.5 − s1)
        k = np.argmax(t >= (25.0 * 0.5 - p["s1"] + p[f"s{i + 1}"]) / 25.0 - 1e-12)
        tt, ff = t[k:], f[k:]
        dt = np.diff(tt)
        mean = np.sum((ff[1:] + ff[:-1]) / 2 * dt) / (tt[-1] - tt[0])
        d0, d1 = ff[:-1] - mean, ff[1:] - mean
        std = np.sqrt(np.sum((d0 * d0 + d0 * d1 + d1 * d1) / 3 * dt) / (tt[-1] - tt[0]))
        # summary.csv has 5 decimals of the DLC
        assert float(rows[axle]["dlc"]) == pytest.approx(std / static, abs=6e-6), axle
        off = np.sum(np.diff(t)[~c[1:] & ~c[:-1]])
        assert float(rows[axle]["time_without_contact_s"]) == pytest.approx(off, abs=6e-5), axle
    assert float(rows["trailer rear"]["time_without_contact_s"]) > 0.01


def test_histories_on_request_decimated(study, fmu_path, tmp_path):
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


def test_profile_file_road_from_the_resources(study, fmu_path, tmp_path):
    out = tmp_path / "file"
    r = study(fmu_path, out, "--loads", "full", "--speeds", "20", "--roads", "file",
              "--profile-file", "expansion_joint.csv", "--liftoff", "off", "--no-plots")
    assert r.returncode == 0, r.stderr[-3000:]
    rows = list(csv.DictReader(open(out / "summary.csv")))
    assert len(rows) == 4
    # Against the report's equations on the same profile, read here (heights linear between
    # the file's points, held beyond them).
    data = np.loadtxt(ROOT / "fmu-build" / "resources" / "expansion_joint.csv", delimiter=",", comments="#")
    p = ref.params(Vx=20.0, load_fraction=1.0)
    t = np.arange(8001) * 1e-3
    _, f = reference_run(p, lambda x: np.interp(x, data[:, 0], data[:, 1]), 20.0, 8.0, False, t, breaks=data[:, 0])
    lin = ref.Linear(p)
    static = lin.forces(lin.at_rest(), np.zeros(4))
    for i, axle in enumerate(AXLES):
        row = next(r for r in rows if r["axle_group"] == axle)
        # the peak at the 1 ms points against the reference's at the same points (which stops
        # at the profile's nodes, the kinks)
        assert float(row["amplification"]) == pytest.approx(f[:, i].max() / static[i], rel=1e-3), axle
        assert float(row["amplification"]) > 1.05
    r = study(fmu_path, tmp_path / "x", "--roads", "file")
    assert r.returncode != 0 and "--profile-file" in r.stderr
