//! The general ladder continued fraction, and the engine Brune and Bott-Duffin build on.
//!
//! Starting from `W = Z` (a series impedance arm), each arm removes from the current immittance
//! `W`, in this order, whatever it has:
//!
//! 1. its pole at infinity, `a s` (series `L = a` / shunt `C = a`);
//! 2. its pole at zero, `a / s` (series `C = 1/a` / shunt `L = 1/a`);
//! 3. its poles on the imaginary axis, `r s / (s^2 + w^2)` (series tank `L = r/w^2 || C = 1/r` /
//!    shunt branch `L = 1/r + C = r/w^2`), when `w^2` is rational;
//! 4. a constant: for the plain ladder `min(W(0), W(inf))` when both are nonzero, which leaves a
//!    zero at zero or at infinity for the next arm to remove as a pole; for Brune and Bott-Duffin
//!    the minimum of `Re W(jw)` over `0 <= w <= inf`, computed from
//!    `Re W(jw) = Ev[N(s) D(-s)] / (D(s) D(-s))` at `s^2 = -w^2`.
//!
//! then inverts the remainder and continues with the opposite arm. A constant removed from an
//! impedance arm is a series resistor `R = c`, from an admittance arm a shunt `R = 1/c`. The eq. 54
//! expansion of the report is exactly this:
//! `Z = b11 + 1/(s/k12 + 1/b12 + 1/(m21 s + b21))` (constant from `Z`; pole at infinity and
//! constant from `Y`; pole at infinity and constant from the last `Z`).
//!
//! When the minimum of `Re W(jw)` lies at a finite `w1 > 0`, what is left after removing it is a
//! *minimum function*, and the plain ladder refuses. Brune ([`super::brune`]) and Bott-Duffin
//! ([`super::bott_duffin`]) take over there and call back into `Engine::realize_z` for what
//! remains.
//!
//! # References
//! - E. A. Guillemin, "Synthesis of Passive Networks" (1957), ch. 9-10.
//! - M. E. Van Valkenburg, "Introduction to Modern Network Synthesis" (1960), ch. 9.

use super::{
    build_ladder, cst, deg, even_in_x, inv, mod_s2_plus, negate_variable, pole_at_infinity,
    pole_at_zero, remove_jw_pole, require_positive, round_rational, round_rf, times_s,
    value_at_infinity, value_at_zero, Method, Network, RealizationError, Rf, P,
};
use crate::number::Rational;
use crate::poly::algebraic::{real_roots, RealNumber};
use num_complex::Complex64;
use num_traits::{One, Signed, Zero};

/// The relative size below which a negative real part of a rounded remainder is rounding noise
/// (the roundings are to `f64`, relative `1.1e-16` each, and accumulate over a few cycles).
const ROUNDING_NOISE: f64 = 1e-9;

/// What the engine does at a minimum of the real part at a finite frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// Refuse: the plain ladder.
    Ladder,
    /// Brune's cycle.
    Brune,
    /// The Bott-Duffin construction.
    BottDuffin,
}

impl Strategy {
    fn method(self) -> Method {
        match self {
            Strategy::Ladder => Method::Ladder,
            Strategy::Brune => Method::Brune,
            Strategy::BottDuffin => Method::BottDuffin,
        }
    }
}

/// Realizes `z` with the ladder engine and `strategy`. Returns the network, whether every step
/// was exact, and notes.
pub fn expand(
    z: &Rf,
    strategy: Strategy,
) -> Result<(Network, bool, Vec<String>), RealizationError> {
    let mut engine = Engine {
        strategy,
        method: strategy.method(),
        exact: true,
        notes: Vec::new(),
        depth: 0,
        cycles: 0,
    };
    let net = match engine.realize_z(z.clone()) {
        Ok(net) => net,
        // A verdict reached on rounded data is not a verdict on the function.
        Err(RealizationError::NotPositiveReal { reason, .. }) if !engine.exact => {
            return Err(engine.rounding_failure(reason))
        }
        Err(e) => return Err(e),
    };
    // A rounded expansion's values are given as their nearest f64 and marked rounded.
    let net = if engine.exact {
        net
    } else {
        net.rounded_to_f64()
    };
    if strategy != Strategy::Ladder && engine.cycles == 0 {
        engine.notes.push(format!(
            "{}: no minimum function arose; the result is a plain ladder",
            engine.method
        ));
    }
    Ok((net, engine.exact, engine.notes))
}

/// Where the real part of an immittance on the imaginary axis is smallest.
enum Minimum {
    /// At `w = 0` or `w = inf`: the value there (exact).
    Endpoint(Rational),
    /// At `w1 > 0` with `u = w1^2` and the minimum value `r`.
    Interior { u: Rational, r: Rational },
}

/// The recursive ladder engine (see the module documentation).
pub(crate) struct Engine {
    pub(crate) strategy: Strategy,
    pub(crate) method: Method,
    /// False once a step has been rounded.
    pub(crate) exact: bool,
    pub(crate) notes: Vec<String>,
    depth: usize,
    pub(crate) cycles: usize,
}

impl Engine {
    fn maybe_round(&self, f: Rf) -> Result<Rf, RealizationError> {
        if self.exact {
            Ok(f)
        } else {
            round_rf(&f)
        }
    }

    /// A network whose impedance is `z`.
    pub(crate) fn realize_z(&mut self, z: Rf) -> Result<Network, RealizationError> {
        self.depth += 1;
        if self.depth > 64 {
            return Err(RealizationError::NotRealizable {
                method: self.method,
                reason: "the expansion is nested too deeply".into(),
            });
        }
        let method = self.method;
        let one = Rational::one();
        let mut w = z;
        let mut is_z = true;
        let mut arms: Vec<(bool, Vec<Network>)> = Vec::new();
        let mut tail = None;
        let mut step = 0usize;
        loop {
            step += 1;
            if step > 4096 {
                return Err(RealizationError::NotRealizable {
                    method,
                    reason: "the expansion does not terminate".into(),
                });
            }
            let arm = if is_z { "Z" } else { "Y" };
            let mut parts: Vec<Network> = Vec::new();
            // 1. The pole at infinity.
            if let Some(a) = pole_at_infinity(&w, method)? {
                require_positive(
                    &a,
                    method,
                    format!("removing the pole at infinity of {arm} (step {step})"),
                    if is_z { "L" } else { "C" },
                )?;
                parts.push(if is_z {
                    Network::l(a.clone())
                } else {
                    Network::c(a.clone())
                });
                w = w - times_s(&a);
            }
            // 2. The pole at zero.
            if !w.is_zero() {
                if let Some(a) = pole_at_zero(&w, method)? {
                    require_positive(
                        &a,
                        method,
                        format!("removing the pole at zero of {arm} (step {step})"),
                        if is_z { "C" } else { "L" },
                    )?;
                    parts.push(if is_z {
                        Network::c(&one / &a)
                    } else {
                        Network::l(&one / &a)
                    });
                    w = super::minus_pole_at_zero(&w, &a)?;
                }
            }
            // 3. Poles on the imaginary axis.
            if !w.is_zero() {
                let (poles, rational) = imaginary_axis_poles(&w, method)?;
                if !rational {
                    self.exact = false;
                    self.notes.push(format!(
                        "{method}: poles on the imaginary axis at irrational frequencies, rounded to 110 bits"
                    ));
                }
                for u in poles {
                    let (r, rest) = remove_jw_pole(&w, &u, self.exact, method)?;
                    require_positive(
                        &r,
                        method,
                        format!(
                            "removing the poles at s^2 = -{} of {arm} (step {step})",
                            crate::number::fmt_value(&u)
                        ),
                        if is_z { "C" } else { "L" },
                    )?;
                    parts.push(if is_z {
                        Network::parallel(vec![Network::l(&r / &u), Network::c(&one / &r)])
                    } else {
                        Network::series(vec![Network::l(&one / &r), Network::c(&r / &u)])
                    });
                    w = self.maybe_round(rest)?;
                }
            }
            // 4. A constant.
            if !w.is_zero() {
                match self.strategy {
                    Strategy::Ladder => {
                        let c_inf = value_at_infinity(&w).expect("no pole at infinity is left");
                        let c_0 = value_at_zero(&w).expect("no pole at zero is left");
                        if !c_inf.is_zero() && !c_0.is_zero() {
                            let (c, at) = if c_inf <= c_0 {
                                (c_inf, "infinity")
                            } else {
                                (c_0, "zero")
                            };
                            require_positive(
                                &c,
                                method,
                                format!("removing the constant {arm}({at}) (step {step})"),
                                "R",
                            )?;
                            if !self.fits_below_real_part(&w, &c) {
                                return Err(RealizationError::NotRealizable {
                                    method,
                                    reason: format!(
                                        "step {step}: the real part of {arm} dips below min({arm}(0), {arm}(inf)) at a finite frequency (a minimum function: use brune or bott_duffin)"
                                    ),
                                });
                            }
                            parts.push(Network::r(if is_z { c.clone() } else { &one / &c }));
                            w = w - cst(c);
                        }
                    }
                    Strategy::Brune | Strategy::BottDuffin => match self.minimum_real_part(&w)? {
                        Minimum::Endpoint(mut c) => {
                            if c.is_negative() && !self.exact {
                                let size = crate::number::rational_to_f64(&c).abs();
                                let scale = self.end_scale(&w);
                                if size > ROUNDING_NOISE * scale {
                                    return Err(self.rounding_failure(format!(
                                        "the rounded remainder's real part reaches {} at zero or infinity",
                                        crate::number::format_f64(-size, 6)
                                    )));
                                }
                                c = Rational::zero();
                            }
                            if c.is_negative() {
                                return Err(RealizationError::NotPositiveReal {
                                    method,
                                    reason: format!(
                                        "Re {arm}(jw) reaches {} at zero or infinity",
                                        crate::number::fmt_value(&c)
                                    ),
                                });
                            }
                            if c.is_positive() {
                                parts.push(Network::r(if is_z { c.clone() } else { &one / &c }));
                                w = w - cst(c);
                            }
                        }
                        Minimum::Interior { u, r } => {
                            if r.is_positive() {
                                parts.push(Network::r(if is_z { r.clone() } else { &one / &r }));
                                w = self.maybe_round(w - cst(r))?;
                            }
                            let zm = if is_z { w.clone() } else { inv(&w)? };
                            self.cycles += 1;
                            let rest = self.minimum_cycle(zm, u)?;
                            arms.push((is_z, parts));
                            tail = Some(rest);
                            break;
                        }
                    },
                }
            }
            let removed = !parts.is_empty();
            arms.push((is_z, parts));
            if w.is_zero() {
                break;
            }
            if !removed && arms.len() >= 2 && arms[arms.len() - 2].1.is_empty() {
                return Err(RealizationError::NotRealizable {
                    method,
                    reason: format!("step {step}: nothing can be removed"),
                });
            }
            w = self.maybe_round(inv(&w)?)?;
            is_z = !is_z;
        }
        self.depth -= 1;
        Ok(build_ladder(arms, tail))
    }

    /// Whether `Re W(jw) >= c` everywhere (so that removing `c` keeps `W` positive real), decided
    /// exactly: `a(u) - c b(u)` is non-negative at `u = 0` and at infinity by the choice of `c`, so
    /// it stays non-negative on `u > 0` unless it has a positive root of odd multiplicity.
    fn fits_below_real_part(&self, w: &Rf, c: &Rational) -> bool {
        let (a, b) = real_part_polys(w);
        let g = a - b.scale(c);
        if g.is_zero() {
            return true;
        }
        let gi = g.to_integer_primitive();
        for (f, m) in crate::poly::realroot::square_free_decomposition(&gi) {
            if m % 2 == 1 && !crate::poly::realroot::isolate_positive_roots(&f).is_empty() {
                return false;
            }
        }
        true
    }

    /// The minimum of `Re W(jw)` over `0 <= w <= inf`, decided exactly: the critical points of
    /// `a(u) / b(u)` on `u > 0` are the exact positive roots of `a' b - a b'`, the comparison with
    /// the end value `c` is the exact sign of `(a - c b) / b` at the critical point, and the sign
    /// of the minimum is the exact sign of `a / b` there ([`RealNumber::sign_of`]). A minimum at an irrational `u`, or with an irrational
    /// value, is rounded to `f64` and the engine is marked inexact.
    fn minimum_real_part(&mut self, w: &Rf) -> Result<Minimum, RealizationError> {
        let c_inf = value_at_infinity(w).expect("no pole at infinity is left");
        let c_0 = value_at_zero(w).expect("no pole at zero is left");
        let end = if c_inf <= c_0 { c_inf } else { c_0 };
        let (a, b) = real_part_polys(w);
        // Critical points of a(u)/b(u): a' b - a b' = 0.
        let crit = a.derivative() * b.clone() - a.clone() * b.derivative();
        if crit.is_zero() {
            return Ok(Minimum::Endpoint(end));
        }
        let below = a.clone() - b.scale(&end);
        let mut best: Option<(RealNumber, f64)> = None;
        for root in real_roots(&crit).roots {
            let u = root.value;
            if u.signum() <= 0 {
                continue;
            }
            // Only critical points strictly below the end value matter: the exact sign of
            // (a - c b) / b there.
            let sb = u.sign_of(&b);
            if sb == 0 || u.sign_of(&below) * sb >= 0 {
                continue;
            }
            let uf = u.rounded();
            let vf = crate::number::rational_to_f64(&(a.eval(&uf) / b.eval(&uf)));
            if best.as_ref().map(|(_, v)| vf < *v).unwrap_or(true) {
                best = Some((u, vf));
            }
        }
        let Some((u, vf)) = best else {
            return Ok(Minimum::Endpoint(end));
        };
        let mut sign = u.sign_of(&a) * u.sign_of(&b);
        if sign < 0 {
            if self.exact {
                // Decided exactly on exact data: the function itself is not positive real.
                return Err(RealizationError::NotPositiveReal {
                    method: self.method,
                    reason: format!(
                        "Re Z(jw) = {} < 0 at w^2 = {}",
                        crate::number::format_f64(vf, 6),
                        crate::number::format_f64(u.to_f64(), 6)
                    ),
                });
            }
            // On rounded data a minimum that should touch zero comes out a rounding error below
            // it: taken as the touch (the final verification bounds the error), larger is a
            // failure of the rounded expansion, never a verdict on the function.
            let scale = self.real_part_scale(w, &u, &end);
            if vf.abs() > ROUNDING_NOISE * scale {
                return Err(self.rounding_failure(format!(
                    "the real part of the rounded remainder is {} < 0 at w^2 = {}",
                    crate::number::format_f64(vf, 6),
                    crate::number::format_f64(u.to_f64(), 6)
                )));
            }
            self.notes.push(format!(
                "{}: the rounded remainder's real part is {} at w^2 = {} (rounding noise, taken as zero)",
                self.method,
                crate::number::format_f64(vf, 3),
                crate::number::format_f64(u.to_f64(), 6)
            ));
            sign = 0;
        } else if sign > 0 && !self.exact {
            // Likewise a minimum a rounding above zero is the touch, not a resistor of 1e-33.
            let scale = self.real_part_scale(w, &u, &end);
            if vf.abs() <= ROUNDING_NOISE * scale {
                sign = 0;
            }
        }
        match &u {
            RealNumber::Rational(u) => Ok(Minimum::Interior {
                u: u.clone(),
                r: if sign == 0 {
                    Rational::zero()
                } else {
                    a.eval(u) / b.eval(u)
                },
            }),
            RealNumber::Algebraic(_) => {
                self.exact = false;
                self.notes.push(format!(
                    "{}: the minimum of the real part lies at the irrational w^2 = {:.17e}, rounded to 110 bits",
                    self.method,
                    u.to_f64()
                ));
                let ur = super::round_real(&u);
                Ok(Minimum::Interior {
                    r: if sign == 0 {
                        Rational::zero()
                    } else {
                        crate::realization::round_rational(&(a.eval(&ur) / b.eval(&ur)))
                    },
                    u: ur,
                })
            }
        }
    }

    /// The size against which a negative real part of a rounded remainder is judged: the larger
    /// of `|W(j w)|` at `u = w^2` and the end value.
    fn real_part_scale(&self, w: &Rf, u: &RealNumber, end: &Rational) -> f64 {
        let wf = u.to_f64().max(0.0).sqrt();
        let at = w.map_f64().eval_complex(Complex64::new(0.0, wf)).norm();
        let e = crate::number::rational_to_f64(end).abs();
        let m = at.max(e);
        if m.is_finite() {
            m
        } else {
            0.0
        }
    }

    /// The size of `W` at its ends (`|W(0)|`, `|W(inf)|`, whichever is finite and larger).
    fn end_scale(&self, w: &Rf) -> f64 {
        [value_at_zero(w), value_at_infinity(w)]
            .into_iter()
            .flatten()
            .map(|c| crate::number::rational_to_f64(&c).abs())
            .filter(|x| x.is_finite())
            .fold(0.0, f64::max)
    }

    /// The error of an expansion that ran on roundings and lost positive realness to them: it
    /// names the rounding, never the function, as the cause.
    fn rounding_failure(&self, what: String) -> RealizationError {
        RealizationError::NotRealizable {
            method: self.method,
            reason: format!(
                "{what}, after rounding an irrational step (the rounding error, not the function: test it with `cauer passivity`)"
            ),
        }
    }

    /// Realizes the minimum function `zm` (`Re zm(j w1) = 0`, `u = w1^2`).
    fn minimum_cycle(&mut self, zm: Rf, u: Rational) -> Result<Network, RealizationError> {
        let method = self.method;
        let one = Rational::one();
        let w1 = crate::number::rational_to_f64(&u).sqrt();
        let at = zm.map_f64().eval_complex(Complex64::new(0.0, w1));
        let near = zm
            .map_f64()
            .eval_complex(Complex64::new(0.0, w1 * 1.5))
            .norm()
            + zm.map_f64()
                .eval_complex(Complex64::new(0.0, w1 / 1.5))
                .norm();
        let (n0, n1) = mod_s2_plus(zm.num(), &u);
        let (d0, d1) = mod_s2_plus(zm.den(), &u);
        let exact = self.exact;
        let pole = if exact {
            d0.is_zero() && d1.is_zero()
        } else {
            !at.is_finite() || at.norm() > 1e9 * near
        };
        let zero = if exact {
            n0.is_zero() && n1.is_zero()
        } else {
            at.norm() < 1e-9 * near
        };
        if pole {
            // A pole pair of zm on the axis: a series tank.
            let (r, rest) = remove_jw_pole(&zm, &u, exact, method)?;
            require_positive(
                &r,
                method,
                "removing the pole pair at the minimum frequency",
                "C",
            )?;
            let tank = Network::parallel(vec![Network::l(&r / &u), Network::c(&one / &r)]);
            let rest = self.maybe_round(rest)?;
            return Ok(if rest.is_zero() {
                tank
            } else {
                Network::series(vec![tank, self.realize_z(rest)?])
            });
        }
        if zero {
            // A zero pair: a shunt series-LC branch.
            let y = inv(&zm)?;
            let (r, rest) = remove_jw_pole(&y, &u, exact, method)?;
            require_positive(
                &r,
                method,
                "removing the zero pair at the minimum frequency",
                "L",
            )?;
            let branch = Network::series(vec![Network::l(&one / &r), Network::c(&r / &u)]);
            let rest = self.maybe_round(rest)?;
            return Ok(if rest.is_zero() {
                branch
            } else {
                Network::parallel(vec![branch, self.realize_z(inv(&rest)?)?])
            });
        }
        // Z(j w1) = j X1 with X1 / w1 = (n1 d0 - n0 d1) / (d0^2 + d1^2 u).
        let mut l1 = (&n1 * &d0 - &n0 * &d1) / (&d0 * &d0 + &d1 * &d1 * &u);
        if !exact {
            l1 = round_rational(&l1);
        }
        match self.strategy {
            Strategy::Brune => super::brune::cycle(self, zm, u, l1),
            Strategy::BottDuffin => super::bott_duffin::cycle(self, zm, u, l1),
            Strategy::Ladder => unreachable!("the ladder never reaches a minimum function"),
        }
    }
}

/// `(a(u), b(u))` with `Re W(jw) = a(w^2) / b(w^2)` and `b(u) = |D(jw)|^2`.
pub(crate) fn real_part_polys(w: &Rf) -> (P, P) {
    let n = w.num();
    let d = w.den();
    let alpha = even_in_x(&(n.clone() * d.reflect()));
    let delta = even_in_x(&(d.clone() * d.reflect()));
    (negate_variable(&alpha), negate_variable(&delta))
}

/// The values `u = w^2 > 0` of the imaginary-axis poles `s = +-j w` of `w`, found exactly from
/// `gcd(D(s), D(-s))` as the exact roots `x = -u` of its even part in `x = s^2`. Irrational ones
/// are rounded to the nearest `f64`; the flag says whether all were rational.
fn imaginary_axis_poles(w: &Rf, method: Method) -> Result<(Vec<Rational>, bool), RealizationError> {
    let d = w.den();
    let g = d.gcd(&d.reflect());
    if deg(&g) < 2 {
        return Ok((Vec::new(), true));
    }
    // The pole at zero was removed before, so g is even: a polynomial in x = s^2.
    let gx = even_in_x(&g);
    let roots = real_roots(&gx);
    if roots.nonreal > 0 {
        return Err(RealizationError::NotPositiveReal {
            method,
            reason: "complex poles symmetric about the imaginary axis".into(),
        });
    }
    let mut out = Vec::new();
    let mut all = true;
    for r in roots.roots {
        match r.value.signum() {
            s if s < 0 => {
                if !matches!(r.value, RealNumber::Rational(_)) {
                    all = false;
                }
                out.push(super::round_real(&r.value.neg()));
            }
            0 => {}
            _ => {
                return Err(RealizationError::NotPositiveReal {
                    method,
                    reason: "poles on the real axis symmetric about the origin".into(),
                })
            }
        }
    }
    Ok((out, all))
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::super::{realize, Method, Network};
    use crate::number::{parse_decimal, Rational};
    use crate::poly::{Poly, RationalFunction};

    fn dec(s: &str) -> Rational {
        parse_decimal(s).unwrap()
    }

    /// Eq. 53 of the report with its printed decimals taken exactly.
    pub(crate) fn flagship() -> RationalFunction<Rational> {
        RationalFunction::new(
            Poly::from_descending(vec![dec("1.702e5"), dec("2.192e6"), dec("6.498e5")]),
            Poly::from_descending(vec![dec("1"), dec("0.7527"), dec("0.4306")]),
        )
        .unwrap()
    }

    #[test]
    fn eq54_ladder_of_the_flagship() {
        let r = realize(&flagship(), Method::Ladder).unwrap();
        assert!(r.verification.is_exact());
        // Z = b11 + 1/(s/k12 + 1/b12 + 1/(m21 s + b21)).
        let Network::Series(top) = &r.network else {
            panic!("{}", r.network)
        };
        assert_eq!(top.len(), 2);
        let vals: Vec<f64> = r
            .network
            .elements()
            .iter()
            .map(|e| crate::number::rational_to_f64(&e.value))
            .collect();
        // b11 = 1.70e5, L = 1/k12 with k12 = 2.06e6, b12 = 4.36e6 as R = b12, m21 = 6.917e6, b21 = 1.932e6
        // (eq. 54, printed to 3-4 digits).
        let b11 = vals[0];
        let k12 = 1.0 / vals[1];
        assert!((b11 - 1.702e5).abs() / 1.702e5 < 1e-9, "{vals:?}");
        assert!((k12 - 2.06e6).abs() / 2.06e6 < 0.005, "{vals:?}");
        assert!((vals[2] - 4.36e6).abs() / 4.36e6 < 0.005, "{vals:?}");
        assert!((vals[3] - 6.917e6).abs() / 6.917e6 < 0.005, "{vals:?}");
        assert!((vals[4] - 1.932e6).abs() / 1.932e6 < 0.005, "{vals:?}");
    }

    #[test]
    fn ladder_refuses_a_minimum_function() {
        let z = rfi(&[1, 1, 1], &[1, 1, 4]);
        let e = realize(&z, Method::Ladder).unwrap_err();
        assert!(e.to_string().contains("minimum function"), "{e}");
    }
}
