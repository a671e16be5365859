//! Emitters: text, JSON, SPICE, DOT, SVG and TikZ schematics, `.bg` bond graphs (layer 9), and
//! bond-graph drawings ([`bond_graph`]).
//!
//! Every emitter takes a [`Document`]: the realized function, the [`Realization`] (method,
//! verification, notes) and the [`Circuit`] it became in a domain. Each returns a `String`; the CLI
//! writes it. Element values for people (text, DOT, SVG and TikZ schematics, bond-graph moduli)
//! are in engineering notation with SI prefixes and unit symbols, exact where short, from one
//! formatter ([`value`]: `20 µF`, `2.315 mΩ`, `2/3 F`, `7.015×10⁶ kg`; at most 6 significant
//! digits in text and DOT, 4 in drawings, where a value must be rounded); JSON carries plain
//! numbers at full precision and exact strings; SPICE netlists write 10 digits in exponent form
//! (`1.702000000e5`, so that a simulation reproduces the exact network to better than `1e-9`,
//! and no SPICE suffix, where `m` is milli and `meg` mega, can be misread).
//!
//! [`netlist`] flattens a circuit tree into two-terminal branches between numbered nodes: the
//! port terminals are `p` (node 0) and `n` (node 1); a chain ([`Node::Series`]) creates internal
//! nodes `1, 2, ...` (printed as such), members of a [`Node::Parallel`] share their two nodes.
//!
//! # References
//! - ngspice user manual, ch. 2-3 (netlist syntax, `.subckt`, coupled inductors `K`).
//! - Graphviz DOT language reference.

pub mod bg;
pub mod bond_graph;
pub mod dot;
pub mod json;
pub mod ladder;
pub mod ladder_svg;
pub mod png;
pub mod spice;
pub mod svg;
pub mod text;
pub mod tikz;
pub mod value;

use crate::domain::{Circuit, Node, Part};
use crate::number::{format_f64, rational_to_f64, Rational};
use crate::poly::{Poly, RationalFunction};
use crate::realization::Realization;

/// What every emitter needs.
#[derive(Debug, Clone, Copy)]
pub struct Document<'a> {
    /// A name for the network (the SPICE `.subckt` name, the DOT graph name).
    pub name: &'a str,
    /// The realized impedance `Z(s)`.
    pub function: &'a RationalFunction<Rational>,
    /// The realization.
    pub realization: &'a Realization,
    /// The realization read in its domain.
    pub circuit: &'a Circuit,
}

/// A two-terminal branch of a flattened circuit.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch<'a> {
    /// The part.
    pub part: &'a Part,
    /// The node on its left (drawn) side.
    pub a: usize,
    /// The node on its right side.
    pub b: usize,
}

/// The name of node `k`: `p`, `n`, then `1, 2, ...`.
pub fn node_name(k: usize) -> String {
    match k {
        0 => "p".into(),
        1 => "n".into(),
        k => (k - 1).to_string(),
    }
}

/// Flattens the circuit into branches between numbered nodes (see the module documentation).
pub fn netlist(circuit: &Circuit) -> (Vec<Branch<'_>>, usize) {
    let mut out = Vec::new();
    let mut next = 2usize;
    place(&circuit.root, 0, 1, &mut next, &mut out);
    (out, next)
}

fn place<'a>(node: &'a Node, a: usize, b: usize, next: &mut usize, out: &mut Vec<Branch<'a>>) {
    match node {
        Node::Part(p) => out.push(Branch { part: p, a, b }),
        Node::Parallel(c) => c.iter().for_each(|x| place(x, a, b, next, out)),
        Node::Series(c) => {
            let mut left = a;
            for (i, x) in c.iter().enumerate() {
                let right = if i + 1 == c.len() {
                    b
                } else {
                    *next += 1;
                    *next - 1
                };
                place(x, left, right, next, out);
                left = right;
            }
        }
    }
}

/// A polynomial with its coefficients at 6 significant digits, descending.
pub fn poly_text(p: &Poly<Rational>) -> String {
    let d = p.descending();
    let n = d.len();
    let mut terms = Vec::new();
    for (i, c) in d.iter().enumerate() {
        if num_traits::Zero::is_zero(c) {
            continue;
        }
        let k = n - 1 - i;
        let v = format_f64(rational_to_f64(c), 6);
        let v = match (k, v.as_str()) {
            (0, _) => v,
            (_, "1") => String::new(),
            (_, "-1") => "-".into(),
            _ => format!("{v} "),
        };
        terms.push(match k {
            0 => v,
            1 => format!("{v}s"),
            _ => format!("{v}s^{k}"),
        });
    }
    if terms.is_empty() {
        "0".into()
    } else {
        terms.join(" + ").replace("+ -", "- ")
    }
}

/// The function as `(N)/(D)` with coefficients at 6 significant digits.
pub fn function_text(f: &RationalFunction<Rational>) -> String {
    format!("({})/({})", poly_text(f.num()), poly_text(f.den()))
}

/// The verification as one line.
pub fn verification_text(r: &Realization) -> String {
    match &r.verification {
        crate::realization::Verification::Exact => {
            "exact (the recomputed impedance equals the input)".into()
        }
        crate::realization::Verification::WithinTolerance {
            relative_error,
            tolerance,
        } => format!("relative error {relative_error:.2e} <= tolerance {tolerance:.0e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{map, Domain, ElectricalMapping};
    use crate::number::rat;
    use crate::realization::Network;

    #[test]
    fn netlist_numbers_internal_nodes_of_chains() {
        // R(1) + (L(2) || (R(3) + C(4))): nodes p, 1, n and 2 inside the inner chain.
        let n = Network::series(vec![
            Network::r(rat(1)),
            Network::parallel(vec![
                Network::l(rat(2)),
                Network::series(vec![Network::r(rat(3)), Network::c(rat(4))]),
            ]),
        ]);
        let c = map(
            &n,
            &Domain::Electrical {
                mapping: ElectricalMapping::Impedance,
            },
        )
        .unwrap();
        let (b, count) = netlist(&c);
        let rows: Vec<(String, String, String)> = b
            .iter()
            .map(|x| (x.part.name.clone(), node_name(x.a), node_name(x.b)))
            .collect();
        let s = |a: &str, b: &str, c: &str| (a.to_string(), b.to_string(), c.to_string());
        assert_eq!(
            rows,
            vec![
                s("R1", "p", "1"),
                s("L1", "1", "n"),
                s("R2", "1", "2"),
                s("C1", "2", "n")
            ]
        );
        assert_eq!(count, 4);
    }

    #[test]
    fn polynomials_print_descending_at_fixed_precision() {
        let p = Poly::from_descending(vec![rat(1), rat(-2), crate::number::ratio(1, 3)]);
        assert_eq!(poly_text(&p), "s^2 - 2 s + 0.333333");
        assert_eq!(spice::spice_number(170200.0), "1.702000000e5");
    }
}

/// The formats an emitter writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// An indented tree ([`text`]).
    Text,
    /// One JSON document ([`json`]).
    Json,
    /// A SPICE `.subckt` ([`spice`]).
    Spice,
    /// Graphviz DOT ([`dot`]).
    Dot,
    /// An SVG schematic ([`svg`]).
    Svg,
    /// A `.bg` bond graph ([`bg`]).
    Bg,
    /// A standalone LaTeX document with a circuitikz schematic ([`tikz`]).
    Tikz,
}

/// Renders `doc` in `format`. Only the `.bg` form can fail (coupled coils have no bond-graph
/// element here).
pub fn render(doc: &Document<'_>, format: Format) -> Result<String, bg::BgError> {
    Ok(match format {
        Format::Text => text::emit(doc),
        Format::Json => {
            serde_json::to_string_pretty(&json::document(doc)).expect("the document serializes")
                + "\n"
        }
        Format::Spice => spice::emit(doc),
        Format::Dot => dot::emit(doc),
        Format::Svg => svg::emit(doc),
        Format::Bg => bg::emit(doc)?,
        Format::Tikz => tikz::emit(doc),
    })
}

/// Why [`realize_and_render`] failed.
#[derive(Debug)]
pub enum RenderError {
    /// The function could not be realized or read in the domain.
    Realize(crate::domain::RealizeInError),
    /// The format cannot hold the network (coupled coils in `.bg`).
    Format(bg::BgError),
}

impl std::fmt::Display for RenderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RenderError::Realize(_) => write!(f, "the network could not be made"),
            RenderError::Format(_) => write!(f, "the network cannot be written in this format"),
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RenderError::Realize(e) => Some(e),
            RenderError::Format(e) => Some(e),
        }
    }
}

/// Realizes `z` with `method`, reads it in `domain` ([`crate::domain::realize_in`]) and renders
/// it in `format` under the name `name`: what `cauer realize` prints.
pub fn realize_and_render(
    z: &RationalFunction<Rational>,
    method: crate::realization::Method,
    domain: &crate::domain::Domain,
    format: Format,
    name: &str,
) -> Result<String, RenderError> {
    let (realization, circuit) =
        crate::domain::realize_in(z, method, domain).map_err(RenderError::Realize)?;
    let doc = Document {
        name,
        function: z,
        realization: &realization,
        circuit: &circuit,
    };
    render(&doc, format).map_err(RenderError::Format)
}
