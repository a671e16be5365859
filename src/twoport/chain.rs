//! Chains and reciprocity over any field of [`super::forms::Field`] entries: exact rational
//! functions or symbolic expressions alike (what `cauer twoport` computes when element values
//! are names).
//!
//! The ABCD matrix of a chain is the product of its sections' matrices, port 1 first; a
//! two-port is reciprocal when `AD - BC = 1` (or `z12 = z21`, `y12 = y21`), symmetric when
//! also `A = D` (`z11 = z22`).

use super::forms::{convert_with, Field, MatrixForm};
use crate::number::Rational;

/// The product of 2x2 matrices over a field, in order (the ABCD matrix of a chain of sections,
/// port 1 first, exact or symbolic alike).
pub fn chain_product<F: Field>(ms: impl Iterator<Item = [[F; 2]; 2]>) -> [[F; 2]; 2] {
    let one = F::from_rational(&Rational::from_integer(1.into()));
    let zero = F::from_rational(&Rational::from_integer(0.into()));
    let mut acc = [[one.clone(), zero.clone()], [zero, one]];
    for m in ms {
        acc = std::array::from_fn(|i| {
            std::array::from_fn(|j| acc[i][0].times(&m[0][j]).plus(&acc[i][1].times(&m[1][j])))
        });
    }
    acc
}

/// Reciprocity and symmetry, decided in the first canonical form that exists (ABCD:
/// `AD - BC = 1`; Z or Y: `m12 = m21`; symmetric when also `m11 = m22`), exactly over the field
/// of the entries; `None` when no such form exists.
pub fn reciprocity<F: Field>(
    m: &[[F; 2]; 2],
    from: MatrixForm,
    z0: &[F; 2],
) -> (Option<bool>, Option<bool>) {
    for form in [MatrixForm::Abcd, MatrixForm::Z, MatrixForm::Y] {
        let Ok(x) = convert_with(m, from, form, z0) else {
            continue;
        };
        let e = |i: usize, j: usize| &x.m[i][j].value;
        let reciprocal = match form {
            MatrixForm::Abcd => {
                let one = F::from_rational(&Rational::from_integer(1.into()));
                e(0, 0)
                    .times(e(1, 1))
                    .minus(&e(0, 1).times(e(1, 0)))
                    .minus(&one)
                    .is_zero_value()
            }
            _ => e(0, 1) == e(1, 0),
        };
        return (Some(reciprocal), Some(reciprocal && e(0, 0) == e(1, 1)));
    }
    (None, None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::RationalFunction;

    fn c(n: i64) -> RationalFunction<Rational> {
        RationalFunction::constant(Rational::from_integer(n.into()))
    }

    /// A series 2 Ohm then a shunt 1 S: ABCD = [[1, 2], [0, 1]] [[1, 0], [1, 1]] =
    /// [[3, 2], [1, 1]], reciprocal (3 - 2 = 1) and not symmetric (3 != 1).
    #[test]
    fn a_series_then_shunt_chain_is_reciprocal_and_not_symmetric() {
        let series = [[c(1), c(2)], [c(0), c(1)]];
        let shunt = [[c(1), c(0)], [c(1), c(1)]];
        let m = chain_product([series, shunt].into_iter());
        assert_eq!(m, [[c(3), c(2)], [c(1), c(1)]]);
        let z0 = [c(50), c(50)];
        assert_eq!(
            reciprocity(&m, MatrixForm::Abcd, &z0),
            (Some(true), Some(false))
        );
        // A non-reciprocal Z matrix (z12 != z21).
        let z = [[c(1), c(2)], [c(3), c(4)]];
        assert_eq!(
            reciprocity(&z, MatrixForm::Z, &z0),
            (Some(false), Some(false))
        );
    }
}
