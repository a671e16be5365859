//! Derivations of a loaded model: two-port matrices of chains and bond graphs, and the state
//! equations of bond graphs, each as a typed report with a text rendering.
//!
//! Both are exact: without symbolic parameters the entries are exact rationals in `s`, with them
//! (`ParameterMode::Symbolic`) rational functions of `s` and the parameters. Conventions: the
//! transmission (ABCD) matrix takes the port-2 flow leaving, `(e1, f1) = M (e2, f2)`; Z, Y, H and
//! G take both flows entering, as everywhere in the crate; see [`crate::twoport`] for every form.

use super::ModelError;
use crate::bondgraph::elaborate::Elaborated;
use crate::bondgraph::{
    apply_limits, chain_transmission, convert, graph_transmission, state_equations, BondGraph,
    NodeKind, Signal, StateSpace, TwoPortForm,
};
use crate::lang::ast::{Derivation, Model, StepKind};
use crate::number::format_f64;
use crate::symbolic::{LimitPoint, SymMatrix2, SymRational};
use serde::Serialize;

/// Which description a transmission matrix comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A chain by name.
    Chain(String),
    /// A bond graph by name.
    Graph(String),
}

/// A two-port matrix of a chain or bond graph (what `cauer tmatrix` prints).
#[derive(Debug, Clone, Serialize)]
pub struct TmatrixReport {
    /// The chain or graph name.
    pub target: String,
    /// `chain` or `bondgraph`.
    pub source: &'static str,
    /// The form.
    pub form: TwoPortForm,
    /// Whether parameters kept their names.
    pub symbolic: bool,
    /// The limits applied, as `K -> inf`.
    pub limits: Vec<String>,
    /// The entries `[[m11, m12], [m21, m22]]` as plain text.
    pub entries: [[String; 2]; 2],
    /// The same entries in LaTeX.
    pub latex: [[String; 2]; 2],
    /// The entries at each `s = jW` asked for, point by point.
    pub at: Vec<FrequencyPoint>,
    /// The exact matrix.
    #[serde(skip)]
    pub matrix: SymMatrix2,
}

/// A matrix evaluated at one frequency, exactly per entry: an entry with a pole there is
/// reported as a pole (`null`, named in `poles`) and the other entries keep their values.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyPoint {
    /// The frequency in rad/s.
    pub w: f64,
    /// The entries as `[re, im]`; `None` (JSON `null`) where the entry has a pole.
    pub entries: [[Option<[f64; 2]>; 2]; 2],
    /// Whether some entry has a pole at this frequency.
    pub pole: bool,
    /// The names of the entries with a pole here (`z11`, `B`).
    pub poles: Vec<String>,
}

fn default_target(model: &Model, elab: &Elaborated, derivation: Derivation) -> Option<Target> {
    for step in &model.steps {
        if let StepKind::Derive {
            derivation: d,
            target,
            ..
        } = &step.kind
        {
            if *d == derivation {
                let name = target.name.clone();
                if elab.chain(&name).is_some() {
                    return Some(Target::Chain(name));
                }
                return Some(Target::Graph(name));
            }
        }
    }
    match derivation {
        Derivation::TransmissionMatrix => elab
            .chains
            .first()
            .map(|c| Target::Chain(c.name.clone()))
            .or_else(|| {
                elab.graphs
                    .iter()
                    .find(|g| g.ports.len() == 2)
                    .map(|g| Target::Graph(g.name.clone()))
            }),
        _ => elab.graphs.first().map(|g| Target::Graph(g.name.clone())),
    }
}

fn limit_text(limits: &[(String, LimitPoint)]) -> Vec<String> {
    limits.iter().map(|(v, p)| format!("{v} -> {p}")).collect()
}

fn entries(m: &SymMatrix2, f: impl Fn(&SymRational) -> String) -> [[String; 2]; 2] {
    [[f(&m.m[0]), f(&m.m[1])], [f(&m.m[2]), f(&m.m[3])]]
}

/// The two-port matrix of a chain or two-port bond graph in `form`, with the model's limits
/// (`param K -> inf`) applied; `at` also evaluates it at each `s = jW` (a pole of an entry is
/// reported as that entry's value, not as an error).
pub fn tmatrix(
    model: &Model,
    elab: &Elaborated,
    target: Option<Target>,
    symbolic: bool,
    form: TwoPortForm,
    at: &[f64],
) -> Result<TmatrixReport, ModelError> {
    let target = target
        .or_else(|| default_target(model, elab, Derivation::TransmissionMatrix))
        .ok_or_else(|| {
            ModelError::Unsupported("the file has no chain and no bond graph with two ports".into())
        })?;
    let (name, source, m) = match &target {
        Target::Chain(name) => {
            let chain = elab.chain(name).ok_or_else(|| {
                not_found("chain", name, elab.chains.iter().map(|c| c.name.clone()))
            })?;
            (
                name.clone(),
                "chain",
                chain_transmission(&chain.sections).map_err(|e| {
                    ModelError::compute(format!("the transmission matrix of `{name}`"), e)
                })?,
            )
        }
        Target::Graph(name) => {
            let graph = elab.graph(name).ok_or_else(|| {
                not_found(
                    "bond graph",
                    name,
                    elab.graphs.iter().map(|g| g.name.clone()),
                )
            })?;
            (
                name.clone(),
                "bondgraph",
                graph_transmission(graph).map_err(|e| {
                    ModelError::compute(format!("the transmission matrix of `{name}`"), e)
                })?,
            )
        }
    };
    let m = apply_limits(&m, &elab.limits)
        .map_err(|e| ModelError::compute("applying the limits", e))?;
    let m = convert(&m, form).map_err(|e| ModelError::compute(format!("the {form:?} form"), e))?;
    let names = form.entry_names();
    let mut points = Vec::with_capacity(at.len());
    for &w in at {
        // Exactly per entry, at the rational value of `w`: a pole on the axis is that entry's
        // value; a frequency that is not finite and a value beyond `f64` are errors, never
        // `NaN` or `inf`.
        let context = || format!("evaluating at s = j{w}");
        let mut e = [[None; 2]; 2];
        let mut poles = Vec::new();
        for (k, x) in m.m.iter().enumerate() {
            let (n, d) = x
                .to_univariate(crate::symbolic::S)
                .map_err(|err| ModelError::compute(context(), err))?;
            let f = crate::poly::RationalFunction::new(
                crate::poly::Poly::from_ascending(n),
                crate::poly::Poly::from_ascending(d),
            )
            .map_err(|err| ModelError::compute(context(), err))?;
            match f.value_on_axis(w) {
                Ok(z) => e[k / 2][k % 2] = Some([z.re, z.im]),
                Err(crate::poly::AxisValueError::Pole { .. }) => {
                    poles.push(names[k / 2][k % 2].to_string())
                }
                Err(err) => return Err(ModelError::compute(context(), err)),
            }
        }
        points.push(FrequencyPoint {
            w,
            entries: e,
            pole: !poles.is_empty(),
            poles,
        });
    }
    Ok(TmatrixReport {
        target: name,
        source,
        form,
        symbolic,
        limits: limit_text(&elab.limits),
        entries: entries(&m, |x| x.to_plain()),
        latex: entries(&m, |x| x.to_latex()),
        at: points,
        matrix: m,
    })
}

/// The text `cauer tmatrix` prints.
pub fn render_tmatrix(r: &TmatrixReport, latex: bool) -> String {
    let mut out = format!(
        "{} of {} `{}` ({})",
        r.form.title(),
        r.source,
        r.target,
        if r.symbolic { "symbolic" } else { "exact" }
    );
    if !r.limits.is_empty() {
        out.push_str(&format!(", with {}", r.limits.join(", ")));
    }
    out.push('\n');
    out.push_str(r.form.relation());
    out.push('\n');
    if latex {
        out.push_str(&format!(
            "\\begin{{bmatrix}} {} & {} \\\\ {} & {} \\end{{bmatrix}}\n",
            r.latex[0][0], r.latex[0][1], r.latex[1][0], r.latex[1][1]
        ));
    } else {
        // The entries by the names `cauer twoport` gives them (`A B C D`, `z11 ... z22`).
        let names = r.form.entry_names();
        for (i, row) in r.entries.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                out.push_str(&format!("{} = {e}\n", names[i][j]));
            }
        }
    }
    for p in &r.at {
        out.push_str(&format!("at s = j{}:\n", format_f64(p.w, 6)));
        for (i, row) in p.entries.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                let name = r.form.entry_names()[i][j];
                match v {
                    Some([re, im]) => {
                        let sign = if *im < 0.0 { "-" } else { "+" };
                        out.push_str(&format!(
                            "{name} = {} {sign} {}j\n",
                            format_f64(*re, 6),
                            format_f64(im.abs(), 6)
                        ));
                    }
                    None => out.push_str(&format!("{name} = pole\n")),
                }
            }
        }
    }
    out
}

/// The state equations of a bond graph (what `cauer state` prints).
#[derive(Debug, Clone, Serialize)]
pub struct StateReport {
    /// The bond graph's name.
    pub graph: String,
    /// Whether parameters kept their names.
    pub symbolic: bool,
    /// The state names (`p_Is`, `q_Ch`).
    pub states: Vec<String>,
    /// The input names.
    pub inputs: Vec<String>,
    /// The output names (`e_<bond>`, `f_<bond>`).
    pub outputs: Vec<String>,
    /// `A`, `B`, `C`, `D` as plain text.
    pub a: Vec<Vec<String>>,
    /// See `a`.
    pub b: Vec<Vec<String>>,
    /// See `a`.
    pub c: Vec<Vec<String>>,
    /// See `a`.
    pub d: Vec<Vec<String>>,
    /// Causality remarks.
    pub warnings: Vec<String>,
    /// The transfer function asked for, as `(input, output, plain, latex)`.
    pub transfer: Option<TransferReport>,
    /// The exact model.
    #[serde(skip)]
    pub model: StateSpace,
}

/// A transfer function.
#[derive(Debug, Clone, Serialize)]
pub struct TransferReport {
    /// The input.
    pub input: String,
    /// The output as asked (`flow(Is)`).
    pub output: String,
    /// Plain text.
    pub plain: String,
    /// LaTeX.
    pub latex: String,
}

/// Resolves `flow(NAME)` / `effort(NAME)` to a bond signal of `graph`.
pub fn parse_signal(graph: &BondGraph, text: &str) -> Result<Signal, ModelError> {
    let t = text.trim();
    let (kind, rest) = t.split_once('(').ok_or_else(|| {
        ModelError::Unsupported("write the output as `flow(NAME)` or `effort(NAME)`".into())
    })?;
    let name = rest
        .strip_suffix(')')
        .ok_or_else(|| ModelError::Unsupported(format!("missing `)` in `{t}`")))?
        .trim();
    let bond = graph
        .bond_index(name)
        .or_else(|| {
            let n = graph.node_index(name)?;
            match graph.nodes[n].kind {
                NodeKind::Zero | NodeKind::One => graph.bonds_at(n).first().copied(),
                _ => None,
            }
        })
        .ok_or_else(|| {
            ModelError::Unsupported(format!(
                "no bond, element or junction named `{name}` in `{}`",
                graph.name
            ))
        })?;
    match kind.trim() {
        "flow" | "f" => Ok(Signal::Flow(bond)),
        "effort" | "e" => Ok(Signal::Effort(bond)),
        other => Err(ModelError::Unsupported(format!(
            "`{other}` is neither `flow` nor `effort`"
        ))),
    }
}

fn strings(m: &[Vec<SymRational>], latex: bool) -> Vec<Vec<String>> {
    m.iter()
        .map(|r| {
            r.iter()
                .map(|x| if latex { x.to_latex() } else { x.to_plain() })
                .collect()
        })
        .collect()
}

/// The state equations of a bond graph in energy variables and, with `transfer = (input,
/// output)`, one transfer function.
pub fn state(
    model: &Model,
    elab: &Elaborated,
    graph: Option<&str>,
    symbolic: bool,
    latex: bool,
    transfer: Option<(&str, &str)>,
) -> Result<StateReport, ModelError> {
    let name = match graph {
        Some(g) => g.to_string(),
        None => match default_target(model, elab, Derivation::StateSpace) {
            Some(Target::Graph(g)) => g,
            _ => return Err(ModelError::Unsupported("the file has no bond graph".into())),
        },
    };
    let g = elab.graph(&name).ok_or_else(|| {
        not_found(
            "bond graph",
            &name,
            elab.graphs.iter().map(|g| g.name.clone()),
        )
    })?;
    let (ss, causality) = state_equations(g)
        .map_err(|e| ModelError::compute(format!("the state equations of `{name}`"), e))?;
    let transfer = match transfer {
        None => None,
        Some((input, output)) => {
            let signal = parse_signal(g, output)?;
            let j = ss.input_index(input).ok_or_else(|| {
                ModelError::Unsupported(format!(
                    "`{input}` is not an input of `{name}` (inputs: {})",
                    ss.inputs.join(", ")
                ))
            })?;
            let tf = ss
                .transfer_function(j, StateSpace::output_row(signal))
                .map_err(|e| ModelError::compute("the transfer function", e))?;
            Some(TransferReport {
                input: input.to_string(),
                output: output.to_string(),
                plain: tf.to_plain(),
                latex: tf.to_latex(),
            })
        }
    };
    Ok(StateReport {
        graph: name,
        symbolic,
        states: ss.states.iter().map(|s| s.name.clone()).collect(),
        inputs: ss.inputs.clone(),
        outputs: ss.outputs.clone(),
        a: strings(&ss.a, latex),
        b: strings(&ss.b, latex),
        c: strings(&ss.c, latex),
        d: strings(&ss.d, latex),
        warnings: causality.warnings.iter().map(|w| w.to_string()).collect(),
        transfer,
        model: ss,
    })
}

fn matrix_text(
    name: &str,
    rows: &[String],
    cols: &[String],
    m: &[Vec<String>],
    latex: bool,
) -> String {
    if latex {
        let body: Vec<String> = m.iter().map(|r| r.join(" & ")).collect();
        return format!(
            "{name} = \\begin{{bmatrix}} {} \\end{{bmatrix}}\n",
            body.join(" \\\\ ")
        );
    }
    let mut out = format!(
        "{name} (rows {}; columns {}):\n",
        rows.join(", "),
        cols.join(", ")
    );
    for (label, r) in rows.iter().zip(m) {
        out.push_str(&format!("  {label}: [{}]\n", r.join(", ")));
    }
    out
}

/// The text `cauer state` prints: `A` and `B`, then `C` and `D` for the element bonds.
pub fn render_state(r: &StateReport, latex: bool) -> String {
    let mut out = format!(
        "state equations of bond graph `{}` ({}): dx/dt = A x + B u, y = C x + D u\n",
        r.graph,
        if r.symbolic { "symbolic" } else { "exact" }
    );
    out.push_str(&format!(
        "x = ({})\nu = ({})\n",
        r.states.join(", "),
        r.inputs.join(", ")
    ));
    let derivs: Vec<String> = r.states.iter().map(|s| format!("d{s}/dt")).collect();
    out.push_str(&matrix_text("A", &derivs, &r.states, &r.a, latex));
    out.push_str(&matrix_text("B", &derivs, &r.inputs, &r.b, latex));
    if !latex {
        out.push_str(&matrix_text("C", &r.outputs, &r.states, &r.c, false));
        out.push_str(&matrix_text("D", &r.outputs, &r.inputs, &r.d, false));
    }
    for w in &r.warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    if let Some(t) = &r.transfer {
        let text = if latex { &t.latex } else { &t.plain };
        out.push_str(&format!("{} / {} = {text}\n", t.output, t.input));
    }
    out
}

fn not_found(
    what: &'static str,
    name: &str,
    available: impl Iterator<Item = String>,
) -> ModelError {
    ModelError::NotFound {
        what,
        name: name.to_string(),
        available: available.collect(),
    }
}

/// The state equations of a bond graph as an `f64` system with power-conjugate port outputs,
/// for model reduction (`reduce state of GRAPH`).
///
/// The inputs are those of [`state`] (the sources and unknown elements, in node order). Each
/// input is paired with the conjugate variable of its bond, signed so that the product is the
/// power delivered *into* the rest of the graph: the flow `-sigma f_b` out of an effort source
/// (or unknown element; `sigma = +1` when the bond points at the source), the effort `e_b` of
/// a flow source. So `y = C x + D u` is square, and for a graph of passive elements
/// `G(s) = C (sI - A)^{-1} B + D` is the positive-real immittance matrix the sources see.
/// The exact rational entries are rounded to the nearest `f64` (the reduction is numerical).
#[derive(Debug, Clone, Serialize)]
pub struct PortStateSpace {
    /// The bond graph's name.
    pub graph: String,
    /// The state names (`p_Is`, `q_Ch`).
    pub states: Vec<String>,
    /// The input names.
    pub inputs: Vec<String>,
    /// The output names (`f_<bond>` or `-f_<bond>` for an effort input, `e_<bond>` for a flow
    /// input), one for each input.
    pub outputs: Vec<String>,
    /// The system, rounded to `f64`.
    #[serde(skip)]
    pub system: crate::reduction::StateSpace,
}

/// Builds the [`PortStateSpace`] of the bond graph `graph` (numeric parameters).
pub fn port_state_space(
    model: &Model,
    elab: &Elaborated,
    graph: &str,
) -> Result<PortStateSpace, ModelError> {
    let report = state(model, elab, Some(graph), false, false, None)?;
    let g = elab.graph(graph).ok_or_else(|| {
        not_found(
            "bond graph",
            graph,
            elab.graphs.iter().map(|g| g.name.clone()),
        )
    })?;
    let ss = &report.model;
    let number = |x: &SymRational, what: &str| -> Result<f64, ModelError> {
        x.as_constant()
            .map(|r| crate::number::rational_to_f64(&r))
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                ModelError::Unsupported(format!(
                    "an entry of {what} of `{graph}` is not a finite number ({}): give every parameter a value",
                    x.to_plain()
                ))
            })
    };
    // The output row, its sign and its name for each input.
    let mut rows = Vec::with_capacity(ss.inputs.len());
    for name in &ss.inputs {
        let node = g
            .nodes
            .iter()
            .position(|n| &n.name == name)
            .ok_or_else(|| {
                ModelError::Unsupported(format!("input `{name}` is not a node of `{graph}`"))
            })?;
        let b = g
            .bonds
            .iter()
            .position(|b| b.from == node || b.to == node)
            .ok_or_else(|| {
                ModelError::Unsupported(format!("input `{name}` of `{graph}` has no bond"))
            })?;
        let into_source = g.bonds[b].to == node;
        let (row, sign) = match g.nodes[node].kind {
            NodeKind::Sf => (StateSpace::output_row(Signal::Effort(b)), 1.0),
            _ if into_source => (StateSpace::output_row(Signal::Flow(b)), -1.0),
            _ => (StateSpace::output_row(Signal::Flow(b)), 1.0),
        };
        let label = if sign < 0.0 {
            format!("-{}", ss.outputs[row])
        } else {
            ss.outputs[row].clone()
        };
        rows.push((row, sign, label));
    }
    let (n, m) = (ss.states.len(), ss.inputs.len());
    let mat = |rows_: usize, cols: usize, f: &dyn Fn(usize, usize) -> Result<f64, ModelError>| {
        let mut out = faer::Mat::<f64>::zeros(rows_, cols);
        for i in 0..rows_ {
            for j in 0..cols {
                out[(i, j)] = f(i, j)?;
            }
        }
        Ok::<_, ModelError>(out)
    };
    let system = crate::reduction::StateSpace {
        A: mat(n, n, &|i, j| number(&ss.a[i][j], "A"))?,
        B: mat(n, m, &|i, j| number(&ss.b[i][j], "B"))?,
        C: mat(m, n, &|i, j| {
            Ok(rows[i].1 * number(&ss.c[rows[i].0][j], "C")?)
        })?,
        D: mat(m, m, &|i, j| {
            Ok(rows[i].1 * number(&ss.d[rows[i].0][j], "D")?)
        })?,
    };
    Ok(PortStateSpace {
        graph: graph.to_string(),
        states: report.states.clone(),
        inputs: ss.inputs.clone(),
        outputs: rows.into_iter().map(|r| r.2).collect(),
        system,
    })
}
