//! The `.bg` language: grammar, syntax tree with spans, diagnostics (layer 3). Knows nothing of polynomials.
