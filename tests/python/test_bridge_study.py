"""`timbertruck bridge` (timbertruck.bridge_study): the bridge's midspan DAF from coupled runs,
against the monolithic truck + beam solution, and the effect of the lift-off tyre."""

import csv
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import coupling as cp

from timbertruck import bridge_study as bs

ROOT = pathlib.Path(__file__).resolve().parents[2]
BEAM = cp.Beam()
COMMAND = [sys.executable, "-m", "timbertruck.bridge_study"]


def run_case(fmus, beam, load, v, deck, liftoff, h, scheme):
    """One case of the product's table through the Python master (the independent check),
    with the tests' own figures."""
    return cp.summary(cp.cosimulate(*fmus, beam, bs.deck_truck(beam, load, v, deck, liftoff), h, scheme), beam, h)


def product_case(master, fmu_path, bridge_fmu, beam, load, v, deck, liftoff, h=1e-3):
    """One case through the product: the native master and the study's summary."""
    res = bs.run_native(master, fmu_path, bridge_fmu, 1, [("c", beam, bs.convoy(bs.deck_truck(beam, load, v, deck, liftoff), 1, 0.0), h, "iterated")])
    rs, st = res["c"]
    return bs.summarize(rs[0], st[0], h)


@pytest.fixture(scope="module")
def fmus(model_description, unzipped, bridge):
    return (model_description, unzipped), bridge


@pytest.mark.parametrize("deck,load,speed", [("smooth", 0.5, 15.0), ("joint", 1.0, 25.0), ("bump", 0.0, 25.0)])
def test_linear_daf_equals_the_monolithic_one(master, fmu_path, our_bridge_fmu, deck, load, speed):
    r = product_case(master, fmu_path, our_bridge_fmu, BEAM, load, speed, deck, False)
    truck = bs.deck_truck(BEAM, load, speed, deck, False)
    t = np.arange(int(round(cp.passage_time(BEAM, truck) / 1e-3)) + 1) * 1e-3
    mid, _ = cp.monolithic(BEAM, truck, t)
    # the static reference from reference.py's equilibrium, not from the FMU
    loads, offsets = cp.reference_static_loads(truck)
    x = speed * t[:, None] - offsets
    daf = np.max(mid) / np.max(cp.static_midspan(BEAM, loads[None, :], x))
    print(f"{deck} deck, load {load}, {speed} m/s: coupled DAF {r['daf']:.6f}, monolithic {daf:.6f}")
    assert abs(r["daf"] - daf) < 1e-3 * daf, (r["daf"], daf)
    assert r["daf"] > 1.0


@pytest.mark.parametrize("load,speed", [(0.0, 20.0), (1.0, 25.0)])
def test_liftoff_coupling_against_the_monolithic_unilateral_tyre(fmus, load, speed):
    """After the bump wheels leave the deck: the coupled run (the FMU locates lift-off and
    landing) against the monolithic ODE with the tyre force max(0, k·(z − y))."""
    truck = bs.deck_truck(BEAM, load, speed, "bump", True)
    r = cp.cosimulate(*fmus, BEAM, truck, 1e-3, "iterated")
    mid, F = cp.monolithic(BEAM, truck, r.t)
    assert np.any(~r.contact), "the case must lift a wheel"
    err = np.max(np.abs(r.w_mid - mid)) / np.max(mid)
    ferr = np.max(np.abs(r.F - F)) / np.max(r.static_loads)
    same_contact = np.mean(r.contact == (F > 0.0))
    print(f"lift-off, load {load}, {speed} m/s: midspan {err:.2e}, forces {ferr:.2e}, contact agrees in {same_contact:.4%}")
    assert err < 1e-3 and ferr < 2e-3, (err, ferr)
    assert same_contact > 0.995


def test_liftoff_changes_the_daf_only_where_a_wheel_leaves_the_deck(master, fmu_path, our_bridge_fmu):
    run = lambda *a: product_case(master, fmu_path, our_bridge_fmu, BEAM, *a)
    smooth = [run(0.0, 25.0, "smooth", lo) for lo in (False, True)]
    assert max(smooth[1]["time_off_deck_ms"]) == 0.0
    assert smooth[0]["daf"] == pytest.approx(smooth[1]["daf"], rel=1e-12)
    bump = [run(0.0, 20.0, "bump", lo) for lo in (False, True)]
    assert max(bump[1]["time_off_deck_ms"]) > 10.0
    assert abs(bump[1]["daf"] - bump[0]["daf"]) > 0.01 * bump[0]["daf"], (bump[0]["daf"], bump[1]["daf"])


def test_the_command_writes_the_table(master, fmu_path, our_bridge_fmu, model_description, unzipped, our_bridge, tmp_path):
    out = tmp_path / "native"
    r = subprocess.run([master, "bridge", "--fmu", fmu_path, "--bridge-fmu",
                        our_bridge_fmu, "--out", str(out), "--loads", "full,none", "--speeds", "20", "--decks", "bump",
                        "--jobs", "2"], capture_output=True, text=True, env={**os.environ, "TIMBERTRUCK_PYTHON": sys.executable})
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out / "daf.csv")))
    assert len(rows) == 4
    md = (out / "daf.md").read_text()
    assert "| full, linear |" in md and "| none, lift-off |" in md and "off " in md
    # The page opens with the largest amplification per deck and load, then its figure.
    assert md.index("## Largest amplification at midspan") < md.index("![DAF against speed, bump deck](daf_bump.png)") < md.index("## The runs")
    worst = max(rows, key=lambda x: float(x["daf"]))
    assert f"| bump | {worst['load']} | **{float(worst['daf']):.3f}** |" in md, md[:600]
    assert (out / "daf_bump.png").stat().st_size > 10_000
    from fmpy.ssp.ssd import read_ssd
    assert len(read_ssd(str(out / "TruckOnBridge.ssp")).system.elements) == 2
    # The native master's table row by row against the Python master of the tests.
    for row in rows:
        ref_row = run_case(((model_description, unzipped), our_bridge), BEAM, float(row["load_fraction"]), 20.0, "bump",
                           row["tyre"] == "lift-off", 1e-3, "iterated")
        # (daf.csv has 6 decimals; the static reference is the master's closed form against the
        # tests' own, equal to rounding)
        assert row["daf"] == f"{ref_row['daf']:.6f}", (row, ref_row["daf"])
        assert row["max_dynamic_midspan_mm"] == f"{ref_row['max_dynamic_mm']:.6f}", row
        assert [row[f"max_F{i}_on_span_kN"] for i in range(1, 5)] == [f"{x:.4f}" for x in ref_row["max_force_on_span_kN"]]


@pytest.mark.parametrize("args,message", [
    (["--speeds", "-5"], "'-5' must be > 0"),
    (["--loads", "2"], "'2' is outside [0, 1]"),
    (["--decks", "cobbles"], "'cobbles' is not one of"),
    (["--EI", "0"], "--EI: 0.0 must be > 0"),
    (["--liftoff", "maybe"], "invalid choice"),
])
def test_bad_options_fail_before_any_simulation(master, fmu_path, bridge_fmu, tmp_path, args, message):
    r = subprocess.run([*COMMAND, "--fmu", fmu_path, "--bridge-fmu", bridge_fmu, "--master", master, "--out", str(tmp_path / "x"), *args],
                       capture_output=True, text=True)
    assert r.returncode == 2 and message in r.stderr, r.stderr
    assert not (tmp_path / "x").exists()


def test_load_effects_and_the_moment_envelope(master, fmu_path, our_bridge_fmu, tmp_path):
    """`--envelope 3` on the beam: the moment at the quarter points. The master's static
    moment history equals equilibrium's of the static axle loads at the history's positions
    (written here); envelope.csv holds the extremes over the runs of those and of the dynamic
    moments; daf.csv's NAME_daf is the design's DAF of each run's histories."""
    from timbertruck import vbi

    out = tmp_path / "env"
    grid = ["--loads", "full", "--speeds", "15,25", "--decks", "smooth,joint", "--liftoff", "off"]
    r = subprocess.run([master, "bridge", "--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu, "--out", str(out), *grid,
                        "--envelope", "3", "--no-plots"], capture_output=True, text=True, env={**os.environ, "TIMBERTRUCK_PYTHON": sys.executable})
    assert r.returncode == 0, r.stderr
    env = list(csv.DictReader(open(out / "envelope.csv")))
    rows = list(csv.DictReader(open(out / "daf.csv")))
    names = ["M_x2.5", "M_x5", "M_x7.5"]
    assert [e["effect"] for e in env] == names and [e["section_m"] for e in env] == ["2.5", "5", "7.5"]
    beam = vbi.Beam.from_fmu(our_bridge_fmu, sections=3)
    runs = [(f"c{k}", beam, bs.convoy(bs.deck_truck(beam, 1.0, v, d, False), 1, 0.0), 1e-3, "iterated")
            for k, (d, v) in enumerate([(d, v) for d in ("smooth", "joint") for v in (15.0, 25.0)])]
    res = bs.run_native(master, fmu_path, our_bridge_fmu, 1, runs)
    extremes = {n: [-np.inf, -np.inf, np.inf, np.inf] for n in names}
    for (name, *_), row in zip(runs, rows):
        h = res[name][0][0]
        a = h.x - beam.x0
        for n, s in zip(names, (2.5, 5.0, 7.5)):
            on = (a >= 0) & (a <= beam.L)
            il = np.where(a <= s, a * (beam.L - s) / beam.L, s * (beam.L - a) / beam.L)
            static = np.sum(np.where(on, il * h.static_loads[None, :], 0.0), axis=1)
            dyn, st = h.effects[n]
            assert np.max(np.abs(st - static)) <= 1e-9 * np.max(static), n
            assert float(row[f"{n}_daf"]) == pytest.approx(vbi.effect_daf(dyn, st)[2], rel=1e-8)
            e = extremes[n]
            extremes[n] = [max(e[0], dyn.max()), max(e[1], st.max()), min(e[2], dyn.min()), min(e[3], st.min())]
    for e in env:
        got = [float(e[k]) for k in ("max_dynamic_N.m", "max_static_N.m", "min_dynamic_N.m", "min_static_N.m")]
        assert got == pytest.approx(extremes[e["effect"]], rel=1e-8, abs=1e-6), e
    # the largest static moment of the 74 t truck near midspan, and amplified by the joint
    assert float(env[1]["max_static_N.m"]) > 3e5 and float(env[1]["max_dynamic_N.m"]) > float(env[1]["max_static_N.m"])
    md = (out / "daf.md").read_text()
    assert "## Moment envelope" in md and "| M_x5 | 5 |" in md
