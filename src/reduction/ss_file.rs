//! The `--ss` state-space file of `cauer reduce` (JSON, `f64`).
//!
//! `{"A": .., "B": [[..]], "C": [[..]], "D": [[..]]}` with row-major nested arrays; `A` may
//! also be sparse, `{"n": N, "triplets": [[i, j, v], ..]}` (zero-based), or the name of a
//! Matrix Market file relative to the JSON file ([`super::sparse`]). Other keys are ignored.
//!
//! [`parse_ss_file`] reads a dense `A` by a fast path: serde_json checks the syntax of the
//! whole document and hands over the text of `A` unparsed, whose numbers are then read by
//! [`super::decimal`] (correctly rounded, the same bits as `f64::from_str` and serde_json's
//! `float_roundtrip` parser, and several times faster; the 400x400 `A` of the benchmarks once
//! took a quarter of the whole reduction's instructions). Anything the fast path does not
//! accept (a string or an object inside the rows, a number out of the `f64` range) sends the
//! whole document through the ordinary serde route, so every error keeps serde_json's message
//! with its line and column.

use super::decimal::read_json_number;
use super::sparse::{parse_matrix_market, SparseMatrix, SparseStateSpace};
use super::state_space::StateSpace;
use super::ReductionError;
use anyhow::Context;

/// The `A` entry of a state-space file: dense rows, sparse triplets or a Matrix Market file.
#[derive(Debug, Clone, PartialEq)]
pub enum AInput {
    /// Row-major nested arrays.
    Dense(Vec<Vec<f64>>),
    /// `{"n": N, "triplets": [[i, j, v], ..]}`.
    Triplets {
        /// The order.
        n: usize,
        /// The entries.
        triplets: Vec<(usize, usize, f64)>,
    },
    /// A Matrix Market file name, relative to the JSON file.
    File(String),
}

impl<'de> serde::Deserialize<'de> for AInput {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = AInput;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                write!(
                    f,
                    "rows of numbers, {{\"n\": N, \"triplets\": [[i, j, v], ..]}} or a Matrix Market file name"
                )
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<AInput, E> {
                Ok(AInput::File(v.to_string()))
            }
            fn visit_seq<S: serde::de::SeqAccess<'de>>(
                self,
                mut seq: S,
            ) -> Result<AInput, S::Error> {
                let mut rows = Vec::new();
                while let Some(r) = seq.next_element::<Vec<f64>>()? {
                    rows.push(r);
                }
                Ok(AInput::Dense(rows))
            }
            fn visit_map<M: serde::de::MapAccess<'de>>(
                self,
                mut map: M,
            ) -> Result<AInput, M::Error> {
                let (mut n, mut triplets) = (None, None);
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "n" => n = Some(map.next_value::<usize>()?),
                        "triplets" => {
                            triplets = Some(map.next_value::<Vec<(usize, usize, f64)>>()?)
                        }
                        _ => {
                            map.next_value::<serde::de::IgnoredAny>()?;
                        }
                    }
                }
                Ok(AInput::Triplets {
                    n: n.ok_or_else(|| serde::de::Error::missing_field("n"))?,
                    triplets: triplets
                        .ok_or_else(|| serde::de::Error::missing_field("triplets"))?,
                })
            }
        }
        d.deserialize_any(V)
    }
}

/// A `--ss` file.
#[derive(serde::Deserialize)]
#[allow(non_snake_case)]
pub struct SsFile {
    /// The state matrix.
    pub A: AInput,
    /// Input matrix rows.
    pub B: Vec<Vec<f64>>,
    /// Output matrix rows.
    pub C: Vec<Vec<f64>>,
    /// Feedthrough rows; a file without `D` (the common `D = 0`) has it empty here, and
    /// [`load_model`] reads that as the zero matrix of `C`'s rows by `B`'s columns.
    #[serde(default)]
    pub D: Vec<Vec<f64>>,
}

impl SsFile {
    /// The feedthrough rows, zeros of the right shape when the file has no `D`.
    fn feedthrough(&self) -> std::borrow::Cow<'_, [Vec<f64>]> {
        if self.D.is_empty() {
            let inputs = self.B.first().map_or(0, Vec::len);
            std::borrow::Cow::Owned(vec![vec![0.0; inputs]; self.C.len()])
        } else {
            std::borrow::Cow::Borrowed(&self.D)
        }
    }
}

/// A model read from a `--ss` file.
pub enum LoadedModel {
    /// Dense `A`.
    Dense(StateSpace),
    /// Sparse `A`.
    Sparse(SparseStateSpace),
}

fn rows_to_mat(
    what: &'static str,
    rows: &[Vec<f64>],
    ncols: usize,
) -> Result<faer::Mat<f64>, ReductionError> {
    let nc = rows.first().map_or(ncols, |r| r.len());
    if let Some(bad) = rows.iter().find(|r| r.len() != nc) {
        return Err(ReductionError::DimensionMismatch {
            what,
            expected: (rows.len(), nc),
            found: (rows.len(), bad.len()),
        });
    }
    Ok(faer::Mat::from_fn(rows.len(), nc, |i, j| rows[i][j]))
}

/// Builds the model of a parsed `--ss` file; `read` gives the text of a Matrix Market file
/// named in it (the caller resolves it relative to the JSON file).
pub fn load_model(
    f: &SsFile,
    read: &dyn Fn(&str) -> anyhow::Result<String>,
) -> anyhow::Result<LoadedModel> {
    let sparse = match &f.A {
        AInput::Dense(rows) => {
            if let Some(bad) = rows.iter().find(|r| r.len() != rows.len()) {
                return Err(ReductionError::DimensionMismatch {
                    what: "A",
                    expected: (rows.len(), rows.len()),
                    found: (rows.len(), bad.len()),
                }
                .into());
            }
            return Ok(LoadedModel::Dense(StateSpace::from_rows(
                rows,
                &f.B,
                &f.C,
                &f.feedthrough(),
            )?));
        }
        AInput::Triplets { n, triplets } => SparseMatrix::from_triplets(*n, triplets.clone())?,
        AInput::File(name) => {
            let text = read(name)?;
            parse_matrix_market(&text).with_context(|| format!("in {name}"))?
        }
    };
    let n = sparse.n;
    let b = rows_to_mat("B", &f.B, 0)?;
    let d = rows_to_mat("D", &f.feedthrough(), b.ncols())?;
    let c = rows_to_mat("C", &f.C, n)?;
    Ok(LoadedModel::Sparse(SparseStateSpace::new(
        &sparse, b, c, d,
    )?))
}

/// The document with `A` replaced by a placeholder (the fast path of [`parse_ss_file`]).
#[derive(serde::Deserialize)]
#[allow(non_snake_case, dead_code)]
struct OtherFields {
    A: serde::de::IgnoredAny,
    B: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    #[serde(default)]
    D: Vec<Vec<f64>>,
}

/// Parses a `--ss` file (a leading byte-order mark is skipped).
pub fn parse_ss_file(text: &str) -> serde_json::Result<SsFile> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if let Some(start) = top_level_value_start(text, "A") {
        if let Some((rows, len)) = dense_rows(&text[start..]) {
            // serde_json reads (and checks) the rest of the document with `A` replaced by 0.
            let rest = [&text[..start], "0", &text[start + len..]].concat();
            if let Ok(f) = serde_json::from_str::<OtherFields>(&rest) {
                return Ok(SsFile {
                    A: AInput::Dense(rows),
                    B: f.B,
                    C: f.C,
                    D: f.D,
                });
            }
        }
    }
    serde_json::from_str(text)
}

/// The byte offset of the value of the first key `key` (written without escapes) of the
/// top-level JSON object of `text`; `None` when there is none or the text is not an object.
/// The scan only skips over the values before it (strings with their escapes, nested
/// brackets); whatever it lets through is checked later, by [`dense_rows`] and serde_json.
fn top_level_value_start(text: &str, key: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut i = 0;
    // The end of the string starting at b[i] == '"' (one past the closing quote).
    let string_end = |mut i: usize| -> Option<usize> {
        i += 1;
        while i < b.len() {
            match b[i] {
                b'\\' => i += 2,
                b'"' => return Some(i + 1),
                _ => i += 1,
            }
        }
        None
    };
    i = skip_ws(b, i);
    if b.get(i) != Some(&b'{') {
        return None;
    }
    i += 1;
    loop {
        i = skip_ws(b, i);
        if b.get(i) != Some(&b'"') {
            return None;
        }
        let kend = string_end(i)?;
        let is_key = &text[i + 1..kend - 1] == key;
        i = skip_ws(b, kend);
        if b.get(i) != Some(&b':') {
            return None;
        }
        i = skip_ws(b, i + 1);
        if is_key {
            return Some(i);
        }
        // Skip one value.
        let mut depth = 0usize;
        while i < b.len() {
            match b[i] {
                b'"' => {
                    i = string_end(i)?;
                    continue;
                }
                b'[' | b'{' => depth += 1,
                b']' | b'}' => {
                    if depth == 0 {
                        return None;
                    }
                    depth -= 1;
                }
                b',' if depth == 0 => break,
                _ => {}
            }
            i += 1;
        }
        if b.get(i) != Some(&b',') {
            return None;
        }
        i += 1;
    }
}

/// The first index at or after `i` that is not JSON whitespace.
fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && matches!(b[i], b' ' | b'\t' | b'\n' | b'\r') {
        i += 1;
    }
    i
}

/// Reads the JSON array `[[x, ..], ..]` at the start of `text` into rows of finite numbers,
/// with the length of its text; `None` for anything else (then serde_json decides, and names
/// the error).
fn dense_rows(text: &str) -> Option<(Vec<Vec<f64>>, usize)> {
    let b = text.as_bytes();
    let mut rows = Vec::new();
    if b.first() != Some(&b'[') {
        return None;
    }
    let mut i = skip_ws(b, 1);
    if b.get(i) == Some(&b']') {
        return Some((rows, i + 1));
    }
    let mut width = 0;
    loop {
        if b.get(i) != Some(&b'[') {
            return None;
        }
        let mut row = Vec::with_capacity(width);
        i = skip_ws(b, i + 1);
        if b.get(i) == Some(&b']') {
            i += 1;
        } else {
            loop {
                let (x, len) = read_json_number(&b[i..])?;
                row.push(x);
                i = skip_ws(b, i + len);
                match b.get(i) {
                    Some(b',') => i = skip_ws(b, i + 1),
                    Some(b']') => {
                        i += 1;
                        break;
                    }
                    _ => return None,
                }
            }
        }
        width = row.len();
        rows.push(row);
        i = skip_ws(b, i);
        match b.get(i) {
            Some(b',') => i = skip_ws(b, i + 1),
            Some(b']') => return Some((rows, i + 1)),
            _ => return None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_path_agrees_with_serde_and_errors_keep_their_position() {
        let text =
            "\u{feff}{\"n\": 2, \"A\": [ [-1.5e0, 2],\n [0.1, -3.25E-1] ], \"B\": [[1], [0]],
                     \"C\": [[1, 0]], \"D\": [[0]], \"note\": \"ignored\"}";
        let f = parse_ss_file(text).unwrap();
        let want = vec![vec![-1.5, 2.0], vec![0.1, -0.325]];
        assert_eq!(f.A, AInput::Dense(want));
        assert_eq!(dense_rows("[] , "), Some((vec![], 2)));
        // Not JSON numbers (Rust would read them): the serde route decides.
        for bad in [
            "[[+1]]", "[[.5]]", "[[1.]]", "[[01]]", "[[1e]]", "[[inf]]", "[[1] x",
        ] {
            assert_eq!(dense_rows(bad), None, "{bad}");
        }
        let text2 = r#"{"x": "a\"]}", "y": [{"A": 1}], "A" : [[1, 2]] , "B": [[1], [0]]}"#;
        let s0 = top_level_value_start(text2, "A").unwrap();
        let (_, len) = dense_rows(&text2[s0..]).unwrap();
        assert_eq!(&text2[s0..s0 + len], "[[1, 2]]");
        assert_eq!(dense_rows("[[], [1]]"), Some((vec![vec![], vec![1.0]], 9)));
        // Shortest round-trip decimals come back bit for bit.
        let x = [0.1 + 0.2, 1.0 / 3.0, -2.0e-300, 6.02214076e23, f64::MAX];
        let row = format!("[[{}]]", x.map(|v| format!("{v:?}")).join(", "));
        assert_eq!(dense_rows(&row), Some((vec![x.to_vec()], row.len())));
        // A string among the numbers and a number beyond the f64 range take the serde route,
        // which names the position.
        for (bad, what) in [
            (
                r#"{"A": [[1, "x"]], "B": [[1]], "C": [[1]], "D": [[0]]}"#,
                "invalid type",
            ),
            (
                r#"{"A": [[1, 1e999]], "B": [[1]], "C": [[1]], "D": [[0]]}"#,
                "out of range",
            ),
            (
                r#"{"A": [[1, NaN]], "B": [[1]], "C": [[1]], "D": [[0]]}"#,
                "expected value",
            ),
        ] {
            let e = parse_ss_file(bad).err().unwrap().to_string();
            assert!(e.contains(what) && e.contains("column"), "{e}");
        }
        // A sparse A still parses.
        let f = parse_ss_file(
            r#"{"A": {"n": 1, "triplets": [[0, 0, -1]]}, "B": [[1]], "C": [[1]], "D": [[0]]}"#,
        )
        .unwrap();
        assert!(matches!(f.A, AInput::Triplets { n: 1, .. }));
    }

    #[test]
    fn the_bench_file_takes_the_fast_path_to_the_same_numbers() {
        let text = include_str!("../../benches/data/ss_n50.json");
        let start = top_level_value_start(text, "A").unwrap();
        let (fast, _) = dense_rows(&text[start..]).expect("the fast path");
        let slow: SsFile = serde_json::from_str(text).unwrap();
        assert_eq!(AInput::Dense(fast), slow.A);
    }
}
