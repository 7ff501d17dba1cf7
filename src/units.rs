//! Physical units of variables, and their conversion.

use serde::Serialize;

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Dimension {
    Length,
    Angle,
    Speed,
    TurnRate,
    Time,
}

impl Dimension {
    pub fn name(self) -> &'static str {
        match self {
            Dimension::Length => "a length",
            Dimension::Angle => "an angle",
            Dimension::Speed => "a speed",
            Dimension::TurnRate => "a turn rate",
            Dimension::Time => "a time",
        }
    }
}

/// A unit a variable may carry; serialized as its symbol (`"m/s"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    M,
    Cm,
    Mm,
    Deg,
    Rad,
    MPerS,
    MmPerS,
    DegPerS,
    RadPerS,
    S,
}

impl Serialize for Unit {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.symbol())
    }
}

impl Unit {
    pub const ALL: &'static [Unit] = &[
        Unit::M,
        Unit::Cm,
        Unit::Mm,
        Unit::Deg,
        Unit::Rad,
        Unit::MPerS,
        Unit::MmPerS,
        Unit::DegPerS,
        Unit::RadPerS,
        Unit::S,
    ];

    /// The symbol as written in `.fz`.
    pub(crate) fn symbol(self) -> &'static str {
        self.info().0
    }

    pub fn dimension(self) -> Dimension {
        self.info().1
    }

    /// How many of the dimension's base unit (m, deg, m/s, deg/s, s) one of this is.
    pub(crate) fn to_base(self) -> f64 {
        self.info().2
    }

    pub(crate) fn from_symbol(s: &str) -> Option<Unit> {
        Unit::ALL.iter().copied().find(|u| u.symbol() == s)
    }

    /// Converts `value` in `self` to `target`; `None` across dimensions.
    pub fn convert(self, value: f64, target: Unit) -> Option<f64> {
        (self.dimension() == target.dimension()).then(|| value * self.to_base() / target.to_base())
    }

    fn info(self) -> (&'static str, Dimension, f64) {
        let deg_per_rad = 180.0 / std::f64::consts::PI;
        match self {
            Unit::M => ("m", Dimension::Length, 1.0),
            Unit::Cm => ("cm", Dimension::Length, 0.01),
            Unit::Mm => ("mm", Dimension::Length, 0.001),
            Unit::Deg => ("deg", Dimension::Angle, 1.0),
            Unit::Rad => ("rad", Dimension::Angle, deg_per_rad),
            Unit::MPerS => ("m/s", Dimension::Speed, 1.0),
            Unit::MmPerS => ("mm/s", Dimension::Speed, 0.001),
            Unit::DegPerS => ("deg/s", Dimension::TurnRate, 1.0),
            Unit::RadPerS => ("rad/s", Dimension::TurnRate, deg_per_rad),
            Unit::S => ("s", Dimension::Time, 1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converts_within_a_dimension_only() {
        assert_eq!(Unit::M.convert(0.3, Unit::Mm), Some(300.0));
        assert!(
            (Unit::Rad.convert(std::f64::consts::PI, Unit::Deg).unwrap() - 180.0).abs() < 1e-12
        );
        assert_eq!(Unit::MPerS.convert(1.0, Unit::M), None);
    }
}
