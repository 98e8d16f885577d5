"""The grid of a Monte Carlo run as typed cases, their approach, their cost and their chunks."""

from __future__ import annotations

import dataclasses
import hashlib
import math
import pathlib

from .. import vbi


def coupling_step(speed, node):
    """Communication step of a coupled case, s: the whole number of the truck's ISO road node
    intervals (`node`, the FMU's iso_dx, of travel) nearest to 1 ms, so that every step is the
    same sequence of internal steps (a step ending between two road nodes costs the modal
    solution of its fractions: 1.3-13x a whole-interval step, `cargo xtask bench roads`)."""
    dt = node / speed
    return dt * max(1, round(1e-3 / dt))


@dataclasses.dataclass(frozen=True)
class Case:
    """One case: the truck on ISO 8608 road realisation `realisation` (its road_seed) of class
    `cls` at `speed` (m/s) and load fraction `load`, after `approach` seconds; road only
    (span 0: `duration` s) or across a bridge of span `span` (m) given by `beam`, coupled at
    the communication step `h` (s), until `t_end` (s). `node`: the FMU's ISO road node spacing,
    m. Read by key too (`c["case_id"]`), as a row of cases.csv is."""

    case_id: str
    cls: str
    speed: float
    load: float
    span: float
    realisation: int
    approach: float
    duration: float
    liftoff: bool
    node: float
    t_end: float
    beam: object = None
    h: float | None = None

    def __getitem__(self, key):
        return getattr(self, key)

    @property
    def coupled(self):
        return self.span > 0


def approach_times(fmu_path, loads):
    """{load: (approach, iso_dx)} for each load fraction: seconds until the truck's slowest
    mode has decayed to e^-7 (≈ 0.1 %) of its start, 7/min|Re λ| of the FMU's eigenvalues at
    that load rounded up to 0.5 s; and the FMU's ISO road node spacing (iso_dx), m. One
    instance for all loads: this process's, which then runs its serial cases."""
    from .worker import _description, slave, unpacked

    data = pathlib.Path(fmu_path).read_bytes()
    d = unpacked(data, hashlib.sha256(data).hexdigest(), "fmu")
    v = {x.name: x for x in _description(d).modelVariables}
    f = slave(d)
    out = {}
    for load in loads:
        f.setupExperiment(startTime=0.0)
        f.setReal([v["load_fraction"].valueReference], [load])
        f.enterInitializationMode()
        f.exitInitializationMode()
        re = f.getReal([v[f"eig_re{k:02d}"].valueReference for k in range(1, 21)])
        iso_dx = f.getReal([v["iso_dx"].valueReference])[0]
        f.terminate()
        f.reset()
        slowest = min(-r for r in re)
        out[load] = (math.ceil(2.0 * 7.0 / slowest) / 2.0, iso_dx)
    return out


def approach_time(fmu_path, load):
    """(approach, iso_dx) at one load fraction: see `approach_times`."""
    return approach_times(fmu_path, [load])[load]


def case_id(cls, speed, load, span, r):
    return f"{cls}_v{speed:g}_l{load:g}_s{span:g}_r{r}"


def make_cases(o, approach, s4):
    """The grid in its order: class, speed, load, span, realisation (`o`: a `Plan`, or parsed
    options with the FMU's iso_dx). A case carries its end time and, with a span, its bridge (the slab rule, its left support where the approach
    ends: s4 is the truck's last axle group behind its front) and its communication step."""
    cases = []
    for cls in o.class_list:
        for v in o.speed_list:
            for load in o.load_list:
                for span in o.span_list:
                    a = approach[load]
                    common = dict(
                        cls=cls, speed=v, load=load, span=span, approach=a, duration=o.duration, liftoff=o.tyre == "liftoff", node=o.iso_dx
                    )
                    if span > 0:
                        beam = (
                            vbi.Beam.from_modes(o.bridge_fmu, o.bridge_modes, x0=v * a, section=o.section)
                            if o.bridge_modes
                            else vbi.slab_beam(span, x0=v * a)
                        )
                        common.update(beam=beam, t_end=a + (span + s4) / v + 0.1, h=coupling_step(v, o.iso_dx))
                    else:
                        common.update(t_end=a + o.duration)
                    for r in range(1, o.realisations + 1):
                        cases.append(Case(case_id=case_id(cls, v, load, span, r), realisation=r, **common))
    return cases


def cost(c):
    """Estimated seconds of a case, to balance the chunks (a rough figure; only ratios
    matter): ~0.2 µs per internal step of the road-only FMU (one per ISO road node, the FMU's
    iso_dx), ~12 µs per coupled 1 ms step (both FMUs, the iterated master)."""
    return c.t_end * c.speed / c.node * 2e-7 if not c.coupled else c.t_end / c.h * 12e-6


def chunks(cases, target=0.3):
    """Chunks of about `target` seconds of work (small enough to balance the workers, large
    enough that Dask's per-task cost, ~1 ms, does not matter), one kind each. Ordered by kind
    and realisation (case order within): the FMU computes a seed's road once per process and
    keeps the last two, so the cases of one realisation — every class, speed, load and span —
    share it within a chunk. The last TAIL_CHUNKS chunks come in quarters (see `_fine_tail`)."""
    out, cur, total, kind = [], [], 0.0, None
    for c in sorted(cases, key=lambda c: (c.coupled, c.realisation)):
        k = c.coupled
        dc = cost(c)
        if cur and (k != kind or total + dc > target):
            out.append(cur)
            cur, total = [], 0.0
        cur.append(c)
        total += dc
        kind = k
    if cur:
        out.append(cur)
    return _fine_tail(out)


# How many chunks at the end of a run come in quarters.
TAIL_CHUNKS = 2


def _fine_tail(parts):
    """`parts` with each of the last TAIL_CHUNKS chunks split in four (as evenly as its cases
    go): the workers then run out of work within about a quarter chunk of each other, where a
    whole last chunk left one of two workers idle about 0.15 s a run. The order of the cases
    stays as it was."""
    head, tail = parts[:-TAIL_CHUNKS], parts[-TAIL_CHUNKS:]
    out = list(head)
    for p in tail:
        n = min(4, len(p))
        bounds = [round(k * len(p) / n) for k in range(n + 1)]
        out.extend(p[bounds[k] : bounds[k + 1]] for k in range(n))
    return out
