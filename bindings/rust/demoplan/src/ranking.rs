//! Key-pose ranking: the fitted coordinate and the poses ordered by |D_n|.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::error::{check, Error, Result, Status};
use crate::ffi::{def_traits, handle, init_def, read_items, string_from};
use crate::poses::Pose;
use crate::stop::StopFlag;

/// The pose coordinate a ranking fits (`DP_COORD_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Coordinate {
    /// The coordinate whose change is most concentrated in time (the library chooses).
    Auto,
    /// Position x (m).
    X,
    /// Position y (m).
    Y,
    /// Position z (m).
    Z,
    /// Roll (rad), unwrapped along the demonstration.
    Roll,
    /// Pitch (rad).
    Pitch,
    /// Yaw (rad).
    Yaw,
    /// Rotation angle relative to the first pose (rad).
    Angle,
}

const COORDINATES: [(Coordinate, i32); 8] = [
    (Coordinate::Auto, sys::DP_COORD_AUTO),
    (Coordinate::X, sys::DP_COORD_X),
    (Coordinate::Y, sys::DP_COORD_Y),
    (Coordinate::Z, sys::DP_COORD_Z),
    (Coordinate::Roll, sys::DP_COORD_ROLL),
    (Coordinate::Pitch, sys::DP_COORD_PITCH),
    (Coordinate::Yaw, sys::DP_COORD_YAW),
    (Coordinate::Angle, sys::DP_COORD_ANGLE),
];

impl Coordinate {
    /// The `DP_COORD_*` value.
    pub fn code(self) -> i32 {
        COORDINATES
            .iter()
            .find(|(c, _)| *c == self)
            .map(|(_, v)| *v)
            .unwrap()
    }

    fn from_code(code: i32) -> Option<Coordinate> {
        COORDINATES
            .iter()
            .find(|(_, v)| *v == code)
            .map(|(c, _)| *c)
    }

    /// The library's name: "auto", "x", ..., "angle".
    pub fn name(self) -> String {
        // SAFETY: returns static text (NULL only for an unknown code).
        string_from(unsafe { sys::dp_coordinate_name(self.code()) }).unwrap_or_default()
    }

    /// Parses a name as [`Coordinate::name`] gives it.
    pub fn from_name(name: &str) -> Result<Coordinate> {
        let c = crate::ffi::c_string("coordinate name", name)?;
        let mut code = 0i32;
        // SAFETY: c is NUL-terminated; code is written on success.
        check(unsafe { sys::dp_coordinate_from_name(c.as_ptr(), &mut code) })?;
        Coordinate::from_code(code)
            .ok_or_else(|| Error::new(Status::UnknownName, format!("coordinate code {}", code)))
    }
}

/// The curve fitted to the coordinate (`DP_FIT_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fit {
    /// Least-squares polynomial (the paper's; set its degree with [`RankDef::degree`]).
    Polynomial,
    /// Cubic smoothing spline (better for long demonstrations; [`RankDef::smoothing`]).
    Spline,
}

/// Options of a ranking (`dp_rank_def`), from `dp_rank_def_init`'s defaults.
#[derive(Clone)]
pub struct RankDef {
    raw: sys::dp_rank_def,
    stop: StopFlag,
}

def_traits!(RankDef);

impl RankDef {
    /// The library's defaults: `Coordinate::Auto`, polynomial of degree 7, D_1.
    pub fn new() -> RankDef {
        let raw = init_def(sys::dp_rank_def_init);
        RankDef {
            raw,
            stop: StopFlag::default(),
        }
    }

    /// The coordinate to fit.
    pub fn coordinate(mut self, c: Coordinate) -> RankDef {
        self.raw.coordinate = c.code();
        self
    }

    /// The kind of fit.
    pub fn fit(mut self, fit: Fit) -> RankDef {
        self.raw.fit = match fit {
            Fit::Polynomial => sys::DP_FIT_POLYNOMIAL,
            Fit::Spline => sys::DP_FIT_SPLINE,
        };
        self
    }

    /// Polynomial degree, 1..30 and below the number of poses.
    pub fn degree(mut self, degree: i32) -> RankDef {
        self.raw.degree = degree;
        self
    }

    /// Spline smoothing lambda (>= 0; 0 interpolates).
    pub fn smoothing(mut self, lambda: f64) -> RankDef {
        self.raw.smoothing = lambda;
        self
    }

    /// Derivative order ranked by: 1 or 2.
    pub fn derivative(mut self, order: i32) -> RankDef {
        self.raw.derivative = order;
        self
    }

    /// Spans below which `Coordinate::Auto` passes a coordinate over (m, rad).
    pub fn min_ranges(mut self, metres: f64, radians: f64) -> RankDef {
        self.raw.min_range_m = metres;
        self.raw.min_range_rad = radians;
        self
    }

    /// Poses whose confidence is below this (0..1) are neither fitted nor ranked, and
    /// object planning never takes them as key poses. Default 0.
    pub fn min_confidence(mut self, threshold: f64) -> RankDef {
        self.raw.min_confidence = threshold;
        self
    }

    /// Whether the fit is weighted by each pose's confidence (default true; no effect on
    /// a demonstration without confidences).
    pub fn weight_by_confidence(mut self, on: bool) -> RankDef {
        self.raw.weight_by_confidence = i32::from(on);
        self
    }

    /// Wall-clock limit of the ranking (s).
    pub fn time_limit_s(mut self, seconds: f64) -> RankDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// A flag polled every few thousand poses: setting it (from any thread) ends
    /// [`crate::Demo::rank`] with [`Status::Cancelled`]. (Object planning polls its own.)
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> RankDef {
        self.stop.set(flag);
        self
    }

    /// The C struct without the stop flag (dp_plan_object ignores a rank def's).
    pub(crate) fn raw(&self) -> &sys::dp_rank_def {
        &self.raw
    }

    /// The C struct with the stop flag, valid while self is.
    pub(crate) fn raw_with_stop(&self) -> sys::dp_rank_def {
        let mut raw = self.raw;
        (raw.should_stop, raw.user) = self.stop.raw();
        raw
    }
}

/// One ranked pose of a demonstration (`dp_keypose`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyPose {
    /// Index of the pose in the demonstration.
    pub index: usize,
    /// Its time (s).
    pub t: f64,
    /// The coordinate's value there (m or rad).
    pub value: f64,
    /// The fitted curve at t.
    pub fitted: f64,
    /// D_n: the fitted curve's derivative of the ranking's order at t.
    pub derivative: f64,
    /// The demonstration pose.
    pub pose: Pose,
}

/// The fitted curve sampled for plotting ([`Ranking::curve`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Sample times (s), evenly spaced over the demonstration.
    pub t: Vec<f64>,
    /// The fitted coordinate.
    pub value: Vec<f64>,
    /// Its derivative of the ranking's order.
    pub derivative: Vec<f64>,
}

handle!(
    /// A ranking (`dp_ranking`): every pose of a demonstration, best (largest |D_n|)
    /// first, and the fitted curve. Immutable: share it across threads.
    Ranking,
    sys::dp_ranking,
    sys::dp_ranking_destroy
);

// SAFETY: a dp_ranking is immutable and documented as shareable across threads.
unsafe impl Send for Ranking {}
unsafe impl Sync for Ranking {}

impl Ranking {
    /// Number of ranked poses (the demonstration's size).
    pub fn len(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_ranking_count(self.raw()) }
    }

    /// True for a ranking of no pose (never, for a ranking the library made).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The coordinate that was fitted (`Auto` resolved).
    pub fn coordinate(&self) -> Coordinate {
        // SAFETY: a live handle.
        let code = unsafe { sys::dp_ranking_coordinate(self.raw()) };
        Coordinate::from_code(code).unwrap_or(Coordinate::Auto)
    }

    /// The derivative order ranked by (1 or 2).
    pub fn derivative_order(&self) -> i32 {
        // SAFETY: a live handle.
        unsafe { sys::dp_ranking_derivative_order(self.raw()) }
    }

    /// RMS residual of the fit at the demonstration poses (m or rad).
    pub fn fit_rms(&self) -> f64 {
        // SAFETY: a live handle.
        unsafe { sys::dp_ranking_fit_rms(self.raw()) }
    }

    /// Every pose, best first (descending |D_n|, ties by the earlier index).
    pub fn keyposes(&self) -> Result<Vec<KeyPose>> {
        // SAFETY: a plain C struct of numbers; zero is a valid value.
        let zero: sys::dp_keypose = unsafe { std::mem::zeroed() };
        let raw = read_items(zero, |buf, cap, n| unsafe {
            sys::dp_ranking_keyposes(self.raw(), buf, cap, n)
        })?;
        Ok(raw
            .iter()
            .map(|k| KeyPose {
                index: k.index as usize,
                t: k.t,
                value: k.value,
                fitted: k.fitted,
                derivative: k.derivative,
                pose: k.pose,
            })
            .collect())
    }

    /// The first `n` key poses (fewer if the demonstration is shorter).
    pub fn top(&self, n: usize) -> Result<Vec<KeyPose>> {
        let mut all = self.keyposes()?;
        all.truncate(n);
        Ok(all)
    }

    /// The fitted curve at `samples` (>= 2) evenly spaced times.
    pub fn curve(&self, samples: usize) -> Result<Curve> {
        if !(2..=10_000_000).contains(&samples) {
            // The library's own range error, before anything is allocated.
            let null = std::ptr::null_mut();
            // SAFETY: NULL outputs are allowed.
            check(unsafe { sys::dp_ranking_curve(self.raw(), samples, null, null, null) })?;
        }
        let mut c = Curve {
            t: vec![0.0; samples],
            value: vec![0.0; samples],
            derivative: vec![0.0; samples],
        };
        // SAFETY: each array holds `samples` doubles (checked by the library: >= 2).
        check(unsafe {
            sys::dp_ranking_curve(
                self.raw(),
                samples,
                c.t.as_mut_ptr(),
                c.value.as_mut_ptr(),
                c.derivative.as_mut_ptr(),
            )
        })?;
        Ok(c)
    }
}
