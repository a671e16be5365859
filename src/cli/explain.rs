//! `cauer explain [CODE] [--json]`: the long explanation of a diagnostic code, or the list of
//! every code with its title.
//!
//! The explanations are the library's table, [`cauer::lang::explain::CODES`]; this command
//! looks a code up ([`cauer::lang::explain::lookup`], case-insensitive, with the codes a near
//! miss may have meant) and prints it.

use super::common::{print_json, print_text};
use cauer::lang::explain::{self, CODES};

/// `cauer explain`.
#[derive(clap::Args, Debug, Clone)]
#[command(after_help = "\
Examples:
  cauer explain E020     what an unknown name is, an example, and the fix
  cauer explain e20      codes are case-insensitive; a near miss gets a suggestion
  cauer explain          every code with its kind and title
  cauer explain --json   the same as one JSON array")]
pub struct ExplainArgs {
    /// The code of a diagnostic, as printed in `error[E020]` (case-insensitive). Without it,
    /// every code is listed.
    pub code: Option<String>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `cauer explain`.
pub fn run(args: &ExplainArgs) -> anyhow::Result<()> {
    let Some(code) = &args.code else {
        if args.json {
            return print_json(&serde_json::to_value(CODES)?);
        }
        let mut out = String::new();
        for d in CODES {
            out.push_str(&format!("{}  {:<20} {}\n", d.code, d.kind(), d.title));
        }
        out.push_str(&format!(
            "{} codes; `cauer explain CODE` explains one\n",
            CODES.len()
        ));
        return print_text(&out);
    };
    let doc = explain::lookup(code)?;
    if args.json {
        print_json(&serde_json::to_value(doc)?)
    } else {
        print_text(&doc.render())
    }
}
