"""Load effects and wheel lines of a bridge by modes against OpenSees itself.

- A two-span continuous beam (2 × 15 m, the whole deck: both wheel lines): the product's path
  (`timbertruck modes --moment` writes the file, the native master couples TimberTruck.fmu
  with Bridge.fmu on it) against a direct time-domain coupling with OpenSees written here,
  on the hogging moment over the pier from the element's end forces each step, with 10 and
  with 20 modes; the mode-displacement sum Σ e_j·η_j of the same run (recomputed here from
  the history and the file) is worse.
- Two wheel lines on a two-girder grillage (python/examples/two_girder_grillage.py): a
  symmetric deck with both lines loaded at mirror positions equals a one-line model of half
  the deck (one girder carrying half of each load); an asymmetric deck (girders of different
  stiffness) against the direct OpenSees coupling with half of each axle-group force on each
  girder, on each girder's midspan moment.

The direct coupling: OpenSees' Newmark integrator (average acceleration) with Rayleigh
damping whose ζ per mode the file carries, the truck FMU's forces as moving point loads on the
elements every step (Gauss–Seidel as the native master's), the deck displacement under each
axle (the elements' Hermite shapes, the mean of the lines) back to the truck. What differs
and the tolerances bound: the file's modes against all of the model's (the mode-acceleration
method makes the static part exact), Newmark's period error and its trapezoidal load against
Bridge.fmu's exact modal step with the load held over the step.
"""

import json
import math
import pathlib
import runpy
import sys

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from helpers import Slave
from timbertruck import bridge_study, modes, vbi

ops = pytest.importorskip("openseespy.opensees", reason="openseespy is not installed (tests/python/requirements.txt)")

ROOT = pathlib.Path(__file__).resolve().parents[2]
GRILLAGE = ROOT / "python" / "examples" / "two_girder_grillage.py"
X0, H, ZETA = 20.0, 1e-3, 0.02
SPANS = (15.0, 15.0)
PIER_ELEMENT = 60  # nodes 1..121 every 0.25 m; element 60 ends on the pier, node 61


def rayleigh(f1, f2, zeta):
    """Rayleigh damping C = a0·M + a1·K with ζ at f1 and f2 (Hz); a mode of circular frequency
    ω then has ζ = a0/(2ω) + a1·ω/2 (classical damping: the file carries it exactly)."""
    w1, w2 = 2 * math.pi * f1, 2 * math.pi * f2
    return 2 * zeta * w1 * w2 / (w1 + w2), 2 * zeta / (w1 + w2)


def two_span_script(tmp):
    from test_opensees_modes import EI, MU, beam_script

    p = tmp / "two_span.py"
    p.write_text(beam_script(SPANS, EI, MU))
    return p


def grillage_script(tmp, ei2_ratio):
    """The example grillage, girder 2's stiffness × ei2_ratio."""
    p = tmp / f"grillage_{ei2_ratio:g}.py"
    p.write_text(
        f"import sys\nsys.path.insert(0, {str(GRILLAGE.parent)!r})\nimport two_girder_grillage as g\n"
        f"g.build(ei2={ei2_ratio!r} * g.E * g.GIRDER_I)\n"
    )
    return p


def truck():
    # the report's expansion joint (30 mm step) at the bridge's entrance, full load, 20 m/s
    return vbi.Truck(Vx=20.0, load_fraction=1.0, tyre_liftoff=False, road_profile=2, step_x=X0)


def product_run(master, fmu, bridge_fmu, modes_file):
    beam = vbi.Beam.from_modes(bridge_fmu, modes_file, x0=X0)
    out = bridge_study.run_native(master, fmu, bridge_fmu, 1, [("c", beam, [(truck(), 0.0)], H, "gauss-seidel")])
    return out["c"][0][0]


class Deck:
    """An openseespy model stepped by Newmark with moving point loads on its wheel lines: each
    line a list of node tags whose segment from node k to the next is element k (both models
    here number so); `share` of each force on each line; 2D (vertical y, rotation z) or 3D
    (vertical z, rotation about y)."""

    def __init__(self, script, lines, share, damping):
        runpy.run_path(str(script), run_name="__opensees_test__")
        self.lines, self.share = lines, share
        self.ndm = len(ops.nodeCoord(lines[0][0]))
        self.x = np.array([ops.nodeCoord(t)[0] - ops.nodeCoord(lines[0][0])[0] for t in lines[0]])
        ops.rayleigh(damping[0], 0.0, damping[1], 0.0)
        ops.timeSeries("Constant", 1)
        ops.constraints("Transformation")
        ops.numberer("RCM")
        ops.system("BandGeneral")
        ops.algorithm("Linear")
        ops.integrator("Newmark", 0.5, 0.25)
        ops.analysis("Transient")
        self.pattern = False

    def where(self, s):
        e = int(np.clip(np.searchsorted(self.x, s, side="right") - 1, 0, len(self.x) - 2))
        return e, (s - self.x[e]) / (self.x[e + 1] - self.x[e])

    def step(self, forces, positions, h):
        if self.pattern:
            ops.remove("loadPattern", 1)
        ops.pattern("Plain", 1, 1)
        for f, s in zip(forces, positions):
            if 0.0 <= s <= self.x[-1]:
                e, xi = self.where(s)
                for line in self.lines:
                    p = -self.share * f
                    args = (p, xi) if self.ndm == 2 else (0.0, p, xi)  # 3D: local z is up
                    ops.eleLoad("-ele", line[e], "-type", "-beamPoint", *args)
        self.pattern = True
        assert ops.analyze(1, h) == 0, "OpenSees' transient step failed"

    def displacement(self, s):
        """The mean over the lines of the upward displacement at s: the element's cubic
        Hermite shape of its end displacements and slopes."""
        if not 0.0 <= s <= self.x[-1]:
            return 0.0
        e, xi = self.where(s)
        le = self.x[e + 1] - self.x[e]
        v_dof, r_dof, slope = (2, 3, 1.0) if self.ndm == 2 else (3, 5, -1.0)  # θy = −dw/dx
        h = (1 - 3 * xi**2 + 2 * xi**3, le * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, le * (-(xi**2) + xi**3))
        w = 0.0
        for line in self.lines:
            a, b = line[e], line[e + 1]
            w += h[0] * ops.nodeDisp(a, v_dof) + h[1] * slope * ops.nodeDisp(a, r_dof)
            w += h[2] * ops.nodeDisp(b, v_dof) + h[3] * slope * ops.nodeDisp(b, r_dof)
        return w / len(self.lines)


def sagging_at_end_j(element, ndm):
    """The sagging moment at end j of an element along +x, from its global end forces (on the
    element): 2D Mz_j; 3D −My_j (the axis x × z = −y)."""
    f = ops.eleForce(element)
    return f[5] if ndm == 2 else -f[10]


def direct_run(model_description, unzipped, deck, t_end, effects):
    """Gauss–Seidel: the truck steps on the deck displacement at t_k, OpenSees then on the
    truck's forces and positions at t_k+1; returns each effect's history (first row: at rest)."""
    tr = Slave(model_description, unzipped, "truck")
    try:
        tr.init_with(truck().values())
        tF, tX, tZ = (tr.refs([f"{v}{i}" for i in range(1, 5)]) for v in ("F", "x", "z"))
        w = [0.0] * 4
        out = [[0.0] * len(effects)]
        for k in range(int(round(t_end / H))):
            tr.fmu.setReal(tZ, w)
            tr.fmu.doStep(k * H, H)
            f, x = tr.fmu.getReal(tF), tr.fmu.getReal(tX)
            s = [xi - X0 for xi in x]
            deck.step(f, s, H)
            w = [deck.displacement(si) for si in s]
            out.append([e() for e in effects])
        return np.array(out)
    finally:
        tr.close()


def mode_displacement_sum(result, doc, name):
    """Σ e_j·η_j of a run: the mode-acceleration value less its static part Σ IL(x_i)·F_i plus
    Σ e_j·η_j,qs, η_j,qs = −Σ φ_j(x_i)·F_i/ω_j² (the file's natural spline, as Bridge.fmu's)."""
    x = np.array(doc["x_m"])
    k = [e["name"] for e in doc["effects"]].index(name)
    il = np.asarray(doc["effects"][k]["influence"], float)
    s = result.x - X0 + x[0]
    on = (s >= x[0]) & (s <= x[-1])
    static = np.sum(np.where(on, np.interp(s, x, il) * result.F, 0.0), axis=1)
    qs = np.zeros(len(result.t))
    for m in doc["modes"]:
        phi = CubicSpline(x, m["shape"], bc_type="natural")
        eta_qs = -np.sum(np.where(on, phi(np.clip(s, x[0], x[-1])) * result.F, 0.0), axis=1) / (2 * math.pi * m["f_hz"]) ** 2
        qs += m["effects"][k] * eta_qs
    return result.effects[name][0] - static + qs


def test_hogging_moment_over_the_pier_against_a_direct_opensees_coupling(
    tmp_path, master, fmu_path, our_bridge_fmu, model_description, unzipped
):
    script = two_span_script(tmp_path)
    # the whole deck carries both wheel lines: the file's shapes × √2, its influence × 2
    kw = dict(nodes="1:121", wheel_lines=2, effects=[("moment", f"M_pier={PIER_ELEMENT}:j")])
    runs = {}
    for n in (10, 20):
        plain, _, _ = modes.extract(script, n_modes=n, zeta=ZETA, **kw)
        f = [m["f_hz"] for m in plain["modes"]]
        damping = rayleigh(f[0], f[3], ZETA)
        zetas = [damping[0] / (4 * math.pi * fj) + damping[1] * math.pi * fj for fj in f]
        doc, _, _ = modes.extract(script, n_modes=n, zeta=zetas, **kw)
        path = tmp_path / f"two_span_{n}.json"
        path.write_text(json.dumps(doc))
        runs[n] = (product_run(master, fmu_path, our_bridge_fmu, str(path)), doc, damping)
    # Rayleigh's coefficients from the first and fourth modes: the same for both files
    r10, _, damping = runs[10]
    deck = Deck(script, [list(range(1, 122))], 2.0, damping)
    theirs = direct_run(model_description, unzipped, deck, r10.t[-1], [lambda: sagging_at_end_j(PIER_ELEMENT, 2)])[:, 0]
    peak = float(np.max(np.abs(theirs)))
    assert float(np.min(theirs)) < -1e5, "a hogging moment over the pier"
    errors = {}
    for n, (r, doc, _) in runs.items():
        ours = r.effects["M_pier"][0]
        assert len(ours) == len(theirs)
        err = float(np.max(np.abs(ours - theirs))) / peak
        md = float(np.max(np.abs(mode_displacement_sum(r, doc, "M_pier") - theirs))) / peak
        errors[n] = (err, md)
        print(f"\n{n} modes: pier moment, peak {peak / 1e3:.1f} kN·m (OpenSees); mode acceleration {err:.2e} of the peak, "
              f"the mode-displacement sum {md:.2e}")
    for n, (err, md) in errors.items():
        # The issue allows 1 %. Measured 3.4e-3 with 10 modes and with 20 (the load's half-step lag
        # against Newmark's trapezoidal load, first order in h: the truncation is gone); the
        # mode-displacement sum 7.1e-2 with 10 modes and 3.2e-2 with 20.
        assert err <= 5e-3, (n, err)
        assert md > 2 * err, (n, err, md)


def half_deck_script(tmp):
    """One girder of the example alone (its supports, elements and mass): half of the
    symmetric deck. Its lateral inertia is 5× the vertical (alone, nothing holds it
    sideways; equal inertias would give each vertical mode a lateral twin of the same
    frequency, which the eigen solver mixes)."""
    p = tmp / "half_deck.py"
    p.write_text(
        f"import sys\nsys.path.insert(0, {str(GRILLAGE.parent)!r})\nimport openseespy.opensees as ops\nimport two_girder_grillage as g\n"
        "ops.wipe()\nops.model('basic', '-ndm', 3, '-ndf', 6)\nn = round(g.SPAN / g.ELEMENT)\n"
        "for i in range(n + 1):\n    ops.node(i + 1, i * g.ELEMENT, g.SPACING / 2, 0.0)\n"
        "ops.fix(1, 1, 1, 1, 1, 0, 0)\nops.fix(n + 1, 0, 1, 1, 1, 0, 0)\nops.geomTransf('Linear', 1, 0.0, 0.0, 1.0)\n"
        "for i in range(1, n + 1):\n"
        "    ops.element('elasticBeamColumn', i, i, i + 1, g.GIRDER_A, g.E, g.G, g.GIRDER_J, g.GIRDER_I, 5 * g.GIRDER_I, 1, '-mass', g.GIRDER_MASS)\n"
    )
    return p


def moving_loads(bridge_fmu, modes_file, scale, t_end=2.0):
    """Bridge.fmu on `modes_file` under two loads (120 and 80 kN × scale, 4 m apart) crossing at
    20 m/s: the times, w1 and effect1 at each 1 ms communication point."""
    from fmpy import simulate_fmu

    t = np.arange(0.0, t_end + H / 2, H)
    signals = np.zeros(len(t), dtype=[("time", float), ("F1", float), ("F2", float), ("x1", float), ("x2", float)])
    signals["time"], signals["F1"], signals["F2"] = t, 1.2e5 * scale, 8e4 * scale
    signals["x1"], signals["x2"] = X0 - 1.0 + 20.0 * t, X0 - 5.0 + 20.0 * t
    r = simulate_fmu(
        bridge_fmu, stop_time=t_end, output_interval=H, start_values={"modes_file": modes_file, "x0": X0}, input=signals,
        output=["w1", "effect1"],
    )
    return r["w1"], r["effect1"]


def test_a_symmetric_grillage_with_mirror_lines_equals_one_line_on_half_the_deck(tmp_path, our_bridge_fmu):
    full, _, _ = modes.extract(GRILLAGE, None, 24, ZETA, lines=["1:41", "101:141"], effects=[("moment", "G1_mid=20:j")])
    # the modes the mirror lines excite: those whose lines move alike (the others' mean is 0)
    symmetric = [m for m in full["modes"] if abs(np.mean(m["shape"], axis=0)).max() > 1e-6 * abs(np.asarray(m["shape"])).max()]
    half, _, _ = modes.extract(half_deck_script(tmp_path), "1:41", len(symmetric), ZETA, effects=[("moment", "G1_mid=20:j")])
    for a, b in zip(symmetric, half["modes"]):
        assert abs(a["f_hz"] / b["f_hz"] - 1) < 1e-9, (a["f_hz"], b["f_hz"])
    paths = []
    for name, doc in (("full", full), ("half", half)):
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps(doc))
        paths.append(str(p))
    w_full, m_full = moving_loads(our_bridge_fmu, paths[0], 1.0)
    w_half, m_half = moving_loads(our_bridge_fmu, paths[1], 0.5)
    dw = float(np.max(np.abs(w_full - w_half)) / np.max(np.abs(w_half)))
    dm = float(np.max(np.abs(m_full - m_half)) / np.max(np.abs(m_half)))
    print(f"\n{len(full['modes'])} modes of the deck, {len(symmetric)} of them symmetric = the half deck's: "
          f"w1 {dw:.1e}, girder 1's midspan moment {dm:.1e} of their peaks apart; peak moment {np.max(m_half) / 1e3:.1f} kN·m")
    assert np.max(m_half) > 1e5
    # the same structure twice (the cross beams of a symmetric deck under a symmetric load carry
    # nothing); measured 2.7e-11 and 2.0e-11: the eigen solutions' rounding
    assert dw < 1e-9 and dm < 1e-9, (dw, dm)


def test_an_asymmetric_grillage_on_two_lines_against_a_direct_opensees_coupling(
    tmp_path, master, fmu_path, our_bridge_fmu, model_description, unzipped
):
    script = grillage_script(tmp_path, 0.5)
    kw = dict(lines=["1:41", "101:141"], effects=[("moment", "G1_mid=20:j"), ("moment", "G2_mid=120:j")])
    plain, _, _ = modes.extract(script, None, 20, ZETA, **kw)
    f = [m["f_hz"] for m in plain["modes"]]
    damping = rayleigh(f[0], f[3], ZETA)
    zetas = [damping[0] / (4 * math.pi * fj) + damping[1] * math.pi * fj for fj in f]
    doc, _, _ = modes.extract(script, None, 20, zetas, **kw)
    path = tmp_path / "asymmetric.json"
    path.write_text(json.dumps(doc))
    r = product_run(master, fmu_path, our_bridge_fmu, str(path))
    deck = Deck(script, [list(range(1, 42)), list(range(101, 142))], 0.5, damping)
    theirs = direct_run(model_description, unzipped, deck, r.t[-1], [lambda: sagging_at_end_j(20, 3), lambda: sagging_at_end_j(120, 3)])
    for k, name in enumerate(("G1_mid", "G2_mid")):
        ours = r.effects[name][0]
        peak = float(np.max(np.abs(theirs[:, k])))
        err = float(np.max(np.abs(ours - theirs[:, k]))) / peak
        print(f"\n{name}: peak {peak / 1e3:.1f} kN·m (OpenSees), {np.max(ours) / 1e3:.1f} kN·m (modes file); {err:.2e} of the peak apart")
        # The issue allows 1 %; measured 2.3e-3 (girder 1) and 3.0e-3 (girder 2), the load's
        # half-step lag as on the two-span beam.
        assert err <= 5e-3, (name, err)
    # the stiffer girder carries more
    assert np.max(r.effects["G1_mid"][0]) > 1.1 * np.max(r.effects["G2_mid"][0])
