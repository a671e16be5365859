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
//!   eq. 39 (band-reject shaping filter); see `/work/shared/seed/NOTES.md` for the corrected
//!   forms.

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

/// The signature of a function usable in step expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltinFunction {
    /// The name.
    pub name: &'static str,
    /// Its arguments.
    pub params: Params,
    /// Whether the bare name, without arguments, is also accepted (`natural` alone means the
    /// natural response of the model being synthesized).
    pub bare: bool,
    /// What it means.
    pub doc: &'static str,
}

/// The functions of step expressions.
pub const FUNCTIONS: &[BuiltinFunction] = &[
    BuiltinFunction {
        name: "flow",
        params: Params::Item,
        bare: false,
        doc: "the flow at a junction, element or bond",
    },
    BuiltinFunction {
        name: "effort",
        params: Params::Item,
        bare: false,
        doc: "the effort at a junction, element or bond",
    },
    BuiltinFunction {
        name: "natural",
        params: Params::Item,
        bare: true,
        doc: "the natural response of a model, with its unknown element removed (Za = 0)",
    },
    BuiltinFunction {
        name: "bandreject",
        params: Params::Named(&["tau1", "tau2", "alpha", "n"]),
        bare: false,
        doc: "the band-reject filter of eq. 39, \
              [(s/(alpha tau1) + 1)(s/(tau2/alpha) + 1) / ((s/tau1 + 1)(s/tau2 + 1))]^n",
    },
];

/// The function named `name`.
pub fn function(name: &str) -> Option<&'static BuiltinFunction> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

/// Names with a fixed meaning in every expression: the Laplace variable and infinity.
pub const RESERVED: &[&str] = &["s", "inf"];
