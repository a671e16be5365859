//! Axis ranges and ticks: nice numbers on linear axes, decades on logarithmic ones, and the
//! tick labels (plain decimals, or engineering notation with SI prefixes).

use super::{Axis, Scale};

/// A tick on an axis.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Tick {
    pub(super) value: f64,
    pub(super) major: bool,
    pub(super) label: Option<String>,
}

/// An axis with its resolved range and ticks.
#[derive(Debug, Clone)]
pub(super) struct Resolved {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) ticks: Vec<Tick>,
}

/// Resolves an axis range and its ticks from the drawable data values. `pad` leaves a little room
/// beyond the data on a linear axis (for ordinates), except at a bound that is exactly zero;
/// `widen` lets a linear axis grow to whole tick steps (see [`linear_ticks`]).
pub(super) fn resolve(
    axis: &Axis,
    values: impl Iterator<Item = f64>,
    pad: bool,
    widen: bool,
) -> Resolved {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    match axis.scale {
        Scale::Linear => {
            let (lo, hi, widen) = match axis.range {
                Some((a, b)) if a.is_finite() && b.is_finite() => (a, b, false),
                _ if lo.is_finite() => {
                    let p = if pad { 0.03 * (hi - lo) } else { 0.0 };
                    let p = if p.is_finite() { p } else { 0.0 };
                    (
                        if lo == 0.0 { lo } else { lo - p },
                        if hi == 0.0 { hi } else { hi + p },
                        widen,
                    )
                }
                _ => (0.0, 1.0, true),
            };
            match axis.step {
                Some(step) => stepped_ticks(lo, hi, step, axis.range.is_some()),
                None => linear_ticks(lo, hi, widen),
            }
        }
        Scale::Log10 => {
            let (lo, hi, fixed) = match axis.range {
                Some((a, b)) if a > 0.0 && b.is_finite() && b > 0.0 => (a, b, true),
                // An abscissa that must not widen (an independent variable) ends at its data,
                // as a linear one does; otherwise the range grows to whole decades or steps.
                _ if lo.is_finite() => (lo, hi, !widen),
                _ => (1.0, 10.0, false),
            };
            log_ticks(lo, hi, fixed)
        }
    }
}

/// The nice number nearest to `x` (Heckbert): 1, 2, 5 or 10 times a power of ten.
pub(super) fn nice(x: f64, round: bool) -> f64 {
    let e = x.log10().floor();
    let f = x / 10f64.powf(e);
    let n = if round {
        if f < 1.5 {
            1.0
        } else if f < 3.0 {
            2.0
        } else if f < 7.0 {
            5.0
        } else {
            10.0
        }
    } else if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    n * 10f64.powf(e)
}

/// Ticks of a linear axis on multiples of `step`, or of `2^k step` when more than ten ticks
/// would fall in the range. Unless `fixed`, the range grows outwards to whole steps, and by one
/// more step at an end the data reach within 2% of the span (a phase of exactly -90 degrees is
/// not drawn on the frame).
pub(super) fn stepped_ticks(lo: f64, hi: f64, step: f64, fixed: bool) -> Resolved {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 1e6 * step {
        return linear_ticks(lo, hi, !fixed);
    }
    let mut step = step;
    while (hi - lo) / step > 9.0 {
        step *= 2.0;
    }
    let (mut a, mut b) = (lo, hi);
    if !fixed {
        let span = (hi - lo).max(step);
        a = (lo / step).floor() * step;
        b = (hi / step).ceil() * step;
        if lo - a < 0.02 * span {
            a -= step;
        }
        if b - hi < 0.02 * span {
            b += step;
        }
    }
    let first = (a / step - 1e-9).ceil() as i64;
    let last = (b / step + 1e-9).floor() as i64;
    let ticks = (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            Tick {
                value: v,
                major: true,
                label: Some(format_tick(v, step, use_exponent(&[a, b]))),
            }
        })
        .collect();
    Resolved {
        lo: a,
        hi: b,
        ticks,
    }
}

/// The largest magnitude a linear axis shows (beyond it spans overflow).
const LINEAR_LIMIT: f64 = 1e300;

/// Ticks of a linear axis. The step is a nice number (1, 2 or 5 times a power of ten) giving 4 to
/// 10 ticks; with `widen`, the range is widened to whole steps when that adds at most 8% of the
/// span, and otherwise kept at the data with the ticks inside it (an axis fits its data).
pub(super) fn linear_ticks(lo: f64, hi: f64, widen: bool) -> Resolved {
    let clamp = |v: f64| {
        if v.is_nan() {
            0.0
        } else {
            v.clamp(-LINEAR_LIMIT, LINEAR_LIMIT)
        }
    };
    let (mut lo, mut hi) = (clamp(lo.min(hi)), clamp(lo.max(hi)));
    if hi - lo <= 1e-12 * lo.abs().max(hi.abs()) || hi - lo < 1e-300 {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        lo -= pad;
        hi += pad;
    }
    let span = hi - lo;
    let base = 10f64.powf((span / 10.0).log10().floor());
    let mut best: Option<(f64, f64, f64, f64)> = None;
    for mult in [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0] {
        let step = mult * base;
        let (a, b) = ((lo / step).floor(), (hi / step).ceil());
        let n = b - a;
        if !(4.0..=10.0).contains(&n) {
            continue;
        }
        let waste = (n * step - span) / (n * step);
        let score = waste + 0.02 * (n - 6.0).abs();
        if best.is_none_or(|(s, ..)| score < s) {
            best = Some((score, step, a * step, b * step));
        }
    }
    let (step, wlo, whi) = match best {
        Some((_, step, a, b)) => (step, a, b),
        None => {
            let step = nice(nice(span, false) / 5.0, true);
            (step, (lo / step).floor() * step, (hi / step).ceil() * step)
        }
    };
    if widen && (whi - wlo - span) <= 0.08 * (whi - wlo) {
        lo = wlo;
        hi = whi;
    }
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    let count = last - first;
    let values: Vec<f64> = if count.is_finite() && (0.0..=40.0).contains(&count) {
        (0..=count as i64)
            .map(|k| (first + k as f64) * step)
            .collect()
    } else {
        vec![lo, hi]
    };
    let exponent = use_exponent(&values);
    let ticks = values
        .into_iter()
        .map(|v| Tick {
            value: v,
            major: true,
            label: Some(format_tick(v, step, exponent)),
        })
        .collect();
    Resolved { lo, hi, ticks }
}

/// The decades a logarithmic axis can show: the normal `f64` range.
const LOG_LIMIT: f64 = 307.0;

/// Ticks of a logarithmic axis, computed on the exponents (`log10` of the values), clamped to
/// `10^-307 .. 10^307` so that the work is bounded for any input. Unless `fixed`, each end is
/// moved outwards to the nearest 1, 2 or 5 times a power of ten, or to a whole decade when that
/// adds at most 10% of the span. Decades are labelled (every n-th when there are more than eight),
/// 2 and 5 too on axes of at most two decades; minor ticks at 2..9 only up to twelve decades.
pub(super) fn log_ticks(lo: f64, hi: f64, fixed: bool) -> Resolved {
    let clamp = |e: f64| {
        if e.is_nan() {
            0.0
        } else {
            e.clamp(-LOG_LIMIT, LOG_LIMIT)
        }
    };
    let (mut a, mut b) = (clamp(lo.log10()), clamp(hi.log10()));
    if a > b {
        std::mem::swap(&mut a, &mut b);
    }
    if b - a < 1e-9 {
        a = clamp(a - 0.5);
        b = clamp(b + 0.5);
    }
    if !fixed {
        let (da, db) = (a.floor(), b.ceil());
        let outward = |e: f64, down: bool| -> f64 {
            let d = e.floor();
            let steps = [0.0, 2f64.log10(), 5f64.log10(), 1.0];
            if down {
                steps
                    .iter()
                    .rev()
                    .map(|s| d + s)
                    .find(|&v| v <= e + 1e-9)
                    .unwrap_or(d)
            } else {
                steps
                    .iter()
                    .map(|s| d + s)
                    .find(|&v| v >= e - 1e-9)
                    .unwrap_or(d + 1.0)
            }
        };
        let (na, nb) = (outward(a, true), outward(b, false));
        if (db - da) - (nb - na) <= 0.1 * (db - da) {
            a = da;
            b = db;
        } else {
            a = na;
            b = nb;
        }
        a = clamp(a);
        b = clamp(b);
    }
    let decades = b - a;
    let every = ((decades / 8.0).ceil() as i64).max(1);
    let minor = decades <= 12.0;
    // Beyond 60 decades only the labelled decades get a tick (at most about 10).
    let sparse = decades > 60.0;
    let inner_decades = (b.floor() - a.ceil()) as i64 + 1;
    let label_25 = decades <= 2.0 || inner_decades < 2;
    let mut values: Vec<(f64, bool, bool)> = Vec::new();
    let (e0, e1) = (a.floor() as i64, b.ceil() as i64);
    for e in e0..=e1 {
        for m in 1..10u32 {
            if m > 1 && !minor {
                break;
            }
            let t = e as f64 + (m as f64).log10();
            if t < a - 1e-9 || t > b + 1e-9 {
                continue;
            }
            let major = m == 1;
            let labelled = (major && e.rem_euclid(every) == 0) || (label_25 && (m == 2 || m == 5));
            if sparse && !labelled {
                continue;
            }
            values.push((10f64.powf(t), major, labelled));
        }
    }
    let labelled: Vec<f64> = values.iter().filter(|v| v.2).map(|v| v.0).collect();
    let exponent = use_exponent(&labelled);
    let ticks = values
        .into_iter()
        .map(|(v, major, labelled)| Tick {
            value: v,
            major,
            label: labelled.then(|| format_tick(v, v, exponent)),
        })
        .collect();
    Resolved {
        lo: 10f64.powf(a),
        hi: 10f64.powf(b),
        ticks,
    }
}

/// Whether an axis labels its ticks in exponent form: when any nonzero label lies outside
/// `1e-3 ..= 1e4` (one notation per axis).
pub(super) fn use_exponent(values: &[f64]) -> bool {
    values
        .iter()
        .filter(|v| **v != 0.0)
        .any(|v| !(1e-3..=1e4).contains(&v.abs()))
}

/// Formats a tick value given the tick spacing (to choose the number of decimals), in plain
/// decimals or exponent form (`2.5e7`).
pub(super) fn format_tick(v: f64, step: f64, exponent: bool) -> String {
    if v == 0.0 || v.abs() < step.abs() * 1e-9 {
        return "0".to_string();
    }
    if exponent {
        return engineering(v, step);
    }
    let decimals = (-(step.abs().log10().floor())).max(0.0) as usize;
    trimmed(v, decimals)
}

/// The SI prefixes of engineering notation, by their power of ten.
const PREFIXES: [(i32, &str); 17] = [
    (-24, "y"),
    (-21, "z"),
    (-18, "a"),
    (-15, "f"),
    (-12, "p"),
    (-9, "n"),
    (-6, "\u{b5}"),
    (-3, "m"),
    (0, ""),
    (3, "k"),
    (6, "M"),
    (9, "G"),
    (12, "T"),
    (15, "P"),
    (18, "E"),
    (21, "Z"),
    (24, "Y"),
];

/// A tick value in engineering notation: a mantissa in `[1, 1000)` with as many decimals as the
/// tick spacing `step` needs and an SI prefix (`50k`, `1m`, `10µ`, `2.5M`); beyond the prefixes
/// (`1e-24 .. 1e27`) the exponent form `1e30`.
pub(super) fn engineering(v: f64, step: f64) -> String {
    let mut e3 = ((v.abs().log10() / 3.0).floor() * 3.0) as i32;
    let scale = |e: i32| 10f64.powi(e);
    let decimals = |e: i32| -> usize {
        (-((step.abs() / scale(e)).log10().floor())).clamp(0.0, 10.0) as usize
    };
    let mut text = trimmed(v / scale(e3), decimals(e3));
    // A mantissa that rounds up to 1000 moves to the next prefix.
    if text.parse::<f64>().is_ok_and(|m| m.abs() >= 1000.0) {
        e3 += 3;
        text = trimmed(v / scale(e3), decimals(e3));
    }
    match PREFIXES.iter().find(|(e, _)| *e == e3) {
        Some((_, prefix)) => format!("{text}{prefix}"),
        None => {
            let e = v.abs().log10().floor() as i32;
            format!("{}e{e}", trimmed(v / scale(e), 2))
        }
    }
}

/// `v` with at most `decimals` decimals, without trailing zeros and without a negative zero.
fn trimmed(v: f64, decimals: usize) -> String {
    let text = format!("{:.*}", decimals.min(10), v);
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        return text[1..].to_string();
    }
    text
}
