//! One section of a two-port chain written as one piece of text, as the command line takes it
//! (`cauer twoport "series 2*s" "shunt 1" "tf 2"`, `cauer synthesize "series(X)" ...`).
//!
//! The words are those of a `chain` block of the language, so that a section reads the same in a
//! `.bg` file and on the command line: `series Z` (an impedance in the line between the ports),
//! `shunt Y` (an admittance across it), `tf N` (an ideal transformer of ratio `N`, ABCD
//! `[[N, 0], [0, 1/N]]`) and `gy R` (a gyrator of modulus `R`, ABCD `[[0, R], [1/R, 0]]`). The long
//! names `transformer` and `gyrator`, and the call form `series(Z)`, are accepted as synonyms.
//! An unknown section is `series unknown NAME` as in a chain, or `series(X)` / `shunt(X)`.
//!
//! This module only recognizes the words and cuts out the value's text; the value is evaluated
//! by the caller (exactly, or symbolically where names are allowed), and its span is kept so
//! that an error in it points into the section.

use super::diagnostic::closest;
use std::fmt;

/// What a section is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SectionKind {
    /// An impedance in series with the line: ABCD `[[1, Z], [0, 1]]`.
    Series,
    /// An admittance across the line: ABCD `[[1, 0], [Y, 1]]`.
    Shunt,
    /// An ideal transformer `N:1`: ABCD `[[N, 0], [0, 1/N]]`.
    Transformer,
    /// A gyrator of modulus `R`: ABCD `[[0, R], [1/R, 0]]`.
    Gyrator,
}

impl SectionKind {
    /// The word of a chain block (`series`, `shunt`, `tf`, `gy`).
    pub fn word(self) -> &'static str {
        match self {
            SectionKind::Series => "series",
            SectionKind::Shunt => "shunt",
            SectionKind::Transformer => "tf",
            SectionKind::Gyrator => "gy",
        }
    }

    /// What the value is called in messages (`impedance`, `ratio`, ...).
    pub fn value_name(self) -> &'static str {
        match self {
            SectionKind::Series => "impedance",
            SectionKind::Shunt => "admittance",
            SectionKind::Transformer => "ratio",
            SectionKind::Gyrator => "modulus",
        }
    }
}

/// The words a section may start with, each with its kind (the chain's words first).
const WORDS: &[(&str, SectionKind)] = &[
    ("series", SectionKind::Series),
    ("shunt", SectionKind::Shunt),
    ("tf", SectionKind::Transformer),
    ("gy", SectionKind::Gyrator),
    ("transformer", SectionKind::Transformer),
    ("gyrator", SectionKind::Gyrator),
];

/// How a section is written, for usage messages.
pub const SECTION_USAGE: &str =
    "series Z, shunt Y, tf N or gy R (as in a chain block; series(Z), transformer(N) and gyrator(R) also work)";

/// A section cut into its word and its value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SectionText {
    /// The kind of section.
    pub kind: SectionKind,
    /// Whether the section is the unknown (`series unknown Z`, `series(X)`).
    pub unknown: bool,
    /// The value's text (empty for an unknown section).
    pub value: String,
    /// The byte offset of the value in the section's text.
    pub value_start: usize,
}

/// Why a section's text is not a section.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SectionError {
    /// The first word is not a section's.
    UnknownWord {
        /// The section's text.
        text: String,
        /// The closest section word.
        suggestion: Option<String>,
    },
    /// The word has no value after it.
    MissingValue {
        /// The section's text.
        text: String,
        /// The section's word.
        word: &'static str,
        /// What the value is called.
        what: &'static str,
    },
    /// A transformer or gyrator cannot be the unknown.
    UnknownNotAllowed {
        /// The section's text.
        text: String,
    },
}

impl fmt::Display for SectionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SectionError::UnknownWord { text, suggestion } => {
                write!(f, "`{text}` is not a section: write {SECTION_USAGE}")?;
                if let Some(s) = suggestion {
                    write!(f, "; did you mean `{s}`?")?;
                }
                Ok(())
            }
            SectionError::MissingValue { text, word, what } => {
                write!(f, "`{text}` has no {what}: write `{word} VALUE`")
            }
            SectionError::UnknownNotAllowed { text } => write!(
                f,
                "`{text}`: only a series impedance or a shunt admittance can be the unknown"
            ),
        }
    }
}

impl std::error::Error for SectionError {}

/// Cuts a section's text into its word and value (see the module docs for the words).
///
/// ```
/// use cauer::lang::section::{parse_section, SectionKind};
/// let s = parse_section("tf 2").unwrap();
/// assert_eq!((s.kind, s.value.as_str()), (SectionKind::Transformer, "2"));
/// let s = parse_section("series(2*s + 1)").unwrap();
/// assert_eq!((s.kind, s.value.as_str()), (SectionKind::Series, "(2*s + 1)"));
/// assert!(parse_section("shunt(X)").unwrap().unknown);
/// assert!(parse_section("shnt 1").is_err());
/// ```
pub fn parse_section(text: &str) -> Result<SectionText, SectionError> {
    let trimmed = text.trim_start();
    let lead = text.len() - trimmed.len();
    let word_len = trimmed
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(trimmed.len());
    let word = &trimmed[..word_len];
    let Some(&(_, kind)) = WORDS.iter().find(|(w, _)| *w == word) else {
        return Err(SectionError::UnknownWord {
            text: text.trim().to_string(),
            suggestion: closest(word, WORDS.iter().map(|(w, _)| *w)),
        });
    };
    let rest = &trimmed[word_len..];
    let value = rest.trim();
    let value_start = lead + word_len + (rest.len() - rest.trim_start().len());
    if value.is_empty() {
        return Err(SectionError::MissingValue {
            text: text.trim().to_string(),
            word: kind.word(),
            what: kind.value_name(),
        });
    }
    let compact: String = value.chars().filter(|c| !c.is_whitespace()).collect();
    let unknown = compact == "(X)"
        || value == "unknown"
        || value
            .strip_prefix("unknown")
            .is_some_and(|r| r.starts_with(char::is_whitespace));
    if unknown && !matches!(kind, SectionKind::Series | SectionKind::Shunt) {
        return Err(SectionError::UnknownNotAllowed {
            text: text.trim().to_string(),
        });
    }
    Ok(SectionText {
        kind,
        unknown,
        value: if unknown {
            String::new()
        } else {
            value.to_string()
        },
        value_start,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_words_of_a_chain_and_their_synonyms() {
        for (text, kind, value) in [
            ("series 2*s", SectionKind::Series, "2*s"),
            ("series(2*s)", SectionKind::Series, "(2*s)"),
            ("  shunt   C1*s ", SectionKind::Shunt, "C1*s"),
            ("tf 2", SectionKind::Transformer, "2"),
            ("transformer(2)", SectionKind::Transformer, "(2)"),
            ("gy 1/2", SectionKind::Gyrator, "1/2"),
            ("gyrator(K)", SectionKind::Gyrator, "(K)"),
        ] {
            let s = parse_section(text).unwrap();
            assert_eq!((s.kind, s.value.as_str(), s.unknown), (kind, value, false));
            assert_eq!(&text[s.value_start..s.value_start + value.len()], value);
        }
    }

    #[test]
    fn unknown_sections() {
        for text in [
            "series(X)",
            "series ( X )",
            "series unknown Zs",
            "shunt unknown",
        ] {
            assert!(parse_section(text).unwrap().unknown, "{text}");
        }
        // A name that merely starts with `unknown` is a value.
        assert!(!parse_section("series unknownish").unwrap().unknown);
        assert!(matches!(
            parse_section("tf(X)"),
            Err(SectionError::UnknownNotAllowed { .. })
        ));
    }

    #[test]
    fn refusals_name_the_words_and_suggest() {
        let e = parse_section("shnt 1").unwrap_err();
        assert!(e.to_string().contains("did you mean `shunt`?"), "{e}");
        assert!(e.to_string().contains("tf N"), "{e}");
        let e = parse_section("series").unwrap_err();
        assert_eq!(
            e.to_string(),
            "`series` has no impedance: write `series VALUE`"
        );
        assert!(parse_section("").is_err());
        assert!(parse_section("(2)").is_err());
    }
}
