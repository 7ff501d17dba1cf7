//! "Did you mean": the closest known name by edit distance.

/// Names from other tools for what fzc calls otherwise.
const SYNONYMS: &[(&str, &str)] = &[
    ("ln", "log"),
    ("power", "pow"),
    ("min", "minimum"),
    ("max", "maximum"),
    ("prod", "algebraic_product"),
    ("product", "algebraic_product"),
    ("sum", "algebraic_sum"),
    ("cog", "centroid"),
    ("center_of_gravity", "centroid"),
    ("mom", "mean_of_maximum"),
    ("gauss", "gaussian"),
    ("gaussmf", "gaussian"),
    ("trimf", "triangle"),
    ("trapmf", "trapezoid"),
    ("meters", "m"),
    ("metres", "m"),
    ("degrees", "deg"),
];

/// Names longer than this get no suggestion: no one mistypes a name that long, and the
/// edit distance grows with the product of the lengths.
const MAX_NAME: usize = 64;
/// At most this many candidates are compared (a file of 100,000 terms).
const MAX_CANDIDATES: usize = 10_000;

/// The candidate closest to `name`, if it is close enough to be a likely typo.
pub fn best<'a>(name: &str, candidates: &'a [String]) -> Option<&'a str> {
    if let Some((_, to)) = SYNONYMS
        .iter()
        .find(|(from, _)| from.eq_ignore_ascii_case(name))
    {
        if let Some(c) = candidates.iter().find(|c| c == to) {
            return Some(c.as_str());
        }
    }
    let len = name.chars().count();
    if len > MAX_NAME {
        return None;
    }
    let limit = (len / 3).max(1);
    let lower = name.to_lowercase();
    candidates
        .iter()
        .take(MAX_CANDIDATES)
        // Lengths further apart than the limit cannot be within it: no distance needed.
        .filter(|c| c.chars().count().abs_diff(len) <= limit)
        .map(|c| (distance(&lower, &c.to_lowercase()), c))
        .filter(|(d, c)| *d <= limit && c.as_str() != name)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c.as_str())
        .or_else(|| {
            // An abbreviation: `min` for `minimum`.
            (name.len() >= 3)
                .then(|| {
                    candidates
                        .iter()
                        .filter(|c| c.starts_with(name) && c.as_str() != name)
                        .min_by_key(|c| c.len())
                })
                .flatten()
                .map(|c| c.as_str())
        })
}

/// Edit distance over characters, a swap of neighbours counting as one edit.
fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let w = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        d[i * w] = i;
    }
    for (j, cell) in d.iter_mut().enumerate().take(w) {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[(i - 1) * w + j] + 1)
                .min(d[i * w + j - 1] + 1)
                .min(d[(i - 1) * w + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = best;
        }
    }
    d[a.len() * w + b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn suggests_close_names_only() {
        let c = names(&["near", "small", "big"]);
        assert_eq!(best("naer", &c), Some("near"));
        assert_eq!(best("Near", &c), Some("near"));
        assert_eq!(best("huge", &c), None);
        assert_eq!(
            best("triangel", &names(&["triangle", "trapezoid"])),
            Some("triangle")
        );
    }

    #[test]
    fn long_names_and_many_candidates_are_bounded() {
        // A megabyte-long unknown name against a megabyte-long term: no suggestion,
        // and no quadratic table of their lengths.
        let long = "a".repeat(1 << 20);
        let c = vec![format!("{long}b")];
        assert_eq!(best(&long, &c), None);
        // Lengths too far apart are not compared; a close one still is.
        let many: Vec<String> = (0..200_000).map(|i| format!("term_{i}")).collect();
        assert_eq!(best("term_12x", &many), Some("term_12"));
    }
}
