//! Exact positive-real tests with certificates (layer 5).
