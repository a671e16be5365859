//! Tests of the formatter: idempotence, the model kept, every comment kept, the examples.

use super::*;
use proptest::prelude::*;

/// The examples and the well-formed test files of the repository, with their names.
const SOURCES: &[(&str, &str)] = &[
    (
        "examples/brune_biquadratic.bg",
        include_str!("../../../examples/brune_biquadratic.bg"),
    ),
    (
        "examples/butterworth_filter.bg",
        include_str!("../../../examples/butterworth_filter.bg"),
    ),
    (
        "examples/submarine_actuator.bg",
        include_str!("../../../examples/submarine_actuator.bg"),
    ),
    (
        "examples/suspension_strut.bg",
        include_str!("../../../examples/suspension_strut.bg"),
    ),
    (
        "examples/elliptic_filter.bg",
        include_str!("../../../examples/elliptic_filter.bg"),
    ),
    (
        "examples/vibration_isolator.bg",
        include_str!("../../../examples/vibration_isolator.bg"),
    ),
    (
        "examples/fit_strut/strut.bg",
        include_str!("../../../examples/fit_strut/strut.bg"),
    ),
    (
        "tests/data/ok/01_minimal.bg",
        include_str!("../../../tests/data/ok/01_minimal.bg"),
    ),
    (
        "tests/data/ok/02_mass_spring_damper.bg",
        include_str!("../../../tests/data/ok/02_mass_spring_damper.bg"),
    ),
    (
        "tests/data/ok/03_dc_motor.bg",
        include_str!("../../../tests/data/ok/03_dc_motor.bg"),
    ),
    (
        "tests/data/ok/04_two_inertia_shaft.bg",
        include_str!("../../../tests/data/ok/04_two_inertia_shaft.bg"),
    ),
    (
        "tests/data/ok/05_electrical_ladder.bg",
        include_str!("../../../tests/data/ok/05_electrical_ladder.bg"),
    ),
    (
        "tests/data/ok/06_hydraulic.bg",
        include_str!("../../../tests/data/ok/06_hydraulic.bg"),
    ),
    (
        "tests/data/ok/07_byte_order_mark.bg",
        include_str!("../../../tests/data/ok/07_byte_order_mark.bg"),
    ),
    (
        "tests/data/ok/07_comments_and_layout.bg",
        include_str!("../../../tests/data/ok/07_comments_and_layout.bg"),
    ),
];

/// The examples: every `.bg` file in `examples/` and its subdirectories, read when the test
/// runs (so that a new example is covered), with its name relative to the repository.
fn examples() -> Vec<(String, String)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![root.join("examples")];
    let mut found = Vec::new();
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).expect("examples/ is readable") {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "bg") {
                let relative = path.strip_prefix(root).unwrap().components();
                let parts: Vec<_> = relative.map(|c| c.as_os_str().to_string_lossy()).collect();
                let name = parts.join("/");
                found.push((name, std::fs::read_to_string(&path).unwrap()));
            }
        }
    }
    found.sort();
    found
}

fn model_of(src: &str) -> String {
    let parsed = crate::lang::parse(src);
    assert!(
        !parsed.diagnostics.iter().any(Diagnostic::is_error),
        "{:?}",
        parsed.diagnostics
    );
    span_free(&parsed.model.expect("a cauer file"))
}

/// The comments of `src`, in order.
fn comments(src: &str) -> Vec<&str> {
    scan(src)
        .into_iter()
        .filter_map(|e| match e {
            Event::Comment { text, .. } => Some(text),
            _ => None,
        })
        .collect()
}

/// Checks the properties of a formatting of `src`: idempotent, the same model, every
/// comment kept in order, no trailing white space, one final newline.
fn check_properties(name: &str, src: &str) -> String {
    let once = format_source(src).unwrap_or_else(|e| panic!("{name}: {e}"));
    let twice = format_source(&once).unwrap_or_else(|e| panic!("{name} again: {e}"));
    assert_eq!(once, twice, "{name}: formatting is not idempotent");
    assert_eq!(model_of(&once), model_of(src), "{name}: the model changed");
    let mut rest = once.as_str();
    for c in comments(src) {
        let at = rest
            .find(c)
            .unwrap_or_else(|| panic!("{name}: lost comment {c:?}"));
        rest = &rest[at + c.len()..];
    }
    assert!(once.ends_with('\n') && !once.ends_with("\n\n"), "{name}");
    for line in once.lines() {
        assert_eq!(line, line.trim_end(), "{name}: trailing white space");
    }
    once
}

#[test]
fn every_source_formats_with_its_properties() {
    for (name, src) in SOURCES {
        check_properties(name, src);
    }
}

#[test]
fn the_examples_are_formatted() {
    let examples = examples();
    assert!(examples.len() >= 5, "{examples:?}");
    for (name, src) in &examples {
        let formatted = format_source(src).unwrap_or_else(|e| panic!("{name}: {e}"));
        if &formatted != src {
            panic!(
                "{name} is not formatted (run `cauer fmt {name}`):\n{}",
                short_diff(src, &formatted, name, 10).unwrap()
            );
        }
    }
    // The list of the property tests holds every example.
    for (name, _) in &examples {
        assert!(
            SOURCES.iter().any(|(n, _)| n == name),
            "add {name} to SOURCES"
        );
    }
}

#[test]
fn the_span_free_rendering_tells_models_apart() {
    let a = model_of("cauer 1\nparam a = (x + y)*z\n");
    assert_eq!(a, model_of("cauer 1\n\n  param   a=( x+y )  * z   # c\n"));
    assert_ne!(a, model_of("cauer 1\nparam a = x + y*z\n"));
    assert_ne!(a, model_of("cauer 1\nparam a = (x + y)*w\n"));
    assert!(!a.contains("start:"), "{a}");
    assert_ne!(
        model_of("cauer 1\nmodel m \"a\"\n"),
        model_of("cauer 1\nmodel m \"b\"\n")
    );
    assert_eq!(span_free(&Span::new(3, 10)), "Span");
    assert_eq!(span_free(&"Span { x }"), "\"Span { x }\"");
}

#[test]
fn statements_are_spaced_by_the_grammar() {
    let cases = [
        ("param a=-b^-2*c/ d", "param a = -b^-2*c/d"),
        ("param a = 2 - -x", "param a = 2 - -x"),
        ("param a = --x*-(-y)", "param a = - -x*-(-y)"),
        ("param a = f (x,y , z = 3)", "param a = f(x, y, z = 3)"),
        ("param a = ( ( x ) )", "param a = ((x))"),
        ("param a = 2 rad / ( N * m )", "param a = 2 rad/(N*m)"),
        ("param a = 1 m ^ -2", "param a = 1 m^-2"),
        ("param a = 3 1/s", "param a = 3 1/s"),
        ("param K->inf", "param K -> inf"),
        ("param k = stern . stiffness", "param k = stern . stiffness"),
        ("model m   \"a  ;  b\"", "model m \"a  ;  b\""),
        (
            "reduce Za to  order 2 method  balanced stable_part=true as Zr",
            "reduce Za to order 2 method balanced stable_part = true as Zr",
        ),
        (
            "synthesize Za in g such that flow(w)/effort( T )=natural * f(n=2)",
            "synthesize Za in g such that flow(w)/effort(T) = natural*f(n = 2)",
        ),
        (
            "plot bode Z  X from 1e-2 to 1E3",
            "plot bode Z X from 1e-2 to 1E3",
        ),
        ("series -s+1", "series -s + 1"),
        (
            "fit a from \"x y.csv\"  tol 0.02 passive",
            "fit a from \"x y.csv\" tol 0.02 passive",
        ),
    ];
    for (text, want) in cases {
        let got = format_statement(text, 0, Rule::statement_input);
        // A dotted name with spaces around its dot does not parse: kept collapsed.
        assert_eq!(got.text, want, "{text}");
    }
}

#[test]
fn blocks_are_laid_out_one_way() {
    let src = "cauer 1\nchain c { series 1 ; shunt 2 } param x = 1\n\
               chain d domain rotational # the header\n\n# between\n{ # after\n\n\n  series 3\n\n}  # end\n";
    let want = "cauer 1\nchain c {\n  series 1 ; shunt 2\n}\nparam x = 1\n\
                chain d domain rotational {  # the header\n  # between\n  # after\n\n  series 3\n}  # end\n";
    assert_eq!(format_source(src).unwrap(), want);
    // A `{` on the line after its header, with a comment after it.
    let src = "cauer 1\nchain d\n{ # after\nseries 3\n}\n";
    let want = "cauer 1\nchain d {  # after\n  series 3\n}\n";
    assert_eq!(format_source(src).unwrap(), want);
    // A header after another statement, its `{` on the next line.
    let src = "cauer 1\nparam x = 1 ; chain d # h\n{\nseries 3 }\n";
    let want = "cauer 1\nparam x = 1\nchain d {  # h\n  series 3\n}\n";
    assert_eq!(format_source(src).unwrap(), want);
}

#[test]
fn runs_are_aligned() {
    let src = "cauer 1\nparam a = 1 # one\nparam long_name -> inf   # two\nparam bb = 2\n\
               plant p = hydro.control_surface(rho = 1)  # three\n\n\
               bondgraph g domain translational {\n Se F # force\n 1 v\n I m = 2\n MTF t = 3 # modulated\n \
               bond F -> v ; bond v -> m  # bonds\n}\n";
    let want = "cauer 1\n\
                param a  = 1                              # one\n\
                param long_name -> inf                    # two\n\
                param bb = 2\n\
                plant p = hydro.control_surface(rho = 1)  # three\n\n\
                bondgraph g domain translational {\n  Se  F                      # force\n  1   v\n  \
                I   m = 2\n  MTF t = 3                  # modulated\n  bond F -> v ; bond v -> m  # bonds\n}\n";
    assert_eq!(format_source(src).unwrap(), want);
}

#[test]
fn syntax_errors_are_returned_not_formatted() {
    let src = "cauer 1\nparam a = 2 *\nparam b = (\n";
    let Err(FormatError::Syntax(errors)) = format_source(src) else {
        panic!("formatted a file with errors");
    };
    assert_eq!(errors.len(), 2);
    let rendered = FormatError::Syntax(errors).render("m.bg", src);
    assert!(rendered.contains("m.bg:2:"), "{rendered}");
    assert!(matches!(
        format_source("key: value\n"),
        Err(FormatError::Syntax(e)) if !e.is_empty()
    ));
    assert!(matches!(format_source(""), Err(FormatError::Syntax(e)) if !e.is_empty()));
    // The checker's errors (an unknown name) need no syntax: the file is formatted.
    assert_eq!(
        format_source("cauer 1\nparam a =b\n").unwrap(),
        "cauer 1\nparam a = b\n"
    );
}

#[test]
fn a_defect_of_the_formatter_is_located() {
    let src = "cauer 1\n\n\n\n\n\n\n\n\nparam a = 1  # c\n";
    let e = FormatError::NotPreserved {
        span: Span::new(29, 32),
        what: "a comment",
    };
    let rendered = e.render("m.bg", src);
    assert!(
        rendered
            .starts_with("error: the formatted text would not keep a comment\n  --> m.bg:10:14\n"),
        "{rendered}"
    );
    assert!(
        rendered.ends_with("\n   = hint: the file is left as it is; please report this as a defect of `cauer fmt`\n"),
        "{rendered}"
    );
}

#[test]
fn line_ends_and_byte_order_marks_are_dropped() {
    let src = "\u{feff}cauer 1\r\nparam a = 1  \t# c\t\r\n\r\n\r\n";
    assert_eq!(format_source(src).unwrap(), "cauer 1\nparam a = 1  # c\n");
    assert_eq!(format_source("cauer 1").unwrap(), "cauer 1\n");
}

#[test]
fn the_short_diff_shows_the_first_differing_lines() {
    assert_eq!(short_diff("a\n", "a\n", "f", 3), None);
    let d = short_diff("a\nb\nc\nd\ne\n", "a\nb\nc\nD\ne\n", "f.bg", 3).unwrap();
    assert_eq!(
        d,
        "--- f.bg\n+++ f.bg (formatted)\n@@ -2,4 +2,4 @@\n b\n c\n-d\n+D\n e\n"
    );
    let d = short_diff("x\r\n", "x\n", "f", 3).unwrap();
    assert!(d.contains("@@ -1,1 +1,1 @@\n-x\\r\n+x\n"), "{d}");
    let d = short_diff("1\n2\n3\n4\n", "", "f", 2).unwrap();
    assert!(
        d.ends_with("@@ -1,4 +0,0 @@\n-1\n-2\n... and 2 more changed line(s)\n"),
        "{d}"
    );
    // Only the first hunk is shown; a later change is counted.
    let before = "a\nb\nc\nd\ne\nf\ng\nh\ni\nj\n";
    let after = "a\nB\nc\nd\ne\nf\ng\nh\nI\nj\n";
    let d = short_diff(before, after, "f", 5).unwrap();
    assert!(
        d.ends_with("@@ -1,4 +1,4 @@\n a\n-b\n+B\n c\n d\n... and 2 more changed line(s)\n"),
        "{d}"
    );
    // An added line.
    let d = short_diff("a\nc\n", "a\nb\nc\n", "f", 5).unwrap();
    assert!(d.ends_with("@@ -1,2 +1,3 @@\n a\n+b\n c\n"), "{d}");
}

/// A whitespace variant: each run of spaces or tabs inside a line chosen from `choices`,
/// spaces added after punctuation, lines indented, `\r\n` line ends, trailing white space.
fn respace(src: &str, choices: &[u8]) -> String {
    let mut k = 0;
    let mut next = || {
        let c = choices.get(k % choices.len().max(1)).copied().unwrap_or(0);
        k += 1;
        c
    };
    // A byte-order mark stays first.
    let (mut out, src) = match src.strip_prefix('\u{feff}') {
        Some(rest) => ("\u{feff}".to_string(), rest),
        None => (String::new(), src),
    };
    for line in src.lines() {
        let mut in_string = false;
        let mut in_comment = false;
        let indent = ["", " ", "\t", "    "][usize::from(next() % 4)];
        out.push_str(indent);
        let mut chars = line.trim_start().chars().peekable();
        while let Some(c) = chars.next() {
            if in_comment {
                out.push(c);
                continue;
            }
            match c {
                '"' => {
                    in_string = !in_string;
                    out.push(c);
                }
                '#' if !in_string => {
                    in_comment = true;
                    out.push(c);
                }
                ' ' | '\t' if !in_string => {
                    while matches!(chars.peek(), Some(' ' | '\t')) {
                        chars.next();
                    }
                    out.push_str([" ", "  ", "\t", " \t "][usize::from(next() % 4)]);
                }
                '*' | '/' | '^' | '+' | '=' | ',' | '(' | ')' | ';' | '{' | '}' if !in_string => {
                    out.push(c);
                    if next() % 3 == 0 {
                        out.push(' ');
                    }
                }
                _ => out.push(c),
            }
        }
        out.push_str(["", " ", "\t", ""][usize::from(next() % 4)]);
        out.push_str(if next() % 5 == 0 { "\r\n" } else { "\n" });
    }
    out
}

/// A structural variant: blank lines added, lines without comments or braces joined with
/// `;`, characters deleted.
fn restructure(src: &str, choices: &[u8], delete: bool) -> String {
    let mut k = 0;
    let mut next = || {
        let c = choices.get(k % choices.len().max(1)).copied().unwrap_or(0);
        k += 1;
        c
    };
    let lines: Vec<&str> = src.lines().collect();
    let mut out = String::new();
    for (i, line) in lines.iter().enumerate() {
        let mut line = line.to_string();
        if delete && next() % 7 == 0 && !line.is_empty() {
            let at = usize::from(next()) % line.len();
            if line.is_char_boundary(at) && line.is_char_boundary(at + 1) {
                line.remove(at);
            }
        }
        out.push_str(&line);
        let plain = |l: &str| !l.trim().is_empty() && !l.contains(['#', '{', '}', '"']);
        let join = next() % 4 == 0 && plain(&line) && lines.get(i + 1).is_some_and(|l| plain(l));
        if join {
            out.push_str(" ; ");
        } else {
            out.push('\n');
            for _ in 0..next() % 3 / 2 {
                out.push_str("\n  \n");
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// White space is not part of the layout: every respacing of a file formats to the same
    /// text as the file.
    #[test]
    fn respacing_does_not_change_the_layout(
        which in 0..SOURCES.len(),
        choices in proptest::collection::vec(any::<u8>(), 1..64),
    ) {
        let (name, src) = SOURCES[which];
        let variant = respace(src, &choices);
        let want = format_source(src).unwrap();
        let got = check_properties(name, &variant);
        prop_assert_eq!(got, want);
    }

    /// Blank lines and joined lines change the layout, but the properties hold.
    #[test]
    fn restructured_files_keep_their_properties(
        which in 0..SOURCES.len(),
        choices in proptest::collection::vec(any::<u8>(), 1..64),
    ) {
        let (name, src) = SOURCES[which];
        let variant = restructure(src, &choices, false);
        check_properties(name, &variant);
    }

    /// Damaged files are either refused with their errors or formatted with the
    /// properties; nothing panics.
    #[test]
    fn damaged_files_are_refused_or_formatted(
        which in 0..SOURCES.len(),
        choices in proptest::collection::vec(any::<u8>(), 1..64),
    ) {
        let (name, src) = SOURCES[which];
        let variant = restructure(&respace(src, &choices), &choices, true);
        match format_source(&variant) {
            Ok(_) => {
                check_properties(name, &variant);
            }
            Err(FormatError::Syntax(errors)) => prop_assert!(!errors.is_empty()),
            Err(e) => prop_assert!(false, "{}: {}", name, e),
        }
    }

    /// Arbitrary text never panics the formatter.
    #[test]
    fn arbitrary_text_does_not_panic(text in "[ -~\\t\\n{};#\"]{0,200}") {
        let _ = format_source(&text);
    }
}
