//! The `named options` statement.

use crate::lang::ast::Argument;
use crate::lang::builtins::{self, StepOptionId};
use crate::number::Rational;
use crate::symbolic::eval_expr;

use crate::model::context::{Fail, Run};

/// The value of a step's named option: a number, or one of the option's words.
pub(super) enum OptionValue {
    Number(Rational),
    Word(String),
}

/// Reads the named options of a step against its table ([`builtins::REALIZE_OPTIONS`],
/// [`builtins::REDUCE_OPTIONS`]), with the checker's rules: a known name, a word option one of
/// its words, a number option a constant.
pub(super) fn step_options(
    run: &Run<'_>,
    keyword: &str,
    table: &'static [builtins::StepOption],
    options: &[Argument],
) -> Result<Vec<(StepOptionId, OptionValue)>, Fail> {
    let mut out = Vec::with_capacity(options.len());
    for a in options {
        let key = a.name.as_ref().map(|n| n.name.as_str()).unwrap_or("");
        let Some(option) = table.iter().find(|o| o.name == key) else {
            let names: Vec<&str> = table.iter().map(|o| o.name).collect();
            return Err(Fail::checkable(
                a.span,
                format!(
                    "unknown option `{key}`: {keyword} takes {}",
                    names.join(", ")
                ),
            ));
        };
        let value = if option.words.is_empty() {
            let v = eval_expr(&a.value, &run.loaded.elab.env)
                .ok()
                .and_then(|v| v.as_constant())
                .ok_or_else(|| Fail::at(a.span, format!("`{key}` must be a number")))?;
            OptionValue::Number(v)
        } else {
            let word = match &a.value.kind {
                crate::lang::ast::ExprKind::Name(path) => path.dotted(),
                _ => String::new(),
            };
            if !option.words.contains(&word.as_str()) {
                return Err(Fail::checkable(
                    a.value.span,
                    format!("`{key}` is one of {}", option.words.join(", ")),
                ));
            }
            OptionValue::Word(word)
        };
        out.push((option.id, value));
    }
    Ok(out)
}
