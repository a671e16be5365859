//! Built-in plants: hydrodynamic control surface, ocean spectra (layer 10).
