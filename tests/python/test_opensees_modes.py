"""`timbertruck modes --opensees`: a bridge's modes from the user's openseespy model.

- Continuous beams (two and three unequal spans): the frequencies it writes against the exact
  Euler–Bernoulli frequencies of a beam continuous over simple supports (the characteristic
  determinant of the spans' closed-form solutions, solved here), and its shapes
  mass-normalised (∫μφ² dx = 1 over the path, the trapezoidal rule being the lumped mass).
- A 3D model whose first modes are lateral and torsional: those are skipped and listed, the
  vertical ones kept; `--vertical-dof` selects the other plane.
- The mass normalisation check acts: eigenvectors scaled behind its back are rescaled.
- Bad input is refused with the problem named.
"""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

pytest.importorskip("openseespy.opensees", reason="openseespy is not installed (tests/python/requirements.txt)")

E, WIDTH, DEPTH, DENSITY = 35e9, 7.0, 0.8, 2500.0
EI, MU = E * WIDTH * DEPTH ** 3 / 12, DENSITY * WIDTH * DEPTH


def continuous_beam_frequencies(spans, ei, mu, n):
    """The first n natural frequencies (Hz) of an Euler–Bernoulli beam continuous over simple
    supports, pinned at both ends: per span w = A sin βs + B cos βs + C sinh βs + D cosh βs;
    w = 0 at every support, slope and moment continuous over the piers, no moment at the
    ends; the determinant of those 4·spans conditions vanishes at ω = β²√(EI/μ). (C and D are
    scaled by 1/cosh βL, which keeps the entries O(1) and moves no zero.)"""
    spans = [float(s) for s in spans]

    def det(beta):
        return np.linalg.det(conditions(spans, beta))

    betas, db = [], 0.002 / max(spans)
    b, d0 = db / 2, det(db / 2)
    while len(betas) < n:
        d1 = det(b + db)
        if d0 * d1 < 0:
            betas.append(brentq(det, b, b + db, xtol=1e-15))
        b, d0 = b + db, d1
    return np.array([beta ** 2 * math.sqrt(ei / mu) / (2 * math.pi) for beta in betas])


def conditions(spans, beta):
    """The 4·spans conditions of `continuous_beam_frequencies` on (A, B, C, D) per span."""
    ns = len(spans)
    if True:
        a = np.zeros((4 * ns, 4 * ns))
        r = 0
        for i, span in enumerate(spans):
            b, k = beta * span, 4 * i
            s, c, sh, ch, e = math.sin(b), math.cos(b), math.tanh(b), 1.0, 1.0 / math.cosh(b)
            a[r, k + 1], a[r, k + 3] = 1.0, e                      # w(0) = 0
            r += 1
            a[r, k:k + 4] = [s, c, sh, ch]                         # w(L) = 0
            r += 1
            if i == 0:
                a[r, k + 1], a[r, k + 3] = -1.0, e                 # w''(0) = 0 at the left end
                r += 1
            if i == ns - 1:
                a[r, k:k + 4] = [-s, -c, sh, ch]                   # w''(L) = 0 at the right end
                r += 1
            else:
                e1 = 1.0 / math.cosh(beta * spans[i + 1])
                a[r, k:k + 4] = [c, -s, ch, sh]                    # w' continuous over the pier
                a[r, k + 4], a[r, k + 6] = -1.0, -e1
                r += 1
                a[r, k:k + 4] = [-s, -c, sh, ch]                   # w'' continuous over the pier
                a[r, k + 5], a[r, k + 7] = 1.0, -e1
                r += 1
        return a


def continuous_beam_mode(spans, ei, mu, f_hz):
    """The closed-form mode of frequency f_hz: its shape w(x) and curvature w''(x) (callables
    of x along the beam), mass-normalised (∫μw² dx = 1); the sign is arbitrary."""
    beta = (2 * math.pi * f_hz / math.sqrt(ei / mu)) ** 0.5
    beta = brentq(lambda b: np.linalg.det(conditions(spans, b)), beta * (1 - 1e-6), beta * (1 + 1e-6), xtol=1e-15)
    coef = np.linalg.svd(conditions(spans, beta))[2][-1]
    starts = np.concatenate([[0.0], np.cumsum(spans)])

    def parts(x, d2):
        i = min(int(np.searchsorted(starts, x, side="right")) - 1, len(spans) - 1)
        s, e = beta * (x - starts[i]), 1.0 / math.cosh(beta * spans[i])
        a, b, c, d = coef[4 * i:4 * i + 4]
        if d2:
            return beta ** 2 * (-a * math.sin(s) - b * math.cos(s) + e * (c * math.sinh(s) + d * math.cosh(s)))
        return a * math.sin(s) + b * math.cos(s) + e * (c * math.sinh(s) + d * math.cosh(s))

    grid = np.linspace(0.0, sum(spans), 20001)
    norm = math.sqrt(np.trapezoid([mu * parts(x, False) ** 2 for x in grid], grid))
    return (lambda x: parts(x, False) / norm), (lambda x: parts(x, True) / norm)


def beam_script(spans, ei, mu, element=0.25, ndm=2, lateral_ratio=0.3, torsion=True):
    """An openseespy script of a beam continuous over simple supports: node 1 at x = 0 to the
    last node at the end, one element per `element` m, lumped mass. 3D: vertical bending EI
    (about local y, local z = global z), lateral bending lateral_ratio·EI, torsion restrained
    at the supports with a rotary mass (torsional modes that do not move the centreline)."""
    return f"""
import openseespy.opensees as ops
spans, ei, mu, h, ndm = {list(spans)!r}, {ei!r}, {mu!r}, {element!r}, {ndm}
ops.wipe()
ops.model('basic', '-ndm', ndm, '-ndf', 3 if ndm == 2 else 6)
x, sup = [0.0], [0.0]
for s in spans:
    n = round(s / h)
    x += [sup[-1] + s * (i + 1) / n for i in range(n)]
    sup.append(sup[-1] + s)
for t, xi in enumerate(x, start=1):
    on = any(abs(xi - s) < 1e-9 for s in sup)
    if ndm == 2:
        ops.node(t, xi, 0.0)
        if on:
            ops.fix(t, 1 if t == 1 else 0, 1, 0)
    else:
        ops.node(t, xi, 0.0, 0.0)
        if {torsion!r}:
            ops.mass(t, 0.0, 0.0, 0.0, mu * 1.5 ** 2 * h, 0.0, 0.0)
        if on:
            ops.fix(t, 1 if t == 1 else 0, 1, 1, 1, 0, 0)
if ndm == 2:
    ops.geomTransf('Linear', 1)
else:
    ops.geomTransf('Linear', 1, 0.0, 0.0, 1.0)
for t in range(1, len(x)):
    if ndm == 2:
        ops.element('elasticBeamColumn', t, t, t + 1, 1.0, {E!r}, ei / {E!r}, 1, '-mass', mu)
    else:
        ops.element('elasticBeamColumn', t, t, t + 1, 1.0, {E!r}, {E!r} / 2.4, 0.05 * ei / {E!r}, ei / {E!r},
                    {lateral_ratio!r} * ei / {E!r}, 1, '-mass', mu)
if __name__ == '__main__':
    raise SystemExit('an analysis of the user: not run by timbertruck modes')
"""


def run_modes(tmp_path, script_text, *args, name="bridge"):
    script = tmp_path / f"{name}.py"
    script.write_text(script_text)
    out = tmp_path / f"{name}.json"
    r = subprocess.run([sys.executable, "-m", "timbertruck.modes", "--opensees", str(script), "--out", str(out), *args],
                       capture_output=True, text=True)
    return r, (json.loads(out.read_text()) if r.returncode == 0 else None)


def nodes_of(spans, element=0.25):
    return f"1:{1 + sum(round(s / element) for s in spans)}"


# The model's frequencies against the exact ones: its element stiffness is exact, its mass
# lumped, an error that grows as (βh)⁴ with the mode: 4.3e-7 measured on the eighth mode with
# 0.25 m elements, 1.1e-6 on the fifth vertical mode of the 3D model's 0.5 m elements (the
# issue allows 0.5 %); 5e-6 bounds both (the discretisation's, not the code's, error).
FREQ_TOL = 5e-6


@pytest.mark.parametrize("spans", [(20.0, 25.0), (16.0, 22.0, 16.0)])
def test_continuous_beam_frequencies_and_normalisation(tmp_path, spans):
    r, doc = run_modes(tmp_path, beam_script(spans, EI, MU), "--nodes", nodes_of(spans), "--modes", "8", "--zeta", "0.02")
    assert r.returncode == 0, r.stderr
    f = np.array([m["f_hz"] for m in doc["modes"]])
    exact = continuous_beam_frequencies(spans, EI, MU, 8)
    err = np.max(np.abs(f / exact - 1))
    print(f"\n{spans}: f {np.round(f, 4).tolist()} Hz; exact {np.round(exact, 4).tolist()}; largest error {err:.1e}")
    assert err < FREQ_TOL, (f, exact)
    x = np.array(doc["x_m"])
    assert x[0] == 0.0 and abs(x[-1] - sum(spans)) < 1e-9 and np.all(np.diff(x) > 0)
    phi = np.array([m["shape"] for m in doc["modes"]])
    gram = np.array([[np.trapezoid(MU * a * b, x) for b in phi] for a in phi])
    # the trapezoidal rule on the nodes is the lumped mass matrix: identity to rounding
    assert np.max(np.abs(gram - np.eye(8))) < 1e-9, gram
    assert all(m["zeta"] == 0.02 for m in doc["modes"])
    # zero at every support, the largest value of each mode positive (the sign rule)
    for s in np.cumsum((0.0,) + tuple(spans)):
        assert np.max(np.abs(phi[:, np.argmin(np.abs(x - s))])) < 1e-12
    assert all(p[np.argmax(np.abs(p))] > 0 for p in phi)
    assert "mass normalisation checked" in doc["source"]
    # the beam's axial modes (area 1 m²: the first near 9 Hz) are the 2D model's others
    skipped = [line for line in r.stdout.splitlines() if "skipped" in line]
    assert skipped and all("along the path" in s for s in skipped), r.stdout


def test_whole_deck_with_two_wheel_lines_equals_the_half_deck(tmp_path):
    spans = (20.0, 25.0)
    _, whole = run_modes(tmp_path, beam_script(spans, EI, MU), "--nodes", nodes_of(spans), "--modes", "4", "--zeta", "0.02",
                         "--wheel-lines", "2", name="whole")
    _, half = run_modes(tmp_path, beam_script(spans, EI / 2, MU / 2), "--nodes", nodes_of(spans), "--modes", "4", "--zeta", "0.02",
                        name="half")
    for a, b in zip(whole["modes"], half["modes"]):
        assert abs(a["f_hz"] / b["f_hz"] - 1) < 1e-12
        assert np.max(np.abs(np.array(a["shape"]) - b["shape"])) < 1e-9 * np.max(np.abs(b["shape"]))


def test_a_3d_model_gets_its_lateral_and_torsional_modes_skipped(tmp_path):
    spans = (20.0, 25.0)
    script = beam_script(spans, EI, MU, element=0.5, ndm=3, lateral_ratio=0.3)
    r, doc = run_modes(tmp_path, script, "--nodes", nodes_of(spans, 0.5), "--modes", "5", "--zeta", "0.02")
    assert r.returncode == 0, r.stderr
    vertical = continuous_beam_frequencies(spans, EI, MU, 5)
    lateral = continuous_beam_frequencies(spans, 0.3 * EI, MU, 12)
    f = np.array([m["f_hz"] for m in doc["modes"]])
    print(f"\n3D: vertical frequencies within {np.max(np.abs(f / vertical - 1)):.1e}")
    assert np.max(np.abs(f / vertical - 1)) < FREQ_TOL, (f, vertical)
    skipped = [line for line in r.stdout.splitlines() if "skipped" in line]
    print("\n" + r.stdout)
    lat = [float(s.split(":")[1].split("Hz")[0]) for s in skipped if "lateral" in s]
    # every lateral frequency below the fifth vertical one is skipped, as lateral
    below = lateral[lateral < f[-1]]
    assert len(lat) == len(below) and len(below) >= 3 and np.allclose(lat, below, rtol=1e-3), (lat, below)
    assert any("no translation" in s for s in skipped), "the torsional modes"
    # The other plane on request: with y as the vertical DOF the lateral modes are kept.
    r2, doc2 = run_modes(tmp_path, script, "--nodes", nodes_of(spans, 0.5), "--modes", "3", "--zeta", "0.02",
                         "--vertical-dof", "2", name="y")
    assert r2.returncode == 0, r2.stderr
    assert np.allclose([m["f_hz"] for m in doc2["modes"]], lateral[:3], rtol=FREQ_TOL)


def test_the_mass_normalisation_check_rescales_what_is_off(tmp_path, monkeypatch):
    """The check reads the model's mass matrix: eigenvectors scaled by 1.5 behind its back are
    reported and rescaled to the unscaled shapes."""
    import openseespy.opensees as ops
    from timbertruck import modes
    spans = (20.0, 25.0)
    script = tmp_path / "m.py"
    script.write_text(beam_script(spans, EI, MU))
    good, _, _ = modes.extract(script, nodes_of(spans), 3, 0.02)
    real = ops.nodeEigenvector
    monkeypatch.setattr(ops, "nodeEigenvector", lambda *a: 1.5 * real(*a))
    said = []
    off, _, _ = modes.extract(script, nodes_of(spans), 3, 0.02, log=said.append)
    assert len(said) == 3 and all("φᵀMφ = 2.25" in s and "rescaled" in s for s in said), said
    for a, b in zip(good["modes"], off["modes"]):
        assert np.max(np.abs(np.array(a["shape"]) - b["shape"])) < 1e-12 * np.max(np.abs(a["shape"]))


@pytest.mark.parametrize("args,needle", [
    (["--nodes", "1:500"], "not in the model"),
    (["--nodes", "1:10,5"], "listed more than once"),
    (["--nodes", "1"], "at least 2 nodes"),
    (["--nodes", "1:x"], "neither a node tag nor a range"),
    (["--modes", "0"], "1 to 100 modes"),
    (["--modes", "101"], "1 to 100 modes"),
    (["--zeta", "1.2"], "lies in [0, 1)"),
    (["--zeta", "0.02,0.03"], "2 values for 4 modes"),
    (["--vertical-dof", "3"], "a translational DOF of this 2D model is 1 to 2"),
    (["--wheel-lines", "0"], "--wheel-lines 0"),
])
def test_bad_input_is_refused_with_the_problem_named(tmp_path, args, needle):
    spans = (10.0,)
    base = {"--nodes": nodes_of(spans), "--modes": "4", "--zeta": "0.02"}
    for k, v in zip(args[::2], args[1::2]):
        base[k] = v
    r, _ = run_modes(tmp_path, beam_script(spans, EI, MU), *[s for kv in base.items() for s in kv])
    assert r.returncode == 2 and needle in r.stderr, r.stderr


def test_a_model_without_mass_or_nodes_is_refused(tmp_path):
    r, _ = run_modes(tmp_path, "import openseespy.opensees as ops\nops.wipe()\n", "--nodes", "1:3", "--modes", "1", "--zeta", "0")
    assert r.returncode == 2 and "built no nodes" in r.stderr, r.stderr
    massless = beam_script((10.0,), EI, MU).replace("'-mass', mu", "'-mass', 0.0")
    r, _ = run_modes(tmp_path, massless, "--nodes", nodes_of((10.0,)), "--modes", "2", "--zeta", "0")
    assert r.returncode == 2 and "does the model have mass" in r.stderr, r.stderr


def test_a_model_that_moves_as_a_rigid_body_is_refused(tmp_path):
    # the beam on one support only: it rotates about it freely (λ = 0)
    one_support = beam_script((10.0,), EI, MU).replace("on = any(abs(xi - s) < 1e-9 for s in sup)", "on = t == 1")
    r, _ = run_modes(tmp_path, one_support, "--nodes", nodes_of((10.0,)), "--modes", "2", "--zeta", "0")
    assert r.returncode == 2 and ("rigid" in r.stderr), r.stderr


def test_load_effects_against_pycba_and_the_closed_form_modes(tmp_path):
    """`--moment`, `--shear`, `--reaction` on a two-span continuous beam (12 + 16 m): the
    influence lines of the hogging moment over the pier, the moment and the shear at the
    second span's x = 20 m and the pier's reaction against pycba's (PyPI's continuous beam
    analysis); each mode's value of the moments against EI·φ'' of the closed-form mode."""
    pycba = pytest.importorskip("pycba", reason="pycba is not installed (tests/python/requirements.txt)")
    spans = (12.0, 16.0)
    r, doc = run_modes(
        tmp_path, beam_script(spans, EI, MU), "--nodes", nodes_of(spans), "--modes", "6", "--zeta", "0.02",
        "--moment", "M_pier=48:j", "--moment", "80:j", "--shear", "80:j", "--reaction", "49",
    )
    assert r.returncode == 0, r.stderr
    names = [e["name"] for e in doc["effects"]]
    assert names == ["M_pier", "M_e80j", "V_e80j", "R_n49"], names
    assert [e["kind"] for e in doc["effects"]] == ["moment", "moment", "shear", "reaction"]
    assert doc["effects"][0]["at_m"] == 12.0 and doc["effects"][1]["at_m"] == 20.0 and "at_m" not in doc["effects"][2]
    x = np.array(doc["x_m"])
    ils = pycba.InfluenceLines(list(spans), EI, [-1, 0, -1, 0, -1, 0])
    ils.create_ils(step=0.25)
    for e, (poi, quantity) in zip(doc["effects"], [(12.0, "M"), (20.0, "M"), (20.0, "V"), (12.0, "R")]):
        at, theirs = ils.get_il(poi, quantity)
        ours = np.interp(at, x, e["influence"])
        err = float(np.max(np.abs(ours - theirs))) / float(np.max(np.abs(theirs)))
        print(f"\n{e['name']}: influence line against pycba's {quantity} at {poi} m: {err:.1e} of its peak")
        # Both exact at the nodes for an Euler–Bernoulli beam: 3e-12 measured (the solves'
        # rounding; pycba's shear takes a load on the section as right of it, as the end j
        # of the element left of it does).
        assert err < 1e-9, e["name"]
    # The hogging moment over the pier under a load in the first span: 1.76 N·m per N at most.
    assert min(doc["effects"][0]["influence"]) < -1.7
    for k, m in enumerate(doc["modes"]):
        w, w2 = continuous_beam_mode(spans, EI, MU, m["f_hz"])
        sign = 1.0 if w(x[np.argmax(np.abs(m["shape"]))]) * max(m["shape"], key=abs) > 0 else -1.0
        for e, at in ((0, 12.0), (1, 20.0)):
            exact = sign * EI * w2(at)
            scale = EI * max(abs(w2(s)) for s in np.linspace(0, 28, 281))
            err = abs(m["effects"][e] - exact) / scale
            print(f"mode {k + 1} ({m['f_hz']:.3f} Hz), {doc['effects'][e]['name']}: {m['effects'][e]:.6g} vs EI·φ'' {exact:.6g}: {err:.1e}")
            # The lumped-mass model's moment is piecewise linear between its nodes' inertial
            # point loads, the beam's is smooth: they differ at a node within a span by about
            # (βh)²/12 of the mode's moments, h = 0.25 m (measured 2.6e-4 on the first mode to
            # 1.8e-3 on the fifth, 0.09 and 0.08 of (βh)²), less over the pier (1e-8 to 2e-6).
            beta_h = 0.25 * math.sqrt(2 * math.pi * m["f_hz"] / math.sqrt(EI / MU))
            assert err < beta_h ** 2 / 8, (k, e, err, beta_h)
