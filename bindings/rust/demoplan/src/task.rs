//! Task files: one JSON file names a whole job (demonstration, scene, robot, options),
//! one call runs its stages (scene, robot, demonstration, ranking, plan, trajectory).

use std::marker::PhantomData;
use std::mem::ManuallyDrop;
use std::ops::Deref;
use std::path::Path;
use std::ptr::{self, NonNull};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::demo::Demo;
use crate::error::{check, Error, Result, Status};
use crate::ffi::{c_path, def_traits, handle, init_def, out_handle, string_from};
use crate::plan::{PlanDef, PlannedPath};
use crate::ranking::{RankDef, Ranking};
use crate::robot::Robot;
use crate::scene::Scene;
use crate::stop::StopFlag;
use crate::trajectory::Trajectory;

handle!(
    /// A task (`dp_task`): loaded from a task file, optionally with the demonstration and
    /// options replaced in code. Immutable while it runs; share it across threads.
    Task,
    sys::dp_task,
    sys::dp_task_destroy
);

// SAFETY: a filled dp_task is immutable and may be run from several threads at once;
// its setters take &mut self, so none runs during a run.
unsafe impl Send for Task {}
unsafe impl Sync for Task {}

/// Options of [`Task::run`] (`dp_task_run_def`), from `dp_task_run_def_init`.
#[derive(Clone)]
pub struct TaskRunDef {
    raw: sys::dp_task_run_def,
    stop: StopFlag,
}

def_traits!(TaskRunDef);

impl TaskRunDef {
    /// The defaults: no time limit, the task file's seeds.
    pub fn new() -> TaskRunDef {
        let raw = init_def(sys::dp_task_run_def_init);
        TaskRunDef {
            raw,
            stop: StopFlag::default(),
        }
    }

    /// Wall-clock limit of the whole run (s), all stages together.
    pub fn time_limit_s(mut self, seconds: f64) -> TaskRunDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// Replaces the task file's planning and trajectory seeds.
    pub fn seed(mut self, seed: u64) -> TaskRunDef {
        self.raw.override_seed = 1;
        self.raw.seed = seed;
        self
    }

    /// A flag polled between stages and while ranking and planning; storing true ends
    /// the run with `Status::Cancelled`.
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> TaskRunDef {
        self.stop.set(flag);
        self
    }
}

impl Task {
    /// Loads and checks a task file ("demoplan.task"; relative paths are relative to it).
    pub fn load_json(path: impl AsRef<Path>) -> Result<Task> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        out_handle(|out| unsafe { sys::dp_task_load_json(p.as_ptr(), out) }).map(Task::from_raw)
    }

    /// The task file's path ("" for a task made in code).
    pub fn file(&self) -> String {
        // SAFETY: a live handle; copied.
        string_from(unsafe { sys::dp_task_file(self.raw()) }).unwrap_or_default()
    }

    /// Replaces the task file's demonstration (the task keeps its own reference).
    pub fn set_demo(&mut self, demo: &Demo) -> Result<()> {
        // SAFETY: live handles; the demo is immutable and reference-counted.
        check(unsafe { sys::dp_task_set_demo(self.raw(), demo.raw()) })
    }

    /// Replaces the ranking options (copied).
    pub fn set_rank_def(&mut self, def: &RankDef) -> Result<()> {
        // SAFETY: the def is copied during the call.
        check(unsafe { sys::dp_task_set_rank_def(self.raw(), def.raw()) })
    }

    /// Replaces the planning options (copied; their ranking is the task's).
    pub fn set_plan_def(&mut self, def: &PlanDef) -> Result<()> {
        let raw = def.raw();
        // SAFETY: the def and its planner name are copied during the call.
        check(unsafe { sys::dp_task_set_plan_def(self.raw(), &raw) })
    }

    /// Runs the stages in order until one fails or all are done. `Err` only when
    /// nothing ran (a bad def, a task without scene or demonstration); a failed stage
    /// still gives a [`TaskResult`], whose [`TaskResult::status`] is that stage's error.
    pub fn run(&self, def: &TaskRunDef) -> Result<TaskResult> {
        let mut raw = def.raw;
        (raw.should_stop, raw.user) = def.stop.raw();
        let mut out: *mut sys::dp_task_result = ptr::null_mut();
        // SAFETY: a live handle; the stop flag lives in `def` during the call.
        let status = check(unsafe { sys::dp_task_run(self.raw(), &raw, &mut out) });
        match NonNull::new(out) {
            Some(p) => Ok(TaskResult {
                ptr: p,
                error: status.err(),
            }),
            None => Err(status
                .err()
                .unwrap_or_else(|| Error::new(Status::Internal, "no result"))),
        }
    }
}

/// An object owned by a [`TaskResult`], borrowed for as long as the result lives.
pub struct Borrowed<'a, T> {
    inner: ManuallyDrop<T>,
    _owner: PhantomData<&'a TaskResult>,
}

impl<'a, T> Deref for Borrowed<'a, T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.inner
    }
}

/// One stage's report (`dp_task_stage`).
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// "scene", "robot", "capture", "demonstration", "ranking", "plan", "trajectory".
    pub name: String,
    /// Done, failed or not run.
    pub state: StageState,
    /// The stage's error (None when done or not run).
    pub status: Option<Status>,
    /// "done", "solved", "timeout", "infeasible", "no_ik", ..., "not_run".
    pub outcome: String,
    /// What happened, in a sentence.
    pub message: String,
    /// Wall time (s).
    pub seconds: f64,
}

/// A stage's state (`DP_STAGE_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageState {
    /// The stage did its job.
    Done,
    /// It ran and failed.
    Failed,
    /// An earlier stage failed.
    NotRun,
}

/// The outcome of [`Task::run`] (`dp_task_result`): what each stage made and its report.
pub struct TaskResult {
    ptr: NonNull<sys::dp_task_result>,
    error: Option<Error>,
}

// SAFETY: a dp_task_result is immutable and owns what it holds.
unsafe impl Send for TaskResult {}
unsafe impl Sync for TaskResult {}

impl Drop for TaskResult {
    fn drop(&mut self) {
        // SAFETY: owned, destroyed once.
        unsafe { sys::dp_task_result_destroy(self.ptr.as_ptr()) }
    }
}

impl std::fmt::Debug for TaskResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "TaskResult({:p}, {:?})", self.ptr.as_ptr(), self.error)
    }
}

fn borrow<'a, R, T>(p: *const R, wrap: fn(NonNull<R>) -> T) -> Option<Borrowed<'a, T>> {
    // The handle is only read (every accessor takes a const pointer) and never destroyed.
    NonNull::new(p as *mut R).map(|p| Borrowed {
        inner: ManuallyDrop::new(wrap(p)),
        _owner: PhantomData,
    })
}

impl TaskResult {
    fn raw(&self) -> *const sys::dp_task_result {
        self.ptr.as_ptr()
    }

    /// Ok when every stage is done, else the failed stage's error (its message names the
    /// stage, e.g. "plan: timeout: ...").
    pub fn status(&self) -> Result<()> {
        self.error.clone().map_or(Ok(()), Err)
    }

    /// The run's scene, if its stage ran.
    pub fn scene(&self) -> Option<Borrowed<'_, Scene>> {
        // SAFETY: a live result; the scene is owned by it.
        borrow(
            unsafe { sys::dp_task_result_scene(self.raw()) },
            Scene::from_raw,
        )
    }

    /// The run's robot, if the task has one and its stage ran.
    pub fn robot(&self) -> Option<Borrowed<'_, Robot>> {
        // SAFETY: as above.
        borrow(
            unsafe { sys::dp_task_result_robot(self.raw()) },
            Robot::from_raw,
        )
    }

    /// The demonstration (in the scene frame).
    pub fn demo(&self) -> Option<Borrowed<'_, Demo>> {
        // SAFETY: as above.
        borrow(
            unsafe { sys::dp_task_result_demo(self.raw()) },
            Demo::from_raw,
        )
    }

    /// The ranking.
    pub fn ranking(&self) -> Option<Borrowed<'_, Ranking>> {
        // SAFETY: as above.
        borrow(
            unsafe { sys::dp_task_result_ranking(self.raw()) },
            Ranking::from_raw,
        )
    }

    /// The object path (possibly unsolved when the plan stage failed).
    pub fn path(&self) -> Option<Borrowed<'_, PlannedPath>> {
        // SAFETY: as above.
        borrow(
            unsafe { sys::dp_task_result_path(self.raw()) },
            PlannedPath::from_raw,
        )
    }

    /// The trajectory (possibly unsolved when its stage failed).
    pub fn trajectory(&self) -> Option<Borrowed<'_, Trajectory>> {
        // SAFETY: as above.
        borrow(
            unsafe { sys::dp_task_result_trajectory(self.raw()) },
            Trajectory::from_raw,
        )
    }

    /// Every stage of the task, in run order (not-run ones included).
    pub fn stages(&self) -> Result<Vec<Stage>> {
        // SAFETY: a live result.
        let n = unsafe { sys::dp_task_result_stage_count(self.raw()) };
        (0..n)
            .map(|i| {
                // SAFETY: i < count; the struct's strings are owned by the result, copied.
                let mut s: sys::dp_task_stage = unsafe { std::mem::zeroed() };
                check(unsafe { sys::dp_task_result_stage(self.raw(), i, &mut s) })?;
                let text = |p| string_from(p).unwrap_or_default();
                Ok(Stage {
                    name: text(s.name),
                    state: match s.state {
                        sys::DP_STAGE_DONE => StageState::Done,
                        sys::DP_STAGE_FAILED => StageState::Failed,
                        _ => StageState::NotRun,
                    },
                    status: (s.status != sys::DP_OK).then(|| Status::from_code(s.status)),
                    outcome: text(s.outcome),
                    message: text(s.message),
                    seconds: s.seconds,
                })
            })
            .collect()
    }

    /// The whole report as JSON text ("demoplan.report").
    pub fn report_json(&self) -> String {
        // SAFETY: a live result; copied.
        string_from(unsafe { sys::dp_task_result_report_json(self.raw()) }).unwrap_or_default()
    }

    /// Writes the run's report as one self-contained HTML page with its plots.
    pub fn write_report(&self, path: impl AsRef<Path>) -> Result<()> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is NUL-terminated.
        check(unsafe { sys::dp_task_result_write_report(self.raw(), p.as_ptr()) })
    }
}
