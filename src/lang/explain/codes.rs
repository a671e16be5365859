//! The table of every diagnostic code: its explanation, an example that produces it and the fix
//! (data only; [`super`] looks codes up and renders them).

use super::CodeDoc;
use crate::lang::diagnostic::Severity::{Error, Warning};

/// Every diagnostic code, in the order of the documentation: the checker's `E` and `W` codes
/// by number, then `P001`, the elaboration's `B` codes and the run-time `R` codes.
pub static CODES: &[CodeDoc] = &[
    CodeDoc {
        code: "E001",
        severity: Error,
        title: "syntax error",
        mistake: "`param b = 2 *`",
        explanation: "\
The text does not follow the grammar of the `.bg` language (`grammar/cauer.pest`): a token is
missing, or one appears where the grammar does not allow it. The message says what the parser
expected and what it found; the hint shows how the statement is written.

The parser reads each statement on its own, so an error in one statement does not hide the
errors of the others: every malformed statement gives its own E001.",
        example: Some("cauer 1\nparam b = 2 *\n"),
        fix: "\
Complete the statement as the hint shows; here the product needs its right operand:

    param b = 2 * 3",
    },
    CodeDoc {
        code: "E002",
        severity: Error,
        title: "expression nests too deeply",
        mistake: "`((((...1))))`, more than 64 levels",
        explanation: "\
An expression nests deeper than 64 levels (`lang::MAX_DEPTH`). A level is a pair of
parentheses, one operator of a chain of `^` (which associates to the right), or one unary minus
of a run of them. The `^` of separate terms (`s^2 + s^3`) do not add up.

The parser is recursive; the limit keeps any input far from the end of the stack, so that a
hostile or generated file gives a located error rather than a crash.",
        example: Some(
            "cauer 1\nparam a = (((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))\n",
        ),
        fix: "\
Write the expression flatter: remove redundant parentheses, or split it into parameters that
name its parts:

    param inner = (1 + s)^2
    param a = inner^2",
    },
    CodeDoc {
        code: "E003",
        severity: Error,
        title: "unterminated string",
        mistake: "`model m \"title`",
        explanation: "\
A `\"` opens a string that has no closing `\"` on the same line. Strings appear only as the
title of a `model` declaration, and they do not span lines.",
        example: Some("cauer 1\nmodel m \"a title without its quote\n"),
        fix: "\
Close the string on the line where it starts:

    model m \"a title with its quote\"",
    },
    CodeDoc {
        code: "E004",
        severity: Error,
        title: "block never closed",
        mistake: "`bondgraph g {` without `}`",
        explanation: "\
A `bondgraph` or `chain` block is opened with `{` and the file ends before the `}` that closes
it. The diagnostic points at the block's header.",
        example: Some("cauer 1\nchain c {\n  series 1 + s\n"),
        fix: "\
Close the block with `}` after its last statement:

    chain c {
      series 1 + s
    }",
    },
    CodeDoc {
        code: "E005",
        severity: Error,
        title: "`}` that closes no block",
        mistake: "a `}` at the top level",
        explanation: "\
A `}` appears where no block is open: after the `}` of the last block, or at the top level of
the file. Often a block was closed twice, or its `{` is missing (then E001 or E008 points at the
header too).",
        example: Some("cauer 1\nparam a = 1\n}\n"),
        fix: "Remove the extra `}`, or add the `{` of the block it was meant to close.",
    },
    CodeDoc {
        code: "E006",
        severity: Error,
        title: "nested block",
        mistake: "a `bondgraph` inside a `bondgraph`",
        explanation: "\
A `{` opens a block inside another block. Blocks do not nest in the `.bg` language: a bond
graph or a chain is declared at the top level, and a chain uses another one by name
(`chain NAME` as a section).",
        example: Some(
            "cauer 1\nchain outer {\n  series 1\n  chain inner {\n    shunt s\n  }\n}\n",
        ),
        fix: "\
Declare the inner block at the top level and refer to it by name:

    chain inner {
      shunt s
    }
    chain outer {
      series 1
      chain inner
    }",
    },
    CodeDoc {
        code: "E007",
        severity: Error,
        title: "unknown statement",
        mistake: "`parm a = 1`",
        explanation: "\
A statement starts with a word that is no statement keyword. The statements are `cauer`,
`model`, `param`, `plant`, `bondgraph`, `chain`, the elements, junctions, `bond` and `port`
inside a bond graph, the sections inside a chain, and the steps (`derive`, `synthesize`,
`check`, `expand`, `reduce`, `realize`, `plot`, `simulate`, `compare`, `fit`). When a keyword is
close to the word, the hint names it.",
        example: Some("cauer 1\nparm a = 1\n"),
        fix: "\
Write the keyword the hint suggests:

    param a = 1",
    },
    CodeDoc {
        code: "E008",
        severity: Error,
        title: "statement in the wrong place",
        mistake: "`bond` outside a bond graph, `R` in a chain",
        explanation: "\
A statement appears where it does not belong: a `bond`, `port`, element or junction outside a
`bondgraph` block, a section (`series`, `shunt`, `tf`, `gy`) outside a `chain` block, or a
top-level statement (`param`, a step) inside a block. The message says where the statement
belongs.",
        example: Some("cauer 1\nbond a -> b\n"),
        fix: "\
Move the statement into the block it belongs to:

    bondgraph g {
      Se a
      R b = 1
      bond a -> b
    }",
    },
    CodeDoc {
        code: "E009",
        severity: Error,
        title: "expression chains too many operators",
        mistake: "`1-1-...-1` of 1001 terms",
        explanation: "\
An expression's syntax tree would be more than 1000 operators deep (`lang::MAX_TREE_DEPTH`).
Long sums and products are built as balanced trees (`a - b + c - d` is `(a - b) + (c - d)`), so
a written-out polynomial of 20,000 terms is about 30 levels deep and fine; what nests is a run
of `-` (or of `/`) with no `+` (or `*`) between: `1-1-...-1` of 1001 terms is 1000 levels deep,
because `-` associates to the left.

Like E002, the limit keeps the recursive layers above the parser (evaluation, printing) far
from the end of the stack. An example does not fit here: it needs a line of 2001 characters.",
        example: None,
        fix: "\
Group the subtracted terms, write the chain in closed form (`-999` rather than `1-1-...-1`), or
split it into parameters:

    param half1 = 1 + 2 + 3
    param half2 = 4 + 5 + 6
    param total = half1 + half2",
    },
    CodeDoc {
        code: "E010",
        severity: Error,
        title: "missing `cauer 1` header",
        mistake: "a file without `cauer 1`, or a BondGraphTools YAML file",
        explanation: "\
A `.bg` file must start with the header `cauer 1`, the language version. BondGraphTools also
uses the extension `.bg`, for YAML files; the header tells the two apart, and a file that looks
like YAML is reported as such.",
        example: Some("model m\nparam a = 1\n"),
        fix: "\
Make `cauer 1` the first statement (comments and blank lines may come before it):

    cauer 1
    model m
    param a = 1",
    },
    CodeDoc {
        code: "E011",
        severity: Error,
        title: "unsupported language version",
        mistake: "`cauer 2`",
        explanation: "\
The header names a language version this cauer does not read. There is one version, `1`.",
        example: Some("cauer 2\nparam a = 1\n"),
        fix: "\
Write the version this cauer reads:

    cauer 1",
    },
    CodeDoc {
        code: "E012",
        severity: Error,
        title: "header not first",
        mistake: "a second `cauer 1` after other statements",
        explanation: "\
A `cauer` header appears after the first statement. The header states the version of the whole
file, so it comes once, first.",
        example: Some("cauer 1\nparam a = 1\ncauer 1\n"),
        fix: "Keep the first `cauer 1` and remove the later one.",
    },
    CodeDoc {
        code: "E013",
        severity: Error,
        title: "model declared twice",
        mistake: "two `model` statements",
        explanation: "\
A file declares its model (`model NAME [\"title\"]`) at most once: the name and title are those
of the file's report.",
        example: Some("cauer 1\nmodel first \"one\"\nmodel second \"two\"\n"),
        fix: "\
Keep one `model` statement; put a second model in a file of its own.

    model first \"one\"",
    },
    CodeDoc {
        code: "E020",
        severity: Error,
        title: "unknown name",
        mistake: "`Js + Jmm`",
        explanation: "\
A name is used but never declared: a parameter, a plant or plant output (`stern.stifness`), a
bond, a chain, a function of a response, or an element or junction of a bond graph. Names are
case-sensitive. When a declared name is close to the one written, the hint suggests it.

Parameters may be declared in any order (not in a circle, E028), so the declaration may also
come later in the file.",
        example: Some("cauer 1\nparam Js = 20000 kg*m^2\nparam Jt = Js + Jmm\n"),
        fix: "\
Correct the spelling, or declare the name:

    param Js = 20000 kg*m^2
    param Jm = 3200 kg*m^2
    param Jt = Js + Jm",
    },
    CodeDoc {
        code: "E021",
        severity: Error,
        title: "name declared twice",
        mistake: "two `param a`",
        explanation: "\
A name is declared twice in one scope. Parameters, plants, bond graphs, chains and results share
the top-level scope; the elements and junctions of a bond graph share that graph's scope. The
note points at the first declaration.",
        example: Some("cauer 1\nparam a = 1\nparam a = 2\n"),
        fix: "\
Rename one of them, or remove the one you did not mean:

    param a = 1
    param b = 2",
    },
    CodeDoc {
        code: "E022",
        severity: Error,
        title: "step names an unknown item, or a result not yet made",
        mistake: "`derive tmatrix of chian`",
        explanation: "\
A step names something that is not in the model: a bond graph or chain that does not exist, or
a result (`synthesize` defines its unknown, `as` names the others) that no *earlier* step made.
Steps run in order, so a step can only use the results of the steps above it.",
        example: Some(
            "cauer 1\nchain c {\n  shunt unknown Y\n  series 1 + s\n}\nderive tmatrix of chian\n",
        ),
        fix: "\
Name an item of the model, or move the step after the one that makes its result:

    derive tmatrix of c",
    },
    CodeDoc {
        code: "E023",
        severity: Error,
        title: "unknown built-in plant",
        mistake: "`hydro.control_surfase`",
        explanation: "\
A `plant` statement names no built-in plant model. The built-ins and their signatures are in
`src/lang/builtins.rs` (today `hydro.control_surface`).",
        example: Some("cauer 1\nplant stern = hydro.control_surfase(rho = 1010)\n"),
        fix: "\
Name a built-in plant and give its arguments:

    plant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)",
    },
    CodeDoc {
        code: "E024",
        severity: Error,
        title: "unknown argument",
        mistake: "`bandreject(m = 2)`",
        explanation: "\
A call passes an argument that the callee does not take: a plant, a function of a `synthesize`
response (`bandreject`, `gain`, `leadlag`) or a named option of `realize` or `reduce`. The
hint lists the arguments it takes.",
        example: Some(
            "cauer 1\nplant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8, depth = 100)\n",
        ),
        fix: "\
Remove the argument, or correct its name:

    plant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)",
    },
    CodeDoc {
        code: "E025",
        severity: Error,
        title: "missing argument",
        mistake: "a plant without `speed`",
        explanation: "\
A call leaves out an argument that the callee needs. Plant arguments and the arguments of
`bandreject` have no defaults: each is a number of the design.",
        example: Some("cauer 1\nplant stern = hydro.control_surface(rho = 1010, area = 3)\n"),
        fix: "\
Give every argument the message names:

    plant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)",
    },
    CodeDoc {
        code: "E026",
        severity: Error,
        title: "unknown option word",
        mistake: "`method ballanced`, `form cauer3`, `plot bodee`",
        explanation: "\
A word that chooses among options is none of them: a reduction method, a realization form, a
two-port form, a derivation (`tmatrix`, `state`, `causality`), a plot kind, an unknown
element's immittance (`impedance`, `admittance`) or a simulation scenario. The hint lists the
words accepted; the same names as the command line's (`cauer realize --form`).",
        example: Some("cauer 1\nparam Z = (s + 2)/(s + 1)\nrealize Z form cauer3\n"),
        fix: "\
Write one of the words the hint lists:

    realize Z form cauer2",
    },
    CodeDoc {
        code: "E027",
        severity: Error,
        title: "unknown energy domain",
        mistake: "`domain thermal`",
        explanation: "\
A `domain` names no energy domain. The domains are `translational`, `rotational`,
`electrical` and `hydraulic`; each fixes what effort and flow are, and so the dimension of
every element.",
        example: Some(
            "cauer 1\nbondgraph g domain thermal {\n  Se T\n  R r = 1\n  bond T -> r\n}\n",
        ),
        fix: "\
Name one of the four domains:

    bondgraph g domain rotational {",
    },
    CodeDoc {
        code: "E028",
        severity: Error,
        title: "parameters defined in a circle",
        mistake: "`a = b`, `b = a`",
        explanation: "\
Parameters are defined in terms of each other in a circle (`a` needs `b`, which needs `a`), so
none of them has a value. The message lists the circle.",
        example: Some("cauer 1\nparam a = b + 1\nparam b = 2 * a\n"),
        fix: "\
Give one parameter of the circle a value that does not use the others:

    param b = 2
    param a = b + 1",
    },
    CodeDoc {
        code: "E029",
        severity: Error,
        title: "reserved name declared",
        mistake: "`param s = 3`",
        explanation: "\
A declaration uses a reserved name: `s` is the Laplace variable and `inf` is infinity, in every
expression, so neither can name anything else.",
        example: Some("cauer 1\nparam s = 3\n"),
        fix: "\
Choose another name:

    param speed = 3",
    },
    CodeDoc {
        code: "E030",
        severity: Error,
        title: "name of the wrong kind",
        mistake: "`derive state of` a chain, `synthesize` a known element",
        explanation: "\
A name exists, but it is the wrong kind of thing for its place: a parameter where a chain is
needed, a chain where a bond graph is needed (state equations are those of a bond graph), an
element with a value where `synthesize` needs an unknown, a matrix of functions where a
function is needed.",
        example: Some("cauer 1\nparam p = 1\nderive tmatrix of p\n"),
        fix: "\
Name an item of the kind the message asks for:

    chain c {
      series 1 + s
    }
    derive tmatrix of c",
    },
    CodeDoc {
        code: "E031",
        severity: Error,
        title: "element without its value",
        mistake: "`R r`",
        explanation: "\
An element that needs a value has none: `R`, `C`, `I`, `TF`, `GY`, `MTF` and `MGY` need
theirs (`R r = 10`). Only sources may go without one (they are then inputs), and an
`unknown` element is the one to synthesize.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R r\n  bond F -> v ; bond v -> r\n}\n",
        ),
        fix: "\
Give the element its value:

    R r = 10 N*s/m",
    },
    CodeDoc {
        code: "E032",
        severity: Error,
        title: "plot option that does not apply or is out of range",
        mistake: "`plot poles Z from 1 to 10`, `plot bode Z from 10 to 1`, `points 1`",
        explanation: "\
An option of `plot` does not apply to the plot kind (a pole-zero map has no frequency range; a
step response takes `to` alone), or its value is out of range: `from LOW to HIGH` needs
`0 < LOW < HIGH` and both ends, `points N` at least 2 (and at most the limit of a sweep).",
        example: Some("cauer 1\nparam Z = 1/(s + 1)\nplot bode Z from 10 to 1\n"),
        fix: "\
Give the range in increasing order, in rad/s:

    plot bode Z from 1 to 10",
    },
    CodeDoc {
        code: "E040",
        severity: Error,
        title: "dangling bond",
        mistake: "`bond v -> dampr`",
        explanation: "\
A bond names an element or junction that is not declared in its bond graph. Each end of a bond
is a node of the same `bondgraph` block. When a node's name is close, the hint suggests it.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R damper = 10\n  bond F -> v\n  bond v -> dampr\n}\n",
        ),
        fix: "\
Correct the name, or declare the node:

    bond v -> damper",
    },
    CodeDoc {
        code: "E041",
        severity: Error,
        title: "element or junction with no bond",
        mistake: "an `I m = 1` that no bond touches",
        explanation: "\
An element or junction is declared but no bond touches it, so it takes no part in the model;
it is most often a forgotten `bond` statement.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R r = 10\n  I m = 1\n  bond F -> v ; bond v -> r\n}\n",
        ),
        fix: "\
Bond it, or remove it:

    bond v -> m",
    },
    CodeDoc {
        code: "E042",
        severity: Error,
        title: "bond used as a port twice",
        mistake: "two `port ... = b1`",
        explanation: "\
Two `port` statements name the same bond. A port is a bond through which the graph meets its
surroundings, and the two ports of a two-port are two different bonds. The note points at the
first port.",
        example: Some(
            "cauer 1\nbondgraph g domain electrical {\n  Se V\n  1 i\n  R r = 10\n  bond V -> i as b1\n  bond i -> r as b2\n  port p1 = b1\n  port p2 = b1\n}\n",
        ),
        fix: "\
Make each port a different bond:

    port p1 = b1
    port p2 = b2",
    },
    CodeDoc {
        code: "E043",
        severity: Error,
        title: "junction with a single bond",
        mistake: "a `0 u` with one bond",
        explanation: "\
A junction has a single bond. A 0- or 1-junction joins two or more bonds (common effort, or
common flow); with one bond it does nothing.",
        example: Some(
            "cauer 1\nbondgraph g domain electrical {\n  Se V\n  0 u\n  bond V -> u\n}\n",
        ),
        fix: "\
Bond the elements it should join to it, or bond the element directly and remove the junction:

    bondgraph g domain electrical {
      Se V
      0 u
      R r = 10
      bond V -> u ; bond u -> r
    }",
    },
    CodeDoc {
        code: "E044",
        severity: Error,
        title: "transformer or gyrator without exactly two bonds",
        mistake: "a `TF gear = 3` with one bond",
        explanation: "\
A `TF`, `GY`, `MTF` or `MGY` is a two-port element: it has exactly two bonds, one in and one
out, and relates their efforts and flows by its modulus.",
        example: Some(
            "cauer 1\nbondgraph g domain rotational {\n  Se T\n  1 w\n  TF gear = 3\n  bond T -> w ; bond w -> gear\n}\n",
        ),
        fix: "\
Give it its second bond:

    bondgraph g domain rotational {
      Se T
      1 w
      TF gear = 3
      R load = 2
      bond T -> w ; bond w -> gear ; bond gear -> load
    }",
    },
    CodeDoc {
        code: "E045",
        severity: Error,
        title: "one-port element with more than one bond",
        mistake: "an `R` bonded to two junctions",
        explanation: "\
A one-port element (a source, `R`, `C`, `I`, an `unknown`) has more than one bond. A one-port
has one pair of effort and flow; where it seems to need two bonds, it sits between two points
and belongs on the junction that joins them.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v1\n  1 v2\n  R r = 2\n  bond F -> v1 ; bond v1 -> r ; bond v2 -> r\n  bond F -> v2\n}\n",
        ),
        fix: "\
Join the bonds at a 0- or 1-junction and bond the element to it once:

    bondgraph g domain translational {
      Se F
      1 v
      R r = 2
      bond F -> v ; bond v -> r
    }",
    },
    CodeDoc {
        code: "E046",
        severity: Error,
        title: "bond from a node to itself",
        mistake: "`bond v -> v`",
        explanation: "\
A bond joins a node to itself. A bond carries power from one node to another, so its two ends
are different nodes.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R r = 1\n  bond F -> v ; bond v -> r\n  bond v -> v\n}\n",
        ),
        fix: "Remove the bond, or point it at the node you meant.",
    },
    CodeDoc {
        code: "W047",
        severity: Warning,
        title: "power does not pass through a transformer or gyrator",
        mistake: "a `TF` with both bonds pointing in",
        explanation: "\
The two bonds of a `TF`, `GY`, `MTF` or `MGY` both point into it, or both out of it. The usual
convention has power pass through a two-port element: one half-arrow in, one out. The
direction of a bond sets the sign convention of its power, so the element's law then relates
the variables with an unexpected sign.

The checker warns, but the elaboration of the bond graph refuses such an element (B003, an
error), since its equations are written for power passing through: a model with this warning
does not load today.",
        example: Some(
            "cauer 1\nbondgraph g domain rotational {\n  Se T\n  1 w1\n  1 w2\n  TF gear = 3\n  R r = 2\n  bond T -> w1 ; bond w1 -> gear ; bond w2 -> gear ; bond w2 -> r\n}\n",
        ),
        fix: "\
Point one bond into the element and the other out of it:

    bond T -> w1 ; bond w1 -> gear ; bond gear -> w2 ; bond w2 -> r",
    },
    CodeDoc {
        code: "E048",
        severity: Error,
        title: "chains containing each other",
        mistake: "`chain a { chain b }`, `chain b { chain a }`",
        explanation: "\
Chains contain each other through their `chain NAME` sections, in a circle, so cascading them
would never end. The message lists the circle.",
        example: Some(
            "cauer 1\nchain a { series 1 ; chain b }\nchain b { shunt s ; chain a }\n",
        ),
        fix: "\
Break the circle: a chain may use chains that do not use it.

    chain a { series 1 ; chain b }
    chain b { shunt s }",
    },
    CodeDoc {
        code: "E049",
        severity: Error,
        title: "bond between energy domains",
        mistake: "an electrical source bonded to a translational junction",
        explanation: "\
A bond joins two nodes of different energy domains, and neither is a transducer. Power moves
from one domain to another only through a transducer (a `TF` or `GY`, such as a motor's
gyrator), whose two bonds may be in different domains.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se V domain electrical\n  1 v\n  R r = 1\n  bond V -> v ; bond v -> r\n}\n",
        ),
        fix: "\
Put a transducer between the domains:

    bondgraph g domain translational {
      Se V domain electrical
      1 i domain electrical
      GY motor = 0.5
      1 v
      R r = 1
      bond V -> i ; bond i -> motor ; bond motor -> v ; bond v -> r
    }",
    },
    CodeDoc {
        code: "E050",
        severity: Error,
        title: "unknown unit",
        mistake: "`2 mH`",
        explanation: "\
A unit symbol is none that cauer knows. The symbols are `kg m s A rad N J W Pa V Ohm S H F C
Wb Hz` (`ohm` too), combined with `*`, `/` and integer powers. Prefixes are not accepted, so
that a number means the same thing everywhere: the hint spells a prefixed unit out.",
        example: Some("cauer 1\nparam L = 2 mH\n"),
        fix: "\
Write the value in the SI unit:

    param L = 2e-3 H",
    },
    CodeDoc {
        code: "E051",
        severity: Error,
        title: "dimension mismatch",
        mistake: "a rotary damper in `kg`",
        explanation: "\
A value's dimension is not the one its place requires: an element's value in its domain (a
rotary damper is in `N*m*s/rad`, a spring in `N/m`), a plant argument, a section's impedance or
admittance. The hint names the expected unit.

Two dimensions are compatible when their kg, m, s and A exponents agree, whatever their radian
exponents (the radian convention of `docs/language.md`). A bare number literal adapts to its
place and is not checked.",
        example: Some(
            "cauer 1\nparam B = 26000 kg\nbondgraph g domain rotational {\n  Se Td\n  1 w\n  R Rs = B\n  bond Td -> w ; bond w -> Rs\n}\n",
        ),
        fix: "\
Give the value the unit of its place:

    param B = 26000 N*m*s/rad",
    },
    CodeDoc {
        code: "E052",
        severity: Error,
        title: "sum of incompatible terms",
        mistake: "`Js + B1`",
        explanation: "\
A sum or difference adds terms of different dimensions, such as an inertia and a damper. Only
like quantities add: an impedance `B1 + Jm*s` adds a damper and an inertia times `s`, which
have one dimension.",
        example: Some(
            "cauer 1\nparam Js = 20000 kg*m^2\nparam B1 = 2e5 N*m*s/rad\nparam bad = Js + B1\n",
        ),
        fix: "\
Make every term the same quantity, here an impedance:

    param good = Js*s + B1",
    },
    CodeDoc {
        code: "E053",
        severity: Error,
        title: "number too large",
        mistake: "`reduce Y to order 99999999999`",
        explanation: "\
An integer is too large for its place: an order, a number of points, or the exponent of a unit.
The values that bound the work of a step have their own limits (`src/limits.rs`); this code is
for the integers that do not even fit the type that holds them.",
        example: Some("cauer 1\nparam Y = 1/(s + 1)\nreduce Y to order 99999999999\n"),
        fix: "\
Write an integer in range:

    reduce Y to order 1",
    },
    CodeDoc {
        code: "E054",
        severity: Error,
        title: "unit exponent too large",
        mistake: "`(B^1000)^1000` of a value with a unit",
        explanation: "\
A power gives a unit exponent beyond 1000 (`units::MAX_UNIT_EXPONENT`). cauer checks the
dimension of every expression built from names with units; an exponent beyond the limit would
leave a dimension unchecked, so it is an error rather than a guess.",
        example: Some("cauer 1\nparam B = 2 N*s/m\nparam x = (B^1000)^1000\n"),
        fix: "\
Use powers whose units stay in range; a power of a quantity with a unit is rarely meant.

    param x = B^2",
    },
    CodeDoc {
        code: "E055",
        severity: Error,
        title: "conflicting or repeated option",
        mistake: "`fit d from \"d.csv\" order 4 tol 1e-3`",
        explanation: "\
A step gives an option twice, or two options that exclude each other: a `fit` takes an exact
`order` or a tolerance `tol` (the lowest order that meets it), not both. The note points at
the first.",
        example: Some("cauer 1\nfit d from \"d.csv\" order 4 tol 1e-3\n"),
        fix: "\
Keep one of them:

    fit d from \"d.csv\" order 4",
    },
    CodeDoc {
        code: "E056",
        severity: Error,
        title: "value out of range",
        mistake: "`fit d from \"d.csv\" order 0`, `tol 2`, `from \"\"`",
        explanation: "\
An option or operand has a value outside its range: an order of 0 or above its limit, a
tolerance outside (0, 1), an empty file name. The message says what the value must be.",
        example: Some("cauer 1\nfit d from \"d.csv\" order 0\n"),
        fix: "\
Give a value in the range the message names:

    fit d from \"d.csv\" order 4",
    },
    CodeDoc {
        code: "P001",
        severity: Error,
        title: "plant statement that cannot be evaluated",
        mistake: "`speed = 0` for `hydro.control_surface`",
        explanation: "\
A `plant` statement cannot be evaluated: an argument is not a number (plant arguments are
numbers in SI units, evaluated before the parameters), an argument is not named, or the plant
model refuses the values (a zero speed has no hydrodynamic stiffness). The diagnostic points at
the argument or the statement.",
        example: Some(
            "cauer 1\nplant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 0)\n",
        ),
        fix: "\
Pass each argument by name, as a number the plant model accepts:

    plant stern = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)",
    },
    CodeDoc {
        code: "B001",
        severity: Error,
        title: "expression without a value",
        mistake: "an element value that depends on `s`, a stiffness of 0",
        explanation: "\
The elaboration evaluates every parameter and element value exactly, and this one has no value:
it divides by zero, names something that has no value here, or is an element value that
depends on `s`. A bond-graph element's value is a constant of the element: its law brings the
`s` (an `I` is `I s`, a `C` is `1/(C s)`), and an `s` in the value would change the element's
order silently. A `C ... stiffness 0` has no compliance.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  R r = 1 + s\n  bond F -> v ; bond v -> r\n}\n",
        ),
        fix: "\
Write the constant, and use a chain section for an impedance that depends on `s`:

    R r = 1
    I m = 1",
    },
    CodeDoc {
        code: "B002",
        severity: Error,
        title: "bond or port names no node or bond",
        mistake: "`port p = b3` with no bond `b3`",
        explanation: "\
A bond names an element or junction, or a port names a bond, that the bond graph does not
have. The checker reports the same mistake first (E040 for a bond, E020 for a port's bond);
this is the elaboration's view of it, located at the same name.

`cauer check` reports one error for one mistake: where the checker's error covers the same
place, it leaves this one out. A library caller of `bondgraph::elaborate::elaborate` sees it.",
        example: Some(
            "cauer 1\nbondgraph g domain electrical {\n  Se V\n  1 i\n  R r = 10\n  bond V -> i as b1\n  bond i -> r\n  port p1 = b3\n}\n",
        ),
        fix: "\
Name a bond of the graph, naming it with `as` where it is declared:

    bond V -> i as b1
    port p1 = b1",
    },
    CodeDoc {
        code: "B003",
        severity: Error,
        title: "malformed bond graph",
        mistake: "a `TF` whose bonds both point into it",
        explanation: "\
The bond graph cannot be built as written: a node has the wrong number of bonds, two nodes share
a name, or the bonds of a two-port element (`TF`, `GY`, `MTF`, `MGY`) do not run through it,
one pointing at it and one leaving it. The equations of a two-port element are written for
power passing through it, so the elaboration refuses the other directions.

The checker reports the same mistakes first (E043-E045 for the bond counts, E021 for a name,
W047 for the direction, as a warning); this is the elaboration's view of them, and it is an
error.",
        example: Some(
            "cauer 1\nbondgraph g domain rotational {\n  Se T\n  1 w1\n  1 w2\n  TF gear = 3\n  R r = 2\n  bond T -> w1 ; bond w1 -> gear ; bond w2 -> gear ; bond w2 -> r\n}\n",
        ),
        fix: "\
Point one bond into the element and the other out of it:

    bond T -> w1 ; bond w1 -> gear ; bond gear -> w2 ; bond w2 -> r",
    },
    CodeDoc {
        code: "B004",
        severity: Error,
        title: "element without its value (elaboration)",
        mistake: "`I m`",
        explanation: "\
An element that needs a value has none when the bond graph is built. The checker reports the
same mistake first (E031); this is the elaboration's view of it.

`cauer check` reports one error for one mistake: where the checker's error covers the same
place, it leaves this one out. A library caller of `bondgraph::elaborate::elaborate` sees it.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  I m\n  bond F -> v ; bond v -> m\n}\n",
        ),
        fix: "\
Give the element its value:

    I m = 250 kg",
    },
    CodeDoc {
        code: "B005",
        severity: Error,
        title: "limit other than `inf` or `0`",
        mistake: "`param K -> 5`",
        explanation: "\
A parameter is taken to a limit (`param K -> ...`) other than `inf` or `0`. A limit is applied
to the simplified expressions that use the parameter (a stiff shaft, `K -> inf`, turns eq. 41
into eq. 42); a finite, non-zero value is an ordinary parameter, written with `=`.",
        example: Some("cauer 1\nparam K -> 5 N*m/rad\n"),
        fix: "\
Take the parameter to `inf` or `0`, or give it its value with `=`:

    param K -> inf N*m/rad
    param K2 = 5 N*m/rad",
    },
    CodeDoc {
        code: "B006",
        severity: Error,
        title: "sub-chain that cannot be cascaded",
        mistake: "`chain missing` as a section",
        explanation: "\
A `chain NAME` section names a chain that is not declared, or one that contains the chain being
built. The checker reports the same mistake first (E020 for an unknown chain, E048 for a
circle); this is the elaboration's view of it.

`cauer check` reports one error for one mistake: where the checker's error covers the same
place, it leaves this one out. A library caller of `bondgraph::elaborate::elaborate` sees it.",
        example: Some("cauer 1\nchain c {\n  series 1 + s\n  chain missing\n}\n"),
        fix: "\
Cascade a chain declared in the file that does not contain this one:

    chain half { shunt s }
    chain c {
      series 1 + s
      chain half
    }",
    },
    CodeDoc {
        code: "B007",
        severity: Warning,
        title: "causality remark",
        mistake: "two inertias on one 1-junction",
        explanation: "\
The causal assignment of a bond graph (SCAP, integral causality preferred) found a storage
element in derivative causality, an algebraic loop, or a conflict. Two inertias on one
1-junction share one velocity: only one of them can be a state, and the other is in derivative
causality. The model still works (its state equations have fewer states than storage
elements), but a derivative causality is often a modelling shortcut worth knowing about.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  I m1 = 1\n  I m2 = 2\n  bond F -> v ; bond v -> m1 ; bond v -> m2\n}\n",
        ),
        fix: "\
Lump the rigidly joined elements into one, or put the compliance that separates them into the
model:

    I m = 3",
    },
    CodeDoc {
        code: "B008",
        severity: Warning,
        title: "parameter kept as a symbol",
        mistake: "`param k = bow.stiffness` with no plant `bow`",
        explanation: "\
A parameter's value cannot be computed during elaboration, because it reads a plant output
(a dotted name) that has no value here; the parameter stays a symbol. Plant outputs are
evaluated by the plant layer; a dotted name of no plant is also E020.",
        example: Some("cauer 1\nparam k = bow.stiffness\n"),
        fix: "\
Declare the plant whose output the parameter reads, or give a number:

    plant bow = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)
    param k = bow.stiffness",
    },
    CodeDoc {
        code: "R001",
        severity: Error,
        title: "the derivation failed (causality, not a two-port, symbolic values)",
        mistake: "a two-port bond graph whose port bonds do not end at one-port elements",
        explanation: "\
A `derive` step failed when it ran: the bond graph has no causal assignment the derivation can
use, it is not a two-port (a transmission matrix needs exactly two `port` statements), or a value
it needs is still symbolic.

Run-time codes are the failures of steps that `cauer check` accepted: they need the numbers
(or the whole graph) to be found. A failed step does not stop the run: the steps that need its
result are skipped, the others run, and `cauer run` exits with status 1.",
        // `cauer check` now refuses the graph without ports that was this code's example (E030).
        example: None,
        fix: "\
Mark the graph's two ports on named bonds, or derive what a one-port graph has, its state
equations:

    derive state of g",
    },
    CodeDoc {
        code: "R002",
        severity: Error,
        title: "the synthesis has no solution (the unknown is not determined by the response)",
        mistake: "a response that does not depend on the unknown",
        explanation: "\
A `synthesize` step found no unknown that meets the response: the response does not depend on
the unknown (every value meets it, or none does), or the equation has no solution. With port 1
open (its flow held at zero, as for `flow(port2)/effort(port2)`), a series element at port 1
carries no flow and cannot change what port 2 sees.",
        example: Some(
            "cauer 1\nchain c {\n  series unknown Z\n  shunt 1\n}\nsynthesize Z in c such that flow(port2)/effort(port2) = 1\n",
        ),
        fix: "\
Ask for a response that the unknown changes, here the impedance at port 1:

    synthesize Z in c such that effort(port1)/flow(port1) = (s + 2)/(s + 1)",
    },
    CodeDoc {
        code: "R003",
        severity: Error,
        title: "the positive-real test could not be made",
        mistake: "`check passivity` of a function that diverges in its limit",
        explanation: "\
A `check passivity` step could not test its function: the function is not a rational function
of `s` alone once the parameters' limits are applied (a parameter taken to `inf` that does not
cancel makes it diverge), or it cannot be had. A function that is tested and is not positive
real is a result (`NOT positive real`), not a failure.",
        example: Some("cauer 1\nparam K -> inf\nparam Z = K*s\ncheck passivity Z\n"),
        fix: "\
Test a function that stays finite in the limit, such as one where the parameter cancels:

    param Z = (K*s + 1)/(K + s)",
    },
    CodeDoc {
        code: "R004",
        severity: Error,
        title: "the partial-fraction expansion failed",
        mistake: "`expand` of a function that diverges in its limit",
        explanation: "\
An `expand` step could not expand its function into partial fractions: the function is not a
rational function of `s` alone once the limits are applied, or the expansion failed.",
        example: Some("cauer 1\nparam K -> inf\nparam Z = K*s\nexpand Z\n"),
        fix: "\
Expand a function that stays finite in the limit:

    param Z = (K*s + 1)/(K + s)",
    },
    CodeDoc {
        code: "R005",
        severity: Error,
        title: "the reduction failed (unstable, order too high, numerical)",
        mistake: "`reduce` of an unstable function",
        explanation: "\
A `reduce` step failed: balanced truncation needs a stable system (every pole in the left half
plane, decided exactly before the numerical work), an order below the order of the minimal
system, and numbers it can compute with (a pole of high multiplicity scatters in `f64`).",
        example: Some("cauer 1\nparam Z = 1/(s - 1)\nreduce Z to order 1\n"),
        fix: "\
Reduce the stable part and keep the unstable poles as they are, or reduce a stable function:

    param Z = 1/((s - 1)*(s + 2)*(s + 3))
    reduce Z to order 2 stable_part = 1",
    },
    CodeDoc {
        code: "R006",
        severity: Error,
        title: "the reduction of the state equations failed",
        mistake: "`reduce state of` a graph to an order above its own",
        explanation: "\
A `reduce state of GRAPH` step failed: the order asked is not below the order of the graph's
minimal system, the system is not stable, or the numerical work failed.",
        example: Some(
            "cauer 1\nbondgraph g domain translational {\n  Se F\n  1 v\n  I m = 1\n  R r = 2\n  bond F -> v ; bond v -> m ; bond v -> r\n}\nreduce state of g to order 3\n",
        ),
        fix: "\
Ask for an order below the graph's (here it has one state, so there is nothing to reduce);
`derive state of g` prints its states.",
    },
    CodeDoc {
        code: "R007",
        severity: Error,
        title: "the function is not realizable in the form asked (not positive real, not LC/RC/RL, a negative element)",
        mistake: "`realize` of a function that is not positive real",
        explanation: "\
A `realize` step could not build the network: only a positive-real function has a passive
network, the canonical forms need their kind of function (Foster and Cauer forms an LC, RC or RL
function), and a step that would need a negative element is refused rather than drawn.
`check passivity` says whether a function is positive real, with a witness when it is not.",
        example: Some("cauer 1\nparam Z = (s - 1)/(s + 2)\nrealize Z form foster1\n"),
        fix: "\
Realize a positive-real function, in a form that applies to it (`auto` chooses one):

    param Z = (s + 1)/(s + 2)
    check passivity Z
    realize Z form foster1",
    },
    CodeDoc {
        code: "R008",
        severity: Error,
        title: "the figure could not be made",
        mistake: "`plot step` of an improper function",
        explanation: "\
A `plot` step could not compute its figure: the step response of an improper function (more
zeros than poles) contains impulses, so it has no curve to draw; a sweep that cannot be
evaluated fails too.",
        example: Some("cauer 1\nparam Z = s + 1\nplot step Z\n"),
        fix: "\
Plot the step response of a proper function, such as the admittance `1/Z`, or another view of
the same function:

    param Y = 1/(s + 1)
    plot step Y
    plot bode Z",
    },
    CodeDoc {
        code: "R009",
        severity: Error,
        title: "the simulation failed",
        mistake: "`simulate sea-state` with an actuator that makes the surface unstable",
        explanation: "\
A `simulate` step failed: the integration left the finite numbers (the state became `inf` or
`NaN`), or a limit of the simulation was reached. `simulate sea-state` drives the control
surface with this run's `Za` and `Zred` when the model makes them; an actuator that feeds
energy in (a large negative damper) makes the surface unstable.",
        example: Some(
            "cauer 1\nchain c {\n  series unknown Za\n  shunt 1\n}\nsynthesize Za in c such that effort(port1)/flow(port1) = -1e9\nsimulate sea-state\n",
        ),
        fix: "\
Simulate a passive actuator (one that `check passivity` certifies):

    synthesize Za in c such that effort(port1)/flow(port1) = 2
    check passivity Za
    simulate sea-state",
    },
    CodeDoc {
        code: "R010",
        severity: Error,
        title: "the comparison with the report could not be made",
        mistake: "`compare` of a function whose degrees differ from the report's",
        explanation: "\
A `compare` step could not put its result next to the design report's value: the result is not
the kind of thing the reference prints (a constant, a function of the same degrees, a
reduction's Hankel singular values, a realized ladder).",
        example: Some("cauer 1\nparam Z = 1/(s + 1)\ncompare Z with report.eq44\n"),
        fix: "\
Compare a result of the kind the reference prints, such as the synthesized `Za` of
`examples/submarine_actuator.bg` with eq. 44:

    compare Za with report.eq44",
    },
    CodeDoc {
        code: "R011",
        severity: Error,
        title: "the data could not be read or fitted",
        mistake: "`fit` of a file that is not there",
        explanation: "\
A `fit` step could not read its data file (it is missing, too large or malformed; the message
gives the data file's own line and column) or could not fit it (fewer frequencies than unknowns,
an order too high for the data, no order meeting the tolerance). `cauer run` reads the file
relative to the model file's directory; a library caller passes a `DataSource` to
`model::run_with` (`model::run` passes none, so every `fit` step fails).",
        example: Some("cauer 1\nfit d from \"missing.csv\" order 2\n"),
        fix: "\
Name a data file beside the model, as in `examples/fit_strut/strut.bg`:

    fit strut from \"strut.csv\" tol 0.02 passive as Zs",
    },
    CodeDoc {
        code: "R012",
        severity: Error,
        title: "the transfer function has no doubly terminated ladder (not proper, a zero that cannot be placed, a negative element)",
        mistake: "`realize two_port` of an improper transfer function",
        explanation: "\
A `realize H two_port` step could not build the ladder: `H = V2/Es` must be proper and nonzero
(a lossless ladder's transfer is bounded), its finite transmission zeros need a zero at `s = 0` or
at infinity to shift from, and no extraction step may need a negative element. The message says
which; the causes with codes of their own are R013 to R016.",
        example: Some("cauer 1\nparam H = s^2/(s + 1)\nrealize H two_port source = 1 load = 1\n"),
        fix: "\
Give a proper transfer function with its transmission zeros on the jw axis:

    param H = 0.5/(s^3 + 2*s^2 + 2*s + 1)
    realize H two_port source = 1 load = 1",
    },
    CodeDoc {
        code: "R013",
        severity: Error,
        title: "the gain of the transfer function is above what the terminations allow",
        mistake: "`realize two_port` of `1/(s + 1)` between equal terminations",
        explanation: "\
A lossless ladder delivers at most the available power of the source, `|Es|^2 / (4 R1)`, to the
load, so `|H(jw)| <= sqrt(R2 / (4 R1))` at every frequency (one half between equal
terminations). The message gives the peak of `|H|`, where it is, the bound, the factor that
would scale `H` under it, and the smallest load that would allow it.",
        example: Some("cauer 1\nparam H = 1/(s + 1)\nrealize H two_port source = 1 load = 1\n"),
        fix: "\
Scale `H` (a prototype's peak gain is 1: multiply it by `sqrt(R2/(4 R1))`), or raise the load:

    param H = 0.5/(s + 1)
    realize H two_port source = 1 load = 1",
    },
    CodeDoc {
        code: "R014",
        severity: Error,
        title: "a transmission zero is off the imaginary axis (or irrational)",
        mistake: "`realize two_port` of a transfer with a zero at `s = -1`",
        explanation: "\
The transmission zeros of a ladder (the zeros of `H`) lie on the jw axis: at `s = 0`, at
infinity, or at `s = +-j w_k`, each made by a resonator. A zero in the open half planes needs a
lattice or an all-pass section, which a ladder is not; a zero on the axis at an irrational
`w^2` cannot be given exactly (write its `s^2 + w^2` factor with a rational `w^2`).",
        example: Some("cauer 1\nparam H = 0.1*(s + 1)/(s + 2)^2\nrealize H two_port source = 1 load = 1\n"),
        fix: "\
Keep the zeros on the axis (a notch at `w = 2` here):

    param H = 0.1*(s^2 + 4)/(s + 2)^2
    realize H two_port source = 1 load = 1",
    },
    CodeDoc {
        code: "R015",
        severity: Error,
        title: "the denominator of the transfer function is not strictly Hurwitz",
        mistake: "`realize two_port` of a transfer with poles in the right half plane",
        explanation: "\
The poles of a passive ladder's transfer are its natural frequencies, in the open left half
plane: the denominator of `H` must be strictly Hurwitz (Routh's test, exact). The message names
the pole furthest to the right.",
        example: Some("cauer 1\nparam H = 0.1/(s^2 - s + 1)\nrealize H two_port source = 1 load = 1\n"),
        fix: "\
Mirror the poles into the left half plane (the magnitude on the axis is the same):

    param H = 0.1/(s^2 + s + 1)
    realize H two_port source = 1 load = 1",
    },
    CodeDoc {
        code: "R016",
        severity: Error,
        title: "the terminations do not suit the transfer function (an even-order Chebyshev or elliptic response between equal terminations)",
        mistake: "an even-order Chebyshev ladder between equal terminations",
        explanation: "\
A ladder whose transmission zeros are all at infinity is transparent at `w = 0` (its inductors
short, its capacitors open), so `H(0) = R2 / (R1 + R2)`. An even-order Chebyshev or elliptic
response has `|H(0)|` below its peak, which only unequal terminations give: the message names
the loads that would work.",
        example: Some("cauer 1\nparam H = 0.5*chebyshev1(n = 4, ripple_db = 0.5, wc = 1)\nrealize H two_port source = 1 load = 1\n"),
        fix: "\
Use a load the message names, or an odd order:

    param H = 0.5*chebyshev1(n = 5, ripple_db = 0.5, wc = 1)
    realize H two_port source = 1 load = 1",
    },
    CodeDoc {
        code: "R020",
        severity: Error,
        title: "a cost limit of `cauer::limits` was reached",
        mistake: "`check passivity` of a function of degree 150",
        explanation: "\
A step refused its input before the work started, because the work would exceed one of the
resource limits of `src/limits.rs` (the cost of an exact positive-real test, of a partial-fraction
expansion, and the others of the table in `docs/language.md`). The message names the limit and
its constant; every command finishes in bounded time and memory or refuses its input.",
        example: Some("cauer 1\nparam Z = (s + 1)^150/(s + 2)^150\ncheck passivity Z\n"),
        fix: "\
Give the step a smaller problem, here a function of lower degree, or raise the constant in
`src/limits.rs` and rebuild (the message names it):

    param Z = (s + 1)^10/(s + 2)^10
    check passivity Z",
    },
    CodeDoc {
        code: "R099",
        severity: Error,
        title: "a failure `cauer check` should have reported (a defect of cauer)",
        mistake: "none: it is a bug of cauer",
        explanation: "\
A step failed for a reason that the checker should have found before the run (an unknown name
or option): `cauer check` accepted a model that the run then refused without computing
anything. This is a defect of cauer, not of the model; `tests/guarantee.rs` runs mutants of
every example to assert it never happens, so no example is given here.",
        example: None,
        fix: "\
Report the model and the message as a bug of cauer. The message says what the step missed; the
model can usually be corrected by that.",
    },
];
