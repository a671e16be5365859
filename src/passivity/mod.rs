//! Exact positive-real tests with certificates (layer 5).

pub mod oneport;
pub mod routh;
