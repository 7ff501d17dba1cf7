//! [`Plan::validate`]: every op reads only slots written before it, every index is in
//! range, and the analysis is the plan's own. Lowering runs it in debug builds; the tests run it on every plan.

use super::*;

impl Plan {
    /// Checks that every op reads only slots written before it, that every index is in
    /// range, and that the analysis is what [`Analysis::of`] makes of the rest.
    pub fn validate(&self) -> Result<(), String> {
        let mut written = vec![false; self.slots as usize];
        let check_op = |op: &Op, written: &mut Vec<bool>, at: &str| -> Result<(), String> {
            for r in op.reads().into_iter().flatten() {
                if !written.get(r.index()).copied().unwrap_or(false) {
                    return Err(format!("{at}: reads s{r} before it is written"));
                }
            }
            let out = op.out().index();
            if out >= written.len() {
                return Err(format!(
                    "{at}: writes s{out} past the {} slots",
                    written.len()
                ));
            }
            match *op {
                Op::Fuzzify { input, term, .. } => {
                    let v = self
                        .inputs
                        .get(input.index())
                        .ok_or(format!("{at}: no input {input}"))?;
                    if !v.terms.contains(term) {
                        return Err(format!("{at}: term {term} is not a term of input {input}"));
                    }
                }
                Op::OutputDegree { output, term, .. } => {
                    let v = self
                        .outputs
                        .get(output.index())
                        .ok_or(format!("{at}: no output {output}"))?;
                    if !v.var.terms.contains(term) {
                        return Err(format!(
                            "{at}: term {term} is not a term of output {output}"
                        ));
                    }
                }
                _ => {}
            }
            written[out] = true;
            Ok(())
        };
        for (i, op) in self.prelude.iter().enumerate() {
            check_op(op, &mut written, &format!("prelude op {i}"))?;
        }
        let mut next_op = 0u32;
        for (ri, r) in self.rules.iter().enumerate() {
            if r.ops.start != next_op || r.ops.end > self.ops.len() as u32 {
                return Err(format!("rule {ri}: ops {:?} are not in order", r.ops));
            }
            next_op = r.ops.end;
            for i in r.ops.clone() {
                check_op(&self.ops[i as usize], &mut written, &format!("op {i}"))?;
            }
            if !written.get(r.condition.index()).copied().unwrap_or(false) {
                return Err(format!(
                    "rule {ri}: condition s{} is never written",
                    r.condition
                ));
            }
            for c in &self.conclusions[r.conclusions.start as usize..r.conclusions.end as usize] {
                let ok = match c.target {
                    Target::Output(o) => self
                        .outputs
                        .get(o.index())
                        .is_some_and(|v| v.var.terms.contains(c.term)),
                    Target::Behaviour(b) => (b as usize) < self.behaviours.len(),
                };
                if !ok || c.hedges.end as usize > self.hedges.len() {
                    return Err(format!("rule {ri}: a conclusion is out of range"));
                }
            }
        }
        if next_op != self.ops.len() as u32 {
            return Err("ops not owned by any rule".into());
        }
        // The lanes and the rest run the prelude: each of its ops once, as it says.
        let mut covered = vec![false; self.prelude.len()];
        for &i in &self.prelude_rest {
            match covered.get_mut(i as usize) {
                Some(c) if !*c => *c = true,
                _ => return Err(format!("prelude rest {i}: out of range or repeated")),
            }
        }
        let tol = Tol::of(self.profile);
        // Every slot an op writes, which no lane's padding may.
        let op_outs: std::collections::HashSet<Slot> =
            self.prelude.iter().chain(&self.ops).map(Op::out).collect();
        for l in &self.prelude_lanes {
            let contiguous = (0..4).all(|k| l.out[k].0 == l.out[0].0 + k as u32);
            if !(1..=4).contains(&l.len) || !contiguous || l.out[3].0 >= self.slots {
                return Err(format!(
                    "a lane group at s{} is not 1 to 4 lanes in four consecutive slots",
                    l.out[0]
                ));
            }
            for k in 0..4 {
                if k as u32 >= l.len {
                    // Padding: the last lane again, into a slot of its own.
                    let last = l.len as usize - 1;
                    let same = l.input[k] == l.input[last]
                        && (0..4).all(|p| l.params[p][k].to_bits() == l.params[p][last].to_bits())
                        && l.height[k].to_bits() == l.height[last].to_bits()
                        && l.sign[k] == l.sign[last];
                    if !same || op_outs.contains(&l.out[k]) {
                        return Err(format!(
                            "the padding lane at s{} is not its group's last",
                            l.out[k]
                        ));
                    }
                    continue;
                }
                // The prelude op the lane stands for, and the lane its term makes.
                let found = self
                    .prelude
                    .iter()
                    .enumerate()
                    .find_map(|(i, op)| match *op {
                        Op::Fuzzify { input, term, out }
                            if input == l.input[k] && out == l.out[k] =>
                        {
                            let t = self.terms.get(term.index())?;
                            let p = self
                                .params
                                .get(t.params.start as usize..t.params.end as usize)?;
                            Some((i, LaneShape::of(t.shape, p, t.height, tol), t.height))
                        }
                        _ => None,
                    });
                let Some((i, Some((shape, params, sign)), height)) = found else {
                    return Err(format!(
                        "a lane writes s{}, which no prelude op of its shape does",
                        l.out[k]
                    ));
                };
                let same = shape == l.shape
                    && (0..4).all(|p| params[p].to_bits() == l.params[p][k].to_bits())
                    && height.to_bits() == l.height[k].to_bits()
                    && sign == l.sign[k];
                if !same {
                    return Err(format!("the lane of prelude op {i} is not its term's"));
                }
                if covered[i] {
                    return Err(format!("prelude op {i} runs twice"));
                }
                covered[i] = true;
            }
        }
        if let Some(i) = covered.iter().position(|c| !c) {
            return Err(format!("prelude op {i} is in no lane and not in the rest"));
        }
        for o in &self.outputs {
            if let Some(t) = o.samples {
                let terms = o.var.terms.len();
                let end = t.start as usize + (1 + terms) * t.n as usize;
                let supports_ok = self.sample_supports[t.supports as usize..]
                    .iter()
                    .take(terms)
                    .all(|s| s.start <= s.end && s.end <= t.n);
                // A sorted support of `len` samples: its rows and levels in range.
                let sorted_ok = |r: &MomentTerm, len: u32| {
                    r.len == len
                        && r.below_max <= r.len
                        && ((r.rows + r.len) as usize) < self.sample_moments.len()
                        && self
                            .sample_levels
                            .get(r.levels as usize..(r.levels + r.len) as usize)
                            .is_some_and(|l| l.iter().all(|&j| j <= r.len))
                };
                let moments_ok = t.moments.is_none_or(|m| {
                    let per_term = self
                        .sample_moment_terms
                        .get(m.terms as usize..m.terms as usize + terms);
                    let rows_ok = per_term.is_some_and(|per_term| {
                        per_term
                            .iter()
                            .zip(&self.sample_supports[t.supports as usize..])
                            .all(|(r, s)| sorted_ok(r, s.end - s.start))
                    });
                    let overlaps = self.sample_overlaps.get(m.overlaps.range());
                    // Each pair: two of the run's terms, sorted over the run.
                    let pair_ok = |r: &Overlap, p: &SamplePair| {
                        p.mask.count_ones() == 2
                            && p.mask & !r.mask == 0
                            && self
                                .sample_moment_terms
                                .get(p.term as usize)
                                .is_some_and(|t| sorted_ok(t, r.last - r.first))
                    };
                    rows_ok
                        && overlaps.is_some_and(|v| {
                            v.iter().all(|r| {
                                r.first < r.last
                                    && r.last <= t.n
                                    && (terms >= 64 || r.mask >> terms == 0)
                                    && self
                                        .sample_pairs
                                        .get(r.pairs.range())
                                        .is_some_and(|ps| ps.iter().all(|p| pair_ok(r, p)))
                            })
                        })
                });
                if end > self.sample_values.len() || !supports_ok || !moments_ok {
                    return Err(format!(
                        "output {}: its sample table is out of range",
                        o.var.name
                    ));
                }
            }
            if let Some(p) = o.pairs {
                // Two of the output's terms per pair, three per triple, every range in
                // bounds, and every term a polyline.
                let within = |m: u64, bits: u32| {
                    m.count_ones() == bits
                        && (o.var.terms.len() >= 64 || m >> o.var.terms.len() == 0)
                };
                let pairs = self.term_pairs.get(p.pairs.range());
                let triples = self.term_triples.get(p.triples.range());
                let ok = pairs.is_some_and(|v| {
                    v.iter().all(|q| {
                        within(q.mask, 2)
                            && q.polyline.start < q.polyline.end
                            && q.polyline.end as usize <= self.polylines.len()
                    })
                }) && triples.is_some_and(|v| v.iter().all(|&m| within(m, 3)))
                    && p.unclipped.len() == o.var.terms.len()
                    && p.unclipped.range().end <= self.term_unclipped.len()
                    && o.var.terms.iter().all(|t| self.terms[t].polyline.is_some());
                if !ok {
                    return Err(format!(
                        "output {}: its term pairs are out of range",
                        o.var.name
                    ));
                }
            }
        }
        let prelude_slots: Vec<Slot> = self.prelude.iter().map(|op| op.out()).collect();
        for (bi, b) in self.blocks.iter().enumerate() {
            let Some(index) = &b.index else { continue };
            for n in &index.nodes {
                if !prelude_slots.contains(&n.slot) {
                    return Err(format!(
                        "block {bi}: the index reads s{}, which the prelude does not write",
                        n.slot
                    ));
                }
                if n.children.end as usize > index.nodes.len()
                    || n.rules.end as usize > index.rules.len()
                {
                    return Err(format!("block {bi}: an index node is out of range"));
                }
            }
            let mut all: Vec<Id<PlanRule>> =
                index.rules.iter().chain(&index.others).copied().collect();
            all.sort_unstable();
            if all != b.rules.iter().collect::<Vec<_>>() {
                return Err(format!(
                    "block {bi}: the index does not hold each rule once"
                ));
            }
        }
        for t in &self.terms {
            if t.params.end as usize > self.params.len() {
                return Err(format!("term {}: parameters out of range", t.name));
            }
            if let Some(f) = t.formula {
                if f as usize >= self.formulas.len() {
                    return Err(format!("term {}: no formula {f}", t.name));
                }
            }
        }
        // Last, as it reads what the checks above hold in range.
        if Analysis::of(self) != self.analysis {
            return Err("the analysis is not the plan's own".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::plan::*;

    /// The plan of goal reaching, which has lanes, short lane groups and term pairs.
    fn goal() -> Plan {
        match crate::compile("rules/goal.fz", &mut crate::embedded::rules_loader()) {
            Ok(compiled) => compiled.plan,
            Err(_) => panic!("goal.fz compiles"),
        }
    }

    #[test]
    fn validate_refuses_a_read_before_write() {
        let mut p = goal();
        // Make the first rule read a slot only a later op writes.
        let later = p.ops.last().unwrap().out();
        if let Op::And { a, .. } = &mut p.ops[0] {
            *a = later;
        }
        assert!(p.validate().is_err());
    }

    #[test]
    fn validate_refuses_lanes_that_are_not_the_prelude() {
        let p = goal();
        assert!(!p.prelude_lanes.is_empty());
        // A lane whose parameter is not its term's.
        let mut q = p.clone();
        q.prelude_lanes[0].params[1][0] += 0.5;
        assert!(q.validate().is_err());
        // A prelude op neither in a lane nor in the rest.
        let mut q = p.clone();
        q.prelude_lanes.pop();
        assert!(q.validate().is_err());
        // An op in the rest as well as in a lane.
        let mut q = p.clone();
        q.prelude_rest.push(0);
        assert!(q.validate().is_err());
        // A group whose four slots are not consecutive (a lane's store would miss its op).
        let mut q = p.clone();
        q.prelude_lanes[0].out.swap(0, 1);
        assert!(q.validate().is_err());
        // Padding that writes a slot an op writes, or is not the group's last lane.
        let short = p
            .prelude_lanes
            .iter()
            .position(|l| l.len < 4)
            .expect("a short group");
        let mut q = p.clone();
        q.prelude_lanes[short].len += 1;
        assert!(q.validate().is_err());
        let mut q = p.clone();
        let l = &mut q.prelude_lanes[short];
        l.params[0][3] += 1.0;
        assert!(q.validate().is_err());
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn validate_refuses_term_pairs_out_of_range() {
        let p = goal();
        let pairs = p.outputs[0]
            .pairs
            .expect("goal.fz's steering has an exact closed form");
        assert_eq!(p.validate(), Ok(()));
        // Unclipped moments for one term fewer than the output has.
        let mut q = p.clone();
        q.outputs[0].pairs = Some(TermPairs {
            unclipped: Ids::new(
                pairs.unclipped.range().start,
                pairs.unclipped.range().end - 1,
            ),
            ..pairs
        });
        assert!(q.validate().is_err());
        // Past the end of the table.
        let mut q = p.clone();
        q.term_unclipped.truncate(pairs.unclipped.range().end - 1);
        assert!(q.validate().is_err());
        // A pair of three terms.
        let mut q = p.clone();
        q.term_pairs[pairs.pairs.first()].mask |= 1 << 4;
        assert!(q.validate().is_err());
    }
}
