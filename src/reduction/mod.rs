//! State space, Lyapunov equations, balanced truncation and passivity-preserving reduction (layer 6).
