//! Robots: URDF models, a serial chain, FK, IK and collision checks.

use std::path::Path;
use std::ptr;

use demoplan_sys as sys;

use crate::error::{check, invalid, Result};
use crate::ffi::{c_path, c_string, def_traits, handle, init_def, out_handle, string_from};
use crate::poses::Pose;
use crate::robot_def::RobotDef;
use crate::scene::Scene;

/// A joint's kind (`DP_JOINT_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointType {
    /// Fixed.
    Fixed,
    /// Revolute, with limits.
    Revolute,
    /// Continuous (revolute without limits).
    Continuous,
    /// Prismatic.
    Prismatic,
    /// Floating (never on a chain).
    Floating,
    /// Planar (never on a chain).
    Planar,
}

impl JointType {
    fn from_code(code: i32) -> JointType {
        match code {
            sys::DP_JOINT_REVOLUTE => JointType::Revolute,
            sys::DP_JOINT_CONTINUOUS => JointType::Continuous,
            sys::DP_JOINT_PRISMATIC => JointType::Prismatic,
            sys::DP_JOINT_FLOATING => JointType::Floating,
            sys::DP_JOINT_PLANAR => JointType::Planar,
            _ => JointType::Fixed,
        }
    }
}

/// A joint of the model (`dp_joint_info`).
#[derive(Debug, Clone, PartialEq)]
pub struct JointInfo {
    /// Its name.
    pub name: String,
    /// Parent link.
    pub parent_link: String,
    /// Child link.
    pub child_link: String,
    /// Its kind.
    pub joint_type: JointType,
    /// (lower, upper) in rad or m, for revolute and prismatic joints.
    pub limits: Option<(f64, f64)>,
    /// rad/s or m/s; 0 when the URDF gives none.
    pub max_velocity: f64,
    /// N m or N; 0 when the URDF gives none.
    pub max_effort: f64,
    /// (leading joint, multiplier, offset) of a mimic joint.
    pub mimic: Option<(String, f64, f64)>,
}

/// Options of [`Robot::ik`] (`dp_ik_def`), from `dp_ik_def_init`'s defaults.
#[derive(Clone)]
pub struct IkDef {
    raw: sys::dp_ik_def,
}

def_traits!(IkDef);

impl IkDef {
    /// The defaults: 1e-5 m and rad, 60 iterations, 200 attempts, seed 0.
    pub fn new() -> IkDef {
        let raw = init_def(sys::dp_ik_def_init);
        IkDef { raw }
    }

    /// Position (m) and orientation (rad) tolerances.
    pub fn tolerances(mut self, position: f64, orientation: f64) -> IkDef {
        self.raw.position_tolerance = position;
        self.raw.orientation_tolerance = orientation;
        self
    }

    /// Levenberg-Marquardt iterations per attempt.
    pub fn max_iterations(mut self, n: i32) -> IkDef {
        self.raw.max_iterations = n;
        self
    }

    /// Attempts: the seed first, then random restarts.
    pub fn max_attempts(mut self, n: i32) -> IkDef {
        self.raw.max_attempts = n;
        self
    }

    /// Seed of the restarts.
    pub fn random_seed(mut self, seed: u64) -> IkDef {
        self.raw.random_seed = seed;
        self
    }

    /// Wall-clock limit (s).
    pub fn time_limit_s(mut self, seconds: f64) -> IkDef {
        self.raw.time_limit_s = seconds;
        self
    }
}

/// The answer of [`Robot::ik`]: the joints and how well they reach the pose.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// Joint values (dof); the closest configuration found when not solved.
    pub q: Vec<f64>,
    /// q reaches the pose within both tolerances.
    pub solved: bool,
    /// Attempts made.
    pub attempts: i32,
    /// Iterations over all attempts.
    pub iterations: i32,
    /// Position error of q (m).
    pub position_error: f64,
    /// Orientation error of q (rad).
    pub orientation_error: f64,
}

/// Where a configuration collides (`dp_robot_contact`); link indices name
/// [`Robot::link_names`], obstacle indices the scene's obstacles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RobotContact {
    /// In collision.
    pub colliding: bool,
    /// The colliding link.
    pub link: Option<usize>,
    /// Self-collision: the second link.
    pub other_link: Option<usize>,
    /// The scene obstacle hit.
    pub obstacle: Option<usize>,
}

handle!(
    /// A robot (`dp_robot`): a URDF model and optionally one chain with a tool frame.
    /// Immutable; share it across threads.
    Robot,
    sys::dp_robot,
    sys::dp_robot_destroy
);

// SAFETY: a dp_robot is immutable and documented as shareable across threads (its
// collision model is built once, internally synchronised).
unsafe impl Send for Robot {}
unsafe impl Sync for Robot {}

fn index(i: i32) -> Option<usize> {
    usize::try_from(i).ok()
}

impl Robot {
    /// Loads a URDF file.
    pub fn load_urdf(path: impl AsRef<Path>, def: &RobotDef) -> Result<Robot> {
        let p = c_path(path.as_ref())?;
        let raw = def.to_raw();
        // SAFETY: p and raw's strings live during the call.
        out_handle(|out| unsafe { sys::dp_robot_load_urdf(p.as_ptr(), &raw.raw, out) })
            .map(Robot::from_raw)
    }

    /// As [`Robot::load_urdf`] from URDF text; `base_dir` resolves relative mesh paths.
    pub fn from_urdf_string(xml: &str, base_dir: Option<&Path>, def: &RobotDef) -> Result<Robot> {
        let x = c_string("URDF text", xml)?;
        let dir = base_dir.map(c_path).transpose()?;
        let raw = def.to_raw();
        let d = dir.as_ref().map_or(ptr::null(), |d| d.as_ptr());
        // SAFETY: as above.
        out_handle(|out| unsafe { sys::dp_robot_from_urdf_string(x.as_ptr(), d, &raw.raw, out) })
            .map(Robot::from_raw)
    }

    /// The URDF's robot name.
    pub fn name(&self) -> String {
        // SAFETY: a live handle; copied.
        string_from(unsafe { sys::dp_robot_name(self.raw()) }).unwrap_or_default()
    }

    /// The model's links, in file order.
    pub fn link_names(&self) -> Vec<String> {
        // SAFETY: i < count; the strings are copied.
        let n = unsafe { sys::dp_robot_link_count(self.raw()) };
        (0..n)
            .filter_map(|i| string_from(unsafe { sys::dp_robot_link_name(self.raw(), i) }))
            .collect()
    }

    /// The model's joints (fixed ones included), in file order.
    pub fn joints(&self) -> Result<Vec<JointInfo>> {
        // SAFETY: a live handle.
        let n = unsafe { sys::dp_robot_joint_count(self.raw()) };
        (0..n).map(|i| self.joint(i)).collect()
    }

    fn joint(&self, i: usize) -> Result<JointInfo> {
        // SAFETY: a plain C struct written by the call; its strings are copied at once.
        let mut j: sys::dp_joint_info = unsafe { std::mem::zeroed() };
        check(unsafe { sys::dp_robot_joint_info(self.raw(), i, &mut j) })?;
        let text = |p| string_from(p).unwrap_or_default();
        Ok(JointInfo {
            name: text(j.name),
            parent_link: text(j.parent_link),
            child_link: text(j.child_link),
            joint_type: JointType::from_code(j.type_),
            limits: (j.has_position_limits != 0).then(|| (j.lower, j.upper)),
            max_velocity: j.max_velocity,
            max_effort: j.max_effort,
            mimic: string_from(j.mimic_joint).map(|m| (m, j.mimic_multiplier, j.mimic_offset)),
        })
    }

    /// Number of chain variables (the length of every joint vector); 0 without a chain.
    pub fn dof(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_robot_dof(self.raw()) }
    }

    /// The chain's joints, in order.
    pub fn chain_joints(&self) -> Result<Vec<JointInfo>> {
        (0..self.dof())
            .map(|k| {
                // SAFETY: k < dof.
                let j = unsafe { sys::dp_robot_chain_joint(self.raw(), k) };
                self.joint(
                    usize::try_from(j).map_err(|_| invalid("chain joint without a model joint"))?,
                )
            })
            .collect()
    }

    /// The chain's joint names, in order.
    pub fn chain_joint_names(&self) -> Result<Vec<String>> {
        Ok(self.chain_joints()?.into_iter().map(|j| j.name).collect())
    }

    /// The middle of every chain joint's range (0 for a joint without limits).
    pub fn middle(&self) -> Result<Vec<f64>> {
        Ok(self
            .chain_joints()?
            .iter()
            .map(|j| j.limits.map_or(0.0, |(lo, hi)| 0.5 * (lo + hi)))
            .collect())
    }

    /// The chain's (max_velocity, max_acceleration) as loaded; acceleration 0 where
    /// no joint-limits file gives one.
    pub fn chain_limits(&self) -> Result<(Vec<f64>, Vec<f64>)> {
        let n = self.dof();
        let (mut v, mut a) = (vec![0.0; n], vec![0.0; n]);
        // SAFETY: both arrays hold n = dof doubles.
        check(unsafe {
            sys::dp_robot_chain_limits(self.raw(), v.as_mut_ptr(), a.as_mut_ptr(), n)
        })?;
        Ok((v, a))
    }

    /// The joint-limits file's default (velocity, acceleration) scaling; 1 without one.
    pub fn default_scaling(&self) -> Result<(f64, f64)> {
        let (mut v, mut a) = (0.0, 0.0);
        // SAFETY: two doubles written.
        check(unsafe { sys::dp_robot_default_scaling(self.raw(), &mut v, &mut a) })?;
        Ok((v, a))
    }

    /// Forward kinematics: base_T_tool for the chain's joint values.
    pub fn fk(&self, q: &[f64]) -> Result<Pose> {
        let mut pose = [0.0; 7];
        // SAFETY: q has q.len() doubles (the library checks it is dof); pose has 7.
        check(unsafe { sys::dp_robot_fk(self.raw(), q.as_ptr(), q.len(), pose.as_mut_ptr()) })?;
        Ok(pose)
    }

    /// Inverse kinematics from `seed` (dof values within the limits). An unreachable
    /// pose is not an error: [`IkSolution::solved`] is false.
    pub fn ik(&self, pose: &Pose, seed: &[f64], def: &IkDef) -> Result<IkSolution> {
        let mut q = vec![0.0; seed.len()];
        // SAFETY: a plain C struct of numbers, written by the call.
        let mut r: sys::dp_ik_result = unsafe { std::mem::zeroed() };
        // SAFETY: seed and q hold n doubles (the library checks n = dof).
        check(unsafe {
            sys::dp_robot_ik(
                self.raw(),
                pose.as_ptr(),
                seed.as_ptr(),
                seed.len(),
                &def.raw,
                q.as_mut_ptr(),
                &mut r,
            )
        })?;
        Ok(IkSolution {
            q,
            solved: r.solved != 0,
            attempts: r.attempts,
            iterations: r.iterations,
            position_error: r.position_error,
            orientation_error: r.orientation_error,
        })
    }

    /// Checks configuration `q` for self-collision and, with a scene, against its
    /// obstacles with the base at `world_t_base` (None: identity).
    pub fn check(
        &self,
        q: &[f64],
        scene: Option<&Scene>,
        world_t_base: Option<&Pose>,
    ) -> Result<RobotContact> {
        let s = scene.map_or(ptr::null(), |s| s.raw() as *const _);
        let b = world_t_base.map_or(ptr::null(), |b| b.as_ptr());
        // SAFETY: a plain C struct written by the call; q has q.len() doubles.
        let mut c: sys::dp_robot_contact = unsafe { std::mem::zeroed() };
        check(unsafe { sys::dp_robot_check(self.raw(), s, b, q.as_ptr(), q.len(), &mut c) })?;
        Ok(RobotContact {
            colliding: c.colliding != 0,
            link: index(c.link),
            other_link: index(c.other_link),
            obstacle: index(c.obstacle),
        })
    }
}
