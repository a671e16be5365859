//! Parser tests as data: every `tests/data/ok/*.bg`, `tests/data/err/*.bg` and
//! `examples/*.bg` is parsed and checked by one function, and the source is snapshotted with
//! insta together with the rendered diagnostics (and, for files without errors, a compact
//! summary of the model). A property test feeds arbitrary and mutated text to the parser.

use cauer::lang::ast::{
    Binding, ElementKind, JunctionKind, Model, SectionKind, SectionValue, StepKind,
};
use cauer::lang::{parse, parse_expr, Expr, ExprKind};
use cauer::model::analyze;
use cauer::model::statements::check_model as check;
use proptest::prelude::*;
use std::fmt::Write;
use std::path::Path;

/// A compact, reviewable summary of a model (not a `{:#?}` dump).
fn summary(model: &Model) -> String {
    let mut out = String::new();
    if let Some(h) = &model.header {
        writeln!(out, "cauer {}", h.version).unwrap();
    }
    if let Some(d) = &model.declaration {
        writeln!(
            out,
            "model {} {:?}",
            d.name,
            d.title.as_deref().unwrap_or("")
        )
        .unwrap();
    }
    for p in &model.params {
        let op = match p.binding {
            Binding::Equals => "=",
            Binding::Limit => "->",
        };
        let unit = p
            .unit
            .as_ref()
            .map(|u| format!(" [{u}]"))
            .unwrap_or_default();
        writeln!(out, "param {} {op} {}{unit}", p.name, p.value).unwrap();
    }
    for p in &model.plants {
        let args: Vec<String> = p
            .args
            .iter()
            .map(|a| match &a.name {
                Some(n) => format!("{n} = {}", a.value),
                None => a.value.to_string(),
            })
            .collect();
        writeln!(out, "plant {} = {}({})", p.name, p.builtin, args.join(", ")).unwrap();
    }
    for g in &model.bond_graphs {
        let domain = g.domain.map(|d| d.domain.keyword()).unwrap_or("-");
        writeln!(out, "bondgraph {} ({domain})", g.name).unwrap();
        for e in &g.elements {
            let kind = match e.kind {
                ElementKind::Unknown(i) => format!("unknown {i:?}").to_lowercase(),
                k => k.keyword().to_string(),
            };
            let value = e
                .parameter
                .as_ref()
                .map(|p| {
                    let form = match p.form {
                        cauer::lang::ast::ParameterForm::Standard => "=",
                        cauer::lang::ast::ParameterForm::Stiffness => "stiffness",
                    };
                    let unit = p
                        .unit
                        .as_ref()
                        .map(|u| format!(" [{u}]"))
                        .unwrap_or_default();
                    format!(" {form} {}{unit}", p.value)
                })
                .unwrap_or_default();
            let domain = e
                .domain
                .map(|d| format!(" domain {}", d.domain.keyword()))
                .unwrap_or_default();
            writeln!(out, "  {kind} {}{value}{domain}", e.name).unwrap();
        }
        for j in &g.junctions {
            let kind = match j.kind {
                JunctionKind::Zero => "0",
                JunctionKind::One => "1",
            };
            writeln!(out, "  {kind} {}", j.name).unwrap();
        }
        let bonds: Vec<String> = g
            .bonds
            .iter()
            .map(|b| match &b.name {
                Some(n) => format!("{} -> {} ({n})", b.from, b.to),
                None => format!("{} -> {}", b.from, b.to),
            })
            .collect();
        writeln!(out, "  bonds: {}", bonds.join(", ")).unwrap();
        for p in &g.ports {
            writeln!(out, "  port {} = {}", p.name, p.bond).unwrap();
        }
    }
    for c in &model.chains {
        let domain = c.domain.map(|d| d.domain.keyword()).unwrap_or("-");
        let sections: Vec<String> = c
            .sections
            .iter()
            .map(|s| match &s.kind {
                SectionKind::Series(SectionValue::Known(e)) => format!("series {e}"),
                SectionKind::Series(SectionValue::Unknown(n)) => format!("series unknown {n}"),
                SectionKind::Shunt(SectionValue::Known(e)) => format!("shunt {e}"),
                SectionKind::Shunt(SectionValue::Unknown(n)) => format!("shunt unknown {n}"),
                SectionKind::Transformer(e) => format!("tf {e}"),
                SectionKind::Gyrator(e) => format!("gy {e}"),
                SectionKind::SubChain(n) => format!("chain {n}"),
            })
            .collect();
        writeln!(out, "chain {} ({domain}): {}", c.name, sections.join(" | ")).unwrap();
    }
    for s in &model.steps {
        let detail = match &s.kind {
            StepKind::Derive {
                derivation,
                target,
                form,
            } => format!("{derivation:?} of {target} form {form:?}"),
            StepKind::Synthesize {
                unknown,
                model,
                lhs,
                rhs,
            } => format!("{unknown} in {model}: {lhs} = {rhs}"),
            StepKind::CheckPassivity { target } | StepKind::Expand { target } => target.to_string(),
            StepKind::Compare { target, reference } => format!("{target} with {reference}"),
            StepKind::Reduce {
                target,
                order,
                method,
                result,
                ..
            } => format!(
                "{target} to {order} by {method:?} as {result:?}",
                result = result.as_ref().map(|r| &r.name)
            ),
            StepKind::Realize {
                target,
                form,
                domain,
                options,
                result,
            } => {
                let options = options_text(options);
                format!(
                    "{target} form {form:?} domain {:?} options [{}] as {:?}",
                    domain.map(|d| d.domain),
                    options,
                    result.as_ref().map(|r| &r.name)
                )
            }
            StepKind::RealizeTwoPort {
                target,
                domain,
                options,
                result,
            } => {
                let options = options_text(options);
                format!(
                    "{target} two_port domain {:?} options [{}] as {:?}",
                    domain.map(|d| d.domain),
                    options,
                    result.as_ref().map(|r| &r.name)
                )
            }
            StepKind::Plot {
                kind,
                targets,
                options,
            } => {
                let t: Vec<&str> = targets.iter().map(|t| t.name.as_str()).collect();
                let o: Vec<String> = options
                    .iter()
                    .map(|o| format!(" {} {}", o.word.name, o.value))
                    .collect();
                format!("{kind:?} {}{}", t.join(" "), o.concat())
            }
            StepKind::Simulate { scenario } => scenario.to_string(),
            StepKind::Fit {
                name,
                file,
                options,
                result,
            } => {
                let options: Vec<String> =
                    options.iter().map(|o| format!("{:?}", o.kind)).collect();
                format!(
                    "{name} from {:?} [{}] as {:?}",
                    file.path,
                    options.join(", "),
                    result.as_ref().map(|r| &r.name)
                )
            }
        };
        writeln!(out, "step {}: {detail}", s.kind.keyword()).unwrap();
    }
    out
}

/// Parses, checks and renders one file for its snapshot.
fn report(name: &str, source: &str) -> (String, usize) {
    let parsed = analyze(source);
    let errors = parsed.diagnostics.iter().filter(|d| d.is_error()).count();
    let mut out = String::new();
    out.push_str(source);
    if !source.ends_with('\n') {
        out.push('\n');
    }
    out.push_str("------------------------------------------------------------ diagnostics\n");
    for d in &parsed.diagnostics {
        out.push_str(&d.render(name, source));
        out.push('\n');
    }
    if errors == 0 {
        if let Some(model) = &parsed.model {
            out.push_str("------------------------------------------------------------ summary\n");
            out.push_str(&summary(model));
        }
    }
    (out, errors)
}

fn files(dir: &str) -> Vec<std::path::PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut files: Vec<_> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("reading {}: {e}", root.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bg"))
        .collect();
    files.sort();
    files
}

/// Runs every data file: `ok` files and examples must have no error, `err` files at least one.
#[test]
fn data_files() {
    let mut seen_codes = std::collections::BTreeSet::new();
    for (dir, expect_errors) in [
        ("tests/data/ok", false),
        ("examples", false),
        ("tests/data/err", true),
    ] {
        let list = files(dir);
        assert!(!list.is_empty(), "no .bg files in {dir}");
        for path in list {
            let source = std::fs::read_to_string(&path).unwrap();
            let stem = path.file_stem().unwrap().to_string_lossy().to_string();
            let name = format!("{}/{}.bg", dir.rsplit('/').next().unwrap(), stem);
            let (text, errors) = report(&name, &source);
            if expect_errors {
                assert!(errors > 0, "{name} should have errors");
            } else {
                assert_eq!(errors, 0, "{name} should have no error:\n{text}");
            }
            for d in analyze(&source).diagnostics {
                seen_codes.insert(d.code());
                assert!(
                    d.hint.as_deref().is_some_and(|h| !h.is_empty()),
                    "{name}: {} has no hint",
                    d.code()
                );
            }
            let snapshot = format!("{}__{}", dir.rsplit('/').next().unwrap(), stem);
            insta::with_settings!({ snapshot_path => "snapshots", prepend_module_to_snapshot => false }, {
                insta::assert_snapshot!(snapshot, text);
            });
        }
    }
    // Every diagnostic kind the parser and checker can produce is exercised by some file.
    let all = [
        "E001", "E002", "E003", "E004", "E005", "E006", "E007", "E008", "E009", "E010", "E011",
        "E012", "E013", "E020", "E021", "E022", "E023", "E024", "E025", "E026", "E027", "E028",
        "E029", "E030", "E031", "E040", "E041", "E042", "E043", "E044", "E045", "E046", "W047",
        "E048", "E049", "E050", "E051", "E052", "E053", "E054",
    ];
    let missing: Vec<&str> = all
        .iter()
        .copied()
        .filter(|c| !seen_codes.contains(c))
        .collect();
    assert!(missing.is_empty(), "no data file produces {missing:?}");
}

/// The example file parses into the structure the `bondgraph` layer needs.
#[test]
fn example_structure() {
    let source = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/submarine_actuator.bg"),
    )
    .unwrap();
    let parsed = parse(&source);
    let model = parsed.model.unwrap();
    assert!(check(&model).iter().all(|d| !d.is_error()));
    let shaft = model.bond_graph("shaft").unwrap();
    // Figure 23 has four storage elements: the state of eq. 34 has four variables.
    let storages = shaft
        .elements
        .iter()
        .filter(|e| matches!(e.kind, ElementKind::Inertia | ElementKind::Capacitor))
        .count();
    assert_eq!(storages, 4);
    let chain = model.chain("plant_chain").unwrap();
    assert_eq!(chain.sections.len(), 4);
    let surface = model.bond_graph("surface").unwrap();
    assert_eq!(surface.ports.len(), 2);
    assert_eq!(model.param("K").unwrap().binding, Binding::Limit);
}

/// Text made of the language's own tokens, so that mutations reach deep into the grammar.
fn token_soup() -> impl Strategy<Value = String> {
    let tokens = prop::sample::select(vec![
        "cauer 1\n",
        "param ",
        "x",
        " = ",
        "->",
        "2.5e3",
        ".5",
        "(",
        ")",
        "*",
        "/",
        "^",
        "-",
        "+",
        "kg*m^2",
        "N*m*s/rad",
        "{",
        "}",
        ";",
        "\n",
        "#",
        "\"",
        "bondgraph g domain rotational ",
        "chain c ",
        "bond a -> b",
        "port p = b",
        "Se",
        "R r = 1",
        "1 j",
        "0 j",
        "TF t = 2",
        "unknown u impedance",
        "series ",
        "shunt unknown Y",
        "derive tmatrix of c",
        "synthesize ",
        "s",
        "f(a = 1, 2)",
        "stern.stiffness",
        "plant p = hydro.control_surface(rho = 1)",
        "reduce Z to order 2 as Zr",
        "plot bode Z",
        "μ",
        "\t",
        ",",
    ]);
    prop::collection::vec(tokens, 0..40).prop_map(|v| v.concat())
}

/// Applies byte-level edits to a valid file (on character boundaries, so the text stays UTF-8).
fn mutate(source: &str, edits: &[(usize, u8, char)]) -> String {
    let mut chars: Vec<char> = source.chars().collect();
    for &(pos, op, c) in edits {
        if chars.is_empty() {
            chars.push(c);
            continue;
        }
        let i = pos % chars.len();
        match op % 3 {
            0 => {
                chars.remove(i);
            }
            1 => chars.insert(i, c),
            _ => chars[i] = c,
        }
    }
    chars.into_iter().collect()
}

/// The shape of an expression without spans, for comparing trees.
fn shape(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Number(t) => t.clone(),
        ExprKind::Name(p) => p.to_string(),
        ExprKind::Unary { operand, .. } => format!("(neg {})", shape(operand)),
        ExprKind::Binary { op, lhs, rhs } => {
            format!("({} {} {})", op.symbol(), shape(lhs), shape(rhs))
        }
        ExprKind::Call { callee, args } => {
            let args: Vec<String> = args
                .iter()
                .map(|a| match &a.name {
                    Some(n) => format!("{n}={}", shape(&a.value)),
                    None => shape(&a.value),
                })
                .collect();
            format!("{callee}[{}]", args.join(" "))
        }
    }
}

/// Source text of random expressions, built from the grammar's own pieces with parentheses
/// placed at random (so that precedence and associativity are exercised).
fn expression_text() -> impl Strategy<Value = String> {
    let leaf = prop::sample::select(vec![
        "s",
        "1",
        "0.5",
        ".25",
        "2e3",
        "Js",
        "stern.stiffness",
        "inf",
    ])
    .prop_map(String::from);
    leaf.prop_recursive(5, 40, 3, |inner| {
        prop_oneof![
            (
                inner.clone(),
                prop::sample::select(vec!["+", "-", "*", "/", "^"]),
                inner.clone()
            )
                .prop_map(|(a, op, b)| format!("{a} {op} {b}")),
            inner.clone().prop_map(|a| format!("-{a}")),
            inner.clone().prop_map(|a| format!("({a})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("f({a}, k = {b})")),
        ]
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Printing a parsed expression and parsing it again gives the same tree: the printer's
    /// parentheses agree with the parser's precedence and associativity.
    #[test]
    fn expressions_round_trip_through_display(text in expression_text()) {
        let e = parse_expr(&text).expect("generated expressions are well formed");
        let printed = e.to_string();
        let again = parse_expr(&printed).expect("printed expressions parse");
        prop_assert_eq!(shape(&e), shape(&again), "{} printed as {}", text, printed);
        // Spans stay inside the text and the root spans all of it.
        prop_assert_eq!((e.span.start, e.span.end), (0, text.len()));
    }

    /// Arbitrary text never makes the parser or the checker panic.
    #[test]
    fn arbitrary_text_does_not_panic(text in "\\PC{0,200}") {
        let parsed = analyze(&text);
        for d in &parsed.diagnostics {
            let _ = d.render("fuzz.bg", &text);
        }
    }

    /// Token soup never makes the parser or the checker panic.
    #[test]
    fn token_soup_does_not_panic(text in token_soup()) {
        let parsed = analyze(&text);
        for d in &parsed.diagnostics {
            let _ = d.render("fuzz.bg", &text);
        }
    }

    /// Mutations of the example never make the parser or the checker panic, and every
    /// diagnostic points inside the file.
    #[test]
    fn mutated_example_does_not_panic(
        edits in prop::collection::vec((any::<usize>(), any::<u8>(), prop::sample::select(
            vec!['{', '}', ';', '\n', '#', '"', '(', ')', '=', '-', '>', '^', 'x', '1', ' ', 'é'])), 1..8)
    ) {
        let source = include_str!("../examples/submarine_actuator.bg");
        let text = mutate(source, &edits);
        let parsed = analyze(&text);
        for d in &parsed.diagnostics {
            prop_assert!(d.span.start <= d.span.end && d.span.end <= text.len(), "{:?}", d);
            let _ = d.render("fuzz.bg", &text);
        }
    }
}

/// The named options of a step as `name = value, ...`.
fn options_text(options: &[cauer::lang::Argument]) -> String {
    options
        .iter()
        .map(|o| {
            format!(
                "{} = {}",
                o.name.as_ref().map(|n| n.name.as_str()).unwrap_or("?"),
                o.value
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}
