//! Bond-graph model: elaboration of the syntax tree, checks, causality, state equations, transmission matrices (layer 4).
