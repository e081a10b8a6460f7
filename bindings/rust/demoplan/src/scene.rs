//! Scenes: obstacles, the moving object, start, goal, bounds and task constraints.
//! A [`SceneBuilder`] is edited on one thread; [`SceneBuilder::commit`] freezes it into
//! a [`Scene`], which is immutable and may be queried from many threads.

use std::fmt;
use std::path::Path;
use std::ptr;

use demoplan_sys as sys;

use crate::error::{check, Error, Result};
use crate::ffi::{c_path, c_string, handle, init_def, out_handle, string_from};
use crate::mesh::Mesh;
use crate::poses::Pose;

/// Axis bits of [`Constraints::bounded`] and [`Constraints::locked`] (`DP_AXIS_*`).
pub mod axis {
    /// Translation along x.
    pub const X: u32 = demoplan_sys::DP_AXIS_X as u32;
    /// Translation along y.
    pub const Y: u32 = demoplan_sys::DP_AXIS_Y as u32;
    /// Translation along z.
    pub const Z: u32 = demoplan_sys::DP_AXIS_Z as u32;
    /// Rotation: roll.
    pub const ROLL: u32 = demoplan_sys::DP_AXIS_ROLL as u32;
    /// Rotation: pitch.
    pub const PITCH: u32 = demoplan_sys::DP_AXIS_PITCH as u32;
    /// Rotation: yaw.
    pub const YAW: u32 = demoplan_sys::DP_AXIS_YAW as u32;
}

/// The frame that rotation ranges are measured in (`DP_FRAME_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConstraintFrame {
    /// About the start pose's own axes (the default).
    Start,
    /// About the scene's axes.
    Scene,
}

/// Task constraints (`dp_scene_constraints`): rotation ranges and locked axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constraints {
    /// Frame of the rotation ranges.
    pub frame: ConstraintFrame,
    /// Which of `rpy_min`/`rpy_max` apply: [`axis::ROLL`] | [`axis::PITCH`] | [`axis::YAW`].
    pub bounded: u32,
    /// Locked axes, any [`axis`] bits.
    pub locked: u32,
    /// Lower roll, pitch, yaw (rad).
    pub rpy_min: [f64; 3],
    /// Upper roll, pitch, yaw (rad).
    pub rpy_max: [f64; 3],
}

impl Default for Constraints {
    /// No constraints.
    fn default() -> Constraints {
        Constraints::from_raw(&raw_constraints())
    }
}

fn raw_constraints() -> sys::dp_scene_constraints {
    init_def(sys::dp_scene_constraints_init)
}

impl Constraints {
    fn from_raw(raw: &sys::dp_scene_constraints) -> Constraints {
        Constraints {
            frame: if raw.frame == sys::DP_FRAME_SCENE {
                ConstraintFrame::Scene
            } else {
                ConstraintFrame::Start
            },
            bounded: raw.bounded,
            locked: raw.locked,
            rpy_min: raw.rpy_min,
            rpy_max: raw.rpy_max,
        }
    }

    fn to_raw(self) -> sys::dp_scene_constraints {
        let mut raw = raw_constraints();
        raw.frame = match self.frame {
            ConstraintFrame::Start => sys::DP_FRAME_START,
            ConstraintFrame::Scene => sys::DP_FRAME_SCENE,
        };
        raw.bounded = self.bounded;
        raw.locked = self.locked;
        raw.rpy_min = self.rpy_min;
        raw.rpy_max = self.rpy_max;
        raw
    }
}

/// Result of a pose query (`dp_contact`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The object at the pose touches an obstacle.
    pub colliding: bool,
    /// The first colliding obstacle (or, for a free pose in a distance query, the nearest).
    pub obstacle: Option<usize>,
    /// Minimum distance (m): 0 when colliding, NaN when not asked, +inf without obstacles.
    pub distance: f64,
    /// Nearest point on the object (scene frame; NaN unless a free distance query).
    pub point_object: [f64; 3],
    /// Nearest point on the obstacle (idem).
    pub point_obstacle: [f64; 3],
}

impl Contact {
    fn from_raw(c: &sys::dp_contact) -> Contact {
        Contact {
            colliding: c.colliding != 0,
            obstacle: usize::try_from(c.obstacle_index).ok(),
            distance: c.distance,
            point_object: c.point_object,
            point_obstacle: c.point_obstacle,
        }
    }
}

handle!(
    /// An editable scene (`dp_scene` before `dp_scene_commit`): add obstacles, set the
    /// object, start, goal and bounds, then [`commit`](SceneBuilder::commit). It may move
    /// to another thread but not be shared (it is not `Sync`).
    SceneBuilder,
    sys::dp_scene,
    sys::dp_scene_destroy
);

// SAFETY: an uncommitted scene belongs to one thread at a time; moving it is fine.
unsafe impl Send for SceneBuilder {}

/// A failed [`SceneBuilder::commit`]: the error and the builder, still editable and
/// unchanged. Converts into [`Error`] for `?`.
pub struct CommitError {
    /// Why the commit failed (e.g. `InvalidState` naming what is missing).
    pub error: Error,
    /// The builder, as it was before the call.
    pub builder: SceneBuilder,
}

impl fmt::Debug for CommitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "CommitError({:?})", self.error)
    }
}

impl fmt::Display for CommitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.error.fmt(f)
    }
}

impl std::error::Error for CommitError {}

impl From<CommitError> for Error {
    fn from(e: CommitError) -> Error {
        e.error
    }
}

impl SceneBuilder {
    /// An empty scene.
    pub fn new() -> Result<SceneBuilder> {
        // SAFETY: NULL def means the defaults.
        out_handle(|out| unsafe { sys::dp_scene_create(ptr::null(), out) })
            .map(SceneBuilder::from_raw)
    }

    /// Adds a fixed obstacle at `pose` (world_T_obstacle); names are unique, 1..63 bytes.
    pub fn add_obstacle(&mut self, name: &str, mesh: &Mesh, pose: &Pose) -> Result<&mut Self> {
        let n = c_string("obstacle name", name)?;
        // SAFETY: live handles; the name and pose are read during the call.
        check(unsafe {
            sys::dp_scene_add_obstacle(self.raw(), n.as_ptr(), mesh.raw(), pose.as_ptr())
        })?;
        Ok(self)
    }

    /// Sets the moving object, with the mesh's pose in the object frame (None: identity).
    pub fn set_object(
        &mut self,
        name: &str,
        mesh: &Mesh,
        mesh_pose: Option<&Pose>,
    ) -> Result<&mut Self> {
        let n = c_string("object name", name)?;
        let p = mesh_pose.map_or(ptr::null(), |p| p.as_ptr());
        // SAFETY: as above; p is NULL or 7 doubles.
        check(unsafe { sys::dp_scene_set_object(self.raw(), n.as_ptr(), mesh.raw(), p) })?;
        Ok(self)
    }

    /// Sets the object's start pose.
    pub fn set_start(&mut self, pose: &Pose) -> Result<&mut Self> {
        // SAFETY: 7 doubles read during the call.
        check(unsafe { sys::dp_scene_set_start(self.raw(), pose.as_ptr()) })?;
        Ok(self)
    }

    /// Sets the object's goal pose.
    pub fn set_goal(&mut self, pose: &Pose) -> Result<&mut Self> {
        // SAFETY: 7 doubles read during the call.
        check(unsafe { sys::dp_scene_set_goal(self.raw(), pose.as_ptr()) })?;
        Ok(self)
    }

    /// Sets the bounds of the object's position (m), min < max on every axis.
    pub fn set_bounds(&mut self, min: [f64; 3], max: [f64; 3]) -> Result<&mut Self> {
        // SAFETY: 3 doubles each.
        check(unsafe { sys::dp_scene_set_bounds(self.raw(), min.as_ptr(), max.as_ptr()) })?;
        Ok(self)
    }

    /// Sets (None: clears) the task constraints.
    pub fn set_constraints(&mut self, c: Option<&Constraints>) -> Result<&mut Self> {
        let raw = c.map(|c| c.to_raw());
        let p = raw.as_ref().map_or(ptr::null(), |r| r as *const _);
        // SAFETY: p is NULL or a struct filled from its init function.
        check(unsafe { sys::dp_scene_set_constraints(self.raw(), p) })?;
        Ok(self)
    }

    /// Builds the collision structures and freezes the scene. On failure the builder
    /// comes back unchanged inside the error.
    pub fn commit(self) -> std::result::Result<Scene, CommitError> {
        // SAFETY: a live, uncommitted handle.
        match check(unsafe { sys::dp_scene_commit(self.raw()) }) {
            Ok(()) => {
                let ptr = self.ptr;
                std::mem::forget(self); // ownership moves to the Scene
                Ok(Scene::from_raw(ptr))
            }
            Err(error) => Err(CommitError {
                error,
                builder: self,
            }),
        }
    }
}

handle!(
    /// A committed scene (`dp_scene`): immutable, shareable across threads.
    Scene,
    sys::dp_scene,
    sys::dp_scene_destroy
);

// SAFETY: a committed dp_scene is immutable and documented as shareable across threads.
unsafe impl Send for Scene {}
unsafe impl Sync for Scene {}

/// One obstacle of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Its unique name.
    pub name: String,
    /// world_T_obstacle.
    pub pose: Pose,
    /// Its mesh's triangle count.
    pub triangles: usize,
}

impl Scene {
    /// Loads and commits a scene JSON file (docs/file-formats.md); mesh paths are
    /// relative to the file.
    pub fn load(path: impl AsRef<Path>) -> Result<Scene> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        out_handle(|out| unsafe { sys::dp_scene_load(p.as_ptr(), out) }).map(Scene::from_raw)
    }

    /// As [`Scene::load`], under a wall-clock limit (s) covering its mesh loads.
    pub fn load_with_time_limit(path: impl AsRef<Path>, seconds: f64) -> Result<Scene> {
        let p = c_path(path.as_ref())?;
        // SAFETY: a plain C struct filled by its init function; no callback set.
        let mut def: sys::dp_scene_load_def = unsafe { std::mem::zeroed() };
        unsafe { sys::dp_scene_load_def_init(&mut def) };
        def.time_limit_s = seconds;
        out_handle(|out| unsafe { sys::dp_scene_load_v2(p.as_ptr(), &def, out) })
            .map(Scene::from_raw)
    }

    /// Checks that start and goal are inside the bounds and constraints and collision-free
    /// (`OutOfBounds` or `InCollision` naming which and why).
    pub fn validate(&self) -> Result<()> {
        // SAFETY: a live, committed handle.
        check(unsafe { sys::dp_scene_validate(self.raw()) })
    }

    /// The object at `pose` against every obstacle (exact, touching counts).
    pub fn check_pose(&self, pose: &Pose) -> Result<Contact> {
        self.query(pose, sys::dp_scene_check_pose)
    }

    /// As [`Scene::check_pose`], with the minimum distance and the nearest points.
    pub fn distance(&self, pose: &Pose) -> Result<Contact> {
        self.query(pose, sys::dp_scene_distance)
    }

    fn query(
        &self,
        pose: &Pose,
        f: unsafe extern "C" fn(
            *const sys::dp_scene,
            *const f64,
            *mut sys::dp_contact,
        ) -> sys::dp_status,
    ) -> Result<Contact> {
        // SAFETY: a plain C struct of numbers, written by the call.
        let mut c: sys::dp_contact = unsafe { std::mem::zeroed() };
        check(unsafe { f(self.raw(), pose.as_ptr(), &mut c) })?;
        Ok(Contact::from_raw(&c))
    }

    /// The obstacles, in the order they were added (the indices of [`Contact::obstacle`]).
    pub fn obstacles(&self) -> Result<Vec<Obstacle>> {
        // SAFETY: a live handle.
        let n = unsafe { sys::dp_scene_obstacle_count(self.raw()) };
        (0..n)
            .map(|i| {
                let mut pose = [0.0; 7];
                let mut triangles = 0usize;
                // SAFETY: i < count; pose has 7 doubles.
                check(unsafe {
                    sys::dp_scene_obstacle_info(self.raw(), i, pose.as_mut_ptr(), &mut triangles)
                })?;
                let name = string_from(unsafe { sys::dp_scene_obstacle_name(self.raw(), i) })
                    .unwrap_or_default();
                Ok(Obstacle {
                    name,
                    pose,
                    triangles,
                })
            })
            .collect()
    }

    /// Obstacle `i`'s mesh, in the obstacle's own frame (shared, not copied).
    pub fn obstacle_mesh(&self, i: usize) -> Result<Mesh> {
        // SAFETY: a live handle; the library range-checks i.
        out_handle(|out| unsafe { sys::dp_scene_obstacle_mesh(self.raw(), i, out) })
            .map(Mesh::from_raw)
    }

    /// Name of the moving object.
    pub fn object_name(&self) -> String {
        // SAFETY: a live handle; the string is copied.
        string_from(unsafe { sys::dp_scene_object_name(self.raw()) }).unwrap_or_default()
    }

    /// Triangle count of the moving object.
    pub fn object_triangles(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_scene_object_triangles(self.raw()) }
    }

    /// The object's start pose.
    pub fn start(&self) -> Result<Pose> {
        let mut p = [0.0; 7];
        // SAFETY: 7 doubles.
        check(unsafe { sys::dp_scene_start(self.raw(), p.as_mut_ptr()) })?;
        Ok(p)
    }

    /// The object's goal pose.
    pub fn goal(&self) -> Result<Pose> {
        let mut p = [0.0; 7];
        // SAFETY: 7 doubles.
        check(unsafe { sys::dp_scene_goal(self.raw(), p.as_mut_ptr()) })?;
        Ok(p)
    }

    /// Bounds (min, max) of the object's position (m).
    pub fn bounds(&self) -> Result<([f64; 3], [f64; 3])> {
        let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
        // SAFETY: 3 doubles each.
        check(unsafe { sys::dp_scene_bounds(self.raw(), lo.as_mut_ptr(), hi.as_mut_ptr()) })?;
        Ok((lo, hi))
    }

    /// The task constraints (all zero without any).
    pub fn constraints(&self) -> Result<Constraints> {
        let mut raw = raw_constraints();
        // SAFETY: struct_size set by the init function.
        check(unsafe { sys::dp_scene_get_constraints(self.raw(), &mut raw) })?;
        Ok(Constraints::from_raw(&raw))
    }
}
