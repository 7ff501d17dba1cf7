//! Model to Plan, as passes over one [`Lowering`]: the prelude of memberships
//! (`prelude.rs`), each block's rules and conditions (`rules.rs`) and its rule index
//! (`index.rs`), each output's sample tables and moments (`samples.rs`), and the term
//! polylines and their pairwise overlaps that exact centroids use (`pairs.rs`); last,
//! the evaluator's classifications of the whole ([`super::analysis`]).

mod index;
mod pairs;
mod prelude;
mod rules;
mod samples;

use std::collections::HashMap;

use crate::model::TermId;
use crate::model::*;
use crate::plan::*;
use crate::source::SourceMap;

impl Plan {
    /// Lowers a checked Model. Source locations come from `sources`.
    pub fn lower(model: &Model, sources: &SourceMap) -> Plan {
        let mut l = Lowering {
            plan: Plan {
                name: model.name.clone(),
                kind: model.kind,
                profile: model.profile,
                inputs: Vec::new(),
                outputs: Vec::new(),
                behaviours: model.behaviours.iter().map(|b| b.name.clone()).collect(),
                terms: Vec::new(),
                params: Vec::new(),
                formulas: Vec::new(),
                polylines: Vec::new(),
                term_pairs: Vec::new(),
                term_triples: Vec::new(),
                term_unclipped: Vec::new(),
                sample_values: Vec::new(),
                sample_supports: Vec::new(),
                sample_moments: Vec::new(),
                sample_moment_terms: Vec::new(),
                sample_levels: Vec::new(),
                sample_overlaps: Vec::new(),
                sample_pairs: Vec::new(),
                prelude: Vec::new(),
                prelude_lanes: Vec::new(),
                prelude_rest: Vec::new(),
                ops: Vec::new(),
                rules: Vec::new(),
                conclusions: Vec::new(),
                hedges: Vec::new(),
                blocks: Vec::new(),
                slots: 0,
                locations: Vec::new(),
                analysis: Analysis::default(),
            },
            sources,
            fuzzified: HashMap::new(),
            input_terms: Vec::new(),
            output_terms: Vec::new(),
        };
        for v in &model.inputs {
            let var = l.var(v);
            l.input_terms.push(var.terms);
            l.plan.inputs.push(var);
        }
        for o in &model.outputs {
            let var = l.var(&o.var);
            l.output_terms.push(var.terms);
            for t in var.terms {
                l.polyline(t);
            }
            let defuzzifier = o.defuzzifier.map(|d| d.resolved(model.profile));
            l.plan.outputs.push(PlanOutput {
                var,
                aggregation: o.aggregation,
                defuzzifier,
                default: o.default,
                lock_previous: o.lock_previous,
                memory: o.memory,
                samples: None,
                pairs: None,
            });
            let o = l.plan.outputs.len() - 1;
            l.plan.outputs[o].pairs = l.term_pairs(o);
        }
        l.formulas(model);
        for o in 0..l.plan.outputs.len() {
            l.sample_table(o);
        }
        l.prelude(model);
        for b in &model.blocks {
            l.block(b);
        }
        if let Some(c) = &model.contexts {
            l.block(c);
        }
        let mut plan = l.plan;
        plan.analysis = Analysis::of(&plan);
        debug_assert_eq!(plan.validate(), Ok(()));
        plan
    }
}

struct Lowering<'a> {
    plan: Plan,
    sources: &'a SourceMap,
    /// Slots already holding an input's membership of a term.
    fuzzified: HashMap<(Id<PlanVar>, Id<PlanTerm>), Slot>,
    /// Each variable's terms.
    input_terms: Vec<Ids<PlanTerm>>,
    output_terms: Vec<Ids<PlanTerm>>,
}

impl Lowering<'_> {
    fn location(&mut self, span: crate::source::Span) -> u32 {
        self.plan.locations.push(self.sources.short_location(span));
        self.plan.locations.len() as u32 - 1
    }

    fn slot(&mut self) -> Slot {
        self.plan.slots += 1;
        Slot(self.plan.slots - 1)
    }

    fn var(&mut self, v: &Variable) -> PlanVar {
        let start = self.plan.terms.len();
        for t in &v.terms {
            let p0 = self.plan.params.len() as u32;
            self.plan.params.extend_from_slice(&t.params);
            let location = self.location(t.span);
            self.plan.terms.push(PlanTerm {
                name: format!("{}.{}", v.name, t.name),
                shape: t.shape,
                params: p0..self.plan.params.len() as u32,
                height: t.height,
                formula: None,
                polyline: None,
                location,
            });
        }
        let location = self.location(v.span);
        PlanVar {
            name: v.name.clone(),
            lo: v.lo,
            hi: v.hi,
            unit: v.unit,
            enabled: v.enabled,
            lock_range: v.lock_range,
            terms: Ids::since(start, &self.plan.terms),
            location,
        }
    }

    fn formulas(&mut self, model: &Model) {
        let vars = model
            .inputs
            .iter()
            .enumerate()
            .map(|(i, v)| (v, self.input_terms[i]))
            .chain(
                model
                    .outputs
                    .iter()
                    .enumerate()
                    .map(|(o, v)| (&v.var, self.output_terms[o])),
            )
            .collect::<Vec<_>>();
        for (v, terms) in vars {
            for (k, t) in v.terms.iter().enumerate() {
                if let Some(f) = &t.formula {
                    let mut code = Vec::new();
                    postfix(f, &mut code);
                    self.plan.formulas.push(code);
                    self.plan.terms[terms.nth(k)].formula =
                        Some(self.plan.formulas.len() as u32 - 1);
                }
            }
        }
    }

    fn global_term(&self, var: VarRef, term: TermId) -> Id<PlanTerm> {
        let terms = match var {
            VarRef::Input(i) => self.input_terms[i.0 as usize],
            VarRef::Output(o) => self.output_terms[o.0 as usize],
        };
        terms.nth(term.0 as usize)
    }
}

/// The plan's inputs are the Model's, in its order: an input's id is its Model id.
impl From<InputId> for Id<PlanVar> {
    fn from(i: InputId) -> Self {
        Id::new(i.0 as usize)
    }
}

/// The plan's outputs are the Model's, in its order.
impl From<OutputId> for Id<PlanOutput> {
    fn from(o: OutputId) -> Self {
        Id::new(o.0 as usize)
    }
}

fn postfix(f: &Formula, code: &mut Vec<FormulaOp>) {
    match f {
        Formula::Number(v) => code.push(FormulaOp::Number(*v)),
        Formula::X => code.push(FormulaOp::X),
        Formula::Var(VarRef::Input(i)) => code.push(FormulaOp::Input((*i).into())),
        Formula::Var(VarRef::Output(o)) => code.push(FormulaOp::Output((*o).into())),
        Formula::Neg(a) => {
            postfix(a, code);
            code.push(FormulaOp::Neg);
        }
        Formula::Binary(op, a, b) => {
            postfix(a, code);
            postfix(b, code);
            code.push(FormulaOp::Binary(*op));
        }
        Formula::Call(func, args) => {
            for a in args {
                postfix(a, code);
            }
            code.push(if args.len() == 2 {
                FormulaOp::Call2(*func)
            } else {
                FormulaOp::Call1(*func)
            });
        }
    }
}
