//! Synthesis of the unknown impedance from a desired response (layer 5).

pub mod pfe;
