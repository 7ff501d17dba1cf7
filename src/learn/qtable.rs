//! Q-tables as versioned JSON: state and decision labels, the parameters they were
//! learned with, the rule files' paths and hashes, and the values.

use serde::{Deserialize, Serialize};

use super::{state_labels, Config};
use crate::source::Located;

pub(crate) const FORMAT: &str = "fzc-qtable";
/// Version 2 names the supervisor from the table's own file; version 1 (still read)
/// named it from the current directory.
pub const QTABLE_VERSION: u32 = 2;

/// A rule file a table was learned against.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleFile {
    pub path: String,
    /// FNV-1a 64 of the file's text, in hex.
    pub hash: String,
}

/// Q(s, d) over an experiment's states (the paper's 96, or the navigation states) and a
/// set of decisions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QTable {
    pub format: String,
    pub version: u32,
    pub states: Vec<String>,
    pub decisions: Vec<String>,
    pub parameters: Config,
    pub rules: Vec<RuleFile>,
    /// Episodes learned, over every run that resumed this table.
    pub episodes: u32,
    /// `values[state][decision]`.
    pub values: Vec<Vec<f64>>,
}

/// FNV-1a, 64 bits: a stable hash of a rule file's text.
pub fn hash(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

impl QTable {
    /// A table of zeros.
    pub fn new(decisions: Vec<String>, parameters: Config, rules: Vec<RuleFile>) -> QTable {
        let n = decisions.len();
        let states = state_labels(&parameters, &decisions);
        QTable {
            format: FORMAT.into(),
            version: QTABLE_VERSION,
            values: vec![vec![0.0; n]; states.len()],
            states,
            decisions,
            parameters,
            rules,
            episodes: 0,
        }
    }

    pub fn max(&self, s: usize) -> f64 {
        self.values[s]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The best-valued decision; the first on a tie.
    pub(crate) fn argmax(&self, s: usize) -> usize {
        self.argmax_among(s, &[])
    }

    /// The best-valued decision among the allowed ones (all when `allowed` is empty);
    /// the first on a tie.
    pub(crate) fn argmax_among(&self, s: usize, allowed: &[bool]) -> usize {
        let ok = |i: usize| allowed.get(i).copied().unwrap_or(true);
        let row = &self.values[s];
        let mut best: Option<usize> = None;
        for (i, &v) in row.iter().enumerate() {
            if ok(i) && best.is_none_or(|b| v > row[b]) {
                best = Some(i);
            }
        }
        best.unwrap_or(0)
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a table serializes");
        s.push('\n');
        s
    }

    /// Reads a table.
    pub fn parse(text: &str) -> Result<QTable, Located> {
        let at_start = |message: String| Located {
            line: 1,
            column: 1,
            message,
        };
        let t: QTable = serde_json::from_str(text).map_err(|e| {
            let msg = e.to_string();
            // serde_json appends " at line L column C"; keep the words only.
            let words = msg.split(" at line ").next().unwrap_or(&msg).to_string();
            Located {
                line: e.line().max(1),
                column: e.column().max(1),
                message: words,
            }
        })?;
        if t.format != FORMAT {
            return Err(at_start(format!(
                "not a Q-table: `format` is \"{}\", expected \"{FORMAT}\"",
                t.format
            )));
        }
        if !(1..=QTABLE_VERSION).contains(&t.version) {
            return Err(at_start(format!(
                "Q-table version {} is not known to this fzc, which reads version {QTABLE_VERSION}",
                t.version
            )));
        }
        if t.decisions.is_empty() {
            return Err(at_start("the table has no decisions".into()));
        }
        if let Err((key, m)) = t.parameters.validate() {
            return Err(at_start(format!("parameters: {m} (`{key}`)")));
        }
        let labels = state_labels(&t.parameters, &t.decisions);
        if t.states != labels {
            return Err(at_start(format!(
                "the table's states are not the {} states its parameters (`states = \"{}\"`) and decisions make",
                labels.len(),
                t.parameters.states.name()
            )));
        }
        if t.values.len() != labels.len() {
            return Err(at_start(format!(
                "the table has {} rows of values, expected {}",
                t.values.len(),
                labels.len()
            )));
        }
        for (i, row) in t.values.iter().enumerate() {
            if row.len() != t.decisions.len() || row.iter().any(|v| !v.is_finite()) {
                return Err(at_start(format!(
                    "row {i} of the values needs {} finite numbers",
                    t.decisions.len()
                )));
            }
        }
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_round_trips_and_a_damaged_one_is_an_error() {
        let mut t = QTable::new(
            vec!["a".into(), "b".into()],
            Config::default(),
            vec![RuleFile {
                path: "rules/supervisor.fz".into(),
                hash: hash("x"),
            }],
        );
        t.values[5][1] = 1234.5678901234567;
        let json = t.to_json();
        assert_eq!(QTable::parse(&json).unwrap(), t);
        let cut = &json[..json.len() / 2];
        let e = QTable::parse(cut).unwrap_err();
        let (line, msg) = (e.line, e.message);
        assert!(line > 1, "{msg}");
        let wrong = json.replace("\"version\": 2", "\"version\": 7");
        assert!(QTable::parse(&wrong)
            .unwrap_err()
            .message
            .contains("version 7"));
        assert!(QTable::parse("[]").is_err());
        assert!(QTable::parse("").is_err());
    }
}
