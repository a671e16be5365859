//! What the benchmarks share: the 2,000-line model of `benches/check.rs` and `benches/lsp.rs`.

/// A model of about `lines` lines.
pub fn large_model(lines: usize) -> String {
    let n = lines / 5;
    let mut out = String::from("cauer 1\nmodel large \"a large model made like the examples\"\n");
    for k in 0..n {
        out.push_str(&format!("param m{k} = {} kg      # mass {k}\n", k + 1));
        out.push_str(&format!("param c{k} = {} N*s/m   # damper {k}\n", k + 2));
    }
    out.push_str("bondgraph g domain translational {\n  Sf v0\n");
    for k in 0..n / 2 {
        out.push_str(&format!("  1 j{k} ; I i{k} = m{k} ; R r{k} = c{k}\n"));
    }
    out.push_str("  bond v0 -> j0\n");
    for k in 0..n / 2 {
        out.push_str(&format!("  bond j{k} -> i{k} ; bond j{k} -> r{k}\n"));
        if k + 1 < n / 2 {
            out.push_str(&format!("  bond j{k} -> j{}\n", k + 1));
        }
    }
    out.push_str("}\nchain line domain translational {\n");
    for k in 0..n / 2 {
        out.push_str(&format!(
            "  series c{k} + m{k}*s\n  shunt 1/(c{k} + m{k}*s)\n"
        ));
    }
    out.push_str("}\n");
    for k in 0..n / 4 {
        out.push_str(&format!(
            "param Z{k} = c{k} + m{k}*s\ncheck passivity Z{k}\n"
        ));
    }
    out
}
