//! Mapping realized networks into translational, rotational and electrical domains (layer 8).
//!
//! A [`Network`] is canonical: `R`, `L`, `C` elements whose impedances add in a series node and
//! whose admittances add in a parallel node. [`map`] reads it in a physical domain and returns a
//! [`Circuit`]: a tree of physical parts where [`Node::Series`] is a chain (the same through
//! variable, force, torque or current, flows through every member) and [`Node::Parallel`] is a set
//! of members between the same two points (the same across variable, velocity, angular velocity or
//! voltage).
//!
//! # Translational and rotational (force-velocity impedance analogy)
//! The impedance is `Z = F / v` (force over relative velocity across the two terminals), or
//! `Z = T / w` (torque over relative angular velocity). A damper of constant `c` has `Z = c`, a
//! spring of stiffness `k` has `Z = k / s` and an inerter of inertance `b` (Smith 2002) has
//! `Z = b s`. Mechanical elements connected in parallel share their velocity, so their impedances
//! add: a canonical *series* node becomes a mechanical *parallel* connection and vice versa.
//!
//! | canonical | translational | rotational |
//! | --- | --- | --- |
//! | `R` | damper `c = R` [N s/m] | rotary damper `c = R` [N m s/rad] |
//! | `L` | inerter `b = L` \[kg\] | rotary inerter `b = L` \[kg m^2\] |
//! | `C` | spring `k = 1/C` [N/m] | torsion spring `k = 1/C` [N m/rad] |
//!
//! The inerter is what makes every network two-terminal. A *mass* is an inerter with one terminal
//! on the inertial frame, so it is used only when the port's second terminal `n` is the frame
//! ([`Frame::Grounded`]) and the inerter ends on it (it spans the port, or it is the last member of
//! a chain that ends at `n`). An inerter inside the network multiplies a
//! *relative* acceleration and stays an inerter: in the report's eq. 54 the term `m21 s` is such
//! an inerter, not a mass (errata E10). The report gives damper constants in N/s; they are
//! N s/m, and the rotational ones N m s/rad (errata E9).
//!
//! # Electrical
//! - [`ElectricalMapping::Impedance`] (a function that is itself an electrical impedance) and
//!   [`ElectricalMapping::ForceVoltage`] (a mechanical impedance read by the force-voltage
//!   analogy): `Z_e = Z`, the same topology, `R`, `L = L`, `C = C`. The two differ only in the
//!   words of the port relation: the analogy is named only where one applies.
//! - [`ElectricalMapping::Mobility`] (the force-current analogy): `Z_e = 1 / Z`, the dual network:
//!   series and parallel swap, a damper `c` becomes `R = 1/c`, a spring `k` an inductor `L = 1/k`,
//!   an inerter `b` a capacitor `C = b`; mechanical parallel stays electrical parallel.
//! - [`ElectricalMapping::Motor`] (behind a motor modelled as a gyrator of constant `K_T`): the
//!   gyrator turns the mechanical impedance `Z` into `Z_e = K_T^2 / Z` at its electrical port, so the
//!   electrical network is the dual scaled by `K_T^2`: `R = K_T^2 / c`, `L = K_T^2 / k`,
//!   `C = b / K_T^2`. For the report's eq. 54 this gives `Z_e = R_a || (L + R_b + (C || R_c))` with
//!   `R_a = K_T^2/b11`, `L = K_T^2/k12`, `R_b = K_T^2/b12`, `C = m21/K_T^2`, `R_c = K_T^2/b21`.
//!   The report's eq. 58 swaps the names `m12`/`k21` and inverts the scaling: it is wrong
//!   (errata E6); eq. 57's "Z" matrices are transmission matrices (item 7).
//!
//! A Brune section (coupled inductors) exists only in the electrical impedance reading: its T has
//! no series-parallel dual, and its mechanical counterpart (a lever with inerters) is not drawn.
//! [`map`] refuses it elsewhere with [`DomainError::NoCounterpart`]; Bott-Duffin realizations are
//! transformerless and map into every domain.
//!
//! # References
//! - M. C. Smith, "Synthesis of mechanical networks: the inerter", IEEE Trans. Automatic Control
//!   47 (2002), 1648-1662.
//! - F. A. Firestone, "A new analogy between mechanical and electrical systems", J. Acoust. Soc.
//!   Am. 4 (1933) (the mobility analogy).
//! - D. C. Karnopp, D. L. Margolis, R. C. Rosenberg, "System Dynamics", Wiley (gyrators).

use crate::number::{fmt_value, Rational};
use crate::realization::network::{ElementKind, Exactness, Network};
use num_complex::Complex64;
use num_traits::{One, Signed};
use std::collections::BTreeMap;
use std::fmt;

/// Whether the port's second terminal is the inertial frame (mechanical domains).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// Both port terminals move: every `b s` term is an inerter.
    Floating,
    /// The port's second terminal is the inertial frame (ground): an inerter spanning the port is
    /// drawn as a mass.
    Grounded,
}

/// How an impedance is read as an electrical network.
#[derive(Debug, Clone, PartialEq)]
pub enum ElectricalMapping {
    /// `Z_e = Z` for an electrical impedance to begin with.
    Impedance,
    /// `Z_e = Z` for a mechanical impedance read by the force-voltage analogy (force as voltage,
    /// velocity as current): the same network as [`ElectricalMapping::Impedance`].
    ForceVoltage,
    /// `Z_e = 1 / Z` (force-current, mobility analogy).
    Mobility,
    /// `Z_e = K_T^2 / Z` behind a motor gyrator of constant `K_T` [N m/A].
    Motor {
        /// The gyrator (torque) constant, positive.
        kt: Rational,
    },
}

/// The physical domain a network is read in.
#[derive(Debug, Clone, PartialEq)]
pub enum Domain {
    /// Forces and velocities: dampers, springs, inerters (masses at a grounded port).
    Translational {
        /// Whether the port's second terminal is the frame.
        frame: Frame,
    },
    /// Torques and angular velocities: rotary dampers, torsion springs, rotary inerters.
    Rotational,
    /// Voltages and currents: resistors, inductors, capacitors.
    Electrical {
        /// How the impedance becomes an electrical impedance.
        mapping: ElectricalMapping,
    },
}

impl Domain {
    /// A short name: `translational`, `rotational` or `electrical`.
    pub fn name(&self) -> &'static str {
        match self {
            Domain::Translational { .. } => "translational",
            Domain::Rotational => "rotational",
            Domain::Electrical { .. } => "electrical",
        }
    }

    /// Whether the domain is mechanical.
    pub fn is_mechanical(&self) -> bool {
        !matches!(self, Domain::Electrical { .. })
    }

    /// The relation between the realized function `Z` and the circuit's port, in words.
    pub fn port_relation(&self) -> String {
        match self {
            Domain::Translational { .. } => "Z = F / v (force-velocity impedance analogy)".into(),
            Domain::Rotational => "Z = T / ω (torque over angular velocity)".into(),
            Domain::Electrical { mapping } => match mapping {
                ElectricalMapping::Impedance => "Z_e = Z (an electrical impedance)".into(),
                ElectricalMapping::ForceVoltage => "Z_e = Z (force-voltage analogy)".into(),
                ElectricalMapping::Mobility => "Z_e = 1 / Z (force-current analogy)".into(),
                ElectricalMapping::Motor { kt } => format!(
                    "Z_e = K_T^2 / Z behind a motor gyrator, K_T = {} N m/A",
                    fmt_value(kt)
                ),
            },
        }
    }
}

/// A physical part kind, with its JSON name and SI unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PartKind {
    /// Resistor \[ohm\].
    Resistor,
    /// Inductor \[H\].
    Inductor,
    /// Capacitor \[F\].
    Capacitor,
    /// Translational damper [N s/m].
    Damper,
    /// Translational spring [N/m].
    Spring,
    /// Translational inerter \[kg\].
    Inerter,
    /// Mass \[kg\], one terminal on the inertial frame.
    Mass,
    /// Rotary damper [N m s/rad].
    RotaryDamper,
    /// Torsion spring [N m/rad].
    TorsionSpring,
    /// Rotary inerter [kg m^2].
    RotaryInerter,
}

impl PartKind {
    /// The `kind` string of the JSON output.
    pub fn json_kind(self) -> &'static str {
        match self {
            PartKind::Resistor => "R",
            PartKind::Inductor => "L",
            PartKind::Capacitor => "C",
            PartKind::Damper => "damper",
            PartKind::Spring => "spring",
            PartKind::Inerter => "inerter",
            PartKind::Mass => "mass",
            PartKind::RotaryDamper => "rotary_damper",
            PartKind::TorsionSpring => "torsion_spring",
            PartKind::RotaryInerter => "rotary_inerter",
        }
    }

    /// The SI unit of the value.
    pub fn unit(self) -> &'static str {
        match self {
            PartKind::Resistor => "Ohm",
            PartKind::Inductor => "H",
            PartKind::Capacitor => "F",
            PartKind::Damper => "N s/m",
            PartKind::Spring => "N/m",
            PartKind::Inerter | PartKind::Mass => "kg",
            PartKind::RotaryDamper => "N m s/rad",
            PartKind::TorsionSpring => "N m/rad",
            PartKind::RotaryInerter => "kg m^2",
        }
    }

    /// The prefix of generated part names (`R1`, `c2`, `k1`, `b1`, `m1`).
    pub fn prefix(self) -> &'static str {
        match self {
            PartKind::Resistor => "R",
            PartKind::Inductor => "L",
            PartKind::Capacitor => "C",
            PartKind::Damper | PartKind::RotaryDamper => "c",
            PartKind::Spring | PartKind::TorsionSpring => "k",
            PartKind::Inerter | PartKind::RotaryInerter => "b",
            PartKind::Mass => "m",
        }
    }

    /// A human name (`damper`, `rotary inerter`).
    pub fn noun(self) -> &'static str {
        match self {
            PartKind::Resistor => "resistor",
            PartKind::Inductor => "inductor",
            PartKind::Capacitor => "capacitor",
            PartKind::Damper => "damper",
            PartKind::Spring => "spring",
            PartKind::Inerter => "inerter",
            PartKind::Mass => "mass",
            PartKind::RotaryDamper => "rotary damper",
            PartKind::TorsionSpring => "torsion spring",
            PartKind::RotaryInerter => "rotary inerter",
        }
    }

    /// The part's own impedance at `s` in its own domain variables (through/across for mechanical,
    /// `V/I` for electrical): damper `c`, spring `k/s`, inerter and mass `b s`; `R`, `L s`, `1/(C s)`.
    pub fn impedance_at(self, value: f64, s: Complex64) -> Complex64 {
        let one = Complex64::new(1.0, 0.0);
        match self {
            PartKind::Resistor | PartKind::Damper | PartKind::RotaryDamper => {
                Complex64::new(value, 0.0)
            }
            PartKind::Inductor | PartKind::Inerter | PartKind::Mass | PartKind::RotaryInerter => {
                s * value
            }
            PartKind::Capacitor => one / (s * value),
            PartKind::Spring | PartKind::TorsionSpring => Complex64::new(value, 0.0) / s,
        }
    }
}

/// Which end of a coupled inductor carries the polarity dot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dot {
    /// The dot is at the terminal drawn on the left (the first node of the netlist line).
    Left,
    /// The dot is at the terminal drawn on the right.
    Right,
}

/// A physical part with a name, a positive exact value and its unit (from its kind).
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Generated name, unique in the circuit.
    pub name: String,
    /// What the part is.
    pub kind: PartKind,
    /// Its value in the kind's SI unit.
    pub value: Rational,
    /// For a coupled inductor, which end carries the dot.
    pub dot: Option<Dot>,
    /// How exactly the value is known (an irrational value is stored as its nearest `f64`).
    pub exactness: Exactness,
}

/// A node of a circuit tree in the physical sense of its domain.
#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    /// One part.
    Part(Part),
    /// A chain: the same through variable in every member.
    Series(Vec<Node>),
    /// Members between the same two points: the same across variable.
    Parallel(Vec<Node>),
}

/// Two perfectly coupled inductors (coupling coefficient 1), as in a Brune section.
#[derive(Debug, Clone, PartialEq)]
pub struct Coupling {
    /// Name of the primary inductor.
    pub primary: String,
    /// Name of the secondary inductor.
    pub secondary: String,
    /// Mutual inductance `M` \[H\] with `M^2 = Lp Ls`.
    pub mutual: Rational,
    /// Turns ratio `n = M / Lp` of the equivalent ideal transformer.
    pub turns_ratio: Rational,
}

/// A network read in a physical domain, ready for the emitters.
#[derive(Debug, Clone, PartialEq)]
pub struct Circuit {
    /// The domain and mapping.
    pub domain: Domain,
    /// The tree of parts between the two port terminals `p` and `n`.
    pub root: Node,
    /// Magnetic couplings between inductors (Brune sections).
    pub couplings: Vec<Coupling>,
    /// Explanations of choices made while mapping (masses, inerters, analogies).
    pub notes: Vec<String>,
}

/// Errors from mapping a network into a domain.
#[derive(Debug, Clone, PartialEq)]
pub enum DomainError {
    /// A part of the network has no counterpart in the domain.
    NoCounterpart {
        /// The domain asked for.
        domain: &'static str,
        /// What has no counterpart.
        what: String,
    },
    /// The motor constant must be positive.
    NonPositiveKt {
        /// The value given.
        kt: String,
    },
    /// An element value is not positive (a realization never produces one; this guards the map).
    NonPositiveElement {
        /// The element symbol and value.
        element: String,
    },
    /// The network is an open or short circuit, which has no dual.
    Degenerate {
        /// Which.
        what: &'static str,
    },
}

impl fmt::Display for DomainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DomainError::NoCounterpart { domain, what } => {
                write!(f, "{what} has no counterpart in the {domain} domain (use bott_duffin for a transformerless network)")
            }
            DomainError::NonPositiveKt { kt } => {
                write!(f, "the motor constant K_T must be positive, got {kt}")
            }
            DomainError::NonPositiveElement { element } => {
                write!(f, "element {element} is not positive")
            }
            DomainError::Degenerate { what } => write!(f, "a {what} has no dual network"),
        }
    }
}

impl std::error::Error for DomainError {}

/// Maps a canonical network into a physical domain (see the module documentation).
///
/// `Z = 3 + 2/s`, a resistance in series with a capacitance `1/2`, is a damper `c = 3` beside a
/// spring `k = 2` in the translational domain (mechanical impedances add in parallel), and behind
/// a motor of constant `K_T = 2` the dual network scaled by `K_T^2 = 4`: `R = 4/3` in parallel
/// with `L = 2`:
///
/// ```
/// use cauer::domain::{map, Domain, ElectricalMapping, Frame, Node, PartKind};
/// use cauer::number::{rat, ratio};
/// use cauer::realization::Network;
/// use num_complex::Complex64;
///
/// let z = Network::series(vec![Network::r(rat(3)), Network::c(ratio(1, 2))]);
/// let mech = map(&z, &Domain::Translational { frame: Frame::Floating }).unwrap();
/// assert!(matches!(mech.root, Node::Parallel(_)));
/// let parts: Vec<_> = mech.root.parts().iter().map(|p| (p.kind, p.value.clone())).collect();
/// assert_eq!(parts, [(PartKind::Damper, rat(3)), (PartKind::Spring, rat(2))]);
///
/// let motor = Domain::Electrical { mapping: ElectricalMapping::Motor { kt: rat(2) } };
/// let elec = map(&z, &motor).unwrap();
/// let parts: Vec<_> = elec.root.parts().iter().map(|p| (p.kind, p.value.clone())).collect();
/// assert_eq!(parts, [(PartKind::Resistor, ratio(4, 3)), (PartKind::Inductor, rat(2))]);
/// // At s = j: Z_e = 4 / Z(j) = 4 / (3 - 2j).
/// let s = Complex64::new(0.0, 1.0);
/// let expect = Complex64::new(4.0, 0.0) / Complex64::new(3.0, -2.0);
/// assert!((elec.port_impedance_at(s) - expect).norm() < 1e-12);
/// ```
pub fn map(network: &Network, domain: &Domain) -> Result<Circuit, DomainError> {
    if let Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt },
    } = domain
    {
        if !kt.is_positive() {
            return Err(DomainError::NonPositiveKt {
                kt: crate::number::format_rational(kt),
            });
        }
    }
    let mut notes = Vec::new();
    let mut couplings = Vec::new();
    let mut builder = Builder {
        domain,
        counters: BTreeMap::new(),
        couplings: &mut couplings,
        notes: &mut notes,
    };
    let root = builder.node(network, true)?;
    let mut inerters_inside = 0usize;
    let mut masses = 0usize;
    count_kinds(&root, &mut inerters_inside, &mut masses);
    match domain {
        Domain::Translational { frame } => {
            notes.push("force-velocity impedance analogy: Z = F/v, so impedances add across mechanical elements in parallel".into());
            match frame {
                Frame::Floating => {
                    if inerters_inside > 0 {
                        notes.push("both port terminals move, so every b s term is an inerter (a two-terminal element on a relative acceleration), not a mass".into());
                    }
                }
                Frame::Grounded => {
                    if masses > 0 {
                        notes.push("the port's second terminal is the inertial frame: an inerter with a terminal on it is a mass".into());
                    }
                    if inerters_inside > 0 {
                        notes.push("inerters between two moving points multiply a relative acceleration and cannot be masses".into());
                    }
                }
            }
        }
        Domain::Rotational => {
            notes.push("torque-angular velocity impedance analogy: Z = T/w; rotary inerters are flywheels driven through a ball screw or gear".into());
        }
        Domain::Electrical { mapping } => match mapping {
            ElectricalMapping::Impedance => notes.push("electrical impedance Z_e = Z: the canonical topology".into()),
            ElectricalMapping::ForceVoltage => notes.push("electrical impedance Z_e = Z: same topology (force-voltage analogy)".into()),
            ElectricalMapping::Mobility => notes.push("force-current analogy Z_e = 1/Z: the dual network (R = 1/c, L = 1/k, C = b)".into()),
            ElectricalMapping::Motor { .. } => notes.push("behind a motor gyrator: Z_e = K_T^2/Z, the dual network scaled by K_T^2 (R = K_T^2/c, L = K_T^2/k, C = b/K_T^2)".into()),
        },
    }
    Ok(Circuit {
        domain: domain.clone(),
        root,
        couplings,
        notes,
    })
}

fn count_kinds(node: &Node, inerters: &mut usize, masses: &mut usize) {
    match node {
        Node::Part(p) => match p.kind {
            PartKind::Inerter => *inerters += 1,
            PartKind::Mass => *masses += 1,
            _ => {}
        },
        Node::Series(c) | Node::Parallel(c) => {
            c.iter().for_each(|x| count_kinds(x, inerters, masses))
        }
    }
}

struct Builder<'a> {
    domain: &'a Domain,
    counters: BTreeMap<PartKind, usize>,
    couplings: &'a mut Vec<Coupling>,
    notes: &'a mut Vec<String>,
}

impl Builder<'_> {
    fn part_with(
        &mut self,
        kind: PartKind,
        value: Rational,
        exactness: Exactness,
        dot: Option<Dot>,
    ) -> Node {
        let n = self.counters.entry(kind).or_insert(0);
        *n += 1;
        // An algebraic value is re-rounded from its exact form after the domain's scaling.
        let value = match &exactness {
            Exactness::Algebraic(a) => {
                crate::poly::algebraic::RealNumber::Algebraic((**a).clone()).rounded()
            }
            _ => value,
        };
        Node::Part(Part {
            name: format!("{}{}", kind.prefix(), n),
            kind,
            value,
            dot,
            exactness,
        })
    }

    /// Whether the canonical topology is dualized (series and parallel swap) in this domain.
    fn dualizes(&self) -> bool {
        match self.domain {
            Domain::Translational { .. } | Domain::Rotational => true,
            Domain::Electrical { mapping } => !matches!(
                mapping,
                ElectricalMapping::Impedance | ElectricalMapping::ForceVoltage
            ),
        }
    }

    /// `on_frame`: the node's right terminal is the port terminal `n` (the inertial frame at a
    /// grounded port), which decides whether an inerter may be a mass.
    fn node(&mut self, n: &Network, on_frame: bool) -> Result<Node, DomainError> {
        match n {
            Network::Element(e) => {
                if !e.value.is_positive() {
                    return Err(DomainError::NonPositiveElement {
                        element: format!(
                            "{}={}",
                            e.kind.symbol(),
                            crate::number::format_rational(&e.value)
                        ),
                    });
                }
                let v = e.value.clone();
                let one = Rational::one();
                let ex = &e.exactness;
                // The value maps as v, c / v or c v: the exactness follows.
                let same = |b: &mut Self, k: PartKind| b.part_with(k, v.clone(), ex.clone(), None);
                let recip = |b: &mut Self, k: PartKind, c: &Rational| {
                    b.part_with(k, c / &v, ex.reciprocal_scaled(c), None)
                };
                let scaled = |b: &mut Self, k: PartKind, c: &Rational| {
                    b.part_with(k, c * &v, ex.scaled(c), None)
                };
                Ok(match (self.domain, e.kind) {
                    (Domain::Translational { frame }, k) => match k {
                        ElementKind::Resistance => same(self, PartKind::Damper),
                        ElementKind::Capacitance => recip(self, PartKind::Spring, &one),
                        ElementKind::Inductance => {
                            if *frame == Frame::Grounded && on_frame {
                                same(self, PartKind::Mass)
                            } else {
                                same(self, PartKind::Inerter)
                            }
                        }
                    },
                    (Domain::Rotational, k) => match k {
                        ElementKind::Resistance => same(self, PartKind::RotaryDamper),
                        ElementKind::Capacitance => recip(self, PartKind::TorsionSpring, &one),
                        ElementKind::Inductance => same(self, PartKind::RotaryInerter),
                    },
                    (Domain::Electrical { mapping }, k) => match mapping {
                        ElectricalMapping::Impedance | ElectricalMapping::ForceVoltage => match k {
                            ElementKind::Resistance => same(self, PartKind::Resistor),
                            ElementKind::Inductance => same(self, PartKind::Inductor),
                            ElementKind::Capacitance => same(self, PartKind::Capacitor),
                        },
                        ElectricalMapping::Mobility => match k {
                            ElementKind::Resistance => recip(self, PartKind::Resistor, &one),
                            ElementKind::Inductance => same(self, PartKind::Capacitor),
                            ElementKind::Capacitance => same(self, PartKind::Inductor),
                        },
                        ElectricalMapping::Motor { kt } => {
                            let kt2 = kt * kt;
                            match k {
                                ElementKind::Resistance => recip(self, PartKind::Resistor, &kt2),
                                ElementKind::Inductance => {
                                    scaled(self, PartKind::Capacitor, &(&one / &kt2))
                                }
                                ElementKind::Capacitance => scaled(self, PartKind::Inductor, &kt2),
                            }
                        }
                    },
                })
            }
            Network::Series(parts) | Network::Parallel(parts) => {
                let is_series = matches!(n, Network::Series(_));
                if parts.is_empty() && self.dualizes() {
                    return Err(DomainError::Degenerate {
                        what: if is_series {
                            "short circuit"
                        } else {
                            "open circuit"
                        },
                    });
                }
                // A canonical series node maps to a physical parallel one when the domain dualizes.
                // Members of a parallel connection share the node's terminals; in a chain only the
                // last member ends on the node's right terminal.
                let physical_series = is_series != self.dualizes();
                let mut children = Vec::with_capacity(parts.len());
                let last = parts.len().saturating_sub(1);
                for (i, p) in parts.iter().enumerate() {
                    children.push(self.node(p, on_frame && (!physical_series || i == last))?);
                }
                Ok(if physical_series {
                    Node::Series(children)
                } else {
                    Node::Parallel(children)
                })
            }
            Network::Brune(b) => {
                if self.domain
                    != (&Domain::Electrical {
                        mapping: ElectricalMapping::Impedance,
                    })
                {
                    return Err(DomainError::NoCounterpart {
                        domain: self.domain.name(),
                        what: "a brune section (coupled inductors)".into(),
                    });
                }
                // Lp from the port terminal to the junction x; from x the capacitor C2 to the
                // return rail in parallel with Ls followed by the load. The T-equivalent of the pair
                // has arms Lp - M = L1, Ls - M = L3 and M = L2 in the shunt (see `network`).
                let ex = if b.rounded {
                    Exactness::Rounded
                } else {
                    Exactness::Exact
                };
                let lp =
                    self.part_with(PartKind::Inductor, b.primary(), ex.clone(), Some(Dot::Left));
                let c2 = self.part_with(PartKind::Capacitor, b.c2.clone(), ex.clone(), None);
                let ls = self.part_with(PartKind::Inductor, b.secondary(), ex, Some(Dot::Right));
                let load = self.node(&b.load, false)?;
                let name = |x: &Node| match x {
                    Node::Part(p) => p.name.clone(),
                    _ => unreachable!(),
                };
                self.couplings.push(Coupling {
                    primary: name(&lp),
                    secondary: name(&ls),
                    mutual: b.mutual(),
                    turns_ratio: b.turns_ratio(),
                });
                self.notes.push(format!(
                    "brune section: {} and {} are perfectly coupled (k = 1, M = {} H), equivalently {} H and an ideal transformer 1:{}",
                    name(&lp),
                    name(&ls),
                    fmt_value(&b.mutual()),
                    fmt_value(&b.primary()),
                    fmt_value(&b.turns_ratio())
                ));
                let tail = flatten(Node::Series(vec![ls, load]));
                Ok(Node::Series(vec![lp, Node::Parallel(vec![c2, tail])]))
            }
        }
    }
}

fn flatten(n: Node) -> Node {
    match n {
        Node::Series(c) => {
            let mut out = Vec::new();
            for x in c {
                match x {
                    Node::Series(i) => out.extend(i),
                    o => out.push(o),
                }
            }
            Node::Series(out)
        }
        o => o,
    }
}

impl Node {
    /// The parts in depth-first order.
    pub fn parts(&self) -> Vec<&Part> {
        let mut out = Vec::new();
        self.collect(&mut out);
        out
    }

    fn collect<'a>(&'a self, out: &mut Vec<&'a Part>) {
        match self {
            Node::Part(p) => out.push(p),
            Node::Series(c) | Node::Parallel(c) => c.iter().for_each(|x| x.collect(out)),
        }
    }
}

impl Circuit {
    /// The port impedance of the circuit in its own domain variables at `s`, ignoring couplings
    /// (use [`Circuit::couplings`] being empty to know it is exact). For a mechanical circuit this
    /// is `F/v` (or `T/w`); for an electrical one `V/I`.
    pub fn port_impedance_at(&self, s: Complex64) -> Complex64 {
        fn z(n: &Node, s: Complex64, mech: bool) -> Complex64 {
            let one = Complex64::new(1.0, 0.0);
            match n {
                Node::Part(p) => p
                    .kind
                    .impedance_at(crate::number::rational_to_f64(&p.value), s),
                // A mechanical chain shares its through variable (force), so its impedances combine
                // like electrical parallel elements; members in mechanical parallel share the
                // velocity and their impedances add.
                Node::Series(c) | Node::Parallel(c) => {
                    let adds = matches!(n, Node::Series(_)) != mech;
                    if adds {
                        c.iter().map(|x| z(x, s, mech)).sum()
                    } else {
                        one / c.iter().map(|x| one / z(x, s, mech)).sum::<Complex64>()
                    }
                }
            }
        }
        z(&self.root, s, self.domain.is_mechanical())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, ratio};

    fn port(c: &Circuit, w: f64) -> Complex64 {
        c.port_impedance_at(Complex64::new(0.0, w))
    }

    /// `R(2) + (L(3) || C(1/5))`.
    fn sample() -> Network {
        Network::series(vec![
            Network::r(rat(2)),
            Network::parallel(vec![Network::l(rat(3)), Network::c(ratio(1, 5))]),
        ])
    }

    #[test]
    fn every_mapping_shows_the_stated_port_impedance() {
        let n = sample();
        let kt = rat(7);
        for w in [0.1, 1.0, 2.5, 30.0] {
            let z = n.impedance_at(Complex64::new(0.0, w));
            let one = Complex64::new(1.0, 0.0);
            let cases = [
                (
                    Domain::Translational {
                        frame: Frame::Floating,
                    },
                    z,
                ),
                (Domain::Rotational, z),
                (
                    Domain::Electrical {
                        mapping: ElectricalMapping::Impedance,
                    },
                    z,
                ),
                (
                    Domain::Electrical {
                        mapping: ElectricalMapping::Mobility,
                    },
                    one / z,
                ),
                (
                    Domain::Electrical {
                        mapping: ElectricalMapping::Motor { kt: kt.clone() },
                    },
                    Complex64::new(49.0, 0.0) / z,
                ),
            ];
            for (d, want) in cases {
                let c = map(&n, &d).unwrap();
                let got = port(&c, w);
                assert!(
                    (got - want).norm() <= 1e-12 * want.norm(),
                    "{d:?} at {w}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn mechanical_topology_is_the_dual_and_units_are_si() {
        let c = map(
            &sample(),
            &Domain::Translational {
                frame: Frame::Floating,
            },
        )
        .unwrap();
        // Canonical series = mechanical parallel: the damper is across the port.
        let Node::Parallel(top) = &c.root else {
            panic!("{:?}", c.root)
        };
        let Node::Part(d) = &top[0] else { panic!() };
        assert_eq!(
            (d.kind, d.kind.unit(), d.value.clone()),
            (PartKind::Damper, "N s/m", rat(2))
        );
        let Node::Series(chain) = &top[1] else {
            panic!()
        };
        let kinds: Vec<_> = chain
            .iter()
            .map(|x| match x {
                Node::Part(p) => (p.kind, p.value.clone()),
                _ => panic!(),
            })
            .collect();
        assert_eq!(
            kinds,
            vec![(PartKind::Inerter, rat(3)), (PartKind::Spring, rat(5))]
        );
        let r = map(&sample(), &Domain::Rotational).unwrap();
        let units: Vec<_> = r.root.parts().iter().map(|p| p.kind.unit()).collect();
        assert_eq!(units, vec!["N m s/rad", "kg m^2", "N m/rad"]);
    }

    #[test]
    fn a_mass_only_across_a_grounded_port() {
        // L(1) + R(1): in mechanical terms an inerter and a damper both across the port.
        let n = Network::series(vec![Network::l(rat(1)), Network::r(rat(1))]);
        let floating = map(
            &n,
            &Domain::Translational {
                frame: Frame::Floating,
            },
        )
        .unwrap();
        assert!(floating
            .root
            .parts()
            .iter()
            .any(|p| p.kind == PartKind::Inerter));
        let grounded = map(
            &n,
            &Domain::Translational {
                frame: Frame::Grounded,
            },
        )
        .unwrap();
        assert!(grounded
            .root
            .parts()
            .iter()
            .any(|p| p.kind == PartKind::Mass));
        assert!(grounded.notes.iter().any(|s| s.contains("inertial frame")));
        // Inside a chain an inerter stays an inerter even at a grounded port (errata E10).
        let chain = Network::parallel(vec![Network::l(rat(1)), Network::r(rat(1))]);
        let g = map(
            &chain,
            &Domain::Translational {
                frame: Frame::Grounded,
            },
        )
        .unwrap();
        assert!(g.root.parts().iter().all(|p| p.kind != PartKind::Mass));
    }

    #[test]
    fn brune_sections_only_in_the_electrical_impedance_reading() {
        let b = Network::Brune(Box::new(crate::realization::BruneSection {
            l1: ratio(1, 2),
            l2: ratio(1, 2),
            l3: ratio(-1, 4),
            c2: rat(1),
            load: Network::r(ratio(1, 4)),
            rounded: false,
        }));
        assert!(map(
            &b,
            &Domain::Electrical {
                mapping: ElectricalMapping::Impedance
            }
        )
        .is_ok());
        for d in [
            Domain::Rotational,
            Domain::Electrical {
                mapping: ElectricalMapping::Mobility,
            },
        ] {
            let e = map(&b, &d).unwrap_err();
            assert!(matches!(e, DomainError::NoCounterpart { .. }), "{e}");
        }
        let e = map(
            &b,
            &Domain::Electrical {
                mapping: ElectricalMapping::Motor { kt: rat(0) },
            },
        )
        .unwrap_err();
        assert!(matches!(e, DomainError::NonPositiveKt { .. }));
    }
}

/// Why [`realize_in`] failed.
#[derive(Debug, Clone, PartialEq)]
pub enum RealizeInError {
    /// The realization method failed.
    Realization(crate::realization::RealizationError),
    /// The network has no reading in the domain.
    Domain(DomainError),
    /// The estimated cost of the method is above [`crate::limits::MAX_REALIZATION_COST`].
    TooLarge(crate::limits::LimitExceeded),
    /// A coefficient of the function or a value of the network is beyond the range of `f64`
    /// (its magnitude above about 1.8e308 or below about 2.2e-308), so that it would be printed
    /// as `inf` or `0`.
    OutOfRange {
        /// What, with its value abbreviated for a person: `element R1 = ~1.0e400`.
        what: String,
        /// The exact value, in full (`num/den` or an integer).
        exact: String,
    },
}

impl fmt::Display for RealizeInError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RealizeInError::Realization(_) => write!(f, "the realization failed"),
            RealizeInError::Domain(_) => write!(f, "mapping the network into the domain failed"),
            RealizeInError::TooLarge(l) => write!(f, "{l}"),
            RealizeInError::OutOfRange { what, .. } => write!(
                f,
                "{what} is beyond the range of f64 (1e-308 to 1e308 in magnitude): rescale the \
                 function (another unit, or a per-unit value)"
            ),
        }
    }
}

/// Whether a nonzero exact value survives the conversion to `f64` (neither `inf` nor `0`).
fn in_f64_range(x: &crate::number::Rational) -> bool {
    use num_traits::Zero;
    if x.is_zero() {
        return true;
    }
    let v = crate::number::rational_to_f64(x);
    v.is_finite() && v != 0.0 && v.abs() >= f64::MIN_POSITIVE
}

/// Refuses a function whose realization by `method` would cost more than the limit, or with a
/// coefficient beyond `f64` (see [`RealizeInError`]).
fn check_realizable_size(
    z: &crate::poly::RationalFunction<crate::number::Rational>,
    method: crate::realization::Method,
) -> Result<(), RealizeInError> {
    crate::realization::cost::check_realization_cost(z, method)
        .map_err(RealizeInError::TooLarge)?;
    for (which, p) in [("numerator", z.num()), ("denominator", z.den())] {
        for (k, c) in p.ascending().iter().enumerate() {
            if !in_f64_range(c) {
                return Err(RealizeInError::OutOfRange {
                    what: format!(
                        "the coefficient of s^{k} in the {which}, {}",
                        crate::number::abbreviate(c)
                    ),
                    exact: crate::number::format_rational(c),
                });
            }
        }
    }
    Ok(())
}

/// Refuses a circuit with a value beyond `f64` (a huge motor constant makes `K_T^2 / c`
/// overflow; a tiny one underflows).
fn check_circuit_range(circuit: &Circuit) -> Result<(), RealizeInError> {
    for p in circuit.root.parts() {
        if !in_f64_range(&p.value) {
            return Err(RealizeInError::OutOfRange {
                what: format!(
                    "element {} = {}",
                    p.name,
                    crate::number::abbreviate(&p.value)
                ),
                exact: crate::number::format_rational(&p.value),
            });
        }
    }
    for c in &circuit.couplings {
        if !in_f64_range(&c.mutual) || !in_f64_range(&c.turns_ratio) {
            return Err(RealizeInError::OutOfRange {
                what: format!(
                    "the coupling of {} and {} (M = {})",
                    c.primary,
                    c.secondary,
                    crate::number::abbreviate(&c.mutual)
                ),
                exact: crate::number::format_rational(&c.mutual),
            });
        }
    }
    Ok(())
}

impl std::error::Error for RealizeInError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RealizeInError::Realization(e) => Some(e),
            RealizeInError::Domain(e) => Some(e),
            RealizeInError::TooLarge(_) => None,
            RealizeInError::OutOfRange { .. } => None,
        }
    }
}

/// Realizes `z` with `method` and reads it in `domain`. [`Method::Auto`] prefers the fewest
/// elements for a plain electrical network and transformerless networks otherwise (a
/// mechanical network has no ideal transformer to spare).
///
/// [`Method::Auto`]: crate::realization::Method::Auto
pub fn realize_in(
    z: &crate::poly::RationalFunction<crate::number::Rational>,
    method: crate::realization::Method,
    domain: &Domain,
) -> Result<(crate::realization::Realization, Circuit), RealizeInError> {
    use crate::realization::{self, auto, Method};
    check_realizable_size(z, method)?;
    let plain_electrical = matches!(
        domain,
        Domain::Electrical {
            mapping: ElectricalMapping::Impedance
        }
    );
    let realization = if method == Method::Auto {
        let pref = if plain_electrical {
            auto::Preference::Fewest
        } else {
            auto::Preference::Transformerless
        };
        auto::auto(z, pref)
    } else {
        realization::realize(z, method)
    }
    .map_err(RealizeInError::Realization)?;
    let circuit = map(&realization.network, domain).map_err(RealizeInError::Domain)?;
    check_circuit_range(&circuit)?;
    Ok((realization, circuit))
}

/// `form minimal` with options ([`crate::realization::minimal`]): the best series-parallel
/// alternative read in `domain`, with the whole report of the search.
pub fn realize_minimal_in(
    z: &crate::poly::RationalFunction<crate::number::Rational>,
    options: &crate::realization::minimal::MinimalOptions,
    domain: &Domain,
) -> Result<
    (
        crate::realization::Realization,
        Circuit,
        crate::realization::minimal::MinimalReport,
    ),
    RealizeInError,
> {
    check_realizable_size(z, crate::realization::Method::Minimal)?;
    let (realization, report) = crate::realization::minimal::minimal_realization(z, options)
        .map_err(RealizeInError::Realization)?;
    let circuit = map(&realization.network, domain).map_err(RealizeInError::Domain)?;
    check_circuit_range(&circuit)?;
    Ok((realization, circuit, report))
}
