//! Networks realizing positive-real impedances: Foster, Cauer, ladder, Brune, Bott-Duffin (layer 7).
