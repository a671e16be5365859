//! The doubly terminated ladder: arms between a source resistance and a load resistance.
//!
//! A [`Ladder`] is a source `Es` with internal resistance `R1`, then its [`Arm`]s in order from the
//! source, then the load `R2`. A series arm puts its branch (a two-terminal [`Network`] of the
//! canonical elements) in the signal line; a shunt arm connects its branch across the line to
//! the common return. Working back from the load with `I2 = 1`, `V2 = R2`, each arm updates the
//! voltage and current at its input as polynomials over a common denominator `S`:
//!
//! ```text
//! shunt, y = d/n:  V <- n V,      I <- n I + d V,  S <- n S
//! series, z = n/d: V <- d V + n I, I <- d I,       S <- d S
//! ```
//!
//! so that the input impedance (load included) is `Z_in = V / I` and the voltage transfer from
//! the source's EMF to the load is `H = V2 / Es = R2 S / (V + R1 I)`. Everything is exact over
//! [`Rational`] (no cancellation is attempted; comparisons cross-multiply).

use crate::number::{rational_to_f64, Rational};
use crate::poly::Poly;
use crate::realization::{ElementKind, Network};
use num_complex::Complex64;

type P = Poly<Rational>;

/// Where an arm's branch sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Placement {
    /// In the signal line (its impedance adds).
    Series,
    /// Across the line (its admittance adds).
    Shunt,
}

impl Placement {
    /// `series` or `shunt`.
    pub fn name(self) -> &'static str {
        match self {
            Placement::Series => "series",
            Placement::Shunt => "shunt",
        }
    }
}

/// One arm of a ladder.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    /// Series or shunt.
    pub placement: Placement,
    /// The two-terminal branch.
    pub branch: Network,
}

/// A ladder between a source resistance and a load resistance (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Ladder {
    /// The source resistance `R1`.
    pub source: Rational,
    /// The arms, from the source to the load.
    pub arms: Vec<Arm>,
    /// The load resistance `R2`.
    pub load: Rational,
}

/// The exact polynomials of a ladder's input: `Z_in = v / i`, `H = h_num / h_den`.
#[derive(Debug, Clone, PartialEq)]
pub struct LadderResponse {
    /// Numerator of the input impedance (load included).
    pub v: P,
    /// Denominator of the input impedance.
    pub i: P,
    /// Numerator of `V2 / Es`.
    pub h_num: P,
    /// Denominator of `V2 / Es`.
    pub h_den: P,
}

impl Ladder {
    /// The input impedance and the transfer, exactly.
    pub fn response(&self) -> LadderResponse {
        let mut v = P::constant(self.load.clone());
        let mut i = P::one();
        let mut scale = P::one();
        for arm in self.arms.iter().rev() {
            let (n, d) = arm
                .branch
                .impedance_pair()
                .unwrap_or_else(|| (P::one(), P::zero()));
            match arm.placement {
                Placement::Shunt => {
                    i = &(&n * &i) + &(&d * &v);
                    v = &n * &v;
                    scale = &n * &scale;
                }
                Placement::Series => {
                    v = &(&d * &v) + &(&n * &i);
                    i = &d * &i;
                    scale = &d * &scale;
                }
            }
        }
        let h_num = scale.scale(&self.load);
        let h_den = &v + &i.scale(&self.source);
        LadderResponse { v, i, h_num, h_den }
    }

    /// `H(jw) = V2 / Es` in `f64` complex arithmetic, from the element values.
    pub fn transfer_at(&self, s: Complex64) -> Complex64 {
        let r2 = rational_to_f64(&self.load);
        let mut v = Complex64::new(r2, 0.0);
        let mut i = Complex64::new(1.0, 0.0);
        for arm in self.arms.iter().rev() {
            let z = arm.branch.impedance_at(s);
            match arm.placement {
                Placement::Shunt => i += v / z,
                Placement::Series => v += z * i,
            }
        }
        Complex64::new(r2, 0.0) / (v + i * rational_to_f64(&self.source))
    }

    /// The one-port seen by the source: the arms and the load as a [`Network`] (series arms in
    /// series with the rest, shunt arms in parallel with it).
    pub fn input_network(&self) -> Network {
        let mut rest = Network::r(self.load.clone());
        for arm in self.arms.iter().rev() {
            rest = match arm.placement {
                Placement::Series => Network::series(vec![arm.branch.clone(), rest]),
                Placement::Shunt => Network::parallel(vec![arm.branch.clone(), rest]),
            };
        }
        rest
    }

    /// The number of reactive elements.
    pub fn order(&self) -> usize {
        self.arms.iter().map(|a| a.branch.element_count()).sum()
    }

    /// The g-values of an all-pole low-pass ladder (each arm a single series inductor or shunt
    /// capacitor): `g_k = L_k w / R1` or `C_k w R1` at the frequency `w`, then
    /// `g_(n+1) = R2 / R1`. `None` for other ladders.
    pub fn g_values(&self, w: &Rational) -> Option<Vec<Rational>> {
        let mut g = Vec::with_capacity(self.arms.len() + 1);
        for arm in &self.arms {
            let Network::Element(e) = &arm.branch else {
                return None;
            };
            match (arm.placement, e.kind) {
                (Placement::Series, ElementKind::Inductance) => g.push(&e.value * w / &self.source),
                (Placement::Shunt, ElementKind::Capacitance) => g.push(&e.value * w * &self.source),
                _ => return None,
            }
        }
        g.push(&self.load / &self.source);
        Some(g)
    }

    /// Every element value multiplied: inductances by `kl`, capacitances by `kc`, resistances
    /// (source and load included) by `kr`. Impedance scaling by `k` is `(k, 1/k, k)`, frequency
    /// scaling by `a` (`w -> a w`) is `(1/a, 1/a, 1)`.
    pub fn scaled(&self, kl: &Rational, kc: &Rational, kr: &Rational) -> Ladder {
        Ladder {
            source: &self.source * kr,
            arms: self
                .arms
                .iter()
                .map(|a| Arm {
                    placement: a.placement,
                    branch: scale_network(&a.branch, kl, kc, kr),
                })
                .collect(),
            load: &self.load * kr,
        }
    }
}

/// Scales the elements of a network (see [`Ladder::scaled`]).
pub fn scale_network(n: &Network, kl: &Rational, kc: &Rational, kr: &Rational) -> Network {
    match n {
        Network::Element(e) => {
            let k = match e.kind {
                ElementKind::Inductance => kl,
                ElementKind::Capacitance => kc,
                ElementKind::Resistance => kr,
            };
            let mut e2 = e.clone();
            e2.value = &e.value * k;
            e2.exactness = e.exactness.scaled(k);
            Network::Element(e2)
        }
        Network::Series(v) => {
            Network::Series(v.iter().map(|x| scale_network(x, kl, kc, kr)).collect())
        }
        Network::Parallel(v) => {
            Network::Parallel(v.iter().map(|x| scale_network(x, kl, kc, kr)).collect())
        }
        Network::Brune(b) => Network::Brune(b.clone()),
    }
}
