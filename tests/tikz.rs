//! The TikZ documents compile: the flagship's networks (circuitikz, with the mechanical bipoles
//! and the motor gyrator) and a bond graph. Skips with a visible message when `pdflatex` is not
//! installed (Debian: `apt-get install texlive-latex-extra texlive-pictures`).

use cauer::domain::{Domain, ElectricalMapping, Frame};
use cauer::emit::Format as FormatArg;
use cauer::number::rat;
use cauer::realization::Method;
use std::process::Command;

mod common;
use common::{render, zred};

fn pdflatex() -> bool {
    let ok = Command::new("pdflatex")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !ok {
        eprintln!("SKIPPED: pdflatex is not installed");
    }
    ok
}

fn compile(tex: &str, tag: &str) {
    let dir = std::env::temp_dir().join(format!("cauer-tikz-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("doc.tex"), tex).unwrap();
    let out = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "doc.tex"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let pdf = dir.join("doc.pdf");
    let ok = out.status.success() && pdf.exists();
    if let Some(gallery) = std::env::var_os("CAUER_GALLERY") {
        let _ = std::fs::copy(
            &pdf,
            std::path::PathBuf::from(gallery).join(format!("{tag}.pdf")),
        );
    }
    let log = String::from_utf8_lossy(&out.stdout).into_owned();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(ok, "pdflatex failed on {tag}:\n{log}\n{tex}");
}

#[test]
fn network_and_bond_graph_tikz_compile() {
    if !pdflatex() {
        return;
    }
    let z = zred();
    for (domain, tag) in [
        (
            Domain::Electrical {
                mapping: ElectricalMapping::Motor { kt: rat(100) },
            },
            "Zelec",
        ),
        (
            Domain::Translational {
                frame: Frame::Floating,
            },
            "Zmech",
        ),
        (Domain::Rotational, "Zrot"),
    ] {
        let tex = render(&z, Method::Ladder, &domain, FormatArg::Tikz, tag).unwrap();
        assert!(tex.contains("\\begin{circuitikz}"), "{tex}");
        compile(&tex, tag);
    }
    // A bond graph (a ladder of 1- and 0-junctions).
    let source = "cauer 1\nmodel m\nbondgraph g domain translational {\n  Se u\n  1 a ; I m = 2 ; R r = 3\n  0 b ; C c = 1\n  bond u -> a ; bond a -> m ; bond a -> r ; bond a -> b ; bond b -> c\n}\n";
    let loaded = cauer::model::load("m.bg", source).unwrap();
    let g = loaded.elab.graph("g").unwrap();
    let c = cauer::bondgraph::causality::assign_causality(g);
    let tex = cauer::emit::bond_graph::tikz(&cauer::emit::bond_graph::layout(g, &c));
    compile(&tex, "bondgraph");
}
