//! Plants, bond graphs and chains: well-formedness and the dimensions of element values.

use super::*;

impl<'m> Checker<'m> {
    // -----------------------------------------------------------------------------------------
    // Plants
    // -----------------------------------------------------------------------------------------

    pub(crate) fn plants(&mut self) {
        for plant in &self.model.plants {
            let name = plant.builtin.dotted();
            let Some(builtin) = builtins::plant(&name) else {
                let suggestion = closest(&name, builtins::PLANTS.iter().map(|p| p.name));
                let hint = hint_for(&suggestion).unwrap_or_else(|| {
                    let names: Vec<&str> = builtins::PLANTS.iter().map(|p| p.name).collect();
                    format!("the built-in plants are {}", names.join(", "))
                });
                self.push(
                    Diagnostic::new(DiagnosticKind::UnknownBuiltin { name }, plant.builtin.span)
                        .with_hint(hint),
                );
                continue;
            };
            let mut seen: HashMap<&str, Span> = HashMap::new();
            for arg in &plant.args {
                let Some(arg_name) = &arg.name else {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownArgument {
                                function: name.clone(),
                                argument: arg.value.to_string(),
                            },
                            arg.span,
                        )
                        .with_hint("pass plant arguments by name, as in `rho = 1010`"),
                    );
                    continue;
                };
                let Some(slot) = builtin.args.iter().find(|s| s.name == arg_name.name) else {
                    let suggestion = closest(&arg_name.name, builtin.args.iter().map(|s| s.name));
                    let hint = hint_for(&suggestion).unwrap_or_else(|| {
                        let names: Vec<&str> = builtin.args.iter().map(|s| s.name).collect();
                        format!("`{name}` takes {}", names.join(", "))
                    });
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::UnknownArgument {
                                function: name.clone(),
                                argument: arg_name.name.clone(),
                            },
                            arg_name.span,
                        )
                        .with_hint(hint),
                    );
                    continue;
                };
                if let Some(first) = seen.insert(slot.name, arg_name.span) {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::DuplicateName {
                                name: slot.name.into(),
                                first,
                            },
                            arg_name.span,
                        )
                        .with_hint("give each argument once"),
                    );
                }
                if let Dim::Known(d) = self.infer(&arg.value, Scope::Values) {
                    if !d.is_compatible(slot.dimension) {
                        let mut diagnostic = Diagnostic::new(
                            DiagnosticKind::DimensionMismatch {
                                what: format!("the argument `{}` ({})", slot.name, slot.doc),
                                expected: slot.dimension.to_string(),
                                found: d.to_string(),
                            },
                            arg.value.span,
                        )
                        .with_hint(format!("`{}` is in {}", slot.name, slot.unit));
                        for (at, text) in self.declared_here(&arg.value) {
                            diagnostic = diagnostic.with_label(at, text);
                        }
                        self.push(diagnostic);
                    }
                }
            }
            for slot in builtin.args {
                if !seen.contains_key(slot.name) {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::MissingArgument {
                                function: name.clone(),
                                argument: slot.name.into(),
                            },
                            plant.builtin.span.to(plant.span),
                        )
                        .with_hint(format!(
                            "add `{} = ...` ({}, in {})",
                            slot.name, slot.doc, slot.unit
                        )),
                    );
                }
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Bond graphs
    // -----------------------------------------------------------------------------------------

    pub(crate) fn bond_graph(&mut self, g: &'m BondGraph) {
        let mut local: Vec<&Ident> = g
            .elements
            .iter()
            .map(|e| &e.name)
            .chain(g.junctions.iter().map(|j| &j.name))
            .chain(g.bonds.iter().filter_map(|b| b.name.as_ref()))
            .chain(g.ports.iter().map(|p| &p.name))
            .collect();
        local.sort_by_key(|i| i.span.start);
        self.unique(local);
        for d in crate::lang::domains::check_bond_domains(g) {
            self.push(d);
        }

        for e in &g.elements {
            let domain = g.domain_of(e);
            match &e.parameter {
                None => {
                    let needs_value =
                        !e.kind.is_source() && !matches!(e.kind, ElementKind::Unknown(_));
                    if needs_value {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::MissingValue {
                                    element: e.name.name.clone(),
                                    kind: e.kind.keyword().into(),
                                },
                                e.span,
                            )
                            .with_hint(format!(
                                "write `{} {} = VALUE`",
                                e.kind.keyword(),
                                e.name
                            )),
                        );
                    }
                }
                Some(p) => {
                    if p.form == ParameterForm::Stiffness && e.kind != ElementKind::Capacitor {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::WrongItemKind {
                                    name: e.name.name.clone(),
                                    expected: "a `C` element".into(),
                                    found: format!(
                                        "{} `{}` element",
                                        article(e.kind.keyword()),
                                        e.kind.keyword()
                                    ),
                                },
                                p.span,
                            )
                            .with_hint("only a `C` takes `stiffness`; use `=` for other elements"),
                        );
                        continue;
                    }
                    match Quantity::of_element(e.kind, p.form) {
                        Some(q) => self.expect(
                            q,
                            domain,
                            &p.value,
                            p.unit.as_ref(),
                            format!("`{}`", e.name),
                            p.span,
                        ),
                        None => {
                            self.infer(&p.value, Scope::Values);
                            if let Some(u) = &p.unit {
                                self.unit(u);
                            }
                        }
                    }
                }
            }
        }

        // Bonds join existing nodes.
        let nodes: HashSet<&str> = graph_nodes(g).collect();
        for b in &g.bonds {
            for end in [&b.from, &b.to] {
                if !nodes.contains(end.name.as_str()) {
                    let hint = format!(
                        "declare `{}` as an element or junction of `{}`",
                        end, g.name
                    );
                    self.push_deferred(
                        Diagnostic::new(
                            DiagnosticKind::DanglingBond {
                                name: end.name.clone(),
                                suggestion: None,
                            },
                            end.span,
                        )
                        .with_hint(hint),
                        &end.name,
                        Pool::Nodes(g),
                    );
                }
            }
            if b.from.name == b.to.name {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::SelfBond {
                            name: b.from.name.clone(),
                        },
                        b.span,
                    )
                    .with_hint("a bond joins two different nodes"),
                );
            }
        }

        // Bond counts (all bonds, and those pointing into the node), in one pass over the
        // bonds: a junction with 50,000 elements is linear, not quadratic.
        let mut counts: std::collections::HashMap<&str, (usize, usize)> =
            std::collections::HashMap::new();
        for b in &g.bonds {
            if b.from.name != b.to.name {
                counts.entry(b.from.name.as_str()).or_default().0 += 1;
            }
            let to = counts.entry(b.to.name.as_str()).or_default();
            to.0 += 1;
            to.1 += 1;
        }
        let count = |name: &str| counts.get(name).map_or(0, |c| c.0);
        let inward_count = |name: &str| counts.get(name).map_or(0, |c| c.1);
        for e in &g.elements {
            let n = count(&e.name.name);
            let kind = e.kind.keyword().to_string();
            if n == 0 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnbondedElement {
                            name: e.name.name.clone(),
                        },
                        e.name.span,
                    )
                    .with_hint(format!("connect it with `bond {} -> JUNCTION`", e.name)),
                );
            } else if e.kind.is_two_port() {
                if n != 2 {
                    self.push(
                        Diagnostic::new(
                            DiagnosticKind::TwoPortBondCount {
                                name: e.name.name.clone(),
                                kind,
                                count: n,
                            },
                            e.name.span,
                        )
                        .with_hint("a transformer or gyrator has one bond in and one bond out"),
                    );
                } else {
                    let inward = inward_count(&e.name.name);
                    if inward != 1 {
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::TwoPortDirection {
                                    name: e.name.name.clone(),
                                },
                                e.name.span,
                            )
                            .with_hint("point one bond into it and the other out of it"),
                        );
                    }
                }
            } else if n > 1 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::OnePortBondCount {
                            name: e.name.name.clone(),
                            kind,
                            count: n,
                        },
                        e.name.span,
                    )
                    .with_hint("join the bonds at a 0 or 1 junction and bond the element to it"),
                );
            }
        }
        for j in &g.junctions {
            let n = count(&j.name.name);
            if n == 0 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnbondedElement {
                            name: j.name.name.clone(),
                        },
                        j.name.span,
                    )
                    .with_hint("remove it, or bond elements to it"),
                );
            } else if n == 1 {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::SingleBondJunction {
                            name: j.name.name.clone(),
                        },
                        j.name.span,
                    )
                    .with_hint("a junction joins at least two bonds; bond the element directly"),
                );
            }
        }

        // Ports mark existing bonds, each at most once.
        let mut used: HashMap<&str, Span> = HashMap::new();
        for p in &g.ports {
            if g.bond(&p.bond.name).is_none() {
                let names: Vec<&str> = g
                    .bonds
                    .iter()
                    .filter_map(|b| b.name.as_ref().map(|n| n.name.as_str()))
                    .collect();
                let suggestion = closest(&p.bond.name, names);
                let hint = hint_for(&suggestion)
                    .unwrap_or_else(|| "name the bond with `bond A -> B as NAME`".to_string());
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownName {
                            name: p.bond.name.clone(),
                            what: "bond".into(),
                            suggestion,
                        },
                        p.bond.span,
                    )
                    .with_hint(hint),
                );
                continue;
            }
            if let Some(first) = used.insert(p.bond.name.as_str(), p.span) {
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::PortUsedTwice {
                            bond: p.bond.name.clone(),
                            first,
                        },
                        p.span,
                    )
                    .with_hint("each port is a different bond"),
                );
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Chains
    // -----------------------------------------------------------------------------------------

    pub(crate) fn chain(&mut self, c: &'m Chain) {
        let mut unknowns: Vec<&Ident> = Vec::new();
        let domain = c.domain.map(|d| d.domain);
        for s in &c.sections {
            match &s.kind {
                SectionKind::Series(v) | SectionKind::Shunt(v) => {
                    let q = if matches!(s.kind, SectionKind::Series(_)) {
                        Quantity::Impedance
                    } else {
                        Quantity::Admittance
                    };
                    match v {
                        SectionValue::Known(e) => {
                            let owner = if q == Quantity::Impedance {
                                "the series section"
                            } else {
                                "the shunt section"
                            };
                            self.expect(q, domain, e, None, owner.into(), e.span)
                        }
                        SectionValue::Unknown(i) => unknowns.push(i),
                    }
                }
                SectionKind::Transformer(e) | SectionKind::Gyrator(e) => {
                    self.infer(e, Scope::Values);
                    // A transformer's ratio and a gyrator's modulus are constants (as `cauer
                    // twoport` refuses `transformer(s)`).
                    if depends_on_s(e, &self.s_params) {
                        let what = if matches!(s.kind, SectionKind::Transformer(_)) {
                            "the ratio of a `tf` section"
                        } else {
                            "the modulus of a `gy` section"
                        };
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::InvalidValue {
                                    what: what.into(),
                                    found: e.to_string(),
                                    expected: "a constant (numbers and parameters, without `s`)"
                                        .into(),
                                },
                                e.span,
                            )
                            .with_hint(if mentions_s(e) {
                                "a frequency-dependent element is a `series` or `shunt` section"
                                    .to_string()
                            } else {
                                "a parameter it names depends on `s`; a frequency-dependent \
                                 element is a `series` or `shunt` section"
                                    .to_string()
                            }),
                        );
                    }
                }
                SectionKind::SubChain(name) => {
                    if self.model.chain(&name.name).is_none() {
                        let suggestion = closest(
                            &name.name,
                            self.model.chains.iter().map(|c| c.name.name.as_str()),
                        );
                        let hint = hint_for(&suggestion)
                            .unwrap_or_else(|| format!("declare `chain {name} {{ ... }}`"));
                        self.push(
                            Diagnostic::new(
                                DiagnosticKind::UnknownName {
                                    name: name.name.clone(),
                                    what: "chain".into(),
                                    suggestion,
                                },
                                name.span,
                            )
                            .with_hint(hint),
                        );
                    }
                }
            }
        }
        self.unique(unknowns);
    }

    pub(crate) fn chain_cycles(&mut self) {
        let chains = &self.model.chains;
        let subs = |c: &Chain| -> Vec<usize> {
            c.sections
                .iter()
                .filter_map(|s| match &s.kind {
                    SectionKind::SubChain(n) => chains.iter().position(|c| c.name.name == n.name),
                    _ => None,
                })
                .collect()
        };
        let mut reported = vec![false; chains.len()];
        for start in 0..chains.len() {
            if reported[start] {
                continue;
            }
            // Breadth-first search from the chain's sub-chains, looking for the chain itself.
            let mut parent: Vec<Option<usize>> = vec![None; chains.len()];
            let mut queue: Vec<usize> = subs(&chains[start]);
            for &q in &queue {
                parent[q] = Some(start);
            }
            let mut k = 0;
            let mut found = false;
            while k < queue.len() {
                let node = queue[k];
                k += 1;
                if node == start {
                    found = true;
                    break;
                }
                for next in subs(&chains[node]) {
                    if parent[next].is_none() {
                        parent[next] = Some(node);
                        queue.push(next);
                    }
                }
            }
            if found {
                let mut cycle = vec![chains[start].name.name.clone()];
                let mut node = parent[start];
                let mut guard = 0;
                while let Some(n) = node {
                    if n == start || guard > chains.len() {
                        break;
                    }
                    cycle.push(chains[n].name.name.clone());
                    reported[n] = true;
                    node = parent[n];
                    guard += 1;
                }
                cycle[1..].reverse();
                cycle.push(chains[start].name.name.clone());
                reported[start] = true;
                self.push(
                    Diagnostic::new(
                        DiagnosticKind::CyclicChain { cycle },
                        chains[start].name.span,
                    )
                    .with_hint("a chain cannot contain itself"),
                );
            }
        }
    }
}
