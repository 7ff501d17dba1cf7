//! Binding plans to the robot: each input reads a signal by name (with unit conversion),
//! `prev_<output>` reads the previous step's output, and `steering` and `velocity` drive
//! the robot. Every mismatch is found when the rig is built, not during a run.

use crate::eval::Evaluator;
use crate::plan::Plan;
use crate::signals::{signal_unit, PREV_PREFIX, SIGNALS, SPEED_LIMIT};
use crate::units::{Dimension, Unit};

use super::robot::{Robot, DT};

/// Index of `distance` in [`Rig::signal_names`] (and in [`SIGNALS`]).
pub(crate) const DISTANCE: usize = 0;
/// Index of `theta_error` in [`Rig::signal_names`] (and in [`SIGNALS`]).
pub(crate) const THETA_ERROR: usize = 1;
/// Index of `path_error` in [`Rig::signal_names`] (and in [`SIGNALS`]).
pub(crate) const PATH_ERROR: usize = 2;
/// Index of the first sensor group in [`Rig::signal_names`].
pub(crate) const FIRST_GROUP: usize = 3;

#[derive(Debug, Clone, Copy)]
enum Source {
    Signal(usize),
    Prev(usize),
}

/// How one plan meets the robot.
#[derive(Debug, Clone)]
struct Binding {
    /// Per plan input: where it reads and the factor into its unit.
    inputs: Vec<(Source, f64)>,
    /// `steering` (output index, factor to degrees of heading change) and `velocity`
    /// (output index, factor to m/s), for behaviours.
    drive: Option<[(usize, f64); 2]>,
    /// `speed_limit` (output index, factor to m/s), for a behaviour that has it: the
    /// robot drives no faster than it asks.
    limit: Option<(usize, f64)>,
    /// Per plan output: its slot in the memory of the previous step, and the factor into
    /// the memory's unit.
    outputs: Vec<(usize, f64)>,
}

/// A behaviour ready to run: its name, plan and binding.
#[derive(Debug, Clone)]
struct Bound {
    name: String,
    plan: Plan,
    binding: Binding,
}

/// The plans of a run, bound to a robot: the behaviours and, optionally, the
/// supervisor whose contexts rank them.
#[derive(Debug, Clone)]
pub struct Rig {
    behaviours: Vec<Bound>,
    supervisor: Option<Bound>,
    /// `distance`, `theta_error`, `path_error`, then the robot's group names.
    pub signal_names: Vec<String>,
    /// Every output any plan has: what `prev_<name>` reads.
    memory_names: Vec<String>,
    /// Each memory slot's unit: that of the first plan output of its name.
    memory_units: Vec<Option<Unit>>,
}

impl Rig {
    /// Binds `behaviours` (name, plan), and a supervisor whose strengths rank them in
    /// the same order, to `robot`'s signals.
    pub fn new(
        behaviours: Vec<(String, Plan)>,
        supervisor: Option<Plan>,
        robot: &Robot,
    ) -> Result<Rig, String> {
        let mut signal_names: Vec<String> = [DISTANCE, THETA_ERROR, PATH_ERROR]
            .map(|i| SIGNALS[i].0.to_string())
            .to_vec();
        signal_names.extend(robot.groups.iter().map(|g| g.name.clone()));
        let mut memory_names: Vec<String> = Vec::new();
        let mut memory_units: Vec<(Option<Unit>, String)> = Vec::new();
        for plan in behaviours.iter().map(|(_, p)| p).chain(supervisor.iter()) {
            for o in &plan.outputs {
                match memory_names.iter().position(|n| *n == o.var.name) {
                    None => {
                        memory_names.push(o.var.name.clone());
                        memory_units.push((o.var.unit, plan.name.clone()));
                    }
                    Some(i) => {
                        if let (Some(a), Some(b)) = (memory_units[i].0, o.var.unit) {
                            if a.dimension() != b.dimension() {
                                return Err(format!(
                                    "output `{}` is in {} in `{}` but in {} in `{}`: `prev_{}` cannot be both",
                                    o.var.name,
                                    a.symbol(),
                                    memory_units[i].1,
                                    b.symbol(),
                                    plan.name,
                                    o.var.name
                                ));
                            }
                        }
                    }
                }
            }
        }
        let mut rig = Rig {
            behaviours: Vec::new(),
            supervisor: None,
            signal_names,
            memory_names,
            memory_units: memory_units.into_iter().map(|(u, _)| u).collect(),
        };
        if let Some(sup) = &supervisor {
            if sup.behaviours.len() != behaviours.len() {
                return Err(format!(
                    "`{}` ranks {} behaviours, but {} are bound",
                    sup.name,
                    sup.behaviours.len(),
                    behaviours.len()
                ));
            }
        }
        for (name, plan) in behaviours {
            let binding = rig.bind(&plan, true)?;
            rig.behaviours.push(Bound {
                name,
                plan,
                binding,
            });
        }
        if let Some(plan) = supervisor {
            let binding = rig.bind(&plan, false)?;
            rig.supervisor = Some(Bound {
                name: plan.name.clone(),
                plan,
                binding,
            });
        }
        Ok(rig)
    }

    fn bind(&self, plan: &Plan, drives: bool) -> Result<Binding, String> {
        let mut inputs = Vec::new();
        for v in &plan.inputs {
            let (source, unit) = if let Some(i) =
                self.signal_names.iter().position(|s| *s == v.name)
            {
                // A group the world names itself reads in metres, as every group does.
                let unit = signal_unit(&self.signal_names[i]).unwrap_or(Unit::M);
                (Source::Signal(i), Some(unit))
            } else if let Some(out) = v.name.strip_prefix(PREV_PREFIX) {
                let Some(i) = self.memory_names.iter().position(|s| s == out) else {
                    return Err(format!(
                        "`{}`: input `{}` reads the previous value of `{out}`, but no plan of this run has an output `{out}`",
                        plan.name, v.name
                    ));
                };
                (Source::Prev(i), self.memory_units[i])
            } else {
                return Err(format!(
                    "`{}`: input `{}` is not a robot signal; the signals are {}, and prev_<output>",
                    plan.name,
                    v.name,
                    self.signal_names.join(", ")
                ));
            };
            let factor = match (unit, v.unit) {
                (Some(from), Some(to)) => from.convert(1.0, to).ok_or_else(|| {
                    format!(
                        "`{}`: input `{}` is in {}, but the signal is {} ({})",
                        plan.name,
                        v.name,
                        to.symbol(),
                        from.dimension().name(),
                        from.symbol()
                    )
                })?,
                _ => 1.0,
            };
            inputs.push((source, factor));
        }
        let outputs = plan
            .outputs
            .iter()
            .map(|o| {
                let i = self
                    .memory_names
                    .iter()
                    .position(|n| *n == o.var.name)
                    .expect("every output has a memory slot");
                let factor = match (o.var.unit, self.memory_units[i]) {
                    (Some(from), Some(to)) => from.convert(1.0, to).unwrap_or(1.0),
                    _ => 1.0,
                };
                (i, factor)
            })
            .collect();
        let drive = if drives {
            let find = |name: &str, what: &str| {
                plan.output_named(name).map(|o| o.index()).ok_or_else(|| {
                    format!(
                        "`{}` has no output `{name}` ({what}); a behaviour drives the robot with `steering` and `velocity`",
                        plan.name
                    )
                })
            };
            let s = find("steering", "the heading change, deg")?;
            let v = find("velocity", "the forward speed, m/s")?;
            let s_factor = match plan.outputs[s].var.unit {
                None => 1.0,
                Some(u) if u.dimension() == Dimension::Angle => u.convert(1.0, Unit::Deg).unwrap(),
                Some(u) if u.dimension() == Dimension::TurnRate => {
                    u.convert(1.0, Unit::DegPerS).unwrap() * DT
                }
                Some(u) => {
                    return Err(format!(
                        "`{}`: output `steering` is in {}, but it must be an angle (deg) or a turn rate (deg/s)",
                        plan.name,
                        u.symbol()
                    ))
                }
            };
            let v_factor = speed_factor(plan, v, "velocity")?;
            Some([(s, s_factor), (v, v_factor)])
        } else {
            None
        };
        let limit = match plan.output_named(SPEED_LIMIT).map(|o| o.index()) {
            Some(i) if drives => Some((i, speed_factor(plan, i, SPEED_LIMIT)?)),
            _ => None,
        };
        Ok(Binding {
            inputs,
            drive,
            limit,
            outputs,
        })
    }

    pub fn behaviour_names(&self) -> impl Iterator<Item = &str> {
        self.behaviours.iter().map(|b| b.name.as_str())
    }

    pub fn behaviour_count(&self) -> usize {
        self.behaviours.len()
    }

    pub fn behaviour_named(&self, name: &str) -> Option<usize> {
        self.behaviours.iter().position(|b| b.name == name)
    }

    /// Whether any plan of the rig reads signal `i` of [`Rig::signal_names`].
    pub fn reads(&self, i: usize) -> bool {
        self.supervisor
            .iter()
            .chain(&self.behaviours)
            .flat_map(|b| &b.binding.inputs)
            .any(|(source, _)| matches!(source, Source::Signal(j) if *j == i))
    }

    /// Every plan of the rig: the supervisor's, then the behaviours'.
    pub fn plans(&self) -> impl Iterator<Item = &Plan> {
        self.supervisor
            .iter()
            .chain(&self.behaviours)
            .map(|b| &b.plan)
    }
}

/// The factor from output `i` (named `name`) of `plan` into m/s; an error unless it is
/// a speed.
fn speed_factor(plan: &Plan, i: usize, name: &str) -> Result<f64, String> {
    match plan.outputs[i].var.unit {
        None => Ok(1.0),
        Some(u) => u.convert(1.0, Unit::MPerS).ok_or_else(|| {
            format!(
                "`{}`: output `{name}` is in {}, but it must be a speed (m/s)",
                plan.name,
                u.symbol()
            )
        }),
    }
}

/// Evaluators for a [`Rig`], with the memory between steps. Allocates only when made.
pub struct Runner<'r> {
    rig: &'r Rig,
    behaviours: Vec<Evaluator<'r>>,
    supervisor: Option<Evaluator<'r>>,
    inputs: Vec<f64>,
    /// What `prev_<name>` reads this step.
    prev: Vec<f64>,
    /// What this step's plans wrote, for the next.
    next: Vec<f64>,
}

impl<'r> Runner<'r> {
    pub fn new(rig: &'r Rig) -> Runner<'r> {
        let most = rig.plans().map(|p| p.inputs.len()).max().unwrap_or(0);
        Runner {
            rig,
            behaviours: rig
                .behaviours
                .iter()
                .map(|b| Evaluator::new(&b.plan))
                .collect(),
            supervisor: rig.supervisor.as_ref().map(|s| Evaluator::new(&s.plan)),
            inputs: vec![0.0; most],
            prev: vec![0.0; rig.memory_names.len()],
            next: vec![0.0; rig.memory_names.len()],
        }
    }

    pub fn rig(&self) -> &'r Rig {
        self.rig
    }

    /// Back to the start of an episode: no memory, fresh evaluator state.
    pub fn reset(&mut self) {
        self.prev.fill(0.0);
        self.next.fill(0.0);
        self.behaviours.iter_mut().for_each(Evaluator::reset);
        if let Some(s) = &mut self.supervisor {
            s.reset();
        }
    }

    /// Evaluates one bound plan on this step's signals and memory, and writes its
    /// outputs to the memory of the next step; its output values.
    fn step<'e>(
        eval: &'e mut Evaluator<'_>,
        binding: &Binding,
        inputs: &mut [f64],
        signals: &[f64],
        prev: &[f64],
        next: &mut [f64],
    ) -> &'e [f64] {
        let inputs = &mut inputs[..binding.inputs.len()];
        for (slot, &(source, factor)) in inputs.iter_mut().zip(&binding.inputs) {
            *slot = factor
                * match source {
                    Source::Signal(i) => signals[i],
                    Source::Prev(i) => prev[i],
                };
        }
        let out = eval.eval(inputs);
        for (&(o, f), &v) in binding.outputs.iter().zip(out) {
            next[o] = f * v;
        }
        out
    }

    /// The supervisor's strength of each behaviour; empty without a supervisor.
    pub(crate) fn supervise(&mut self, signals: &[f64]) -> &[f64] {
        let (Some(eval), Some(bound)) = (&mut self.supervisor, &self.rig.supervisor) else {
            return &[];
        };
        let b = &bound.binding;
        Self::step(
            eval,
            b,
            &mut self.inputs,
            signals,
            &self.prev,
            &mut self.next,
        );
        eval.strengths()
    }

    /// Runs behaviour `b`: its steering (deg) and velocity (m/s); 0 for a command that
    /// is not a number (a behaviour whose rules concluded nothing).
    pub(crate) fn behave(&mut self, b: usize, signals: &[f64]) -> (f64, f64) {
        let binding = &self.rig.behaviours[b].binding;
        let eval = &mut self.behaviours[b];
        let out = Self::step(
            eval,
            binding,
            &mut self.inputs,
            signals,
            &self.prev,
            &mut self.next,
        );
        let [(s, sf), (v, vf)] = binding.drive.expect("behaviours drive");
        let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
        let mut velocity = finite(out[v] * vf);
        // A limit that is not a number (no rule concluded it) limits nothing.
        if let Some((l, lf)) = binding.limit {
            let limit = out[l] * lf;
            if limit.is_finite() {
                velocity = velocity.min(limit.max(0.0));
            }
        }
        (finite(out[s] * sf), velocity)
    }

    /// Ends a step: what the plans wrote becomes `prev_`, and an output no plan wrote
    /// this step reads 0 at the next.
    pub(crate) fn end_step(&mut self) {
        std::mem::swap(&mut self.prev, &mut self.next);
        self.next.fill(0.0);
    }
}

/// The supervisor's best behaviour: the strongest, unless nothing fires or the
/// runner-up is within `margin` of it (the supervisor cannot decide).
pub fn best(strengths: &[f64], margin: f64) -> Option<usize> {
    let mut first: Option<(usize, f64)> = None;
    let mut second = f64::NEG_INFINITY;
    for (i, &s) in strengths.iter().enumerate() {
        match first {
            Some((_, f)) if s <= f => second = second.max(s),
            _ => {
                if let Some((_, f)) = first {
                    second = second.max(f);
                }
                first = Some((i, s));
            }
        }
    }
    let (i, s) = first?;
    (s > 0.0 && s - second > margin).then_some(i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rig_signals_begin_as_the_contract_lists_them() {
        assert_eq!(SIGNALS[DISTANCE], ("distance", Unit::M));
        assert_eq!(SIGNALS[THETA_ERROR], ("theta_error", Unit::Deg));
        assert_eq!(SIGNALS[PATH_ERROR], ("path_error", Unit::Deg));
        assert_eq!(FIRST_GROUP, PATH_ERROR + 1);
    }

    #[test]
    fn the_best_needs_a_clear_winner() {
        assert_eq!(best(&[0.1, 0.7, 0.2, 0.0], 0.05), Some(1));
        assert_eq!(best(&[0.68, 0.7, 0.2, 0.0], 0.05), None);
        assert_eq!(best(&[0.7, 0.68, 0.2, 0.0], 0.05), None);
        assert_eq!(best(&[0.0; 4], 0.05), None);
        assert_eq!(best(&[0.5, 0.0, 0.0, 0.0], 0.0), Some(0));
    }
}
