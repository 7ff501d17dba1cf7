//! FLD, fuzzylite's data format: whitespace-separated numbers, one row per line, an
//! optional header of names on the first line, `#` comments. CSV (`parse_csv`) gives the
//! same table from comma-separated rows.

/// A parsed FLD table.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The names of the first line, when it was a header.
    pub header: Option<Vec<String>>,
    /// Each row's values with its 1-based line number.
    pub rows: Vec<(usize, Vec<f64>)>,
}

/// A problem in an FLD or CSV text: 1-based line and column, and what was expected.
pub type Error = crate::source::Located;

/// Parses a number as FLD writes it: decimal, `nan`, `inf`, `-inf`.
pub fn parse_number(s: &str) -> Option<f64> {
    match s {
        "nan" | "NaN" => Some(f64::NAN),
        "inf" | "+inf" => Some(f64::INFINITY),
        "-inf" => Some(f64::NEG_INFINITY),
        _ if s
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')) =>
        {
            s.parse().ok()
        }
        _ => None,
    }
}

pub fn parse(text: &str) -> Result<Table, Error> {
    let mut reader = Reader::default();
    let mut rows = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        if let Some(values) = reader.line(raw, i + 1)? {
            rows.push((i + 1, values));
        }
    }
    Ok(Table {
        header: reader.header,
        rows,
    })
}

/// FLD read one line at a time, as [`parse`] reads a whole text: the header (when the
/// first line that is not a comment is one), then rows.
#[derive(Debug, Clone, Default)]
pub struct Reader {
    /// The names of the header, once one was read.
    pub header: Option<Vec<String>>,
    /// Whether a line other than a comment was read.
    started: bool,
}

impl Reader {
    /// Line `line` (1-based) of the text: its values when it is a row, None for a
    /// comment, an empty line or the header.
    pub fn line(&mut self, raw: &str, line: usize) -> Result<Option<Vec<f64>>, Error> {
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            return Ok(None);
        }
        let tokens: Vec<(usize, &str)> = tokens(raw)
            .into_iter()
            .take_while(|(_, t)| !t.starts_with('#'))
            .collect();
        let parsed: Vec<Option<f64>> = tokens.iter().map(|(_, t)| parse_number(t)).collect();
        if !self.started && parsed.iter().any(|v| v.is_none()) {
            self.started = true;
            // A column named twice would leave one of them unread.
            for (k, (col, name)) in tokens.iter().enumerate() {
                if let Some((first_col, _)) = tokens[..k].iter().find(|(_, t)| t == name) {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: format!(
                            "column `{name}` is named twice in the header (first at column {})",
                            first_col + 1
                        ),
                    });
                }
            }
            self.header = Some(tokens.iter().map(|(_, t)| t.to_string()).collect());
            return Ok(None);
        }
        self.started = true;
        let mut values = Vec::with_capacity(parsed.len());
        for ((col, tok), v) in tokens.iter().zip(parsed) {
            match v {
                Some(v) => values.push(v),
                None => {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: format!("expected a number, found `{tok}`"),
                    })
                }
            }
        }
        Ok(Some(values))
    }
}

/// Parses comma-separated rows: a header of names on the first line (optional, as in
/// FLD: a first line of numbers is a row), cells trimmed of spaces, names in double
/// quotes unquoted, lines starting with `#` skipped. Every row has as many cells as
/// the first line.
pub fn parse_csv(text: &str) -> Result<Table, Error> {
    let mut header: Option<Vec<String>> = None;
    let mut rows = Vec::new();
    let mut width = None;
    for (i, raw) in text.lines().enumerate() {
        let raw = if i == 0 {
            raw.trim_start_matches('\u{feff}')
        } else {
            raw
        };
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let cells = cells(raw);
        let line = i + 1;
        match width {
            None => width = Some(cells.len()),
            Some(w) if w != cells.len() => {
                return Err(Error {
                    line,
                    column: 1,
                    message: format!(
                        "expected {w} comma-separated values, as on the first line, found {}",
                        cells.len()
                    ),
                })
            }
            Some(_) => {}
        }
        let parsed: Vec<Option<f64>> = cells.iter().map(|(_, c)| parse_number(c)).collect();
        if header.is_none() && rows.is_empty() && parsed.iter().any(|v| v.is_none()) {
            let names: Vec<String> = cells
                .iter()
                .map(|(_, c)| c.trim_matches('"').to_string())
                .collect();
            for (k, (col, _)) in cells.iter().enumerate() {
                let name = &names[k];
                if name.is_empty() {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: "a column of the header has no name".into(),
                    });
                }
                if let Some(first) = names[..k].iter().position(|n| n == name) {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: format!(
                            "column `{name}` is named twice in the header (first at column {})",
                            cells[first].0 + 1
                        ),
                    });
                }
            }
            header = Some(names);
            continue;
        }
        let mut values = Vec::with_capacity(cells.len());
        for ((col, cell), v) in cells.iter().zip(parsed) {
            match v {
                Some(v) => values.push(v),
                None if cell.is_empty() => {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: "expected a number, found an empty cell".into(),
                    })
                }
                None => {
                    return Err(Error {
                        line,
                        column: col + 1,
                        message: format!("expected a number, found `{cell}`"),
                    })
                }
            }
        }
        rows.push((line, values));
    }
    Ok(Table { header, rows })
}

/// Whether `text` reads as CSV: its first line that is neither blank nor a comment
/// has a comma.
pub fn looks_like_csv(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .is_some_and(|l| l.contains(','))
}

/// The comma-separated cells of a line, trimmed, with the 0-based character column of
/// each cell's first character (of its comma's position when it is empty).
fn cells(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut col = 0;
    for part in line.split(',') {
        let lead = part.chars().take_while(|c| c.is_whitespace()).count();
        out.push((col + lead, part.trim()));
        col += part.chars().count() + 1;
    }
    out
}

/// Whitespace-separated tokens with their 0-based character columns.
fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    let mut start_col = 0;
    for (col, (i, c)) in line.char_indices().enumerate() {
        if c.is_whitespace() {
            if let Some(s) = start.take() {
                out.push((start_col, &line[s..i]));
            }
        } else if start.is_none() {
            start = Some(i);
            start_col = col;
        }
    }
    if let Some(s) = start {
        out.push((start_col, &line[s..]));
    }
    out
}

/// A value with `decimals` digits after the point, as fuzzylite prints it: `nan`, `inf`,
/// `-inf`, and no negative zero.
pub fn format_value(v: f64, decimals: usize) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf" } else { "-inf" }.into();
    }
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_header_names_each_column_once() {
        let e = parse("a b a\n1 2 3\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 5));
        assert!(e.message.contains("`a` is named twice"), "{}", e.message);
    }

    #[test]
    fn header_is_optional_and_comments_are_skipped() {
        let t = parse("# data\na b\n0.5 nan\n# note\n1 -inf # end\n").unwrap();
        assert_eq!(t.header, Some(vec!["a".into(), "b".into()]));
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[1].0, 5);
        assert!(t.rows[0].1[1].is_nan());
        let t = parse("0 1\n2 3\n").unwrap();
        assert_eq!(t.header, None);
        let e = parse("0 1\n2 x\n").unwrap_err();
        assert_eq!((e.line, e.column), (2, 3));
    }

    #[test]
    fn csv_has_a_header_and_rows_of_the_same_width() {
        let t = parse_csv("# data\n\"a\", b\n0.5, nan\n1,-inf\n").unwrap();
        assert_eq!(t.header, Some(vec!["a".into(), "b".into()]));
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[1], (4, vec![1.0, f64::NEG_INFINITY]));
        assert!(t.rows[0].1[1].is_nan());
        let t = parse_csv("3,8\n").unwrap();
        assert_eq!((t.header, t.rows), (None, vec![(1, vec![3.0, 8.0])]));
        let e = parse_csv("a,b\n1,2,3\n").unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("expected 2"), "{}", e.message);
        let e = parse_csv("a,b\n1, x\n").unwrap_err();
        assert_eq!((e.line, e.column), (2, 4));
        let e = parse_csv("a,b\n1,\n").unwrap_err();
        assert_eq!((e.line, e.column), (2, 3));
        assert!(e.message.contains("empty cell"));
        let e = parse_csv("a,b,a\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 5));
        assert!(looks_like_csv("# c\n3,8\n") && !looks_like_csv("3 8\n"));
    }

    #[test]
    fn values_print_as_fuzzylite_prints_them() {
        assert_eq!(format_value(-0.0004, 3), "0.000");
        assert_eq!(format_value(0.5, 3), "0.500");
        assert_eq!(format_value(f64::NEG_INFINITY, 3), "-inf");
        assert_eq!(format_value(f64::NAN, 9), "nan");
    }
}
