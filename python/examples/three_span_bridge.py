"""A three-span continuous road bridge in openseespy, for `timbertruck modes`.

    cargo xtask modes --opensees python/examples/three_span_bridge.py --nodes 1:201 \
        --modes 20 --zeta 0.015 --wheel-lines 2 --out three_span.json

Spans 15 + 20 + 15 m, a solid post-tensioned concrete slab 7 m wide and 0.8 m deep (span/depth
25 in the main span), E = 35 GPa, 2500 kg/m³: the whole deck as one 2D Euler–Bernoulli beam
(so it carries both wheel lines: `--wheel-lines 2`). Pinned at the left abutment, on rollers
at the piers and the right abutment. Elements of 0.25 m with lumped mass; nodes 1 to 201 from
the left abutment (x = 0) to the right one (x = 50 m), the wheel path.

The script builds the model and analyses nothing (`timbertruck modes` runs the eigen
analysis); run on its own it prints the first frequencies.
"""

import openseespy.opensees as ops

SPANS = (15.0, 20.0, 15.0)  # m
WIDTH, DEPTH = 7.0, 0.8  # m
E, DENSITY = 35e9, 2500.0  # Pa, kg/m³
EI = E * WIDTH * DEPTH**3 / 12  # N·m²
MASS = DENSITY * WIDTH * DEPTH  # kg/m
ELEMENT = 0.25  # m

ops.wipe()
ops.model("basic", "-ndm", 2, "-ndf", 3)
x, supports = [0.0], [0.0]
for span in SPANS:
    n = round(span / ELEMENT)
    x += [supports[-1] + span * (i + 1) / n for i in range(n)]
    supports.append(supports[-1] + span)
for tag, xi in enumerate(x, start=1):
    ops.node(tag, xi, 0.0)
    if any(abs(xi - s) < 1e-9 for s in supports):
        ops.fix(tag, 1 if tag == 1 else 0, 1, 0)
ops.geomTransf("Linear", 1)
for tag in range(1, len(x)):
    # the deck's axial modes (the first at 18.7 Hz, the deck sliding on its rollers against
    # the pinned abutment) are in the model too: `timbertruck modes` skips them
    ops.element("elasticBeamColumn", tag, tag, tag + 1, WIDTH * DEPTH, E, WIDTH * DEPTH**3 / 12, 1, "-mass", MASS)

if __name__ == "__main__":
    import math

    print("f (Hz):", [round(math.sqrt(lam) / (2 * math.pi), 3) for lam in ops.eigen(6)])
