//! Multivariate rational functions in `s` and named parameters, for symbolic derivations.
