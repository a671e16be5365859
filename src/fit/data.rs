//! Reading sampled frequency responses: CSV with a header naming the columns, and Touchstone
//! v1 and v2 files (pure functions of the text; the CLI reads the file).
//!
//! # CSV
//! The first line that is not blank and not a comment (`#` or `!`) is the header. Its first column
//! names the frequency: `f` (also `freq`, `f_hz`, `hz`) in Hz, or `w` (also `omega`, `w_rad_s`)
//! in rad/s. The remaining columns come in pairs, one pair per entry of the response: `re,im`,
//! `mag,phase_deg` or `mag_db,phase_deg` for a one-port; for a multiport the same names with the
//! entry's row and column appended, in row-major order (`re11,im11,re12,im12,re21,...`). A column
//! `weight` (anywhere after the frequency) gives a weight to each row. [`CsvOverrides`] may supply
//! the frequency unit and the pair format instead (then a header of numbers is data).
//!
//! # Touchstone
//! Version 1 (Agilent/EIA-IBIS 1.1) and version 2.0. The option line `# <unit> <parameter>
//! <format> R <ohms>` sets the frequency unit (`Hz`, `kHz`, `MHz`, `GHz`; default `GHz`), the
//! parameter (`S`, `Y`, `Z`, `H`, `G`; default `S`), the format (`RI`, `MA` magnitude and angle
//! in degrees, `DB` 20 log10 of the magnitude and angle; default `MA`) and the reference
//! resistance (default 50 ohm). The port count comes from the extension (`.s2p`, `.z1p`) or from
//! `[Number of Ports]` in a v2 file. A record is the frequency followed by `2 n^2` numbers; in v1
//! a two-port record is ordered `11 21 12 22` and larger ones row by row; v2 two-ports follow
//! `[Two-Port Data Order]`. Version 1 `Z` and `Y` data are normalized to the reference resistance
//! and are de-normalized here (`Z = R z`, `Y = y / R`); version 2 data are in ohms and siemens.
//! Two-port noise data (records after the frequency decreases, five numbers each) end the data.
//!
//! Frequencies are returned in rad/s (`w = 2 pi f`). They must be finite, positive and strictly
//! increasing; every value must be finite. Each violation is a [`DataError`] with its line and
//! column (1-based).
//!
//! # References
//! - EIA/IBIS Open Forum, *Touchstone File Format Specification*, version 1.1 (2002) and
//!   version 2.0 (2009).

use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt;

/// The kind of parameter a response holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Parameter {
    /// Impedance (ohm, or N s/m for a mechanical impedance).
    Z,
    /// Admittance.
    Y,
    /// Scattering parameters.
    S,
    /// Hybrid parameters.
    H,
    /// Inverse hybrid parameters.
    G,
    /// Not stated (CSV); treated as an immittance by the passivity test.
    Unknown,
}

impl Parameter {
    /// Whether passivity means `Re H(jw) >= 0` (impedance, admittance or unknown).
    pub fn is_immittance(self) -> bool {
        matches!(self, Parameter::Z | Parameter::Y | Parameter::Unknown)
    }
}

/// A sampled frequency response of a `ports x ports` system.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyData {
    /// The frequencies in rad/s, strictly increasing; the first may be 0 (a DC sample), the
    /// others are positive.
    pub omega: Vec<f64>,
    /// The number of ports.
    pub ports: usize,
    /// `values[k]` is the response at `omega[k]`, row-major (`ports * ports` entries).
    pub values: Vec<Vec<Complex64>>,
    /// What the values are.
    pub parameter: Parameter,
    /// The reference resistance of a Touchstone file (ohm).
    pub reference: Option<f64>,
    /// Optional weights, one per frequency.
    pub weights: Option<Vec<f64>>,
}

/// Where in the text a problem was found (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Location {
    /// The line.
    pub line: usize,
    /// The column (of the first character of the offending token).
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}", self.line, self.column)
    }
}

/// A malformed data file or response.
#[derive(Debug, Clone, PartialEq)]
pub enum DataError {
    /// The text holds no data lines.
    Empty,
    /// A token is not what was expected there.
    Syntax {
        /// Where.
        at: Location,
        /// What was expected.
        expected: String,
        /// What was found.
        found: String,
    },
    /// A number is NaN or infinite.
    NotFinite {
        /// Where.
        at: Location,
        /// The token.
        found: String,
    },
    /// A frequency is negative, or zero after the first sample.
    NonPositiveFrequency {
        /// Where.
        at: Location,
        /// The frequency as written (in the file's unit).
        value: f64,
    },
    /// A frequency is not larger than the one before it (a duplicate or a decrease).
    NonIncreasingFrequency {
        /// Where.
        at: Location,
        /// The previous frequency (file unit).
        previous: f64,
        /// This one.
        value: f64,
    },
    /// A record does not hold `1 + 2 n^2` numbers for `n` ports.
    ParameterCount {
        /// Where the record starts.
        at: Location,
        /// The port count.
        ports: usize,
        /// The numbers expected in a record (frequency included).
        expected: usize,
        /// The numbers found.
        found: usize,
    },
    /// A row has a different number of columns than the header.
    ColumnCount {
        /// Where.
        at: Location,
        /// The header's column count.
        expected: usize,
        /// The row's.
        found: usize,
    },
    /// A weight is negative or not finite.
    BadWeight {
        /// Where.
        at: Location,
        /// The value.
        value: f64,
    },
    /// The port count is not stated and cannot be inferred.
    UnknownPortCount,
    /// A response given as arrays is inconsistent (index of the first bad sample).
    Shape {
        /// What is wrong.
        what: String,
    },
    /// The file holds more samples than [`crate::limits::MAX_FIT_SAMPLES`].
    TooLarge(crate::limits::LimitExceeded),
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DataError::TooLarge(l) => write!(f, "{l}"),
            DataError::Empty => write!(f, "the file holds no data"),
            DataError::Syntax {
                at,
                expected,
                found,
            } => write!(f, "{at}: expected {expected}, found `{found}`"),
            DataError::NotFinite { at, found } => {
                write!(f, "{at}: `{found}` is not a finite number")
            }
            DataError::NonPositiveFrequency { at, value } => {
                write!(
                    f,
                    "{at}: the frequency {value} is not positive (only the first sample may be at 0)"
                )
            }
            DataError::NonIncreasingFrequency {
                at,
                previous,
                value,
            } => write!(
                f,
                "{at}: the frequency {value} does not increase on the previous one ({previous})"
            ),
            DataError::ParameterCount {
                at,
                ports,
                expected,
                found,
            } => write!(
                f,
                "{at}: a record of a {ports}-port holds {expected} numbers (the frequency and \
                 {} pairs), found {found}",
                ports * ports
            ),
            DataError::ColumnCount {
                at,
                expected,
                found,
            } => write!(
                f,
                "{at}: the header names {expected} columns, this row has {found}"
            ),
            DataError::BadWeight { at, value } => {
                write!(
                    f,
                    "{at}: the weight {value} is not a finite non-negative number"
                )
            }
            DataError::UnknownPortCount => write!(
                f,
                "the port count is unknown: name the file .sNp/.zNp/.yNp or give [Number of Ports]"
            ),
            DataError::Shape { what } => write!(f, "inconsistent response: {what}"),
        }
    }
}

impl std::error::Error for DataError {}

/// The unit of a frequency column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrequencyUnit {
    /// Hertz (scaled by `2 pi` to rad/s).
    Hz,
    /// Kilohertz.
    KHz,
    /// Megahertz.
    MHz,
    /// Gigahertz.
    GHz,
    /// Radians per second.
    RadPerSecond,
}

impl FrequencyUnit {
    fn to_rad_s(self, x: f64) -> f64 {
        match self {
            FrequencyUnit::Hz => 2.0 * PI * x,
            FrequencyUnit::KHz => 2.0 * PI * 1e3 * x,
            FrequencyUnit::MHz => 2.0 * PI * 1e6 * x,
            FrequencyUnit::GHz => 2.0 * PI * 1e9 * x,
            FrequencyUnit::RadPerSecond => x,
        }
    }
}

/// How a complex value is written as two numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairFormat {
    /// Real and imaginary parts.
    RealImag,
    /// Magnitude and angle in degrees.
    MagPhase,
    /// `20 log10` of the magnitude and angle in degrees.
    DbPhase,
}

impl PairFormat {
    fn value(self, a: f64, b: f64) -> Complex64 {
        match self {
            PairFormat::RealImag => Complex64::new(a, b),
            PairFormat::MagPhase => Complex64::from_polar(a, b.to_radians()),
            PairFormat::DbPhase => Complex64::from_polar(10f64.powf(a / 20.0), b.to_radians()),
        }
    }
}

/// Choices that override (or replace) a CSV header.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CsvOverrides {
    /// The unit of the first column.
    pub frequency: Option<FrequencyUnit>,
    /// The format of every pair of columns.
    pub format: Option<PairFormat>,
}

/// One token of a line with its column.
struct Token<'a> {
    text: &'a str,
    column: usize,
}

fn split_tokens(line: &str, sep: impl Fn(char) -> bool) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    for (i, c) in line.char_indices() {
        if sep(c) {
            if let Some(s) = start.take() {
                out.push(Token {
                    text: &line[s..i],
                    column: line[..s].chars().count() + 1,
                });
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(s) = start {
        out.push(Token {
            text: &line[s..],
            column: line[..s].chars().count() + 1,
        });
    }
    out
}

fn number(tok: &Token<'_>, line: usize) -> Result<f64, DataError> {
    let at = Location {
        line,
        column: tok.column,
    };
    let x: f64 = tok.text.parse().map_err(|_| DataError::Syntax {
        at,
        expected: "a number".into(),
        found: tok.text.into(),
    })?;
    if !x.is_finite() {
        return Err(DataError::NotFinite {
            at,
            found: tok.text.into(),
        });
    }
    Ok(x)
}

/// Checks a new frequency against the previous one. The first frequency may be 0 (a DC sample,
/// which Touchstone allows); every other must be positive and larger than the one before.
fn check_frequency(x: f64, previous: Option<f64>, at: Location) -> Result<(), DataError> {
    if x < 0.0 || (x == 0.0 && previous.is_some()) {
        return Err(DataError::NonPositiveFrequency { at, value: x });
    }
    if let Some(p) = previous {
        if x <= p {
            return Err(DataError::NonIncreasingFrequency {
                at,
                previous: p,
                value: x,
            });
        }
    }
    Ok(())
}

fn strip_comment<'a>(line: &'a str, marks: &[char]) -> &'a str {
    match line.find(|c| marks.contains(&c)) {
        Some(i) => &line[..i],
        None => line,
    }
}

/// What a CSV column holds.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Column {
    First(PairFormat),
    Second,
    Weight,
}

fn parse_header_name(name: &str) -> Option<(PairFormat, bool, String)> {
    // Returns the format, whether it is the first of the pair, and the entry suffix.
    let lower = name.trim().to_ascii_lowercase();
    let prefixes: [(&str, PairFormat, bool); 6] = [
        ("mag_db", PairFormat::DbPhase, true),
        ("db", PairFormat::DbPhase, true),
        ("mag", PairFormat::MagPhase, true),
        ("re", PairFormat::RealImag, true),
        ("im", PairFormat::RealImag, false),
        ("phase_deg", PairFormat::MagPhase, false),
    ];
    for (p, fmt, first) in prefixes {
        if let Some(rest) = lower.strip_prefix(p) {
            let rest = rest.trim_start_matches('_');
            if rest.chars().all(|c| c.is_ascii_digit()) {
                return Some((fmt, first, rest.to_string()));
            }
        }
    }
    if let Some(rest) = lower.strip_prefix("phase") {
        let rest = rest.trim_start_matches('_');
        if rest.chars().all(|c| c.is_ascii_digit()) {
            return Some((PairFormat::MagPhase, false, rest.to_string()));
        }
    }
    None
}

/// Parses a CSV frequency response (see the module documentation).
pub fn parse_csv(text: &str, overrides: CsvOverrides) -> Result<FrequencyData, DataError> {
    // A byte-order mark (as spreadsheet programs write) is not part of the header.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    within_sample_limit(parse_csv_text(text, overrides)?)
}

/// Refuses data above [`crate::limits::MAX_FIT_SAMPLES`] before any fit starts.
fn within_sample_limit(data: FrequencyData) -> Result<FrequencyData, DataError> {
    use crate::limits::{LimitExceeded, MAX_FIT_SAMPLES};
    if data.omega.len() > MAX_FIT_SAMPLES {
        return Err(DataError::TooLarge(LimitExceeded::new(
            "the number of frequency samples",
            data.omega.len(),
            MAX_FIT_SAMPLES,
            "cauer::limits::MAX_FIT_SAMPLES",
        )));
    }
    Ok(data)
}

fn parse_csv_text(text: &str, overrides: CsvOverrides) -> Result<FrequencyData, DataError> {
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, strip_comment(l, &['#', '!'])))
        .filter(|(_, l)| !l.trim().is_empty())
        .collect();
    let Some(&(header_line, header)) = lines.first() else {
        return Err(DataError::Empty);
    };
    let sep = |c: char| c == ',' || c == ';' || c == '\t';
    let header_tokens = split_tokens(header, sep);
    let header_is_data = header_tokens
        .first()
        .is_some_and(|t| t.text.trim().parse::<f64>().is_ok());
    let ncols;
    let mut unit = overrides.frequency;
    let mut columns: Vec<Column> = Vec::new();
    let data_lines: &[(usize, &str)];
    if header_is_data {
        // No header: the overrides say what the columns are.
        let format = overrides.format.unwrap_or(PairFormat::RealImag);
        if unit.is_none() {
            return Err(DataError::Syntax {
                at: Location {
                    line: header_line,
                    column: 1,
                },
                expected: "a header naming the columns (f or w, then re,im / mag,phase_deg / \
                           mag_db,phase_deg), or the frequency unit given as an option"
                    .into(),
                found: header_tokens[0].text.trim().into(),
            });
        }
        ncols = header_tokens.len();
        columns.extend((1..ncols).map(|i| {
            if i % 2 == 1 {
                Column::First(format)
            } else {
                Column::Second
            }
        }));
        data_lines = &lines[..];
    } else {
        ncols = header_tokens.len();
        let first = without_unit(header_tokens[0].text.trim()).to_ascii_lowercase();
        let header_unit = match first.as_str() {
            "f" | "freq" | "frequency" | "f_hz" | "hz" | "freq_hz" => Some(FrequencyUnit::Hz),
            "w" | "omega" | "w_rad_s" | "rad/s" | "omega_rad_s" => {
                Some(FrequencyUnit::RadPerSecond)
            }
            _ => None,
        };
        if header_unit.is_none() && unit.is_none() {
            return Err(DataError::Syntax {
                at: Location {
                    line: header_line,
                    column: header_tokens[0].column,
                },
                expected: "the frequency column `f` (Hz) or `w` (rad/s)".into(),
                found: header_tokens[0].text.trim().into(),
            });
        }
        unit = unit.or(header_unit);
        let mut pending: Option<(PairFormat, String, Location)> = None;
        for tok in &header_tokens[1..] {
            let at = Location {
                line: header_line,
                column: tok.column,
            };
            let name = without_unit(tok.text.trim());
            if name.eq_ignore_ascii_case("weight") || name.eq_ignore_ascii_case("w_weight") {
                if pending.is_some() {
                    return Err(DataError::Syntax {
                        at,
                        expected: "the second column of a pair".into(),
                        found: name.into(),
                    });
                }
                columns.push(Column::Weight);
                continue;
            }
            let Some((fmt, is_first, suffix)) = parse_header_name(name) else {
                return Err(DataError::Syntax {
                    at,
                    expected: "a column named re, im, mag, mag_db, phase_deg or weight".into(),
                    found: name.into(),
                });
            };
            match (&pending, is_first) {
                (None, true) => {
                    let fmt = overrides.format.unwrap_or(fmt);
                    pending = Some((fmt, suffix, at));
                    columns.push(Column::First(fmt));
                }
                (Some((pf, ps, _)), false) => {
                    let matches = match (pf, fmt) {
                        (PairFormat::RealImag, PairFormat::RealImag) => true,
                        (PairFormat::MagPhase | PairFormat::DbPhase, PairFormat::MagPhase) => true,
                        _ => overrides.format.is_some(),
                    };
                    if !matches || *ps != suffix {
                        return Err(DataError::Syntax {
                            at,
                            expected: format!(
                                "the partner of the previous column ({}{ps})",
                                if *pf == PairFormat::RealImag {
                                    "im"
                                } else {
                                    "phase_deg"
                                }
                            ),
                            found: name.into(),
                        });
                    }
                    pending = None;
                    columns.push(Column::Second);
                }
                (None, false) => {
                    return Err(DataError::Syntax {
                        at,
                        expected: "the first column of a pair (re, mag or mag_db)".into(),
                        found: name.into(),
                    })
                }
                (Some(_), true) => {
                    return Err(DataError::Syntax {
                        at,
                        expected: "the second column of a pair (im or phase_deg)".into(),
                        found: name.into(),
                    })
                }
            }
        }
        if let Some((_, _, at)) = pending {
            return Err(DataError::Syntax {
                at,
                expected: "a pair of columns".into(),
                found: "a single column".into(),
            });
        }
        data_lines = &lines[1..];
    }
    let unit = unit.expect("set above");
    let pairs = columns
        .iter()
        .filter(|c| matches!(c, Column::First(_)))
        .count();
    let ports = (pairs as f64).sqrt().round() as usize;
    if pairs == 0 || ports * ports != pairs {
        return Err(DataError::ParameterCount {
            at: Location {
                line: header_line,
                column: 1,
            },
            ports: ports.max(1),
            expected: 1 + 2 * ports.max(1) * ports.max(1),
            found: 1 + 2 * pairs,
        });
    }
    let has_weight = columns.contains(&Column::Weight);
    let mut omega = Vec::new();
    let mut values = Vec::new();
    let mut weights = Vec::new();
    let mut previous: Option<f64> = None;
    for &(line, l) in data_lines {
        let toks = split_tokens(l, sep);
        if toks.len() != ncols {
            return Err(DataError::ColumnCount {
                at: Location { line, column: 1 },
                expected: ncols,
                found: toks.len(),
            });
        }
        let x = number(&toks[0], line)?;
        check_frequency(
            x,
            previous,
            Location {
                line,
                column: toks[0].column,
            },
        )?;
        previous = Some(x);
        omega.push(unit.to_rad_s(x));
        let mut row = Vec::with_capacity(pairs);
        let mut first: Option<(PairFormat, f64)> = None;
        let mut weight = 1.0;
        for (tok, col) in toks[1..].iter().zip(&columns) {
            let v = number(tok, line)?;
            match col {
                Column::First(fmt) => first = Some((*fmt, v)),
                Column::Second => {
                    let (fmt, a) = first.take().expect("pairs are checked in the header");
                    row.push(fmt.value(a, v));
                }
                Column::Weight => {
                    if v < 0.0 {
                        return Err(DataError::BadWeight {
                            at: Location {
                                line,
                                column: tok.column,
                            },
                            value: v,
                        });
                    }
                    weight = v;
                }
            }
        }
        values.push(row);
        weights.push(weight);
    }
    if omega.is_empty() {
        return Err(DataError::Empty);
    }
    Ok(FrequencyData {
        omega,
        ports,
        values,
        parameter: Parameter::Unknown,
        reference: None,
        weights: has_weight.then_some(weights),
    })
}

/// The port count and parameter implied by a file name's extension (`.s2p` is a 2-port of `S`
/// parameters), if it is a Touchstone name.
pub fn touchstone_extension(name: &str) -> Option<(Parameter, usize)> {
    let ext = name.rsplit_once('.')?.1.to_ascii_lowercase();
    let mut chars = ext.chars();
    let p = match chars.next()? {
        's' => Parameter::S,
        'z' => Parameter::Z,
        'y' => Parameter::Y,
        'h' => Parameter::H,
        'g' => Parameter::G,
        _ => return None,
    };
    let rest: String = chars.collect();
    let digits = rest.strip_suffix('p')?;
    let n: usize = digits.parse().ok()?;
    (n >= 1).then_some((p, n))
}

/// Parses a Touchstone v1 or v2 file. `ports` comes from the file name's extension (see
/// [`touchstone_extension`]); a v2 file may state it instead.
pub fn parse_touchstone(text: &str, ports: Option<usize>) -> Result<FrequencyData, DataError> {
    parse_touchstone_with(text, ports, None)
}

/// [`parse_touchstone`] with the parameter the extension implies, used when the option line
/// does not name one (the option line decides when it does).
pub fn parse_touchstone_with(
    text: &str,
    ports: Option<usize>,
    default_parameter: Option<Parameter>,
) -> Result<FrequencyData, DataError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    within_sample_limit(parse_touchstone_text(text, ports, default_parameter)?)
}

fn parse_touchstone_text(
    text: &str,
    ports: Option<usize>,
    default_parameter: Option<Parameter>,
) -> Result<FrequencyData, DataError> {
    let mut unit = FrequencyUnit::GHz;
    let mut parameter = default_parameter.unwrap_or(Parameter::S);
    let mut format = PairFormat::MagPhase;
    let mut reference = 50.0;
    let mut version2 = false;
    let mut ports = ports;
    let mut order_21_12 = true;
    let mut seen_option = false;
    let mut in_data = true;
    // Every numeric token of the network data, with its location.
    let mut numbers: Vec<(f64, Location)> = Vec::new();
    let mut line_starts: Vec<usize> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let l = strip_comment(raw, &['!']);
        let trimmed = l.trim();
        if trimmed.is_empty() {
            continue;
        }
        if trimmed.starts_with('#') {
            if seen_option {
                continue; // Later option lines are ignored (v1 rule).
            }
            seen_option = true;
            let toks = split_tokens(l, char::is_whitespace);
            let mut k = 1;
            // `#` may be glued to the first word.
            let first = toks[0].text.trim_start_matches('#');
            let mut words: Vec<(&str, usize)> = Vec::new();
            if !first.is_empty() {
                words.push((first, toks[0].column + 1));
            }
            while k < toks.len() {
                words.push((toks[k].text, toks[k].column));
                k += 1;
            }
            let mut j = 0;
            while j < words.len() {
                let (w, col) = words[j];
                let at = Location {
                    line: line_no,
                    column: col,
                };
                match w.to_ascii_lowercase().as_str() {
                    "hz" => unit = FrequencyUnit::Hz,
                    "khz" => unit = FrequencyUnit::KHz,
                    "mhz" => unit = FrequencyUnit::MHz,
                    "ghz" => unit = FrequencyUnit::GHz,
                    "s" => parameter = Parameter::S,
                    "y" => parameter = Parameter::Y,
                    "z" => parameter = Parameter::Z,
                    "h" => parameter = Parameter::H,
                    "g" => parameter = Parameter::G,
                    "ri" => format = PairFormat::RealImag,
                    "ma" => format = PairFormat::MagPhase,
                    "db" => format = PairFormat::DbPhase,
                    "r" => {
                        j += 1;
                        let Some(&(v, c)) = words.get(j) else {
                            return Err(DataError::Syntax {
                                at,
                                expected: "the reference resistance after R".into(),
                                found: "the end of the line".into(),
                            });
                        };
                        reference = number(&Token { text: v, column: c }, line_no)?;
                        if reference <= 0.0 {
                            return Err(DataError::Syntax {
                                at: Location {
                                    line: line_no,
                                    column: c,
                                },
                                expected: "a positive reference resistance".into(),
                                found: v.into(),
                            });
                        }
                    }
                    _ => {
                        return Err(DataError::Syntax {
                            at,
                            expected: "a frequency unit (Hz, kHz, MHz, GHz), a parameter (S, Y, \
                                       Z, H, G), a format (RI, MA, DB) or R <ohms>"
                                .into(),
                            found: w.into(),
                        })
                    }
                }
                j += 1;
            }
            continue;
        }
        if trimmed.starts_with('[') {
            let close = trimmed.find(']').ok_or_else(|| DataError::Syntax {
                at: Location {
                    line: line_no,
                    column: raw.find('[').unwrap_or(0) + 1,
                },
                expected: "a keyword closed by `]`".into(),
                found: trimmed.into(),
            })?;
            let key = trimmed[1..close].trim().to_ascii_lowercase();
            let arg = trimmed[close + 1..].trim();
            let arg_col = raw.len() - raw.trim_start().len() + close + 2;
            let at = Location {
                line: line_no,
                column: arg_col,
            };
            match key.as_str() {
                "version" => version2 = true,
                "number of ports" => {
                    let n: usize = arg.parse().map_err(|_| DataError::Syntax {
                        at,
                        expected: "a port count".into(),
                        found: arg.into(),
                    })?;
                    if let Some(p) = ports {
                        if p != n {
                            return Err(DataError::Syntax {
                                at,
                                expected: format!("{p} ports (as the file name says)"),
                                found: arg.into(),
                            });
                        }
                    }
                    ports = Some(n);
                }
                "two-port data order" => {
                    order_21_12 = match arg {
                        "21_12" => true,
                        "12_21" => false,
                        _ => {
                            return Err(DataError::Syntax {
                                at,
                                expected: "12_21 or 21_12".into(),
                                found: arg.into(),
                            })
                        }
                    }
                }
                "network data" => in_data = true,
                "noise data" | "end" => in_data = false,
                "matrix format" if !arg.eq_ignore_ascii_case("full") => {
                    return Err(DataError::Syntax {
                        at,
                        expected: "[Matrix Format] Full (Lower and Upper are not read yet)".into(),
                        found: arg.into(),
                    });
                }
                "reference" => {
                    if let Ok(r) = arg.split_whitespace().next().unwrap_or("").parse::<f64>() {
                        reference = r;
                    }
                }
                _ => {}
            }
            if version2 && key == "version" {
                in_data = false;
            }
            continue;
        }
        if !in_data {
            continue;
        }
        line_starts.push(numbers.len());
        for tok in split_tokens(l, char::is_whitespace) {
            let x = number(&tok, line_no)?;
            numbers.push((
                x,
                Location {
                    line: line_no,
                    column: tok.column,
                },
            ));
        }
    }
    let ports = ports.ok_or(DataError::UnknownPortCount)?;
    if ports == 0 {
        return Err(DataError::UnknownPortCount);
    }
    if numbers.is_empty() {
        return Err(DataError::Empty);
    }
    let per = 1 + 2 * ports * ports;
    // Version 1 files of up to two ports hold one record a line: check every line.
    if !version2 && ports <= 2 {
        for (k, &start) in line_starts.iter().enumerate() {
            let end = line_starts.get(k + 1).copied().unwrap_or(numbers.len());
            let count = end - start;
            if count != per {
                // Two-port noise data: five numbers after a frequency that does not increase.
                if ports == 2 && count == 5 && k > 0 {
                    let f = numbers[start].0;
                    let prev = numbers[line_starts[k - 1]].0;
                    if f <= prev {
                        numbers.truncate(start);
                        break;
                    }
                }
                return Err(DataError::ParameterCount {
                    at: numbers[start].1,
                    ports,
                    expected: per,
                    found: count,
                });
            }
        }
    }
    if !numbers.len().is_multiple_of(per) {
        let start = numbers.len() - numbers.len() % per;
        return Err(DataError::ParameterCount {
            at: numbers[start].1,
            ports,
            expected: per,
            found: numbers.len() - start,
        });
    }
    let scale = match (version2, parameter) {
        (false, Parameter::Z) => reference,
        (false, Parameter::Y) => 1.0 / reference,
        _ => 1.0,
    };
    let mut omega = Vec::new();
    let mut values = Vec::new();
    let mut previous: Option<f64> = None;
    for rec in numbers.chunks(per) {
        let (f, at) = rec[0];
        check_frequency(f, previous, at)?;
        previous = Some(f);
        omega.push(unit.to_rad_s(f));
        let mut row: Vec<Complex64> = rec[1..]
            .chunks(2)
            .map(|p| format.value(p[0].0, p[1].0) * scale)
            .collect();
        if ports == 2 && (!version2 || order_21_12) {
            row.swap(1, 2);
        }
        values.push(row);
    }
    Ok(FrequencyData {
        omega,
        ports,
        values,
        parameter,
        reference: Some(reference),
        weights: None,
    })
}

impl FrequencyData {
    /// A one-port response from arrays (`omega` in rad/s), checked like a file.
    pub fn one_port(omega: Vec<f64>, values: Vec<Complex64>) -> Result<Self, DataError> {
        if omega.len() != values.len() {
            return Err(DataError::Shape {
                what: format!("{} frequencies but {} values", omega.len(), values.len()),
            });
        }
        let mut previous = None;
        for (k, (&w, v)) in omega.iter().zip(&values).enumerate() {
            let at = Location {
                line: k + 1,
                column: 1,
            };
            if !w.is_finite() || !v.re.is_finite() || !v.im.is_finite() {
                return Err(DataError::NotFinite {
                    at,
                    found: format!("sample {}", k + 1),
                });
            }
            check_frequency(w, previous, at)?;
            previous = Some(w);
        }
        Ok(FrequencyData {
            omega,
            ports: 1,
            values: values.into_iter().map(|v| vec![v]).collect(),
            parameter: Parameter::Unknown,
            reference: None,
            weights: None,
        })
    }

    /// Checks data built by hand (its fields are public) as a file is checked: at least one port,
    /// one row of `ports^2` finite values a frequency, frequencies finite and increasing (the
    /// first may be 0, the others positive), one finite non-negative weight a frequency. The sample index stands for the
    /// line (`line k` is sample `k`, 1-based).
    pub fn validate(&self) -> Result<(), DataError> {
        let shape = |what: String| Err(DataError::Shape { what });
        if self.ports == 0 {
            return shape("zero ports".into());
        }
        if self.values.len() != self.omega.len() {
            return shape(format!(
                "{} frequencies but {} rows of values",
                self.omega.len(),
                self.values.len()
            ));
        }
        let mut previous = None;
        for (k, (&w, row)) in self.omega.iter().zip(&self.values).enumerate() {
            let at = Location {
                line: k + 1,
                column: 1,
            };
            if row.len() != self.ports * self.ports {
                return shape(format!(
                    "sample {} has {} values, a {}-port needs {}",
                    k + 1,
                    row.len(),
                    self.ports,
                    self.ports * self.ports
                ));
            }
            if !w.is_finite() || row.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
                return Err(DataError::NotFinite {
                    at,
                    found: format!("sample {}", k + 1),
                });
            }
            check_frequency(w, previous, at)?;
            previous = Some(w);
        }
        if let Some(weights) = &self.weights {
            if weights.len() != self.omega.len() {
                return shape(format!(
                    "{} frequencies but {} weights",
                    self.omega.len(),
                    weights.len()
                ));
            }
            for (k, &value) in weights.iter().enumerate() {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(DataError::BadWeight {
                        at: Location {
                            line: k + 1,
                            column: 1,
                        },
                        value,
                    });
                }
            }
        }
        Ok(())
    }

    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
}

/// A column name without the unit written after it in parentheses (`w (rad/s)`, `re (N s/m)`,
/// as `fit.csv` and most spreadsheets write them): the name decides the column, and the unit
/// of the frequency column is the name's (`w` rad/s, `f` Hz).
fn without_unit(name: &str) -> &str {
    match name
        .strip_suffix(')')
        .and_then(|n| n.rfind('(').map(|k| n[..k].trim_end()))
    {
        Some(bare) if !bare.is_empty() => bare,
        _ => name,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_re_im_in_hz() {
        let text = "# a comment\nf,re,im\n1,2,3\n2,4,5\n";
        let d = parse_csv(text, CsvOverrides::default()).unwrap();
        assert_eq!(d.ports, 1);
        assert!((d.omega[0] - 2.0 * PI).abs() < 1e-15);
        assert_eq!(d.values[1][0], Complex64::new(4.0, 5.0));
    }

    #[test]
    fn csv_mag_db_and_weights() {
        let text = "w,mag_db,phase_deg,weight\n1,20,90,2\n";
        let d = parse_csv(text, CsvOverrides::default()).unwrap();
        assert_eq!(d.omega[0], 1.0);
        assert!((d.values[0][0] - Complex64::new(0.0, 10.0)).norm() < 1e-12);
        assert_eq!(d.weights, Some(vec![2.0]));
    }

    #[test]
    fn csv_two_port() {
        let text = "w,re11,im11,re12,im12,re21,im21,re22,im22\n1,1,0,2,0,3,0,4,0\n";
        let d = parse_csv(text, CsvOverrides::default()).unwrap();
        assert_eq!(d.ports, 2);
        assert_eq!(d.values[0][1], Complex64::new(2.0, 0.0));
        assert_eq!(d.values[0][2], Complex64::new(3.0, 0.0));
    }

    #[test]
    fn csv_errors_are_located() {
        let e = parse_csv("w,re,im\n1,2,x\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(
            e,
            DataError::Syntax {
                at: Location { line: 2, column: 5 },
                ..
            }
        ));
        let e = parse_csv("w,re,im\n1,2,3\n1,2,3\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(
            e,
            DataError::NonIncreasingFrequency {
                at: Location { line: 3, .. },
                ..
            }
        ));
        let e = parse_csv("w,re,im\n-1,2,3\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(e, DataError::NonPositiveFrequency { .. }));
        // A DC sample is accepted first, and only first.
        let d = parse_csv("w,re,im\n0,2,0\n1,2,3\n", CsvOverrides::default()).unwrap();
        assert_eq!(d.omega[0], 0.0);
        let e = parse_csv("w,re,im\n0,2,0\n0,2,3\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(e, DataError::NonPositiveFrequency { .. }));
        let e = parse_csv("w,re,im\n1,NaN,3\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(
            e,
            DataError::NotFinite {
                at: Location { line: 2, column: 3 },
                ..
            }
        ));
        let e = parse_csv("w,re,im\n1,2\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(e, DataError::ColumnCount { .. }));
        let e = parse_csv("x,re,im\n1,2,3\n", CsvOverrides::default()).unwrap_err();
        assert!(e.to_string().contains("line 1, column 1"), "{e}");
        let e = parse_csv("w,re,phase_deg\n1,2,3\n", CsvOverrides::default()).unwrap_err();
        assert!(matches!(
            e,
            DataError::Syntax {
                at: Location { line: 1, column: 6 },
                ..
            }
        ));
    }

    #[test]
    fn csv_without_header_needs_the_unit() {
        let o = CsvOverrides {
            frequency: Some(FrequencyUnit::RadPerSecond),
            format: None,
        };
        let d = parse_csv("1,2,3\n2,3,4\n", o).unwrap();
        assert_eq!(d.len(), 2);
        assert!(parse_csv("1,2,3\n", CsvOverrides::default()).is_err());
    }

    #[test]
    fn touchstone_v1_z1p() {
        let text = "! comment\n# Hz Z RI R 2\n1 0.5 0.25\n2 1 0\n";
        let (p, n) = touchstone_extension("a.z1p").unwrap();
        assert_eq!((p, n), (Parameter::Z, 1));
        let d = parse_touchstone(text, Some(n)).unwrap();
        assert_eq!(d.parameter, Parameter::Z);
        // Version 1 impedances are normalized to R = 2.
        assert_eq!(d.values[0][0], Complex64::new(1.0, 0.5));
    }

    #[test]
    fn touchstone_v1_two_port_order() {
        let text = "# GHz S RI\n1 11 0 21 0 12 0 22 0\n";
        let d = parse_touchstone(text, Some(2)).unwrap();
        let re: Vec<f64> = d.values[0].iter().map(|z| z.re).collect();
        assert_eq!(re, vec![11.0, 12.0, 21.0, 22.0]);
        assert!((d.omega[0] - 2.0 * PI * 1e9).abs() < 1e-3);
    }

    #[test]
    fn touchstone_v2() {
        let text = "[Version] 2.0\n# MHz Y MA R 50\n[Number of Ports] 2\n\
                    [Two-Port Data Order] 12_21\n[Number of Frequencies] 1\n[Network Data]\n\
                    1 1 0 2 0\n 3 0 4 0\n[End]\n";
        let d = parse_touchstone(text, None).unwrap();
        let re: Vec<f64> = d.values[0].iter().map(|z| z.re).collect();
        assert_eq!(re, vec![1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn touchstone_errors() {
        let e = parse_touchstone("# Hz S RI\n1 1 0 2\n", Some(1)).unwrap_err();
        assert!(matches!(
            e,
            DataError::ParameterCount {
                ports: 1,
                expected: 3,
                found: 4,
                at: Location { line: 2, column: 1 }
            }
        ));
        let e = parse_touchstone("# Hz Q RI\n", Some(1)).unwrap_err();
        assert!(
            matches!(
                e,
                DataError::Syntax {
                    at: Location { line: 1, column: 6 },
                    ..
                }
            ),
            "{e:?}"
        );
        let e = parse_touchstone("# Hz S RI\n2 1 0\n1 1 0\n", Some(1)).unwrap_err();
        assert!(matches!(e, DataError::NonIncreasingFrequency { .. }));
        assert!(matches!(
            parse_touchstone("1 1 0\n", None),
            Err(DataError::UnknownPortCount)
        ));
    }
}
