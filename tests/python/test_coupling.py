"""TimberTruck coupled with the separately built bridge FMU by the Python masters of
coupling.py (Jacobi, Gauss-Seidel, Gauss-Seidel iterated with state rollback), against one
monolithic scipy solution of the same truck + beam equations. The monolithic solution itself is
pinned by things it shares no code with: its truck is reference.py (the FMU within 2.5e-12 of
it, test_fmu.py); its beam is matched here, through the iterated scheme to 3e-5 of the peak, by
the bridge FMUs that meet Frýba's moving-force table within 0.5 % (test_bridge_fixture.py). (A
former test here only asked the reference's amplification to lie between 1.0 and 1.2.)"""

import numpy as np
import pytest

import coupling as cp

TRUCK = cp.Truck(Vx=20.0, load_fraction=1.0)
# The report's bridge (10 m span), one wheel line's share of a concrete slab: f1 = 10.2 Hz.
REPORT_BRIDGE = cp.Beam()
# A light, flexible deck (100 kg/m, f1 = 8.6 Hz): the deck under an axle is lighter than the
# axle groups on their tyres, the strongly coupled case where one-pass schemes drift.
LIGHT_DECK = cp.Beam(mu=100.0, EI=3.0e7, modes=6)
STEPS = (1e-3, 2e-3, 5e-3, 1e-2)
FINE = 1e-3


def error_table(truck_fmu, bridge_fmu, beam):
    """Max midspan-deflection error over the peak, and max axle-force error over the largest
    static load, of every scheme and step against the monolithic solution."""
    # a duration that is a whole number of every step
    t_end = np.ceil(cp.passage_time(beam, TRUCK) / max(STEPS)) * max(STEPS)
    t_ref = np.arange(int(round(t_end / FINE)) + 1) * FINE
    mid_ref, F_ref = cp.monolithic(beam, TRUCK, t_ref)
    peak = np.max(np.abs(mid_ref))
    out = {}
    for h in STEPS:
        for scheme in cp.SCHEMES:
            r = cp.cosimulate(truck_fmu, bridge_fmu, beam, TRUCK, h, scheme, t_end=t_end)
            idx = np.rint(r.t / FINE).astype(int)
            assert np.allclose(t_ref[idx], r.t, atol=1e-12)
            err = np.max(np.abs(r.w_mid - mid_ref[idx])) / peak
            ferr = np.max(np.abs(r.F - F_ref[idx])) / np.max(r.static_loads)
            out[(scheme, h)] = (err, ferr, max(r.iterations, default=1))
    for (scheme, h), (err, ferr, it) in out.items():
        print(f"{scheme:13s} h = {h * 1e3:4.1f} ms: midspan {err:.3e}, forces {ferr:.3e}, iterations {it}")
    return out, peak


@pytest.fixture(scope="module")
def report_bridge(model_description, unzipped, bridge):
    return error_table((model_description, unzipped), bridge, REPORT_BRIDGE)


@pytest.fixture(scope="module")
def light_deck(model_description, unzipped, bridge):
    return error_table((model_description, unzipped), bridge, LIGHT_DECK)


def test_one_pass_schemes_converge_with_first_order(report_bridge):
    errors, _ = report_bridge
    for scheme in ("jacobi", "gauss-seidel"):
        e = [errors[(scheme, h)][0] for h in STEPS]
        assert all(a < b for a, b in zip(e, e[1:])), (scheme, e)
        order = np.log(e[2] / e[0]) / np.log(STEPS[2] / STEPS[0])
        assert 0.8 < order < 1.3, (scheme, order, e)
        assert e[0] < 1e-2, (scheme, e)


def test_iterated_scheme_matches_the_monolithic_solution(report_bridge):
    """Converged, the iterated scheme leaves only the bridge's input hold over a step: its
    higher modes (mode 10 is at 1 kHz) are not resolved by steps of several ms, so its error
    is not a clean power of h; it stays an order of magnitude below the one-pass schemes."""
    errors, _ = report_bridge
    for h in STEPS:
        err, ferr, it = errors[("iterated", h)]
        one_pass = min(errors[("jacobi", h)][0], errors[("gauss-seidel", h)][0])
        assert ferr < 1e-3, (h, ferr)
        assert err < (1e-3 if h <= 5e-3 else 1e-2), (h, err)
        assert err < one_pass / (10 if h <= 5e-3 else 5), (h, err, one_pass)
        assert it <= 10, (h, it)
    assert errors[("iterated", 1e-3)][0] < errors[("gauss-seidel", 1e-3)][0] / 100


def test_light_deck_one_pass_schemes_drift_where_the_iterated_one_holds(light_deck):
    errors, _ = light_deck
    # at 1 ms every scheme is close
    for scheme in cp.SCHEMES:
        assert errors[(scheme, 1e-3)][0] < 1e-2, (scheme, errors[(scheme, 1e-3)])
    # at 10 ms Jacobi is unstable (grows without bound), Gauss-Seidel drifts by several per
    # cent, the iterated scheme stays within 1 %
    assert errors[("jacobi", 1e-2)][0] > 1.0, errors[("jacobi", 1e-2)]
    assert errors[("gauss-seidel", 1e-2)][0] > 3e-2, errors[("gauss-seidel", 1e-2)]
    assert errors[("iterated", 1e-2)][0] < 1e-2, errors[("iterated", 1e-2)]
    assert errors[("iterated", 1e-2)][2] < 20


def test_unknown_scheme_is_refused(model_description, unzipped, bridge):
    with pytest.raises(ValueError, match="waveform"):
        cp.cosimulate((model_description, unzipped), bridge, REPORT_BRIDGE, TRUCK, 1e-3, "waveform")
