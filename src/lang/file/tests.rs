//! Tests of the file-level parser: statements, blocks and their diagnostics.

use super::*;

#[test]
fn split_cuts_statements_and_blocks() {
    let src = "a 1; b 2 # c ; d\nchain x { series 1 ; shunt 2 }\nmodel m \"t; {x}\"";
    let (pieces, diags) = split(src);
    assert!(diags.is_empty());
    let texts: Vec<String> = pieces
        .iter()
        .map(|p| match p {
            Piece::Statement { text, .. } => text.to_string(),
            Piece::Open { text, .. } => format!("{text} {{"),
            Piece::Close { .. } => "}".into(),
        })
        .collect();
    assert_eq!(
        texts,
        [
            "a 1",
            "b 2",
            "chain x {",
            "series 1",
            "shunt 2",
            "}",
            "model m \"t; {x}\""
        ]
    );
    // Offsets point into the file.
    let Piece::Statement { text, offset } = pieces[1] else {
        panic!()
    };
    assert_eq!(&src[offset..offset + text.len()], "b 2");
}

#[test]
fn a_small_model_parses() {
    let src = "cauer 1\nmodel m \"title\"\nparam J = 2 kg*m^2\nparam K -> inf N*m/rad\n\
               bondgraph g domain rotational {\n Se T\n I Ji = J\n 1 w\n bond T -> w as b1\n \
               bond w -> Ji\n port p1 = b1\n}\nchain c { shunt unknown Y ; series 2 + J*s }\n\
               derive tmatrix of c\nreduce Y to order 2 method balanced as Yr\n";
    let parsed = parse(src);
    assert_eq!(parsed.diagnostics, vec![], "{:?}", parsed.diagnostics);
    let model = parsed.model.unwrap();
    assert_eq!(model.header.unwrap().version, "1");
    assert_eq!(model.declaration.unwrap().title.as_deref(), Some("title"));
    assert_eq!(model.params.len(), 2);
    assert_eq!(model.params[1].binding, Binding::Limit);
    assert_eq!(model.params[0].unit.as_ref().unwrap().to_string(), "kg*m^2");
    let g = &model.bond_graphs[0];
    assert_eq!(g.elements.len(), 2);
    assert_eq!(g.junctions.len(), 1);
    assert_eq!(g.bonds.len(), 2);
    assert_eq!(g.bonds[0].name.as_ref().unwrap().name, "b1");
    assert_eq!(g.ports[0].bond.name, "b1");
    assert_eq!(model.chains[0].sections.len(), 2);
    assert_eq!(model.steps.len(), 2);
    assert!(matches!(
        model.steps[1].kind,
        StepKind::Reduce {
            order: 2,
            method: Some(ReductionMethod::Balanced),
            ..
        }
    ));
}

#[test]
fn a_brace_may_open_on_the_next_line() {
    let src = "cauer 1\nchain c domain rotational\n{\n  series 1\n}\nbondgraph g\n";
    let parsed = parse(src);
    let codes: Vec<&str> = parsed.diagnostics.iter().map(|d| d.code()).collect();
    // The chain opens on the next line; the bond graph never opens.
    assert_eq!(codes, ["E001"]);
    assert_eq!(parsed.model.unwrap().chains[0].sections.len(), 1);
}

#[test]
fn every_bad_statement_is_reported() {
    let src = "cauer 1\nparam = 3\nparam b = 2 *\nbnod x -> y\nparam ok = 1\n";
    let parsed = parse(src);
    let codes: Vec<&str> = parsed.diagnostics.iter().map(|d| d.code()).collect();
    assert_eq!(codes, ["E001", "E001", "E007"]);
    assert_eq!(parsed.model.unwrap().params.len(), 1);
}

/// The rule a statement's first word dispatches to reports the same syntax error, at the same
/// place, with the same expected items, as the ordered choice over every statement.
#[test]
fn dispatch_on_the_first_word_keeps_the_diagnostics_of_the_ordered_choice() {
    let cases = [
        "cauer",
        "cauer x",
        "model",
        "model m 3",
        "param",
        "param a",
        "param a = ",
        "param a = 2 *",
        "param a = 2 kg m",
        "param a -> ",
        "param a = (1",
        "param a = f(x,",
        "plant",
        "plant p = ",
        "plant p = f(",
        "bond",
        "bond a",
        "bond a -> ",
        "bond a -> b as",
        "port",
        "port p = ",
        "unknown",
        "unknown Z imp domain",
        "Se",
        "Sf v = ",
        "R",
        "R r =",
        "R r = 2 kg domain",
        "C c stiffness",
        "I i = 1 +",
        "TF t = ",
        "GY g",
        "MTF m =",
        "MGY m = )",
        "0",
        "1",
        "1 j domain",
        "0 2",
        "series",
        "series 1 +",
        "series unknown",
        "shunt",
        "shunt 1/(",
        "tf",
        "tf 2 3",
        "gy",
        "gy (",
        "chain",
        "chain c d",
        "param 2 = 3",
        "bond 1 -> 2",
        "R r = 2 N*s/",
        "R r = 2 N*(s",
        "param a = 1 kg^",
    ];
    for text in cases {
        let word = first_word(text);
        let rule = statement_rule(word);
        assert_ne!(rule, Rule::statement_input, "{text}");
        let ordered = BgParser::parse(Rule::statement_input, text).map(|_| ());
        let dispatched = BgParser::parse(rule, text).map(|_| ());
        match (ordered, dispatched) {
            (Err(a), Err(b)) => assert_eq!(
                statement_syntax(&a, text, 0, word),
                statement_syntax(&b, text, 0, word),
                "{text}"
            ),
            (a, b) => assert_eq!(a.is_ok(), b.is_ok(), "{text}"),
        }
    }
}
