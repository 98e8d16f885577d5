"""Each bridge alone — the fixture (tests/bridge/Bridge.py, built with pythonfmu) and our
Bridge.fmu (src/bridge) — against Frýba's moving-force solution: a constant force P crossing an undamped simply supported beam; maximum
midspan deflection while the force is on the span over the static PL³/48EI."""

import pytest
from fmpy.fmi2 import FMU2Slave

# Frýba's series evaluated for α = v / (2 f1 L) (reference data of the design notes).
FRYBA = {0.05: 1.0482, 0.10: 1.0965, 0.15: 1.1703, 0.20: 1.0653, 0.25: 1.2576, 0.30: 1.4105, 0.50: 1.7054, 1.00: 1.548}


@pytest.mark.parametrize("alpha", sorted(FRYBA))
def test_moving_force_matches_fryba(any_bridge, alpha):
    md, unz = any_bridge
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unz, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="b")
    s.instantiate()
    L, EI, mu, P = 15.0, 2.0e10, 1.0e4, 1.0e5
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["L"], vr["EI"], vr["mu"], vr["zeta"], vr["x0"]], [L, EI, mu, 0.0, 0.0])
    s.setInteger([vr["n_modes"]], [20])
    s.enterInitializationMode()
    s.exitInitializationMode()
    f1 = s.getReal([vr["f1"]])[0]
    v = alpha * 2 * f1 * L
    n = 3000
    h = L / v / n
    w_static = P * L ** 3 / (48 * EI)
    peak = 0.0
    for k in range(n):
        # the load at the middle of the step, held over it
        s.setReal([vr["F1"], vr["x1"]], [P, v * (k + 0.5) * h])
        s.doStep(k * h, h)
        peak = max(peak, s.getReal([vr["w_mid"]])[0])
    s.terminate()
    s.freeInstance()
    assert peak / w_static == pytest.approx(FRYBA[alpha], rel=5e-3)
