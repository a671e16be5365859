//! Emitters: text, JSON, SPICE, DOT and SVG schematics (layer 9).
