//! Exact positive-real tests with certificates (layer 5).

pub mod routh;
