//! Options of a robot load (`dp_robot_def`): chain, tool, meshes, rest joints, limits.

use std::ffi::CString;
use std::os::raw::c_char;
use std::path::Path;

use demoplan_sys as sys;

use crate::error::Result;
use crate::ffi::{c_path, c_ptrs, c_string, def_traits, init_def, opt_ptr};
use crate::poses::Pose;

/// Options of [`crate::Robot::load_urdf`], from `dp_robot_def_init`'s defaults.
#[derive(Clone)]
pub struct RobotDef {
    raw: sys::dp_robot_def,
    base_link: Option<CString>,
    tip_link: Option<CString>,
    package_dirs: Vec<CString>,
    srdf_path: Option<CString>,
    rest_names: Vec<CString>,
    rest_values: Vec<f64>,
    joint_limits_path: Option<CString>,
}

def_traits!(RobotDef);

/// A RobotDef's C struct and the pointer arrays it points into, alive together.
pub(crate) struct RawRobotDef<'a> {
    pub(crate) raw: sys::dp_robot_def,
    _package_dirs: Vec<*const c_char>,
    _rest_names: Vec<*const c_char>,
    _def: &'a RobotDef,
}

impl RobotDef {
    /// The defaults: no chain (model information only), meshes required.
    pub fn new() -> RobotDef {
        let raw = init_def(sys::dp_robot_def_init);
        RobotDef {
            raw,
            base_link: None,
            tip_link: None,
            package_dirs: Vec::new(),
            srdf_path: None,
            rest_names: Vec::new(),
            rest_values: Vec::new(),
            joint_limits_path: None,
        }
    }

    /// The chain FK, IK and planning act on: base link to tip link.
    pub fn chain(mut self, base_link: &str, tip_link: &str) -> Result<RobotDef> {
        self.base_link = Some(c_string("base_link", base_link)?);
        self.tip_link = Some(c_string("tip_link", tip_link)?);
        Ok(self)
    }

    /// tip_T_tool: the tool frame on the tip link (default identity).
    pub fn tool_pose(mut self, pose: Pose) -> RobotDef {
        self.raw.tool_pose = pose;
        self
    }

    /// A folder searched for `package://<pkg>/...` mesh paths (call once per folder).
    pub fn package_dir(mut self, dir: impl AsRef<Path>) -> Result<RobotDef> {
        self.package_dirs.push(c_path(dir.as_ref())?);
        Ok(self)
    }

    /// false: a collision mesh that cannot be found is dropped (kinematics only).
    pub fn require_meshes(mut self, on: bool) -> RobotDef {
        self.raw.require_meshes = on as i32;
        self
    }

    /// SRDF file whose disable_collisions pairs are not checked.
    pub fn srdf(mut self, path: impl AsRef<Path>) -> Result<RobotDef> {
        self.srdf_path = Some(c_path(path.as_ref())?);
        Ok(self)
    }

    /// Random configurations that compute the self-collision pairs without SRDF.
    pub fn self_collision_samples(mut self, n: i32) -> RobotDef {
        self.raw.self_collision_samples = n;
        self
    }

    /// Where a joint off the chain stays (e.g. the other arm); call once per joint.
    pub fn rest_joint(mut self, name: &str, value: f64) -> Result<RobotDef> {
        self.rest_names.push(c_string("rest joint name", name)?);
        self.rest_values.push(value);
        Ok(self)
    }

    /// MoveIt's joint_limits.yaml: velocity and acceleration limits.
    pub fn joint_limits(mut self, path: impl AsRef<Path>) -> Result<RobotDef> {
        self.joint_limits_path = Some(c_path(path.as_ref())?);
        Ok(self)
    }

    /// true: build the collision model at load (under the load's time limit).
    pub fn collision_at_load(mut self, on: bool) -> RobotDef {
        self.raw.collision_at_load = on as i32;
        self
    }

    /// Wall-clock limit of the load (s).
    pub fn time_limit_s(mut self, seconds: f64) -> RobotDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// The C struct pointing at this def's strings, valid while the result lives.
    pub(crate) fn to_raw(&self) -> RawRobotDef<'_> {
        let mut raw = self.raw;
        let dirs = c_ptrs(&self.package_dirs);
        let names = c_ptrs(&self.rest_names);
        raw.base_link = opt_ptr(&self.base_link);
        raw.tip_link = opt_ptr(&self.tip_link);
        raw.srdf_path = opt_ptr(&self.srdf_path);
        raw.joint_limits_path = opt_ptr(&self.joint_limits_path);
        if !dirs.is_empty() {
            raw.package_dirs = dirs.as_ptr();
            raw.package_dir_count = dirs.len();
        }
        if !names.is_empty() {
            raw.rest_joint_names = names.as_ptr();
            raw.rest_joint_values = self.rest_values.as_ptr();
            raw.rest_joint_count = names.len();
        }
        RawRobotDef {
            raw,
            _package_dirs: dirs,
            _rest_names: names,
            _def: self,
        }
    }
}
