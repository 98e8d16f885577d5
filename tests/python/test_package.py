"""The `timbertruck` Python package as a user meets it: the README's example script runs, and
the studies' --help shows the user's options only (a launcher hides what it passes)."""

import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_readme_example_runs(fmu_path, our_bridge_fmu, master, capsys):
    text = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- example: tests/python/test_package.py runs this block -->\n```python\n(.*?)```", text, re.S).group(1)
    code = block.replace('"target/fmu/TimberTruck.fmu"', repr(fmu_path)).replace('"target/fmu/Bridge.fmu"', repr(our_bridge_fmu))
    code = code.replace('master = (', 'master = (').replace(', "timbertruck"\n', f", {master!r}\n")
    assert repr(master) in code, "the example names the paths it runs with"
    exec(compile(code, "README example", "exec"), {})
    out = capsys.readouterr().out
    daf = float(re.search(r"midspan DAF ([0-9.]+)", out).group(1))
    rear = float(re.search(r"largest truck rear force over the bump: ([0-9.]+) kN", out).group(1))
    # A 15 m span crossed at 20 m/s over a joint: a DAF above 1; the rear axle group (138 kN
    # static) at least doubles on the bump (the study's amplification there is 2.6-2.7).
    assert 1.0 < daf < 2.0 and rear > 2 * 138.0, out


def help_text(module, env):
    r = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True, text=True, env={**os.environ, **env})
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_help_shows_the_users_options_only(master):
    for module, cmd in (("timbertruck.bridge_study", "bridge"), ("timbertruck.montecarlo", "montecarlo")):
        plain = help_text(module, {})
        assert "--fmu" in plain and "--master" in plain and "--bridge-fmu" in plain
        launched = help_text(module, {"TIMBERTRUCK_PASSED": "--fmu,--bridge-fmu,--master", "TIMBERTRUCK_PROG": f"cargo xtask {cmd}"})
        assert launched.startswith(f"usage: cargo xtask {cmd}"), launched[:200]
        for flag in ("--fmu", "--bridge-fmu", "--master"):
            assert flag not in launched, (cmd, flag)
        assert "--out" in launched
    # Through the command: it passes --master, so its help leaves it out and names itself.
    r = subprocess.run([master, "bridge", "--help"], capture_output=True, text=True, env={**os.environ, "TIMBERTRUCK_PYTHON": sys.executable})
    assert r.returncode == 0 and r.stdout.startswith("usage: timbertruck bridge") and "--master" not in r.stdout, r.stdout[:300]
    assert "--fmu" in r.stdout


def test_the_readme_commands_for_the_grillage_run(fmu_path, our_bridge_fmu, master, tmp_path):
    """The README's grillage commands (load effects, two wheel lines), as written, and the
    figures it quotes."""
    import csv
    import json
    import shlex

    text = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- commands: tests/python/test_package.py runs these \(grillage\) -->\n```sh\n(.*?)```", text, re.S).group(1)
    env = {**os.environ, "TIMBERTRUCK_PYTHON": sys.executable}
    commands = [shlex.split(line) for line in block.strip().splitlines()]
    assert [c[:3] for c in commands] == [["cargo", "xtask", "modes"], ["cargo", "xtask", "bridge"]]
    for c in commands:
        args = [str(ROOT / a) if a.startswith("python/examples/") else a for a in c[3:]]
        fmus = [] if c[2] == "modes" else ["--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu]
        r = subprocess.run([master, c[2], *fmus, *args], cwd=tmp_path, capture_output=True, text=True, env=env, timeout=900)
        assert r.returncode == 0, (c, r.stderr[-3000:])
    doc = json.loads((tmp_path / "grillage.json").read_text())
    assert [e["name"] for e in doc["effects"]] == ["G1_mid", "G2_mid", "R1_left"] and len(doc["lines"]) == 2
    rows = list(csv.DictReader(open(tmp_path / "grillage-output" / "daf.csv")))
    best = {n: max(float(r[f"{n}_daf"]) for r in rows) for n in ("G1_mid", "G2_mid", "R1_left")}
    # as the README says: 1.13 for the girders' moments, 2.06 for the bearing (empty truck, joint)
    assert round(best["G1_mid"], 2) == round(best["G2_mid"], 2) == 1.13, best
    worst = max(rows, key=lambda r: float(r["R1_left_daf"]))
    assert round(best["R1_left"], 2) == 2.06 and (worst["deck"], worst["load"]) == ("joint", "none"), worst
    md = (tmp_path / "grillage-output" / "daf.md").read_text()
    assert "## Load effects" in md and "| G1_mid | moment | **1.132** |" in md
    assert {f"daf_effect_{n}.png" for n in best} <= {p.name for p in (tmp_path / "grillage-output").glob("*.png")}


def test_the_readme_commands_for_your_bridge_run(fmu_path, our_bridge_fmu, master, tmp_path):
    """The README's "Your bridge" commands, as written, through the `timbertruck` command (what
    `cargo xtask` starts, with the FMUs it passes), and the figures the README quotes."""
    import csv
    import json
    import shlex
    text = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- commands: tests/python/test_package.py runs these -->\n```sh\n(.*?)```", text, re.S).group(1)
    env = {**os.environ, "TIMBERTRUCK_PYTHON": sys.executable}
    commands = [shlex.split(line) for line in block.strip().splitlines()]
    assert [c[:3] for c in commands] == [["cargo", "xtask", "modes"], ["cargo", "xtask", "bridge"], ["cargo", "xtask", "montecarlo"]]
    for c in commands:
        args = [str(ROOT / a) if a.startswith("python/examples/") else a for a in c[3:]]
        fmus = [] if c[2] == "modes" else ["--fmu", fmu_path, "--bridge-fmu", our_bridge_fmu]
        r = subprocess.run([master, c[2], *fmus, *args], cwd=tmp_path, capture_output=True, text=True, env=env, timeout=900)
        assert r.returncode == 0, (c, r.stderr[-3000:])
        if c[2] == "modes":
            assert "skipped mode 5:" in r.stdout and r.stdout.count("along the path (axial") == 6, r.stdout
    doc = json.loads((tmp_path / "three_span.json").read_text())
    f = [m["f_hz"] for m in doc["modes"]]
    assert len(f) == 20 and round(f[0], 2) == 4.49 and round(f[-1]) == 240, f
    rows = list(csv.DictReader(open(tmp_path / "three-span-output" / "daf.csv")))
    best = lambda deck: max(float(r["daf"]) for r in rows if r["deck"] == deck)
    assert all(r["section_m"] == "25" for r in rows)
    # as the README says: at most 1.05 on the smooth deck, 1.08 over the joint (full, 25 m/s)
    joint = next(r for r in rows if r["deck"] == "joint" and r["load"] == "full" and r["speed_m_s"] == "25.0" and r["tyre"] == "linear")
    assert round(best("smooth"), 2) == 1.05 and round(float(joint["daf"]), 2) == 1.08 == round(best("joint"), 2), (best("smooth"), joint)
    assert "L = 21.7 m, as given" in (tmp_path / "three-span-output" / "daf.md").read_text()
    mc = list(csv.DictReader(open(tmp_path / "three-span-montecarlo" / "cases.csv")))
    spans = {r["span_m"] for r in mc}
    assert spans == {"0.0", "50.0"} and len(mc) == 2 * 3 * 3 * 3 * 10, (spans, len(mc))
    assert all(float(r["daf"]) > 1.0 for r in mc if r["span_m"] == "50.0")
    # one bridge: its DAF against speed (not against span)
    figures = {p.name for p in (tmp_path / "three-span-montecarlo").glob("*.png")}
    assert figures == {"daf_vs_speed.png", "peak_load_distribution.png"}, figures
