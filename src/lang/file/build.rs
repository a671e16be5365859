//! Statements from pest pairs: the syntax tree of one statement, with the diagnostics the
//! grammar cannot express.

use super::*;

/// Builds statements from pest pairs, collecting diagnostics that the grammar cannot express
/// (an unknown domain or option word, an integer too large).
pub(super) struct Builder<'d> {
    pub(super) offset: usize,
    pub(super) diagnostics: &'d mut Vec<Diagnostic>,
    /// The first expression of the statement that was too deep to build (the statement is then
    /// dropped with this diagnostic).
    pub(super) too_deep: std::cell::RefCell<Option<Diagnostic>>,
}

impl Builder<'_> {
    pub(super) fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        Span::new(s.start() + self.offset, s.end() + self.offset)
    }

    /// A name, or an entry reference `z11 of ladder` kept as the one name `z11 of ladder`
    /// (single spaces, whatever the source had; see [`Ident::entry_ref`]).
    pub(super) fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        if pair.as_rule() == Rule::entry_ref {
            let span = self.span(&pair);
            let names: Vec<&str> = pair
                .into_inner()
                .filter(|p| p.as_rule() == Rule::ident)
                .map(|p| p.as_str())
                .collect();
            return Ident {
                name: names.join(" of "),
                span,
            };
        }
        build_ident(pair, self.offset)
    }

    pub(super) fn expr(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        build_expr(pair, self.offset).unwrap_or_else(|d| {
            self.too_deep.borrow_mut().get_or_insert(d);
            Expr {
                kind: ExprKind::Number(String::new()),
                span,
            }
        })
    }

    pub(super) fn domain(&mut self, clause: Pair<'_, Rule>) -> Option<DomainRef> {
        let word = clause.into_inner().find(|p| p.as_rule() == Rule::ident)?;
        let span = self.span(&word);
        match Domain::from_keyword(word.as_str()) {
            Some(domain) => Some(DomainRef { domain, span }),
            None => {
                let names: Vec<&str> = Domain::ALL.iter().map(|d| d.keyword()).collect();
                let hint = match closest(word.as_str(), names.iter().copied()) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => format!("the domains are {}", names.join(", ")),
                };
                self.diagnostics.push(
                    Diagnostic::new(
                        DiagnosticKind::UnknownDomain {
                            found: word.as_str().into(),
                        },
                        span,
                    )
                    .with_hint(hint),
                );
                None
            }
        }
    }

    /// Maps an option word to its value, or reports it.
    pub(super) fn option<T: Copy>(
        &mut self,
        word: Pair<'_, Rule>,
        what: &str,
        table: &[(&str, T)],
    ) -> Option<T> {
        let span = self.span(&word);
        let text = word.as_str().trim();
        if let Some((_, v)) = table.iter().find(|(k, _)| *k == text) {
            return Some(*v);
        }
        let expected: Vec<String> = table.iter().map(|(k, _)| k.to_string()).collect();
        let hint = match closest(text, table.iter().map(|(k, _)| *k)) {
            Some(s) => format!("did you mean `{s}`?"),
            None => format!("choose one of {}", expected.join(", ")),
        };
        self.diagnostics.push(
            Diagnostic::new(
                DiagnosticKind::UnknownOption {
                    what: what.into(),
                    found: text.into(),
                    expected,
                },
                span,
            )
            .with_hint(hint),
        );
        None
    }

    /// An order (`to order 4`, `fit ... order 6`): a whole number that fits in `u32`, or a
    /// diagnostic.
    pub(super) fn order(&mut self, int: &Pair<'_, Rule>) -> Option<u32> {
        match int.as_str().parse::<u32>() {
            Ok(n) => Some(n),
            Err(_) => {
                let span = self.span(int);
                self.diagnostics.push(
                    Diagnostic::new(
                        DiagnosticKind::NumberTooLarge {
                            text: int.as_str().into(),
                        },
                        span,
                    )
                    .with_hint("the order is a small whole number"),
                );
                None
            }
        }
    }

    pub(super) fn unit(&mut self, pair: Pair<'_, Rule>) -> Unit {
        let span = self.span(&pair);
        let mut factors = Vec::new();
        let mut sign = 1;
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::unit_mul => sign = 1,
                Rule::unit_div => sign = -1,
                Rule::unit_factor => factors.extend(self.unit_factor(part, sign)),
                Rule::unit_group => {
                    for inner in part.into_inner() {
                        if inner.as_rule() == Rule::unit_factor {
                            factors.extend(self.unit_factor(inner, sign));
                        }
                    }
                }
                _ => {}
            }
        }
        Unit { factors, span }
    }

    pub(super) fn unit_factor(&mut self, part: Pair<'_, Rule>, sign: i32) -> Option<UnitFactor> {
        let span = self.span(&part);
        let mut symbol = None;
        let mut exponent = 1i32;
        for inner in part.into_inner() {
            match inner.as_rule() {
                Rule::unit_symbol => symbol = Some(self.ident(inner)),
                Rule::unit_exp => match inner.as_str().parse::<i32>() {
                    Ok(e) if e.abs() <= 1000 => exponent = e,
                    _ => {
                        let span = self.span(&inner);
                        self.diagnostics.push(
                            Diagnostic::new(
                                DiagnosticKind::NumberTooLarge {
                                    text: inner.as_str().into(),
                                },
                                span,
                            )
                            .with_hint("unit exponents lie between -1000 and 1000"),
                        );
                    }
                },
                _ => {}
            }
        }
        Some(UnitFactor {
            symbol: symbol?,
            exponent: sign * exponent,
            span,
        })
    }

    pub(super) fn args(&self, call: Pair<'_, Rule>) -> (Path, Vec<Argument>) {
        let expr = self.expr_from_call(call);
        match expr.kind {
            ExprKind::Call { callee, args } => (callee, args),
            _ => (
                Path {
                    parts: Vec::new(),
                    span: expr.span,
                },
                Vec::new(),
            ),
        }
    }

    pub(super) fn expr_from_call(&self, call: Pair<'_, Rule>) -> Expr {
        // A call pair is a primary: wrap it through the expression builder by hand.
        let span = self.span(&call);
        let mut callee = None;
        let mut args = Vec::new();
        for inner in call.into_inner() {
            match inner.as_rule() {
                Rule::dotted => callee = Some(build_path(inner, self.offset)),
                Rule::expr => {
                    let value = self.expr(inner);
                    args.push(Argument {
                        name: None,
                        span: value.span,
                        value,
                    });
                }
                Rule::named_arg => args.push(self.named_arg(inner)),
                _ => {}
            }
        }
        Expr {
            kind: ExprKind::Call {
                callee: callee.unwrap_or(Path {
                    parts: Vec::new(),
                    span,
                }),
                args,
            },
            span,
        }
    }

    pub(super) fn named_arg(&self, pair: Pair<'_, Rule>) -> Argument {
        let span = self.span(&pair);
        let mut name = None;
        let mut value = None;
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::ident => name = Some(self.ident(part)),
                Rule::expr => value = Some(self.expr(part)),
                _ => {}
            }
        }
        Argument {
            name,
            value: value.unwrap_or(Expr {
                kind: ExprKind::Number(String::new()),
                span,
            }),
            span,
        }
    }

    /// Builds one statement from the pair of a `*_stmt` rule.
    pub(super) fn statement(&mut self, pair: Pair<'_, Rule>) -> Option<Statement> {
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let mut inner = pair.into_inner();
        let mut idents = Vec::new();
        let mut exprs = Vec::new();
        let mut rest = Vec::new();
        for p in inner.by_ref() {
            match p.as_rule() {
                Rule::ident | Rule::entry_ref => idents.push(p),
                Rule::expr => exprs.push(p),
                _ => rest.push(p),
            }
        }
        let statement = match rule {
            Rule::header_stmt => {
                let version = find(&rest, Rule::int)?.as_str().to_string();
                Statement::Header(Header { version, span })
            }
            Rule::model_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let title = find(&rest, Rule::string).map(|s| {
                    let t = s.as_str();
                    t[1..t.len() - 1].to_string()
                });
                Statement::Model(ModelDeclaration { name, title, span })
            }
            Rule::param_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let binding = if find(&rest, Rule::arrow).is_some() {
                    Binding::Limit
                } else {
                    Binding::Equals
                };
                let value = self.expr(exprs.into_iter().next()?);
                let unit = find(&rest, Rule::unit).map(|u| self.unit(u));
                Statement::Param(Param {
                    name,
                    binding,
                    value,
                    unit,
                    span,
                })
            }
            Rule::plant_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let (builtin, args) = self.args(find(&rest, Rule::call)?);
                Statement::Plant(Plant {
                    name,
                    builtin,
                    args,
                    span,
                })
            }
            Rule::element_stmt => {
                let kind = match find(&rest, Rule::element_kind)?.as_str() {
                    "Se" => ElementKind::EffortSource,
                    "Sf" => ElementKind::FlowSource,
                    "R" => ElementKind::Resistor,
                    "C" => ElementKind::Capacitor,
                    "I" => ElementKind::Inertia,
                    "TF" => ElementKind::Transformer,
                    "GY" => ElementKind::Gyrator,
                    "MTF" => ElementKind::ModulatedTransformer,
                    _ => ElementKind::ModulatedGyrator,
                };
                let name = self.ident(idents.into_iter().next()?);
                let parameter = match find(&rest, Rule::value_clause) {
                    Some(clause) => Some(self.value_clause(clause)?),
                    None => None,
                };
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Element(Element {
                    kind,
                    name,
                    parameter,
                    domain,
                    span,
                })
            }
            Rule::junction_stmt => {
                let kind = match find(&rest, Rule::junction_kind)?.as_str() {
                    "0" => JunctionKind::Zero,
                    _ => JunctionKind::One,
                };
                let name = self.ident(idents.into_iter().next()?);
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Junction(Junction {
                    kind,
                    name,
                    domain,
                    span,
                })
            }
            Rule::unknown_stmt => {
                let name = self.ident(idents.into_iter().next()?);
                let immittance = match find(&rest, Rule::immittance) {
                    Some(word) => self.option(
                        word,
                        "immittance",
                        &[
                            ("impedance", Immittance::Impedance),
                            ("admittance", Immittance::Admittance),
                        ],
                    )?,
                    None => Immittance::Impedance,
                };
                let domain = match find(&rest, Rule::domain_clause) {
                    Some(c) => self.domain(c),
                    None => None,
                };
                Statement::Element(Element {
                    kind: ElementKind::Unknown(immittance),
                    name,
                    parameter: None,
                    domain,
                    span,
                })
            }
            Rule::bond_stmt => {
                let mut idents = idents.into_iter();
                let from = self.ident(idents.next()?);
                let to = self.ident(idents.next()?);
                let name = idents.next().map(|p| self.ident(p));
                Statement::Bond(Bond {
                    from,
                    to,
                    name,
                    span,
                })
            }
            Rule::port_stmt => {
                let mut idents = idents.into_iter();
                let name = self.ident(idents.next()?);
                let bond = self.ident(idents.next()?);
                Statement::Port(Port { name, bond, span })
            }
            Rule::series_stmt | Rule::shunt_stmt => {
                let value = self.section_value(find(&rest, Rule::section_value)?)?;
                let kind = if rule == Rule::series_stmt {
                    SectionKind::Series(value)
                } else {
                    SectionKind::Shunt(value)
                };
                Statement::Section(Section { kind, span })
            }
            Rule::tf_stmt => Statement::Section(Section {
                kind: SectionKind::Transformer(self.expr(exprs.into_iter().next()?)),
                span,
            }),
            Rule::gy_stmt => Statement::Section(Section {
                kind: SectionKind::Gyrator(self.expr(exprs.into_iter().next()?)),
                span,
            }),
            Rule::subchain_stmt => Statement::Section(Section {
                kind: SectionKind::SubChain(self.ident(idents.into_iter().next()?)),
                span,
            }),
            _ => {
                return self
                    .step(rule, idents, exprs, rest, span)
                    .map(Statement::Step)
            }
        };
        Some(statement)
    }

    pub(super) fn value_clause(&mut self, clause: Pair<'_, Rule>) -> Option<ElementParameter> {
        let span = self.span(&clause);
        let mut form = ParameterForm::Standard;
        let mut value = None;
        let mut unit = None;
        for p in clause.into_inner() {
            match p.as_rule() {
                Rule::kw_stiffness => form = ParameterForm::Stiffness,
                Rule::expr => value = Some(self.expr(p)),
                Rule::unit => unit = Some(self.unit(p)),
                _ => {}
            }
        }
        Some(ElementParameter {
            form,
            value: value?,
            unit,
            span,
        })
    }

    pub(super) fn section_value(&mut self, pair: Pair<'_, Rule>) -> Option<SectionValue> {
        let mut unknown = false;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::kw_unknown => unknown = true,
                Rule::ident if unknown => return Some(SectionValue::Unknown(self.ident(p))),
                Rule::expr => return Some(SectionValue::Known(self.expr(p))),
                _ => {}
            }
        }
        None
    }

    pub(super) fn step(
        &mut self,
        rule: Rule,
        idents: Vec<Pair<'_, Rule>>,
        exprs: Vec<Pair<'_, Rule>>,
        rest: Vec<Pair<'_, Rule>>,
        span: Span,
    ) -> Option<Step> {
        let mut idents = idents.into_iter();
        let words: Vec<Pair<'_, Rule>> = rest
            .iter()
            .filter(|p| p.as_rule() == Rule::option_word)
            .cloned()
            .collect();
        let kind = match rule {
            Rule::derive_stmt => {
                let mut words = words.into_iter();
                let derivation = self.option(
                    words.next()?,
                    "derivation",
                    &[
                        ("tmatrix", Derivation::TransmissionMatrix),
                        ("state", Derivation::StateSpace),
                        ("causality", Derivation::Causality),
                    ],
                );
                let target = self.ident(idents.next()?);
                let form = match words.next() {
                    Some(w) => Some(self.option(
                        w,
                        "two-port form",
                        &crate::twoport::Form::ALL.map(|f| (f.name(), f)),
                    )?),
                    None => None,
                };
                StepKind::Derive {
                    derivation: derivation?,
                    target,
                    form,
                }
            }
            Rule::synthesize_stmt => {
                let unknown = self.ident(idents.next()?);
                let model = self.ident(idents.next()?);
                let mut exprs = exprs.into_iter();
                let lhs = self.expr(exprs.next()?);
                let rhs = self.expr(exprs.next()?);
                StepKind::Synthesize {
                    unknown,
                    model,
                    lhs,
                    rhs,
                }
            }
            Rule::passivity_stmt => StepKind::CheckPassivity {
                target: self.ident(idents.next()?),
            },
            Rule::expand_stmt => StepKind::Expand {
                target: self.ident(idents.next()?),
            },
            Rule::reduce_stmt => {
                let state = rest.iter().any(|p| p.as_rule() == Rule::kw_state);
                let target = self.ident(idents.next()?);
                let int = rest.iter().find(|p| p.as_rule() == Rule::int)?;
                let order = self.order(int)?;
                let method = match words.into_iter().next() {
                    Some(w) => Some(self.option(w, "reduction method", ReductionMethod::NAMES)?),
                    None => None,
                };
                let options = rest
                    .iter()
                    .filter(|p| p.as_rule() == Rule::named_arg)
                    .map(|p| self.named_arg(p.clone()))
                    .collect();
                StepKind::Reduce {
                    state,
                    target,
                    order,
                    method,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::realize_stmt => {
                let target = self.ident(idents.next()?);
                let mut form = None;
                let mut domain = None;
                let mut options = Vec::new();
                let mut ok = true;
                for option in rest.iter().filter(|p| p.as_rule() == Rule::realize_option) {
                    for p in option.clone().into_inner() {
                        match p.as_rule() {
                            Rule::option_word => {
                                form = self.option(p, "network form", RealizationMethod::NAMES);
                                ok &= form.is_some();
                            }
                            Rule::domain_clause => {
                                domain = self.domain(p);
                                ok &= domain.is_some();
                            }
                            Rule::named_arg => options.push(self.named_arg(p)),
                            _ => {}
                        }
                    }
                }
                if !ok {
                    return None;
                }
                StepKind::Realize {
                    target,
                    form,
                    domain,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::realize_two_port_stmt => {
                let target = self.ident(idents.next()?);
                let mut domain = None;
                let mut options = Vec::new();
                let mut ok = true;
                for option in rest.iter().filter(|p| p.as_rule() == Rule::two_port_option) {
                    for p in option.clone().into_inner() {
                        match p.as_rule() {
                            Rule::domain_clause => {
                                domain = self.domain(p);
                                ok &= domain.is_some();
                            }
                            Rule::named_arg => options.push(self.named_arg(p)),
                            _ => {}
                        }
                    }
                }
                if !ok {
                    return None;
                }
                StepKind::RealizeTwoPort {
                    target,
                    domain,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::plot_stmt => {
                let kind = self.option(
                    words.into_iter().next()?,
                    "plot",
                    &[
                        ("bode", PlotKind::Bode),
                        ("nyquist", PlotKind::Nyquist),
                        ("step", PlotKind::Step),
                        ("poles", PlotKind::PoleZero),
                        ("bondgraph", PlotKind::BondGraph),
                    ],
                )?;
                let mut options = Vec::new();
                for clause in rest.iter().filter(|p| p.as_rule() == Rule::plot_clause) {
                    let mut parts = clause.clone().into_inner();
                    let (Some(word), Some(number)) = (parts.next(), parts.next()) else {
                        continue;
                    };
                    options.push(PlotClause {
                        word: Ident {
                            name: word.as_str().to_string(),
                            span: self.span(&word),
                        },
                        value: number.as_str().to_string(),
                        value_span: self.span(&number),
                    });
                }
                StepKind::Plot {
                    kind,
                    targets: idents.map(|p| self.ident(p)).collect(),
                    options,
                }
            }
            Rule::compare_stmt => {
                let target = self.ident(idents.next()?);
                let path = rest.iter().find(|p| p.as_rule() == Rule::dotted)?;
                StepKind::Compare {
                    target,
                    reference: build_path(path.clone(), self.offset),
                }
            }
            Rule::fit_stmt => {
                let name = self.ident(idents.next()?);
                let string = find(&rest, Rule::string)?;
                let text = string.as_str();
                let file = DataFile {
                    path: text[1..text.len() - 1].to_string(),
                    span: self.span(&string),
                };
                let mut options = Vec::new();
                for option in rest.iter().filter(|p| p.as_rule() == Rule::fit_option) {
                    let option_span = self.span(option);
                    let mut parts = option.clone().into_inner();
                    let keyword = parts.next()?;
                    let kind = match keyword.as_rule() {
                        Rule::kw_order => FitOptionKind::Order(self.order(&parts.next()?)?),
                        Rule::kw_tol => FitOptionKind::Tolerance(parts.next()?.as_str().into()),
                        _ => FitOptionKind::Passive,
                    };
                    options.push(FitOption {
                        kind,
                        span: option_span,
                    });
                }
                StepKind::Fit {
                    name,
                    file,
                    options,
                    result: idents.next().map(|p| self.ident(p)),
                }
            }
            Rule::simulate_stmt => {
                let scenario = rest.iter().find(|p| p.as_rule() == Rule::scenario)?;
                StepKind::Simulate {
                    scenario: Ident {
                        name: scenario.as_str().into(),
                        span: self.span(scenario),
                    },
                }
            }
            _ => return None,
        };
        Some(Step { kind, span })
    }
}

/// The first pair of rule `r` in `rest`.
pub(super) fn find<'i>(rest: &[Pair<'i, Rule>], r: Rule) -> Option<Pair<'i, Rule>> {
    rest.iter().find(|p| p.as_rule() == r).cloned()
}
