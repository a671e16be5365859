//! Where the runner gets the data files that `fit` statements name.
//!
//! The library reads no file: a `fit NAME from "FILE"` step asks the [`DataSource`] handed to
//! [`super::run_with`] for the text of `FILE`, the path exactly as written in the model (by
//! convention relative to the model file's directory). A front end decides what that means:
//! `cauer run` reads the file system relative to the model's directory (and refuses files larger
//! than [`crate::limits::MAX_DATA_BYTES`]); a test or a program holding its data in memory passes
//! a map from paths to texts, or a closure. [`super::run`] passes [`NoData`], so a `fit` step
//! then fails, located, saying that no data source was given.
//!
//! ```
//! use std::collections::BTreeMap;
//! let source = "cauer 1\nfit Z from \"z.csv\" order 1\ncheck passivity Z\n";
//! let model = cauer::model::load("m.bg", source).unwrap();
//! // Z(jw) = 1 + 1/(1 + jw) sampled at 50 frequencies.
//! let mut csv = String::from("w,re,im\n");
//! for k in 0..50 {
//!     let w = 10f64.powf(-2.0 + 4.0 * k as f64 / 49.0);
//!     let z = num_complex::Complex64::new(1.0, 0.0) + 1.0 / num_complex::Complex64::new(1.0, w);
//!     csv.push_str(&format!("{w:?},{:?},{:?}\n", z.re, z.im));
//! }
//! let files = BTreeMap::from([("z.csv".to_string(), csv)]);
//! let options = cauer::model::RunOptions { figures: false };
//! let report = cauer::model::run_with(&model, &options, &files);
//! assert!(report.succeeded(), "{}", cauer::model::render_text(&report));
//! // Without a data source the fit fails at the file name, and the check is skipped.
//! let report = cauer::model::run(&model, &options);
//! assert!(!report.succeeded());
//! ```

use std::collections::BTreeMap;
use std::fmt;

/// Why a data file could not be had.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DataSourceError {
    /// The run was given no data source ([`super::run`] rather than [`super::run_with`]).
    NoSource {
        /// The path asked for.
        path: String,
    },
    /// The source has no file at this path.
    NotFound {
        /// The path asked for.
        path: String,
        /// Where the source looked (a resolved file name), if it is not the path itself.
        looked_at: Option<String>,
    },
    /// The file exists but could not be read (permissions, not UTF-8, a directory).
    Unreadable {
        /// The path asked for.
        path: String,
        /// Why, in words.
        reason: String,
    },
    /// The file is larger than the source accepts.
    TooLarge {
        /// The path asked for.
        path: String,
        /// Its size in bytes.
        bytes: u64,
        /// The largest accepted.
        limit: u64,
    },
}

impl fmt::Display for DataSourceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DataSourceError::NoSource { path } => write!(
                f,
                "no data source was given to the run, so \"{path}\" cannot be read (a library \
                 caller passes one to `model::run_with`)"
            ),
            DataSourceError::NotFound { path, looked_at } => match looked_at {
                Some(at) if at != path => {
                    write!(f, "data file \"{path}\" not found (looked for {at})")
                }
                _ => write!(f, "data file \"{path}\" not found"),
            },
            DataSourceError::Unreadable { path, reason } => {
                write!(f, "data file \"{path}\" cannot be read: {reason}")
            }
            DataSourceError::TooLarge { path, bytes, limit } => write!(
                f,
                "data file \"{path}\" has {bytes} bytes, above the limit of {limit} \
                 (`cauer::limits::MAX_DATA_BYTES`)"
            ),
        }
    }
}

impl std::error::Error for DataSourceError {}

/// A provider of the text of the data files a model names.
pub trait DataSource {
    /// The text of the file `path`, as written between the quotes of the statement.
    fn read(&self, path: &str) -> Result<String, DataSourceError>;
}

/// The source with no file: every read fails with [`DataSourceError::NoSource`].
#[derive(Debug, Clone, Copy, Default)]
pub struct NoData;

impl DataSource for NoData {
    fn read(&self, path: &str) -> Result<String, DataSourceError> {
        Err(DataSourceError::NoSource { path: path.into() })
    }
}

/// Files held in memory, by path as written in the model.
impl DataSource for BTreeMap<String, String> {
    fn read(&self, path: &str) -> Result<String, DataSourceError> {
        self.get(path).cloned().ok_or(DataSourceError::NotFound {
            path: path.into(),
            looked_at: None,
        })
    }
}

/// Any closure from a path to its text.
impl<F: Fn(&str) -> Result<String, DataSourceError>> DataSource for F {
    fn read(&self, path: &str) -> Result<String, DataSourceError> {
        self(path)
    }
}
