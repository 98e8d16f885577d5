//! Running statistics of the four contact forces, kept at the model's internal resolution so
//! that one long communication step gives the same peaks as a fine history: the largest and
//! smallest force, the time-weighted mean and standard deviation (for the dynamic load
//! coefficient DLC = std(F)/F_static) and the time without contact, over t ≥ `from`.
//!
//! Samples are the ends of every internal step (the road nodes, every 5 mm of travel, where the
//! road under some axle group is not straight; located contact events; at most 1 ms apart)
//! and the communication points. Between two samples the
//! force is taken as linear: trapezoidal mean and mean square, and the tension time of a
//! linear tyre at the interpolated zero crossing.

/// Statistics of the four contact forces since `from`.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceStats {
    /// Start of the statistics, s.
    pub from: f64,
    /// Static contact forces, N: the mean square is accumulated about them (no cancellation).
    pub reference: [f64; 4],
    /// Time of the last sample, s (NaN: none yet).
    pub last_t: f64,
    pub last_f: [f64; 4],
    /// Time covered, s.
    pub time: f64,
    pub max: [f64; 4],
    pub min: [f64; 4],
    /// ∫(F − reference) dt and ∫(F − reference)² dt.
    pub s1: [f64; 4],
    pub s2: [f64; 4],
    /// Time without contact (lifted off, or a linear tyre in tension), s.
    pub off: [f64; 4],
}

impl ForceStats {
    pub fn new(from: f64, reference: [f64; 4]) -> Self {
        ForceStats {
            from,
            reference,
            last_t: f64::NAN,
            last_f: [0.0; 4],
            time: 0.0,
            max: [f64::NEG_INFINITY; 4],
            min: [f64::INFINITY; 4],
            s1: [0.0; 4],
            s2: [0.0; 4],
            off: [0.0; 4],
        }
    }

    /// Starts afresh at time t with forces f (the statistics still begin at `from`).
    pub fn restart(&mut self, t: f64, f: [f64; 4]) {
        *self = ForceStats::new(self.from, self.reference);
        self.sample_point(t, f);
        self.last_t = t;
        self.last_f = f;
    }

    /// Counts a single instant (the first sample) in the peaks, if at or after `from`.
    fn sample_point(&mut self, t: f64, f: [f64; 4]) {
        if t >= self.from {
            for i in 0..4 {
                self.max[i] = self.max[i].max(f[i]);
                self.min[i] = self.min[i].min(f[i]);
            }
        }
    }

    /// The forces over [ta, tb] go linearly from fa to fb; `flying[i]`: tyre i off the road
    /// over the whole segment. The segment need not start at the last sample (a force that
    /// jumps at an event, e.g. a damped tyre landing, starts a new segment at the same time).
    pub fn segment(&mut self, ta: f64, fa: [f64; 4], tb: f64, fb: [f64; 4], flying: [bool; 4]) {
        self.last_t = tb;
        self.last_f = fb;
        if tb <= self.from || tb <= ta {
            if tb >= self.from {
                self.sample_point(tb, fb);
            }
            return;
        }
        // Clip to t ≥ from.
        let (ta, fa) = if ta < self.from {
            let s = (self.from - ta) / (tb - ta);
            (
                self.from,
                std::array::from_fn(|i| fa[i] + s * (fb[i] - fa[i])),
            )
        } else {
            (ta, fa)
        };
        let dt = tb - ta;
        self.time += dt;
        let mut rare = false;
        for i in 0..4 {
            let (a, b) = (fa[i], fb[i]);
            // Plain comparisons (no NaN rules: the forces are finite), so the loop vectorises.
            let (hi, lo) = if a > b { (a, b) } else { (b, a) };
            self.max[i] = if hi > self.max[i] { hi } else { self.max[i] };
            self.min[i] = if lo < self.min[i] { lo } else { self.min[i] };
            let (da, db) = (a - self.reference[i], b - self.reference[i]);
            self.s1[i] += 0.5 * (da + db) * dt;
            // Exact ∫ of the square of a linear function.
            self.s2[i] += (da * da + da * db + db * db) * dt * (1.0 / 3.0);
            rare |= flying[i] | (lo < 0.0);
        }
        if rare {
            for i in 0..4 {
                if flying[i] || fa[i] < 0.0 || fb[i] < 0.0 {
                    self.off[i] += off_time(fa[i], fb[i], dt, flying[i]);
                }
            }
        }
    }

    /// A sample at tb after the last one, forces linear in between.
    pub fn sample(&mut self, tb: f64, fb: [f64; 4], flying: [bool; 4]) {
        if self.last_t.is_nan() {
            self.restart(tb, fb);
        } else {
            self.segment(self.last_t, self.last_f, tb, fb, flying);
        }
    }

    /// Time-weighted mean force of tyre i, N (the last sample before any time is covered).
    pub fn mean(&self, i: usize) -> f64 {
        if self.time > 0.0 {
            self.reference[i] + self.s1[i] / self.time
        } else {
            self.last_f[i]
        }
    }

    /// Time-weighted standard deviation of the force of tyre i, N.
    pub fn std(&self, i: usize) -> f64 {
        if self.time > 0.0 {
            let m = self.s1[i] / self.time;
            (self.s2[i] / self.time - m * m).max(0.0).sqrt()
        } else {
            0.0
        }
    }

    /// Largest force of tyre i since `from`, N (the last force before `from` is reached).
    pub fn max(&self, i: usize) -> f64 {
        if self.max[i].is_finite() {
            self.max[i]
        } else {
            self.last_f[i]
        }
    }

    pub fn min(&self, i: usize) -> f64 {
        if self.min[i].is_finite() {
            self.min[i]
        } else {
            self.last_f[i]
        }
    }
}

/// One force history's statistics over a window, by the definition of [`ForceStats`] (time
/// weighted, the force linear between samples, DLC = std / static). The study and the
/// coupling master apply it to their communication-point histories, so that every DLC and
/// time without contact the project reports is this one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    pub max: f64,
    pub min: f64,
    pub mean: f64,
    pub std: f64,
    /// std / the static force.
    pub dlc: f64,
    /// Time without contact (a lifted-off tyre between two samples without contact, or a
    /// linear tyre in tension), s.
    pub t_off: f64,
}

/// The statistics of samples `f` (N) at times `t` (s, increasing) with contact flags `contact`
/// and static force `f_static` (N); NaN figures for no samples.
pub fn summarise(t: &[f64], f: &[f64], contact: &[bool], f_static: f64) -> Summary {
    assert!(
        t.len() == f.len() && t.len() == contact.len(),
        "summarise: {} times, {} forces, {} contact flags",
        t.len(),
        f.len(),
        contact.len()
    );
    let Some(&t0) = t.first() else {
        return Summary {
            max: f64::NAN,
            min: f64::NAN,
            mean: f64::NAN,
            std: f64::NAN,
            dlc: f64::NAN,
            t_off: f64::NAN,
        };
    };
    let mut s = ForceStats::new(t0, [f_static; 4]);
    for k in 0..t.len() {
        let flying = k > 0 && !contact[k - 1] && !contact[k];
        s.sample(t[k], [f[k]; 4], [flying; 4]);
    }
    Summary {
        max: s.max(0),
        min: s.min(0),
        mean: s.mean(0),
        std: s.std(0),
        dlc: s.std(0) / f_static,
        t_off: s.off[0],
    }
}

/// Time without contact within a segment of length dt (rare: kept out of the loop above).
#[cold]
fn off_time(a: f64, b: f64, dt: f64, flying: bool) -> f64 {
    if flying || (a < 0.0 && b < 0.0) {
        dt
    } else if a < 0.0 {
        dt * a / (a - b)
    } else {
        dt * b / (b - a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summarise_a_ramp_and_a_flight() {
        // F = 1000 + 300 t on [0, 2], a linear function sampled at 5 points: the trapezoid
        // estimator is exact for it, mean 1300, std 300·2/√12 (the uniform distribution).
        let t = [0.0, 0.5, 1.0, 1.5, 2.0];
        let f = t.map(|t| 1000.0 + 300.0 * t);
        let s = summarise(&t, &f, &[true; 5], 1000.0);
        assert!((s.mean - 1300.0).abs() < 1e-9, "{s:?}");
        assert!((s.std - 600.0 / 12f64.sqrt()).abs() < 1e-9, "{s:?}");
        assert!((s.dlc - s.std / 1000.0).abs() < 1e-15 && s.max == 1600.0 && s.min == 1000.0);
        // Without contact from the 2nd to the 4th sample: the two segments between them, 1 s.
        let s = summarise(
            &t,
            &[900.0, 0.0, 0.0, 0.0, 900.0],
            &[true, false, false, false, true],
            1000.0,
        );
        assert!((s.t_off - 1.0).abs() < 1e-15, "{s:?}");
        assert!(summarise(&[], &[], &[], 1.0).dlc.is_nan());
    }

    #[test]
    fn a_sine_has_its_peaks_mean_and_std() {
        // F = 100 + 10 sin(2π t) sampled finely over whole periods: mean 100, std 10/√2.
        let mut s = ForceStats::new(0.0, [100.0; 4]);
        let n = 100_000;
        for k in 0..=n {
            let t = 3.0 * k as f64 / n as f64;
            let f = 100.0 + 10.0 * (2.0 * std::f64::consts::PI * t).sin();
            s.sample(t, [f; 4], [false; 4]);
        }
        assert!((s.time - 3.0).abs() < 1e-12);
        assert!((s.mean(0) - 100.0).abs() < 1e-9);
        assert!((s.std(0) - 10.0 / 2f64.sqrt()).abs() < 1e-6);
        assert!((s.max(1) - 110.0).abs() < 1e-6 && (s.min(2) - 90.0).abs() < 1e-6);
        assert_eq!(s.off, [0.0; 4]);
    }

    #[test]
    fn statistics_start_at_from_and_count_tension_and_flight() {
        let mut s = ForceStats::new(1.0, [0.0; 4]);
        // Before `from`: ignored, except as the start of the segment that crosses it.
        s.sample(0.0, [50.0, 5.0, 5.0, 5.0], [false; 4]);
        s.sample(2.0, [-50.0, 5.0, 0.0, 5.0], [false, false, true, false]);
        // From t = 1 (F1 = 0) to 2 (F1 = -50): one second in tension; tyre 3 flew 1 s.
        assert!((s.time - 1.0).abs() < 1e-15);
        assert_eq!(s.max(0), 0.0);
        assert_eq!(s.min(0), -50.0);
        assert!((s.off[0] - 1.0).abs() < 1e-15);
        assert!((s.off[2] - 1.0).abs() < 1e-15);
        assert_eq!(s.off[1], 0.0);
        assert!((s.mean(0) + 25.0).abs() < 1e-12);
        // A linear ramp 0 → −50 over 1 s: std 50/√12.
        assert!((s.std(0) - 50.0 / 12f64.sqrt()).abs() < 1e-12);
        // Zero crossing inside a segment.
        let mut s = ForceStats::new(0.0, [0.0; 4]);
        s.sample(0.0, [30.0; 4], [false; 4]);
        s.sample(4.0, [-10.0; 4], [false; 4]);
        assert!((s.off[0] - 1.0).abs() < 1e-12);
    }
}
