//! The stable codes of diagnostics, each with a title and a long explanation that
//! `fzc explain CODE` prints and the language reference lists.
//!
//! Every code has a fixture under `tests/data/check/err/` whose name starts with it.

/// A diagnostic kind. The code string never changes once published.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Code {
    Syntax,
    InvalidUtf8,
    TooDeep,
    TooLarge,
    WrongFileKind,
    MisplacedItem,
    UnknownVariable,
    UnknownTerm,
    UnknownBehaviour,
    UnknownShape,
    UnknownOperator,
    UnknownUnit,
    UnknownProfile,
    Duplicate,
    ParameterCount,
    ParameterOrder,
    BadUniverse,
    UnitMismatch,
    InvalidValue,
    WrongRole,
    MissingTerm,
    RobotBinding,
    TableIncomplete,
    TableContradiction,
    TableArity,
    MissingFile,
    UseCycle,
    BehaviourName,
    FisRule,
    FisCount,
    UnusedTerm,
    UnusedVariable,
    OutsideUniverse,
    Uncovered,
    RepeatedRule,
    UnusedBehaviour,
    UnorderedParameters,
    ImpreciseUniverse,
    RuleWithoutInput,
    Renamed,
    IgnoredParameters,
    TermNumber,
    PointUniverse,
    EstimatedUniverse,
}

use super::Severity;

impl Code {
    /// Every code, in order.
    pub const ALL: &'static [Code] = &[
        Code::Syntax,
        Code::InvalidUtf8,
        Code::TooDeep,
        Code::TooLarge,
        Code::WrongFileKind,
        Code::MisplacedItem,
        Code::UnknownVariable,
        Code::UnknownTerm,
        Code::UnknownBehaviour,
        Code::UnknownShape,
        Code::UnknownOperator,
        Code::UnknownUnit,
        Code::UnknownProfile,
        Code::Duplicate,
        Code::ParameterCount,
        Code::ParameterOrder,
        Code::BadUniverse,
        Code::UnitMismatch,
        Code::InvalidValue,
        Code::WrongRole,
        Code::MissingTerm,
        Code::RobotBinding,
        Code::TableIncomplete,
        Code::TableContradiction,
        Code::TableArity,
        Code::MissingFile,
        Code::UseCycle,
        Code::BehaviourName,
        Code::FisRule,
        Code::FisCount,
        Code::UnusedTerm,
        Code::UnusedVariable,
        Code::OutsideUniverse,
        Code::Uncovered,
        Code::RepeatedRule,
        Code::UnusedBehaviour,
        Code::UnorderedParameters,
        Code::ImpreciseUniverse,
        Code::RuleWithoutInput,
        Code::Renamed,
        Code::IgnoredParameters,
        Code::TermNumber,
        Code::PointUniverse,
        Code::EstimatedUniverse,
    ];

    pub fn as_str(self) -> &'static str {
        self.info().0
    }

    pub fn severity(self) -> Severity {
        if self.as_str().starts_with('W') {
            Severity::Warning
        } else {
            Severity::Error
        }
    }

    /// The one-line title.
    pub fn title(self) -> &'static str {
        self.info().1
    }

    /// The long explanation with an example that triggers the diagnostic and the fix.
    pub fn explanation(self) -> &'static str {
        self.info().2
    }

    /// The code for a string such as `E011` or `e011`.
    pub fn parse(s: &str) -> Option<Code> {
        Code::ALL
            .iter()
            .copied()
            .find(|c| c.as_str().eq_ignore_ascii_case(s.trim()))
    }

    fn info(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Code::Syntax => ("E001", "syntax error", E001),
            Code::InvalidUtf8 => ("E002", "the file is not valid UTF-8", E002),
            Code::TooDeep => ("E003", "nesting too deep", E003),
            Code::TooLarge => ("E004", "file too large", E004),
            Code::WrongFileKind => ("E005", "a file of the wrong kind", E005),
            Code::MisplacedItem => ("E006", "an item this kind of file cannot hold", E006),
            Code::UnknownVariable => ("E010", "unknown variable", E010),
            Code::UnknownTerm => ("E011", "unknown term", E011),
            Code::UnknownBehaviour => ("E012", "unknown behaviour", E012),
            Code::UnknownShape => ("E013", "unknown membership function", E013),
            Code::UnknownOperator => ("E014", "unknown operator or defuzzifier", E014),
            Code::UnknownUnit => ("E015", "unknown unit", E015),
            Code::UnknownProfile => ("E016", "unknown profile", E016),
            Code::Duplicate => ("E020", "defined twice", E020),
            Code::ParameterCount => ("E021", "wrong number of parameters", E021),
            Code::ParameterOrder => ("E022", "parameters out of order", E022),
            Code::BadUniverse => ("E023", "empty or reversed universe", E023),
            Code::UnitMismatch => ("E024", "unit mismatch", E024),
            Code::InvalidValue => ("E025", "invalid value", E025),
            Code::WrongRole => ("E026", "a name used in the wrong place", E026),
            Code::MissingTerm => ("E027", "a proposition without a term", E027),
            Code::RobotBinding => ("E028", "not what the robot reads or drives", E028),
            Code::TableIncomplete => ("E030", "table leaves combinations out", E030),
            Code::TableContradiction => ("E031", "table contradicts itself", E031),
            Code::TableArity => ("E032", "table row of the wrong length", E032),
            Code::MissingFile => ("E040", "missing file", E040),
            Code::UseCycle => ("E041", "`use` cycle", E041),
            Code::BehaviourName => ("E042", "behaviour name does not match its file", E042),
            Code::FisRule => ("E050", "a .fis rule that does not fit its variables", E050),
            Code::FisCount => ("E051", "a .fis section numbered out of order", E051),
            Code::UnusedTerm => ("W001", "unused term", W001),
            Code::UnusedVariable => ("W002", "unused variable", W002),
            Code::OutsideUniverse => ("W003", "parameter outside the universe", W003),
            Code::Uncovered => ("W004", "part of a universe no term covers", W004),
            Code::RepeatedRule => ("W005", "rule given twice", W005),
            Code::UnusedBehaviour => ("W006", "behaviour no context names", W006),
            Code::UnorderedParameters => (
                "W007",
                "parameters out of order, evaluated as fuzzylite does",
                W007,
            ),
            Code::ImpreciseUniverse => (
                "W008",
                "a universe whose numbers round too much to be trusted",
                W008,
            ),
            Code::RuleWithoutInput => ("W009", "a .fis rule that uses no input", W009),
            Code::Renamed => ("W010", "a .fis name read as another", W010),
            Code::IgnoredParameters => ("W011", "parameters MATLAB ignores", W011),
            Code::TermNumber => ("W012", "a .fis term numbered out of order", W012),
            Code::PointUniverse => ("W013", "a universe of one point", W013),
            Code::EstimatedUniverse => (
                "W014",
                "an .fcl variable's universe taken from its terms",
                W014,
            ),
        }
    }
}

const E001: &str = r#"The text does not follow the grammar of .fz files. The message says what was
expected at that point, in words; when a brace or parenthesis was left open, a
second label points at it.

Example:

    behaviour demo
    input distance: 0 .. 5 m {
        near = triangle(0, 0, 0.3)
    // the closing `}` is missing

Fix: write what the message asks for; here, close the input's braces.

The words of rules (`if`, `then`, `is`, `and`, `or`, `not`, `with`, the hedges
`very`, `somewhat`, `extremely`, `seldom`, and `any`) are reserved: a term or a
variable named `any` is this error, said as such at the name. Rename it (`any_`).

What other tools write is said as such too: a keyword in capitals (`IF`, `THEN`:
.fz keywords are lower case), a universe in brackets (`[0, 30]`: write `0 .. 30`),
`%` as a unit (a percentage is a number without a unit), a number ending in `.`
(`10.`: write `10` or `10.0`)."#;

const E002: &str = r#"A .fz file must be UTF-8 text. The label points at the first byte that is not.

Example: a file saved as Latin-1 containing `input d: 0 .. 5 m { près = ... }`.

Fix: save the file as UTF-8; names may then be letters of any script, digits and `_`."#;

const E003: &str = r#"Parentheses, braces and prefix operators (`not`, a sign, `^`) nest deeper than
64 levels, a condition joins more than 256 propositions with `and` and `or`, an
expression has more than 1024 binary operators, or `use` chains more than 256 files.
fzc refuses such input rather than risk exhausting the stack; no hand-written
rule needs it.

Example:

    if ((((((((((((((((((((((((((((((((((( ... a is b ... ))))))))) then ...

Fix: simplify the expression, or split the rule; a table states many situations
without long conditions."#;

const E004: &str = r#"The file is larger than 16 MiB, the most fzc reads as one .fz file.

Fix: split the system into modules (`use "part.fz"`), or generate rules as tables."#;

const E005: &str = r#"A file named by `use` must be a `module`, and a file named in a supervisor's
`behaviours` block must be a `behaviour`.

Example:

    supervisor navigation
    use "goal.fz"          // goal.fz is a behaviour, not a module

Fix: move the shared variables into a `module` file and `use` that."#;

const E006: &str = r#"The item cannot appear in this kind of file: `behaviours` and `contexts`
belong to supervisors, `rules` to behaviours and engines, `memory` outputs to
behaviours, and a module holds only variables.

Example:

    module sensors
    rules { if FL is near then steering is L }

Fix: move the item into a file of the right kind."#;

const E010: &str = r#"A rule, table or formula names a variable that is not defined in this file or
in a module it uses. The message suggests the closest name.

Example:

    input distance: 0 .. 5 m { near = triangle(0, 0, 0.3)  far = ramp(0.2, 5) }
    output velocity: 0 .. 0.5 m/s { Z = triangle(0, 0, 0.1)  P = ramp(0.1, 0.5) }
    rules { if distanse is near then velocity is Z }

Fix: correct the name, or define the variable (or `use` the module that does)."#;

const E011: &str = r#"A proposition or table cell names a term its variable does not have. The
message lists the variable's terms and suggests the closest.

Example:

    input distance: 0 .. 5 m { near = triangle(0, 0, 0.3)  far = ramp(0.2, 5) }
    ...
    rules { if distance is close then velocity is Z }

Fix: use one of the variable's terms, or add the term to the variable."#;

const E012: &str = r#"A context of a supervisor names a behaviour that its `behaviours` block does
not list.

Example:

    behaviours { goal_reaching = "goal.fz" }
    contexts { if FL is far then goal_reachin }

Fix: correct the name or add the behaviour to the `behaviours` block."#;

const E013: &str = r#"A term uses a membership function fzc does not know. The shapes are
fuzzylite 6.0's, in snake_case: triangle, trapezoid, rectangle, ramp, discrete,
gaussian, gaussian_product, bell, pi_shape, s_shape, z_shape, sigmoid,
sigmoid_difference, sigmoid_product, cosine, concave, spike, binary, constant,
linear, function. MATLAB's names (`trimf`, `gaussmf`, `gbellmf`, `sigmf`, …) are
said as such, with the .fz shape and its parameters, where MATLAB's order differs
(`gaussmf [sigma c]` is `gaussian(c, sigma)`), and the call rewritten.

Example:

    near = triangel(0, 0, 0.3)

Fix: use one of the shapes above (here `triangle`)."#;

const E014: &str = r#"A rule block, output or formula names an operator fzc does not know.
t-norms: minimum, algebraic_product, bounded_difference, drastic_product,
einstein_product, hamacher_product, nilpotent_minimum.
s-norms: maximum, algebraic_sum, bounded_sum, drastic_sum, einstein_sum,
hamacher_sum, nilpotent_maximum, normalized_sum, unbounded_sum.
activation: general, first(n, θ), last(n, θ), highest(n), lowest(n), proportional,
threshold(op, θ).
defuzzifiers: centroid, bisector, mean_of_maximum, smallest_of_maximum,
largest_of_maximum (each with an optional resolution), weighted_average,
weighted_sum.
formula functions: abs (or fabs), sqrt, exp, log, log10, sin, cos, tan, asin, acos, atan,
atan2, sinh, cosh, tanh, asinh, acosh, atanh, log1p, floor, ceil, round, min,
max, pow, fmod.

Example:

    rules { conjunction min  ... }

Fix: write the full name (`minimum`)."#;

const E015: &str = r#"A variable's unit is not one fzc knows: m, cm, mm (length), deg, rad (angle),
m/s, mm/s (speed), deg/s, rad/s (turn rate), s (time), or no unit at all.

Example:

    input distance: 0 .. 5 meters { ... }

Fix: write `m`."#;

const E016: &str = r#"`profile` names numeric semantics fzc does not have. Profiles: `exact` (the
default: centroid and bisector without a resolution are computed exactly),
`fuzzylite6` (fuzzylite 6.0's numbers, sampled defuzzifiers at resolution 100) and
`matlab` (MATLAB's `evalfis`: 101 points, both ends of the universe included).

Example:

    profile fuzzylite

Fix: write `profile fuzzylite6`."#;

const E020: &str = r#"A variable, term, behaviour or rule block is defined twice. Both places are
shown.

Example:

    input distance: 0 .. 5 m {
        near = triangle(0, 0, 0.3)
        near = triangle(0, 0.1, 0.4)
    }

Fix: rename or remove one of them."#;

const E021: &str = r#"A membership function got the wrong number of parameters. The message gives
the parameters it takes, in fuzzylite's order.

Example:

    near = triangle(0, 0.3)      // triangle takes (a, b, c)

Fix: give every parameter; a height is written after the call: `height 0.8`."#;

const E022: &str = r#"The parameters of a membership function must be in order where the shape needs
it: triangle a ≤ b ≤ c, trapezoid and pi_shape a ≤ b ≤ c ≤ d, rectangle
start ≤ end, discrete points by increasing x.

Example:

    small = triangle(1.5, 0.5, 0.1)

Fix: write the parameters from left to right: `triangle(0.1, 0.5, 1.5)`."#;

const E023: &str = r#"A variable's universe `lo .. hi` must have lo < hi, both finite (under
`profile matlab` and `fuzzylite6` lo = hi is W013).

Example:

    input distance: 5 .. 0 m { ... }

Fix: write the bounds from low to high: `0 .. 5 m`."#;

const E024: &str = r#"A value crosses between two places whose units measure different things: a
robot signal bound to a variable of another dimension (`distance` is a length,
`theta_error` an angle, the sensor groups FL FR LU RU LD RD lengths), or a
memory input `prev_X` whose unit differs in dimension from output X's.

Example:

    behaviour demo
    input distance: 0 .. 5 deg { ... }

Fix: give the variable a unit of the signal's dimension (m, cm or mm here);
values are converted between units of one dimension."#;

const E025: &str = r#"A value is not what its place accepts: a parameter that is not a constant
number, a width or deviation of 0, a weight or height outside [0, 1], a height on
a constant, linear or function term, a resolution that is not a whole number of
at least 1, a universe bound or default that is not a number, a `threshold`
activation without its comparison. Operators a conclusion needs count too: an
output that rules conclude needs a defuzzifier, an integrating defuzzifier needs
an aggregation, and a rule block concluding such an output needs an implication.
An allowance, `// fzc: allow(CODE)`, names warnings only, by their codes.

Example:

    if distance is near then velocity is Z with 1.5

Fix: give a number in the accepted range (here a weight in [0, 1])."#;

const E026: &str = r#"A name is used where its kind does not fit: a consequent that is an input (only
outputs take consequents), a context whose consequent is not a behaviour, or a
proposition about a behaviour.

Example:

    input distance: 0 .. 5 m { ... }
    rules { if distance is near then distance is far }

Fix: make the consequent an output variable."#;

const E027: &str = r#"A proposition `VAR is HEDGE* TERM` needs a term unless its last hedge is
`any`; after `any` no term may follow.

Example:

    if distance is very then velocity is Z

Fix: name the term: `distance is very near`."#;

const E028: &str = r#"A behaviour runs on the robot: each of its inputs reads a robot signal by name
(`distance`, `theta_error`, `path_error`, the sensor groups FL FR LU RU LD RD, or
`prev_X` for an output X), and it drives the robot with its outputs `steering` (an
angle, or a turn rate) and `velocity` (a speed), and optionally `speed_limit` (a
speed). A supervisor's inputs read the same signals. An input that is no signal, a
missing `steering` or `velocity`, and a driving output of the wrong kind are found when
the file is checked, not when a run starts.

Example:

    behaviour demo
    input heading_error: -180 .. 180 deg { ... }

Fix: name the input after the signal it reads (`theta_error`), or, for a controller
that is not for the robot, write `engine demo` instead of `behaviour demo`."#;

const E030: &str = r#"A table leaves combinations of its input terms without a row. In those
situations no rule of the table fires. The message lists the missing
combinations (the first ones, and how many more).

Example:

    table distance, theta_error => steering, velocity {
        near Z => F Z
        // near N, near SN, ... have no row
    }

Fix: add the missing rows, or cover them with `*` cells."#;

const E031: &str = r#"Two rows of a table cover the same combination of input terms with different
outputs. Both rows are shown.

Example:

    small Z => F P
    small Z => L Z

Fix: decide which output is right and remove the other row, or split a `*` cell."#;

const E032: &str = r#"A table row must have one cell per input and one per output of its header.

Example:

    table distance, theta_error => steering, velocity {
        small Z => F       // velocity is missing
    }

Fix: give every cell; `*` stands for any term of an input."#;

const E040: &str = r#"A file named by `use` or in a `behaviours` block does not exist or cannot be
read. Paths are relative to the file that names them.

Example:

    use "sensor.fz"

Fix: correct the path (here perhaps "sensors.fz")."#;

const E041: &str = r#"Modules use each other in a cycle. The chain is listed in the notes.

Example: a.fz says `use "b.fz"` and b.fz says `use "a.fz"`.

Fix: move what both need into a third module that uses neither."#;

const E042: &str = r#"A supervisor's `behaviours` entry maps a name to a file whose header names a
different behaviour.

Example:

    behaviours { goal_reaching = "avoid.fz" }   // avoid.fz: behaviour obstacle_avoidance

Fix: point the name at the right file, or rename one of them."#;

const E050: &str = r#"A rule of a MATLAB .fis file gives one term index per input, a comma, one
per output, the weight in parentheses and the connective: `1 -2, 3 (0.5) : 1`. This
rule does not fit the file's variables: it has the wrong number of indices, an index
names a term the variable does not have, a fraction stands for no hedge (.01 seldom,
.05 somewhat, .2 very, .3 extremely, .4 very very, .99 any), every output index is 0,
or the connective is neither 1 (and) nor 2 (or). (Every input index 0 is W009.)

Example, for a file with one input of two terms and one output:

    [Rules]
    3, 1 (1) : 1      % the input has no third term

Fix: give each variable an index between 1 and its number of terms (0 leaves it out,
a minus sign negates it)."#;

const E051: &str = r#"The sections `[Input1]`, `[Input2]` … and `[Output1]` … of a MATLAB .fis file
are numbered from 1 in the order they are written; rules name variables by these
numbers. Here a number is missing, repeated or out of order. (The counts
`NumInputs`, `NumOutputs`, `NumRules` and `NumMFs` are not compared with what
follows: fuzzylite reads a file without them. Terms numbered out of order are read in
the order written: W012.)

Example:

    [Input1]
    Name='service'
    ...
    [Output2]
    Name='tip'

Fix: number the sections 1, 2, 3 … in order."#;

const W001: &str = r#"A term of a variable defined in this file is used by no rule, table cell or
formula.

Example:

    input distance: 0 .. 5 m { near = ...  far = ...  huge = ... }   // no rule says `huge`

Fix: use the term in a rule, or remove it. Items a module exports are never
reported."#;

const W002: &str = r#"A variable defined in this file appears in no rule: an input no antecedent
reads, or an output no consequent sets.

Example:

    input battery: 0 .. 100 { low = ramp(30, 0)  ok = ramp(20, 100) }   // no rule reads it

Fix: use it in a rule or remove it."#;

const W003: &str = r#"A membership parameter lies outside its variable's universe. fuzzylite files
do this on purpose for shoulder terms, so it is only a warning.

Example:

    input distance: 0 .. 5 m { far = trapezoid(2, 4, 5, 6) }

Fix: clamp the parameter to the universe if the shoulder is not intended."#;

const W004: &str = r#"Part of an input's universe has membership 0 in every term: a value there
fires no rule.

Example:

    input distance: 0 .. 5 m {
        near = triangle(0, 0, 1)
        far  = triangle(2, 5, 5)      // (1, 2) is covered by neither
    }

Fix: widen the neighbouring terms so that they overlap."#;

const W005: &str = r#"The same rule, or the same table row, is given twice. Under maximum
aggregation the second changes nothing; under other aggregations and weighted
defuzzifiers it counts the conclusion twice. Either way it is rarely meant.

Example:

    small Z => F P
    small Z => F P

Fix: remove one."#;

const W006: &str = r#"A behaviour listed in a supervisor's `behaviours` block is named by no context,
so the supervisor never prefers it.

Example:

    behaviours { goal_reaching = "goal.fz"  emergency = "emergency.fz" }
    contexts { if FL is far then goal_reaching }

Fix: add a context for it, or remove it from the block."#;

const W007: &str = r#"Under `profile fuzzylite6` (every .fll file, and what `fzc import` writes), a
triangle, trapezoid, rectangle or pi-shape whose positions are not written from left
to right is evaluated as fuzzylite 6.0 evaluates it, formula by formula, as written:
fuzzylite accepts such a term, so fzc does not refuse an engine that fuzzylite runs.
Its membership is seldom what was meant (it may exceed 1 or fall below 0). Under the
other profiles the same term is E022.

Example:

    engine tipper
    profile fuzzylite6
    input service: 0 .. 10 {
        good = triangle(6, 2, 9)
    }

Fix: write the positions from left to right, if the shape was not meant."#;

const W008: &str = r#"A universe whose bounds are beyond 1e15 in magnitude, or a bound that is a
subnormal number (nonzero, below 2.2e-308), cannot give numbers precise to its own
scale. Past 1e15 a double no longer holds every whole number: the sample points of a
defuzzifier, and the sums over them, round by about the bound × 1e-16 per sample (over
a universe of ±1e20, by thousands), so fzc's numbers and fuzzylite's, computed in
another order, can differ by as much. A subnormal bound has fewer than 16 significant
digits, and the steps between samples may round to 0. The file is still evaluated.

Example:

    engine astronomy
    input distance: 0 .. 1e20 {
        far = ramp(1e19, 1e20)
    }

Fix: scale the variable (metres to kilometres, or a unit), so that its bounds are
below 1e15 in magnitude; write 0 for a subnormal bound."#;

const W009: &str = r#"A rule of a .fis file whose every input index is 0 names no input, so its
degree is that of no condition: it never fires. fuzzylite writes such rules when it
exports an engine whose rule reads an output (a chained engine), which FIS cannot
express; fuzzylite reads them back and never fires them, and fzc does the same, with
this warning. MATLAB refuses the file.

Example:

    [Rules]
    0, 1 (1) : 1

Fix: give the rule an input's term index, or remove it; to keep a rule on an output,
keep the engine in .fll or .fz."#;

const W010: &str = r#"A .fis file names its variables and terms in quotes, with any characters, and
may give two terms of a variable one name: MATLAB refers to both by their number. A
.fz name is letters (of any script), digits and `_`, starts with a letter or `_`, is
no reserved word, and is unique. fzc reads such a name as one it can write, and says
which: the characters a name cannot hold are dropped (as fuzzylite drops them), a `.`
becomes `_`, a name starting with a digit or a reserved word gets a `_` before it, and
a name taken by an earlier variable, or by an earlier term of the same variable, gets
`_2`, `_3`, ... after it. The numbers are unchanged: the rules name them by number.

Example:

    [Input1]
    Name='Low Risk'
    ...
    MF1='out1mf':'constant',[0]
    MF2='out1mf':'constant',[1]

`Low Risk` is read as `LowRisk`, the second `out1mf` as `out1mf_2`.

Fix: nothing needs fixing; give `--input` and exports the names the warning gives,
or rename them in the file."#;

const W011: &str = r#"A MATLAB membership function of a .fis file is given more parameters than it
takes: `gaussmf` takes 2, `gbellmf` 3, `trapmf` 4. MATLAB evaluates it with the
first ones and ignores the rest; old MATLAB files (ANFIS's) and some editors write
such trailing numbers. fzc does the same, with this warning. A file that fuzzylite
or fzc wrote (its first comment says so) is read as they write it: one number more
is the term's height.

Example:

    MF1='in1mf1':'gbellmf',[2 4 -4 0]

Fix: remove the parameters past the function's own."#;

const W012: &str = r#"The terms of a .fis section are numbered `MF1`, `MF2`, ... in order. MATLAB
reads them in the order they are written, whatever their numbers say, and its rules
name a term by that place; so does fzc, with this warning.

Example:

    MF1='small':'gaussmf',[0.2 0.5]
    MF2='medium':'gaussmf',[0.2 1]
    MF2='large':'gaussmf',[0.2 1.5]

The third is read as `MF3`, and a rule's index 3 names `large`.

Fix: number the terms 1, 2, 3, ... in order."#;

const W013: &str = r#"Under `profile matlab` and `profile fuzzylite6`, a variable may have a universe
of one point, `lo = hi`, as MATLAB, fuzzylite and jFuzzyLogic take it: ANFIS writes
`Range=[0 0]` for its Sugeno outputs, and jFuzzyLogic takes a universe from the
terms (W014), which is one point for points at one x. An input's universe bounds
nothing; a weighted output's value is its rules' weighted average as usual (and
where no rule fires under `profile matlab`, that point); an integral defuzzifier
over one point gives that point, or NaN where no rule fires. Elsewhere a universe
of one point is E023.

Example:

    [Output1]
    Name='theta'
    Range=[0 0]
    MF1='out1mf':'linear',[-0.02 -0.5 0.31]

Fix: give the variable the range its values take."#;

const W014: &str = r#"An .fcl variable without `RANGE := (MIN .. MAX);` has no universe of its own.
jFuzzyLogic takes it from the variable's terms: from the lowest to the highest point
where any is above 0 (a triangle's or trapezoid's ends, a Gaussian's mean ± 4σ, a
sigmoid's centre ± 9 / gain, a bell's points of membership 0.001, a set of points'
first and last x, a constant's value). fzc does the same, with this warning, and says
the universe it took. (fuzzylite takes -inf .. inf, over which it defuzzifies
nothing.)

Example:

    FUZZIFY service
        TERM poor := (0, 1) (4, 0);
        TERM good := (1, 0) (4, 1) (6, 1) (9, 0);
    END_FUZZIFY

`service` has the universe 0 .. 9.

Fix: give the variable a `RANGE`."#;
