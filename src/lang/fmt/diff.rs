//! A short unified-style diff of two texts, for `cauer fmt --check`.

/// A short unified-style diff of `before` and `after` for people: the file names, then the
/// first hunk (the first differing lines, with up to two lines of context around them, under a
/// `@@ -line,count +line,count @@` header) showing at most `max_lines` changed lines, and a
/// note of how many changed lines were left out. `None` when the texts are equal. The result
/// ends with a newline. A line that differs only in its end says so (`\r` for `\r\n`, or no
/// newline at the end of the file).
///
/// The lines are matched by a longest common subsequence after the common start and end are
/// set aside; when the differing middle is larger than 4 million line pairs, its lines are all
/// shown as removed and added.
pub fn short_diff(before: &str, after: &str, file_name: &str, max_lines: usize) -> Option<String> {
    if before == after {
        return None;
    }
    let old: Vec<&str> = before.split_inclusive('\n').collect();
    let new: Vec<&str> = after.split_inclusive('\n').collect();
    let ops = line_diff(&old, &new);
    const CONTEXT: usize = 2;
    let first = ops.iter().position(|op| *op != Op::Equal)?;
    // The hunk ends where more than two contexts' worth of equal lines follow a change.
    let mut end = first;
    let mut equal_run = 0;
    for (k, op) in ops.iter().enumerate().skip(first) {
        if *op == Op::Equal {
            equal_run += 1;
            if equal_run > 2 * CONTEXT {
                break;
            }
        } else {
            equal_run = 0;
            end = k + 1;
        }
    }
    let start = first.saturating_sub(CONTEXT);
    let stop = (end + CONTEXT).min(ops.len());
    // Line numbers: the lines of each side before the hunk, and in it.
    let count = |range: std::ops::Range<usize>, side: Op| {
        ops[range]
            .iter()
            .filter(|op| **op == Op::Equal || **op == side)
            .count()
    };
    let header = |before: usize, len: usize| {
        // A side with no line in the hunk is numbered by the line before it, as `diff -u` does.
        let line = if len == 0 { before } else { before + 1 };
        format!("{line},{len}")
    };
    let mut out = format!(
        "--- {file_name}\n+++ {file_name} (formatted)\n@@ -{} +{} @@\n",
        header(count(0..start, Op::Delete), count(start..stop, Op::Delete)),
        header(count(0..start, Op::Insert), count(start..stop, Op::Insert)),
    );
    let (mut i, mut j) = (count(0..start, Op::Delete), count(0..start, Op::Insert));
    let mut shown = 0;
    let mut left_out = 0;
    for op in &ops[start..stop] {
        let (mark, line) = match op {
            Op::Equal => (' ', old[i]),
            Op::Delete => ('-', old[i]),
            Op::Insert => ('+', new[j]),
        };
        match op {
            Op::Equal => {
                i += 1;
                j += 1;
            }
            Op::Delete => i += 1,
            Op::Insert => j += 1,
        }
        if *op != Op::Equal {
            if shown == max_lines {
                left_out += 1;
                continue;
            }
            shown += 1;
        } else if left_out > 0 {
            continue;
        }
        out.push(mark);
        out.push_str(line.trim_end_matches(['\n', '\r']));
        if line.ends_with("\r\n") {
            out.push_str("\\r");
        } else if !line.ends_with('\n') {
            out.push_str(" (no newline at end of file)");
        }
        out.push('\n');
    }
    left_out += ops[stop..].iter().filter(|op| **op != Op::Equal).count();
    if left_out > 0 {
        out.push_str(&format!("... and {left_out} more changed line(s)\n"));
    }
    Some(out)
}

/// One step of a line diff.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    /// A line of both texts.
    Equal,
    /// A line of the first text only.
    Delete,
    /// A line of the second text only.
    Insert,
}

/// The steps turning the lines `a` into the lines `b`, by a longest common subsequence (the
/// common start and end first; the middle by dynamic programming when it has at most 4 million
/// line pairs, else removed and added whole).
fn line_diff(a: &[&str], b: &[&str]) -> Vec<Op> {
    let prefix = a.iter().zip(b).take_while(|(x, y)| x == y).count();
    let suffix = a[prefix..]
        .iter()
        .rev()
        .zip(b[prefix..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (a_mid, b_mid) = (&a[prefix..a.len() - suffix], &b[prefix..b.len() - suffix]);
    let mut ops = vec![Op::Equal; prefix];
    let (n, m) = (a_mid.len(), b_mid.len());
    if n.saturating_mul(m) > 4_000_000 {
        ops.extend(std::iter::repeat_n(Op::Delete, n));
        ops.extend(std::iter::repeat_n(Op::Insert, m));
    } else {
        // lcs[i * (m + 1) + j]: the longest common subsequence of a_mid[i..] and b_mid[j..].
        let mut lcs = vec![0u32; (n + 1) * (m + 1)];
        for i in (0..n).rev() {
            for j in (0..m).rev() {
                lcs[i * (m + 1) + j] = if a_mid[i] == b_mid[j] {
                    lcs[(i + 1) * (m + 1) + j + 1] + 1
                } else {
                    lcs[(i + 1) * (m + 1) + j].max(lcs[i * (m + 1) + j + 1])
                };
            }
        }
        let (mut i, mut j) = (0, 0);
        while i < n || j < m {
            if i < n && j < m && a_mid[i] == b_mid[j] {
                ops.push(Op::Equal);
                i += 1;
                j += 1;
            } else if j == m || (i < n && lcs[(i + 1) * (m + 1) + j] >= lcs[i * (m + 1) + j + 1]) {
                ops.push(Op::Delete);
                i += 1;
            } else {
                ops.push(Op::Insert);
                j += 1;
            }
        }
    }
    ops.extend(std::iter::repeat_n(Op::Equal, suffix));
    ops
}

// ---------------------------------------------------------------------------------------------
// Scanning: the source as a sequence of statements, braces, comments and line ends
// ---------------------------------------------------------------------------------------------
