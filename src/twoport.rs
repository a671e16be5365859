//! Two-port matrices in the canonical forms and their conversions (layer 2).
