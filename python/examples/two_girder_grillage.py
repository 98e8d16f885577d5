"""A two-girder bridge deck as a grillage in openseespy, for `timbertruck modes --lines`.

    cargo xtask modes --opensees python/examples/two_girder_grillage.py \
        --lines 1:41 101:141 --modes 20 --zeta 0.02 \
        --moment G1_mid=20:j --moment G2_mid=120:j --reaction R1_left=1 --out grillage.json

A 20 m simply supported span: two longitudinal girders 2 m apart (y = ±1 m, under the truck's
two wheel lines), concrete, E = 35 GPa, each I = 0.25 m⁴ about its horizontal axis and 6000
kg/m; massless cross beams (diaphragms, I = 0.02 m⁴) every 2.5 m share the load between them.
Elements of 0.5 m; girder 1 has nodes 1..41 and elements 1..40, girder 2 nodes 101..141 and
elements 101..140 (from x = 0 to 20 m), cross beams elements 201.. . Each girder is pinned at
x = 0 and on a roller at x = 20 m, its torsion held at both ends. 3D, z up.

`build(ei1, ei2, mass1, mass2)` builds it with other girders (the tests' asymmetric deck);
run on its own the script prints the first frequencies.
"""

import openseespy.opensees as ops

SPAN, SPACING, ELEMENT, CROSS_EVERY = 20.0, 2.0, 0.5, 2.5  # m
E, G = 35e9, 14.6e9  # Pa
GIRDER_I, GIRDER_J, GIRDER_A, GIRDER_MASS = 0.25, 0.05, 0.8, 6000.0  # m⁴, m⁴, m², kg/m
CROSS_I, CROSS_J, CROSS_A = 0.02, 0.01, 0.2


def build(ei1=E * GIRDER_I, ei2=E * GIRDER_I, mass1=GIRDER_MASS, mass2=GIRDER_MASS):
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    n = round(SPAN / ELEMENT)
    for g, y in ((0, SPACING / 2), (100, -SPACING / 2)):
        for i in range(n + 1):
            ops.node(g + i + 1, i * ELEMENT, y, 0.0)
        ops.fix(g + 1, 1, 1, 1, 1, 0, 0)  # pinned, torsion held
        ops.fix(g + n + 1, 0, 1, 1, 1, 0, 0)  # roller
    ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)  # girders along x: local z up, Iy vertical
    ops.geomTransf("Linear", 2, 0.0, 0.0, 1.0)  # cross beams along y
    for g, ei, m in ((0, ei1, mass1), (100, ei2, mass2)):
        for i in range(1, n + 1):
            ops.element("elasticBeamColumn", g + i, g + i, g + i + 1, GIRDER_A, E, G, GIRDER_J, ei / E, GIRDER_I, 1, "-mass", m)
    every = round(CROSS_EVERY / ELEMENT)
    for k, i in enumerate(range(1, n + 2, every)):
        ops.element("elasticBeamColumn", 201 + k, i, 100 + i, CROSS_A, E, G, CROSS_J, CROSS_I, CROSS_I, 2)


build()

if __name__ == "__main__":
    import math

    print("f (Hz):", [round(math.sqrt(lam) / (2 * math.pi), 3) for lam in ops.eigen(8)])
