"""The truck on the repository's three-span example bridge: the product's path (`timbertruck
modes` writes its modes file, the native master couples TimberTruck.fmu with Bridge.fmu on it)
against a direct time-domain coupling with OpenSees, written here: the same openseespy model
stepped by OpenSees' Newmark integrator (average acceleration) with the truck FMU's forces as
moving point loads on its elements every step and the deck's displacements under the axles
back to the truck.

The model is damped by Rayleigh damping, the file carries each mode's ζ of it. What differs
between the two, and is bounded by the tolerance: the 20 modes of the file
against all of the model's (truncation); Newmark's
period error (ωh)²/12 on the modes that matter (2e-5 for the first, 4.5 Hz, at 1 ms) and its
trapezoidal rule for the load against Bridge.fmu's exact modal step with the load held over
the step (a half-step lag of the load, 1 cm at 20 m/s); the beam's exact Hermite shapes
between the model's nodes against the file's cubic spline through them.
"""

import math
import pathlib
import runpy

import numpy as np
import pytest

from helpers import Slave
from timbertruck import bridge_study, modes, vbi

ops = pytest.importorskip("openseespy.opensees", reason="openseespy is not installed (tests/python/requirements.txt)")

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "python" / "examples" / "three_span_bridge.py"
N_MODES, ZETA, WHEEL_LINES, X0, SECTION, H = 20, 0.015, 2, 20.0, 25.0, 1e-3


def rayleigh(f1, f2, zeta):
    """Rayleigh damping C = a0·M + a1·K with ζ at f1 and f2 (Hz): (a0, a1). A mode of circular
    frequency ω then has ζ = a0/(2ω) + a1·ω/2: a classically damped model, whose modes are the
    undamped ones, so the modes file carries it exactly with one ζ per mode."""
    w1, w2 = 2 * math.pi * f1, 2 * math.pi * f2
    return 2 * zeta * w1 * w2 / (w1 + w2), 2 * zeta / (w1 + w2)


@pytest.fixture(scope="module")
def damped_modes(tmp_path_factory):
    """The example's modes file with the ζ of each mode from Rayleigh damping (ζ at the first
    and the fourth vertical mode), and those coefficients."""
    import json
    plain, _, _ = modes.extract(EXAMPLE, "1:201", N_MODES, ZETA, wheel_lines=WHEEL_LINES)
    f = [m["f_hz"] for m in plain["modes"]]
    a0, a1 = rayleigh(f[0], f[3], ZETA)
    zetas = [a0 / (4 * math.pi * fj) + a1 * math.pi * fj for fj in f]
    doc, _, _ = modes.extract(EXAMPLE, "1:201", N_MODES, zetas, wheel_lines=WHEEL_LINES)
    assert [m["zeta"] for m in doc["modes"]] == zetas
    path = tmp_path_factory.mktemp("three-span") / "three_span.json"
    path.write_text(json.dumps(doc))
    return str(path), (a0, a1)


def truck_settings():
    # the report's expansion joint (30 mm step) at the bridge's entrance, full load, 20 m/s
    return vbi.Truck(Vx=20.0, load_fraction=1.0, tyre_liftoff=False, road_profile=2, step_x=X0)


def product_run(master, fmu, bridge_fmu, modes_file):
    beam = vbi.Beam.from_modes(bridge_fmu, modes_file, x0=X0, section=SECTION)
    out = bridge_study.run_native(master, fmu, bridge_fmu, 1, [("c", beam, [(truck_settings(), 0.0)], H, "gauss-seidel")])
    r = out["c"][0][0]
    return r, beam


class OpenSeesDeck:
    """The example model in OpenSees, stepped by Newmark with moving point loads."""

    def __init__(self, a0, a1):
        runpy.run_path(str(EXAMPLE), run_name="__opensees_test__")
        self.x = np.array([ops.nodeCoord(t)[0] for t in range(1, 202)])
        # (OpenSees' modalDamping would carry one ζ for all modes, but with a banded system it
        # drifts off, and flips the sign of a static deflection within 2.5 s here; with a
        # full one it holds and costs a dense solve per step.)
        ops.rayleigh(a0, 0.0, a1, 0.0)
        ops.timeSeries("Constant", 1)
        ops.constraints("Transformation")
        ops.numberer("RCM")
        ops.system("BandGeneral")
        ops.algorithm("Linear")
        ops.integrator("Newmark", 0.5, 0.25)
        ops.analysis("Transient")
        self.pattern = False

    def element_of(self, s):
        e = int(np.clip(np.searchsorted(self.x, s, side="right") - 1, 0, len(self.x) - 2))
        return e, (s - self.x[e]) / (self.x[e + 1] - self.x[e])

    def step(self, forces, positions, h):
        """One Newmark step with the downward point loads (N) at path positions (m)."""
        if self.pattern:
            ops.remove("loadPattern", 1)
        ops.pattern("Plain", 1, 1)
        for f, s in zip(forces, positions):
            if 0.0 <= s <= self.x[-1]:
                e, xi = self.element_of(s)
                ops.eleLoad("-ele", e + 1, "-type", "-beamPoint", -f, xi)
        self.pattern = True
        if ops.analyze(1, h) != 0:
            raise RuntimeError("OpenSees' transient step failed")

    def displacement(self, s):
        """Upward deck displacement at path position s (m): the element's cubic Hermite shape
        of its end displacements and rotations (the elastic beam's own shape without load on
        it)."""
        if not 0.0 <= s <= self.x[-1]:
            return 0.0
        e, xi = self.element_of(s)
        le = self.x[e + 1] - self.x[e]
        v1, r1 = ops.nodeDisp(e + 1, 2), ops.nodeDisp(e + 1, 3)
        v2, r2 = ops.nodeDisp(e + 2, 2), ops.nodeDisp(e + 2, 3)
        h1, h2 = 1 - 3 * xi ** 2 + 2 * xi ** 3, le * (xi - 2 * xi ** 2 + xi ** 3)
        h3, h4 = 3 * xi ** 2 - 2 * xi ** 3, le * (-xi ** 2 + xi ** 3)
        return h1 * v1 + h2 * r1 + h3 * v2 + h4 * r2


def opensees_run(model_description, unzipped, t_end, damping):
    """Gauss–Seidel as the native master's: the truck steps on the deck displacement at t_k,
    OpenSees then on the truck's forces and positions at t_k+1. The whole deck carries both
    wheel lines: 2·F_i on the model."""
    deck = OpenSeesDeck(*damping)
    tr = Slave(model_description, unzipped, "truck")
    try:
        tr.init_with(truck_settings().values())
        tF, tX, tZ = (tr.refs([f"{v}{i}" for i in range(1, 5)]) for v in ("F", "x", "z"))
        k_sec = int(np.argmin(np.abs(deck.x - SECTION)))
        assert abs(deck.x[k_sec] - SECTION) < 1e-9
        n = int(round(t_end / H))
        w = [0.0] * 4
        section = [0.0]
        for k in range(n):
            tr.fmu.setReal(tZ, w)
            tr.fmu.doStep(k * H, H)
            f, x = tr.fmu.getReal(tF), tr.fmu.getReal(tX)
            s = [xi - X0 for xi in x]
            deck.step([WHEEL_LINES * fi for fi in f], s, H)
            w = [deck.displacement(si) for si in s]
            section.append(-ops.nodeDisp(k_sec + 1, 2))
        return np.array(section)
    finally:
        tr.close()


def test_the_modal_bridge_equals_a_direct_opensees_coupling(master, fmu_path, our_bridge_fmu, damped_modes,
                                                            model_description, unzipped):
    modes_file, damping = damped_modes
    r, beam = product_run(master, fmu_path, our_bridge_fmu, modes_file)
    ours = r.w_out
    theirs = opensees_run(model_description, unzipped, r.t[-1], damping)
    assert len(ours) == len(theirs)
    peak = float(np.max(np.abs(theirs)))
    err = float(np.max(np.abs(ours - theirs))) / peak
    peak_err = abs(float(np.max(ours)) / float(np.max(theirs)) - 1)
    print(f"\nsection {SECTION} m: peak {1e3 * peak:.3f} mm (OpenSees), {1e3 * np.max(ours):.3f} mm (modes file); "
          f"largest difference over the crossing {err:.2e} of the peak, peaks {peak_err:.1e} apart")
    # a crossing that deflects the section: the main span's middle under a 74 t truck
    assert peak > 1e-3
    # Over the crossing 1.6e-3 of the peak measured at 1 ms, 8.6e-4 at 0.5 ms: the load's
    # half-step lag, first order in h; the peaks 1.8e-4 apart at both steps: the 20 modes'
    # truncation. The issue allows 1 %.
    assert err <= 3e-3 and peak_err <= 5e-4, (err, peak_err)
