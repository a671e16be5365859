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
//! | `L` | inerter `b = L` [kg] | rotary inerter `b = L` [kg m^2] |
//! | `C` | spring `k = 1/C` [N/m] | torsion spring `k = 1/C` [N m/rad] |
//!
//! The inerter is what makes every network two-terminal. A *mass* is an inerter with one terminal
//! on the inertial frame, so it is used only when the port's second terminal `n` is the frame
//! ([`Frame::Grounded`]) and the inerter ends on it (it spans the port, or it is the last member of
//! a chain that ends at `n`). An inerter inside the network multiplies a
//! *relative* acceleration and stays an inerter: in the report's eq. 54 the term `m21 s` is such
//! an inerter, not a mass (NOTES.md item 10). The report gives damper constants in N/s; they are
//! N s/m, and the rotational ones N m s/rad (NOTES.md item 9).
//!
//! # Electrical
//! - [`ElectricalMapping::Impedance`] (the force-voltage analogy, or a function that is itself an
//!   electrical impedance): `Z_e = Z`, the same topology, `R`, `L = L`, `C = C`.
//! - [`ElectricalMapping::Mobility`] (the force-current analogy): `Z_e = 1 / Z`, the dual network:
//!   series and parallel swap, a damper `c` becomes `R = 1/c`, a spring `k` an inductor `L = 1/k`,
//!   an inerter `b` a capacitor `C = b`; mechanical parallel stays electrical parallel.
//! - [`ElectricalMapping::Motor`] (behind a motor modelled as a gyrator of constant `K_T`): the
//!   gyrator turns the mechanical impedance `Z` into `Z_e = K_T^2 / Z` at its electrical port, so the
//!   electrical network is the dual scaled by `K_T^2`: `R = K_T^2 / c`, `L = K_T^2 / k`,
//!   `C = b / K_T^2`. For the report's eq. 54 this gives `Z_e = R_a || (L + R_b + (C || R_c))` with
//!   `R_a = K_T^2/b11`, `L = K_T^2/k12`, `R_b = K_T^2/b12`, `C = m21/K_T^2`, `R_c = K_T^2/b21`.
//!   The report's eq. 58 swaps the names `m12`/`k21` and inverts the scaling: it is wrong
//!   (NOTES.md item 6); eq. 57's "Z" matrices are transmission matrices (item 7).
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

use crate::number::Rational;
use crate::realization::network::{ElementKind, Network};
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
    /// `Z_e = Z` (force-voltage analogy, or an electrical impedance to begin with).
    Impedance,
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
            Domain::Rotational => "Z = T / w (torque over angular velocity)".into(),
            Domain::Electrical { mapping } => match mapping {
                ElectricalMapping::Impedance => "Z_e = Z (force-voltage analogy)".into(),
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
    /// Resistor [ohm].
    Resistor,
    /// Inductor [H].
    Inductor,
    /// Capacitor [F].
    Capacitor,
    /// Translational damper [N s/m].
    Damper,
    /// Translational spring [N/m].
    Spring,
    /// Translational inerter [kg].
    Inerter,
    /// Mass [kg], one terminal on the inertial frame.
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
    /// Mutual inductance `M` [H] with `M^2 = Lp Ls`.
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
                write!(f, "{what} has no counterpart in the {domain} domain (use bott-duffin for a transformerless network)")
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

/// Formats a rational value at 6 significant digits (the precision of every emitted float).
pub fn fmt_value(v: &Rational) -> String {
    crate::number::format_f64(crate::number::rational_to_f64(v), 6)
}

/// Maps a canonical network into a physical domain (see the module documentation).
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
            ElectricalMapping::Impedance => notes.push("electrical impedance Z_e = Z: same topology (force-voltage analogy)".into()),
            ElectricalMapping::Mobility => notes.push("force-current analogy Z_e = 1/Z: the dual network (R = 1/c, L = 1/k, C = b)".into()),
            ElectricalMapping::Motor { .. } => notes.push("behind a motor gyrator: Z_e = K_T^2/Z, the dual network scaled by K_T^2 (R = K_T^2/c, L = K_T^2/k, C = b/K_T^2); eq. 58 of the report is wrong (NOTES.md item 6)".into()),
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
    fn part(&mut self, kind: PartKind, value: Rational, dot: Option<Dot>) -> Node {
        let n = self.counters.entry(kind).or_insert(0);
        *n += 1;
        Node::Part(Part {
            name: format!("{}{}", kind.prefix(), n),
            kind,
            value,
            dot,
        })
    }

    /// Whether the canonical topology is dualized (series and parallel swap) in this domain.
    fn dualizes(&self) -> bool {
        match self.domain {
            Domain::Translational { .. } | Domain::Rotational => true,
            Domain::Electrical { mapping } => !matches!(mapping, ElectricalMapping::Impedance),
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
                Ok(match (self.domain, e.kind) {
                    (Domain::Translational { frame }, k) => match k {
                        ElementKind::Resistance => self.part(PartKind::Damper, v, None),
                        ElementKind::Capacitance => self.part(PartKind::Spring, one / v, None),
                        ElementKind::Inductance => {
                            if *frame == Frame::Grounded && on_frame {
                                self.part(PartKind::Mass, v, None)
                            } else {
                                self.part(PartKind::Inerter, v, None)
                            }
                        }
                    },
                    (Domain::Rotational, k) => match k {
                        ElementKind::Resistance => self.part(PartKind::RotaryDamper, v, None),
                        ElementKind::Capacitance => {
                            self.part(PartKind::TorsionSpring, one / v, None)
                        }
                        ElementKind::Inductance => self.part(PartKind::RotaryInerter, v, None),
                    },
                    (Domain::Electrical { mapping }, k) => match mapping {
                        ElectricalMapping::Impedance => match k {
                            ElementKind::Resistance => self.part(PartKind::Resistor, v, None),
                            ElementKind::Inductance => self.part(PartKind::Inductor, v, None),
                            ElementKind::Capacitance => self.part(PartKind::Capacitor, v, None),
                        },
                        ElectricalMapping::Mobility => match k {
                            ElementKind::Resistance => self.part(PartKind::Resistor, one / v, None),
                            ElementKind::Inductance => self.part(PartKind::Capacitor, v, None),
                            ElementKind::Capacitance => self.part(PartKind::Inductor, v, None),
                        },
                        ElectricalMapping::Motor { kt } => {
                            let kt2 = kt * kt;
                            match k {
                                ElementKind::Resistance => {
                                    self.part(PartKind::Resistor, kt2 / v, None)
                                }
                                ElementKind::Inductance => {
                                    self.part(PartKind::Capacitor, v / kt2, None)
                                }
                                ElementKind::Capacitance => {
                                    self.part(PartKind::Inductor, kt2 * v, None)
                                }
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
                let lp = self.part(PartKind::Inductor, b.primary(), Some(Dot::Left));
                let c2 = self.part(PartKind::Capacitor, b.c2.clone(), None);
                let ls = self.part(PartKind::Inductor, b.secondary(), Some(Dot::Right));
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
        // Inside a chain an inerter stays an inerter even at a grounded port (NOTES.md item 10).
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
}

impl fmt::Display for RealizeInError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RealizeInError::Realization(_) => write!(f, "the realization failed"),
            RealizeInError::Domain(_) => write!(f, "mapping the network into the domain failed"),
        }
    }
}

impl std::error::Error for RealizeInError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RealizeInError::Realization(e) => Some(e),
            RealizeInError::Domain(e) => Some(e),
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
    Ok((realization, circuit))
}
