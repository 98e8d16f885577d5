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
