//! Model parameters (report appendix A, Table 2) with their units, rules and defaults.
//!
//! One macro invocation lists every parameter once: the struct field, the [`ParamId`] used by the
//! FMI variable table, the default, the SI unit, the validation rule and the description all
//! come from the same line, so they cannot drift apart.
//!
//! Conventions: SI units throughout; stiffness in N/m, damping in N·s/m, masses of the *half*
//! vehicle (one wheel line) in kg, lengths in m, speed in m/s.

use std::fmt;

use super::road::RoadKind;

/// What a parameter value must satisfy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// Finite and > 0 (masses, stiffnesses, lever arms).
    Positive,
    /// Finite and >= 0 (damping, payloads, speed, axle offsets).
    NonNegative,
    /// Finite and in [0, 1].
    Fraction,
    /// Any finite value.
    Finite,
}

impl Rule {
    /// `Ok` if `v` satisfies the rule, else a short statement of the requirement.
    pub fn check(self, v: f64) -> Result<(), &'static str> {
        if !v.is_finite() {
            return Err("must be a finite number");
        }
        match self {
            Rule::Positive if v <= 0.0 => Err("must be > 0"),
            Rule::NonNegative if v < 0.0 => Err("must be >= 0"),
            Rule::Fraction if !(0.0..=1.0).contains(&v) => Err("must lie in [0, 1]"),
            _ => Ok(()),
        }
    }
}

/// A parameter value that was refused, with the parameter's name and the value.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub reason: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.value.is_nan() {
            // A setting that is not a number (a file name): the reason says what is wrong.
            write!(f, "parameter {} refused: {}", self.name, self.reason)
        } else {
            write!(
                f,
                "parameter {} = {} refused: {}",
                self.name, self.value, self.reason
            )
        }
    }
}

impl std::error::Error for ParamError {}

macro_rules! define_params {
    ($( $field:ident = $default:expr, $unit:literal, $rule:ident, $desc:literal; )*) => {
        /// All model parameters. Field names are the report's symbols (appendix A).
        #[allow(non_snake_case)]
        #[derive(Clone, Debug, PartialEq)]
        pub struct Params { $( #[doc = $desc] pub $field: f64, )* }

        /// Names every parameter; the FMI variable table refers to parameters through it.
        #[allow(non_camel_case_types)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum ParamId { $( $field, )* }

        impl ParamId {
            /// Every parameter, in declaration order (this order is part of the state format).
            pub const ALL: &'static [ParamId] = &[ $( ParamId::$field, )* ];
            pub const fn name(self) -> &'static str {
                match self { $( ParamId::$field => stringify!($field), )* }
            }
            /// SI unit symbol, in FMI notation ("N/m", "kg.m2", ...); "1" for dimensionless.
            pub const fn unit(self) -> &'static str {
                match self { $( ParamId::$field => $unit, )* }
            }
            pub const fn rule(self) -> Rule {
                match self { $( ParamId::$field => Rule::$rule, )* }
            }
            pub const fn description(self) -> &'static str {
                match self { $( ParamId::$field => $desc, )* }
            }
            /// The Table 2 default.
            pub fn default_value(self) -> f64 {
                match self { $( ParamId::$field => $default, )* }
            }
            pub fn from_name(name: &str) -> Option<ParamId> {
                match name { $( stringify!($field) => Some(ParamId::$field), )* _ => None }
            }
        }

        impl Params {
            pub fn get(&self, id: ParamId) -> f64 {
                match id { $( ParamId::$field => self.$field, )* }
            }
            /// Sets a value without validation; see [`Params::set_checked`].
            pub fn set(&mut self, id: ParamId, value: f64) {
                match id { $( ParamId::$field => self.$field = value, )* }
            }
        }

        impl Default for Params {
            /// Table 2 of the report, full load (74 t BK4 combination).
            fn default() -> Self { Self { $( $field: $default, )* } }
        }
    };
}

define_params! {
    // Truck suspension (Table 2)
    Csf = 200e3, "N/m", Positive, "Truck front suspension stiffness";
    Dsf = 12e3, "N.s/m", NonNegative, "Truck front suspension damping";
    Csr = 600e3, "N/m", Positive, "Truck rear suspension stiffness";
    Dsr = 36e3, "N.s/m", NonNegative, "Truck rear suspension damping";
    // Trailer suspension
    Csft = 500e3, "N/m", Positive, "Trailer front suspension stiffness";
    Dsft = 26e3, "N.s/m", NonNegative, "Trailer front suspension damping";
    Csrt = 750e3, "N/m", Positive, "Trailer rear suspension stiffness";
    Dsrt = 39e3, "N.s/m", NonNegative, "Trailer rear suspension damping";
    // Drawbar joints (the same element at the front and the rear joint)
    Csd = 6.0e6, "N/m", Positive, "Drawbar joint stiffness (each of the two joints)";
    Dsd = 5.0e4, "N.s/m", NonNegative, "Drawbar joint damping (each of the two joints)";
    // Tyres (radial)
    Cwf = 8.5e5, "N/m", Positive, "Truck front axle group tyre radial stiffness";
    Dwf = 0.0, "N.s/m", NonNegative, "Truck front axle group tyre damping";
    Cwr = 2.55e6, "N/m", Positive, "Truck rear axle group tyre radial stiffness";
    Dwr = 0.0, "N.s/m", NonNegative, "Truck rear axle group tyre damping";
    Cwtf = 1.70e6, "N/m", Positive, "Trailer front axle group tyre radial stiffness";
    Dwtf = 0.0, "N.s/m", NonNegative, "Trailer front axle group tyre damping";
    Cwtr = 2.55e6, "N/m", Positive, "Trailer rear axle group tyre radial stiffness";
    Dwtr = 0.0, "N.s/m", NonNegative, "Trailer rear axle group tyre damping";
    // Unsprung and drawbar masses (half vehicle)
    m_uf = 250.0, "kg", Positive, "Truck front axle group unsprung mass (half vehicle)";
    m_ur = 750.0, "kg", Positive, "Truck rear axle group unsprung mass (half vehicle)";
    m_uft = 500.0, "kg", Positive, "Trailer front axle group unsprung mass (half vehicle)";
    m_urt = 500.0, "kg", Positive, "Trailer rear axle group unsprung mass (half vehicle)";
    m_d = 125.0, "kg", Positive, "Drawbar mass (half vehicle)";
    // Geometry
    lf = 4.528, "m", Positive, "Truck CoG to front axle group";
    lr = 0.942, "m", Positive, "Truck CoG to rear axle group";
    lft = 3.965, "m", Positive, "Trailer CoG to front axle group";
    lrt = 2.985, "m", Positive, "Trailer CoG to rear axle group";
    a1 = 3.867, "m", Positive, "Truck CoG to drawbar front joint (behind the CoG)";
    a2 = 5.565, "m", Positive, "Trailer CoG to drawbar rear joint (ahead of the CoG)";
    lfd = 1.1025, "m", Positive, "Drawbar CoG to its front joint";
    lrd = 0.8525, "m", Positive, "Drawbar CoG to its rear joint";
    // Masses from kerb weight, payload and load fraction (appendix B.2 script)
    kerb_truck = 12000.0, "kg", Positive, "Truck sprung kerb mass (whole vehicle; the model takes half)";
    payload_truck = 20000.0, "kg", NonNegative, "Truck payload at full load (whole vehicle)";
    kerb_trailer = 11000.0, "kg", Positive, "Trailer sprung kerb mass (whole vehicle; the model takes half)";
    payload_trailer = 31000.0, "kg", NonNegative, "Trailer payload at full load (whole vehicle)";
    load_fraction = 1.0, "1", Fraction, "Share of the payload carried: 1 full load, 0.5 half load (Table 2 masses), 0 no load";
    // Motion along the road
    Vx = 20.0, "m/s", NonNegative, "Constant forward speed";
    s1 = 1.365, "m", NonNegative, "Truck front axle group behind the vehicle front";
    s2 = 6.835, "m", NonNegative, "Truck rear axle group behind the vehicle front";
    s3 = 13.315, "m", NonNegative, "Trailer front axle group behind the vehicle front";
    s4 = 20.265, "m", NonNegative, "Trailer rear axle group behind the vehicle front";
    x_start = 0.0, "m", Finite, "Road coordinate of the vehicle front at the start time";
    g = 9.81, "m/s2", Positive, "Gravitational acceleration (the report's script uses 9.81)";
    // Built-in roads (road_profile selects one). Defaults give the report's timing at the
    // default Vx = 20 m/s: the front axle (s1 = 1.365 m) reaches the bump at 0.5 s and the step
    // at 1.0 s; for another speed set bump_x = Vx·0.5 − s1 and step_x = Vx·1.0 − s1.
    bump_x = 8.635, "m", Finite, "Road coordinate where the half-sine speed bump starts (road_profile 1)";
    bump_width = 0.5, "m", Positive, "Length of the speed bump along the road";
    bump_height = 0.1, "m", Finite, "Height of the speed bump";
    step_x = 18.635, "m", Finite, "Road coordinate of the expansion-joint step (road_profile 2)";
    step_height = 0.03, "m", Finite, "Height of the step (up for positive values)";
    plank_x = 8.635, "m", Finite, "Road coordinate where the plank starts (road_profile 3)";
    plank_width = 0.3, "m", Positive, "Length of the plank along the road";
    plank_height = 0.03, "m", Finite, "Thickness of the plank (Eurocode: 30 mm)";
    sine_wavelength = 10.0, "m", Positive, "Wavelength of the sinusoidal road (road_profile 4; the report's lambda)";
    sine_amplitude = 0.01, "m", Finite, "Amplitude of the sinusoidal road";
    contact_length = 0.0, "m", NonNegative, "Tyre contact length for enveloping: the tyre sees the road averaged over it (0: point contact, as the report)";
}

/// The non-real settings: which road, its randomness, the contact law, a profile file.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The built-in road, a [`RoadKind`] code (the FMU's Integer interface).
    pub road_profile: i32,
    /// ISO 8608 class, 1 = A … 8 = H.
    pub iso_class: i32,
    /// Seed of the ISO road's random phases.
    pub road_seed: i32,
    /// Unilateral tyre contact: the tyre can leave the road.
    pub tyre_liftoff: bool,
    /// Profile file (road_profile 6): absolute, or relative to the FMU's resources folder.
    pub profile_file: String,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            road_profile: 0,
            iso_class: 3,
            road_seed: 1,
            tyre_liftoff: true,
            profile_file: String::new(),
        }
    }
}

impl Settings {
    pub fn check_int(name: &'static str, v: i32) -> Result<(), ParamError> {
        let bad = |reason: &str| {
            Err(ParamError {
                name,
                value: v as f64,
                reason: reason.into(),
            })
        };
        match name {
            "road_profile" if RoadKind::from_code(v).is_none() => {
                bad(&format!("must be one of {}", RoadKind::codes_text()))
            }
            "iso_class" if !(1..=8).contains(&v) => bad("must be an ISO 8608 class 1 (A) to 8 (H)"),
            _ => Ok(()),
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        Self::check_int("road_profile", self.road_profile)?;
        Self::check_int("iso_class", self.iso_class)?;
        if self.road_profile == RoadKind::File.code() && self.profile_file.trim().is_empty() {
            return Err(ParamError {
                name: "profile_file",
                value: f64::NAN,
                reason: "is empty, but road_profile 6 reads the road from a file".into(),
            });
        }
        Ok(())
    }
}

/// Quantities the report's script derives from the parameters (appendix B.2, lines 122-128).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
    /// Truck sprung half-mass, kg: (kerb_truck + load_fraction·payload_truck)/2.
    pub m_c: f64,
    /// Trailer sprung half-mass, kg.
    pub m_ct: f64,
    /// Truck pitch inertia m_c(lf² + lr²)/2, kg·m².
    pub Iy: f64,
    /// Trailer pitch inertia m_ct(lft² + lrt²)/2, kg·m².
    pub Iyt: f64,
    /// Drawbar pitch inertia m_d(lfd² + lrd²)/2, kg·m².
    pub Iyd: f64,
}

impl Params {
    /// Every parameter the same bits (not merely equal values: −0 and 0 differ), the test of
    /// a kept vehicle being the one these parameters build.
    pub fn same_bits(&self, other: &Params) -> bool {
        ParamId::ALL
            .iter()
            .all(|&id| self.get(id).to_bits() == other.get(id).to_bits())
    }

    /// The suspension set of the report's MATLAB script (appendix B.2, lines 10-19), which
    /// differs from Table 2; everything else as Table 2.
    pub fn report_script() -> Self {
        Self {
            Csf: 240e3 / 2.0,
            Dsf: 12e3 / 2.0,
            Csr: 3.0 * 300e3 / 2.0,
            Dsr: 3.0 * 12e3 / 2.0,
            Csft: 2.0 * 240e3 / 2.0,
            Dsft: 2.0 * 13e3 / 2.0,
            Csrt: 3.0 * 300e3 / 2.0,
            Dsrt: 3.0 * 13e3 / 2.0,
            ..Self::default()
        }
    }

    /// Sets a value after checking it against the parameter's rule.
    pub fn set_checked(&mut self, id: ParamId, value: f64) -> Result<(), ParamError> {
        check_one(id, value)?;
        self.set(id, value);
        Ok(())
    }

    /// Checks every value against its rule and the relations between values.
    pub fn validate(&self) -> Result<(), ParamError> {
        for &id in ParamId::ALL {
            check_one(id, self.get(id))?;
        }
        // Axle groups follow one another along the vehicle.
        let s = [
            (ParamId::s1, self.s1),
            (ParamId::s2, self.s2),
            (ParamId::s3, self.s3),
            (ParamId::s4, self.s4),
        ];
        for w in s.windows(2) {
            if w[1].1 < w[0].1 {
                return Err(ParamError {
                    name: w[1].0.name(),
                    value: w[1].1,
                    reason: format!(
                        "must be >= {} = {} (axle groups are ordered front to rear)",
                        w[0].0.name(),
                        w[0].1
                    ),
                });
            }
        }
        Ok(())
    }

    /// Sprung masses and pitch inertias as the script computes them.
    pub fn derived(&self) -> Derived {
        let m_c = (self.kerb_truck + self.load_fraction * self.payload_truck) / 2.0;
        let m_ct = (self.kerb_trailer + self.load_fraction * self.payload_trailer) / 2.0;
        Derived {
            m_c,
            m_ct,
            Iy: m_c * (self.lf.powi(2) + self.lr.powi(2)) / 2.0,
            Iyt: m_ct * (self.lft.powi(2) + self.lrt.powi(2)) / 2.0,
            Iyd: self.m_d * (self.lfd.powi(2) + self.lrd.powi(2)) / 2.0,
        }
    }

    /// Axle group offsets behind the vehicle front, m.
    pub fn axle_offsets(&self) -> [f64; 4] {
        [self.s1, self.s2, self.s3, self.s4]
    }

    /// Static axle loads by the script's formula (B.2 lines 247-248, 292-293), N. It ignores
    /// the load the drawbar carries between truck and trailer; the model uses the equilibrium
    /// solution instead, and this is kept for comparison.
    pub fn script_static_loads(&self) -> [f64; 4] {
        let d = self.derived();
        let g = self.g;
        [
            d.m_c * self.lr * g / (self.lr + self.lf) + self.m_uf * g,
            d.m_c * self.lf * g / (self.lr + self.lf) + self.m_ur * g,
            d.m_ct * self.lrt * g / (self.lrt + self.lft) + self.m_uft * g,
            d.m_ct * self.lft * g / (self.lrt + self.lft) + self.m_urt * g,
        ]
    }
}

fn check_one(id: ParamId, value: f64) -> Result<(), ParamError> {
    id.rule().check(value).map_err(|why| ParamError {
        name: id.name(),
        value,
        reason: why.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_load_reproduces_table_2_masses() {
        let p = Params {
            load_fraction: 0.5,
            ..Params::default()
        };
        let d = p.derived();
        assert_eq!(d.m_c, 11000.0);
        assert_eq!(d.m_ct, 13250.0);
    }

    #[test]
    fn full_load_sprung_mass_is_kerb_plus_payload() {
        let p = Params::default();
        let d = p.derived();
        // Half vehicle: (12 + 20 + 11 + 31) t / 2 sprung.
        assert_eq!(d.m_c + d.m_ct, 37000.0);
        let empty = Params {
            load_fraction: 0.0,
            ..Params::default()
        }
        .derived();
        assert_eq!((empty.m_c, empty.m_ct), (6000.0, 5500.0));
    }

    #[test]
    fn bad_values_are_refused_with_name_and_value() {
        let mut p = Params::default();
        let e = p.set_checked(ParamId::m_uf, -3.0).unwrap_err();
        assert_eq!(e.name, "m_uf");
        assert!(e.to_string().contains("m_uf = -3"), "{e}");
        assert!(p.set_checked(ParamId::load_fraction, 1.5).is_err());
        assert!(p.set_checked(ParamId::Dsf, f64::NAN).is_err());
        assert!(p.set_checked(ParamId::Vx, -1.0).is_err());
        assert!(p.set_checked(ParamId::Dsf, 0.0).is_ok());
        assert!(p.set_checked(ParamId::Csf, 0.0).is_err());
        let p = Params {
            s3: 1.0,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "s3");
    }

    #[test]
    fn names_round_trip() {
        for &id in ParamId::ALL {
            assert_eq!(ParamId::from_name(id.name()), Some(id));
            assert!(!id.description().is_empty());
        }
    }
}
