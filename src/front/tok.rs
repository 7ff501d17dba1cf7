//! A piece of a source text with its byte offset: what the line-based readers (FLL, FIS,
//! FCL) cut their text into, so that every diagnostic they make points into the file.

/// A piece of a source text and where it starts, in bytes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok<'a> {
    pub text: &'a str,
    pub at: usize,
}

impl<'a> Tok<'a> {
    /// Without white space at either end.
    pub fn trim(self) -> Tok<'a> {
        let lead = self.text.len() - self.text.trim_start().len();
        Tok {
            text: self.text.trim(),
            at: self.at + lead,
        }
    }

    /// The parts before and after the first `pat`.
    pub fn split_once(self, pat: &str) -> Option<(Tok<'a>, Tok<'a>)> {
        let i = self.text.find(pat)?;
        Some((
            Tok {
                text: &self.text[..i],
                at: self.at,
            },
            Tok {
                text: &self.text[i + pat.len()..],
                at: self.at + i + pat.len(),
            },
        ))
    }

    /// The words between white space.
    pub fn words(self) -> Vec<Tok<'a>> {
        let mut out = Vec::new();
        let mut start = None;
        for (i, c) in self.text.char_indices() {
            if c.is_whitespace() {
                if let Some(s) = start.take() {
                    out.push(Tok {
                        text: &self.text[s..i],
                        at: self.at + s,
                    });
                }
            } else if start.is_none() {
                start = Some(i);
            }
        }
        if let Some(s) = start {
            out.push(Tok {
                text: &self.text[s..],
                at: self.at + s,
            });
        }
        out
    }
}
