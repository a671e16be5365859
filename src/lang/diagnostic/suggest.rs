//! "Did you mean": the closest names to a misspelled one, by a banded edit distance.

/// The Levenshtein distance between `a` and `b` when it is at most `limit`, else `None`,
/// counted in characters. Only the band `|i - j| <= limit` of the table is filled (a path that
/// leaves it costs more than `limit`), so the cost is `O(len * limit)`: two 100,000-character
/// names compare in a millisecond.
#[cfg(test)]
fn edit_distance_within(a: &str, b: &str, limit: usize) -> Option<usize> {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    banded_distance(&a, &b, limit, &mut Vec::new(), &mut Vec::new())
}

/// [`edit_distance_within`] on characters, with the two rows of the table passed in so that a
/// search over many candidates allocates them once.
fn banded_distance(
    a: &[char],
    b: &[char],
    limit: usize,
    prev: &mut Vec<usize>,
    cur: &mut Vec<usize>,
) -> Option<usize> {
    if a.len().abs_diff(b.len()) > limit {
        return None;
    }
    let (n, m) = (a.len(), b.len());
    let big = limit + 1;
    // `prev` is row i - 1 of the table, `cur` row i; cells just outside the band are `big`.
    prev.clear();
    prev.extend((0..=m).map(|j| j.min(big)));
    cur.clear();
    cur.resize(m + 1, big);
    for i in 1..=n {
        let (lo, hi) = (i.saturating_sub(limit), (i + limit).min(m));
        if lo == 0 {
            cur[0] = i.min(big);
        } else {
            cur[lo - 1] = big;
        }
        for j in lo.max(1)..=hi {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j - 1] + cost)
                .min(prev[j] + 1)
                .min(cur[j - 1] + 1)
                .min(big);
        }
        if hi < m {
            cur[hi + 1] = big;
        }
        std::mem::swap(prev, cur);
    }
    let d = prev[m];
    (d <= limit).then_some(d)
}

/// The Levenshtein distance between `a` and `b`, counted in characters.
#[cfg(test)]
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cost = usize::from(ca != *cb);
            let next = (prev + cost).min(row[j] + 1).min(row[j + 1] + 1);
            prev = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// The candidate closest to `word`, if it is close enough to be a likely typo (distance at most
/// half the word's length, at most 3, and at least one edit away).
pub(crate) fn closest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    let len = word.chars().count();
    let limit = (len / 2).clamp(1, 3);
    let lower: Vec<char> = word.to_lowercase().chars().collect();
    let (mut chars, mut prev, mut cur) = (Vec::new(), Vec::new(), Vec::new());
    candidates
        .into_iter()
        // The distance is at least the difference in length: skipping those keeps the cost
        // proportional to the candidates' lengths, whatever the length of `word`.
        .filter(|c| c.chars().count().abs_diff(len) <= limit && *c != word)
        .filter_map(|c| {
            chars.clear();
            chars.extend(c.chars().flat_map(char::to_lowercase));
            banded_distance(&lower, &chars, limit, &mut prev, &mut cur).map(|d| (d, c))
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c.to_string())
}

/// [`closest`] within a budget of work: each candidate examined costs its length in characters
/// plus one, taken from `budget`; once the budget is spent the search stops and returns `None`
/// (the plain hint), so that any number of searches over any number of names costs at most the
/// budget in total (`limits::MAX_SUGGESTION_WORK`).
pub(crate) fn closest_within<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    budget: &mut usize,
) -> Option<String> {
    let mut spent = false;
    let bounded = candidates.into_iter().take_while(|c| {
        let cost = c.len() + 1;
        if cost > *budget {
            spent = true;
            *budget = 0;
            return false;
        }
        *budget -= cost;
        true
    });
    let found = closest(word, bounded);
    // A search cut short may have missed a closer name: it suggests nothing rather than a worse
    // one.
    if spent {
        None
    } else {
        found
    }
}

#[cfg(test)]
mod suggestion_tests {
    use super::*;

    #[test]
    fn close_words_are_suggested() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        // The banded distance agrees with the full one within its limit.
        for (a, b) in [
            ("kitten", "sitting"),
            ("abc", "abd"),
            ("", "ab"),
            ("ab", "ba"),
            ("flaw", "lawn"),
        ] {
            for limit in 0..5 {
                let d = edit_distance(a, b);
                assert_eq!(
                    edit_distance_within(a, b, limit),
                    (d <= limit).then_some(d),
                    "{a} {b} {limit}"
                );
            }
        }
        let long = "q".repeat(100_000);
        assert_eq!(edit_distance_within(&long, &long[1..], 3), Some(1));
        assert_eq!(closest("parm", ["param", "plant"]), Some("param".into()));
        assert_eq!(closest("bnod", ["bond", "port"]), Some("bond".into()));
        assert_eq!(closest("xyz", ["param", "plant"]), None);
        // Case alone is a typo worth pointing out.
        assert_eq!(closest("se", ["Se", "Sf"]), Some("Se".into()));
    }

    #[test]
    fn a_search_within_a_budget_stops_when_it_is_spent() {
        // "param" and "plant" cost 6 each.
        let mut budget = 12;
        assert_eq!(
            closest_within("parm", ["param", "plant"], &mut budget),
            Some("param".into())
        );
        assert_eq!(budget, 0);
        // Nothing is left: the plain hint, and the budget stays spent.
        assert_eq!(closest_within("parm", ["param"], &mut budget), None);
        // A search cut short suggests nothing, not the best of what it saw.
        let mut budget = 8;
        assert_eq!(
            closest_within("plan", ["param", "plant"], &mut budget),
            None
        );
        assert_eq!(budget, 0);
    }
}
