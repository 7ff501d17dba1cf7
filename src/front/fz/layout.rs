//! The layout of a .fz file: every token in order, each with the comments written before
//! it, grouped into the items, entries and table rows a formatter lays out. It is what
//! `fzc fmt` prints from; checking never sees it.
//!
//! Nothing of the text is lost but white space and the optional separators (`,` or `;`
//! between entries and rows): joining the tokens and comments back with white space
//! gives a file with the same AST.

use pest::iterators::Pair;

use super::{content_end, Rule};
use crate::diag::{Code, Diagnostic};
use crate::source::{FileId, Span};

/// A whole file: `behaviour NAME`, its items, and the comments after the last one (on
/// `end`, a token without text).
#[derive(Debug, Clone)]
pub struct Layout {
    pub header: Vec<Token>,
    pub items: Vec<Item>,
    pub end: Token,
}

/// A top-level item.
#[derive(Debug, Clone)]
pub enum Item {
    /// `profile exact`, `use "motion.fz"`: one line.
    Line(Vec<Token>),
    /// `input distance: 0 .. 5 m { … }`, `rules { … }`, `contexts { … }`,
    /// `behaviours { … }`: a head, then one entry per line between braces.
    Block(Block),
}

/// A head, `{`, entries and `}`.
#[derive(Debug, Clone)]
pub struct Block {
    pub head: Vec<Token>,
    pub open: Token,
    pub entries: Vec<Entry>,
    pub close: Token,
}

/// One entry of a block.
#[derive(Debug, Clone)]
pub enum Entry {
    /// An option or a rule: `defuzzify centroid(200)`, `if a is b then c is d`.
    Line(Vec<Token>),
    /// A term or a supervisor's behaviour, `near = triangle(0, 0, 1)`,
    /// `goal_reaching = "goal.fz"`: the `=` of every such entry of a block lines up.
    Named { name: Token, rest: Vec<Token> },
    /// `table a, b => c { … }`: one row per line, cells in columns.
    Table {
        head: Vec<Token>,
        open: Token,
        rows: Vec<Row>,
        close: Token,
    },
}

/// A table row `near Z => F P with 0.5`.
#[derive(Debug, Clone)]
pub struct Row {
    pub inputs: Vec<Vec<Token>>,
    pub arrow: Token,
    pub outputs: Vec<Vec<Token>>,
    /// `with 0.5`, or nothing.
    pub weight: Vec<Token>,
}

/// How a token sits beside its neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TokenKind {
    /// A name, keyword, number, string, unit or operator: spaced from its neighbours.
    Word,
    /// `(` of a call, a shape or an option's arguments, written against the name before.
    CallOpen,
    /// Any other `(`.
    Open,
    /// `)`.
    Close,
    /// `,`.
    Comma,
    /// `:`.
    Colon,
    /// A unary `-` or `+`, written against what it applies to.
    Unary,
}

/// One token and the comments before it.
#[derive(Debug, Clone)]
pub struct Token {
    pub kind: TokenKind,
    pub text: String,
    pub comments: Vec<Comment>,
    /// A line break stood between the token and what came before it.
    pub own_line: bool,
    /// An empty line stood between the token and what came before it.
    pub blank_before: bool,
}

/// A comment, `// …` or `/* … */`, with its text as written (a line comment without its
/// line break).
#[derive(Debug, Clone)]
pub struct Comment {
    pub text: String,
    /// `// …`, which ends its line.
    pub line: bool,
    /// A line break stood between the comment and what came before it.
    pub own_line: bool,
    /// An empty line stood between the comment and what came before it.
    pub blank_before: bool,
}

/// One step of a walk over a layout, in text order.
#[derive(Debug, Clone, Copy)]
pub enum Piece<'a> {
    /// A token, with its comments.
    Token(&'a Token),
    /// The end of an item, of a block's entry or of a table row.
    End,
}

impl Layout {
    /// Every token's and comment's text in order, with a `;` where each item, entry and
    /// row ends: what a layout may not change.
    pub fn words(&self) -> Vec<&str> {
        let mut out = Vec::new();
        for piece in self.pieces() {
            match piece {
                Piece::Token(t) => {
                    out.extend(t.comments.iter().map(|c| c.text.as_str()));
                    if !t.text.is_empty() {
                        out.push(t.text.as_str());
                    }
                }
                // No token is `;`: the separators are left out of the layout.
                Piece::End => out.push(";"),
            }
        }
        out
    }

    /// Every comment's text in order.
    pub fn comments(&self) -> Vec<&str> {
        self.pieces()
            .into_iter()
            .filter_map(|p| match p {
                Piece::Token(t) => Some(t.comments.iter().map(|c| c.text.as_str())),
                Piece::End => None,
            })
            .flatten()
            .collect()
    }

    /// Every token in order, `end` last, and where each item, entry and row ends.
    pub fn pieces(&self) -> Vec<Piece<'_>> {
        fn all<'a>(ts: impl IntoIterator<Item = &'a Token>, out: &mut Vec<Piece<'a>>) {
            out.extend(ts.into_iter().map(Piece::Token));
        }
        let mut out = Vec::new();
        all(&self.header, &mut out);
        out.push(Piece::End);
        for item in &self.items {
            match item {
                Item::Line(ts) => all(ts, &mut out),
                Item::Block(b) => {
                    all(&b.head, &mut out);
                    out.push(Piece::Token(&b.open));
                    for e in &b.entries {
                        match e {
                            Entry::Line(ts) => all(ts, &mut out),
                            Entry::Named { name, rest } => {
                                out.push(Piece::Token(name));
                                all(rest, &mut out);
                            }
                            Entry::Table {
                                head,
                                open,
                                rows,
                                close,
                            } => {
                                all(head, &mut out);
                                out.push(Piece::Token(open));
                                for r in rows {
                                    all(r.inputs.iter().flatten(), &mut out);
                                    out.push(Piece::Token(&r.arrow));
                                    all(r.outputs.iter().flatten(), &mut out);
                                    all(&r.weight, &mut out);
                                    out.push(Piece::End);
                                }
                                out.push(Piece::Token(close));
                            }
                        }
                        out.push(Piece::End);
                    }
                    out.push(Piece::Token(&b.close));
                }
            }
            out.push(Piece::End);
        }
        out.push(Piece::Token(&self.end));
        out
    }
}

/// Builds the layout of a file the grammar accepted.
pub(super) fn build(file: FileId, text: &str, pair: Pair<'_, Rule>) -> Result<Layout, Diagnostic> {
    let mut b = Builder {
        file,
        text,
        last: 0,
        started: false,
    };
    let mut header = Vec::new();
    let mut items = Vec::new();
    for p in pair.into_inner() {
        match p.as_rule() {
            Rule::header => b.tokens(p, Rule::header, &mut header)?,
            Rule::EOI => {}
            Rule::profile_item | Rule::use_item => {
                let mut ts = Vec::new();
                b.tokens(p, Rule::file, &mut ts)?;
                items.push(Item::Line(ts));
            }
            _ => items.push(Item::Block(b.block(p)?)),
        }
    }
    let end = b.token(text.len(), text.len(), TokenKind::Word)?;
    Ok(Layout { header, items, end })
}

struct Builder<'t> {
    file: FileId,
    text: &'t str,
    /// Where the last token ended.
    last: usize,
    /// Whether a token has been made: what comes before the first one starts a line.
    started: bool,
}

impl Builder<'_> {
    /// A token from `start` to `end`, with the comments between the last token and it.
    fn token(&mut self, start: usize, end: usize, kind: TokenKind) -> Result<Token, Diagnostic> {
        let gap = &self.text[self.last..start];
        let mut comments = Vec::new();
        let mut newlines = if self.started { 0 } else { 1 };
        let mut i = 0;
        let b = gap.as_bytes();
        while i < b.len() {
            let rest = &gap[i..];
            if rest.starts_with("//") || rest.starts_with("/*") {
                let line = rest.starts_with("//");
                let len = if line {
                    rest.find('\n').unwrap_or(rest.len())
                } else {
                    rest.find("*/").map(|e| e + 2).unwrap_or(rest.len())
                };
                comments.push(Comment {
                    text: rest[..len].trim_end().to_string(),
                    line,
                    own_line: newlines > 0,
                    blank_before: newlines > 1 && self.started,
                });
                newlines = 0;
                i += len;
                continue;
            }
            let c = rest.chars().next().expect("inside the gap");
            match c {
                '\n' => newlines += 1,
                ' ' | '\t' | '\r' | '\u{feff}' | ',' | ';' => {}
                _ => {
                    return Err(Diagnostic::new(
                        Code::Syntax,
                        Span::new(self.file, self.last + i, self.last + i + c.len_utf8()),
                        "fzc fmt cannot lay out this file: it does not know this character's place",
                    )
                    .with_label("not a token, a comment or white space"))
                }
            }
            i += c.len_utf8();
        }
        let token = Token {
            kind,
            text: self.text[start..end].to_string(),
            comments,
            own_line: newlines > 0,
            blank_before: newlines > 1 && self.started,
        };
        self.last = end;
        self.started = true;
        Ok(token)
    }

    /// The leaf tokens of `pair`, in order; `parent` is the rule holding it.
    fn tokens(
        &mut self,
        pair: Pair<'_, Rule>,
        parent: Rule,
        out: &mut Vec<Token>,
    ) -> Result<(), Diagnostic> {
        let this = pair.as_rule();
        let mut inner = pair.clone().into_inner().peekable();
        if inner.peek().is_some() {
            for p in inner {
                self.tokens(p, this, out)?;
            }
            return Ok(());
        }
        // A row's end is a line break, `;` or nothing: white space to the layout.
        if matches!(this, Rule::row_end | Rule::EOI) {
            return Ok(());
        }
        let span = pair.as_span();
        let end = span.start() + content_end(span.as_str());
        if end == span.start() {
            return Ok(());
        }
        let kind = match this {
            Rule::lparen
                if matches!(
                    parent,
                    Rule::shape | Rule::call | Rule::defuzzify_opt | Rule::activation_opt
                ) =>
            {
                TokenKind::CallOpen
            }
            Rule::lparen => TokenKind::Open,
            Rule::rparen => TokenKind::Close,
            Rule::comma => TokenKind::Comma,
            Rule::colon => TokenKind::Colon,
            Rule::neg_op => TokenKind::Unary,
            _ => TokenKind::Word,
        };
        out.push(self.token(span.start(), end, kind)?);
        Ok(())
    }

    fn one(&mut self, pair: Pair<'_, Rule>, parent: Rule) -> Result<Token, Diagnostic> {
        let mut ts = Vec::new();
        self.tokens(pair, parent, &mut ts)?;
        Ok(ts.pop().expect("a punctuation rule is one token"))
    }

    /// A declaration or block: its head up to `{`, its entries, `}`.
    fn block(&mut self, pair: Pair<'_, Rule>) -> Result<Block, Diagnostic> {
        let this = pair.as_rule();
        let mut head = Vec::new();
        let mut open = None;
        let mut entries = Vec::new();
        let mut close = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::lbrace => open = Some(self.one(p, this)?),
                Rule::rbrace => close = Some(self.one(p, this)?),
                Rule::var_body | Rule::block_body => {
                    for e in p.into_inner() {
                        entries.push(self.entry(e)?);
                    }
                }
                Rule::behaviour_entry => entries.push(self.entry(p)?),
                _ => self.tokens(p, this, &mut head)?,
            }
        }
        Ok(Block {
            head,
            open: open.expect("a block has `{`"),
            entries,
            close: close.expect("a block has `}`"),
        })
    }

    fn entry(&mut self, pair: Pair<'_, Rule>) -> Result<Entry, Diagnostic> {
        let this = pair.as_rule();
        match this {
            Rule::term_def | Rule::behaviour_entry => {
                let mut ts = Vec::new();
                self.tokens(pair, this, &mut ts)?;
                let rest = ts.split_off(1);
                let name = ts.pop().expect("an entry starts with its name");
                Ok(Entry::Named { name, rest })
            }
            Rule::table => {
                let mut head = Vec::new();
                let mut open = None;
                let mut rows = Vec::new();
                let mut close = None;
                for p in pair.into_inner() {
                    match p.as_rule() {
                        Rule::lbrace => open = Some(self.one(p, this)?),
                        Rule::rbrace => close = Some(self.one(p, this)?),
                        Rule::table_row => rows.push(self.row(p)?),
                        _ => self.tokens(p, this, &mut head)?,
                    }
                }
                Ok(Entry::Table {
                    head,
                    open: open.expect("a table has `{`"),
                    rows,
                    close: close.expect("a table has `}`"),
                })
            }
            _ => {
                let mut ts = Vec::new();
                self.tokens(pair, this, &mut ts)?;
                Ok(Entry::Line(ts))
            }
        }
    }

    fn row(&mut self, pair: Pair<'_, Rule>) -> Result<Row, Diagnostic> {
        let mut inputs = None;
        let mut arrow = None;
        let mut outputs = None;
        let mut weight = Vec::new();
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::cells => {
                    let mut cells = Vec::new();
                    for cell in p.into_inner() {
                        let mut ts = Vec::new();
                        self.tokens(cell, Rule::cells, &mut ts)?;
                        cells.push(ts);
                    }
                    if inputs.is_none() {
                        inputs = Some(cells);
                    } else {
                        outputs = Some(cells);
                    }
                }
                Rule::arrow => arrow = Some(self.one(p, Rule::table_row)?),
                Rule::row_weight => self.tokens(p, Rule::table_row, &mut weight)?,
                _ => {}
            }
        }
        Ok(Row {
            inputs: inputs.expect("a row has input cells"),
            arrow: arrow.expect("a row has `=>`"),
            outputs: outputs.expect("a row has output cells"),
            weight,
        })
    }
}
