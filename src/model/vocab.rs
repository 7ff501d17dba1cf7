//! The vocabularies a Model (and the AST before it) is written in: file kinds, hedges,
//! arithmetic operators, formula functions, membership shapes,
//! t-norms, s-norms, activation methods and defuzzifiers, each with its `.fz` and FLL
//! names; and the number formatting every writer shares.

use super::*;

/// The functions a formula may call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum Func {
    Abs,
    Sqrt,
    Exp,
    Log,
    Log10,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
    Log1p,
    Floor,
    Ceil,
    Round,
    Min,
    Max,
    Pow,
    Fmod,
}

impl Func {
    pub const ALL: &'static [(&'static str, Func, usize)] = &[
        ("abs", Func::Abs, 1),
        // fuzzylite's name for `abs`, so that FLL formulas read as written.
        ("fabs", Func::Abs, 1),
        ("sqrt", Func::Sqrt, 1),
        ("exp", Func::Exp, 1),
        ("log", Func::Log, 1),
        ("log10", Func::Log10, 1),
        ("sin", Func::Sin, 1),
        ("cos", Func::Cos, 1),
        ("tan", Func::Tan, 1),
        ("asin", Func::Asin, 1),
        ("acos", Func::Acos, 1),
        ("atan", Func::Atan, 1),
        ("atan2", Func::Atan2, 2),
        ("sinh", Func::Sinh, 1),
        ("cosh", Func::Cosh, 1),
        ("tanh", Func::Tanh, 1),
        ("asinh", Func::Asinh, 1),
        ("acosh", Func::Acosh, 1),
        ("atanh", Func::Atanh, 1),
        ("log1p", Func::Log1p, 1),
        ("floor", Func::Floor, 1),
        ("ceil", Func::Ceil, 1),
        ("round", Func::Round, 1),
        ("min", Func::Min, 2),
        ("max", Func::Max, 2),
        ("pow", Func::Pow, 2),
        ("fmod", Func::Fmod, 2),
    ];

    pub fn name(self) -> &'static str {
        Func::ALL
            .iter()
            .find(|(_, f, _)| *f == self)
            .map(|(n, _, _)| *n)
            .unwrap_or("?")
    }

    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Func::Abs => a.abs(),
            Func::Sqrt => a.sqrt(),
            Func::Exp => a.exp(),
            Func::Log => a.ln(),
            Func::Log10 => a.log10(),
            Func::Sin => a.sin(),
            Func::Cos => a.cos(),
            Func::Tan => a.tan(),
            Func::Asin => a.asin(),
            Func::Acos => a.acos(),
            Func::Atan => a.atan(),
            Func::Atan2 => a.atan2(b),
            Func::Sinh => a.sinh(),
            Func::Cosh => a.cosh(),
            Func::Tanh => a.tanh(),
            Func::Asinh => a.asinh(),
            Func::Acosh => a.acosh(),
            Func::Atanh => a.atanh(),
            Func::Log1p => a.ln_1p(),
            Func::Floor => a.floor(),
            Func::Ceil => a.ceil(),
            Func::Round => a.round(),
            Func::Min => a.min(b),
            Func::Max => a.max(b),
            Func::Pow => a.powf(b),
            Func::Fmod => a % b,
        }
    }
}

/// A number as messages and listings print it: the shortest text that reads back as the
/// same `f64`, with `nan`, `inf` and `-inf`.
pub fn format_number(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else if v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
        // 1e150 and 1e-320 as written, not as 151 or 320 digits.
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Applies a binary arithmetic operator.
pub(crate) fn apply_binop(op: BinOp, a: f64, b: f64) -> f64 {
    match op {
        BinOp::Add => a + b,
        BinOp::Sub => a - b,
        BinOp::Mul => a * b,
        BinOp::Div => a / b,
        BinOp::Rem => a % b,
        BinOp::Pow => a.powf(b),
    }
}

/// The membership-function shapes of fuzzylite 6.0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum ShapeKind {
    Triangle,
    Trapezoid,
    Rectangle,
    Ramp,
    Discrete,
    Gaussian,
    GaussianProduct,
    Bell,
    PiShape,
    SShape,
    ZShape,
    Sigmoid,
    SigmoidDifference,
    SigmoidProduct,
    Cosine,
    Concave,
    Spike,
    Binary,
    Constant,
    Linear,
    Function,
}

/// How a shape's parameters are given.
pub enum Params {
    /// A fixed list, named in fuzzylite's order.
    Fixed(&'static [&'static str]),
    /// `discrete((x, y), ...)`: two or more points.
    Points,
    /// `linear(c1, ..., cn, k)`: one coefficient per input, then a constant.
    Coefficients,
    /// `function(formula)`
    Formula,
}

impl ShapeKind {
    pub const ALL: &'static [ShapeKind] = &[
        ShapeKind::Triangle,
        ShapeKind::Trapezoid,
        ShapeKind::Rectangle,
        ShapeKind::Ramp,
        ShapeKind::Discrete,
        ShapeKind::Gaussian,
        ShapeKind::GaussianProduct,
        ShapeKind::Bell,
        ShapeKind::PiShape,
        ShapeKind::SShape,
        ShapeKind::ZShape,
        ShapeKind::Sigmoid,
        ShapeKind::SigmoidDifference,
        ShapeKind::SigmoidProduct,
        ShapeKind::Cosine,
        ShapeKind::Concave,
        ShapeKind::Spike,
        ShapeKind::Binary,
        ShapeKind::Constant,
        ShapeKind::Linear,
        ShapeKind::Function,
    ];

    /// The `.fz` name.
    pub fn name(self) -> &'static str {
        self.info().0
    }

    /// fuzzylite's class name, as FLL writes it.
    pub(crate) fn fll_name(self) -> &'static str {
        self.info().1
    }

    pub fn params(self) -> Params {
        self.info().2
    }

    /// Indices of parameters that are positions on the universe (checked against it).
    pub fn positions(self) -> &'static [usize] {
        self.info().3
    }

    pub(crate) fn from_name(name: &str) -> Option<ShapeKind> {
        ShapeKind::ALL.iter().copied().find(|k| k.name() == name)
    }

    pub(crate) fn from_fll_name(name: &str) -> Option<ShapeKind> {
        ShapeKind::ALL
            .iter()
            .copied()
            .find(|k| k.fll_name() == name)
    }

    fn info(self) -> (&'static str, &'static str, Params, &'static [usize]) {
        use Params::*;
        match self {
            ShapeKind::Triangle => ("triangle", "Triangle", Fixed(&["a", "b", "c"]), &[0, 1, 2]),
            ShapeKind::Trapezoid => (
                "trapezoid",
                "Trapezoid",
                Fixed(&["a", "b", "c", "d"]),
                &[0, 1, 2, 3],
            ),
            ShapeKind::Rectangle => ("rectangle", "Rectangle", Fixed(&["start", "end"]), &[0, 1]),
            ShapeKind::Ramp => ("ramp", "Ramp", Fixed(&["start", "end"]), &[0, 1]),
            ShapeKind::Discrete => ("discrete", "Discrete", Points, &[]),
            ShapeKind::Gaussian => (
                "gaussian",
                "Gaussian",
                Fixed(&["mean", "standard_deviation"]),
                &[0],
            ),
            ShapeKind::GaussianProduct => (
                "gaussian_product",
                "GaussianProduct",
                Fixed(&[
                    "mean_a",
                    "standard_deviation_a",
                    "mean_b",
                    "standard_deviation_b",
                ]),
                &[0, 2],
            ),
            ShapeKind::Bell => ("bell", "Bell", Fixed(&["center", "width", "slope"]), &[0]),
            ShapeKind::PiShape => (
                "pi_shape",
                "PiShape",
                Fixed(&["bottom_left", "top_left", "top_right", "bottom_right"]),
                &[0, 1, 2, 3],
            ),
            ShapeKind::SShape => ("s_shape", "SShape", Fixed(&["start", "end"]), &[0, 1]),
            ShapeKind::ZShape => ("z_shape", "ZShape", Fixed(&["start", "end"]), &[0, 1]),
            ShapeKind::Sigmoid => ("sigmoid", "Sigmoid", Fixed(&["inflection", "slope"]), &[0]),
            ShapeKind::SigmoidDifference => (
                "sigmoid_difference",
                "SigmoidDifference",
                Fixed(&["left", "rising", "falling", "right"]),
                &[0, 3],
            ),
            ShapeKind::SigmoidProduct => (
                "sigmoid_product",
                "SigmoidProduct",
                Fixed(&["left", "rising", "falling", "right"]),
                &[0, 3],
            ),
            ShapeKind::Cosine => ("cosine", "Cosine", Fixed(&["center", "width"]), &[0]),
            ShapeKind::Concave => ("concave", "Concave", Fixed(&["inflection", "end"]), &[0, 1]),
            ShapeKind::Spike => ("spike", "Spike", Fixed(&["center", "width"]), &[0]),
            ShapeKind::Binary => ("binary", "Binary", Fixed(&["start", "direction"]), &[0]),
            ShapeKind::Constant => ("constant", "Constant", Fixed(&["value"]), &[]),
            ShapeKind::Linear => ("linear", "Linear", Coefficients, &[]),
            ShapeKind::Function => ("function", "Function", Formula, &[]),
        }
    }
}

/// Triangular norms (conjunction, implication).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum TNorm {
    Minimum,
    AlgebraicProduct,
    BoundedDifference,
    DrasticProduct,
    EinsteinProduct,
    HamacherProduct,
    NilpotentMinimum,
}

impl TNorm {
    pub const ALL: &'static [(&'static str, &'static str, TNorm)] = &[
        ("minimum", "Minimum", TNorm::Minimum),
        (
            "algebraic_product",
            "AlgebraicProduct",
            TNorm::AlgebraicProduct,
        ),
        (
            "bounded_difference",
            "BoundedDifference",
            TNorm::BoundedDifference,
        ),
        ("drastic_product", "DrasticProduct", TNorm::DrasticProduct),
        (
            "einstein_product",
            "EinsteinProduct",
            TNorm::EinsteinProduct,
        ),
        (
            "hamacher_product",
            "HamacherProduct",
            TNorm::HamacherProduct,
        ),
        (
            "nilpotent_minimum",
            "NilpotentMinimum",
            TNorm::NilpotentMinimum,
        ),
    ];

    pub fn name(self) -> &'static str {
        TNorm::ALL
            .iter()
            .find(|e| e.2 == self)
            .map(|e| e.0)
            .unwrap_or("?")
    }

    pub(crate) fn fll_name(self) -> &'static str {
        TNorm::ALL
            .iter()
            .find(|e| e.2 == self)
            .map(|e| e.1)
            .unwrap_or("?")
    }
}

/// Triangular conorms (disjunction, aggregation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum SNorm {
    Maximum,
    AlgebraicSum,
    BoundedSum,
    DrasticSum,
    EinsteinSum,
    HamacherSum,
    NilpotentMaximum,
    NormalizedSum,
    UnboundedSum,
}

impl SNorm {
    pub const ALL: &'static [(&'static str, &'static str, SNorm)] = &[
        ("maximum", "Maximum", SNorm::Maximum),
        ("algebraic_sum", "AlgebraicSum", SNorm::AlgebraicSum),
        ("bounded_sum", "BoundedSum", SNorm::BoundedSum),
        ("drastic_sum", "DrasticSum", SNorm::DrasticSum),
        ("einstein_sum", "EinsteinSum", SNorm::EinsteinSum),
        ("hamacher_sum", "HamacherSum", SNorm::HamacherSum),
        (
            "nilpotent_maximum",
            "NilpotentMaximum",
            SNorm::NilpotentMaximum,
        ),
        ("normalized_sum", "NormalizedSum", SNorm::NormalizedSum),
        ("unbounded_sum", "UnboundedSum", SNorm::UnboundedSum),
    ];

    pub fn name(self) -> &'static str {
        SNorm::ALL
            .iter()
            .find(|e| e.2 == self)
            .map(|e| e.0)
            .unwrap_or("?")
    }

    pub(crate) fn fll_name(self) -> &'static str {
        SNorm::ALL
            .iter()
            .find(|e| e.2 == self)
            .map(|e| e.1)
            .unwrap_or("?")
    }
}

/// Comparison of a threshold activation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
pub enum Comparison {
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
}

impl Comparison {
    pub const ALL: &'static [(&'static str, Comparison)] = &[
        ("<", Comparison::Lt),
        ("<=", Comparison::Le),
        ("==", Comparison::Eq),
        ("!=", Comparison::Ne),
        (">=", Comparison::Ge),
        (">", Comparison::Gt),
    ];

    pub(crate) fn symbol(self) -> &'static str {
        Comparison::ALL
            .iter()
            .find(|e| e.1 == self)
            .map(|e| e.0)
            .unwrap_or("?")
    }
}

/// How a rule block activates its rules.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum Activation {
    /// Every rule with a non-zero activation degree.
    General,
    /// The first `n` rules in order whose degree is at least `threshold`.
    First { n: u32, threshold: f64 },
    /// The last `n` rules in order whose degree is at least `threshold`.
    Last { n: u32, threshold: f64 },
    /// The `n` rules of highest degree.
    Highest { n: u32 },
    /// The `n` rules of lowest non-zero degree.
    Lowest { n: u32 },
    /// Degrees divided by their sum.
    Proportional,
    /// Rules whose degree compares so with `threshold`.
    Threshold {
        comparison: Comparison,
        threshold: f64,
    },
}

impl Activation {
    pub(crate) const NAMES: &'static [&'static str] = &[
        "general",
        "first",
        "last",
        "highest",
        "lowest",
        "proportional",
        "threshold",
    ];

    /// As `.fz` writes it: `first(2, 0.5)`, `threshold(>=, 0.5)`.
    pub(crate) fn fz_text(self) -> String {
        let num = format_number;
        match self {
            Activation::General | Activation::Proportional => self.name().into(),
            Activation::First { n, threshold } | Activation::Last { n, threshold } => {
                format!("{}({n}, {})", self.name(), num(threshold))
            }
            Activation::Highest { n } | Activation::Lowest { n } => format!("{}({n})", self.name()),
            Activation::Threshold {
                comparison,
                threshold,
            } => {
                format!("threshold({}, {})", comparison.symbol(), num(threshold))
            }
        }
    }

    /// As FLL writes it: `First 2 0.5`, `Threshold >= 0.5`.
    pub(crate) fn fll_text(self) -> String {
        let num = format_number;
        match self {
            Activation::General => "General".into(),
            Activation::Proportional => "Proportional".into(),
            Activation::First { n, threshold } => format!("First {n} {}", num(threshold)),
            Activation::Last { n, threshold } => format!("Last {n} {}", num(threshold)),
            Activation::Highest { n } => format!("Highest {n}"),
            Activation::Lowest { n } => format!("Lowest {n}"),
            Activation::Threshold {
                comparison,
                threshold,
            } => {
                format!("Threshold {} {}", comparison.symbol(), num(threshold))
            }
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Activation::General => "general",
            Activation::First { .. } => "first",
            Activation::Last { .. } => "last",
            Activation::Highest { .. } => "highest",
            Activation::Lowest { .. } => "lowest",
            Activation::Proportional => "proportional",
            Activation::Threshold { .. } => "threshold",
        }
    }
}

/// The kind of a weighted defuzzifier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum WeightedKind {
    Automatic,
    TakagiSugeno,
    Tsukamoto,
}

impl WeightedKind {
    pub const ALL: &'static [(&'static str, &'static str, WeightedKind)] = &[
        ("automatic", "Automatic", WeightedKind::Automatic),
        ("takagi_sugeno", "TakagiSugeno", WeightedKind::TakagiSugeno),
        ("tsukamoto", "Tsukamoto", WeightedKind::Tsukamoto),
    ];

    fn entry(self) -> &'static (&'static str, &'static str, WeightedKind) {
        WeightedKind::ALL
            .iter()
            .find(|e| e.2 == self)
            .expect("every kind is listed")
    }

    pub fn name(self) -> &'static str {
        self.entry().0
    }

    pub(crate) fn fll_name(self) -> &'static str {
        self.entry().1
    }
}

/// The points `evalfis` samples an output's range at by default, both ends included.
pub(crate) const MATLAB_POINTS: u32 = 101;

/// How an output's aggregate becomes a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde-internals", derive(serde::Serialize))]
#[cfg_attr(feature = "serde-internals", serde(rename_all = "snake_case"))]
pub enum Defuzzifier {
    /// `resolution: None` is exact under the default profile, 100 under fuzzylite6.
    Centroid {
        resolution: Option<u32>,
    },
    Bisector {
        resolution: Option<u32>,
    },
    MeanOfMaximum {
        resolution: Option<u32>,
    },
    SmallestOfMaximum {
        resolution: Option<u32>,
    },
    LargestOfMaximum {
        resolution: Option<u32>,
    },
    WeightedAverage {
        kind: WeightedKind,
    },
    WeightedSum {
        kind: WeightedKind,
    },
}

impl Defuzzifier {
    pub(crate) const NAMES: &'static [(&'static str, &'static str)] = &[
        ("centroid", "Centroid"),
        ("bisector", "Bisector"),
        ("mean_of_maximum", "MeanOfMaximum"),
        ("smallest_of_maximum", "SmallestOfMaximum"),
        ("largest_of_maximum", "LargestOfMaximum"),
        ("weighted_average", "WeightedAverage"),
        ("weighted_sum", "WeightedSum"),
    ];

    /// The integral defuzzifier `name` with `resolution`, or a weighted one of `kind`.
    pub(crate) fn from_name(
        name: &str,
        resolution: Option<u32>,
        kind: WeightedKind,
    ) -> Option<Self> {
        Some(match name {
            "centroid" => Defuzzifier::Centroid { resolution },
            "bisector" => Defuzzifier::Bisector { resolution },
            "mean_of_maximum" => Defuzzifier::MeanOfMaximum { resolution },
            "smallest_of_maximum" => Defuzzifier::SmallestOfMaximum { resolution },
            "largest_of_maximum" => Defuzzifier::LargestOfMaximum { resolution },
            "weighted_average" => Defuzzifier::WeightedAverage { kind },
            "weighted_sum" => Defuzzifier::WeightedSum { kind },
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Defuzzifier::Centroid { .. } => "centroid",
            Defuzzifier::Bisector { .. } => "bisector",
            Defuzzifier::MeanOfMaximum { .. } => "mean_of_maximum",
            Defuzzifier::SmallestOfMaximum { .. } => "smallest_of_maximum",
            Defuzzifier::LargestOfMaximum { .. } => "largest_of_maximum",
            Defuzzifier::WeightedAverage { .. } => "weighted_average",
            Defuzzifier::WeightedSum { .. } => "weighted_sum",
        }
    }

    /// Whether it integrates over the universe (as opposed to weighting terms).
    pub(crate) fn is_integral(self) -> bool {
        !matches!(
            self,
            Defuzzifier::WeightedAverage { .. } | Defuzzifier::WeightedSum { .. }
        )
    }

    /// An integral defuzzifier's resolution (`Some(None)`: none given); `None` for a
    /// weighted one.
    pub fn resolution(self) -> Option<Option<u32>> {
        match self {
            Defuzzifier::Centroid { resolution }
            | Defuzzifier::Bisector { resolution }
            | Defuzzifier::MeanOfMaximum { resolution }
            | Defuzzifier::SmallestOfMaximum { resolution }
            | Defuzzifier::LargestOfMaximum { resolution } => Some(resolution),
            Defuzzifier::WeightedAverage { .. } | Defuzzifier::WeightedSum { .. } => None,
        }
    }

    /// A weighted defuzzifier's kind; `None` for an integral one.
    pub fn kind(self) -> Option<WeightedKind> {
        match self {
            Defuzzifier::WeightedAverage { kind } | Defuzzifier::WeightedSum { kind } => Some(kind),
            _ => None,
        }
    }

    /// The same defuzzifier with `resolution`; a weighted one unchanged.
    pub fn with_resolution(self, resolution: Option<u32>) -> Defuzzifier {
        match self {
            Defuzzifier::Centroid { .. } => Defuzzifier::Centroid { resolution },
            Defuzzifier::Bisector { .. } => Defuzzifier::Bisector { resolution },
            Defuzzifier::MeanOfMaximum { .. } => Defuzzifier::MeanOfMaximum { resolution },
            Defuzzifier::SmallestOfMaximum { .. } => Defuzzifier::SmallestOfMaximum { resolution },
            Defuzzifier::LargestOfMaximum { .. } => Defuzzifier::LargestOfMaximum { resolution },
            d => d,
        }
    }

    /// The points `profile matlab` samples it at: its resolution, or [`MATLAB_POINTS`].
    pub(crate) fn matlab_points(self) -> u32 {
        self.resolution().flatten().unwrap_or(MATLAB_POINTS)
    }

    /// The resolution `profile` evaluates it at. Under `fuzzylite6`, an integral
    /// defuzzifier without one samples 100 points, as fuzzylite does; the maxima do so
    /// under `exact` too. Under `exact`, centroid and bisector without one stay exact
    /// (`None`). Under `matlab`, every integral defuzzifier without one samples
    /// [`MATLAB_POINTS`] points, as `evalfis` does.
    pub fn resolved(self, profile: Profile) -> Defuzzifier {
        const FUZZYLITE_RESOLUTION: u32 = 100;
        if profile == Profile::Matlab {
            return match self.resolution() {
                Some(None) => self.with_resolution(Some(MATLAB_POINTS)),
                _ => self,
            };
        }
        let stays_exact = profile == Profile::Exact
            && matches!(
                self,
                Defuzzifier::Centroid { .. } | Defuzzifier::Bisector { .. }
            );
        match self.resolution() {
            Some(None) if !stays_exact => self.with_resolution(Some(FUZZYLITE_RESOLUTION)),
            _ => self,
        }
    }
}

/// What a file is, from its first word.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FileKind {
    /// `behaviour NAME`: a controller the robot runs, with outputs `steering` and `velocity`.
    Behaviour,
    /// `supervisor NAME`: context rules whose consequents are behaviours.
    Supervisor,
    /// `module NAME`: shared variables that other files `use`.
    Module,
    /// `engine NAME`: any fuzzy system, such as one imported from fuzzylite.
    Engine,
}

impl FileKind {
    pub fn keyword(self) -> &'static str {
        match self {
            FileKind::Behaviour => "behaviour",
            FileKind::Supervisor => "supervisor",
            FileKind::Module => "module",
            FileKind::Engine => "engine",
        }
    }
}

/// The hedges of fuzzylite 6.0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hedge {
    /// `not A`: 1 − μ
    Not,
    /// `very A`: μ²
    Very,
    /// `somewhat A`: √μ
    Somewhat,
    /// `extremely A`: the S-curve of μ
    Extremely,
    /// `seldom A`: the inverse S-curve of μ
    Seldom,
    /// `any`: 1
    Any,
}

impl Hedge {
    pub fn keyword(self) -> &'static str {
        match self {
            Hedge::Not => "not",
            Hedge::Very => "very",
            Hedge::Somewhat => "somewhat",
            Hedge::Extremely => "extremely",
            Hedge::Seldom => "seldom",
            Hedge::Any => "any",
        }
    }
}

/// A binary arithmetic operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
}

impl BinOp {
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Pow => "^",
        }
    }
}
