//! `fzc fmt`: a .fz file in its one canonical layout, every comment kept where it was.
//!
//! The layout: four spaces of indentation per level of braces; one item, entry or table
//! row per line; one space between tokens, none inside parentheses, before `,` and `:`,
//! after a unary sign or between a function's name and its `(`; the `=` of a variable's
//! terms (and of a supervisor's behaviours) in one column; a table's cells in columns
//! two spaces apart, `=>` between them, and the comments after its rows in one column;
//! comments at the ends of consecutive lines of one indentation in one column, two
//! spaces past the longest.
//! An empty line between items and entries is kept, several become one; the optional
//! separators `,` and `;` are left out. A comment stays before or after the token it
//! was written beside: on a line of its own above it, or at the end of the line. A line
//! comment inside a rule ends that line; the rule goes on, one level deeper, on the next.
//! A rule is otherwise one line, however long. A byte-order mark and carriage returns
//! are white space to the grammar: the output has neither.

use crate::diag::{Code, Diagnostic};
use crate::front::fz::layout::{Entry, Item, Layout, Row, Token, TokenKind};
use crate::front::fz::parse_layout;
use crate::source::{FileId, Span};

/// Spaces per level of indentation.
const INDENT: usize = 4;

/// Lays out the .fz text of file `file`; a file that does not parse is its syntax
/// error. The result is checked: it must parse again into the same tokens and
/// comments, in the same order and the same items, entries and rows, or the file is
/// refused as it is.
pub fn format_text(file: FileId, text: &str) -> Result<String, Diagnostic> {
    let layout = parse_layout(file, text)?;
    let formatted = format(&layout);
    let kept = parse_layout(file, &formatted).is_ok_and(|again| again.words() == layout.words());
    if !kept {
        return Err(Diagnostic::new(
            Code::Syntax,
            Span::new(file, 0, 0),
            "fzc fmt cannot lay out this file without changing what it says; it is left as it was",
        )
        .with_label("in this file"));
    }
    Ok(formatted)
}

/// Prints a layout in the canonical form.
pub fn format(layout: &Layout) -> String {
    let mut p = Printer::default();
    p.line(&layout.header, ENTRY);
    for item in &layout.items {
        match item {
            Item::Line(tokens) => p.line(tokens, ENTRY),
            Item::Block(b) => {
                p.line(&b.head, ENTRY);
                p.token(&b.open, Sep::Space);
                p.entries(&b.entries);
                p.close(&b.close, b.entries.is_empty());
            }
        }
    }
    p.before(&layout.end, CLOSE, 0);
    let mut out = align_trailing(&p.out, &p.trailing);
    while out.ends_with('\n') || out.ends_with(' ') {
        out.pop();
    }
    out.push('\n');
    out
}

/// Puts the comments at the ends of consecutive lines of one indentation in one
/// column: the rightmost at which one of them was written.
fn align_trailing(out: &str, marks: &[Trailing]) -> String {
    let indent = |m: &Trailing| {
        let line = &out[out[..m.code_end].rfind('\n').map_or(0, |i| i + 1)..];
        line.len() - line.trim_start_matches(' ').len()
    };
    let mut cols = vec![0; marks.len()];
    let mut i = 0;
    while i < marks.len() {
        let mut j = i + 1;
        while j < marks.len()
            && marks[j].line == marks[j - 1].line + 1
            && indent(&marks[j]) == indent(&marks[i])
        {
            j += 1;
        }
        let col = marks[i..j].iter().map(|m| m.start_col).max().unwrap_or(0);
        cols[i..j].fill(col);
        i = j;
    }
    let mut aligned = String::with_capacity(out.len());
    let mut at = 0;
    for (m, col) in marks.iter().zip(cols) {
        aligned.push_str(&out[at..m.code_end]);
        aligned.push_str(&" ".repeat(col - m.code_col));
        at = m.start;
    }
    aligned.push_str(&out[at..]);
    aligned
}

/// What comes between a token and the one before it.
#[derive(Clone, Copy, Debug)]
enum Sep {
    /// Nothing.
    Glue,
    /// One space.
    Space,
    /// Spaces up to this column (an aligned `=`), or one space past it.
    Column(usize),
    /// A line break. `lead`: an empty line before what comes first (the first comment
    /// on a line of its own, or the token) is kept; `token`: an empty line between the
    /// comments and the token is kept; `share`: the token may follow a block comment on
    /// that comment's line.
    Line {
        lead: bool,
        token: bool,
        share: bool,
    },
}

/// An item, or an entry after the first of a block: empty lines before it are kept.
const ENTRY: Sep = Sep::Line {
    lead: true,
    token: true,
    share: true,
};

/// A closing brace: empty lines before the comments above it are kept, not before it;
/// it stands on a line of its own.
const CLOSE: Sep = Sep::Line {
    lead: true,
    token: false,
    share: false,
};

#[derive(Default)]
struct Printer {
    out: String,
    /// Characters on the current line.
    col: usize,
    /// Levels of indentation of the current entry.
    indent: usize,
    /// A line comment ends the current line: what follows goes on the next.
    must_break: bool,
    /// The column of the comments at the end of the rows of a table.
    comment_col: Option<usize>,
    /// Lines written.
    line: usize,
    /// Every comment written at the end of a line of text, in order.
    trailing: Vec<Trailing>,
}

/// A line comment at the end of a line of text: comments on consecutive lines of one
/// indentation are put in one column.
struct Trailing {
    line: usize,
    /// Where the text before the comment ends, in bytes of the output, and its column.
    code_end: usize,
    code_col: usize,
    /// Where the comment starts, in bytes of the output, and its column.
    start: usize,
    start_col: usize,
}

impl Printer {
    fn write(&mut self, s: &str) {
        self.out.push_str(s);
        self.line += s.matches('\n').count();
        match s.rfind('\n') {
            Some(i) => self.col = s[i + 1..].chars().count(),
            None => self.col += s.chars().count(),
        }
    }

    fn newline(&mut self, blank: bool) {
        self.must_break = false;
        self.comment_col = None;
        if self.out.is_empty() {
            return;
        }
        self.out.push('\n');
        self.line += 1;
        if blank {
            self.out.push('\n');
            self.line += 1;
        }
        self.col = 0;
    }

    fn pad_to(&mut self, col: usize) {
        while self.col < col {
            self.write(" ");
        }
    }

    fn at_level(&mut self, level: usize) {
        self.write(&" ".repeat(level * INDENT));
    }

    fn token(&mut self, t: &Token, sep: Sep) {
        self.before(t, sep, self.indent);
        self.write(&t.text);
    }

    /// Writes a token's comments and what separates it from the text before; comments
    /// on lines of their own are at `comment_level` when the token starts a line (a
    /// closing brace's comments are one level deeper than the brace).
    fn before(&mut self, t: &Token, sep: Sep, comment_level: usize) {
        let (line, lead, token_blank, share) = match sep {
            Sep::Line { lead, token, share } => (true, lead, token, share),
            _ => (false, false, false, false),
        };
        let continued = self.indent + 1;
        let mut after_comment = false;
        let mut comments = t.comments.iter().peekable();
        // Comments on the line of the text before.
        while let Some(c) = comments.next_if(|c| !c.own_line) {
            if self.col > 0 {
                let (code_end, code_col) = (self.out.len(), self.col);
                match self.comment_col {
                    Some(col) if c.line && self.col + 2 <= col => self.pad_to(col),
                    _ => self.write(if c.line { "  " } else { " " }),
                }
                if c.line {
                    self.trailing.push(Trailing {
                        line: self.line,
                        code_end,
                        code_col,
                        start: self.out.len(),
                        start_col: self.col,
                    });
                }
            }
            self.write(&c.text);
            self.must_break = c.line;
            after_comment = true;
        }
        // Comments on lines of their own, and what follows them on their line.
        let mut broke = false;
        for c in comments {
            if c.own_line || self.must_break {
                let blank = line && c.blank_before && (lead || broke);
                self.newline(blank);
                self.at_level(if line { comment_level } else { continued });
            } else {
                self.write(if c.line { "  " } else { " " });
            }
            self.write(&c.text);
            self.must_break = c.line;
            broke = true;
            after_comment = true;
        }
        if line {
            if share && broke && !self.must_break && !t.own_line {
                self.write(" ");
            } else {
                let blank = token_blank && t.blank_before && (lead || broke);
                self.newline(blank);
                let level = self.indent;
                self.at_level(level);
            }
        } else if self.must_break || (broke && t.own_line) {
            self.newline(false);
            self.at_level(continued);
        } else {
            match sep {
                Sep::Glue if !after_comment => {}
                Sep::Column(col) if !after_comment && self.col < col => self.pad_to(col),
                _ => self.write(" "),
            }
        }
    }

    /// Tokens on one line (or more, where a comment ends one), the first after `first`.
    fn line(&mut self, tokens: &[Token], first: Sep) {
        for (i, t) in tokens.iter().enumerate() {
            let sep = match i {
                0 => first,
                _ => spacing(&tokens[i - 1], t),
            };
            self.token(t, sep);
        }
    }

    fn entries(&mut self, entries: &[Entry]) {
        let width = entries
            .iter()
            .filter_map(|e| match e {
                Entry::Named { name, .. } => Some(name.text.chars().count()),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        self.indent += 1;
        for (i, e) in entries.iter().enumerate() {
            let sep = Sep::Line {
                lead: i > 0,
                token: true,
                share: true,
            };
            match e {
                Entry::Line(tokens) => self.line(tokens, sep),
                Entry::Named { name, rest } => {
                    self.token(name, sep);
                    let col = self.indent * INDENT + width + 1;
                    for (j, t) in rest.iter().enumerate() {
                        let sep = match j {
                            0 => Sep::Column(col),
                            _ => spacing(&rest[j - 1], t),
                        };
                        self.token(t, sep);
                    }
                }
                Entry::Table {
                    head,
                    open,
                    rows,
                    close,
                } => {
                    self.line(head, sep);
                    self.token(open, Sep::Space);
                    self.rows(rows);
                    self.close(close, rows.is_empty());
                }
            }
        }
        self.indent -= 1;
    }

    /// A table's rows, one per line, their cells in columns.
    fn rows(&mut self, rows: &[Row]) {
        self.indent += 1;
        let texts = row_texts(rows);
        let width = texts.iter().map(|t| t.chars().count()).max().unwrap_or(0);
        for (i, (row, text)) in rows.iter().zip(&texts).enumerate() {
            let sep = Sep::Line {
                lead: i > 0,
                token: true,
                share: true,
            };
            self.before(&row.inputs[0][0], sep, self.indent);
            self.write(text);
            self.comment_col = Some(self.indent * INDENT + width + 2);
        }
        self.indent -= 1;
    }

    /// A block's `}`, on a line of its own, or after `{` when the block is empty.
    fn close(&mut self, t: &Token, empty: bool) {
        if empty && t.comments.is_empty() {
            self.token(t, Sep::Glue);
        } else {
            self.before(t, CLOSE, self.indent + 1);
            self.write(&t.text);
        }
    }
}

/// The separator between two tokens of a line.
fn spacing(prev: &Token, next: &Token) -> Sep {
    use TokenKind::*;
    if matches!(prev.kind, Open | CallOpen | Unary)
        || matches!(next.kind, Close | Comma | Colon | CallOpen)
    {
        Sep::Glue
    } else {
        Sep::Space
    }
}

/// Each row as its line of text (without the comments before its first token, which
/// the printer writes): input cells, `=>`, output cells and weight, in columns.
fn row_texts(rows: &[Row]) -> Vec<String> {
    let cells = |row: &Row, outputs: bool| -> Vec<String> {
        let cells = if outputs { &row.outputs } else { &row.inputs };
        cells
            .iter()
            .enumerate()
            .map(|(k, c)| inline(c, !outputs && k == 0))
            .collect()
    };
    let inputs: Vec<Vec<String>> = rows.iter().map(|r| cells(r, false)).collect();
    let outputs: Vec<Vec<String>> = rows.iter().map(|r| cells(r, true)).collect();
    let in_widths = column_widths(&inputs);
    let out_widths = column_widths(&outputs);
    rows.iter()
        .enumerate()
        .map(|(i, row)| {
            let mut line = columns(&inputs[i], &in_widths);
            line.push_str("  ");
            line.push_str(&inline(std::slice::from_ref(&row.arrow), false));
            line.push_str("  ");
            line.push_str(&columns(&outputs[i], &out_widths));
            if !row.weight.is_empty() {
                line.push_str("  ");
                line.push_str(&inline(&row.weight, false));
            }
            line.trim_end().to_string()
        })
        .collect()
}

/// The width of each column: its widest cell.
fn column_widths(rows: &[Vec<String>]) -> Vec<usize> {
    let mut widths: Vec<usize> = Vec::new();
    for row in rows {
        for (k, cell) in row.iter().enumerate() {
            let w = cell.chars().count();
            match widths.get_mut(k) {
                Some(x) => *x = (*x).max(w),
                None => widths.push(w),
            }
        }
    }
    widths
}

/// Cells padded to their columns, two spaces apart; a row with fewer cells is padded to
/// the full width.
fn columns(cells: &[String], widths: &[usize]) -> String {
    let mut s = String::new();
    for (k, w) in widths.iter().enumerate() {
        if k > 0 {
            s.push_str("  ");
        }
        let cell = cells.get(k).map(String::as_str).unwrap_or("");
        s.push_str(cell);
        s.push_str(&" ".repeat(w - cell.chars().count()));
    }
    s
}

/// Tokens on one line with the comments among them (inside a table row, only block
/// comments without a line break can be there); `skip_first`: the first token's comments
/// are written by the printer, before the row.
fn inline(tokens: &[Token], skip_first: bool) -> String {
    let mut s = String::new();
    for (i, t) in tokens.iter().enumerate() {
        if !(skip_first && i == 0) {
            for c in &t.comments {
                if !s.is_empty() {
                    s.push(' ');
                }
                s.push_str(&c.text);
            }
        }
        if !s.is_empty() {
            s.push(' ');
        }
        s.push_str(&t.text);
    }
    s
}
