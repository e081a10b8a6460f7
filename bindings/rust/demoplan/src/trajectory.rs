//! Timed joint trajectories: timing a joint path, and the robot's motion carrying the
//! scene's object along an object path.

use std::path::Path;

use demoplan_sys as sys;

use crate::error::{check, invalid, Result};
use crate::ffi::{c_path, handle, out_handle, poses_ptr, read_items, rows, string_from};
use crate::poses::Pose;
use crate::robot::Robot;
use crate::scene::Scene;
use crate::trajectory_def::{RobotPlanDef, TimingDef};

/// Outcome of [`plan_robot`] (`DP_ROBOT_PLAN_*`): results, not errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotPlanOutcome {
    /// The trajectory is timed and checked.
    Solved,
    /// Some path poses have no collision-free IK solution.
    NoIk,
    /// A break could not be bridged in joint space.
    PlanningFailed,
    /// The time limit ran out.
    Timeout,
    /// should_stop asked to stop.
    Cancelled,
    /// The timed trajectory could not be made collision-free.
    InCollision,
}

impl RobotPlanOutcome {
    fn from_code(code: i32) -> RobotPlanOutcome {
        match code {
            sys::DP_ROBOT_PLAN_SOLVED => RobotPlanOutcome::Solved,
            sys::DP_ROBOT_PLAN_NO_IK => RobotPlanOutcome::NoIk,
            sys::DP_ROBOT_PLAN_TIMEOUT => RobotPlanOutcome::Timeout,
            sys::DP_ROBOT_PLAN_CANCELLED => RobotPlanOutcome::Cancelled,
            sys::DP_ROBOT_PLAN_IN_COLLISION => RobotPlanOutcome::InCollision,
            _ => RobotPlanOutcome::PlanningFailed,
        }
    }
}

/// What [`plan_robot`] did (`dp_robot_plan_report`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanReport {
    /// The outcome.
    pub outcome: RobotPlanOutcome,
    /// Path samples after densification.
    pub samples: u64,
    /// Samples reached by following the path.
    pub followed: u64,
    /// Gaps handed to joint-space planning.
    pub breaks: u64,
    /// Samples without a collision-free IK solution.
    pub ik_failures: u64,
    /// Path tolerance the timing finally used.
    pub blend_tolerance: f64,
    /// The timing's final uniform stretch (>= 1).
    pub time_scaling: f64,
    /// Wall time of the call (s).
    pub seconds: f64,
}

handle!(
    /// A timed joint trajectory (`dp_trajectory`). Immutable; shareable.
    Trajectory,
    sys::dp_trajectory,
    sys::dp_trajectory_destroy
);

// SAFETY: a dp_trajectory is immutable and documented as shareable across threads.
unsafe impl Send for Trajectory {}
unsafe impl Sync for Trajectory {}

/// The C API reads dof values from each array a def gives: check that they have them.
fn check_lengths(robot: &Robot, arrays: &[(&str, &Option<Vec<f64>>)]) -> Result<()> {
    let dof = robot.dof();
    for (name, a) in arrays {
        if let Some(a) = a {
            if a.len() != dof {
                return Err(invalid(format!(
                    "{} has {} values; the chain has {} joints",
                    name,
                    a.len(),
                    dof
                )));
            }
        }
    }
    Ok(())
}

/// The robot's motion carrying the scene's object along `object_poses` (world_T_object,
/// e.g. [`crate::PlannedPath::poses`]). An unsolved outcome is `Ok`: ask
/// [`Trajectory::outcome`] and [`Trajectory::message`].
pub fn plan_robot(
    robot: &Robot,
    scene: &Scene,
    object_poses: &[Pose],
    def: &RobotPlanDef,
) -> Result<Trajectory> {
    check_lengths(robot, &def.arrays())?;
    let raw = def.raw();
    // SAFETY: live handles; n*7 doubles; raw's arrays have dof values (checked above)
    // and live in `def` during the call.
    out_handle(|out| unsafe {
        sys::dp_plan_robot(
            robot.raw(),
            scene.raw(),
            poses_ptr(object_poses),
            object_poses.len(),
            &raw,
            out,
        )
    })
    .map(Trajectory::from_raw)
}

impl Robot {
    /// Times a joint path through waypoints (rows of dof values, within the limits),
    /// rest to rest, as fast as the scaled limits allow.
    pub fn time_parameterize(&self, waypoints: &[Vec<f64>], def: &TimingDef) -> Result<Trajectory> {
        check_lengths(self, &def.arrays())?;
        let dof = self.dof();
        if let Some(i) = waypoints.iter().position(|w| w.len() != dof) {
            return Err(invalid(format!(
                "waypoint {} has {} values; the chain has {} joints",
                i,
                waypoints[i].len(),
                dof
            )));
        }
        let flat: Vec<f64> = waypoints.concat();
        let raw = def.raw();
        // SAFETY: n*dof doubles; raw's arrays have dof values (checked above).
        out_handle(|out| unsafe {
            sys::dp_robot_time_parameterize(self.raw(), flat.as_ptr(), waypoints.len(), &raw, out)
        })
        .map(Trajectory::from_raw)
    }
}

type Copier =
    unsafe extern "C" fn(*const sys::dp_trajectory, *mut f64, usize, *mut usize) -> sys::dp_status;

impl Trajectory {
    /// Number of points (0 for an unsolved plan).
    pub fn len(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_trajectory_count(self.raw()) }
    }

    /// True without points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Joints per point.
    pub fn dof(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_trajectory_dof(self.raw()) }
    }

    /// Duration (s).
    pub fn duration(&self) -> f64 {
        // SAFETY: a live handle.
        unsafe { sys::dp_trajectory_duration(self.raw()) }
    }

    /// The chain's joint names, in order.
    pub fn joint_names(&self) -> Vec<String> {
        // SAFETY: i < dof; copied.
        (0..self.dof())
            .filter_map(|i| string_from(unsafe { sys::dp_trajectory_joint_name(self.raw(), i) }))
            .collect()
    }

    /// The point times (s).
    pub fn times(&self) -> Result<Vec<f64>> {
        // SAFETY: the buffer holds `cap` doubles.
        read_items(0.0, |b, cap, n| unsafe {
            sys::dp_trajectory_times(self.raw(), b, cap, n)
        })
    }

    /// Positions: one row of dof values per point (rad or m).
    pub fn positions(&self) -> Result<Vec<Vec<f64>>> {
        self.rows_of(sys::dp_trajectory_positions)
    }

    /// Velocities: one row per point.
    pub fn velocities(&self) -> Result<Vec<Vec<f64>>> {
        self.rows_of(sys::dp_trajectory_velocities)
    }

    /// Accelerations: one row per point.
    pub fn accelerations(&self) -> Result<Vec<Vec<f64>>> {
        self.rows_of(sys::dp_trajectory_accelerations)
    }

    fn rows_of(&self, copy: Copier) -> Result<Vec<Vec<f64>>> {
        let dof = self.dof();
        let mut count = 0usize;
        // SAFETY: a NULL buffer asks for the count (in points).
        check(unsafe { copy(self.raw(), std::ptr::null_mut(), 0, &mut count) })?;
        let mut flat = vec![0.0; count * dof];
        // SAFETY: the buffer holds count points of dof doubles.
        check(unsafe { copy(self.raw(), flat.as_mut_ptr(), count, &mut count) })?;
        Ok(rows(&flat, dof))
    }

    /// The report of [`plan_robot`] (Solved with zero counts for a timed joint path).
    pub fn report(&self) -> Result<PlanReport> {
        // SAFETY: a plain C struct of numbers, written by the call.
        let mut r: sys::dp_robot_plan_report = unsafe { std::mem::zeroed() };
        check(unsafe { sys::dp_trajectory_plan_report(self.raw(), &mut r) })?;
        Ok(PlanReport {
            outcome: RobotPlanOutcome::from_code(r.outcome),
            samples: r.samples,
            followed: r.followed,
            breaks: r.breaks,
            ik_failures: r.ik_failures,
            blend_tolerance: r.blend_tolerance,
            time_scaling: r.time_scaling,
            seconds: r.seconds,
        })
    }

    /// The outcome (from [`Trajectory::report`]).
    pub fn outcome(&self) -> RobotPlanOutcome {
        self.report()
            .map_or(RobotPlanOutcome::PlanningFailed, |r| r.outcome)
    }

    /// True when solved.
    pub fn solved(&self) -> bool {
        self.outcome() == RobotPlanOutcome::Solved
    }

    /// A sentence on the outcome ("" if none).
    pub fn message(&self) -> String {
        // SAFETY: a live handle; copied.
        string_from(unsafe { sys::dp_trajectory_message(self.raw()) }).unwrap_or_default()
    }

    /// Writes JSON for a controller ("demoplan.trajectory", shaped like ROS
    /// trajectory_msgs/JointTrajectory).
    pub fn write_json(&self, path: impl AsRef<Path>) -> Result<()> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        check(unsafe { sys::dp_trajectory_write_json(self.raw(), p.as_ptr()) })
    }

    /// Writes CSV: time_from_start, then positions, velocities, accelerations per joint.
    pub fn write_csv(&self, path: impl AsRef<Path>) -> Result<()> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        check(unsafe { sys::dp_trajectory_write_csv(self.raw(), p.as_ptr()) })
    }
}
