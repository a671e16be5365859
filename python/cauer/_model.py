"""Models in the ``.bg`` language: check, load, run, and the run's report."""

import os

from . import _cauer
from ._function import RationalFunction
from ._results import Figure, Network, Result, html, json

__all__ = ["Model", "RunReport", "CheckReport", "Diagnostic", "TMatrix", "check"]


class Diagnostic:
    """One diagnostic: ``severity``, ``code``, ``message``, ``line``, ``column`` (1-based),
    ``hint``, ``rendered`` (the compiler-style snippet)."""

    __slots__ = ("severity", "code", "message", "line", "column", "hint", "rendered")

    def __init__(self, d):
        for k in self.__slots__:
            setattr(self, k, d.get(k))

    def to_dict(self):
        return {k: getattr(self, k) for k in self.__slots__}

    def __repr__(self):
        return f"<Diagnostic {self.severity} {self.code} at {self.line}:{self.column}: {self.message}>"

    def __str__(self):
        return self.rendered

    def _repr_html_(self):
        color = "#cf222e" if self.severity == "error" else "#9a6700"
        return (
            f"<div><b style='color:{color}'>{self.severity} {html.escape(self.code)}</b> "
            f"line {self.line}, column {self.column}: {html.escape(self.message)}"
            + (f"<br><i>hint: {html.escape(self.hint)}</i>" if self.hint else "")
            + "</div>"
        )


class CheckReport:
    """The result of ``cauer check --json``: every diagnostic, located, with counts."""

    __slots__ = ("_d",)

    def __init__(self, d):
        self._d = d

    def to_dict(self):
        return json.loads(json.dumps(self._d))

    @property
    def diagnostics(self):
        return [Diagnostic(d) for d in self._d["diagnostics"]]

    @property
    def errors(self):
        return self._d["errors"]

    @property
    def warnings(self):
        return self._d["warnings"]

    def __bool__(self):
        """True when the model has no error."""
        return self._d["errors"] == 0

    def __repr__(self):
        return f"<CheckReport {self._d['file']}: {self.errors} error(s), {self.warnings} warning(s)>"

    def _repr_html_(self):
        head = f"<b>{html.escape(self._d['file'])}</b>: {self.errors} error(s), {self.warnings} warning(s)"
        return "<div>" + head + "".join(d._repr_html_() for d in self.diagnostics) + "</div>"


def check(source, file="<text>"):
    """Checks a model's text without running it (``cauer check --json``)."""
    return CheckReport(json.loads(_cauer.check_text(file, source)))


class Model:
    """A checked and elaborated model. ``Model.load(path)`` reads a file (its ``fit`` steps
    read data files relative to it), ``Model.from_text(text)`` takes the source; both raise
    :class:`ParseError` (with ``diagnostics``, ``line``, ``column``, ``hint``) on errors."""

    __slots__ = ("_m", "_dir")

    def __init__(self, raw, directory):
        self._m = raw
        self._dir = directory

    @classmethod
    def load(cls, path):
        path = os.fspath(path)
        with open(path, encoding="utf-8") as f:
            source = f.read()
        return cls.from_text(source, file=path, directory=os.path.dirname(path) or ".")

    @classmethod
    def from_text(cls, text, file="<text>", directory=None):
        return cls(_cauer.load_text(file, text, directory), directory)

    @property
    def file(self):
        return self._m.file

    @property
    def source(self):
        return self._m.source

    def check(self):
        """The diagnostics (warnings only: a loaded model has no error)."""
        return check(self._m.source, self._m.file)

    @property
    def warnings(self):
        return [Diagnostic(d) for d in json.loads(self._m.warnings_json())]

    def tmatrix(self, chain=None, graph=None, form="abcd", at=None):
        """The two-port matrix of a chain or bond graph (``cauer tmatrix --json``); the
        model's first two-port when neither is named."""
        return TMatrix(json.loads(self._m.tmatrix(chain, graph, form, at)))

    def run(self, figures=False):
        """Runs every step; a step that fails does not stop the others (see ``failures``)."""
        return RunReport(self._m.run(bool(figures)), (self.source, self.file, self._dir, bool(figures)))

    def __reduce__(self):
        return (_load_again, (self.source, self.file, self._dir))

    def __repr__(self):
        return f"<Model {self.file}>"


def _load_again(source, file, directory):
    return Model.from_text(source, file, directory)


def _run_again(source, file, directory, figures):
    return Model.from_text(source, file, directory).run(figures)


class TMatrix:
    """The two-port matrix of a model's chain or bond graph: ``entries`` (text), ``latex``,
    ``form``, ``to_dict()`` (``cauer tmatrix --json``); displayed as LaTeX in Jupyter."""

    __slots__ = ("_d",)

    def __init__(self, d):
        self._d = d

    def to_dict(self):
        return json.loads(json.dumps(self._d))

    @property
    def form(self):
        return self._d["form"]

    @property
    def entries(self):
        return self._d["entries"]

    def functions(self):
        """The entries as RationalFunctions (a numeric model: functions of ``s`` alone)."""
        return [[RationalFunction(e) for e in row] for row in self._d["entries"]]

    def _repr_latex_(self):
        rows = r" \\ ".join(" & ".join(row) for row in self._d["latex"])
        return rf"$$\begin{{pmatrix}} {rows} \end{{pmatrix}}$$"

    def __repr__(self):
        return f"<TMatrix {self._d['target']} ({self.form}): {self.entries}>"


class RunReport(Result):
    """The report of a run: ``steps`` (dicts), ``succeeded``, ``failures``, the named results
    (``report["Za"]`` is a function or a network), ``to_dict()`` (``cauer run --json``),
    ``to_text()``, ``to_html()``, ``figures`` (with ``figures=True``)."""

    _FIELDS = {"json": "to_json", "text": "to_text", "markdown": "to_markdown", "html": "to_html"}
    __slots__ = ("_args",)

    def __init__(self, raw, args=None, state=None):
        Result.__init__(self, raw, state)
        self._args = args

    def __reduce__(self):
        # The run is deterministic: a pickle carries the model, and the report is made again.
        return (_run_again, self._args)

    @property
    def succeeded(self):
        return self._raw.succeeded()

    @property
    def steps(self):
        return self.to_dict()["steps"]

    @property
    def failures(self):
        return [s for s in self.steps if s["status"] != "done"]

    @property
    def comparisons(self):
        return self.to_dict()["comparisons"]

    def names(self):
        """The names the steps bound, in order."""
        return [n for _, n in self._raw.result_names()]

    def function(self, name):
        f = self._raw.function(name)
        return RationalFunction._wrap(f) if f is not None else None

    def network(self, name):
        n = self._raw.network(name)
        return Network(n) if n is not None else None

    def networks(self):
        return {n: self.network(n) for n in self._raw.network_names()}

    def result(self, name):
        """The step result (a dict of ``to_dict()``) bound to ``name``."""
        steps = self.steps
        for k, n in self._raw.result_names():
            if n == name:
                return steps[k]["result"]
        raise KeyError(name)

    def __getitem__(self, name):
        n = self._raw.network(name)
        if n is not None:
            return Network(n)
        f = self._raw.function(name)
        if f is not None:
            return RationalFunction._wrap(f)
        return self.result(name)

    def __contains__(self, name):
        try:
            self[name]
            return True
        except KeyError:
            return False

    @property
    def figures(self):
        return [Figure(n, t) for n, t in self._raw.files() if n.endswith(".svg")]

    def files(self):
        """The files of a run with ``figures=True``: ``{name: text}``."""
        return dict(self._raw.files())

    def to_text(self):
        return self._get("text")

    def to_markdown(self):
        return self._get("markdown")

    def to_html(self):
        return self._get("html")

    def _repr_html_(self):
        rows = []
        for s in self.steps:
            status = s["status"]
            color = {"done": "#1a7f37", "failed": "#cf222e"}.get(status, "#9a6700")
            what = s.get("summary") or (s.get("diagnostic") or {}).get("message") or s.get("reason", "")
            rows.append(
                f"<tr><td>{s['step']}</td><td><code>{html.escape(s['statement'])}</code></td>"
                f"<td style='color:{color}'>{status}</td><td>{html.escape(what)}</td></tr>"
            )
        return (
            f"<div><b>{html.escape(self.to_dict()['model'])}</b><table>"
            "<tr><th>#</th><th>statement</th><th>status</th><th>result</th></tr>"
            + "".join(rows)
            + "</table></div>"
        )

    def __repr__(self):
        n = len(self.steps)
        return f"<RunReport: {n - len(self.failures)} of {n} steps ran>"
