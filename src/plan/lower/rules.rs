//! A block's rules: each condition as ops over slots, its weight and its conclusions.

use super::Lowering;
use crate::model::*;
use crate::plan::*;

/// Whether a condition is a chain `((p1 and p2) and p3) …` with a proposition on the
/// right of every `and`.
pub(super) fn left_deep(c: &Condition) -> bool {
    match c {
        Condition::And(a, b) => left_deep(a) && matches!(**b, Condition::Prop { .. }),
        Condition::Prop { .. } => true,
        _ => false,
    }
}

impl Lowering<'_> {
    pub(super) fn block(&mut self, b: &RuleBlock) {
        let index = Id::new(self.plan.blocks.len());
        let first_rule = self.plan.rules.len();
        for r in &b.rules {
            let ops_start = self.plan.ops.len() as u32;
            let condition = self.condition(&r.condition, b);
            let c0 = self.plan.conclusions.len() as u32;
            for c in &r.conclusions {
                let h0 = self.plan.hedges.len() as u32;
                let (target, term) = match c {
                    Conclusion::Term {
                        output,
                        hedges,
                        term,
                    } => {
                        self.plan.hedges.extend_from_slice(hedges);
                        (
                            Target::Output((*output).into()),
                            self.global_term(VarRef::Output(*output), *term),
                        )
                    }
                    Conclusion::Behaviour(bid) => (Target::Behaviour(bid.0), Id::new(0)),
                };
                self.plan.conclusions.push(PlanConclusion {
                    target,
                    term,
                    hedges: h0..self.plan.hedges.len() as u32,
                });
            }
            let location = self.location(r.span);
            self.plan.rules.push(PlanRule {
                block: index,
                ops: ops_start..self.plan.ops.len() as u32,
                condition,
                weight: r.weight,
                conclusions: c0..self.plan.conclusions.len() as u32,
                location,
            });
        }
        let location = self.location(b.span);
        let index = self.index(b, first_rule);
        self.plan.blocks.push(PlanBlock {
            name: b.name.clone(),
            enabled: b.enabled,
            rules: Ids::since(first_rule, &self.plan.rules),
            activation: b.activation,
            implication: b.implication,
            conjunction: b.conjunction,
            index,
            location,
        });
    }

    /// Emits the ops of a condition; returns the slot holding its value.
    pub(super) fn condition(&mut self, c: &Condition, b: &RuleBlock) -> Slot {
        match c {
            Condition::Prop { var, hedges, term } => {
                let enabled = match var {
                    VarRef::Input(i) => self.plan.inputs[i.0 as usize].enabled,
                    VarRef::Output(o) => self.plan.outputs[o.0 as usize].var.enabled,
                };
                if !enabled {
                    // A disabled variable's proposition is 0, hedges and all (fuzzylite).
                    let out = self.slot();
                    self.plan.ops.push(Op::Const { value: 0.0, out });
                    return out;
                }
                let mut slot = match (var, term) {
                    (_, None) => {
                        let out = self.slot();
                        self.plan.ops.push(Op::Const { value: 1.0, out });
                        out
                    }
                    (VarRef::Input(i), Some(t)) => {
                        let term = self.global_term(*var, *t);
                        // The prelude holds every membership a condition reads.
                        *self
                            .fuzzified
                            .get(&((*i).into(), term))
                            .expect("a membership of the prelude")
                    }
                    (VarRef::Output(o), Some(t)) => {
                        let term = self.global_term(*var, *t);
                        let out = self.slot();
                        self.plan.ops.push(Op::OutputDegree {
                            output: (*o).into(),
                            term,
                            out,
                        });
                        out
                    }
                };
                // `any` is written last and applies first; hedges apply right to left.
                for h in hedges.iter().rev() {
                    if *h == Hedge::Any && term.is_none() {
                        continue;
                    }
                    let out = self.slot();
                    self.plan.ops.push(Op::Hedge {
                        hedge: *h,
                        arg: slot,
                        out,
                    });
                    slot = out;
                }
                slot
            }
            Condition::Not(inner) => {
                let arg = self.condition(inner, b);
                let out = self.slot();
                self.plan.ops.push(Op::Complement { arg, out });
                out
            }
            Condition::And(x, y) => {
                let a = self.condition(x, b);
                let bb = self.condition(y, b);
                let out = self.slot();
                // The checker refuses `and` under `conjunction none`.
                let norm = b.conjunction.unwrap_or(TNorm::Minimum);
                self.plan.ops.push(Op::And {
                    norm,
                    a,
                    b: bb,
                    out,
                });
                out
            }
            Condition::Or(x, y) => {
                let a = self.condition(x, b);
                let bb = self.condition(y, b);
                let out = self.slot();
                let norm = b.disjunction.unwrap_or(SNorm::Maximum);
                self.plan.ops.push(Op::Or {
                    norm,
                    a,
                    b: bb,
                    out,
                });
                out
            }
            Condition::Always => {
                let out = self.slot();
                self.plan.ops.push(Op::Const { value: 1.0, out });
                out
            }
        }
    }
}
