//! Warnings about what a file defines but does not use, and universes left uncovered.

use super::error::Error;
use super::FileChecker;
use crate::model::*;

impl FileChecker<'_, '_> {
    /// Unused items (in a file without errors, which would make them unused) and
    /// uncovered universes; a module reports only the latter, since what it defines is
    /// for others to use.
    pub(super) fn report_unused(&mut self) {
        let unused = self.errors == 0
            && !self.use_failed
            && self.file.kind != crate::front::fz::ast::FileKind::Module;
        let mut problems = Vec::new();
        let refs = (0..self.inputs.len())
            .map(|i| VarRef::Input(InputId(i as u32)))
            .chain((0..self.outputs.len()).map(|o| VarRef::Output(OutputId(o as u32))));
        for r in refs {
            let v = self.var(r);
            if !v.local {
                continue;
            }
            if matches!(r, VarRef::Input(_)) && !self.broken_vars.contains(&v.name) {
                let gaps = uncovered(v);
                if !gaps.is_empty() {
                    problems.push(Error::Uncovered {
                        var: v.name.clone(),
                        gaps,
                        span: v.span,
                    });
                }
            }
            if !unused {
                continue;
            }
            let used = match r {
                VarRef::Input(_) => self.used_vars.contains(&r),
                VarRef::Output(o) => self.set_outputs.contains(&o),
            };
            if !used {
                problems.push(Error::UnusedVariable {
                    name: v.name.clone(),
                    what: if matches!(r, VarRef::Input(_)) {
                        "input"
                    } else {
                        "output"
                    },
                    span: v.span,
                });
                continue;
            }
            for (i, t) in v.terms.iter().enumerate() {
                if !self.used_terms.contains(&(r, TermId(i as u32))) {
                    problems.push(Error::UnusedTerm {
                        var: v.name.clone(),
                        term: t.name.clone(),
                        span: t.span,
                    });
                }
            }
        }
        for (i, b) in self.behaviours.iter().enumerate() {
            if unused && !self.used_behaviours.contains(&BehaviourId(i as u32)) {
                problems.push(Error::UnusedBehaviour {
                    name: b.name.clone(),
                    span: b.span,
                });
            }
        }
        for p in problems {
            self.error(p);
        }
    }
}

/// The open interval where a term's membership is above zero.
fn support(t: &Term) -> Option<(f64, f64)> {
    if t.height <= 0.0 {
        return None;
    }
    let p = &t.params;
    let all = Some((f64::NEG_INFINITY, f64::INFINITY));
    match t.shape {
        ShapeKind::Triangle | ShapeKind::Trapezoid | ShapeKind::PiShape => {
            Some((p[0], p[p.len() - 1]))
        }
        ShapeKind::Rectangle => Some((p[0], p[1])),
        ShapeKind::Ramp if p[0] == p[1] => None,
        ShapeKind::Ramp => {
            if p[0] < p[1] {
                Some((p[0], f64::INFINITY))
            } else {
                Some((f64::NEG_INFINITY, p[0]))
            }
        }
        ShapeKind::SShape => Some((p[0], f64::INFINITY)),
        ShapeKind::ZShape => Some((f64::NEG_INFINITY, p[0].max(p[1]))),
        ShapeKind::Cosine => Some((p[0] - p[1] / 2.0, p[0] + p[1] / 2.0)),
        ShapeKind::Binary => {
            if p[1] >= p[0] {
                Some((p[0], f64::INFINITY))
            } else {
                Some((f64::NEG_INFINITY, p[0]))
            }
        }
        ShapeKind::Discrete => {
            let xs: Vec<(f64, f64)> = p.chunks(2).map(|c| (c[0], c[1])).collect();
            let first = xs.iter().position(|(_, y)| *y > 0.0)?;
            let last = xs.iter().rposition(|(_, y)| *y > 0.0)?;
            let lo = if first == 0 {
                f64::NEG_INFINITY
            } else {
                xs[first - 1].0
            };
            let hi = if last + 1 == xs.len() {
                f64::INFINITY
            } else {
                xs[last + 1].0
            };
            Some((lo, hi))
        }
        _ => all,
    }
}

/// Parts of the universe, of positive length, where every term is zero.
fn uncovered(v: &Variable) -> Vec<(f64, f64)> {
    let mut intervals: Vec<(f64, f64)> = v.terms.iter().filter_map(support).collect();
    intervals.sort_by(|a, b| a.0.total_cmp(&b.0));
    let tolerance = 1e-9 * (v.hi - v.lo).abs().max(1.0);
    let mut gaps = Vec::new();
    let mut reach = v.lo;
    for (a, b) in intervals {
        if a > reach + tolerance && reach < v.hi {
            gaps.push((reach, a.min(v.hi)));
        }
        reach = reach.max(b);
    }
    if reach < v.hi - tolerance {
        gaps.push((reach, v.hi));
    }
    gaps
}
