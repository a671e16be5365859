//! Element values for people: engineering notation with SI prefixes and unit symbols.
//!
//! One formatter for every drawing and text report ([`super::svg`], [`super::tikz`],
//! [`super::text`], [`super::dot`], the bond-graph drawings): `20 µF`, not `2e-5 F`; `2.315 mΩ`
//! with the Ohm sign; `2/3 F` where the exact value is a short fraction; and as many significant
//! digits as the value has (`1.2296 F`, not `1.23 F`). Machine output does not use it: JSON
//! carries plain numbers at full precision and exact strings ([`super::json`]), SPICE writes
//! `1.702000000e5` (the exponent form that every SPICE reads and that cannot be confused with
//! its own suffixes, where `m` is milli and `meg` is mega, see [`super::spice`]).
//!
//! # The rules
//! The value `v` is an exact rational (the element's value, or an `f64` read as the rational it
//! denotes). Its text is the first of:
//! 1. `0` when `v = 0`;
//! 2. a short fraction `p/q` (`q <= 99`, `|p| < 1000`, `v` not an integer) in the base unit
//!    (`2/3 F`, `1/3 Ω`);
//! 3. the prefix `10^(3k)` (p, n, µ, m, none, k, M, G, T) that puts the scaled magnitude
//!    `|v| / 10^(3k)` in `[1, 1000)` (none for `|v|` in `[0.1, 1)`: `0.5 F`, as normalized
//!    prototypes are printed), and then the scaled value as
//!    - its exact decimal when it terminates within 9 significant digits (`1.2296 F`, `20 µF`,
//!      `231.5 kN s/m`),
//!    - a short fraction as in 2 (`2/3 mF` for `2/3000 F`),
//!    - the shortest decimal that reads back as the same `f64` when it has at most `sig`
//!      significant digits (values computed in `f64`),
//!    - else the value rounded to `sig` significant digits (irrational values, long rationals).
//!
//! Masses and moments of inertia are the exception: SI prefixes attach to the gram, and
//! textbooks write neither `7.015 Gg` nor `7015 t` but `7.015 × 10⁶ kg`. So a value in `kg` or
//! `kg m²` takes no prefix; outside `[10⁻³, 10⁴)` it is written in scientific notation with a
//! power of ten (`7.015×10⁶ kg`, `2×10⁴ kg m²`), inside it as a plain decimal (`250 kg`).
//!
//! Unit symbols: `Ohm` is `Ω` (U+03A9), `m^2` is `m²`, micro is `µ` (U+00B5). The TeX form
//! ([`Engineering::tex`]) writes the same in LaTeX text mode (`$\mu$F`, `$\Omega$`,
//! `$7.015\times10^{6}$`), with no package beyond LaTeX's own.

use crate::number::{rational_to_f64, Rational};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// The SI prefixes from pico to tera, with their exponents of ten.
const PREFIXES: [(i32, &str, &str); 9] = [
    (-12, "p", "p"),
    (-9, "n", "n"),
    (-6, "µ", "$\\mu$"),
    (-3, "m", "m"),
    (0, "", ""),
    (3, "k", "k"),
    (6, "M", "M"),
    (9, "G", "G"),
    (12, "T", "T"),
];

/// The most significant digits an exact decimal is printed with.
const MAX_EXACT_DIGITS: usize = 9;

/// A value in engineering notation, in parts (see the module documentation).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Engineering {
    /// The number without its power of ten: `20`, `2.315`, `2/3`, `-1.5`.
    pub number: String,
    /// A power of ten written after the number (`× 10ⁿ`), for masses only.
    pub exponent: Option<i32>,
    /// The SI prefix in plain text (`µ`, `m`, `k`, ...; empty for none).
    pub prefix: &'static str,
    /// The same prefix in LaTeX text mode.
    prefix_tex: &'static str,
    /// The unit symbol (`F`, `Ω`, `N s/m`, `kg m²`), empty for a number without unit.
    pub unit: String,
}

impl Engineering {
    /// The plain-text (Unicode) form: `20 µF`, `2.315 mΩ`, `7.015×10⁶ kg`, `2/3 F`.
    pub fn text(&self) -> String {
        let mut s = self.number.clone();
        if let Some(e) = self.exponent {
            s.push_str("×10");
            s.push_str(&superscript(e));
        }
        if !self.prefix.is_empty() || !self.unit.is_empty() {
            s.push(' ');
            s.push_str(self.prefix);
            s.push_str(&self.unit);
        }
        s
    }

    /// The LaTeX text-mode form: `20~$\mu$F`, `2.315~m$\Omega$`, `$7.015\times10^{6}$~kg`.
    pub fn tex(&self) -> String {
        let mut s = match self.exponent {
            Some(e) => format!("${}\\times10^{{{e}}}$", self.number),
            None if self.number.contains('/') || self.number.starts_with('-') => {
                format!("${}$", self.number)
            }
            None => self.number.clone(),
        };
        if !self.prefix.is_empty() || !self.unit.is_empty() {
            s.push('~');
            s.push_str(self.prefix_tex);
            s.push_str(&unit_tex(&self.unit));
        }
        s
    }
}

/// The unit symbol of a unit as the crate spells it (`Ohm` → `Ω`, `kg m^2` → `kg m²`).
pub fn unit_symbol(unit: &str) -> String {
    unit.split(' ')
        .map(|w| match w {
            "Ohm" | "ohm" => "Ω".to_string(),
            w => w
                .replace("^2", "²")
                .replace("^3", "³")
                .replace("^-1", "⁻¹")
                .replace("^-2", "⁻²"),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A unit symbol in LaTeX text mode (`Ω` → `$\Omega$`, `m²` → `m\textsuperscript{2}`, spaces as
/// thin spaces).
pub fn unit_tex(symbol: &str) -> String {
    symbol
        .replace('Ω', "$\\Omega$")
        .replace('ω', "$\\omega$")
        .replace('²', "\\textsuperscript{2}")
        .replace('³', "\\textsuperscript{3}")
        .replace("⁻¹", "\\textsuperscript{$-1$}")
        .replace("⁻²", "\\textsuperscript{$-2$}")
        .replace(' ', "\\,")
}

/// The exponent `e` in superscript digits (`6` → `⁶`, `-3` → `⁻³`).
pub fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// Whether a unit takes no SI prefix (its base already carries one: the kilogram). A number
/// without unit takes none either (`0.05`, `2×10⁶`).
fn is_mass(symbol: &str) -> bool {
    symbol.starts_with("kg")
}

/// `v` in engineering notation with at most `sig` significant digits where it must be rounded.
pub fn engineering(v: &Rational, unit: &str, sig: usize) -> Engineering {
    let unit = unit_symbol(unit);
    let plain = |number: String, prefix: usize| Engineering {
        number,
        exponent: None,
        prefix: PREFIXES[prefix].1,
        prefix_tex: PREFIXES[prefix].2,
        unit: unit.clone(),
    };
    const NONE: usize = 4;
    if v.is_zero() {
        return plain("0".into(), NONE);
    }
    if let Some(f) = short_fraction(v) {
        return plain(f, NONE);
    }
    let x = rational_to_f64(v);
    if !x.is_finite() {
        // Beyond f64 (a value over 1e308): the exponent form of its rounding.
        return plain(format!("{x:e}"), NONE);
    }
    let decade = x.abs().log10().floor() as i32;
    if is_mass(&unit) || unit.is_empty() {
        if (-3..4).contains(&decade) {
            return plain(digits(v, 0, sig), NONE);
        }
        let mut e = plain(digits(v, decade, sig), NONE);
        // Rounding may carry the mantissa to 10 (9.9996 at 4 digits).
        if e.number.trim_start_matches('-').starts_with("10") && !e.number.contains('/') {
            e = plain(digits(v, decade + 1, sig), NONE);
            e.exponent = Some(decade + 1);
        } else {
            e.exponent = Some(decade);
        }
        return e;
    }
    // Tenths stay in the base unit (0.5 F, not 500 mF), as the normalized prototypes print.
    let k = if decade == -1 {
        0
    } else {
        decade.div_euclid(3).clamp(-4, 4)
    };
    let mut index = (k + 4) as usize;
    // A short fraction one submultiple up (2/3 mF for 2/3000 F).
    if k < 0 {
        if let Some(f) = short_fraction(&(v / pow10(3 * (k + 1)))) {
            return plain(f, index + 1);
        }
    }
    let mut number = digits(v, 3 * k, sig);
    // Rounding may carry the scaled value to 1000 (999.96 at 4 digits): the next prefix.
    if number.trim_start_matches('-').starts_with("1000") && index + 1 < PREFIXES.len() {
        index += 1;
        number = digits(v, 3 * (k + 1), sig);
    }
    plain(number, index)
}

/// `v` with its unit in plain text, rounded to `sig` significant digits where it must be.
pub fn value_text(v: &Rational, unit: &str, sig: usize) -> String {
    engineering(v, unit, sig).text()
}

/// `x` with its unit in plain text (an `f64` read as the rational it denotes).
pub fn f64_text(x: f64, unit: &str, sig: usize) -> String {
    match crate::number::rational_from_f64(x) {
        Ok(v) => value_text(&v, unit, sig),
        Err(_) => format!("{x} {}", unit_symbol(unit)),
    }
}

/// `v` with its unit in LaTeX text mode.
pub fn value_tex(v: &Rational, unit: &str, sig: usize) -> String {
    engineering(v, unit, sig).tex()
}

fn pow10(e: i32) -> Rational {
    let p = Rational::from_integer(BigInt::from(10).pow(e.unsigned_abs()));
    if e >= 0 {
        p
    } else {
        p.recip()
    }
}

/// `p/q` when `v` is a non-integer with `q <= 99` and `|p| < 1000`.
fn short_fraction(v: &Rational) -> Option<String> {
    if v.is_integer() {
        return None;
    }
    let (p, q) = (v.numer().to_i64()?, v.denom().to_i64()?);
    // Fractions whose decimal terminates in few digits read better as decimals (1/2 as 0.5).
    if terminating(v).is_some_and(|d| d <= 2) {
        return None;
    }
    (q <= 99 && p.abs() < 1000).then(|| format!("{p}/{q}"))
}

/// The number of decimals of `v` when its decimal expansion terminates (the denominator is
/// `2^a 5^b`): `max(a, b)`.
fn terminating(v: &Rational) -> Option<u32> {
    let mut q = v.denom().clone();
    let (two, five) = (BigInt::from(2), BigInt::from(5));
    let (mut a, mut b) = (0u32, 0u32);
    while q.is_even() {
        q /= &two;
        a += 1;
        if a > 64 {
            return None;
        }
    }
    while (&q % &five).is_zero() {
        q /= &five;
        b += 1;
        if b > 64 {
            return None;
        }
    }
    q.is_one().then_some(a.max(b))
}

/// The digits of `v / 10^shift` (magnitude in `[1e-3, 1e4)` for masses, `[1, 1000)` else):
/// the exact decimal, a short fraction, the shortest `f64` text of `v` shifted, or `sig`
/// rounded digits.
fn digits(v: &Rational, shift: i32, sig: usize) -> String {
    let scaled = v / pow10(shift);
    if let Some(d) = terminating(&scaled) {
        if d <= 12 {
            let n = (&scaled * pow10(d as i32)).to_integer();
            let text = n.abs().to_string();
            let significant = text.trim_start_matches('0').trim_end_matches('0').len();
            if significant <= MAX_EXACT_DIGITS {
                return decimal(&text, d as i32, n.is_negative());
            }
        }
    }
    if let Some(f) = short_fraction(&scaled) {
        return f;
    }
    // The shortest decimal that reads back as the same f64, e.g. `1e-1` or `3.14159e0`.
    let x = rational_to_f64(v);
    let shortest = format!("{:e}", x.abs());
    if let Some((mantissa, e)) = shortest.split_once('e') {
        let text = mantissa.replace('.', "");
        if let (true, Ok(e)) = (text.len() <= sig, e.parse::<i32>()) {
            let decimals = text.len() as i32 - 1 - e + shift;
            return decimal(&text, decimals, x < 0.0);
        }
    }
    crate::number::format_f64(rational_to_f64(&scaled), sig.max(1))
}

/// An integer `text` (digits of `|v| 10^d`) as a decimal with `d` decimals (`d < 0`: `-d`
/// zeros appended), zeros trimmed.
fn decimal(text: &str, d: i32, negative: bool) -> String {
    if d < 0 {
        let sign = if negative { "-" } else { "" };
        return format!("{sign}{text}{}", "0".repeat(d.unsigned_abs() as usize));
    }
    let d = d as usize;
    let padded = if text.len() <= d {
        format!("{}{text}", "0".repeat(d + 1 - text.len()))
    } else {
        text.to_string()
    };
    let (int, frac) = padded.split_at(padded.len() - d);
    let frac = frac.trim_end_matches('0');
    let sign = if negative { "-" } else { "" };
    if frac.is_empty() {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{parse_decimal, ratio};

    fn t(v: &str, unit: &str) -> String {
        value_text(&parse_decimal(v).unwrap(), unit, 4)
    }

    #[test]
    fn prefixes_and_unit_symbols() {
        assert_eq!(t("2e-5", "F"), "20 µF");
        assert_eq!(t("0.002315", "Ohm"), "2.315 mΩ");
        assert_eq!(t("701.5", "F"), "701.5 F");
        assert_eq!(t("231500", "N s/m"), "231.5 kN s/m");
        assert_eq!(t("1e-13", "F"), "0.1 pF");
        assert_eq!(t("5e15", "Ohm"), "5000 TΩ");
        assert_eq!(t("-0.0015", "H"), "-1.5 mH");
        assert_eq!(t("0", "H"), "0 H");
        assert_eq!(t("1", "Ohm"), "1 Ω");
    }

    #[test]
    fn the_digits_the_value_has() {
        assert_eq!(t("1.2296", "F"), "1.2296 F");
        assert_eq!(t("123456.789", "Ohm"), "123.456789 kΩ");
        // An f64 result keeps its shortest digits when they are few, else 4 of them.
        assert_eq!(f64_text(0.1, "H", 4), "0.1 H");
        assert_eq!(f64_text(0.01, "H", 4), "10 mH");
        assert_eq!(f64_text(std::f64::consts::PI, "H", 4), "3.142 H");
        assert_eq!(f64_text(999.96, "F", 6), "999.96 F");
        assert_eq!(f64_text(999.96, "F", 4), "1 kF");
        assert_eq!(f64_text(999.9649, "F", 4), "1 kF");
    }

    #[test]
    fn exact_fractions_where_short() {
        let v = |p, q| value_text(&ratio(p, q), "F", 4);
        assert_eq!(v(2, 3), "2/3 F");
        assert_eq!(v(1, 2), "0.5 F");
        assert_eq!(v(2, 3000), "2/3 mF");
        assert_eq!(v(1000, 3), "333.3 F");
        assert_eq!(value_text(&ratio(1, 3), "Ohm", 4), "1/3 Ω");
    }

    #[test]
    fn masses_take_powers_of_ten_not_prefixes() {
        assert_eq!(t("7.015e6", "kg"), "7.015×10⁶ kg");
        assert_eq!(t("20000", "kg m^2"), "2×10⁴ kg m²");
        assert_eq!(t("250", "kg"), "250 kg");
        assert_eq!(t("3200", "kg m^2"), "3200 kg m²");
        assert_eq!(t("0.0001", "kg"), "1×10⁻⁴ kg");
        assert_eq!(t("0.05", ""), "0.05");
        assert_eq!(t("2e6", ""), "2×10⁶");
        assert_eq!(
            engineering(&parse_decimal("7.015e6").unwrap(), "kg", 4).tex(),
            "$7.015\\times10^{6}$~kg"
        );
    }

    #[test]
    fn tex_forms() {
        let e = |v: &str, u: &str| engineering(&parse_decimal(v).unwrap(), u, 4).tex();
        assert_eq!(e("2e-5", "F"), "20~$\\mu$F");
        assert_eq!(e("0.002315", "Ohm"), "2.315~m$\\Omega$");
        assert_eq!(e("250", "kg m^2"), "250~kg\\,m\\textsuperscript{2}");
        assert_eq!(engineering(&ratio(2, 3), "F", 4).tex(), "$2/3$~F");
    }
}
