//! Synthesis of the unknown impedance from a desired response (layer 5).
