//! demoplan: a human assembly demonstration to robot motion, from Rust.
//!
//! A safe binding of the demoplan C library (`include/demoplan.h`, through the raw
//! declarations of `demoplan-sys`): demonstrations and their ranked key poses, meshes
//! and scenes, demonstration-guided object planning, robots (URDF, FK, IK, collision)
//! and their timed trajectories, marker detection, multi-camera tracking and rig
//! calibration ([`detect_markers`], [`Tracker`], [`calibrate_rig`]), and task files that
//! run the whole job in one call ([`Task`]). Handles own their C object and free it on
//! drop; every fallible call returns [`Result`], whose [`Error`] carries the [`Status`]
//! and the library's `dp_last_error()` message. Poses are `[f64; 7]` = x, y, z (m), qw,
//! qx, qy, qz; options are built from the library's `dp_*_def_init` defaults with
//! setters.
//!
//! ```no_run
//! use demoplan::{plan_object, plan_robot, Demo, Fit, PlanDef, RankDef, Robot, RobotDef,
//!                RobotPlanDef, Scene};
//!
//! # fn main() -> demoplan::Result<()> {
//! let demo = Demo::load_csv("examples/scenes/l_insertion/demo.csv")?;
//! let ranking = demo.rank(&RankDef::new().fit(Fit::Spline))?;
//! println!("best key pose: {:?}", ranking.top(1)?);
//!
//! let scene = Scene::load("examples/scenes/l_insertion/scene.json")?;
//! let path = plan_object(&scene, Some(&demo), &PlanDef::new().seed(1))?;
//! path.write_json("path.json")?;
//!
//! let def = RobotDef::new()
//!     .chain("WAIST", "RARM_JOINT5_Link")?
//!     .rest_joint("LARM_JOINT1", -0.01)?
//!     .rest_joint("LARM_JOINT2", -1.57)?;
//! let robot = Robot::load_urdf("examples/robots/nextage_like.urdf", &def)?;
//! let plan = RobotPlanDef::new()
//!     .world_t_base([-0.45, 0.2, 0.0, 1.0, 0.0, 0.0, 0.0])
//!     .object_t_tool([-0.046, 0.0, 0.15, 1.0, 0.0, 0.0, 0.0]);
//! let trajectory = plan_robot(&robot, &scene, &path.poses()?, &plan)?;
//! trajectory.write_json("trajectory.json")?;
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod calibration;
mod demo;
mod error;
mod ffi;
mod limits;
mod log;
mod mesh;
mod plan;
mod poses;
mod progress;
mod ranking;
mod robot;
mod robot_def;
mod scene;
mod stop;
mod task;
mod tracker;
mod trajectory;
mod trajectory_def;
mod version;
mod vision;

pub use calibration::{
    calibrate_rig, calibrate_rig_with_progress, CalibrationDef, CameraCalibration,
};
pub use demo::{Demo, DEFAULT_RATE_HZ};
pub use error::{Error, Result, Status};
pub use limits::{input_limit, set_input_limit, InputKind};
pub use log::{clear_log_callback, set_log_callback, LogLevel};
pub use mesh::{Mesh, MeshLoadDef, UpAxis};
pub use plan::{
    plan_object, plan_params, planner_names, Certificate, PlanDef, PlanParam, PlanStatus,
    PlannedPath, Segment,
};
pub use poses::{
    compose, inverse, matrix_to_pose, pose_from_xyz_rpy, pose_to_matrix, quat_to_rpy, relative,
    rpy_to_quat, Pose, IDENTITY,
};
pub use ranking::{Coordinate, Curve, Fit, KeyPose, RankDef, Ranking};
pub use robot::{IkDef, IkSolution, JointInfo, JointType, Robot, RobotContact};
pub use robot_def::RobotDef;
pub use scene::{
    axis, CommitError, ConstraintFrame, Constraints, Contact, Obstacle, Scene, SceneBuilder,
};
pub use task::{Borrowed, Stage, StageState, Task, TaskResult, TaskRunDef};
pub use tracker::{CameraReport, ObjectCameras, ObjectPose, Tracker, TrackerDef};
pub use trajectory::{plan_robot, PlanReport, RobotPlanOutcome, Trajectory};
pub use trajectory_def::{RobotPlanDef, TimingDef};
pub use version::{version_number, version_string, HEADER_VERSION};
pub use vision::{
    detect_markers, detect_markers_file, DetectDef, Detector, Image, Marker, MarkerQuality,
    PixelFormat, Refinement,
};
