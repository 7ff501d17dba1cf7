//! The robot: a disc with unicycle kinematics, and its infrared rays grouped as the
//! paper's Fig. 7. Every number here is our assumption (the paper's figures are lost);
//! a world's `[robot]` table overrides any of them.

use nalgebra::{Point2, Vector2};
use parry2d_f64::query::Ray;
use rand::Rng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::geom::Scene;

/// The control period, in seconds.
pub(crate) const DT: f64 = 0.1;

/// The six groups of the Pekee robot's 15 rays, bearings in degrees (+ = left). The ray
/// at 180 belongs to both rear groups.
pub(crate) const DEFAULT_GROUPS: &[(&str, &[f64])] = &[
    ("FL", &[10.0, 30.0, 50.0]),
    ("FR", &[-10.0, -30.0, -50.0]),
    ("LU", &[70.0, 90.0]),
    ("RU", &[-70.0, -90.0]),
    ("LD", &[120.0, 150.0, 180.0]),
    ("RD", &[-120.0, -150.0, 180.0]),
];

/// A ray group: the nearest reading of its rays.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    pub name: String,
    /// Indices into [`Robot::rays`].
    pub rays: Vec<usize>,
}

/// The robot's body, limits and sensors.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Body radius, m.
    pub radius: f64,
    /// Top forward speed, m/s; reverse is limited the same.
    pub max_speed: f64,
    /// Top turn rate, deg/s.
    pub max_turn_rate: f64,
    /// Top change of speed, m/s²; `None` for none.
    pub max_accel: Option<f64>,
    /// Readings are clamped to this range, m, measured from the body edge.
    pub range: (f64, f64),
    /// Standard deviation of the Gaussian noise added to each ray, m.
    pub noise: f64,
    /// The chance that a ray sees nothing (reads the top of the range) at a step.
    pub dropout: f64,
    /// Ray bearings, degrees, + = left.
    pub rays: Vec<f64>,
    /// Each ray's (sin, cos) of its bearing.
    ray_dirs: Vec<(f64, f64)>,
    pub groups: Vec<Group>,
}

impl Default for Robot {
    fn default() -> Robot {
        let groups: Vec<(String, Vec<f64>)> = DEFAULT_GROUPS
            .iter()
            .map(|(n, b)| (n.to_string(), b.to_vec()))
            .collect();
        Robot::with_groups(&groups)
    }
}

impl Robot {
    /// The default robot with the rays of `groups`: their distinct bearings, in order of
    /// appearance.
    pub(crate) fn with_groups(groups: &[(String, Vec<f64>)]) -> Robot {
        let mut rays: Vec<f64> = Vec::new();
        let groups = groups
            .iter()
            .map(|(name, bearings)| Group {
                name: name.clone(),
                rays: bearings
                    .iter()
                    .map(|&b| {
                        let b = wrap_deg(b);
                        match rays.iter().position(|&r| (r - b).abs() < 1e-9) {
                            Some(i) => i,
                            None => {
                                rays.push(b);
                                rays.len() - 1
                            }
                        }
                    })
                    .collect(),
            })
            .collect();
        Robot {
            radius: 0.2,
            max_speed: 0.5,
            max_turn_rate: 180.0,
            max_accel: None,
            range: (0.10, 0.80),
            noise: 0.0,
            dropout: 0.0,
            ray_dirs: rays.iter().map(|b| b.to_radians().sin_cos()).collect(),
            rays,
            groups,
        }
    }

    /// How far from the centre a ray can see: the parts [`Robot::sense`] considers.
    pub(crate) fn reach(&self) -> f64 {
        self.radius + self.range.1
    }

    /// The unit direction of ray `i` in the world frame at `state`.
    pub(crate) fn ray_direction(&self, state: &State, i: usize) -> Vector2<f64> {
        let (s, c) = state.theta.sin_cos();
        let (bs, bc) = self.ray_dirs[i];
        Vector2::new(c * bc - s * bs, s * bc + c * bs)
    }

    /// Applies one control period of `steering` (heading change asked for, deg, + =
    /// left) and `velocity` (m/s) within the limits; returns the distance travelled.
    pub fn drive(&self, state: &mut State, steering: f64, velocity: f64) -> f64 {
        let steering = if steering.is_finite() { steering } else { 0.0 };
        let velocity = if velocity.is_finite() { velocity } else { 0.0 };
        let max_turn = self.max_turn_rate * DT;
        state.theta = wrap_rad(state.theta + steering.clamp(-max_turn, max_turn).to_radians());
        let mut speed = velocity.clamp(-self.max_speed, self.max_speed);
        if let Some(a) = self.max_accel {
            let dv = a * DT;
            speed = speed.clamp(state.speed - dv, state.speed + dv);
        }
        state.speed = speed;
        let step = speed * DT;
        state.position += Vector2::new(state.theta.cos(), state.theta.sin()) * step;
        step.abs()
    }

    /// Reads every ray at `state` into `rays` and every group into `groups`, with the
    /// scratch of `scratch`.
    pub(crate) fn sense(
        &self,
        scene: &Scene,
        state: &State,
        rng: &mut Xoshiro256PlusPlus,
        scratch: &mut Sensing,
        rays: &mut [f64],
        groups: &mut [f64],
    ) {
        let (lo, hi) = self.range;
        scene.near(&state.position, self.reach(), &mut scratch.near);
        scratch.rays.clear();
        scratch.rays.extend((0..rays.len()).map(|i| {
            let dir = self.ray_direction(state, i);
            Ray::new(state.position + dir * self.radius, dir)
        }));
        scene.cast(&scratch.near, &scratch.rays, hi, rays);
        for reading in rays.iter_mut() {
            let mut r = *reading;
            if self.noise > 0.0 {
                r += self.noise * gaussian(rng);
            }
            if self.dropout > 0.0 && rng.random::<f64>() < self.dropout {
                r = hi;
            }
            *reading = r.clamp(lo, hi);
        }
        for (g, out) in self.groups.iter().zip(groups.iter_mut()) {
            *out = g.rays.iter().map(|&i| rays[i]).fold(hi, f64::min);
        }
    }
}

/// What sensing keeps between steps, so that a step allocates nothing.
#[derive(Debug, Clone, Default)]
pub(crate) struct Sensing {
    /// The parts within the robot's reach, by [`Scene::near`].
    pub near: Vec<u32>,
    /// Each ray, from the body edge.
    rays: Vec<Ray>,
}

impl Sensing {
    /// The direction of ray `i` at the last [`Robot::sense`]: its
    /// [`Robot::ray_direction`].
    pub fn direction(&self, i: usize) -> Vector2<f64> {
        self.rays[i].dir
    }
}

/// The robot's pose and speed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    pub position: Point2<f64>,
    /// Heading, radians, counter-clockwise from +x, in (−π, π].
    pub theta: f64,
    /// Forward speed, m/s.
    pub speed: f64,
}

/// A standard normal draw (Box–Muller), from two uniform draws.
fn gaussian(rng: &mut Xoshiro256PlusPlus) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// An angle in degrees wrapped to (−180, 180].
pub(crate) fn wrap_deg(a: f64) -> f64 {
    let w = a.rem_euclid(360.0);
    if w > 180.0 {
        w - 360.0
    } else {
        w
    }
}

/// An angle in radians wrapped to (−π, π].
pub(crate) fn wrap_rad(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let w = a.rem_euclid(tau);
    if w > std::f64::consts::PI {
        w - tau
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geom::Part;
    use rand::SeedableRng;

    #[test]
    fn the_default_layout_has_15_rays_in_six_groups() {
        let r = Robot::default();
        assert_eq!(r.rays.len(), 15);
        let names: Vec<&str> = r.groups.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["FL", "FR", "LU", "RU", "LD", "RD"]);
        let back = r.rays.iter().position(|&b| b == 180.0).unwrap();
        assert!(r.groups[4].rays.contains(&back) && r.groups[5].rays.contains(&back));
    }

    #[test]
    fn readings_are_from_the_body_edge_and_clamped() {
        let r = Robot::default();
        let state = State {
            position: Point2::new(0.0, 0.0),
            theta: 0.0,
            speed: 0.0,
        };
        // A wall 0.7 m ahead of the centre: 0.5 m from the edge, straight ahead.
        let scene = Scene {
            parts: vec![Part::segment(Point2::new(0.7, -5.0), Point2::new(0.7, 5.0))],
        };
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
        let (mut rays, mut groups) = (vec![0.0; 15], vec![0.0; 6]);
        r.sense(
            &scene,
            &state,
            &mut rng,
            &mut Sensing::default(),
            &mut rays,
            &mut groups,
        );
        // FL's nearest ray is at 10°: from the edge point (0.2cos10, 0.2sin10).
        let expect = (0.7 - 0.2 * 10f64.to_radians().cos()) / 10f64.to_radians().cos();
        assert!((groups[0] - expect).abs() < 1e-12, "{}", groups[0]);
        assert!((groups[0] - groups[1]).abs() < 1e-12);
        // Nothing behind or beside within range: the top of the range.
        assert_eq!(&groups[2..], &[0.8; 4]);
        // Closer than the bottom of the range reads the bottom.
        let close = Scene {
            parts: vec![Part::segment(
                Point2::new(0.25, -5.0),
                Point2::new(0.25, 5.0),
            )],
        };
        r.sense(
            &close,
            &state,
            &mut rng,
            &mut Sensing::default(),
            &mut rays,
            &mut groups,
        );
        assert_eq!(groups[0], 0.10);
    }

    #[test]
    fn driving_respects_the_turn_rate_and_speed_limits() {
        let r = Robot::default();
        let mut s = State {
            position: Point2::new(0.0, 0.0),
            theta: 0.0,
            speed: 0.0,
        };
        let moved = r.drive(&mut s, 90.0, 2.0);
        assert!((s.theta - 18f64.to_radians()).abs() < 1e-12);
        assert!((moved - 0.05).abs() < 1e-12);
        assert!((s.position.coords.norm() - 0.05).abs() < 1e-12);
        let accel = Robot {
            max_accel: Some(1.0),
            ..Robot::default()
        };
        let mut s2 = State { speed: 0.0, ..s };
        accel.drive(&mut s2, 0.0, 0.5);
        assert!((s2.speed - 0.1).abs() < 1e-12);
        // A behaviour that concludes nothing (NaN) neither turns nor moves the robot.
        let before = s;
        assert_eq!(r.drive(&mut s, f64::NAN, f64::NAN), 0.0);
        assert_eq!(s.position, before.position);
    }

    #[test]
    fn angles_wrap_into_the_half_open_turn() {
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(190.0), -170.0);
        assert!((wrap_rad(-std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-15);
    }
}
