"""A bridge FMU made with another tool chain (pythonfmu), for coupling tests: a simply supported
Euler-Bernoulli beam by modal superposition.

Inputs: the axle loads F1..F4 (N, pressing down on the deck) at road coordinates x1..x4 (m);
a load off the span contributes nothing. Outputs: the deck displacement under each load
w1..w4 (m, upward positive, ready for the truck's z1..z4), the midspan deflection w_mid (m,
downward positive) and the midspan bending moment M_mid (N·m, sagging positive).

Mode j: q_j'' + 2ζω_j q_j' + ω_j² q_j = (2/(μL)) Σ_i F_i sin(jπξ_i/L), ω_j = (jπ/L)² √(EI/μ),
deflection v(ξ) = Σ_j q_j sin(jπξ/L), ξ = x − x0. Each step is exact for loads and positions
held over the step. The outputs are evaluated when read, from the modal state and the current
inputs: w_i has direct feedthrough from x_i (set x_i, read the deck displacement there)."""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real


class Bridge(Fmi2Slave):
    author = "TimberTruck tests"
    description = "Simply supported Euler-Bernoulli beam by modal superposition (coupling fixture)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.n_modes = 10
        self.L = 15.0
        self.EI = 2.0e10
        self.mu = 1.0e4
        self.zeta = 0.02
        self.x0 = 0.0
        for i in range(1, 5):
            setattr(self, f"F{i}", 0.0)
            setattr(self, f"x{i}", -1.0e9)
        self.f1 = 0.0
        P, F = Fmi2Causality.parameter, Fmi2Variability.fixed
        self.register_variable(Integer("n_modes", causality=P, variability=F, description="number of modes"))
        self.register_variable(Real("L", causality=P, variability=F, description="span, m"))
        self.register_variable(Real("EI", causality=P, variability=F, description="bending stiffness, N.m2"))
        self.register_variable(Real("mu", causality=P, variability=F, description="mass per length, kg/m"))
        self.register_variable(Real("zeta", causality=P, variability=F, description="modal damping ratio of every mode"))
        self.register_variable(Real("x0", causality=P, variability=F, description="road coordinate of the left support, m"))
        for i in range(1, 5):
            self.register_variable(Real(f"F{i}", causality=Fmi2Causality.input, description=f"load {i} on the deck, N, downward"))
            self.register_variable(Real(f"x{i}", causality=Fmi2Causality.input, description=f"road coordinate of load {i}, m"))
        for i in range(1, 5):
            self.register_variable(Real(f"w{i}", causality=Fmi2Causality.output, getter=lambda i=i: self._deck(i),
                                        description=f"deck displacement under load {i}, m, upward"))
        self.register_variable(Real("w_mid", causality=Fmi2Causality.output, getter=self._w_mid,
                                    description="midspan deflection, m, downward"))
        self.register_variable(Real("M_mid", causality=Fmi2Causality.output, getter=self._m_mid,
                                    description="midspan bending moment, N.m, sagging"))
        self.register_variable(Real("f1", causality=Fmi2Causality.output, description="first natural frequency, Hz"))
        self.q = []
        self.qd = []

    def exit_initialization_mode(self):
        self.q = [0.0] * self.n_modes
        self.qd = [0.0] * self.n_modes
        self.f1 = (math.pi / self.L) ** 2 * math.sqrt(self.EI / self.mu) / (2 * math.pi)

    # pythonfmu's FMU state holds the registered variables only: add the modal state, so that
    # fmi2GetFMUstate/fmi2SetFMUstate roll the beam back (iterated coupling needs it).
    def _get_fmu_state(self):
        state = super()._get_fmu_state()
        state["q"], state["qd"] = list(self.q), list(self.qd)
        return state

    def _set_fmu_state(self, state):
        super()._set_fmu_state(state)
        self.q, self.qd = list(state["q"]), list(state["qd"])

    def _shape(self, j, x):
        xi = x - self.x0
        return math.sin(j * math.pi * xi / self.L) if 0.0 <= xi <= self.L else 0.0

    def _w_mid(self):
        mid = self.x0 + self.L / 2
        return sum(q * self._shape(j + 1, mid) for j, q in enumerate(self.q))

    def _m_mid(self):
        mid = self.x0 + self.L / 2
        return self.EI * sum(q * (((j + 1) * math.pi / self.L) ** 2) * self._shape(j + 1, mid) for j, q in enumerate(self.q))

    def _deck(self, i):
        x = getattr(self, f"x{i}")
        return -sum(q * self._shape(j + 1, x) for j, q in enumerate(self.q))

    def do_step(self, t, h):
        loads = [(getattr(self, f"F{i}"), getattr(self, f"x{i}")) for i in range(1, 5)]
        c = math.sqrt(self.EI / self.mu)
        for j in range(self.n_modes):
            n = j + 1
            w = (n * math.pi / self.L) ** 2 * c
            Q = 2.0 / (self.mu * self.L) * sum(F * self._shape(n, x) for F, x in loads)
            qp = Q / w ** 2
            z = self.zeta
            wd = w * math.sqrt(1.0 - z * z)
            s, co, sn = math.exp(-z * w * h), math.cos(wd * h), math.sin(wd * h)
            e0, ed0 = self.q[j] - qp, self.qd[j]
            e = s * (e0 * (co + z * w / wd * sn) + ed0 * sn / wd)
            ed = s * (-e0 * w * w / wd * sn + ed0 * (co - z * w / wd * sn))
            self.q[j], self.qd[j] = qp + e, ed
        return True
