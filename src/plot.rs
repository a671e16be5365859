//! SVG line plots (Bode plots, spectra, time histories) with axes, units and legends.
