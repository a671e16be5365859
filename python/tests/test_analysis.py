"""Passivity, partial fractions, two-ports and realization, against the CLI's documents."""

from fractions import Fraction
import pickle

import pytest

import cauer
from cauer import RationalFunction as RF


def test_passivity_is_truthy_with_certificate(cli):
    text = "(s^2+2*s+1)/(s^2+s+1)"
    r = cauer.passivity(text)
    assert r and r.positive_real and not r.reasons
    assert r.certificate["real_part"] is not None
    assert r.to_dict() == cli("passivity", text)
    assert "positive real" in r.to_text()
    assert "positive real" in r._repr_html_()


def test_not_positive_real_has_witnesses(cli):
    text = "(s^2 + 1)/(s^2 + s + 4)"
    r = cauer.passivity(text)
    assert not r
    assert r.reasons and r.reasons[0]
    assert r.to_dict() == cli("passivity", text)
    again = pickle.loads(pickle.dumps(r))
    assert not again and again.to_dict() == r.to_dict() and again.to_text() == r.to_text()


def test_matrix_passivity(cli):
    m = cauer.passivity([["3", "2"], ["2", "3"]])
    assert m and m.to_dict() == cli("passivity", "--matrix", "3", "2", "2", "3")
    assert not cauer.passivity([["1", "2"], ["2", "1"]])
    # The matrix of a two-port chain, in its impedance form.
    t = cauer.twoport("series(1)", "shunt(1)")
    assert cauer.passivity(t)


def test_pfe(cli):
    text = "(s^4+1)/((s+1)^2*(s^2+s+1)*s)"
    p = cauer.pfe(text)
    assert p.to_dict() == cli("pfe", text)
    assert p.passive() + p.active() == RF(text)
    assert cauer.expand is cauer.pfe


def test_twoport_every_form(cli):
    secs = ["series(2*s)", "shunt(1/(3*s))"]
    for form in ("abcd", "z", "y", "h", "g"):
        t = cauer.twoport(*secs, form=form)
        assert t.to_dict() == cli("twoport", *secs, "--form", form)
    t = cauer.twoport(("series", "2*s"), ("shunt", RF("1/(3*s)")))
    assert t["A"] == RF("5/3")  # 1 + Z Y = 1 + (2 s) / (3 s)
    assert t[0, 1] == RF("2*s")
    assert t.reciprocal
    assert t.to_form("z")["z11"] == t.to_form("z")[0, 0]
    assert r"\begin{pmatrix}" in t._repr_latex_()
    with pytest.raises(cauer.CauerError):
        cauer.twoport("series(1)", form="abcd").to_form("z")
    with pytest.raises(cauer.CauerError):
        cauer.twoport("transformer(s)")


def test_realize_elements_are_exact(cli):
    text = "(2*s^3 + 2*s^2 + 2*s + 1)/(2*s^2 + 2*s + 1)"
    n = cauer.realize(text, form="cauer1")
    assert n.to_dict() == cli("realize", text, "--form", "cauer1")
    kinds = [e.kind for e in n.elements]
    assert sorted(kinds) == ["C", "L", "L", "R"]
    values = {e.name: e.value for e in n.elements}
    assert values == {"L1": 1, "C1": 2, "L2": 1, "R1": 1}
    assert all(isinstance(e.value, Fraction) for e in n.elements)
    e = n.elements[0]
    assert e.float == float(e.value) and e.unit and len(e.nodes) == 2
    assert n.to_spice().lstrip().startswith(("*", ".subckt", ".SUBCKT"))
    assert n.to_svg().lstrip().startswith("<svg") or "<svg" in n.to_svg()
    assert "circuitikz" in n.to_tikz()
    assert n._repr_svg_() == n.to_svg()
    assert n.function == RF(text)
    assert n.verified and n.verification["exact"]


def test_realize_domains(cli):
    z = "(s^2 + 3*s + 2)/(s^2 + 2*s)"
    for args in (
        dict(domain="translational", form="foster1"),
        dict(domain="rotational", form="cauer2"),
        dict(domain="electrical", kt="0.5", form="foster2"),
        dict(domain="electrical", analogy="force_current", form="foster1"),
    ):
        n = cauer.realize(z, **args)
        flags = []
        for k, v in args.items():
            flags += [f"--{k}", str(v)]
        assert n.to_dict() == cli("realize", z, *flags), args
    n = cauer.realize(z, domain="electrical", kt=Fraction(1, 2), form="foster2")
    assert n.to_dict() == cli("realize", z, "--kt", "0.5", "--form", "foster2")


def test_realize_refuses_non_positive_real():
    with pytest.raises(cauer.NotPositiveReal) as e:
        cauer.realize("(s^2 + 1)/(s^2 + s + 4)")
    assert e.value.reasons
    with pytest.raises(cauer.RealizationError):
        cauer.realize("(s^2+s+1)/(s^2+s+4)", form="foster1")
    with pytest.raises(cauer.CauerError):
        cauer.realize("1/(s+1)", domain="acoustic")
    with pytest.raises(cauer.CauerError):
        cauer.realize("1/(s+1)", form="nonsense")


def test_network_pickles_whole():
    n = cauer.realize("(s^2+1)/(s*(s^2+2))", form="foster1")
    m = pickle.loads(pickle.dumps(n))
    assert m.to_dict() == n.to_dict()
    assert m.to_spice() == n.to_spice() and m.to_svg() == n.to_svg()
    assert [e.value for e in m.elements] == [e.value for e in n.elements]
