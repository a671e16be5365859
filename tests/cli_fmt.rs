//! Integration tests of `cauer fmt`: rewriting in place, `--check`, standard input, errors.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn cauer(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the cauer binary runs")
}

/// A fresh directory for one test, removed when the test ends.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("cauer-fmt-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temporary directory");
        TempDir(dir)
    }

    fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).expect("the file is written");
        path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const MESSY: &str = "cauer 1\nparam a=2*s  # two\n\n\nparam bb -> inf\n";
const TIDY: &str = "cauer 1\nparam a = 2*s  # two\n\nparam bb -> inf\n";

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn fmt_rewrites_files_in_place_and_only_those_that_change() {
    let dir = TempDir::new("rewrite");
    let messy = dir.write("messy.bg", MESSY);
    let tidy = dir.write("tidy.bg", TIDY);
    let before = std::fs::metadata(&tidy).unwrap().modified().unwrap();
    let out = cauer(&["fmt", "messy.bg", "tidy.bg"], &dir.0);
    assert!(out.status.success(), "stderr: {}", text(&out.stderr));
    assert!(out.stdout.is_empty(), "{}", text(&out.stdout));
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), TIDY);
    assert_eq!(std::fs::read_to_string(&tidy).unwrap(), TIDY);
    assert_eq!(
        std::fs::metadata(&tidy).unwrap().modified().unwrap(),
        before
    );
    // No temporary file is left behind.
    let names: Vec<String> = std::fs::read_dir(&dir.0)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn fmt_check_writes_nothing_names_the_files_and_exits_one() {
    let dir = TempDir::new("check");
    let messy = dir.write("messy.bg", MESSY);
    dir.write("tidy.bg", TIDY);
    let out = cauer(&["fmt", "--check", "tidy.bg", "messy.bg"], &dir.0);
    assert_eq!(out.status.code(), Some(1), "stderr: {}", text(&out.stderr));
    assert_eq!(text(&out.stdout), "messy.bg\n");
    let diff = text(&out.stderr);
    assert!(
        diff.contains("--- messy.bg\n+++ messy.bg (formatted)\n@@ -1,"),
        "{diff}"
    );
    assert!(
        diff.contains("\n-param a=2*s  # two\n") && diff.contains("\n+param a = 2*s  # two\n"),
        "{diff}"
    );
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), MESSY);
    // Formatted files pass.
    let out = cauer(&["fmt", "--check", "tidy.bg"], &dir.0);
    assert_eq!(out.status.code(), Some(0), "stderr: {}", text(&out.stderr));
    assert!(out.stdout.is_empty() && out.stderr.is_empty());
}

#[test]
fn fmt_reads_standard_input_and_writes_standard_output() {
    let dir = TempDir::new("stdin");
    for (args, want_status, want_stdout) in [
        (&["fmt", "-"][..], 0, TIDY),
        (&["fmt", "--check", "-"][..], 1, "<stdin>\n"),
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_cauer"))
            .args(args)
            .current_dir(&dir.0)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the cauer binary runs");
        child
            .stdin
            .take()
            .unwrap()
            .write_all(MESSY.as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(want_status),
            "{args:?}: {}",
            text(&out.stderr)
        );
        assert_eq!(text(&out.stdout), want_stdout, "{args:?}");
    }
}

#[test]
fn fmt_errors_are_located_and_leave_the_file_alone() {
    let dir = TempDir::new("errors");
    let bad = "cauer 1\nparam a = 2 *\n";
    let broken = dir.write("broken.bg", bad);
    let messy = dir.write("messy.bg", MESSY);
    let out = cauer(&["fmt", "broken.bg", "missing.bg", "messy.bg"], &dir.0);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("broken.bg:2:14"), "{err}");
    assert!(err.contains("cannot read missing.bg"), "{err}");
    assert_eq!(std::fs::read_to_string(&broken).unwrap(), bad);
    // The other files are still formatted.
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), TIDY);
    // A file that is not UTF-8 is located at its first bad byte.
    std::fs::write(dir.0.join("latin1.bg"), b"cauer 1\n# caf\xe9\n").unwrap();
    let out = cauer(&["fmt", "latin1.bg"], &dir.0);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("latin1.bg:2:6"),
        "{}",
        text(&out.stderr)
    );
    // No file is a usage error.
    assert_eq!(cauer(&["fmt"], &dir.0).status.code(), Some(2));
}

#[test]
fn fmt_check_passes_on_the_examples() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = cauer(
        &[
            "fmt",
            "--check",
            "examples/brune_biquadratic.bg",
            "examples/butterworth_filter.bg",
            "examples/elliptic_filter.bg",
            "examples/submarine_actuator.bg",
            "examples/suspension_strut.bg",
            "examples/vibration_isolator.bg",
            "examples/fit_strut/strut.bg",
        ],
        root,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}{}",
        text(&out.stdout),
        text(&out.stderr)
    );
}
