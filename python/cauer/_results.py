"""The result objects: thin wrappers of the extension's typed results.

Each result keeps the Rust object it wraps and a cache of what it rendered; ``to_dict()`` is
``json.loads`` of the library's serde JSON (the CLI's ``--json`` document). A result pickles as
that rendered state (its dict and texts), so a result made in a worker process arrives whole in
the parent without the extension recomputing anything.
"""

from . import _cauer
from ._function import RationalFunction, _fractions


class _Json:
    """`json.loads`/`json.dumps`, imported on first use (`json.decoder` imports `re`)."""

    @staticmethod
    def loads(text):
        import json as j

        return j.loads(text)

    @staticmethod
    def dumps(obj, **kw):
        import json as j

        return j.dumps(obj, **kw)


json = _Json


class _Html:
    """`html.escape`, imported on first use (the `html` module imports `re`)."""

    @staticmethod
    def escape(text):
        import html as h

        return h.escape(text)


html = _Html

__all__ = [
    "Result",
    "PassivityReport",
    "MatrixPassivityReport",
    "PartialFractions",
    "TwoPort",
    "Network",
    "Element",
    "Reduction",
    "FitResult",
    "Figure",
]


class Result:
    """Base of the result objects: a Rust result and the cache of its renderings."""

    # The renderings a pickle carries: name -> method of the Rust object.
    _FIELDS = {"json": "to_json"}

    __slots__ = ("_raw", "_state")

    def __init__(self, raw, state=None):
        self._raw = raw
        self._state = dict(state or {})

    def _get(self, name):
        if name not in self._state:
            if self._raw is None:
                raise AttributeError(f"{type(self).__name__} restored from a pickle has no {name}")
            self._state[name] = getattr(self._raw, self._FIELDS[name])()
        return self._state[name]

    def to_dict(self):
        """The library's result as the CLI's JSON document (a fresh dict each call)."""
        return json.loads(self._get("json"))

    def to_json(self):
        """The same document as JSON text."""
        return self._get("json")

    @classmethod
    def _restore(cls, state):
        return cls(None, state)

    def __reduce__(self):
        for name in self._FIELDS:
            self._get(name)
        return (type(self)._restore, (self._state,))

    def _repr_html_(self):
        return f"<pre>{html.escape(self._text())}</pre>"

    def _text(self):
        if "text" in self._FIELDS:
            return self._get("text")
        return json.dumps(self.to_dict(), indent=2)


def _fraction(text):
    return _fractions()(text) if text is not None else None


class PassivityReport(Result):
    """The exact positive-real test of a one-port: truthy when positive real.

    ``reasons`` says why not (each with its witness frequency or pole), ``certificate`` is the
    real-part certificate (the Sturm-sequence data of ``Re Z(jw) = P(w^2)/|D(jw)|^2``), and
    ``to_dict()`` is ``cauer passivity --json``.
    """

    _FIELDS = {"json": "to_json", "text": "to_text", "positive_real": None}
    __slots__ = ()

    def _get(self, name):
        if name == "positive_real" and name not in self._state:
            self._state[name] = self._raw.positive_real
            return self._state[name]
        return Result._get(self, name)

    @property
    def positive_real(self):
        return self._get("positive_real")

    def __bool__(self):
        return self.positive_real

    @property
    def lossless(self):
        return self.to_dict()["lossless"]

    @property
    def reasons(self):
        """The reasons (dicts with their witnesses) it is not positive real."""
        return self.to_dict()["reasons"]

    @property
    def certificate(self):
        """The real-part certificate (with the Routh data of the denominator)."""
        d = self.to_dict()
        return {"real_part": d.get("real_part"), "denominator_routh": d.get("denominator_routh")}

    def to_text(self):
        """The text of ``cauer passivity``."""
        return self._get("text")

    def __repr__(self):
        verdict = "positive real" if self.positive_real else "NOT positive real"
        return f"<PassivityReport: {verdict}>"

    def _repr_html_(self):
        color = "#1a7f37" if self.positive_real else "#cf222e"
        verdict = "positive real" if self.positive_real else "NOT positive real"
        return (
            f"<div><b style='color:{color}'>{verdict}</b>"
            f"<pre>{html.escape(self.to_text())}</pre></div>"
        )


class MatrixPassivityReport(Result):
    """The positive-real test of a 2x2 impedance matrix: truthy when positive real."""

    _FIELDS = {"json": "to_json"}
    __slots__ = ()

    @property
    def positive_real(self):
        return self.to_dict()["positive_real"]

    def __bool__(self):
        return self.positive_real

    @property
    def reasons(self):
        return self.to_dict()["reasons"]

    def __repr__(self):
        return f"<MatrixPassivityReport: {'positive real' if self.positive_real else 'NOT positive real'}>"


class PartialFractions(Result):
    """The exact partial fractions with each term's verdict and the passive/active split."""

    _FIELDS = {"json": "to_json", "text": "to_text"}
    __slots__ = ()

    @property
    def terms(self):
        return self.to_dict()["terms"]

    def passive(self):
        """The sum of the positive-real terms."""
        return RationalFunction._wrap(self._raw.passive())

    def active(self):
        """The rest."""
        return RationalFunction._wrap(self._raw.active())

    def to_text(self):
        return self._get("text")

    def __repr__(self):
        return f"<PartialFractions: {len(self.terms)} terms>"


class TwoPort(Result):
    """A two-port matrix with exact entries in one canonical form (``abcd``, ``z``, ...)."""

    _FIELDS = {"json": "to_json"}
    __slots__ = ()

    @property
    def form(self):
        return self.to_dict()["form"]

    def __getitem__(self, ij):
        if isinstance(ij, str):
            names = self._raw.names()
            ij = divmod(names.index(ij), 2)
        i, j = ij
        return RationalFunction._wrap(self._raw.entry(i, j))

    def entries(self):
        """``[[e11, e12], [e21, e22]]`` as RationalFunctions."""
        return [[self[i, j] for j in range(2)] for i in range(2)]

    def to_form(self, form):
        """The matrix in another form (an error when it does not exist)."""
        return TwoPort(self._raw.to_form(form))

    @property
    def reciprocal(self):
        return self.to_dict()["reciprocal"]

    @property
    def symmetric(self):
        return self.to_dict()["symmetric"]

    def at_jw(self, w):
        """The matrix at ``s = jw`` as a 2x2 list of complex numbers."""
        return self._raw.at_jw(float(w))

    def passivity(self):
        """The positive-real test of the impedance form of this two-port."""
        from ._api import passivity

        return passivity(self)

    def __repr__(self):
        return f"<TwoPort {self.form}: {self.to_dict()['entries']!r}>"

    def _repr_latex_(self):
        e = self.entries()
        rows = r" \\ ".join(" & ".join(x.latex() for x in row) for row in e)
        return rf"$$\begin{{pmatrix}} {rows} \end{{pmatrix}}$$"


class Element:
    """One element of a network: ``kind``, exact ``value`` (a Fraction, or None when the value
    is irrational), ``float``, ``unit``, ``nodes``, ``name``, ``exactness``."""

    __slots__ = ("name", "kind", "value", "float", "unit", "nodes", "exactness", "data")

    def __init__(self, d):
        self.name = d["name"]
        self.kind = d["kind"]
        self.value = _fraction(d.get("exact"))
        self.float = d["value"]
        self.unit = d["unit"]
        self.nodes = tuple(d["nodes"]) if d.get("nodes") else None
        self.exactness = d["exactness"]
        self.data = d

    def __repr__(self):
        v = self.value if self.value is not None else self.float
        return f"<Element {self.name}: {self.kind} = {v} {self.unit} {self.nodes}>"


class Network(Result):
    """A realized network, verified by the library: its elements and its renderings."""

    _FIELDS = {
        "json": "to_json",
        "spice": "to_spice",
        "svg": "to_svg",
        "tikz": "to_tikz",
        "text": "to_text",
        "dot": "to_dot",
    }
    __slots__ = ()

    @property
    def elements(self):
        return [Element(e) for e in self.to_dict()["elements"]]

    @property
    def method(self):
        return self.to_dict()["method"]

    @property
    def verified(self):
        """Whether the recomputed impedance matched the function (exactly or within tolerance)."""
        return self.to_dict()["verified"]

    @property
    def verification(self):
        """How the network was checked: verified, exact, error, error_measure, tolerance."""
        d = self.to_dict()
        return {k: d[k] for k in ("verified", "exact", "error", "error_measure", "tolerance")}

    @property
    def function(self):
        """The realized function, exactly."""
        f = self.to_dict()["function"]
        return RationalFunction._from_strings(f["num_exact"], f["den_exact"])

    def to_spice(self):
        return self._get("spice")

    def to_svg(self):
        return self._get("svg")

    def to_tikz(self):
        return self._get("tikz")

    def to_text(self):
        return self._get("text")

    def to_dot(self):
        return self._get("dot")

    def __repr__(self):
        d = self.to_dict()
        return f"<Network {d['name']}: {d['method']}, {len(d['elements'])} elements, {d.get('domain')}>"

    def __len__(self):
        return len(self.to_dict()["elements"])

    def _repr_svg_(self):
        return self.to_svg()


class Reduction(Result):
    """A reduced model: ``A, B, C, D`` (numpy), ``hsv``, ``order``, ``error_bound``, the measured
    ``hinf_error`` (None with ``measure=False``) and the passivity verdict ``positive_real``."""

    _FIELDS = {"json": "to_json"}
    __slots__ = ()

    def _attr(self, name):
        if self._raw is not None:
            return getattr(self._raw, name)
        import numpy as np

        d = self.to_dict()
        if name in "ABCD":
            return np.array(d[name], dtype=float).reshape(len(d[name]), -1)
        if name == "hsv":
            return np.array(d["hsv"])
        if name == "hinf_error":
            return d["hinf_error"]["value"] if d.get("hinf_error") else None
        if name == "positive_real":
            return d["passivity"]["positive_real"] if d.get("passivity") else None
        return d[name]

    A = property(lambda self: self._attr("A"))
    B = property(lambda self: self._attr("B"))
    C = property(lambda self: self._attr("C"))
    D = property(lambda self: self._attr("D"))
    hsv = property(lambda self: self._attr("hsv"))
    order = property(lambda self: self._attr("order"))
    minimal_order = property(lambda self: self._attr("minimal_order"))
    error_bound = property(lambda self: self._attr("error_bound"))
    hinf_error = property(lambda self: self._attr("hinf_error"))
    positive_real = property(lambda self: self._attr("positive_real"))
    method = property(lambda self: self._attr("method"))

    def function(self):
        """The reduced transfer function (SISO), exactly the rationals of its floats."""
        d = self.to_dict()
        if "num" in d:
            return RationalFunction(d["num"], d["den"])
        import numpy as np

        if self.B.shape[1] != 1 or self.C.shape[0] != 1:
            raise _cauer.CauerError("function() of a MIMO model: take an entry")
        a, b, c, dd = self.A, self.B, self.C, self.D
        n = a.shape[0]
        den = np.poly(a) if n else np.array([1.0])
        # G(s) = C (sI - A)^{-1} B + D = (det(sI - A - B C) - det(sI - A)) + D det(sI - A).
        num = (np.poly(a - b @ c) if n else np.array([1.0])) - den + dd[0, 0] * den
        return RationalFunction(np.trim_zeros(num, "f") if np.any(num) else [0.0], den)

    def to_control(self):
        """A python-control ``StateSpace``; needs python-control."""
        import control

        return control.ss(self.A, self.B, self.C, self.D)

    def __repr__(self):
        e = self.hinf_error
        e = "not measured" if e is None else f"{e:.6g}"
        return f"<Reduction {self.method}: order {self.order}, bound {self.error_bound:.6g}, measured {e}>"

    def _repr_html_(self):
        hsv = ", ".join(f"{x:.4g}" for x in self.hsv[:12])
        return (
            f"<div><b>{html.escape(repr(self))}</b><br>Hankel singular values: [{hsv}"
            f"{', ...' if len(self.hsv) > 12 else ''}]<br>positive real: {self.positive_real}</div>"
        )


class FitResult(Result):
    """A vector fit: ``order``, ``rms_error``, ``max_error``, ``passive``, ``function()``,
    ``network`` (with ``realize=``) and ``to_dict()`` (``cauer fit --json``)."""

    _FIELDS = {"json": "to_json", "text": "to_text", "svg": "to_svg"}
    __slots__ = ()

    order = property(lambda self: self.to_dict()["order"])
    rms_error = property(lambda self: self.to_dict()["rms_error"])
    max_error = property(lambda self: self.to_dict()["max_error"])
    passive = property(lambda self: self.to_dict()["passivity"]["positive_real"])

    def function(self):
        """The one-port's model as an exact function (the rationals of its floats)."""
        f = self.to_dict().get("function")
        if f is None:
            return None
        return RationalFunction(f["num"], f["den"])

    @property
    def network(self):
        if "network" not in self.to_dict():
            return None
        if self._raw is not None:
            return Network(self._raw.network())
        return Network(None, {"json": json.dumps(self.to_dict()["network"])})

    def to_text(self):
        return self._get("text")

    def to_svg(self):
        return self._get("svg")

    def _repr_svg_(self):
        return self.to_svg()

    def __repr__(self):
        return f"<FitResult: {self.order} poles, rms error {self.rms_error:.3g}, passive {self.passive}>"


class Figure:
    """An SVG file of a run (a plot, a schematic, a bond graph), displayed inline by Jupyter."""

    __slots__ = ("name", "svg")

    def __init__(self, name, svg):
        self.name = name
        self.svg = svg

    def _repr_svg_(self):
        return self.svg

    def __repr__(self):
        return f"<Figure {self.name}>"
