//! A second model behind the generic layer, to prove the layer knows nothing about trucks: a
//! damped oscillator m·ẍ + c·ẋ + k·x = F(t), states [x, v], input F, outputs x and the
//! number of upward zero crossings of x (counted at state events in ME, by sign in CS).

use std::sync::OnceLock;

use super::instance::Instance;
use super::logger::Logger;
use super::model::{Capabilities, Env, EventInfo, Fault, Model, ModelInfo, ModelResult};
use super::variables::{Causality, Initial, UnitDef, Unknown, VarType, Variability, Variable};
use super::{Interface, Mode, Status};

const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
];

// Value references.
const X: u32 = 0;
const V: u32 = 1;
const DX: u32 = 2;
const DV: u32 = 3;
const F: u32 = 4;
const M: u32 = 5;
const C: u32 = 6;
const K: u32 = 7;
const X0: u32 = 8;
const CROSSINGS: u32 = 9;

fn build() -> ModelInfo {
    use Causality::*;
    use Variability::*;
    let mut v = vec![
        Variable::real(
            X,
            "x",
            Output,
            Continuous,
            Initial::Calculated,
            "m",
            "position",
        ),
        Variable::real(
            V,
            "v",
            Local,
            Continuous,
            Initial::Calculated,
            "m/s",
            "velocity",
        ),
        Variable::real(
            DX,
            "der(x)",
            Local,
            Continuous,
            Initial::Calculated,
            "m/s",
            "derivative of x",
        ),
        Variable::real(
            DV,
            "der(v)",
            Local,
            Continuous,
            Initial::Calculated,
            "m/s2",
            "derivative of v",
        ),
        Variable::real(F, "F", Input, Continuous, Initial::None, "N", "force"),
        Variable::real(M, "m", Parameter, Fixed, Initial::Exact, "kg", "mass"),
        Variable::real(C, "c", Parameter, Fixed, Initial::Exact, "N.s/m", "damping"),
        Variable::real(K, "k", Parameter, Fixed, Initial::Exact, "N/m", "stiffness"),
        Variable::real(
            X0,
            "x0",
            Parameter,
            Fixed,
            Initial::Exact,
            "m",
            "start position",
        ),
        Variable::real(
            CROSSINGS,
            "crossings",
            Output,
            Discrete,
            Initial::Calculated,
            "1",
            "upward zero crossings of x",
        ),
    ];
    v[DX as usize].derivative_of = Some(X);
    v[DV as usize].derivative_of = Some(V);
    v[CROSSINGS as usize].ty = VarType::Integer;
    for (vr, s) in [(F, 0.0), (M, 1.0), (C, 0.0), (K, 1.0), (X0, 1.0)] {
        v[vr as usize].start = Some(super::variables::Start::Real(s));
    }
    let outputs = vec![
        Unknown {
            vr: X,
            deps: Some(vec![(X, super::variables::DependencyKind::Constant)]),
        },
        Unknown {
            vr: CROSSINGS,
            deps: Some(vec![]),
        },
    ];
    let der = vec![
        Unknown { vr: DX, deps: None },
        Unknown { vr: DV, deps: None },
    ];
    let initial = [X, V, DX, DV, CROSSINGS]
        .map(|vr| Unknown { vr, deps: None })
        .to_vec();
    ModelInfo::new(
        ("Oscillator", "damped oscillator", "1"),
        (*b"OSCILLAT", 1),
        (v, UNITS),
        1,
        (outputs, der, initial),
        (0.0, 10.0, 0.01),
        Capabilities {
            max_output_derivative_order: 0,
            can_interpolate_inputs: false,
            provides_directional_derivative: true,
            completed_integrator_step_not_needed: true,
        },
    )
}

#[derive(Clone, Debug, PartialEq)]
pub struct Osc {
    p: [f64; 4], // m, c, k, x0
    x: [f64; 2],
    f: f64,
    crossings: i32,
}

impl Osc {
    fn rhs(&self, x: [f64; 2]) -> [f64; 2] {
        let [m, c, k, _] = self.p;
        [x[1], (self.f - c * x[1] - k * x[0]) / m]
    }
}

impl Model for Osc {
    type Snapshot = Osc;
    fn info() -> &'static ModelInfo {
        static I: OnceLock<ModelInfo> = OnceLock::new();
        I.get_or_init(build)
    }
    fn new(_env: &Env) -> Self {
        Osc {
            p: [1.0, 0.0, 1.0, 1.0],
            x: [1.0, 0.0],
            f: 0.0,
            crossings: 0,
        }
    }
    fn exit_initialization(&mut self, _env: &Env) -> ModelResult {
        self.x = [self.p[3], 0.0];
        Ok(())
    }
    fn get_real(&mut self, _env: &Env, vrs: &[u32], out: &mut [f64]) -> ModelResult {
        let d = self.rhs(self.x);
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match vr {
                X => self.x[0],
                V => self.x[1],
                DX => d[0],
                DV => d[1],
                F => self.f,
                _ => self.p[(vr - M) as usize],
            };
        }
        Ok(())
    }
    fn set_real(&mut self, _env: &Env, vrs: &[u32], values: &[f64]) -> ModelResult {
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(Fault::refuse(format!("{v} is not finite")));
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            match vr {
                F => self.f = v,
                _ => self.p[(vr - M) as usize] = v,
            }
        }
        Ok(())
    }
    fn get_integer(&mut self, _env: &Env, _vrs: &[u32], out: &mut [i32]) -> ModelResult {
        out.fill(self.crossings);
        Ok(())
    }
    /// RK4 with 100 sub-steps: plenty for the test's tolerance.
    fn do_step(&mut self, _env: &Env, h: f64) -> ModelResult {
        let n = 100;
        let dt = h / n as f64;
        for _ in 0..n {
            let x = self.x;
            let add = |a: [f64; 2], b: [f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
            let k1 = self.rhs(x);
            let k2 = self.rhs(add(x, k1, dt / 2.0));
            let k3 = self.rhs(add(x, k2, dt / 2.0));
            let k4 = self.rhs(add(x, k3, dt));
            self.x = [0, 1].map(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            if x[0] < 0.0 && self.x[0] >= 0.0 {
                self.crossings += 1;
            }
        }
        Ok(())
    }
    fn get_continuous_states(&mut self, _env: &Env, out: &mut [f64]) -> ModelResult {
        out.copy_from_slice(&self.x);
        Ok(())
    }
    fn set_continuous_states(&mut self, _env: &Env, x: &[f64]) -> ModelResult {
        self.x = [x[0], x[1]];
        Ok(())
    }
    fn get_derivatives(&mut self, _env: &Env, out: &mut [f64]) -> ModelResult {
        out.copy_from_slice(&self.rhs(self.x));
        Ok(())
    }
    fn get_event_indicators(&mut self, _env: &Env, out: &mut [f64]) -> ModelResult {
        out[0] = self.x[0];
        Ok(())
    }
    fn event_update(&mut self, _env: &Env) -> ModelResult<EventInfo> {
        // Called at x = 0 going either way; an upward crossing has v > 0.
        if self.x[1] > 0.0 {
            self.crossings += 1;
        }
        Ok(EventInfo::default())
    }
    fn directional_derivative(
        &mut self,
        _env: &Env,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> ModelResult {
        let [m, c, k, _] = self.p;
        for (&u, o) in unknowns.iter().zip(out.iter_mut()) {
            *o = knowns
                .iter()
                .zip(seed)
                .map(|(&kn, &s)| {
                    s * match (u, kn) {
                        (DX, V) | (X, X) => 1.0,
                        (DV, X) => -k / m,
                        (DV, V) => -c / m,
                        (DV, F) => 1.0 / m,
                        _ => 0.0,
                    }
                })
                .sum();
        }
        Ok(())
    }
    fn snapshot(&self) -> Osc {
        self.clone()
    }
    fn restore(&mut self, _env: &Env, s: &Osc) {
        *self = s.clone();
    }
    fn encode(s: &Osc, out: &mut Vec<u8>) {
        for v in s.p.iter().chain(&s.x).chain([&s.f]) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&s.crossings.to_le_bytes());
    }
    fn decode(b: &[u8]) -> Result<Osc, String> {
        if b.len() != 7 * 8 + 4 {
            return Err(format!("{} bytes", b.len()));
        }
        let f = |k: usize| f64::from_le_bytes(b[8 * k..8 * k + 8].try_into().unwrap());
        Ok(Osc {
            p: [f(0), f(1), f(2), f(3)],
            x: [f(4), f(5)],
            f: f(6),
            crossings: i32::from_le_bytes(b[56..60].try_into().unwrap()),
        })
    }
}

type Inst = Instance<Osc>;

fn ready(interface: Interface, c: f64) -> Inst {
    let mut i = Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("osc"),
        interface,
        Some(&Osc::info().guid),
        None,
        Logger::silent(),
        false,
    ))
    .unwrap();
    assert_eq!(i.set_real(&[C], &[c]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

/// Co-Simulation through the generic layer: x(t) = cos t for m = k = 1, c = 0.
#[test]
fn co_simulation_follows_the_analytic_solution() {
    let mut i = ready(Interface::CoSimulation, 0.0);
    let h = 0.01;
    for n in 0..1000 {
        assert_eq!(i.do_step(n as f64 * h, h), Status::Ok);
    }
    let mut x = [0.0];
    assert_eq!(i.get_real(&[X], &mut x), Status::Ok);
    assert!(
        (x[0] - 10f64.cos()).abs() < 1e-9,
        "{} vs {}",
        x[0],
        10f64.cos()
    );
    let mut n = [0];
    assert_eq!(i.get_integer(&[CROSSINGS], &mut n), Status::Ok);
    assert_eq!(
        n[0], 1,
        "x = cos t crosses zero upward once before t = 10, at 3π/2"
    );
    assert_eq!(
        i.set_real_input_derivatives(&[F], &[1], &[1.0]),
        Status::Error,
        "the layer refuses what the model does not provide"
    );
    assert_eq!(
        i.get_real_output_derivatives(&[X], &[1], &mut [0.0]),
        Status::Error
    );
    assert_eq!(
        i.set_real(&[M], &[2.0]),
        Status::Error,
        "fixed parameter after initialization"
    );
}

/// Model Exchange through the generic layer with a hand-written explicit Euler master and
/// state events located by bisection; the FMU state restores the exact past.
#[test]
fn model_exchange_with_state_events() {
    let mut i = ready(Interface::ModelExchange, 0.0);
    assert!(i.new_discrete_states().is_ok());
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    let (mut t, h) = (0.0, 1e-4);
    let mut x = [0.0; 2];
    let mut z = [0.0];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    assert_eq!(i.get_event_indicators(&mut z), Status::Ok);
    let mut events = Vec::new();
    let saved = i.get_fmu_state(None).unwrap();
    while t < 10.0 {
        // Heun's method.
        let mut d = [0.0; 2];
        assert_eq!(i.get_derivatives(&mut d), Status::Ok);
        let xp = [x[0] + h * d[0], x[1] + h * d[1]];
        assert_eq!(i.set_time(t + h), Status::Ok);
        assert_eq!(i.set_continuous_states(&xp), Status::Ok);
        let mut d2 = [0.0; 2];
        assert_eq!(i.get_derivatives(&mut d2), Status::Ok);
        x = [
            x[0] + h / 2.0 * (d[0] + d2[0]),
            x[1] + h / 2.0 * (d[1] + d2[1]),
        ];
        t += h;
        assert_eq!(i.set_continuous_states(&x), Status::Ok);
        let mut zn = [0.0];
        assert_eq!(i.get_event_indicators(&mut zn), Status::Ok);
        assert_eq!(i.completed_integrator_step(), Ok((false, false)));
        if zn[0].signum() != z[0].signum() && z[0] != 0.0 {
            events.push(t);
            assert_eq!(i.enter_event_mode(), Status::Ok);
            assert!(i.new_discrete_states().is_ok());
            assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
        }
        z = zn;
    }
    // x = cos t: zeros at π/2 + kπ.
    assert_eq!(events.len(), 3, "{events:?}");
    for (k, te) in events.iter().enumerate() {
        let exact = std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI;
        assert!(
            (te - exact).abs() <= 1.01 * h,
            "event {k} at {te}, exact {exact}"
        );
    }
    let mut n = [0];
    assert_eq!(i.get_integer(&[CROSSINGS], &mut n), Status::Ok);
    assert_eq!(n[0], 1);
    assert_eq!(i.set_fmu_state(saved), Status::Ok);
    assert_eq!(i.get_integer(&[CROSSINGS], &mut n), Status::Ok);
    assert_eq!(
        (n[0], i.time(), i.mode()),
        (0, 0.0, Mode::ContinuousTimeMode)
    );
    // Directional derivative: the Jacobian of [v, -x].
    let mut j = [0.0; 2];
    assert_eq!(
        i.directional_derivative(&[DX, DV], &[X], &[1.0], &mut j),
        Status::Ok
    );
    assert_eq!(j, [0.0, -1.0]);
    assert_eq!(
        i.do_step(0.0, 0.1),
        Status::Error,
        "CS call on an ME instance"
    );
}

#[test]
fn a_state_of_the_other_interface_is_refused() {
    let mut me = ready(Interface::ModelExchange, 0.1);
    let s = me.get_fmu_state(None).unwrap();
    let mut b = vec![0; me.serialized_size(s).unwrap()];
    assert_eq!(me.serialize(s, &mut b), Status::Ok);
    let mut cs = ready(Interface::CoSimulation, 0.1);
    let s2 = cs.deserialize(&b, None).unwrap();
    assert_eq!(
        cs.set_fmu_state(s2),
        Status::Error,
        "EventMode is no Co-Simulation state"
    );
    assert_eq!(cs.mode(), Mode::StepComplete);
}
