//! `auto`: the simplest passive realization that succeeds.
//!
//! Every concrete method is tried in the order of [`Method::CONCRETE`] (Foster I and II, Cauer I
//! and II, ladder, Brune, Bott-Duffin), except that Brune and Bott-Duffin are skipped when the
//! ladder succeeds: all three run the same engine ([`super::ladder`]) and differ only at a minimum
//! function, which a successful ladder never meets, so they would build the same network. Among
//! those that succeed the one with the fewest parts wins ([`Network::element_count`], where a Brune section counts its two coupled inductors and
//! its capacitor); ties go to an exact verification, then to the earlier method. With
//! [`Preference::Transformerless`] realizations with coupled inductors are left out (they have no
//! mechanical counterpart, see [`crate::domain`]). The result's notes say which method was chosen
//! and why the others were not.

use super::{realize, Method, Network, Realization, RealizationError, Rf};

/// What `auto` may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preference {
    /// Fewest parts, coupled inductors allowed.
    Fewest,
    /// Fewest parts without coupled inductors or transformers.
    Transformerless,
}

/// Returns the simplest success (see the module documentation).
pub fn auto(z: &Rf, preference: Preference) -> Result<Realization, RealizationError> {
    let mut best: Option<Realization> = None;
    let mut attempts: Vec<(Method, String)> = Vec::new();
    let mut ladder_succeeded = false;
    for m in Method::CONCRETE {
        if ladder_succeeded && matches!(m, Method::Brune | Method::BottDuffin) {
            // The ladder engine met no minimum function, so Brune and Bott-Duffin, which differ
            // from it only there, would build the same network.
            attempts.push((m, "not tried: the ladder realizes the function, and this method would build the same network".into()));
            continue;
        }
        if preference == Preference::Transformerless && m == Method::Brune {
            attempts.push((m, "not tried: needs coupled inductors".into()));
            continue;
        }
        match realize(z, m) {
            Ok(r) => {
                if m == Method::Ladder {
                    ladder_succeeded = true;
                }
                if preference == Preference::Transformerless && r.network.brune_sections() > 0 {
                    attempts.push((m, "needs coupled inductors".into()));
                    continue;
                }
                let better = match &best {
                    None => true,
                    Some(b) => {
                        key(&r.network, r.verification.is_exact())
                            < key(&b.network, b.verification.is_exact())
                    }
                };
                attempts.push((m, format!("{} parts", r.network.element_count())));
                if better {
                    best = Some(r);
                }
            }
            Err(e) => attempts.push((m, e.to_string())),
        }
    }
    match best {
        Some(mut r) => {
            let tried: Vec<String> = attempts
                .iter()
                .map(|(m, e)| {
                    // Errors already name their method.
                    if e.starts_with(m.name()) {
                        e.clone()
                    } else {
                        format!("{m}: {e}")
                    }
                })
                .collect();
            r.notes.insert(
                0,
                format!(
                    "auto chose {} ({} parts, the fewest); tried {}",
                    r.method,
                    r.network.element_count(),
                    tried.join("; ")
                ),
            );
            Ok(r)
        }
        None => Err(RealizationError::NoMethod { attempts }),
    }
}

fn key(n: &Network, exact: bool) -> (usize, bool) {
    (n.element_count(), !exact)
}

#[cfg(test)]
mod tests {
    use super::super::testutil::rfi;
    use super::*;

    #[test]
    fn auto_picks_the_ladder_for_a_simple_rc_function() {
        let z = rfi(&[1, 4, 3], &[1, 2, 0]);
        let r = auto(&z, Preference::Fewest).unwrap();
        assert_eq!(r.network.element_count(), 4);
        assert!(r.notes[0].starts_with("auto chose"));
    }

    #[test]
    fn auto_transformerless_avoids_brune() {
        let z = rfi(&[1, 1, 1], &[1, 1, 4]);
        let a = auto(&z, Preference::Fewest).unwrap();
        assert_eq!(a.method, Method::Brune);
        let b = auto(&z, Preference::Transformerless).unwrap();
        assert_eq!(b.method, Method::BottDuffin);
    }
}
