//! Exact real-root isolation (written by the passivity engineer).
