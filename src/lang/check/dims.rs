//! Dimensions of parameters and expressions, and the calls of response expressions.

use super::*;

impl<'m> Checker<'m> {
    // -----------------------------------------------------------------------------------------
    // Parameters
    // -----------------------------------------------------------------------------------------

    pub(crate) fn params(&mut self) {
        let model = self.model;
        // The parameters each parameter's expression names directly.
        let index: HashMap<&str, usize> = model
            .params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.name.as_str(), i))
            .rev()
            .collect();
        let deps: Vec<Vec<usize>> = model
            .params
            .iter()
            .map(|p| {
                let mut names = Vec::new();
                simple_names(&p.value, &mut names);
                names
                    .iter()
                    .filter_map(|n| index.get(n.name.as_str()).copied())
                    .collect()
            })
            .collect();
        // Depth-first search for a topological order, reporting each cycle once.
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Active,
            Done,
        }
        let n = model.params.len();
        let mut mark = vec![Mark::New; n];
        let mut order = Vec::with_capacity(n);
        let mut cyclic = vec![false; n];
        for root in 0..n {
            if mark[root] != Mark::New {
                continue;
            }
            // An explicit stack of (node, next dependency index) keeps deep chains off the call
            // stack.
            let mut stack = vec![(root, 0usize)];
            mark[root] = Mark::Active;
            while let Some(&mut (node, ref mut next)) = stack.last_mut() {
                if *next < deps[node].len() {
                    let dep = deps[node][*next];
                    *next += 1;
                    match mark[dep] {
                        Mark::New => {
                            mark[dep] = Mark::Active;
                            stack.push((dep, 0));
                        }
                        Mark::Active => {
                            let pos = stack.iter().position(|(k, _)| *k == dep).unwrap_or(0);
                            let mut cycle: Vec<String> = stack[pos..]
                                .iter()
                                .map(|(k, _)| model.params[*k].name.name.clone())
                                .collect();
                            for (k, _) in &stack[pos..] {
                                cyclic[*k] = true;
                            }
                            cycle.push(model.params[dep].name.name.clone());
                            let at = &model.params[dep];
                            self.push(
                                Diagnostic::new(
                                    DiagnosticKind::CyclicParameter { cycle },
                                    at.name.span,
                                )
                                .with_hint("give one of them a value that does not use the others"),
                            );
                        }
                        Mark::Done => {}
                    }
                } else {
                    mark[node] = Mark::Done;
                    order.push(node);
                    stack.pop();
                }
            }
        }
        for i in order {
            let p = &model.params[i];
            let dim = if cyclic[i] {
                Dim::Opaque
            } else {
                // One rule with or without a unit: a function of `s` with number coefficients,
                // such as a textbook impedance `(s^2 + s + 1)/(s^2 + s + 4)`, adapts
                // (`Dim::Laplace`), and one built from names with units is checked.
                let value = self.infer(&p.value, Scope::Values);
                match &p.unit {
                    Some(unit) => match self.unit(unit) {
                        Some(u) => {
                            if let Dim::Known(d) = value {
                                if !d.is_compatible(u) {
                                    self.push(
                                        Diagnostic::new(
                                            DiagnosticKind::DimensionMismatch {
                                                what: format!("the value of `{}`", p.name),
                                                expected: u.to_string(),
                                                found: d.to_string(),
                                            },
                                            p.value.span,
                                        )
                                        .with_hint(format!("its unit is {unit}")),
                                    );
                                }
                            }
                            Dim::Known(u)
                        }
                        None => Dim::Opaque,
                    },
                    None => value,
                }
            };
            self.param_dims.entry(p.name.name.as_str()).or_insert(dim);
        }
    }

    /// The dimension of a unit, reporting unknown symbols.
    pub(crate) fn unit(&mut self, unit: &Unit) -> Option<Dimension> {
        match unit_dimension(unit) {
            Ok(d) => Some(d),
            Err(UnitError::UnknownSymbol { factor }) => {
                let symbol = &unit.factors[factor].symbol;
                let hint = match strip_prefix(&symbol.name) {
                    Some(base) => format!(
                        "write the value in `{base}` without a prefix: cauer takes SI units"
                    ),
                    None => {
                        match closest(&symbol.name, units::UNIT_SYMBOLS.iter().map(|(n, _)| *n)) {
                            Some(s) => format!("did you mean `{s}`?"),
                            None => {
                                "known units: kg, m, s, A, rad, N, J, W, Pa, V, Ohm, S, H, F, C, \
                                 Wb, Hz"
                                    .to_string()
                            }
                        }
                    }
                };
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownUnit {
                            symbol: symbol.name.clone(),
                        },
                        symbol.span,
                    )
                    .with_hint(hint),
                );
                None
            }
            Err(UnitError::Overflow { factor }) => {
                let f = &unit.factors[factor];
                self.push(Diagnostic::new(
                    DiagnosticKind::NumberTooLarge {
                        text: f.exponent.to_string(),
                    },
                    f.span,
                ));
                None
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Expressions
    // -----------------------------------------------------------------------------------------

    /// Infers the dimension of `expr`, reporting unknown names and mixed sums.
    pub(crate) fn infer(&mut self, expr: &Expr, scope: Scope<'m>) -> Dim {
        match &expr.kind {
            ExprKind::Number(_) => Dim::Free,
            ExprKind::Name(path) => self.name_dim(path, scope),
            ExprKind::Unary { operand, .. } => self.infer(operand, scope),
            ExprKind::Binary { op, lhs, rhs } => {
                let l = self.infer(lhs, scope);
                let r = self.infer(rhs, scope);
                match op {
                    BinaryOp::Add | BinaryOp::Sub => match (l, r) {
                        (Dim::Opaque, _) | (_, Dim::Opaque) => Dim::Opaque,
                        // A literal in a sum stands for a value in the other term's unit, and a
                        // polynomial in `s` with literal coefficients adapts as a whole.
                        (Dim::Free | Dim::Laplace(_), _) | (_, Dim::Free | Dim::Laplace(_)) => {
                            Dim::Free
                        }
                        (Dim::Known(a), Dim::Known(b)) => {
                            if a.is_compatible(b) {
                                Dim::Known(a)
                            } else {
                                self.push(
                                    Diagnostic::new(
                                        DiagnosticKind::IncompatibleTerms {
                                            left: a.to_string(),
                                            right: b.to_string(),
                                        },
                                        expr.span,
                                    )
                                    .with_hint("both terms of a sum must have the same dimension"),
                                );
                                Dim::Opaque
                            }
                        }
                    },
                    BinaryOp::Mul | BinaryOp::Div => match (l, r) {
                        (Dim::Opaque, _) | (_, Dim::Opaque) => Dim::Opaque,
                        // Next to a name with a unit, a literal is a pure number, so that
                        // `1/(C2*s)` is an impedance.
                        (Dim::Free, Dim::Known(b)) if self.has_unit(rhs) => Dim::Known(
                            units::product_dimension(*op == BinaryOp::Mul, Dimension::NONE, b),
                        ),
                        (Dim::Known(a), Dim::Free) if self.has_unit(lhs) => Dim::Known(a),
                        // `s^k` next to a definite dimension is `(1/s)^k` of it.
                        (Dim::Laplace(k), Dim::Known(b)) => match laplace_dimension(k) {
                            Some(l) => Dim::Known(if *op == BinaryOp::Mul { l * b } else { l / b }),
                            None => Dim::Opaque,
                        },
                        (Dim::Known(a), Dim::Laplace(k)) => match laplace_dimension(k) {
                            Some(l) => Dim::Known(if *op == BinaryOp::Mul { a * l } else { a / l }),
                            None => Dim::Opaque,
                        },
                        // Literals and powers of `s` together stay a literal times a power.
                        (Dim::Free | Dim::Laplace(_), Dim::Free | Dim::Laplace(_)) => {
                            let power = |d: Dim| match d {
                                Dim::Laplace(k) => k,
                                _ => 0,
                            };
                            let k = if *op == BinaryOp::Mul {
                                power(l).checked_add(power(r))
                            } else {
                                power(l).checked_sub(power(r))
                            };
                            match k {
                                Some(0) => Dim::Free,
                                Some(k) => Dim::Laplace(k),
                                None => Dim::Opaque,
                            }
                        }
                        // A literal stands for a value in an unstated SI unit, so a product
                        // with one adapts too: `3*s` may be an impedance of 3 kg times s.
                        (Dim::Free, _) | (_, Dim::Free) => Dim::Free,
                        (Dim::Known(a), Dim::Known(b)) => {
                            Dim::Known(if *op == BinaryOp::Mul { a * b } else { a / b })
                        }
                    },
                    BinaryOp::Pow => match l {
                        Dim::Opaque => Dim::Opaque,
                        Dim::Free => match r {
                            Dim::Opaque => Dim::Opaque,
                            _ => Dim::Free,
                        },
                        Dim::Laplace(k) => {
                            match integer_literal(rhs).and_then(|n| k.checked_mul(n)) {
                                Some(0) => Dim::Free,
                                Some(p) if laplace_dimension(p).is_some() => Dim::Laplace(p),
                                Some(_) => {
                                    self.push(units::exponent_overflow(expr.span));
                                    Dim::Opaque
                                }
                                None => Dim::Opaque,
                            }
                        }
                        Dim::Known(d) => match integer_literal(rhs) {
                            Some(n) => match d.powi(n) {
                                Some(p) => Dim::Known(p),
                                None => {
                                    // An exponent that overflows is reported, not skipped.
                                    self.push(units::exponent_overflow(expr.span));
                                    Dim::Opaque
                                }
                            },
                            None => Dim::Opaque,
                        },
                    },
                }
            }
            ExprKind::Call { callee, args } => {
                match scope {
                    // A filter prototype is a value of its own (`param H = butterworth(...)`).
                    Scope::Values
                        if builtins::function(&callee.dotted()).is_some_and(|f| f.value) =>
                    {
                        self.response_call(callee, args, None, expr.span)
                    }
                    Scope::Values => {
                        let name = callee.dotted();
                        let suggestion = None;
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownName {
                                    name,
                                    what: "function".into(),
                                    suggestion,
                                },
                                callee.span,
                            )
                            .with_hint(
                                "values are built from numbers, parameters, `s`, `+ - * / ^` and the filter prototypes (`butterworth(n = 5, wc = 1000)`, `chebyshev1`, `chebyshev2`, `elliptic`, `bessel`)",
                            ),
                        );
                    }
                    Scope::Response(item) => self.response_call(callee, args, item, expr.span),
                }
                Dim::Opaque
            }
        }
    }

    /// Whether `expr` mentions a parameter whose dimension is known (a name with a unit).
    pub(crate) fn has_unit(&self, expr: &Expr) -> bool {
        units::mentions(expr, &|name| {
            matches!(self.param_dims.get(name), Some(Dim::Known(_)))
        })
    }

    pub(crate) fn name_dim(&mut self, path: &Path, scope: Scope<'m>) -> Dim {
        let first = match path.parts.first() {
            Some(p) => p,
            None => return Dim::Opaque,
        };
        if path.is_simple() {
            match first.name.as_str() {
                "s" => return Dim::Laplace(1),
                "inf" => return Dim::Free,
                _ => {}
            }
            if let Some(d) = self.param_dims.get(first.name.as_str()) {
                return *d;
            }
            if self.param_set.contains(first.name.as_str()) {
                // A parameter in a cycle, already reported.
                return Dim::Opaque;
            }
            if let Scope::Response(_) = scope {
                if let Some(f) = builtins::function(&first.name) {
                    if f.bare {
                        return Dim::Opaque;
                    }
                }
            }
            if self.model.broken.contains(&first.name) {
                // Its declaration did not parse, which is reported there.
                return Dim::Opaque;
            }
            let hint = format!("declare it with `param {} = ...`", first.name);
            self.push_deferred(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name: first.name.clone(),
                        what: "parameter".into(),
                        suggestion: None,
                    },
                    first.span,
                )
                .with_hint(hint),
                &first.name,
                Pool::Params,
            );
            return Dim::Opaque;
        }
        // A dotted name reads an output of a plant: `stern.stiffness`.
        let Some(plant) = self.model.plant(&first.name) else {
            let hint = format!(
                "declare it with `plant {} = hydro.control_surface(...)`",
                first.name
            );
            self.push_deferred(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name: first.name.clone(),
                        what: "plant".into(),
                        suggestion: None,
                    },
                    first.span,
                )
                .with_hint(hint),
                &first.name,
                Pool::Plants,
            );
            return Dim::Opaque;
        };
        let Some(builtin) = builtins::plant(&plant.builtin.dotted()) else {
            // The unknown built-in is reported at the plant statement.
            return Dim::Opaque;
        };
        let output = &path.parts[1];
        match builtin.outputs.iter().find(|o| o.name == output.name) {
            Some(o) if path.parts.len() == 2 => Dim::Known(o.dimension),
            _ => {
                let names: Vec<&str> = builtin.outputs.iter().map(|o| o.name).collect();
                let suggestion = closest(&output.name, names.iter().copied());
                let hint = hint_for(&suggestion).unwrap_or_else(|| {
                    format!("`{}` has the outputs {}", builtin.name, names.join(", "))
                });
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownName {
                            name: path.dotted(),
                            what: "plant output".into(),
                            suggestion,
                        },
                        Span::new(output.span.start, path.span.end),
                    )
                    .with_hint(hint),
                );
                Dim::Opaque
            }
        }
    }

    /// Checks a call in a response expression (`flow(ws)`, `bandreject(...)`).
    pub(crate) fn response_call(
        &mut self,
        callee: &Path,
        args: &[Argument],
        item: Option<Item<'m>>,
        span: Span,
    ) {
        let name = callee.dotted();
        let Some(f) = builtins::function(&name) else {
            let suggestion = closest(&name, builtins::FUNCTIONS.iter().map(|f| f.name));
            let hint = hint_for(&suggestion).unwrap_or_else(|| {
                let names: Vec<&str> = builtins::FUNCTIONS.iter().map(|f| f.name).collect();
                format!("the functions are {}", names.join(", "))
            });
            self.push(
                Diagnostic::new(
                    DiagnosticKind::UnknownName {
                        name,
                        what: "function".into(),
                        suggestion,
                    },
                    callee.span,
                )
                .with_hint(hint),
            );
            return;
        };
        match f.params {
            Params::Item => {
                if args.len() != 1 || args[0].name.is_some() {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::MissingArgument {
                                function: name.clone(),
                                argument: "item".into(),
                            },
                            span,
                        )
                        .with_hint(format!(
                            "`{name}` takes one name: a junction, element or bond, as in `{name}(w1)`"
                        )),
                    );
                    return;
                }
                let ExprKind::Name(path) = &args[0].value.kind else {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::WrongItemKind {
                                name: args[0].value.to_string(),
                                expected: "a name".into(),
                                found: "an expression".into(),
                            },
                            args[0].span,
                        )
                        .with_hint(format!(
                            "`{name}` takes the name of a junction, element or bond"
                        )),
                    );
                    return;
                };
                let target = path.dotted();
                if f.name == "natural" {
                    let known = match item {
                        Some(Item::Graph(g)) => target == g.name.name,
                        Some(Item::Chain(c)) => target == c.name.name,
                        None => true,
                    };
                    if !known {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownName {
                                    name: target,
                                    what: "model".into(),
                                    suggestion: None,
                                },
                                path.span,
                            )
                            .with_hint(
                                "`natural(MODEL)` names the model being synthesized; `natural` \
                                 alone means the same",
                            ),
                        );
                    }
                    return;
                }
                // A signal: its name must resolve to port 1 or 2 of the model, as the runner
                // resolves it (`BondGraph::port_of`, `Chain::port_of`).
                let (on_port, candidates, model_name): (bool, Vec<&str>, &str) = match item {
                    Some(Item::Graph(g)) => (
                        g.port_of(&target).is_some(),
                        g.port_names(),
                        g.name.name.as_str(),
                    ),
                    Some(Item::Chain(c)) => (
                        Chain::port_of(&target).is_some(),
                        vec!["port1", "port2"],
                        c.name.name.as_str(),
                    ),
                    None => (true, vec![], ""),
                };
                if !on_port {
                    let exists = match item {
                        Some(Item::Graph(g)) => {
                            g.element(&target).is_some()
                                || g.junction(&target).is_some()
                                || g.bond(&target).is_some()
                        }
                        Some(Item::Chain(c)) => chain_unknown(c, &target),
                        None => false,
                    };
                    let names = candidates
                        .iter()
                        .map(|n| format!("`{n}`"))
                        .collect::<Vec<_>>()
                        .join(", ");
                    let no_ports = matches!(item, Some(Item::Graph(g)) if g.ports.is_empty());
                    if no_ports && !self.first_report(format!("no ports in {model_name}")) {
                        return;
                    }
                    if exists || no_ports {
                        let found = self
                            .what_is(&target)
                            .unwrap_or_else(|| "a name of the model".into());
                        let hint = if no_ports {
                            format!(
                                "`{model_name}` has no ports: a response is a ratio of port signals, so mark the bonds of its ports with `port p1 = BOND` and `port p2 = BOND`"
                            )
                        } else {
                            format!(
                                "a response is a ratio of port signals, and `{target}` is not on a port's bond; name a port, its bond or a node at either end of it: {names}"
                            )
                        };
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::WrongItemKind {
                                    name: target,
                                    expected: format!("on a port of `{model_name}`"),
                                    found,
                                },
                                path.span,
                            )
                            .with_hint(hint),
                        );
                        return;
                    }
                    let suggestion = closest(&target, candidates.iter().copied());
                    let hint = match &suggestion {
                        Some(s) => format!("did you mean `{s}`?"),
                        None => format!("`{name}` names a port of `{model_name}`: {names}"),
                    };
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownName {
                                name: target,
                                what: format!("port of `{model_name}`"),
                                suggestion,
                            },
                            path.span,
                        )
                        .with_hint(hint),
                    );
                }
            }
            Params::Named(expected) => {
                let mut seen: HashSet<&str> = HashSet::new();
                for arg in args {
                    match &arg.name {
                        Some(n) if expected.contains(&n.name.as_str()) => {
                            if !seen.insert(n.name.as_str()) {
                                self.push(
                                    Diagnostic::new(
                                        DiagnosticKind::DuplicateName {
                                            name: n.name.clone(),
                                            first: arg.span,
                                        },
                                        n.span,
                                    )
                                    .with_hint("give each argument once"),
                                );
                            }
                        }
                        Some(n) => {
                            let suggestion = closest(&n.name, expected.iter().copied());
                            self.push(
                                Diagnostic::new(
                                    DiagnosticKind::UnknownArgument {
                                        function: name.clone(),
                                        argument: n.name.clone(),
                                    },
                                    n.span,
                                )
                                .with_hint(
                                    hint_for(&suggestion).unwrap_or_else(|| {
                                        format!("`{name}` takes {}", expected.join(", "))
                                    }),
                                ),
                            );
                        }
                        None => self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownArgument {
                                    function: name.clone(),
                                    argument: arg.value.to_string(),
                                },
                                arg.span,
                            )
                            .with_hint(format!(
                                "pass arguments by name: {}",
                                expected
                                    .iter()
                                    .map(|e| format!("{e} = ..."))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )),
                        ),
                    }
                    self.infer(&arg.value, Scope::Values);
                }
                if f.id == builtins::Builtin::BandReject {
                    self.band_reject_order(args);
                }
                for e in expected {
                    if !seen.contains(e) && args.iter().all(|a| a.name.is_some()) {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::MissingArgument {
                                    function: name.clone(),
                                    argument: e.to_string(),
                                },
                                span,
                            )
                            .with_hint(format!("add `{e} = ...`")),
                        );
                    }
                }
            }
        }
    }

    /// Checks the order `n` of `bandreject(...)` when it is a literal or a parameter whose value
    /// is one: a positive integer at most [`crate::limits::MAX_BAND_REJECT_ORDER`] (the runner
    /// would refuse it too, after the other steps; the checker says so before any work).
    pub(crate) fn band_reject_order(&mut self, args: &[Argument]) {
        let Some(arg) = args
            .iter()
            .find(|a| a.name.as_ref().is_some_and(|n| n.name == "n"))
        else {
            return;
        };
        let mut value = &arg.value;
        // Follow a chain of parameters that stand for one another (`param N = 4`, `n = N`).
        for _ in 0..16 {
            match &value.kind {
                ExprKind::Name(p) => match self.model.param(&p.dotted()) {
                    Some(param) if param.binding == Binding::Equals => value = &param.value,
                    _ => return,
                },
                _ => break,
            }
        }
        let Some(n) = rational_literal(value) else {
            return;
        };
        let limit = crate::limits::MAX_BAND_REJECT_ORDER;
        if n.is_integer()
            && n >= Rational::from_integer(1.into())
            && n <= Rational::from_integer(limit.into())
        {
            return;
        }
        self.push(
            Diagnostic::new(
                DiagnosticKind::InvalidValue {
                    what: "the band-reject order `n`".into(),
                    found: value.to_string(),
                    expected: format!(
                        "an integer from 1 to {limit} (`cauer::limits::MAX_BAND_REJECT_ORDER`)"
                    ),
                },
                arg.span,
            )
            .with_hint(format!(
                "BR(s) has degree 4 n; the limit bounds the exact arithmetic of the synthesis (raise `cauer::limits::MAX_BAND_REJECT_ORDER` and rebuild for more than {limit})"
            )),
        );
    }

    /// The declarations of the parameters a value uses (at most three, in order of use), each
    /// as a secondary label "`c` is declared here (in N/m)", so that a dimension error at a use
    /// points at the declaration that set it.
    pub(crate) fn declared_here(&self, value: &Expr) -> Vec<(Span, String)> {
        let mut names: Vec<&str> = Vec::new();
        let mut stack = vec![value];
        // A bounded walk: the parser bounds the depth, and the count bounds the work.
        let mut visited = 0usize;
        while let Some(e) = stack.pop() {
            visited += 1;
            if visited > 10_000 || names.len() >= 3 {
                break;
            }
            match &e.kind {
                ExprKind::Name(path) if path.parts.len() == 1 => {
                    let n = path.parts[0].name.as_str();
                    if self.model.param(n).is_some() && !names.contains(&n) {
                        names.push(n);
                    }
                }
                ExprKind::Unary { operand, .. } => stack.push(operand),
                ExprKind::Binary { lhs, rhs, .. } => {
                    stack.push(rhs);
                    stack.push(lhs);
                }
                _ => {}
            }
        }
        names
            .into_iter()
            .filter_map(|n| self.model.param(n))
            .map(|p| {
                let text = match &p.unit {
                    Some(u) => format!("`{}` is declared here in {u}", p.name),
                    None => format!("`{}` is declared here", p.name),
                };
                (p.name.span, text)
            })
            .collect()
    }

    /// Checks that a value has the dimension of `quantity` in `domain` (when both are known).
    pub(crate) fn expect(
        &mut self,
        quantity: Quantity,
        domain: Option<Domain>,
        value: &Expr,
        unit: Option<&Unit>,
        what: String,
        span: Span,
    ) {
        let inferred = self.infer(value, Scope::Values);
        let unit_dim = unit.and_then(|u| self.unit(u));
        if let (Some(u), Dim::Known(d)) = (unit_dim, inferred) {
            if !d.is_compatible(u) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::DimensionMismatch {
                            what: format!("the value of {what}"),
                            expected: u.to_string(),
                            found: d.to_string(),
                        },
                        value.span,
                    )
                    .with_hint(format!(
                        "its unit is {}",
                        unit.map(|u| u.to_string()).unwrap_or_default()
                    )),
                );
                return;
            }
        }
        let Some(domain) = domain else { return };
        let found = match unit_dim {
            Some(u) => u,
            None if unit.is_some() => return,
            None => match inferred {
                Dim::Known(d) => d,
                _ => return,
            },
        };
        let expected = quantity.dimension(domain);
        if !expected.is_compatible(found) {
            let mut d = Diagnostic::new(
                DiagnosticKind::DimensionMismatch {
                    what: format!("the {} of {what}", quantity.noun()),
                    expected: expected.to_string(),
                    found: found.to_string(),
                },
                span,
            )
            .with_hint(format!(
                "in the {} domain {} is in {}",
                domain.keyword(),
                quantity.describe(),
                quantity.unit_name(domain)
            ));
            if unit.is_none() {
                for (at, text) in self.declared_here(value) {
                    d = d.with_label(at, text);
                }
            }
            self.push(d);
        }
    }
}

/// The dimension of `s^k`, `(1/s)^k`, when it is representable.
fn laplace_dimension(k: i32) -> Option<Dimension> {
    Dimension::TIME.recip().powi(k)
}
