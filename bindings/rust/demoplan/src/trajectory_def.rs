//! Options of robot motion: timing a joint path (`dp_timing_def`) and planning the
//! robot along an object path (`dp_robot_plan_def`).

use demoplan_sys as sys;

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use crate::ffi::{def_traits, init_def, opt_slice_ptr};
use crate::poses::Pose;
use crate::stop::StopFlag;

/// Options of [`crate::Robot::time_parameterize`], from `dp_timing_def_init`.
#[derive(Clone)]
pub struct TimingDef {
    raw: sys::dp_timing_def,
    max_velocity: Option<Vec<f64>>,
    max_acceleration: Option<Vec<f64>>,
}

def_traits!(TimingDef);

impl TimingDef {
    /// The defaults: the robot's limits, blends of 0.01, 100 Hz, no scaling.
    pub fn new() -> TimingDef {
        let raw = init_def(sys::dp_timing_def_init);
        TimingDef {
            raw,
            max_velocity: None,
            max_acceleration: None,
        }
    }

    /// Per-joint velocity limits (dof values, > 0).
    pub fn max_velocity(mut self, v: &[f64]) -> TimingDef {
        self.max_velocity = Some(v.to_vec());
        self
    }

    /// Per-joint acceleration limits (dof values, > 0); needed unless the robot's
    /// joint-limits file gives them.
    pub fn max_acceleration(mut self, a: &[f64]) -> TimingDef {
        self.max_acceleration = Some(a.to_vec());
        self
    }

    /// Corner blend tolerance (rad or m); 0 stops at every corner.
    pub fn path_tolerance(mut self, tolerance: f64) -> TimingDef {
        self.raw.path_tolerance = tolerance;
        self
    }

    /// Sampling rate (Hz).
    pub fn rate_hz(mut self, hz: f64) -> TimingDef {
        self.raw.rate_hz = hz;
        self
    }

    /// Velocity and acceleration scaling factors, (0, 1].
    pub fn scaling(mut self, velocity: f64, acceleration: f64) -> TimingDef {
        self.raw.velocity_scaling = velocity;
        self.raw.acceleration_scaling = acceleration;
        self
    }

    /// Wall-clock limit (s).
    pub fn time_limit_s(mut self, seconds: f64) -> TimingDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// The C struct pointing at this def's arrays (valid while self is).
    pub(crate) fn raw(&self) -> sys::dp_timing_def {
        let mut raw = self.raw;
        raw.max_velocity = opt_slice_ptr(&self.max_velocity);
        raw.max_acceleration = opt_slice_ptr(&self.max_acceleration);
        raw
    }

    /// The arrays given, to check their lengths against the robot's dof.
    pub(crate) fn arrays(&self) -> [(&'static str, &Option<Vec<f64>>); 2] {
        [
            ("max_velocity", &self.max_velocity),
            ("max_acceleration", &self.max_acceleration),
        ]
    }
}

/// Options of [`crate::plan_robot`], from `dp_robot_plan_def_init`'s defaults.
#[derive(Clone)]
pub struct RobotPlanDef {
    raw: sys::dp_robot_plan_def,
    seed: Option<Vec<f64>>,
    max_velocity: Option<Vec<f64>>,
    max_acceleration: Option<Vec<f64>>,
    stop: StopFlag,
}

def_traits!(RobotPlanDef);

impl RobotPlanDef {
    /// The defaults: base and grasp at identity, 10 s, 100 Hz, all checks on.
    pub fn new() -> RobotPlanDef {
        let raw = init_def(sys::dp_robot_plan_def_init);
        RobotPlanDef {
            raw,
            seed: None,
            max_velocity: None,
            max_acceleration: None,
            stop: StopFlag::default(),
        }
    }

    /// world_T_base: the chain's base link in the scene frame.
    pub fn world_t_base(mut self, pose: Pose) -> RobotPlanDef {
        self.raw.world_T_base = pose;
        self
    }

    /// The grasp object_T_tool, fixed for the whole motion.
    pub fn object_t_tool(mut self, pose: Pose) -> RobotPlanDef {
        self.raw.object_T_tool = pose;
        self
    }

    /// Start configuration near which the first IK solution is taken (dof values).
    pub fn seed(mut self, q: &[f64]) -> RobotPlanDef {
        self.seed = Some(q.to_vec());
        self
    }

    /// Per-joint velocity limits (dof values).
    pub fn max_velocity(mut self, v: &[f64]) -> RobotPlanDef {
        self.max_velocity = Some(v.to_vec());
        self
    }

    /// Per-joint acceleration limits (dof values).
    pub fn max_acceleration(mut self, a: &[f64]) -> RobotPlanDef {
        self.max_acceleration = Some(a.to_vec());
        self
    }

    /// Acceleration limit of joints that have none (rad/s^2 or m/s^2).
    pub fn default_max_acceleration(mut self, a: f64) -> RobotPlanDef {
        self.raw.default_max_acceleration = a;
        self
    }

    /// Densification of the object path (m, rad).
    pub fn max_steps(mut self, translation: f64, rotation: f64) -> RobotPlanDef {
        self.raw.max_translation_step = translation;
        self.raw.max_rotation_step = rotation;
        self
    }

    /// A larger joint change between neighbouring samples is a break.
    pub fn max_joint_step(mut self, step: f64) -> RobotPlanDef {
        self.raw.max_joint_step = step;
        self
    }

    /// Largest joint change between collision checks.
    pub fn check_resolution(mut self, step: f64) -> RobotPlanDef {
        self.raw.check_resolution = step;
        self
    }

    /// Blend tolerance of the timing.
    pub fn path_tolerance(mut self, tolerance: f64) -> RobotPlanDef {
        self.raw.path_tolerance = tolerance;
        self
    }

    /// Sampling rate of the trajectory (Hz).
    pub fn rate_hz(mut self, hz: f64) -> RobotPlanDef {
        self.raw.rate_hz = hz;
        self
    }

    /// Wall-clock limit of the whole call (s).
    pub fn time_limit_s(mut self, seconds: f64) -> RobotPlanDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// Seed of the IK restarts and the joint-space planner.
    pub fn random_seed(mut self, seed: u64) -> RobotPlanDef {
        self.raw.random_seed = seed;
        self
    }

    /// Check self-collision (default true).
    pub fn self_collision(mut self, on: bool) -> RobotPlanDef {
        self.raw.self_collision = on as i32;
        self
    }

    /// Check the held object against the obstacles (default true).
    pub fn check_held_object(mut self, on: bool) -> RobotPlanDef {
        self.raw.check_held_object = on as i32;
        self
    }

    /// A flag polled at least every millisecond: setting it (from any thread) ends the
    /// call with [`crate::RobotPlanOutcome::Cancelled`].
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> RobotPlanDef {
        self.stop.set(flag);
        self
    }

    /// Velocity and acceleration scaling factors, (0, 1].
    pub fn scaling(mut self, velocity: f64, acceleration: f64) -> RobotPlanDef {
        self.raw.velocity_scaling = velocity;
        self.raw.acceleration_scaling = acceleration;
        self
    }

    /// The C struct pointing at this def's arrays (valid while self is).
    pub(crate) fn raw(&self) -> sys::dp_robot_plan_def {
        let mut raw = self.raw;
        raw.seed = opt_slice_ptr(&self.seed);
        raw.max_velocity = opt_slice_ptr(&self.max_velocity);
        raw.max_acceleration = opt_slice_ptr(&self.max_acceleration);
        (raw.should_stop, raw.user) = self.stop.raw();
        raw
    }

    /// The arrays given, to check their lengths against the robot's dof.
    pub(crate) fn arrays(&self) -> [(&'static str, &Option<Vec<f64>>); 3] {
        [
            ("seed", &self.seed),
            ("max_velocity", &self.max_velocity),
            ("max_acceleration", &self.max_acceleration),
        ]
    }
}
