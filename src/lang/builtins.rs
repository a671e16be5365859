//! Names the language knows without a declaration: built-in plants (`plant stern =
//! hydro.control_surface(...)`) and the functions of step expressions (`flow`, `effort`,
//! `natural`, `bandreject`).
//!
//! This is only the *signature* of each built-in, so that the checker can report an unknown
//! built-in, a missing or unknown argument, or an unknown output, with the right dimensions. The
//! models themselves live in the `plant` layer (the control surface of the report, eq. 30-33);
//! the `symbolic` layer evaluates the functions.
//!
//! # References
//! - Submarine actuator report, eq. 30-33 (hydrodynamic stiffness of a control surface) and
//!   eq. 39 (band-reject shaping filter); see `docs/errata.md` (items R3 and R5) for the
//!   corrected forms.

use super::units::Dimension;

/// One named argument or output of a built-in, with its SI dimension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    /// The name, as written in a call or after the dot.
    pub name: &'static str,
    /// Its dimension.
    pub dimension: Dimension,
    /// Its unit as written in the documentation.
    pub unit: &'static str,
    /// What it is.
    pub doc: &'static str,
}

/// The signature of a built-in plant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltinPlant {
    /// The dotted name, such as `hydro.control_surface`.
    pub name: &'static str,
    /// The arguments, all required, passed by name.
    pub args: &'static [Slot],
    /// The outputs, read as `INSTANCE.output`.
    pub outputs: &'static [Slot],
    /// What it models.
    pub doc: &'static str,
}

/// The built-in plants.
pub const PLANTS: &[BuiltinPlant] = &[BuiltinPlant {
    name: "hydro.control_surface",
    args: &[
        Slot {
            name: "rho",
            dimension: Dimension::new(1, -3, 0, 0, 0),
            unit: "kg/m^3",
            doc: "water density",
        },
        Slot {
            name: "area",
            dimension: Dimension::new(0, 2, 0, 0, 0),
            unit: "m^2",
            doc: "planform area A_s of the surface",
        },
        Slot {
            name: "height",
            dimension: Dimension::new(0, 1, 0, 0, 0),
            unit: "m",
            doc: "span h_s of the surface",
        },
        Slot {
            name: "arm",
            dimension: Dimension::new(0, 1, 0, 0, 0),
            unit: "m",
            doc: "moment arm l_p to the centre of pressure",
        },
        Slot {
            name: "speed",
            dimension: Dimension::new(0, 1, -1, 0, 0),
            unit: "m/s",
            doc: "surge speed u",
        },
    ],
    outputs: &[
        Slot {
            name: "stiffness",
            dimension: Dimension::new(1, 2, -2, 0, -1),
            unit: "N*m/rad",
            doc: "restoring hydrodynamic stiffness k_h = rho A_s C_s l_p u^2 (eq. 33)",
        },
        Slot {
            name: "lift_slope",
            dimension: Dimension::new(0, 0, 0, 0, -1),
            unit: "1/rad",
            doc: "lift-curve slope C_s = 1/c_h (eq. 30, Hoerner)",
        },
    ],
    doc: "hydrodynamic moment of a submarine control surface, linearized as a stiffness",
}];

/// The built-in plant named `name`.
pub fn plant(name: &str) -> Option<&'static BuiltinPlant> {
    PLANTS.iter().find(|p| p.name == name)
}

/// How a built-in function of step expressions takes its arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Params {
    /// One positional argument naming an item of the model (`flow(ws)`, `natural(surface)`).
    Item,
    /// Named numeric arguments, all required.
    Named(&'static [&'static str]),
}

/// Which built-in function an entry of [`FUNCTIONS`] is. The model runner matches on this
/// enum, so that every function the checker accepts has an evaluation (a missing arm does not
/// compile).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// `flow(X)`: a signal of the response.
    Flow,
    /// `effort(X)`: a signal of the response.
    Effort,
    /// `flow_out(X)`: the flow *leaving* the model at X's port, `-flow(X)`.
    FlowOut,
    /// `natural` or `natural(MODEL)`: the natural response.
    Natural,
    /// `bandreject(tau1, tau2, alpha, n)` (eq. 39).
    BandReject,
    /// `gain(k)`: a constant.
    Gain,
    /// `leadlag(tz, tp)`: `(tz s + 1)/(tp s + 1)`.
    LeadLag,
    /// `butterworth(n, wc)`: the Butterworth low-pass of order `n`, edge `wc`.
    Butterworth,
    /// `chebyshev1(n, ripple_db, wc)`: the Chebyshev (type I) low-pass.
    Chebyshev1,
    /// `chebyshev2(n, stop_db, wc)`: the inverse Chebyshev (type II) low-pass.
    Chebyshev2,
    /// `elliptic(n, ripple_db, stop_db, wc)`: the elliptic (Cauer) low-pass.
    Elliptic,
    /// `bessel(n, wc)`: the Bessel (Thomson) low-pass.
    Bessel,
}

/// The signature of a function usable in step expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltinFunction {
    /// Which function.
    pub id: Builtin,
    /// The name.
    pub name: &'static str,
    /// Its arguments.
    pub params: Params,
    /// Whether the bare name, without arguments, is also accepted (`natural` alone means the
    /// natural response of the model being synthesized).
    pub bare: bool,
    /// Whether it is a value of its own, usable in a parameter's value as well as in a
    /// desired response (`param H = butterworth(n = 5, wc = 1000)`): a function of `s` made of
    /// its constant arguments alone.
    pub value: bool,
    /// What it means.
    pub doc: &'static str,
}

/// The functions of step expressions.
pub const FUNCTIONS: &[BuiltinFunction] = &[
    BuiltinFunction {
        id: Builtin::Flow,
        name: "flow",
        params: Params::Item,
        bare: false,
        value: false,
        doc: "the flow entering the model at the port of a junction, element or bond (the canonical direction of Z, Y, H and G)",
    },
    BuiltinFunction {
        id: Builtin::FlowOut,
        name: "flow_out",
        params: Params::Item,
        bare: false,
        value: false,
        doc: "the flow leaving the model at the port of a junction, element or bond, -flow(X): a load's velocity or current, a body's velocity in a transmissibility",
    },
    BuiltinFunction {
        id: Builtin::Effort,
        name: "effort",
        params: Params::Item,
        bare: false,
        value: false,
        doc: "the effort at the port of a junction, element or bond",
    },
    BuiltinFunction {
        id: Builtin::Natural,
        name: "natural",
        params: Params::Item,
        bare: true,
        value: false,
        doc: "the natural response of a model, with its unknown element removed (Za = 0)",
    },
    BuiltinFunction {
        id: Builtin::BandReject,
        name: "bandreject",
        params: Params::Named(&["tau1", "tau2", "alpha", "n"]),
        bare: false,
        value: false,
        doc: "the band-reject filter of eq. 39, \
              [(s/(alpha tau1) + 1)(s/(tau2/alpha) + 1) / ((s/tau1 + 1)(s/tau2 + 1))]^n",
    },
    BuiltinFunction {
        id: Builtin::Gain,
        name: "gain",
        params: Params::Named(&["k"]),
        bare: false,
        value: false,
        doc: "a constant gain k",
    },
    BuiltinFunction {
        id: Builtin::LeadLag,
        name: "leadlag",
        params: Params::Named(&["tz", "tp"]),
        bare: false,
        value: false,
        doc: "the lead-lag filter (tz s + 1)/(tp s + 1)",
    },
    BuiltinFunction {
        id: Builtin::Butterworth,
        name: "butterworth",
        params: Params::Named(&["n", "wc"]),
        bare: false,
        value: true,
        doc: "the Butterworth low-pass of order n with its -3 dB edge at wc rad/s, peak gain 1",
    },
    BuiltinFunction {
        id: Builtin::Chebyshev1,
        name: "chebyshev1",
        params: Params::Named(&["n", "ripple_db", "wc"]),
        bare: false,
        value: true,
        doc: "the Chebyshev (type I) low-pass of order n: ripple_db dB of equal ripple up to the edge wc rad/s, peak gain 1",
    },
    BuiltinFunction {
        id: Builtin::Chebyshev2,
        name: "chebyshev2",
        params: Params::Named(&["n", "stop_db", "wc"]),
        bare: false,
        value: true,
        doc: "the inverse Chebyshev (type II) low-pass of order n: at least stop_db dB of attenuation from the stopband edge wc rad/s, peak gain 1",
    },
    BuiltinFunction {
        id: Builtin::Elliptic,
        name: "elliptic",
        params: Params::Named(&["n", "ripple_db", "stop_db", "wc"]),
        bare: false,
        value: true,
        doc: "the elliptic (Cauer) low-pass of order n: ripple_db dB of passband ripple up to wc rad/s and stop_db dB of stopband attenuation, peak gain 1",
    },
    BuiltinFunction {
        id: Builtin::Bessel,
        name: "bessel",
        params: Params::Named(&["n", "wc"]),
        bare: false,
        value: true,
        doc: "the Bessel (Thomson) low-pass of order n, maximally flat delay 1/wc at DC, gain 1 at DC",
    },
];

/// The names of the functions, for messages.
pub fn function_names() -> Vec<&'static str> {
    FUNCTIONS.iter().map(|f| f.name).collect()
}

/// Which named option of a step an entry of [`REALIZE_OPTIONS`] or [`REDUCE_OPTIONS`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StepOptionId {
    /// `kt = VALUE` (realize): the motor constant of an electrical realization behind a gyrator.
    Kt,
    /// `grounded = 1` (realize): the translational port's second terminal is the inertial frame.
    Grounded,
    /// `analogy = force_voltage | force_current` (realize): how a mechanical impedance reads as
    /// an electrical one when no motor constant is given.
    Analogy,
    /// `prefer = inerters | reactive | springs | dampers | spread` (realize, `form minimal`):
    /// what ranks the networks after the number of elements.
    Prefer,
    /// `stable_part = 1` (reduce): reduce the stable part only and keep the poles on or right
    /// of the imaginary axis as they are.
    StablePart,
    /// `source = R1` (realize two_port): the source's resistance (a damper in a mechanical
    /// domain).
    Source,
    /// `load = R2` (realize two_port): the load's resistance (a damper in a mechanical domain).
    Load,
    /// `reflection = left | right` (realize two_port): the half plane of the reflection zeros
    /// off the axis.
    Reflection,
    /// `first = auto | series | shunt` (realize two_port): the arm at the source.
    First,
}

/// A named option of a step: a quantity of a dimension, a flag (`= 1`), or one of a few words.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepOption {
    /// Which option.
    pub id: StepOptionId,
    /// The name, as written before `=` (and, with `-` for `_`, as the command line's flag).
    pub name: &'static str,
    /// The dimension of its value (dimensionless for a flag or a word).
    pub dimension: Dimension,
    /// Its unit as written in the documentation (empty for a flag or a word).
    pub unit: &'static str,
    /// The words its value may be, when it is a word (`analogy = force_current`); empty when it
    /// is a number.
    pub words: &'static [&'static str],
    /// What it means.
    pub doc: &'static str,
}

/// The words of the `analogy` option: `force_voltage` reads a mechanical impedance as
/// `Z_e = Z` ([`crate::domain::ElectricalMapping::ForceVoltage`]), `force_current` as `Z_e = 1/Z`
/// ([`crate::domain::ElectricalMapping::Mobility`]).
pub const ANALOGY_WORDS: &[&str] = &["force_voltage", "force_current"];

/// The named options of `realize`. The checker and the runner both read this table.
pub const REALIZE_OPTIONS: &[StepOption] = &[
    StepOption {
        id: StepOptionId::Kt,
        name: "kt",
        dimension: Dimension::new(1, 2, -2, -1, 0),
        unit: "N*m/A",
        words: &[],
        doc: "motor constant K_T: the electrical network shows Z_e = K_T^2 / Z",
    },
    StepOption {
        id: StepOptionId::Grounded,
        name: "grounded",
        dimension: Dimension::new(0, 0, 0, 0, 0),
        unit: "",
        words: &[],
        doc:
            "1 when the translational port's second terminal is the inertial frame (masses allowed)",
    },
    StepOption {
        id: StepOptionId::Analogy,
        name: "analogy",
        dimension: Dimension::new(0, 0, 0, 0, 0),
        unit: "",
        words: ANALOGY_WORDS,
        doc: "electrical reading without a motor constant: force_voltage (Z_e = Z, the default) \
              or force_current (Z_e = 1/Z, the dual network)",
    },
    StepOption {
        id: StepOptionId::Prefer,
        name: "prefer",
        dimension: Dimension::new(0, 0, 0, 0, 0),
        unit: "",
        words: &crate::methods::PREFER_NAMES,
        doc: "form minimal: what ranks the networks after the number of elements: inerters (the \
              default), reactive (inerters and springs), springs, dampers, or spread (the ratio \
              of largest to smallest value of each kind)",
    },
];

/// The named options of `reduce`. The checker and the runner both read this table.
pub const REDUCE_OPTIONS: &[StepOption] = &[StepOption {
    id: StepOptionId::StablePart,
    name: "stable_part",
    dimension: Dimension::new(0, 0, 0, 0, 0),
    unit: "",
    words: &[],
    doc: "1 to reduce the stable part only and keep the poles on or right of the imaginary axis",
}];

/// The words of the `reflection` option of `realize two_port`.
pub const REFLECTION_WORDS: &[&str] = &["left", "right"];
/// The words of the `first` option of `realize two_port`.
pub const FIRST_ARM_WORDS: &[&str] = &["auto", "series", "shunt"];

/// The options of `realize two_port` whose dimension is the same in every domain.
const TWO_PORT_WORD_OPTIONS: [StepOption; 2] = [
    StepOption {
        id: StepOptionId::Reflection,
        name: "reflection",
        dimension: Dimension::new(0, 0, 0, 0, 0),
        unit: "",
        words: REFLECTION_WORDS,
        doc: "the half plane of the reflection zeros off the jw axis: left (minimum phase, the default) or right",
    },
    StepOption {
        id: StepOptionId::First,
        name: "first",
        dimension: Dimension::new(0, 0, 0, 0, 0),
        unit: "",
        words: FIRST_ARM_WORDS,
        doc: "the arm at the source: auto (a shunt arm when possible, the default), series or shunt",
    },
];

/// The terminations of `realize two_port` in a domain: resistances (`Ohm`) in the electrical
/// domain, dampers (`N*s/m`, `N*m*s/rad`) in the mechanical ones, which the mobility analogy
/// reads as the resistances `R = 1/c`.
const fn two_port_table(dimension: Dimension, unit: &'static str) -> [StepOption; 4] {
    [
        StepOption {
            id: StepOptionId::Source,
            name: "source",
            dimension,
            unit,
            words: &[],
            doc: "the source's internal resistance R1 (a damper c1 = 1/R1 in a mechanical domain), required",
        },
        StepOption {
            id: StepOptionId::Load,
            name: "load",
            dimension,
            unit,
            words: &[],
            doc: "the load resistance R2 (a damper c2 = 1/R2 in a mechanical domain), required",
        },
        TWO_PORT_WORD_OPTIONS[0],
        TWO_PORT_WORD_OPTIONS[1],
    ]
}

/// The named options of `realize two_port` in the electrical domain (the default).
pub const TWO_PORT_OPTIONS: &[StepOption] = &two_port_table(Dimension::new(1, 2, -3, -2, 0), "Ohm");
/// The named options of `realize two_port` in the translational domain.
const TWO_PORT_OPTIONS_TRANSLATIONAL: &[StepOption] =
    &two_port_table(Dimension::new(1, 0, -1, 0, 0), "N*s/m");
/// The named options of `realize two_port` in the rotational domain.
const TWO_PORT_OPTIONS_ROTATIONAL: &[StepOption] =
    &two_port_table(Dimension::new(1, 2, -1, 0, -1), "N*m*s/rad");

/// The named options of `realize two_port` in `domain` (the terminations in its resistance
/// unit). The checker and the runner both read these tables.
pub fn two_port_options(domain: super::ast::Domain) -> &'static [StepOption] {
    match domain {
        super::ast::Domain::Translational => TWO_PORT_OPTIONS_TRANSLATIONAL,
        super::ast::Domain::Rotational => TWO_PORT_OPTIONS_ROTATIONAL,
        _ => TWO_PORT_OPTIONS,
    }
}

/// The `realize` option named `name`.
pub fn realize_option(name: &str) -> Option<&'static StepOption> {
    REALIZE_OPTIONS.iter().find(|o| o.name == name)
}

/// The `reduce` option named `name`.
pub fn reduce_option(name: &str) -> Option<&'static StepOption> {
    REDUCE_OPTIONS.iter().find(|o| o.name == name)
}

/// Which option of `plot` an entry of [`PLOT_OPTIONS`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlotOption {
    /// `from X`: the lowest frequency of a Bode plot or Nyquist diagram (rad/s).
    From,
    /// `to Y`: the highest frequency (rad/s) of a Bode plot or Nyquist diagram, or the end of a
    /// step response (s).
    To,
    /// `points N`: the number of logarithmically spaced frequencies.
    Points,
}

/// An option of `plot`: its word, the plot kinds that take it, and its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlotOptionSpec {
    /// Which option.
    pub id: PlotOption,
    /// The word, as written before its number.
    pub name: &'static str,
    /// The plot kinds that take it (`bode`, `nyquist`, `step`).
    pub kinds: &'static [&'static str],
    /// Its unit as written in the documentation, per kind where it differs.
    pub unit: &'static str,
    /// What it means.
    pub doc: &'static str,
}

/// The options of `plot`. The grammar's `plot_word`, the checker and the runner read this table.
pub const PLOT_OPTIONS: &[PlotOptionSpec] = &[
    PlotOptionSpec {
        id: PlotOption::From,
        name: "from",
        kinds: &["bode", "nyquist"],
        unit: "rad/s",
        doc: "the lowest frequency of the sweep (with `to`; default: a decade below the smallest pole or zero)",
    },
    PlotOptionSpec {
        id: PlotOption::To,
        name: "to",
        kinds: &["bode", "nyquist", "step"],
        unit: "rad/s (bode, nyquist), s (step)",
        doc: "the highest frequency of the sweep (with `from`), or the end time of a step response (default: eight time constants of the slowest pole)",
    },
    PlotOptionSpec {
        id: PlotOption::Points,
        name: "points",
        kinds: &["bode", "nyquist"],
        unit: "",
        doc: "the number of logarithmically spaced frequencies (default 400, at most 100000)",
    },
];

/// The `plot` option named `name`.
pub fn plot_option(name: &str) -> Option<&'static PlotOptionSpec> {
    PLOT_OPTIONS.iter().find(|o| o.name == name)
}

/// Which simulation an entry of [`SCENARIOS`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scenario {
    /// The full-sweep maneuver of table 2.
    FullSweep,
    /// The emergency-surfacing maneuver of table 2.
    EmergencySurfacing,
    /// Actuator designs in a seaway (report C.4-C.6).
    SeaState,
}

/// A scenario of `simulate`: its name and the spelling accepted for backward compatibility.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScenarioSpec {
    /// Which scenario.
    pub id: Scenario,
    /// The name (`full-sweep`).
    pub name: &'static str,
    /// An older spelling, accepted with a warning naming the new one (`full_sweep`).
    pub alias: &'static str,
    /// What it simulates.
    pub doc: &'static str,
}

/// The scenarios of `simulate`.
pub const SCENARIOS: &[ScenarioSpec] = &[
    ScenarioSpec {
        id: Scenario::FullSweep,
        name: "full-sweep",
        alias: "full_sweep",
        doc: "6-DOF submarine, stern planes swept over their full range (table 2)",
    },
    ScenarioSpec {
        id: Scenario::EmergencySurfacing,
        name: "emergency-surfacing",
        alias: "emergency_surfacing",
        doc: "6-DOF submarine, emergency surfacing (table 2)",
    },
    ScenarioSpec {
        id: Scenario::SeaState,
        name: "sea-state",
        alias: "sea_state",
        doc: "the flagship's actuator designs in a Pierson-Moskowitz sea (C.4-C.6)",
    },
];

/// The scenario named `name` (or spelled with its alias), and whether the alias was used.
pub fn scenario(name: &str) -> Option<(&'static ScenarioSpec, bool)> {
    SCENARIOS
        .iter()
        .find(|s| s.name == name)
        .map(|s| (s, false))
        .or_else(|| {
            SCENARIOS
                .iter()
                .find(|s| s.alias == name)
                .map(|s| (s, true))
        })
}

/// The function named `name`.
pub fn function(name: &str) -> Option<&'static BuiltinFunction> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

/// Names with a fixed meaning in every expression: the Laplace variable and infinity.
pub const RESERVED: &[&str] = &["s", "inf"];
