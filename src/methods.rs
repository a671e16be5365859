//! The names of the methods a user chooses: realization methods and reduction methods.
//!
//! Each method set is one enum with one table of canonical names ([`Named::NAMES`]) and one table
//! of old spellings that are still accepted with a warning ([`Named::ALIASES`]). The `.bg`
//! language (`realize Z as bott_duffin`, `reduce Z to order 2 method pr_balanced`), the command
//! line (`--form`, `--method`), the JSON output and the libraries that run the methods
//! (`realization`, `reduction`) all use these types, so a name is spelled in one place only.
//!
//! This module is a leaf: it sits below `lang` and uses nothing of the crate.
//!
//! ```
//! use cauer::methods::{Named, ReductionMethod, RealizationMethod};
//!
//! assert_eq!(ReductionMethod::parse("pr_balanced").unwrap().value, ReductionMethod::PositiveRealBalanced);
//! let old = RealizationMethod::parse("bott-duffin").unwrap();
//! assert_eq!(old.value, RealizationMethod::BottDuffin);
//! assert!(old.warning.unwrap().contains("use `bott_duffin`"));
//! let err = ReductionMethod::parse("truncate").unwrap_err();
//! assert_eq!(
//!     err.to_string(),
//!     "unknown reduction method `truncate`: the methods are balanced, pr_balanced, match_dc"
//! );
//! ```

use serde::{Serialize, Serializer};
use std::fmt;

/// A closed set of named choices with one table of canonical names and one of old spellings.
pub trait Named: Copy + PartialEq + 'static {
    /// What a value is called in messages (`reduction method`).
    const KIND: &'static str;
    /// Every value under its one canonical name, in the order they are listed to users.
    const NAMES: &'static [(&'static str, Self)];
    /// Old spellings that are still accepted, each with a warning naming the canonical one.
    const ALIASES: &'static [(&'static str, Self)];

    /// The canonical name (`pr_balanced`, `bott_duffin`).
    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, m)| *m == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }

    /// The canonical names, in table order.
    fn names() -> Vec<&'static str> {
        Self::NAMES.iter().map(|(n, _)| *n).collect()
    }

    /// Reads a name: a canonical name (no warning), an old spelling (with a warning the caller
    /// can show), or an [`UnknownName`] that lists the canonical names. Case is significant.
    fn parse(text: &str) -> Result<Parsed<Self>, UnknownName> {
        if let Some((_, m)) = Self::NAMES.iter().find(|(n, _)| *n == text) {
            return Ok(Parsed {
                value: *m,
                warning: None,
            });
        }
        if let Some((old, m)) = Self::ALIASES.iter().find(|(n, _)| *n == text) {
            let new = m.name();
            return Ok(Parsed {
                value: *m,
                warning: Some(format!(
                    "`{old}` is an old spelling of the {} `{new}`; use `{new}`",
                    Self::KIND
                )),
            });
        }
        Err(UnknownName {
            kind: Self::KIND,
            text: text.to_string(),
            names: Self::names(),
        })
    }
}

/// A value read by [`Named::parse`], with the warning for an old spelling.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Parsed<T> {
    /// The value.
    pub value: T,
    /// `Some` when an old spelling was used: the sentence to show the user.
    pub warning: Option<String>,
}

/// A name that is in neither table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownName {
    /// What was asked for (`realization method`).
    pub kind: &'static str,
    /// The text given.
    pub text: String,
    /// The canonical names.
    pub names: Vec<&'static str>,
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {} `{}`: the methods are {}",
            self.kind,
            self.text,
            self.names.join(", ")
        )
    }
}

impl std::error::Error for UnknownName {}

/// The names of what `form minimal` ranks by after the number of elements
/// (`realization::minimal::Prefer`), in one table: the `.bg` option `prefer = WORD`, the command
/// line's `--prefer WORD` and the JSON read and write these names.
pub const PREFER_NAMES: [&str; 5] = ["inerters", "reactive", "springs", "dampers", "spread"];

/// A realization method (`crate::realization` runs them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RealizationMethod {
    /// Foster's first form (partial fractions of `Z`).
    Foster1,
    /// Foster's second form (partial fractions of `Y`).
    Foster2,
    /// Cauer's first form (continued fraction at infinity).
    Cauer1,
    /// Cauer's second form (continued fraction at zero).
    Cauer2,
    /// The general ladder continued fraction (eq. 54).
    Ladder,
    /// Brune's cycle (coupled inductors).
    Brune,
    /// The Bott-Duffin construction (transformerless).
    BottDuffin,
    /// The simplest method that succeeds.
    Auto,
    /// The fewest-element series-parallel or bridge network (`realization::minimal`).
    Minimal,
}

impl RealizationMethod {
    /// Every concrete method, in the order `auto` tries them.
    pub const CONCRETE: [RealizationMethod; 7] = [
        RealizationMethod::Foster1,
        RealizationMethod::Foster2,
        RealizationMethod::Cauer1,
        RealizationMethod::Cauer2,
        RealizationMethod::Ladder,
        RealizationMethod::Brune,
        RealizationMethod::BottDuffin,
    ];
}

impl Named for RealizationMethod {
    const KIND: &'static str = "realization method";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("foster1", RealizationMethod::Foster1),
        ("foster2", RealizationMethod::Foster2),
        ("cauer1", RealizationMethod::Cauer1),
        ("cauer2", RealizationMethod::Cauer2),
        ("ladder", RealizationMethod::Ladder),
        ("brune", RealizationMethod::Brune),
        ("bott_duffin", RealizationMethod::BottDuffin),
        ("auto", RealizationMethod::Auto),
        ("minimal", RealizationMethod::Minimal),
    ];
    const ALIASES: &'static [(&'static str, Self)] = &[
        ("bott-duffin", RealizationMethod::BottDuffin),
        ("bottduffin", RealizationMethod::BottDuffin),
    ];
}

/// A model-reduction method (`crate::reduction` runs them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReductionMethod {
    /// `balanced`: square-root balanced truncation (Moore 1981).
    Balanced,
    /// `pr_balanced`: positive-real balanced truncation, which keeps passivity and needs
    /// `D + D^T > 0` (Desai and Pal 1984).
    PositiveRealBalanced,
    /// `match_dc`: balanced singular perturbation, which keeps the value at `s = 0` (Liu and
    /// Anderson 1989).
    MatchDc,
}

impl ReductionMethod {
    /// The method in words, for reports (`positive-real balanced truncation`).
    pub fn description(self) -> &'static str {
        match self {
            ReductionMethod::Balanced => "square-root balanced truncation",
            ReductionMethod::MatchDc => "balanced singular perturbation",
            ReductionMethod::PositiveRealBalanced => "positive-real balanced truncation",
        }
    }
}

impl Named for ReductionMethod {
    const KIND: &'static str = "reduction method";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("balanced", ReductionMethod::Balanced),
        ("pr_balanced", ReductionMethod::PositiveRealBalanced),
        ("match_dc", ReductionMethod::MatchDc),
    ];
    const ALIASES: &'static [(&'static str, Self)] = &[
        ("positive-real", ReductionMethod::PositiveRealBalanced),
        ("match-dc", ReductionMethod::MatchDc),
    ];
}

macro_rules! display_and_serialize_by_name {
    ($($t:ty),*) => {$(
        impl $t {
            /// The canonical name ([`Named::name`], callable without the trait in scope).
            pub fn name(self) -> &'static str {
                <$t as Named>::name(self)
            }

            /// Reads a name or an old spelling ([`Named::parse`], callable without the trait in
            /// scope).
            pub fn parse(text: &str) -> Result<Parsed<$t>, UnknownName> {
                <$t as Named>::parse(text)
            }
        }

        impl fmt::Display for $t {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl Serialize for $t {
            /// A method is written as its canonical name.
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl std::str::FromStr for $t {
            type Err = UnknownName;
            /// Reads a canonical name or an old spelling (whose warning is dropped: use
            /// [`Named::parse`] to show it).
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <$t as Named>::parse(s).map(|p| p.value)
            }
        }
    )*};
}

display_and_serialize_by_name!(RealizationMethod, ReductionMethod);

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<T: Named + fmt::Debug>() {
        for (name, value) in T::NAMES {
            assert_eq!(value.name(), *name);
            let parsed = T::parse(name).unwrap();
            assert_eq!(parsed.value, *value);
            assert_eq!(parsed.warning, None);
        }
        for (old, value) in T::ALIASES {
            let parsed = T::parse(old).unwrap();
            assert_eq!(parsed.value, *value);
            let warning = parsed.warning.unwrap();
            assert!(warning.contains(value.name()), "{warning}");
            assert!(!T::NAMES.iter().any(|(n, _)| n == old), "{old} is both");
        }
    }

    #[test]
    fn every_name_and_alias_reads_back() {
        round_trip::<RealizationMethod>();
        round_trip::<ReductionMethod>();
    }

    #[test]
    fn unknown_names_list_the_canonical_ones() {
        let e = RealizationMethod::parse("foster3").unwrap_err();
        assert!(e.to_string().contains("foster1, foster2"), "{e}");
        assert!(
            RealizationMethod::parse("Foster1").is_err(),
            "case is significant"
        );
    }

    #[test]
    fn methods_serialize_as_their_names() {
        assert_eq!(
            serde_json::to_string(&ReductionMethod::PositiveRealBalanced).unwrap(),
            "\"pr_balanced\""
        );
        assert_eq!(
            serde_json::to_string(&RealizationMethod::BottDuffin).unwrap(),
            "\"bott_duffin\""
        );
    }
}
