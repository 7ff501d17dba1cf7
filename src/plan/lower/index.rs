//! A block's rule index: a trie over the rules' factors, so that a rule whose factor is
//! 0 is never visited.

use super::rules::left_deep;
use super::Lowering;
use crate::model::*;
use crate::plan::*;

/// Blocks with fewer rules are evaluated rule by rule.
const INDEX_MIN_RULES: usize = 8;

impl Lowering<'_> {
    /// The factor slots of a conjunction of plain input propositions, left to right.
    pub(super) fn factors(&self, c: &Condition, out: &mut Vec<Slot>) -> bool {
        match c {
            Condition::And(a, b) => self.factors(a, out) && self.factors(b, out),
            Condition::Prop {
                var: VarRef::Input(i),
                hedges,
                term: Some(t),
            } if hedges.is_empty() && self.plan.inputs[i.0 as usize].enabled => {
                let term = self.global_term(VarRef::Input(*i), *t);
                // A factor outside [0, 1] does not absorb: the Hamacher product of
                // -5 and 0.5 is 1.25, the bounded difference of 0 and 1.5 is 0.5.
                if !self.plan.term_in_unit(term) {
                    return false;
                }
                match self.fuzzified.get(&((*i).into(), term)) {
                    Some(s) => {
                        out.push(*s);
                        true
                    }
                    None => false,
                }
            }
            _ => false,
        }
    }

    /// The trie of a block's conjunctive rules. Only left-deep conjunctions
    /// (`a and b and c`, not `a and (b and c)`) enter it, so that folding the t-norm
    /// along a trie path computes what the rule's ops compute, in the same order (which
    /// matters for rounding and for NaN).
    pub(super) fn index(&self, b: &RuleBlock, first_rule: usize) -> Option<RuleIndex> {
        if b.rules.len() < INDEX_MIN_RULES {
            return None;
        }
        // A proportional block sums every rule's degree, and a factor of 0 does not
        // absorb a NaN one in the product, Einstein or Hamacher t-norm: a rule the
        // trie passes by for its 0 would be NaN, and make every degree NaN.
        let nan_absorbed = matches!(
            b.conjunction,
            Some(
                TNorm::Minimum
                    | TNorm::BoundedDifference
                    | TNorm::DrasticProduct
                    | TNorm::NilpotentMinimum
            )
        );
        if b.activation == Activation::Proportional && !nan_absorbed {
            return None;
        }
        // Build the trie with owned children, then flatten it breadth first.
        struct Node {
            slot: Slot,
            children: Vec<usize>,
            rules: Vec<Id<PlanRule>>,
        }
        let mut nodes: Vec<Node> = Vec::new();
        let mut roots: Vec<usize> = Vec::new();
        let mut others = Vec::new();
        for (k, r) in b.rules.iter().enumerate() {
            let id = Id::new(first_rule + k);
            let mut f = Vec::new();
            if r.weight <= 0.0
                || !left_deep(&r.condition)
                || !self.factors(&r.condition, &mut f)
                || f.is_empty()
            {
                others.push(id);
                continue;
            }
            let mut parent: Option<usize> = None;
            for slot in f {
                let list = match parent {
                    None => &roots,
                    Some(p) => &nodes[p].children,
                };
                let n = match list.iter().copied().find(|&n| nodes[n].slot == slot) {
                    Some(n) => n,
                    None => {
                        nodes.push(Node {
                            slot,
                            children: Vec::new(),
                            rules: Vec::new(),
                        });
                        let n = nodes.len() - 1;
                        match parent {
                            None => roots.push(n),
                            Some(p) => nodes[p].children.push(n),
                        }
                        n
                    }
                };
                parent = Some(n);
            }
            if let Some(leaf) = parent {
                nodes[leaf].rules.push(id);
            }
        }
        if others.len() == b.rules.len() {
            return None;
        }
        let mut flat: Vec<IndexNode> = Vec::with_capacity(nodes.len());
        let mut rules = Vec::new();
        let mut order: Vec<usize> = roots.clone();
        let mut queue_pos = 0;
        // Breadth first: each node's children are consecutive.
        let mut position = vec![0u32; nodes.len()];
        while queue_pos < order.len() {
            let n = order[queue_pos];
            position[n] = queue_pos as u32;
            order.extend(nodes[n].children.iter().copied());
            queue_pos += 1;
        }
        for &n in &order {
            let r0 = rules.len() as u32;
            rules.extend(nodes[n].rules.iter().copied());
            let children = match (nodes[n].children.first(), nodes[n].children.last()) {
                (Some(f), Some(l)) => position[*f]..position[*l] + 1,
                _ => 0..0,
            };
            flat.push(IndexNode {
                slot: nodes[n].slot,
                children,
                rules: r0..rules.len() as u32,
            });
        }
        Some(RuleIndex {
            nodes: flat,
            roots: 0..roots.len() as u32,
            rules,
            others,
        })
    }
}
