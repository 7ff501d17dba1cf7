//! The prelude: each input's membership of each term it is asked for, once, in lanes of
//! four where the shapes allow.

use super::Lowering;
use crate::fuzzy::{LaneShape, Tol};
use crate::model::TermId;
use crate::model::*;
use crate::plan::*;

impl Lowering<'_> {
    /// The prelude: every membership of an enabled input that a condition reads, once
    /// per (input, term), in the order the rules read them. The triangles, trapezoids and
    /// ramps come first, grouped by shape four at a time into [`Lanes`] of four
    /// consecutive slots; the rest follow, in `prelude_rest`.
    pub(super) fn prelude(&mut self, model: &Model) {
        fn props(c: &Condition, out: &mut Vec<(InputId, TermId)>) {
            match c {
                Condition::Prop {
                    var: VarRef::Input(i),
                    term: Some(t),
                    ..
                } => out.push((*i, *t)),
                Condition::Not(a) => props(a, out),
                Condition::And(a, b) | Condition::Or(a, b) => {
                    props(a, out);
                    props(b, out);
                }
                _ => {}
            }
        }
        let mut read = Vec::new();
        for b in model.blocks.iter().chain(&model.contexts) {
            for r in &b.rules {
                props(&r.condition, &mut read);
            }
        }
        let mut used: Vec<(Id<PlanVar>, Id<PlanTerm>)> = Vec::new();
        for (i, t) in read {
            let term = self.global_term(VarRef::Input(i), t);
            let input: Id<PlanVar> = i.into();
            if self.plan.inputs[input].enabled && !used.contains(&(input, term)) {
                used.push((input, term));
            }
        }
        let tol = Tol::of(self.plan.profile);
        // Per shape: each lane's input, term, parameters, height and sign.
        type Lane = (Id<PlanVar>, Id<PlanTerm>, [f64; 4], f64, f64);
        let mut groups: [Vec<Lane>; 3] = Default::default();
        let mut rest = Vec::new();
        for (input, term) in used {
            let t = &self.plan.terms[term];
            let p = &self.plan.params[t.params.start as usize..t.params.end as usize];
            match LaneShape::of(t.shape, p, t.height, tol) {
                Some((shape, params, sign)) => {
                    groups[shape as usize].push((input, term, params, t.height, sign))
                }
                None => rest.push((input, term)),
            }
        }
        let shapes = [LaneShape::Triangle, LaneShape::Trapezoid, LaneShape::Ramp];
        for (shape, group) in shapes.into_iter().zip(&groups) {
            for chunk in group.chunks(4) {
                let base = self.plan.slots;
                self.plan.slots += 4;
                let mut l = Lanes {
                    shape,
                    len: chunk.len() as u32,
                    input: [chunk[0].0; 4],
                    out: [0, 1, 2, 3].map(|k| Slot(base + k)),
                    params: [[0.0; 4]; 4],
                    height: [0.0; 4],
                    sign: [1.0; 4],
                };
                for k in 0..4 {
                    let (input, _, params, height, sign) = chunk[k.min(chunk.len() - 1)];
                    l.input[k] = input;
                    for (i, v) in params.into_iter().enumerate() {
                        l.params[i][k] = v;
                    }
                    l.height[k] = height;
                    l.sign[k] = sign;
                }
                for (k, &(input, term, ..)) in chunk.iter().enumerate() {
                    self.fuzzify(input, term, l.out[k]);
                }
                self.plan.prelude_lanes.push(l);
            }
        }
        for (input, term) in rest {
            self.plan.prelude_rest.push(self.plan.prelude.len() as u32);
            let out = self.slot();
            self.fuzzify(input, term, out);
        }
    }

    /// The prelude op of `input`'s `term`, writing `out`.
    pub(super) fn fuzzify(&mut self, input: Id<PlanVar>, term: Id<PlanTerm>, out: Slot) {
        self.plan.prelude.push(Op::Fuzzify { input, term, out });
        self.fuzzified.insert((input, term), out);
    }
}
