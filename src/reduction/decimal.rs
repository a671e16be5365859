//! A one-pass reader of JSON numbers into correctly rounded `f64`s.
//!
//! The dense matrices of a `--ss` file are tens of thousands of decimals with 15 to 17
//! significant digits; reading them was a tenth of the whole `cauer reduce --no-hinf` at order
//! 400 (a strict scan of the number, then `f64::from_str` on its text: about 530 instructions a
//! number). [`read_json_number`] scans and converts in one pass (about 280), and returns exactly
//! what `f64::from_str` returns (the value rounded to nearest, ties to even):
//!
//! 1. The digits are read eight bytes at a time (a SWAR test finds how many of the eight are
//!    digits, three multiplications give their value) as `w 10^q`, with an integer `w < 10^19`
//!    (at most 19 significant digits; longer numbers go to `f64::from_str`).
//! 2. **Exact case** (Clinger): if `w <= 2^53` and `|q| <= 22`, both `w` and `10^|q|` are exact
//!    doubles and one correctly rounded multiplication or division gives the answer.
//! 3. **Interval case** (the idea of Eisel and Lemire): `5^q` is held as a 128-bit `P` with
//!    `0 <= 5^q 2^-e - P < 1`, so with `W = w 2^z` normalized to 64 bits the true value is
//!    `X' 2^(e + q - z)` for some real `X'` in `[X, X + 2^64)`, `X = W P` (192 bits, at least
//!    `2^190`). Rounding to nearest is monotone, so if `X - 2^64` and `X + 2^64` round to the
//!    same 53-bit mantissa and exponent, so does `X'`, and that is the answer. Otherwise (the
//!    two straddle a rounding boundary: none of the 2,671 numbers of the order-50 bench file
//!    does), and for results outside the normal range of `f64`, `f64::from_str` decides.
//!
//! The table of `P` covers `-QMAX <= q <= QMAX` and is computed once, exactly, with big
//! integers (`5^q` truncated for `q >= 0`, `floor(2^k / 5^-q)` for `q < 0`).
//!
//! # References
//! - W. D. Clinger, "How to read floating point numbers accurately", PLDI 1990.
//! - D. Lemire, "Number parsing at a gigabyte per second", Software: Practice and Experience 51
//!   (2021), with M. Eisel's algorithm.

use num_bigint::BigUint;
use std::sync::LazyLock;

/// The largest `|q|` of the table of powers of five.
const QMAX: i32 = 64;

/// `10^k` for `k <= 22`, each an exact double.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// `(P, e)` with `2^127 <= P < 2^128` and `0 <= 5^q 2^-e - P < 1`, for `q = -QMAX ..= QMAX`.
static POW5: LazyLock<Vec<(u128, i32)>> = LazyLock::new(|| {
    (-QMAX..=QMAX)
        .map(|q| {
            let five = BigUint::from(5u32).pow(q.unsigned_abs());
            let bits = five.bits() as i32;
            if q >= 0 {
                // 5^q = P 2^e + (the bits shifted out, less than 2^e).
                let p = if bits <= 128 {
                    five << (128 - bits) as usize
                } else {
                    five >> (bits - 128) as usize
                };
                (to_u128(&p), bits - 128)
            } else {
                // 2^(bits - 1) < 5^-q < 2^bits, so 2^k / 5^-q lies in (2^127, 2^128) for
                // k = 127 + bits, and its floor P is within 1 of it: 5^q = (P + d) 2^-k.
                let k = 127 + bits;
                let p = (BigUint::from(1u32) << k as usize) / five;
                (to_u128(&p), -k)
            }
        })
        .collect()
});

fn to_u128(p: &BigUint) -> u128 {
    p.iter_u64_digits()
        .enumerate()
        .fold(0u128, |acc, (i, d)| acc | (u128::from(d) << (64 * i)))
}

/// Reads the JSON number (`-? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?`) at the start
/// of `b`: its value, as `f64::from_str` would round it, and its length in bytes. `None` when `b`
/// does not start with a JSON number, or the number is outside the finite `f64` range.
pub(crate) fn read_json_number(b: &[u8]) -> Option<(f64, usize)> {
    let negative = b.first() == Some(&b'-');
    let mut i = usize::from(negative);
    // w holds the significant digits read so far (leading zeros of "0.00.." skipped), `count`
    // their number; a number of more than 19 goes to the fallback.
    let mut digits = Digits { w: 0, count: 0 };
    match b.get(i) {
        Some(b'0') => i += 1,
        Some(b'1'..=b'9') => i = digits.read(b, i),
        _ => return None,
    }
    let mut q: i64 = 0;
    if b.get(i) == Some(&b'.') {
        let start = i + 1;
        i = start;
        if digits.count == 0 {
            while b.get(i) == Some(&b'0') {
                i += 1;
            }
        }
        i = digits.read(b, i);
        if i == start {
            return None;
        }
        q = -((i - start) as i64);
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        let exp_negative = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let start = i;
        let mut exp: i64 = 0;
        while let Some(&c) = b.get(i) {
            if !c.is_ascii_digit() {
                break;
            }
            // Saturates far beyond any f64 exponent; the fallback below reads such numbers.
            exp = (exp * 10 + i64::from(c - b'0')).min(1 << 40);
            i += 1;
        }
        if i == start {
            return None;
        }
        q += if exp_negative { -exp } else { exp };
    }
    let value = if digits.count <= 19 {
        convert(digits.w, q)
    } else {
        None
    };
    let magnitude = match value {
        Some(v) => v,
        None => {
            // The text is ASCII by construction; `f64::from_str` reads the digits exactly.
            let text = std::str::from_utf8(&b[usize::from(negative)..i]).ok()?;
            text.parse::<f64>().ok()?
        }
    };
    if !magnitude.is_finite() {
        return None;
    }
    Some((if negative { -magnitude } else { magnitude }, i))
}

/// The significant digits of a number as they are read: their value `w` while `count <= 19`.
struct Digits {
    w: u64,
    count: usize,
}

impl Digits {
    /// Reads the run of ASCII digits starting at `i`, eight bytes at a time where the text
    /// goes on for eight more, and returns its end. Past 19 digits `w` is no longer kept (the
    /// count goes on).
    fn read(&mut self, b: &[u8], mut i: usize) -> usize {
        while let Some(chunk) = b.get(i..i + 8) {
            let v = u64::from_le_bytes(chunk.try_into().unwrap());
            // The number of leading digit bytes (the first byte is the low one).
            let k = (nondigit_mask(v).trailing_zeros() / 8) as usize;
            if k > 0 {
                if self.count + k <= 19 {
                    // The k digits moved to the top, behind 8 - k zero bytes (leading zeros).
                    self.w = self.w * POW10_U64[k] + eight_digits(v << (64 - 8 * k));
                }
                self.count += k;
                i += k;
            }
            if k < 8 {
                return i;
            }
        }
        while let Some(&c) = b.get(i) {
            let d = c.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            if self.count < 19 {
                self.w = self.w * 10 + u64::from(d);
            }
            self.count += 1;
            i += 1;
        }
        i
    }
}

/// `10^k` for `k <= 8`.
const POW10_U64: [u64; 9] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
];

/// The top bit of each byte of `v` that is not an ASCII digit set, at least for the first
/// (lowest) such byte: adding 0x46 carries into the top bit for bytes above b'9', subtracting
/// 0x30 borrows into it for bytes below b'0', and the digit bytes below the first non-digit
/// carry and borrow nothing. So `trailing_zeros / 8` counts the leading digits (8: all).
fn nondigit_mask(v: u64) -> u64 {
    (v.wrapping_add(0x4646_4646_4646_4646) | v.wrapping_sub(0x3030_3030_3030_3030))
        & 0x8080_8080_8080_8080
}

/// The value of eight ASCII digits loaded little-endian (the first digit in the low byte):
/// pairs, then quadruples, then the whole, each step one multiplication.
fn eight_digits(v: u64) -> u64 {
    let v = (v & 0x0f0f_0f0f_0f0f_0f0f).wrapping_mul(2561) >> 8;
    let v = (v & 0x00ff_00ff_00ff_00ff).wrapping_mul(6_553_601) >> 16;
    (v & 0x0000_ffff_0000_ffff).wrapping_mul(42_949_672_960_001) >> 32
}

/// `w 10^q` correctly rounded, or `None` when the fast cases cannot decide.
fn convert(w: u64, q: i64) -> Option<f64> {
    if w == 0 {
        return Some(0.0);
    }
    if w <= 1 << 53 && (-22..=22).contains(&q) {
        let x = w as f64;
        return Some(if q >= 0 {
            x * POW10[q as usize]
        } else {
            x / POW10[(-q) as usize]
        });
    }
    if !(-i64::from(QMAX)..=i64::from(QMAX)).contains(&q) {
        return None;
    }
    let (p, e) = POW5[(q + i64::from(QMAX)) as usize];
    let z = w.leading_zeros();
    let wn = u128::from(w << z);
    // X = W P as three 64-bit limbs (x2, x1, x0).
    let lo = wn * (p & u128::from(u64::MAX));
    let hi = wn * (p >> 64);
    let x0 = lo as u64;
    let (mid, carry) = (hi as u64).overflowing_add((lo >> 64) as u64);
    let x1 = mid;
    let x2 = ((hi >> 64) as u64).checked_add(u64::from(carry))?;
    // X - 2^64 and X + 2^64 (the true value lies strictly between them).
    let (below1, borrow) = x1.overflowing_sub(1);
    let below = (x2 - u64::from(borrow), below1, x0);
    let (above1, carry) = x1.overflowing_add(1);
    let above = (x2.checked_add(u64::from(carry))?, above1, x0);
    let r1 = round_53(below);
    if r1 != round_53(above) {
        return None;
    }
    let (m, t) = r1;
    // value = m 2^(t - 52 + e + q - z); the biased exponent of m 2^(...) with m in [2^52, 2^53).
    let biased = i64::from(t) + i64::from(e) + q - i64::from(z) + 1023;
    if !(1..=2046).contains(&biased) {
        return None;
    }
    Some(f64::from_bits(
        ((biased as u64) << 52) | (m & ((1 << 52) - 1)),
    ))
}

/// Rounds a 192-bit integer `(x2, x1, x0)` of at least `2^189` to 53 significant bits, to
/// nearest with ties to even: `(m, t)` with `m` in `[2^52, 2^53)` and the value `m 2^(t - 52)`.
fn round_53((x2, x1, x0): (u64, u64, u64)) -> (u64, u32) {
    let lz = x2.leading_zeros();
    let t = 191 - lz;
    // The bits of x2 below the 53 kept ones: `shift` of them (9 to 11, as x2 >= 2^61).
    let shift = 11 - lz;
    let mut m = x2 >> shift;
    let rest = x2 & ((1 << shift) - 1);
    let half = 1u64 << (shift - 1);
    let round_up = rest > half || (rest == half && (x1 | x0 != 0 || m & 1 == 1));
    let mut t = t;
    if round_up {
        m += 1;
        if m == 1 << 53 {
            m = 1 << 52;
            t += 1;
        }
    }
    (m, t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn check(s: &str) {
        let want: f64 = s.parse().unwrap();
        let (got, len) = read_json_number(s.as_bytes()).unwrap_or_else(|| panic!("{s}"));
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{s}: {got:e} against {want:e}"
        );
        assert_eq!(len, s.len(), "{s}");
    }

    #[test]
    fn agrees_with_from_str_on_hard_cases() {
        for s in [
            "0",
            "-0",
            "0.0",
            "1",
            "-1",
            "0.1",
            "0.2",
            "0.30000000000000004",
            "1e22",
            "1e23",
            "9007199254740993",
            "9007199254740992",
            "9007199254740991",
            "-2.0e-300",
            "6.02214076e23",
            "1.7976931348623157e308",
            "2.2250738585072014e-308",
            "4.9e-324",
            "2.5e-324",
            "123456789012345678",
            "1234567890123456789",
            "12345678901234567890",
            "0.000000000000000000000000000001234",
            "8.98846567431158e307",
            "1.0000000000000002",
            "0.9999999999999999",
            // Ties and near-ties: 2^53 + 1 and neighbours, exact halves of the last place.
            "9007199254740993.0",
            "9007199254740995",
            "9007199254740993.000000000001",
            "4503599627370496.5",
            "4503599627370497.5",
            "2.4703282292062327e-324",
            "1.00000000000000011102230246251565404236316680908203125",
            "7.2057594037927933e16",
            "1e-64",
            "1e64",
            "9.999999999999999e63",
            "1e-65",
            "-0.0123456789012345678",
            "3.0e0",
            "17E-1",
            "17e+1",
        ] {
            check(s);
        }
    }

    #[test]
    fn refuses_what_json_does_not_allow() {
        for s in [
            "", "-", "+1", ".5", "1.", "01x", "1e", "1e+", "-.5", "inf", "NaN", "1e999",
        ] {
            match read_json_number(s.as_bytes()) {
                None => {}
                // A leading "0" of "01x" is a whole number (the caller sees what follows).
                Some((v, len)) => assert!(s == "01x" && v == 0.0 && len == 1, "{s}"),
            }
        }
        assert_eq!(read_json_number(b"-1.5e0, 2"), Some((-1.5, 6)));
        assert_eq!(read_json_number(b"2]"), Some((2.0, 1)));
    }

    #[test]
    fn the_table_is_exact_where_it_can_be() {
        // 5^q for 0 <= q <= 55 fits in 128 bits: P 2^e is then exactly 5^q.
        for q in 0..=55u32 {
            let (p, e) = POW5[(q as i32 + QMAX) as usize];
            assert!(p >> 127 == 1);
            let shift = (-e) as u32;
            assert_eq!((p >> shift) << shift, p, "q = {q}");
            assert_eq!(p >> shift, 5u128.pow(q), "q = {q}");
        }
    }

    #[test]
    fn the_fast_cases_decide_the_bench_numbers() {
        // Every number of the order-50 bench file, by the exact or the interval case: the
        // fallback to `f64::from_str` is for the rare ambiguous ones, not the common case.
        let text = include_str!("../../benches/data/ss_n50.json");
        let (mut numbers, mut decided) = (0, 0);
        for token in text.split(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c))) {
            let b = token.as_bytes();
            if token.len() < 10 || !b[0].is_ascii_digit() && b[0] != b'-' {
                continue;
            }
            let (w, q) = digits_of(token);
            numbers += 1;
            if let Some(v) = convert(w, q) {
                decided += 1;
                assert_eq!(v, token.trim_start_matches('-').parse::<f64>().unwrap());
            }
        }
        assert!(
            numbers >= 2500 && decided == numbers,
            "{decided} of {numbers}"
        );
    }

    /// `(w, q)` of a decimal with at most 19 significant digits.
    fn digits_of(s: &str) -> (u64, i64) {
        let s = s.trim_start_matches('-');
        let (mantissa, exp) = s.split_once(['e', 'E']).unwrap_or((s, "0"));
        let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let digits = format!("{int}{frac}");
        let digits = digits.trim_start_matches('0');
        let w = if digits.is_empty() {
            0
        } else {
            digits.parse().unwrap()
        };
        (w, exp.parse::<i64>().unwrap() - frac.len() as i64)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        #[test]
        fn shortest_round_trip_decimals_come_back_bit_for_bit(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assume!(x.is_finite());
            for s in [format!("{x:?}"), format!("{x:e}"), format!("{:.17e}", x)] {
                let want: f64 = s.parse().unwrap();
                let (got, len) = read_json_number(s.as_bytes()).unwrap();
                prop_assert_eq!(got.to_bits(), want.to_bits(), "{}", s);
                prop_assert_eq!(len, s.len());
            }
        }

        #[test]
        fn random_decimals_agree_with_from_str(
            negative in any::<bool>(),
            int in 0u64..10_000_000_000,
            frac in "[0-9]{0,22}",
            exp in -80i32..80,
        ) {
            let s = format!(
                "{}{int}{}{frac}e{exp}",
                if negative { "-" } else { "" },
                if frac.is_empty() { "" } else { "." }
            );
            let want: f64 = s.parse().unwrap();
            let (got, len) = read_json_number(s.as_bytes()).unwrap();
            prop_assert_eq!(got.to_bits(), want.to_bits(), "{}", s);
            prop_assert_eq!(len, s.len());
        }
    }
}
