//! Demonstration-guided object planning (DD-RRT-Connect) and its result.

use std::ffi::CString;
use std::path::Path;
use std::ptr;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::demo::Demo;
use crate::error::{check, Result};
use crate::ffi::{
    c_path, c_string, def_traits, handle, init_def, opt_ptr, out_handle, read_items, string_from,
};
use crate::poses::Pose;
use crate::ranking::RankDef;
use crate::scene::Scene;
use crate::stop::StopFlag;

/// Options of [`plan_object`] (`dp_plan_def`), from `dp_plan_def_init`'s defaults.
#[derive(Clone)]
pub struct PlanDef {
    raw: sys::dp_plan_def,
    planner: Option<CString>,
    rank: Option<RankDef>,
    stop: StopFlag,
}

def_traits!(PlanDef);

impl PlanDef {
    /// The defaults: DDRRTConnect, seed 1, 30 s, post-processing on.
    pub fn new() -> PlanDef {
        let raw = init_def(sys::dp_plan_def_init);
        PlanDef {
            raw,
            planner: None,
            rank: None,
            stop: StopFlag::default(),
        }
    }

    /// Planner by name ([`planner_names`]; case, '-', '_' and spaces ignored).
    pub fn planner(mut self, name: &str) -> Result<PlanDef> {
        self.planner = Some(c_string("planner", name)?);
        Ok(self)
    }

    /// A tuning parameter by name ([`plan_params`] lists them with their ranges), checked
    /// against its range now (`dp_plan_def_set_param`).
    pub fn param(mut self, name: &str, value: f64) -> Result<PlanDef> {
        let n = c_string("name", name)?;
        // SAFETY: raw is a def filled by dp_plan_def_init; n lives during the call.
        check(unsafe { sys::dp_plan_def_set_param(&mut self.raw, n.as_ptr(), value) })?;
        Ok(self)
    }

    /// The value of a tuning parameter (`dp_plan_def_get_param`).
    pub fn get_param(&self, name: &str) -> Result<f64> {
        let n = c_string("name", name)?;
        let mut value = 0.0;
        // SAFETY: as in `param`; value is a valid out pointer.
        check(unsafe { sys::dp_plan_def_get_param(&self.raw, n.as_ptr(), &mut value) })?;
        Ok(value)
    }

    /// Seed of every random choice.
    pub fn seed(mut self, seed: u64) -> PlanDef {
        self.raw.seed = seed;
        self
    }

    /// Budget of the whole call (s).
    pub fn time_limit(mut self, seconds: f64) -> PlanDef {
        self.raw.time_limit = seconds;
        self
    }

    /// Budget of one segment attempt (s).
    pub fn segment_time(mut self, seconds: f64) -> PlanDef {
        self.raw.segment_time = seconds;
        self
    }

    /// Budget of the first, unguided try (s).
    pub fn first_try_time(mut self, seconds: f64) -> PlanDef {
        self.raw.first_try_time = seconds;
        self
    }

    /// Budget of an attempt on a segment that still has a candidate (s, >= 0).
    pub fn split_try_time(mut self, seconds: f64) -> PlanDef {
        self.raw.split_try_time = seconds;
        self
    }

    /// > 0: budgets count collision checks at this rate, so a seed gives the same path
    /// bit for bit on any machine.
    pub fn checks_per_second(mut self, rate: f64) -> PlanDef {
        self.raw.checks_per_second = rate;
        self
    }

    /// > 0: the call ends (timeout) after this many collision checks.
    pub fn max_checks(mut self, checks: u64) -> PlanDef {
        self.raw.max_checks = checks;
        self
    }

    /// Candidate key poses taken from the ranking (0: no limit).
    pub fn max_candidates(mut self, n: u32) -> PlanDef {
        self.raw.max_candidates = n;
        self
    }

    /// Certified edge resolution (m): no point of the part moves more between checks.
    pub fn resolution(mut self, metres: f64) -> PlanDef {
        self.raw.resolution = metres;
        self
    }

    /// Distance (m) that post-processed edges keep from the obstacles.
    pub fn clearance_margin(mut self, metres: f64) -> PlanDef {
        self.raw.clearance_margin = metres;
        self
    }

    /// Shortcut and smooth the path (default true).
    pub fn postprocess(mut self, on: bool) -> PlanDef {
        self.raw.postprocess = on as i32;
        self
    }

    /// demoplan's local moves before a sampling planner (default true).
    pub fn local_moves(mut self, on: bool) -> PlanDef {
        self.raw.local_moves = on as i32;
        self
    }

    /// The ranking of the demonstration (default: the spline ranking).
    pub fn rank(mut self, def: RankDef) -> PlanDef {
        self.rank = Some(def);
        self
    }

    /// A flag polled at least every millisecond: setting it (from any thread) ends the
    /// call with [`PlanStatus::Cancelled`].
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> PlanDef {
        self.stop.set(flag);
        self
    }

    /// The C struct with its pointers at this def's owned strings (valid while self is).
    pub(crate) fn raw(&self) -> sys::dp_plan_def {
        let mut raw = self.raw;
        if self.planner.is_some() {
            raw.planner = opt_ptr(&self.planner);
        }
        raw.rank = self
            .rank
            .as_ref()
            .map_or(ptr::null(), |r| r.raw() as *const _);
        (raw.should_stop, raw.user) = self.stop.raw();
        raw
    }
}

/// Planning outcome (`DP_PLAN_*`): results, not errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanStatus {
    /// A certified collision-free path.
    Solved,
    /// The time limit (or max_checks) ran out.
    Timeout,
    /// Every candidate used, the last attempts failed too.
    Infeasible,
    /// should_stop asked to stop.
    Cancelled,
}

/// One segment between consecutive waypoints (`dp_path_segment`).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// A demonstration index, or a `DP_WAYPOINT_*` value (-1 start, -2 goal, ...).
    pub from: i64,
    /// Idem.
    pub to: i64,
    /// The planner that joined them ("straight edge" when the direct edge was free).
    pub planner: String,
    /// Seconds over all its attempts.
    pub time_s: f64,
    /// Attempts made.
    pub attempts: i32,
    /// Whether it was joined.
    pub solved: bool,
}

/// How safe a path is (`dp_path_certificate`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Certificate {
    /// No point of the part moved more than this (m) between checked poses.
    pub resolution: f64,
    /// The part's radius about its origin (m).
    pub part_radius: f64,
    /// Smallest distance to the obstacles over the sampled path (m; NaN without a path).
    pub min_clearance: f64,
    /// Sampling step of that distance (m).
    pub clearance_step: f64,
    /// Clearance kept by the post-processed edges (m).
    pub clearance_margin: f64,
}

handle!(
    /// A planned object path and its report (`dp_path`). Immutable; shareable.
    PlannedPath,
    sys::dp_path,
    sys::dp_path_destroy
);

// SAFETY: a dp_path is immutable and documented as shareable across threads.
unsafe impl Send for PlannedPath {}
unsafe impl Sync for PlannedPath {}

/// Plans the scene's object from start to goal, guided by `demo` (poses in the scene
/// frame; None plans without key poses). An unsolved outcome is `Ok`: ask
/// [`PlannedPath::status`].
pub fn plan_object(scene: &Scene, demo: Option<&Demo>, def: &PlanDef) -> Result<PlannedPath> {
    let raw = def.raw();
    let d = demo.map_or(ptr::null(), |d| d.raw() as *const _);
    // SAFETY: live handles; raw's strings and rank def live in `def` during the call.
    out_handle(|out| unsafe { sys::dp_plan_object(scene.raw(), d, &raw, out) })
        .map(PlannedPath::from_raw)
}

/// One tuning parameter of [`PlanDef::param`] (`dp_param_info`).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanParam {
    /// The name [`PlanDef::param`] takes (a field of `dp_plan_def`).
    pub name: String,
    /// Unit and meaning, one line.
    pub description: String,
    /// Smallest value accepted (see `min_exclusive`).
    pub min_value: f64,
    /// Largest value accepted; `f64::MAX`: any finite value.
    pub max_value: f64,
    /// `min_value` itself is refused.
    pub min_exclusive: bool,
    /// Whole numbers only.
    pub integer: bool,
    /// What `dp_plan_def_init` sets.
    pub default_value: f64,
}

/// The tuning parameters with their ranges and defaults.
pub fn plan_params() -> Vec<PlanParam> {
    // SAFETY: i < count; the strings are static.
    let n = unsafe { sys::dp_plan_param_count() };
    (0..n)
        .filter_map(|i| {
            let mut info: sys::dp_param_info = unsafe { std::mem::zeroed() };
            check(unsafe { sys::dp_plan_param_info(i, &mut info) }).ok()?;
            Some(PlanParam {
                name: string_from(info.name)?,
                description: string_from(info.description)?,
                min_value: info.min_value,
                max_value: info.max_value,
                min_exclusive: info.min_exclusive != 0,
                integer: info.integer != 0,
                default_value: info.default_value,
            })
        })
        .collect()
}

/// The planners selectable by name: DDRRTConnect first, then OMPL's.
pub fn planner_names() -> Vec<String> {
    // SAFETY: static strings for i < count.
    let n = unsafe { sys::dp_planner_count() };
    (0..n)
        .filter_map(|i| string_from(unsafe { sys::dp_planner_name(i) }))
        .collect()
}

impl PlannedPath {
    /// Reads a path file written by [`PlannedPath::write_json`].
    pub fn load_json(path: impl AsRef<Path>) -> Result<PlannedPath> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        out_handle(|out| unsafe { sys::dp_path_load_json(p.as_ptr(), out) })
            .map(PlannedPath::from_raw)
    }

    /// The outcome.
    pub fn status(&self) -> PlanStatus {
        // SAFETY: a live handle.
        match unsafe { sys::dp_path_status(self.raw()) } {
            sys::DP_PLAN_SOLVED => PlanStatus::Solved,
            sys::DP_PLAN_TIMEOUT => PlanStatus::Timeout,
            sys::DP_PLAN_CANCELLED => PlanStatus::Cancelled,
            _ => PlanStatus::Infeasible,
        }
    }

    /// True when solved.
    pub fn solved(&self) -> bool {
        self.status() == PlanStatus::Solved
    }

    /// What happened, in a sentence.
    pub fn message(&self) -> String {
        // SAFETY: a live handle; the string is copied.
        string_from(unsafe { sys::dp_path_message(self.raw()) }).unwrap_or_default()
    }

    /// The path, start to goal (empty unless solved).
    pub fn poses(&self) -> Result<Vec<Pose>> {
        // SAFETY: the buffer holds `cap` poses of 7 doubles.
        read_items([0.0; 7], |b, cap, n| unsafe {
            sys::dp_path_poses(self.raw(), b as *mut f64, cap, n)
        })
    }

    /// The path as planned, before post-processing.
    pub fn raw_poses(&self) -> Result<Vec<Pose>> {
        // SAFETY: as above.
        read_items([0.0; 7], |b, cap, n| unsafe {
            sys::dp_path_raw_poses(self.raw(), b as *mut f64, cap, n)
        })
    }

    /// Demonstration indices of the key poses the path visits, in visiting order.
    pub fn used_keyposes(&self) -> Result<Vec<u64>> {
        // SAFETY: the buffer holds `cap` u64.
        read_items(0u64, |b, cap, n| unsafe {
            sys::dp_path_used_keyposes(self.raw(), b, cap, n)
        })
    }

    /// Demonstration indices of the candidates offered to the planner, in rank order.
    pub fn candidates(&self) -> Result<Vec<u64>> {
        // SAFETY: as above.
        read_items(0u64, |b, cap, n| unsafe {
            sys::dp_path_candidates(self.raw(), b, cap, n)
        })
    }

    /// The segments of the final waypoint sequence.
    pub fn segments(&self) -> Result<Vec<Segment>> {
        // SAFETY: a plain C struct; a NULL planner pointer is read as "".
        let zero: sys::dp_path_segment = unsafe { std::mem::zeroed() };
        let raw = read_items(zero, |b, cap, n| unsafe {
            sys::dp_path_segments(self.raw(), b, cap, n)
        })?;
        Ok(raw
            .iter()
            .map(|s| Segment {
                from: s.from,
                to: s.to,
                planner: string_from(s.planner).unwrap_or_default(),
                time_s: s.time_s,
                attempts: s.attempts,
                solved: s.solved != 0,
            })
            .collect())
    }

    /// The path's certificate.
    pub fn certificate(&self) -> Result<Certificate> {
        // SAFETY: a plain C struct of numbers, written by the call.
        let mut c: sys::dp_path_certificate = unsafe { std::mem::zeroed() };
        check(unsafe { sys::dp_path_get_certificate(self.raw(), &mut c) })?;
        Ok(Certificate {
            resolution: c.resolution,
            part_radius: c.part_radius,
            min_clearance: c.min_clearance,
            clearance_step: c.clearance_step,
            clearance_margin: c.clearance_margin,
        })
    }

    /// Collision checks made.
    pub fn validity_checks(&self) -> u64 {
        // SAFETY: a live handle.
        unsafe { sys::dp_path_validity_checks(self.raw()) }
    }

    /// Total planning time (s).
    pub fn total_time(&self) -> f64 {
        // SAFETY: a live handle.
        unsafe { sys::dp_path_total_time(self.raw()) }
    }

    /// The seed used.
    pub fn seed(&self) -> u64 {
        // SAFETY: a live handle.
        unsafe { sys::dp_path_seed(self.raw()) }
    }

    /// Canonical name of the planner used.
    pub fn planner(&self) -> String {
        // SAFETY: a live handle; the string is copied.
        string_from(unsafe { sys::dp_path_planner(self.raw()) }).unwrap_or_default()
    }

    /// Writes the path and its report as JSON ("demoplan.path").
    pub fn write_json(&self, path: impl AsRef<Path>) -> Result<()> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        check(unsafe { sys::dp_path_write_json(self.raw(), p.as_ptr()) })
    }
}
