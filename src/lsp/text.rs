//! Byte offsets and the protocol's positions: a line and a column counted in UTF-16 code
//! units, as the language server protocol counts them by default.
//!
//! An offset is never cut inside a character: one inside a character is taken back to
//! its start, and a position past the end of its line is the end of that line.

use lsp_types::{Position, Range};

use crate::source::SourceFile;

/// The lines of one text, to convert offsets and positions both ways.
#[derive(Debug, Clone)]
pub struct LineIndex {
    file: SourceFile,
    /// The text was read from disk with a byte-order mark, which an editor does not show:
    /// the first line's columns do not count it.
    hidden_bom: bool,
}

impl LineIndex {
    /// The index of text an editor holds as it is (an open document).
    pub fn new(text: &str) -> LineIndex {
        LineIndex::build(text, false)
    }

    /// The index of a file read from disk: a byte-order mark is not a column.
    pub(crate) fn from_disk(text: &str) -> LineIndex {
        LineIndex::build(text, text.starts_with('\u{feff}'))
    }

    fn build(text: &str, hidden_bom: bool) -> LineIndex {
        LineIndex {
            file: SourceFile::new("", text),
            hidden_bom,
        }
    }

    pub fn text(&self) -> &str {
        &self.file.text
    }

    /// The position of byte `offset`.
    pub fn position(&self, offset: usize) -> Position {
        let text = self.text();
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.file.line_index(offset);
        let start = self.file.line_range(line).map_or(0, |r| r.start);
        let mut piece = &text[start..offset];
        if line == 0 && self.hidden_bom {
            piece = piece.strip_prefix('\u{feff}').unwrap_or(piece);
        }
        // The `\r` of a `\r\n` ending belongs to the line's end, not to a column.
        if text[offset..].starts_with('\n') {
            piece = piece.strip_suffix('\r').unwrap_or(piece);
        }
        let character = piece.encode_utf16().count();
        Position::new(line as u32, character as u32)
    }

    /// The range of bytes `start..end`.
    pub fn range(&self, start: usize, end: usize) -> Range {
        Range::new(self.position(start), self.position(end.max(start)))
    }

    /// The byte offset of `pos`: the end of its line when its column is past it, the end
    /// of the text when its line is.
    pub fn offset(&self, pos: Position) -> usize {
        let text = self.text();
        let Some(lines) = self.file.line_range(pos.line as usize) else {
            return text.len();
        };
        let start = lines.start;
        let line = &text[lines];
        let line = line.strip_suffix('\r').unwrap_or(line);
        let mut units = 0u32;
        let mut skip = 0;
        if pos.line == 0 && self.hidden_bom && line.starts_with('\u{feff}') {
            skip = '\u{feff}'.len_utf8();
        }
        for (i, c) in line[skip..].char_indices() {
            if units >= pos.character {
                return start + skip + i;
            }
            units += c.len_utf16() as u32;
        }
        start + line.len()
    }

    /// The range covering the whole text.
    pub fn whole(&self) -> Range {
        Range::new(Position::new(0, 0), self.position(self.text().len()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_count_utf16_units_and_skip_line_ends() {
        let text = "a\u{e9}\u{1F600}b\r\nc";
        let ix = LineIndex::new(text);
        let b = text.find('b').unwrap();
        assert_eq!(ix.position(b), Position::new(0, 4));
        assert_eq!(ix.offset(Position::new(0, 4)), b);
        // Inside the emoji: taken back to its start.
        assert_eq!(ix.position(b - 1), Position::new(0, 2));
        assert_eq!(ix.position(text.find('\n').unwrap()), Position::new(0, 5));
        assert_eq!(ix.position(text.len()), Position::new(1, 1));
        assert_eq!(ix.offset(Position::new(0, 99)), text.find('\r').unwrap());
        assert_eq!(ix.offset(Position::new(7, 0)), text.len());
    }

    #[test]
    fn a_byte_order_mark_read_from_disk_is_not_a_column() {
        let text = "\u{feff}ab";
        assert_eq!(LineIndex::from_disk(text).position(4), Position::new(0, 1));
        assert_eq!(LineIndex::from_disk(text).offset(Position::new(0, 1)), 4);
        assert_eq!(LineIndex::new(text).position(4), Position::new(0, 2));
    }
}
