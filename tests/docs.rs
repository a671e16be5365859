//! The `.bg` blocks of the documentation run.
//!
//! Every fenced block of `README.md`, `docs/*.md` and the `README.md` files of `examples/` says
//! its language (`bg`, `rust`, `sh`, `text`, `toml`, ...). Each block fenced ```` ```bg ```` is
//! checked by one rule:
//!
//! - A **complete model** (its first line that is neither blank nor a comment is the `cauer`
//!   header) must load with `cauer::model::load` without an error, and every step of its run
//!   (`cauer::model::run_with`, without figures) must be done. A `fit` step reads its data file
//!   relative to the directory of the Markdown file, as `cauer run` reads it relative to the
//!   model file's.
//! - A **fragment** (no header) is a few statements quoted from a model; it must parse, as the
//!   statements of a file `cauer 1` followed by the fragment, without a syntax or structure
//!   error (`cauer::lang::parse`). Its names are not resolved: they belong to the model it is
//!   quoted from.
//! - A block meant to fail is fenced ```` ```bg,fail=CODE ```` (`fail=E020`, `fail=R001`): a
//!   complete model must give that code from `cauer::model::check` or, when it loads, from a
//!   failed step of its run; a fragment (wrapped as above) from `cauer::model::check`.
//!
//! The Rust blocks are doctests (`src/lib.rs` includes the Markdown files that have them).

use cauer::model::{DataSourceError, RunOptions, StepOutcome};
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The Markdown files whose blocks are checked, relative to the repository.
fn markdown_files() -> Vec<PathBuf> {
    let root = Path::new(ROOT);
    let mut files = vec![root.join("README.md")];
    for dir in ["docs", "examples"] {
        let mut in_dir: Vec<PathBuf> = std::fs::read_dir(root.join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "md"))
            .collect();
        in_dir.sort();
        files.extend(in_dir);
    }
    // The READMEs of the examples' directories (`examples/fit_strut/README.md`).
    let mut nested: Vec<PathBuf> = std::fs::read_dir(root.join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path().join("README.md"))
        .filter(|p| p.is_file())
        .collect();
    nested.sort();
    files.extend(nested);
    files
}

/// A fenced block of a Markdown file.
#[derive(Debug)]
struct Block {
    /// The file, relative to the repository.
    file: String,
    /// The 1-based line of the opening fence.
    line: usize,
    /// The info string after the opening backticks (`bg,fail=E020`).
    info: String,
    /// The text between the fences, every line ending with a newline.
    text: String,
}

impl Block {
    /// The language: the info string up to its first comma or blank.
    fn language(&self) -> &str {
        self.info
            .split(|c: char| c == ',' || c.is_whitespace())
            .next()
            .unwrap_or("")
    }

    /// The code of a `fail=CODE` attribute.
    fn expected_failure(&self) -> Option<&str> {
        self.info
            .split(',')
            .find_map(|a| a.trim().strip_prefix("fail="))
    }

    /// Whether the block is a whole `.bg` file: its first line that is not blank or a comment
    /// is the `cauer` header.
    fn is_complete(&self) -> bool {
        self.text
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))
            .is_some_and(|l| l == "cauer" || l.starts_with("cauer "))
    }

    fn location(&self) -> String {
        format!("{}:{}", self.file, self.line)
    }

    /// The name of the block in its diagnostics, whose lines count from the block's first.
    fn name(&self) -> String {
        format!("{} (the block at line {})", self.file, self.line)
    }
}

/// The fenced blocks of `text` (fences of three backticks, at the start of a line or indented).
fn blocks(file: &str, text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for (i, line) in text.lines().enumerate() {
        // A fence may be indented (a block inside a list item).
        let Some(rest) = line.trim_start().strip_prefix("```") else {
            if let Some(b) = open.as_mut() {
                b.text.push_str(line);
                b.text.push('\n');
            }
            continue;
        };
        match open.take() {
            Some(b) => {
                assert!(
                    rest.trim().is_empty(),
                    "{file}:{}: a closing fence with text after it",
                    i + 1
                );
                out.push(b);
            }
            None => {
                open = Some(Block {
                    file: file.to_string(),
                    line: i + 1,
                    info: rest.trim().to_string(),
                    text: String::new(),
                })
            }
        }
    }
    assert!(open.is_none(), "{file}: a block is never closed");
    out
}

fn all_blocks() -> Vec<Block> {
    markdown_files()
        .iter()
        .flat_map(|path| {
            let name = path.strip_prefix(ROOT).unwrap().display().to_string();
            blocks(&name, &std::fs::read_to_string(path).unwrap())
        })
        .collect()
}

/// What a complete model gave.
struct Outcome {
    /// The codes of its check diagnostics and, when it loads, of its failed steps.
    codes: Vec<String>,
    /// Why it did not load or which steps did not run, rendered.
    problems: Vec<String>,
}

/// Checks, loads and runs a complete model.
fn run_model(block: &Block) -> Outcome {
    let check = cauer::model::check(&block.name(), &block.text);
    let mut codes: Vec<String> = check.diagnostics.iter().map(|d| d.code.clone()).collect();
    let loaded = match cauer::model::load(&block.name(), &block.text) {
        Ok(loaded) => loaded,
        Err(e) => {
            return Outcome {
                codes,
                problems: vec![format!("it does not load:\n{e}")],
            }
        }
    };
    let dir = Path::new(ROOT)
        .join(&block.file)
        .parent()
        .unwrap()
        .to_path_buf();
    let data = move |path: &str| {
        std::fs::read_to_string(dir.join(path)).map_err(|e| DataSourceError::Unreadable {
            path: path.to_string(),
            reason: e.to_string(),
        })
    };
    let run = cauer::model::run_with(&loaded, &RunOptions { figures: false }, &data);
    let mut problems = Vec::new();
    for step in run.failures() {
        match &step.outcome {
            StepOutcome::Failed { diagnostic, .. } => {
                codes.push(diagnostic.code.clone());
                problems.push(diagnostic.rendered.clone());
            }
            _ => problems.push(format!(
                "step {} (`{}`) was skipped",
                step.step, step.statement
            )),
        }
    }
    Outcome { codes, problems }
}

/// What is wrong with a `bg` block, if anything.
fn check_bg_block(block: &Block) -> Result<(), String> {
    let expected = block.expected_failure();
    if block.is_complete() {
        let outcome = run_model(block);
        return match expected {
            None if outcome.problems.is_empty() => Ok(()),
            None => Err(outcome.problems.join("\n")),
            Some(code) if outcome.codes.iter().any(|c| c == code) => Ok(()),
            Some(code) => Err(format!(
                "fenced fail={code}, but it gives {:?}",
                outcome.codes
            )),
        };
    }
    let wrapped = format!("cauer 1\n{}", block.text);
    if let Some(code) = expected {
        let check = cauer::model::check(&block.name(), &wrapped);
        return if check.diagnostics.iter().any(|d| d.code == code) {
            Ok(())
        } else {
            let codes: Vec<&str> = check.diagnostics.iter().map(|d| d.code.as_str()).collect();
            Err(format!("fenced fail={code}, but it gives {codes:?}"))
        };
    }
    let parsed = cauer::lang::parse(&wrapped);
    let errors: Vec<String> = parsed
        .diagnostics
        .iter()
        .filter(|d| d.is_error())
        .map(|d| d.render(&block.name(), &wrapped))
        .collect();
    if errors.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "the fragment does not parse after `cauer 1` (its line 1 is that header):\n{}",
            errors.concat()
        ))
    }
}

#[test]
fn every_block_says_its_language() {
    let untagged: Vec<String> = all_blocks()
        .iter()
        .filter(|b| b.language().is_empty())
        .map(Block::location)
        .collect();
    assert!(
        untagged.is_empty(),
        "blocks without a language (write ```bg, ```sh, ```text, ...): {untagged:?}"
    );
}

#[test]
fn every_bg_block_runs() {
    let blocks: Vec<Block> = all_blocks()
        .into_iter()
        .filter(|b| b.language() == "bg")
        .collect();
    // The rule must have something to check: the language reference's complete example, the
    // tutorial's fragments.
    assert!(
        blocks.iter().filter(|b| b.is_complete()).count() >= 2,
        "{blocks:?}"
    );
    assert!(blocks.iter().any(|b| !b.is_complete()), "{blocks:?}");
    let wrong: Vec<String> = blocks
        .iter()
        .filter_map(|b| {
            check_bg_block(b)
                .err()
                .map(|why| format!("{}: {why}", b.location()))
        })
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
}

#[test]
fn the_rule_can_fail() {
    let block = |info: &str, text: &str| Block {
        file: "docs/language.md".into(),
        line: 1,
        info: info.into(),
        text: text.into(),
    };
    // A complete model whose run fails, a fragment that does not parse, a wrong `fail=` code.
    let failing = block(
        "bg",
        "cauer 1\nparam Z = (s - 1)/(s + 2)\nrealize Z form foster1\n",
    );
    assert!(check_bg_block(&failing).is_err());
    assert!(check_bg_block(&block("bg", "param a = 2 *\n")).is_err());
    assert!(check_bg_block(&block("bg", "cauer 1\nparam a = b\n")).is_err());
    // The run-time code of the failing step (R001 today; the runner may give each cause its
    // own code).
    let code = run_model(&failing)
        .codes
        .pop()
        .expect("the failed step's code");
    assert!(code.starts_with('R'), "{code}");
    let marked = block(&format!("bg,fail={code}"), &failing.text);
    assert!(check_bg_block(&marked).is_ok());
    let wrong_code = block("bg,fail=E020", &marked.text);
    assert!(check_bg_block(&wrong_code).is_err());
    let fragment = block("bg,fail=E020", "param a = b\n");
    assert!(check_bg_block(&fragment).is_ok());
    // A fragment's names are not resolved.
    assert!(check_bg_block(&block("bg", "check passivity Za\n")).is_ok());
    // A fit step reads its file relative to the Markdown file.
    let fit = block(
        "bg",
        "cauer 1\nfit strut from \"../examples/fit_strut/strut.csv\" tol 0.02 passive as Zs\n",
    );
    assert!(check_bg_block(&fit).is_ok());
}

/// The statements of a `.bg` text without comments and blank lines, trimmed.
/// The statements of `text`, comments and spaces left out (`cauer fmt` aligns a file's
/// declarations and spaces operators its own way; a quote of some of them may differ).
fn statements(text: &str) -> Vec<String> {
    text.lines()
        .map(|l| {
            l.split('#')
                .next()
                .unwrap()
                .split_whitespace()
                .collect::<String>()
        })
        .filter(|l| !l.is_empty())
        .collect()
}

#[test]
fn the_language_references_example_quotes_the_example_file() {
    // `docs/language.md` quotes `examples/submarine_actuator.bg`, leaving out comments and some
    // steps: every statement it shows is the file's, in the file's order.
    let doc = std::fs::read_to_string(Path::new(ROOT).join("docs/language.md")).unwrap();
    let quoted = blocks("docs/language.md", &doc)
        .into_iter()
        .find(|b| b.language() == "bg" && b.text.contains("model submarine_actuator"))
        .expect("the complete example");
    let file =
        std::fs::read_to_string(Path::new(ROOT).join("examples/submarine_actuator.bg")).unwrap();
    let file = statements(&file);
    let mut rest = file.iter();
    for statement in statements(&quoted.text) {
        assert!(
            rest.any(|l| *l == statement),
            "docs/language.md quotes `{statement}`, which is not in \
             examples/submarine_actuator.bg (or not in this order)"
        );
    }
}
