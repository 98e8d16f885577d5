"""`timbertruck modes`: a bridge's modes along the wheel path from the user's own OpenSees
model, as the JSON file Bridge.fmu's `modes_file` takes (the design's "Bridges given by modes").

    timbertruck modes --opensees bridge.py --nodes 1:141 --modes 20 --zeta 0.02 --out bridge.json

The script (openseespy) builds the model: nodes, elements with their masses, supports. It
analyses nothing; it runs under the module name `__timbertruck_modes__`, so that code under
`if __name__ == "__main__":` (an analysis of the user's own) does not run. This command then
runs OpenSees' eigen analysis and writes, for the first N modes that move the wheel path
vertically, f (Hz), ζ and the vertical displacement of the path's nodes.

- The path: `--nodes` lists node tags in order along the wheel path, as ranges `A:B` (A to B,
  both included, by step 1 or −1) and single tags, comma-separated (`1:40,101,41:80`).
  x_m is the distance along them from the first node (the sum of the straight-line distances
  between consecutive nodes), m.
- Vertical: DOF 2 (y) of a 2D model (ndm 2), DOF 3 (z) of a 3D one, upward positive;
  `--vertical-dof` overrides it (a 3D model with y up: `--vertical-dof 2`).
- Which modes move the path vertically: a mode's largest vertical displacement on the path
  against its largest translation of the path in any direction. A mode below `--min-vertical`
  (default 0.05) is skipped and listed with its dominant motion: along the path (axial,
  longitudinal sway), across it (lateral), or none of the path's nodes translating (torsion of
  a spine model, a pier's own mode). In a straight bridge the ratio is 1 or ~1e-12; a
  coupled mode of a curved or skewed deck between those is kept where it reaches the bound.
- Mass normalisation: OpenSees' eigenvectors are normalised to φᵀMφ = 1. This is checked on
  the model's own mass matrix (OpenSees' GimmeMCK integrator, models of up to 6000 DOFs), each
  kept mode to 1e-6; a mode off by more is rescaled with that matrix and reported.
- Wheel lines: the truck is a half vehicle, one wheel line. A model of one wheel line's share
  of the deck takes its forces as they are (the default, `--wheel-lines 1`); a 2D model of the
  whole deck carries both wheel lines: `--wheel-lines 2` scales the shapes by √2, which is
  the same as the whole deck's modes under twice the forces (each mode's force and its
  displacement both scale by √2) and equals the half-deck model (half the mass and stiffness:
  the same frequencies, shapes √2 larger). A 3D model loaded along one wheel line's nodes
  carries that line only.
- Load effects (the design's "Load effects and wheel lines in a modes file"), each computed
  from the model itself, up to 8, in the order given:
  `--moment [NAME=]ELE:END` the bending moment at end I or J of element ELE, sagging positive
  (the element's end moment about the horizontal axis t × v, t its direction from node I to J,
  v up); `--shear [NAME=]ELE:END` the shear force there, V = dM/dx along t; `--reaction
  [NAME=]NODE` the vertical reaction of a support node, upward positive; `--deflection
  [NAME=]NODE` a node's vertical displacement, downward positive. Names default to M_e12j,
  V_e12j, R_n1, w_n7. A mode's value: the effect with the structure displaced by that mode
  (every node's DOFs set to its eigenvector: the resisting forces of elastic elements); the
  influence line: one linear static analysis per path node with 1 N downward on it. A moment
  gets `at_m`, its end node projected on the path's straight line (the envelope's abscissa).
- Two wheel lines of a 3D deck (a grillage's or a shell's node rows under the wheels):
  `--lines NODES NODES` instead of `--nodes`, two node lists at the same positions along the
  path; shapes and influence lines are written per line, and Bridge.fmu puts half of each
  axle-group force on each line.
- Units: the file is SI (m, kg, s). A model in other units must be converted first (its
  shapes are 1/√(mass unit) and its frequencies follow its own time unit).
"""

from __future__ import annotations

import contextlib
import datetime
import json
import math
import os
import runpy
import sys

import numpy as np

from . import _cli, extras

MAX_MODES = 100  # Bridge.fmu's MAX_FILE_MODES
MAX_EFFECTS = 8  # Bridge.fmu's effect1..effect8
KINDS = {"moment": "M_e{}{}", "shear": "V_e{}{}", "reaction": "R_n{}", "deflection": "w_n{}"}
MASS_CHECK_MAX_DOFS = 6000  # the dense mass matrix of the check: 6000² doubles = 288 MB
NORM_TOL = 1e-6


def parse_nodes(spec: str) -> list[int]:
    """`1:5,9,12:10` → [1, 2, 3, 4, 5, 9, 12, 11, 10]."""
    tags = []
    for part in spec.split(","):
        part = part.strip()
        try:
            if ":" in part:
                a, b = (int(s) for s in part.split(":"))
                tags += list(range(a, b + 1)) if b >= a else list(range(a, b - 1, -1))
            else:
                tags.append(int(part))
        except ValueError:
            raise ValueError(f"--nodes: '{part}' is neither a node tag nor a range A:B") from None
    if len(tags) < 2:
        raise ValueError(f"--nodes {spec}: the path needs at least 2 nodes")
    if len(set(tags)) != len(tags):
        dup = sorted({t for t in tags if tags.count(t) > 1})
        raise ValueError(f"--nodes {spec}: node(s) {dup} listed more than once")
    return tags


def path_positions(ops, tags) -> np.ndarray:
    """Distance along the path from its first node, m."""
    c = np.array([ops.nodeCoord(t) for t in tags], dtype=float)
    d = np.linalg.norm(np.diff(c, axis=0), axis=1)
    for i, di in enumerate(d):
        if not di > 0.0:
            raise ValueError(f"--nodes: nodes {tags[i]} and {tags[i + 1]} are at the same place {c[i].tolist()}")
    return np.concatenate([[0.0], np.cumsum(d)])


def parse_effect(kind: str, spec: str):
    """`[NAME=]ELE:END` (moment, shear; END i or j) or `[NAME=]NODE` (reaction, deflection) →
    (name, kind, target) with target (ele, 'i' | 'j') or node."""
    name, _, what = spec.rpartition("=")
    try:
        if kind in ("moment", "shear"):
            ele, end = what.split(":")
            end = end.strip().lower()
            if end not in ("i", "j"):
                raise ValueError
            target = (int(ele), end)
            default = KINDS[kind].format(*target)
        else:
            target = int(what)
            default = KINDS[kind].format(target)
    except ValueError:
        form = "ELE:END (END i or j)" if kind in ("moment", "shear") else "NODE"
        raise ValueError(f"--{kind} {spec}: not [NAME=]{form}") from None
    name = name.strip() or default
    if not name or len(name) > 64 or not all(c.isascii() and (c.isalnum() or c in "_.-") for c in name):
        raise ValueError(f"--{kind} {spec}: the name {name!r} must be 1 to 64 letters, digits, '_', '.' or '-'")
    return name, kind, target


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def effect_value(ops, effect, vertical, ndm):
    """The effect in the model's present state (its nodes' displacements and the elements'
    resisting forces; reactions from `ops.reactions()`, called before)."""
    _, kind, target = effect
    up = np.zeros(3)
    up[vertical - 1] = 1.0
    if kind == "reaction":
        return ops.nodeReaction(target, vertical)
    if kind == "deflection":
        return -ops.nodeDisp(target, vertical)
    ele, end = target
    nodes = ops.eleNodes(ele)
    c = [np.pad(np.asarray(ops.nodeCoord(n), float), (0, 3 - ndm)) for n in nodes[:2]]
    t = _unit(c[1] - c[0])
    f = np.asarray(ops.eleForce(ele), float)
    ndf = len(f) // len(nodes)
    at = 0 if end == "i" else ndf  # the end's block of the element's global end forces
    sign = -1.0 if end == "i" else 1.0  # the moment on the element's end I is the hogging one
    if kind == "moment":
        # 2D: [Fx, Fy, Mz] per node, the moment about z; 3D: [F, M] per node, M a vector
        m = np.array([0.0, 0.0, f[at + 2]]) if ndm == 2 else f[at + 3 : at + 6]
        return sign * float(m @ np.cross(t, up))
    force = np.pad(f[at : at + ndm], (0, 3 - ndm))
    return -sign * float(force @ up)


def effect_at(ops, effect, tags, x):
    """A moment's `at_m`: its end node projected on the path's straight line, clipped to the
    path (None for other kinds)."""
    _, kind, target = effect
    if kind != "moment":
        return None
    ele, end = target
    node = ops.eleNodes(ele)[0 if end == "i" else 1]
    c0, c1 = (np.asarray(ops.nodeCoord(t), float) for t in (tags[0], tags[-1]))
    d = _unit(c1 - c0)
    s = float((np.asarray(ops.nodeCoord(node), float) - c0) @ d) * (x[-1] / float(np.linalg.norm(c1 - c0)))
    return float(min(max(s, 0.0), x[-1]))


def line_entries(ops, rows, vertical, ndm):
    """`lines` of the file: per line its name and transverse position y_m, m, of its first node
    from the middle of the two (horizontal, across the path; informative)."""
    up = np.zeros(3)
    up[vertical - 1] = 1.0
    first = [np.pad(np.asarray(ops.nodeCoord(r[0]), float), (0, 3 - ndm)) for r in rows]
    last = np.pad(np.asarray(ops.nodeCoord(rows[0][-1]), float), (0, 3 - ndm))
    across = np.cross(up, _unit(last - first[0]))
    mid = (first[0] + first[1]) / 2
    return [
        {"name": f"line {i + 1} (nodes {r[0]}..{r[-1]})", "y_m": float((f - mid) @ across)} for i, (r, f) in enumerate(zip(rows, first))
    ]


def set_mode_displacement(ops, mode):
    """Every node's DOFs set to mode `mode`'s eigenvector (0: at rest), committed."""
    for t in ops.getNodeTags():
        for d in range(1, ops.getNDF(t)[0] + 1):
            ops.setNodeDisp(t, d, ops.nodeEigenvector(t, mode, d) if mode else 0.0, "-commit")


def influence_lines(ops, effects, lines, vertical, ndm):
    """Per effect, per line, its value under 1 N pressing down at each of the line's nodes
    (one linear static analysis per node, the stiffness factored once)."""
    ops.wipeAnalysis()
    ops.timeSeries("Constant", 990001)
    ops.constraints("Transformation")
    ops.numberer("RCM")
    ops.system("BandGeneral")
    ops.test("NormDispIncr", 1e-12, 1)
    ops.algorithm("Linear", "-factorOnce")
    ops.integrator("LoadControl", 1.0)
    ops.analysis("Static")
    out = np.zeros((len(effects), len(lines), len(lines[0])))
    for li, tags in enumerate(lines):
        for k, node in enumerate(tags):
            load = [0.0] * ops.getNDF(node)[0]
            load[vertical - 1] = -1.0
            ops.pattern("Plain", 990002, 990001)
            ops.load(node, *load)
            if ops.analyze(1) != 0:
                raise ValueError(f"OpenSees' static analysis under 1 N at node {node} failed (is the model supported?)")
            ops.reactions()
            for e, eff in enumerate(effects):
                out[e, li, k] = effect_value(ops, eff, vertical, ndm)
            ops.remove("loadPattern", 990002)
    ops.wipeAnalysis()
    return out


@contextlib.contextmanager
def _quiet_stderr():
    """OpenSees' own messages (C++, file descriptor 2) silenced."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def mass_matrix(ops):
    """The model's mass matrix (dense), its size and the equation numbers {node: [eq per dof]}
    (−1: a constrained DOF); the matrix is None when the model is too large for the dense
    check."""
    # the dense matrix of every DOF (constrained ones included) bounds the check's memory
    dofs = sum(ops.getNDF(t)[0] for t in ops.getNodeTags())
    if dofs > MASS_CHECK_MAX_DOFS:
        return None, dofs, {}
    ops.wipeAnalysis()
    ops.system("FullGeneral")
    ops.numberer("Plain")
    ops.constraints("Transformation")
    ops.algorithm("Linear")
    ops.integrator("GimmeMCK", 1.0, 0.0, 0.0)
    ops.analysis("Transient")
    # The step forms A = M and solves with it, which fails where M is singular (DOFs without
    # mass); the matrix is formed all the same, and nothing moves (no load). OpenSees' warning
    # of that failure would only confuse.
    with _quiet_stderr():
        ops.analyze(1, 0.0)
    n = ops.systemSize()
    m = np.array(ops.printA("-ret")).reshape(n, n)
    eqs = {t: ops.nodeDOFs(t) for t in ops.getNodeTags()}
    ops.wipeAnalysis()
    return m, n, eqs


def eigenvector(ops, mode: int, size: int, eqs) -> np.ndarray:
    phi = np.zeros(size)
    for t, dofs in eqs.items():
        for d, eq in enumerate(dofs):
            if eq >= 0:
                phi[eq] = ops.nodeEigenvector(t, mode, d + 1)
    return phi


def path_translations(ops, tags, mode, ndm) -> np.ndarray:
    """The mode's translation of the path's nodes, (nodes, ndm)."""
    return np.array([[ops.nodeEigenvector(t, mode, d + 1) for d in range(ndm)] for t in tags])


def classify(u, vertical, direction, reference):
    """(vertical share, what the mode does to the path) of the path's translations u: the
    largest vertical displacement against the largest translation; a mode that translates the
    path by less than 1e-6 of `reference` (the largest translation of any mode computed;
    mass-normalised modes compare) does not move it at all (rounding noise would give its
    share any value)."""
    total = float(np.max(np.linalg.norm(u, axis=1)))
    if not total > 1e-6 * reference:
        return 0.0, "no translation of the path's nodes (torsion, or a mode elsewhere in the model)"
    share = float(np.max(np.abs(u[:, vertical - 1]))) / total
    along = float(np.max(np.abs(u @ direction))) / total
    what = "along the path (axial, longitudinal)" if along >= 0.5 else "across the path (lateral)"
    return share, what


def extract(script, nodes, n_modes, zeta, vertical_dof=None, min_vertical=0.05, wheel_lines=1, log=print, effects=(), lines=None):
    """Runs `script`, OpenSees' eigen analysis, and returns the design's JSON document (a dict),
    the skipped modes [(number, f_hz, share, what)] and the text of the normalisation check.
    `effects`: [(kind, spec)] (see the module's text); `lines`: two node lists (two wheel lines)
    instead of `nodes`."""
    import openseespy.opensees as ops

    if not 1 <= n_modes <= MAX_MODES:
        raise ValueError(f"--modes {n_modes}: 1 to {MAX_MODES} modes (Bridge.fmu's limit)")
    zetas = list(zeta) if isinstance(zeta, (list, tuple)) else [zeta] * n_modes
    if len(zetas) != n_modes:
        raise ValueError(f"--zeta: {len(zetas)} values for {n_modes} modes (give one, or one per mode)")
    for z in zetas:
        if not 0.0 <= z < 1.0:
            raise ValueError(f"--zeta {z}: a damping ratio lies in [0, 1)")
    if not wheel_lines >= 1:
        raise ValueError(f"--wheel-lines {wheel_lines}: 1 (a wheel line's share of the deck) or more")
    if lines is not None:
        if nodes is not None:
            raise ValueError("--nodes and --lines: give one (--lines for two wheel lines)")
        if len(lines) != 2:
            raise ValueError(f"--lines: {len(lines)} node list(s); two wheel lines take two")
        if wheel_lines != 1:
            raise ValueError("--wheel-lines with --lines: each line carries its own wheels (half of each axle group)")
        rows = [parse_nodes(n) if isinstance(n, str) else list(n) for n in lines]
        if len(rows[0]) != len(rows[1]):
            raise ValueError(f"--lines: {len(rows[0])} and {len(rows[1])} nodes; the lines need the same positions along the path")
    elif nodes is None:
        raise ValueError("--nodes (one wheel line) or --lines (two) is needed")
    else:
        rows = [parse_nodes(nodes) if isinstance(nodes, str) else list(nodes)]
    tags = rows[0]
    parsed = [parse_effect(k, spec) if isinstance(spec, str) else (spec[0], k, spec[1]) for k, spec in effects]
    if len(parsed) > MAX_EFFECTS:
        raise ValueError(f"{len(parsed)} effects: at most {MAX_EFFECTS} (Bridge.fmu's effect1..effect{MAX_EFFECTS})")
    names = [e[0] for e in parsed]
    if len(set(names)) != len(names):
        raise ValueError(f"effects named twice: {sorted({n for n in names if names.count(n) > 1})}")

    ops.wipe()
    argv = sys.argv
    sys.argv = [str(script)]
    try:
        runpy.run_path(str(script), run_name="__timbertruck_modes__")
    except SystemExit as e:
        raise ValueError(f"{script} exited ({e}) while building the model") from None
    except Exception as e:
        raise ValueError(f"{script} failed while building the model: {type(e).__name__}: {e}") from None
    finally:
        sys.argv = argv
    known = set(ops.getNodeTags())
    if not known:
        raise ValueError(f"{script} built no nodes (it must build the model with openseespy)")
    missing = [t for row in rows for t in row if t not in known]
    if missing:
        raise ValueError(f"--nodes: {len(missing)} node(s) not in the model, the first {missing[:5]}")
    elements = set(ops.getEleTags())
    for name, kind, target in parsed:
        if kind in ("moment", "shear") and target[0] not in elements:
            raise ValueError(f"--{kind} {name}: element {target[0]} is not in the model")
        if kind in ("reaction", "deflection") and target not in known:
            raise ValueError(f"--{kind} {name}: node {target} is not in the model")
    ndm = len(ops.nodeCoord(tags[0]))
    ndf = ops.getNDF(tags[0])[0]
    vertical = vertical_dof or (2 if ndm == 2 else 3)
    if not 1 <= vertical <= ndm:
        raise ValueError(f"--vertical-dof {vertical}: a translational DOF of this {ndm}D model is 1 to {ndm}")
    x = path_positions(ops, tags)
    if len(rows) == 2:
        x2 = path_positions(ops, rows[1])
        if not np.allclose(x2, x, rtol=0.0, atol=1e-6 * x[-1]):
            k = int(np.argmax(np.abs(x2 - x)))
            raise ValueError(
                f"--lines: node {rows[1][k]} lies {x2[k]:.6g} m along its line, node {tags[k]} {x[k]:.6g} m: the lines need the same positions"
            )
    c = np.array([ops.nodeCoord(t) for t in tags], dtype=float)
    direction = (c[-1] - c[0]) / np.linalg.norm(c[-1] - c[0])

    # an upper bound of the free DOFs (ARPACK finds fewer modes than that; LAPACK all)
    free = sum(ops.getNDF(t)[0] for t in ops.getNodeTags())
    kept, skipped, asked = [], [], 0
    lam = []
    # Ask for more modes until N vertical ones are found (an ARPACK run for k modes costs about
    # k times one for a single mode, so doubling wastes at most half).
    want = min(n_modes + 4, free - 1)
    while True:
        ops.wipeAnalysis()  # an eigen analysis leaves its analysis behind, which a second one refuses
        try:
            lam = ops.eigen(want) if want < free - 1 else ops.eigen("-fullGenLapack", want)
        except Exception:  # openseespy's OpenSeesError: its message went to stderr
            lam = None
        if not lam or len(lam) < want:
            raise ValueError(
                f"OpenSees' eigen analysis of {want} modes failed (does the model have mass, "
                f"and supports that stop it moving as a rigid body?)"
            )
        kept, skipped = [], []
        u = [path_translations(ops, tags, k, ndm) for k in range(1, want + 1)]
        reference = max(float(np.max(np.abs(uk))) for uk in u)
        for k in range(1, want + 1):
            share, what = classify(u[k - 1], vertical, direction, reference)
            f = math.sqrt(max(lam[k - 1], 0.0)) / (2 * math.pi)
            if share >= min_vertical and len(kept) < n_modes:
                kept.append(k)
            elif share < min_vertical:
                skipped.append((k, f, share, what))
        asked = want
        if len(kept) == n_modes or want >= free - 1:
            break
        want = min(2 * want, free - 1)
    if len(kept) < n_modes:
        raise ValueError(
            f"the model has {len(kept)} modes that move the path vertically among its {asked}; --modes {n_modes} asks for more"
        )
    last = kept[-1]
    skipped = [s for s in skipped if s[0] < last]

    # after the eigen analysis: the eigenvectors stay with the nodes, and a later eigen
    # analysis would find the check's transient analysis in its way
    m, size, eqs = mass_matrix(ops)
    modes, worst = [], 0.0
    for k, z in zip(kept, zetas):
        # a rigid-body mode's eigenvalue is zero but for rounding, ~1e-16 of the largest
        if not lam[k - 1] > 1e-10 * max(lam):
            raise ValueError(
                f"mode {k} has the eigenvalue {lam[k - 1]:.3g} 1/s², nothing against the others': the model "
                f"moves vertically as a rigid body or a mechanism (a support missing?)"
            )
        f = math.sqrt(lam[k - 1]) / (2 * math.pi)
        shape = np.array([[ops.nodeEigenvector(t, k, vertical) for t in row] for row in rows])
        scale = 1.0
        if m is not None:
            phi = eigenvector(ops, k, size, eqs)
            gm = float(phi @ m @ phi)
            worst = max(worst, abs(gm - 1.0))
            if abs(gm - 1.0) > NORM_TOL:
                log(f"mode {k} ({f:.4g} Hz): φᵀMφ = {gm:.9g}, not 1: rescaled by 1/√{gm:.9g}")
                scale = 1.0 / math.sqrt(gm)
        values = []
        if parsed:
            set_mode_displacement(ops, k)
            ops.reactions()
            values = [scale * effect_value(ops, e, vertical, ndm) for e in parsed]
        # A mode's sign is arbitrary: make its largest path value positive, so that files of
        # the same model compare (its effect values follow).
        if shape.flat[np.argmax(np.abs(shape))] < 0:
            scale = -scale
        # the whole deck under W wheel lines: the shapes and the effects × √W
        shape, values = math.sqrt(wheel_lines) * scale * shape, [math.sqrt(wheel_lines) * math.copysign(1.0, scale) * v for v in values]
        mode = {"f_hz": f, "zeta": z, "shape": (shape[0] if len(rows) == 1 else shape).tolist()}
        if parsed:
            mode["effects"] = values
        modes.append(mode)
    check = (
        f"mass normalisation checked on the {size}-DOF mass matrix: largest |φᵀMφ − 1| {worst:.1e}"
        if m is not None
        else f"mass normalisation not checked: the model's {size} DOFs exceed the dense check's {MASS_CHECK_MAX_DOFS}"
    )
    file_effects = []
    if parsed:
        set_mode_displacement(ops, 0)
        il = influence_lines(ops, parsed, rows, vertical, ndm)
        for e, (name, kind, _) in enumerate(parsed):
            unit = "N.m" if kind == "moment" else ("m" if kind == "deflection" else "N")
            # under W wheel lines the whole deck's influence of the full truck: × W
            v = wheel_lines * il[e]
            entry = {"name": name, "kind": kind, "unit": unit, "influence": (v[0] if len(rows) == 1 else v).tolist()}
            at = effect_at(ops, parsed[e], tags, x)
            if at is not None:
                entry["at_m"] = at
            file_effects.append(entry)
    doc = {
        "x_m": x.tolist(),
        **({"lines": line_entries(ops, rows, vertical, ndm)} if len(rows) == 2 else {}),
        "modes": modes,
        "source": (
            f"OpenSees (openseespy) eigen analysis of {os.path.basename(str(script))}, {ndm}D, ndf {ndf}; "
            + (
                f"wheel lines on nodes {'; '.join(','.join(map(str, r)) for r in rows)}; "
                if len(rows) == 2
                else f"path nodes {nodes if isinstance(nodes, str) else ','.join(map(str, tags))}; "
            )
            + f"vertical DOF {vertical}; modes {', '.join(map(str, kept))} of {asked}; {check}; "
            + (f"effects {', '.join(e[0] for e in parsed)}; " if parsed else "")
            + f"{wheel_lines:g} wheel line(s) on the model: shapes × √{wheel_lines:g}; "
            f"written by timbertruck modes on {datetime.date.today().isoformat()}"
        ),
    }
    if file_effects:
        doc["effects"] = file_effects
    return doc, skipped, check


def main(argv=None):
    a = _cli.parser("timbertruck modes", __doc__)
    a.epilog = __doc__.split("\n\n", 2)[2]
    a.add_argument("--opensees", required=True, metavar="SCRIPT", help="the openseespy script that builds the model")
    path = a.add_mutually_exclusive_group(required=True)
    path.add_argument("--nodes", help="the wheel path's node tags in order: A:B ranges and tags, comma-separated")
    path.add_argument(
        "--lines",
        nargs=2,
        metavar="NODES",
        help="two wheel lines of a 3D deck instead: two node lists (as --nodes) at the same positions along the path",
    )
    a.add_argument("--modes", type=int, required=True, help=f"how many vertical modes to keep (1 to {MAX_MODES})")
    a.add_argument("--zeta", required=True, help="damping ratio of every mode, or one per mode, comma-separated")
    a.add_argument("--out", required=True, help="the JSON file to write")
    a.add_argument("--vertical-dof", type=int, help="the vertical DOF (default: 2 in 2D, 3 in 3D)")
    a.add_argument(
        "--wheel-lines",
        type=float,
        default=1,
        help="wheel lines the model carries: 1, a wheel line's share of the deck (default); 2, a 2D model of the whole deck",
    )
    a.add_argument(
        "--min-vertical",
        type=float,
        default=0.05,
        help="keep a mode whose vertical displacement on the path reaches this share of its largest translation there (default 0.05)",
    )
    for kind, form, what in (
        ("moment", "[NAME=]ELE:END", "bending moment at end i or j of element ELE, sagging positive"),
        ("shear", "[NAME=]ELE:END", "shear force there, V = dM/dx"),
        ("reaction", "[NAME=]NODE", "vertical reaction of a support node, upward positive"),
        ("deflection", "[NAME=]NODE", "vertical displacement of a node, downward positive"),
    ):
        # one list in the order given: the file's effects, Bridge.fmu's effect1, effect2, …
        a.add_argument(
            f"--{kind}",
            dest="effects",
            action="append",
            default=[],
            metavar=form,
            type=lambda spec, kind=kind: (kind, spec),
            help=f"a load effect: the {what} (repeatable; up to {MAX_EFFECTS} effects in all)",
        )
    o = a.parse_args(argv)
    extras.require("openseespy.opensees", "opensees", "The modes of an OpenSees model", exit_code=2)
    if not os.path.isfile(o.opensees):
        a.error(f"--opensees {o.opensees}: no such file")
    try:
        zeta = [float(z) for z in o.zeta.split(",")]
    except ValueError:
        a.error(f"--zeta {o.zeta}: not a number, or a list of numbers")
    try:
        doc, skipped, check = extract(
            o.opensees,
            o.nodes,
            o.modes,
            zeta[0] if len(zeta) == 1 else zeta,
            o.vertical_dof,
            o.min_vertical,
            o.wheel_lines,
            log=lambda s: print(s, file=sys.stderr),
            effects=o.effects,
            lines=o.lines,
        )
    except ValueError as e:
        a.exit(2, f"{a.prog}: error: {e}\n")
    with open(o.out, "w") as f:
        json.dump(doc, f)
    print(f"{o.out}: {len(doc['modes'])} modes along {doc['x_m'][-1]:.3f} m ({len(doc['x_m'])} nodes); {check}")
    for k, m in enumerate(doc["modes"]):
        print(f"  kept    {k + 1:3d}: {m['f_hz']:10.4f} Hz  ζ {m['zeta']:.4f}")
    for e in doc.get("effects", []):
        il = np.asarray(e["influence"], float)
        print(f"  effect  {e['name']}: {e['kind']}, influence line from {il.min():.4g} to {il.max():.4g} {e['unit']} per N")
    for k, f, share, what in skipped:
        print(f"  skipped mode {k}: {f:10.4f} Hz, vertical share {share:.1e}: {what}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
