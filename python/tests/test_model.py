"""Models through `cauer.Model`: the flagship and every example give the CLI's numbers."""

import pathlib
import pickle

import pytest

import cauer

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted(str(p.relative_to(ROOT)) for p in ROOT.glob("examples/**/*.bg"))


def test_flagship_equals_cli(cli, in_root):
    model = cauer.Model.load("examples/submarine_actuator.bg")
    report = model.run()
    assert report.succeeded
    assert report.to_dict() == cli("run", "examples/submarine_actuator.bg")
    za = report["Za"]
    assert isinstance(za, cauer.RationalFunction) and za.degree[1] == 4
    assert cauer.passivity(za)
    zmech = report.network("Zmech")
    assert zmech is not None and len(zmech) > 0
    assert "Zmech" in report.names()
    # Each network object renders the document its step returned.
    for name, net in report.networks().items():
        step = report.result(name)
        assert {k: step[k] for k in net.to_dict()} == net.to_dict(), name
    assert report.comparisons
    assert "<table>" in report._repr_html_()


@pytest.mark.parametrize("path", EXAMPLES)
def test_every_example_equals_cli(cli, in_root, path):
    report = cauer.Model.load(path).run()
    assert report.to_dict() == cli("run", path)


def test_figures_and_renderings(in_root):
    report = cauer.Model.load("examples/suspension_strut.bg").run(figures=True)
    figs = report.figures
    assert figs and all(f._repr_svg_().lstrip().startswith(("<svg", "<?xml")) for f in figs)
    assert report.to_text() and report.to_markdown() and "<html" in report.to_html().lower()


def test_from_text_and_check():
    source = "cauer 1\nchain ladder {\n  series 2*s\n  shunt unknown Y\n}\n" \
             "synthesize Y in ladder such that effort(port1)/flow(port1) = (2*s^2 + 2)/s\n" \
             "realize Y form foster1 domain electrical as N\n"
    m = cauer.Model.from_text(source, file="ladder.bg")
    assert cauer.check(source, "ladder.bg")
    r = m.run()
    assert r.succeeded and len(r.network("N")) == 1
    assert r["Y"] == cauer.RationalFunction("s/2") or r["Y"].degree == (1, 0)


def test_model_errors_are_located():
    bad = "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R damper = 10\n" \
          "  bond F -> v\n  bond v -> dampr\n}\n"
    c = cauer.check(bad, "bad.bg")
    assert not c and c.errors >= 1
    d = next(d for d in c.diagnostics if d.code == "E040")
    assert d.line == 7 and d.column == 13 and d.hint
    assert "E040" in c._repr_html_()
    with pytest.raises(cauer.ParseError) as e:
        cauer.Model.from_text(bad, file="bad.bg")
    first = e.value.diagnostics[0]
    assert (e.value.line, e.value.column, e.value.code) == (first["line"], first["column"], first["code"])
    assert any(d["code"] == "E040" for d in e.value.diagnostics)
    assert f"bad.bg:{first['line']}" in str(e.value)


def test_a_failed_step_is_reported_not_raised():
    source = "cauer 1\nparam Z = (s^2 + 1)/(s^2 + s + 4)\ncheck passivity Z\n" \
             "realize Z form foster1 domain electrical as N\n"
    r = cauer.Model.from_text(source).run()
    assert not r.succeeded and r.failures


def test_report_and_model_pickle(in_root):
    m = cauer.Model.load("examples/suspension_strut.bg")
    r = m.run()
    m2 = pickle.loads(pickle.dumps(m))
    r2 = pickle.loads(pickle.dumps(r))
    assert r2.to_dict() == r.to_dict() and m2.file == m.file


def test_tmatrix_equals_cli(cli, in_root):
    m = cauer.Model.load("examples/submarine_actuator.bg")
    t = m.tmatrix()
    assert t.to_dict() == cli("tmatrix", "examples/submarine_actuator.bg")
    for form in ("abcd", "z"):
        t = m.tmatrix(chain="plant_chain", form=form)
        assert t.to_dict() == cli("tmatrix", "examples/submarine_actuator.bg",
                                  "--chain", "plant_chain", "--form", form)
    assert t._repr_latex_().startswith("$$")
    # The chain holds the unknown Ya: it has no value at a frequency (the CLI refuses it too).
    with pytest.raises(cauer.ModelError) as e:
        m.tmatrix(chain="plant_chain", at=1.0)
    assert "Ya" in str(e.value)
    ladder = cauer.Model.from_text("cauer 1\nchain c {\n  series 2*s\n  shunt 1/(3*s)\n}\n")
    t = ladder.tmatrix(at=1.0)
    assert t.to_dict()["at"][0]["w"] == 1.0
    assert t.functions()[0][0] == cauer.RationalFunction("5/3")
    with pytest.raises(cauer.ModelError):
        m.tmatrix(chain="nope")


@pytest.mark.parametrize("path", EXAMPLES)
def test_check_equals_cli(cli, in_root, path):
    text = (ROOT / path).read_text()
    assert cauer.check(text, path).to_dict() == cli("check", path)
