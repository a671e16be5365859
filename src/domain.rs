//! Mapping realized networks into translational, rotational and electrical domains (layer 8).
