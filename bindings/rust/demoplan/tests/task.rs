//! Task files: the L insertion's task (pose CSV to the Nextage-like robot's trajectory)
//! in one call, a demonstration replaced in code, a failing stage, bad task files.

mod common;

use common::{assert_err, example, scratch};
use demoplan::{Demo, PlanStatus, Pose, RobotPlanOutcome, StageState, Status, Task, TaskRunDef};

const STAGES: [&str; 6] = [
    "scene",
    "robot",
    "demonstration",
    "ranking",
    "plan",
    "trajectory",
];

#[test]
fn the_l_insertion_task_runs_every_stage() {
    let task = Task::load_json(example("tasks/l_insertion_csv.json")).unwrap();
    assert!(task.file().ends_with("l_insertion_csv.json"));
    let result = task
        .run(&TaskRunDef::new().seed(1).time_limit_s(120.0))
        .unwrap();
    result.status().unwrap();
    let stages = result.stages().unwrap();
    assert_eq!(
        stages.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(),
        STAGES
    );
    assert!(
        stages
            .iter()
            .all(|s| s.state == StageState::Done && s.status.is_none()),
        "{:?}",
        stages
    );

    let demo = result.demo().unwrap();
    let ranking = result.ranking().unwrap();
    assert_eq!(ranking.len(), demo.len());
    let path = result.path().unwrap();
    assert_eq!(path.status(), PlanStatus::Solved);
    let scene = result.scene().unwrap();
    for p in path.poses().unwrap() {
        assert!(!scene.check_pose(&p).unwrap().colliding);
    }
    let trajectory = result.trajectory().unwrap();
    assert_eq!(trajectory.outcome(), RobotPlanOutcome::Solved);
    assert_eq!(
        trajectory.joint_names(),
        result.robot().unwrap().chain_joint_names().unwrap()
    );

    assert!(result.report_json().contains("\"demoplan.report\""));
    let page = scratch("task_report").join("report.html");
    result.write_report(&page).unwrap();
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        html.contains("<svg") && html.contains("trajectory"),
        "{} bytes",
        html.len()
    );
}

#[test]
fn a_failing_stage_still_gives_the_result() {
    let mut task = Task::load_json(example("tasks/l_insertion_csv.json")).unwrap();
    // A demonstration far outside the scene's bounds: the plan stage refuses it.
    let far: Vec<Pose> = (0..5)
        .map(|i| [5.0 + 0.01 * i as f64, 5.0, 5.0, 1.0, 0.0, 0.0, 0.0])
        .collect();
    task.set_demo(&Demo::from_poses(&far, None).unwrap())
        .unwrap();
    let result = task.run(&TaskRunDef::new()).unwrap();
    let e = result.status().unwrap_err();
    assert_eq!(e.status(), Status::OutOfBounds, "{}", e);
    assert!(
        e.message().contains("plan: ") && e.message().contains("bounds"),
        "{}",
        e.message()
    );
    let stages = result.stages().unwrap();
    let plan = stages.iter().find(|s| s.name == "plan").unwrap();
    assert_eq!(
        (plan.state, plan.status),
        (StageState::Failed, Some(Status::OutOfBounds))
    );
    assert_eq!(stages.last().unwrap().state, StageState::NotRun);
    assert_eq!(result.demo().unwrap().len(), 5); // the demonstration set in code
    assert!(result.trajectory().is_none());
}

#[test]
fn bad_task_files() {
    assert_err(
        Task::load_json("/nonexistent/task.json"),
        Status::Io,
        "/nonexistent/task.json",
    );
    let dir = scratch("bad_task");
    let file = dir.join("task.json");
    let text = std::fs::read_to_string(example("tasks/l_insertion_csv.json")).unwrap();
    let here = example("tasks");
    let text = text.replace("\"../", &format!("\"{}/../", here.display()));
    std::fs::write(&file, text.replace("\"seed\"", "\"sed\"")).unwrap();
    assert_err(Task::load_json(&file), Status::Parse, "sed");
    std::fs::write(&file, &text).unwrap();
    Task::load_json(&file).unwrap(); // the same file without the typo loads
}
