//! A crate that uses cauer as a library, with `default-features = false` as `docs/library.md`
//! shows, does not build the command line's dependencies (`clap`, the language server's
//! `lsp-server` and `lsp-types`, and `libc` as a dependency of cauer). The test writes such a crate in a temporary directory and asks `cargo tree` (which
//! resolves the dependency graph from the lock file, offline, and compiles nothing) for its
//! normal dependencies; it also checks that this crate's own default build does have `clap`, so
//! that the test can fail.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The cargo that runs the tests.
fn cargo() -> Command {
    Command::new(option_env!("CARGO").unwrap_or("cargo"))
}

/// The normal dependency tree of the package at `manifest`, one `depth name version` a line.
fn normal_tree(manifest: &Path, extra: &[&str]) -> String {
    let out = cargo()
        .args(["tree", "--offline", "-e", "normal", "--prefix", "depth"])
        .args(["--format", "{p}", "--manifest-path"])
        .arg(manifest)
        .args(extra)
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("cargo tree prints UTF-8")
}

/// The names of the packages at `depth` in a tree printed by [`normal_tree`].
fn names_at(tree: &str, depth: usize) -> Vec<&str> {
    tree.lines()
        .filter_map(|line| {
            let digits = line.len() - line.trim_start_matches(|c: char| c.is_ascii_digit()).len();
            (line[..digits].parse() == Ok(depth))
                .then(|| line[digits..].split_whitespace().next())
                .flatten()
        })
        .collect()
}

/// A throwaway crate depending on cauer by path, removed when the test ends.
struct Probe(PathBuf);

impl Probe {
    fn new() -> Probe {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let dir = std::env::temp_dir().join(format!("cauer-lean-probe-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("src")).expect("a temporary directory");
        let manifest = format!(
            "[package]\nname = \"lean-probe\"\nversion = \"0.0.0\"\nedition = \"2021\"\n\
             publish = false\n\n[dependencies]\ncauer = {{ path = {:?}, default-features = false }}\n\n\
             # Not a member of any workspace around the temporary directory.\n[workspace]\n",
            root.display().to_string()
        );
        std::fs::write(dir.join("Cargo.toml"), manifest).expect("the manifest is written");
        std::fs::write(dir.join("src/lib.rs"), "pub use cauer;\n").expect("the source is written");
        // The versions of this crate's lock file, so that `--offline` resolves them.
        std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).expect("the lock file");
        Probe(dir)
    }
}

impl Drop for Probe {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn a_library_user_does_not_build_the_command_line() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml");
    // This crate's default build has the command line: the check below can fail.
    let own = normal_tree(&root, &[]);
    assert!(names_at(&own, 1).contains(&"clap"), "{own}");
    assert!(names_at(&own, 1).contains(&"libc"), "{own}");
    assert!(names_at(&own, 1).contains(&"lsp-server"), "{own}");
    assert!(names_at(&own, 1).contains(&"lsp-types"), "{own}");

    let probe = Probe::new();
    let tree = normal_tree(&probe.0.join("Cargo.toml"), &[]);
    assert_eq!(names_at(&tree, 1), ["cauer"], "{tree}");
    let direct = names_at(&tree, 2);
    assert!(direct.contains(&"pest"), "{tree}");
    for cli_only in ["clap", "libc", "lsp-server", "lsp-types"] {
        assert!(
            !direct.contains(&cli_only),
            "cauer depends on {cli_only}:\n{tree}"
        );
    }
    for cli_only in ["clap", "lsp-server", "lsp-types"] {
        assert!(
            !tree.lines().any(|l| l.contains(cli_only)),
            "{cli_only} is in the tree of a library user:\n{tree}"
        );
    }
}
