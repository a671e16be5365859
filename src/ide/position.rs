//! Positions in a source: byte offsets (the syntax tree's spans) and the editor's lines and
//! UTF-16 columns (the Language Server Protocol's `Position`).
//!
//! A line ends after `\n`; a `\r` before it belongs to the line's end, not to its text. A
//! column counts UTF-16 code units from the start of the line: a character of the Basic
//! Multilingual Plane counts 1, one beyond it (an emoji) counts 2. Conversions never fail: a
//! position past the end of a line is its end, a line past the end of the file is the end of
//! the file, a column inside a surrogate pair or an offset inside a UTF-8 sequence moves back
//! to the start of the character.

use serde::Serialize;

/// A line and a column, both 0-based; the column counts UTF-16 code units.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct Position {
    /// The 0-based line.
    pub line: u32,
    /// The 0-based column in UTF-16 code units.
    pub character: u32,
}

/// The start of every line of a source, for converting offsets and positions in `O(log n)`
/// plus the length of one line.
#[derive(Clone, Debug)]
pub struct Lines {
    starts: Vec<usize>,
    len: usize,
}

impl Lines {
    /// The index of `source`.
    pub fn new(source: &str) -> Lines {
        let mut starts = vec![0];
        starts.extend(
            source
                .bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(k, _)| k + 1),
        );
        Lines {
            starts,
            len: source.len(),
        }
    }

    /// How many lines (a file ending with a newline has an empty last line).
    pub fn count(&self) -> usize {
        self.starts.len()
    }

    /// The bytes of line `line` without its line break (`\n` or `\r\n`); the last line for a
    /// line past the end.
    fn bounds(&self, source: &str, line: usize) -> (usize, usize) {
        let line = line.min(self.starts.len() - 1);
        let start = self.starts[line];
        let mut end = self.starts.get(line + 1).map_or(self.len, |next| next - 1);
        if end > start && source.as_bytes().get(end - 1) == Some(&b'\r') {
            end -= 1;
        }
        (start, end.max(start))
    }

    /// The position of byte `offset` of `source` (clamped to the end, moved back to the start
    /// of its character).
    pub fn position(&self, source: &str, offset: usize) -> Position {
        let mut offset = offset.min(self.len).min(source.len());
        while !source.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let (start, end) = self.bounds(source, line);
        let column: usize = source[start..offset.min(end).max(start)]
            .chars()
            .map(char::len_utf16)
            .sum();
        Position {
            line: line as u32,
            character: column as u32,
        }
    }

    /// The byte offset of `position` in `source` (clamped as the module docs say).
    pub fn offset(&self, source: &str, position: Position) -> usize {
        let line = position.line as usize;
        if line >= self.starts.len() {
            return self.len.min(source.len());
        }
        let (start, end) = self.bounds(source, line);
        let mut units = 0usize;
        for (k, c) in source[start..end].char_indices() {
            let next = units + c.len_utf16();
            if next > position.character as usize {
                return start + k;
            }
            units = next;
        }
        end
    }

    /// The range of `span` as two positions.
    pub fn range(&self, source: &str, span: crate::lang::Span) -> (Position, Position) {
        (
            self.position(source, span.start),
            self.position(source, span.end.max(span.start)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pos(line: u32, character: u32) -> Position {
        Position { line, character }
    }

    #[test]
    fn ascii_offsets_and_positions_round_trip() {
        let src = "cauer 1\nparam a = 2\n";
        let lines = Lines::new(src);
        assert_eq!(lines.count(), 3);
        assert_eq!(lines.position(src, 8), pos(1, 0));
        assert_eq!(lines.position(src, 14), pos(1, 6));
        for offset in 0..=src.len() {
            assert_eq!(lines.offset(src, lines.position(src, offset)), offset);
        }
    }

    /// `é` is two bytes and one UTF-16 unit; `🚢` is four bytes and two units.
    #[test]
    fn columns_count_utf16_units() {
        let src = "# é🚢x\nparam a = 1\n";
        let lines = Lines::new(src);
        let x = src.find('x').unwrap();
        assert_eq!(lines.position(src, x), pos(0, 5));
        assert_eq!(lines.offset(src, pos(0, 5)), x);
        // Inside the surrogate pair: the start of the ship.
        assert_eq!(lines.offset(src, pos(0, 4)), src.find('🚢').unwrap());
        // Inside the UTF-8 bytes of `é`: its start.
        let e = src.find('é').unwrap();
        assert_eq!(lines.position(src, e + 1), pos(0, 2));
    }

    #[test]
    fn positions_past_the_end_are_clamped() {
        let src = "ab\r\ncd";
        let lines = Lines::new(src);
        assert_eq!(lines.offset(src, pos(0, 99)), 2, "before the \\r");
        assert_eq!(lines.offset(src, pos(7, 3)), src.len());
        assert_eq!(lines.position(src, 999), pos(1, 2));
        assert_eq!(lines.position(src, 3), pos(0, 2), "the \\n of a \\r\\n");
        let empty = Lines::new("");
        assert_eq!(empty.offset("", pos(3, 3)), 0);
        assert_eq!(empty.position("", 5), pos(0, 0));
    }
}
