//! The whole job in Rust on the project's L insertion: the recorded demonstration (pose
//! CSV), its key poses, the part's path planned guided by them, and the Nextage-like
//! robot's trajectory that carries it, written as JSON and CSV.
//!
//!     cargo run --example whole_job -- [SOURCE_DIR] [OUT_DIR]
//!
//! SOURCE_DIR is the demoplan checkout (default: three levels above this crate), OUT_DIR
//! where path.json, trajectory.json and trajectory.csv go (default: the current folder).
use std::path::PathBuf;
use std::process::ExitCode;

use demoplan::{
    plan_object, plan_robot, Demo, Fit, PlanDef, RankDef, Robot, RobotDef, RobotPlanDef, Scene,
};

fn run(src: PathBuf, out: PathBuf) -> demoplan::Result<()> {
    let scenes = src.join("examples/scenes/l_insertion");
    let demo = Demo::load_csv(scenes.join("demo.csv"))?;
    let ranking = demo.rank(&RankDef::new().fit(Fit::Spline))?;
    println!(
        "demonstration: {} poses; ranked by {}",
        demo.len(),
        ranking.coordinate().name()
    );
    for k in ranking.top(3)? {
        println!(
            "  key pose {:4} at t = {:.3} s, D1 = {:+.4}",
            k.index, k.t, k.derivative
        );
    }

    let scene = Scene::load(scenes.join("scene.json"))?;
    let path = plan_object(&scene, Some(&demo), &PlanDef::new().seed(1))?;
    println!(
        "path: {:?}, {} poses ({})",
        path.status(),
        path.poses()?.len(),
        path.message()
    );
    path.write_json(out.join("path.json"))?;

    let def = RobotDef::new()
        .chain("WAIST", "RARM_JOINT5_Link")?
        .rest_joint("LARM_JOINT1", -0.01)?
        .rest_joint("LARM_JOINT2", -1.57)?;
    let robot = Robot::load_urdf(src.join("examples/robots/nextage_like.urdf"), &def)?;
    let cell = RobotPlanDef::new()
        .world_t_base([-0.45, 0.2, 0.0, 1.0, 0.0, 0.0, 0.0])
        .object_t_tool([-0.046, 0.0, 0.15, 1.0, 0.0, 0.0, 0.0])
        .scaling(0.5, 1.0)
        .time_limit_s(30.0);
    let trajectory = plan_robot(&robot, &scene, &path.poses()?, &cell)?;
    println!(
        "trajectory: {:?}, {} points over {:.2} s for {} joints",
        trajectory.outcome(),
        trajectory.len(),
        trajectory.duration(),
        trajectory.dof()
    );
    if !path.solved() || !trajectory.solved() {
        // Outcomes are not errors of the library; for this example they are failures.
        let why = if path.solved() {
            trajectory.message()
        } else {
            path.message()
        };
        return Err(demoplan::Error::new(demoplan::Status::NoSolution, why));
    }
    trajectory.write_json(out.join("trajectory.json"))?;
    trajectory.write_csv(out.join("trajectory.csv"))?;
    println!("wrote {}", out.display());
    Ok(())
}

fn main() -> ExitCode {
    let mut args = std::env::args_os().skip(1);
    let src = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../.."));
    let out = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."));
    match run(src, out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("whole_job: {}", e);
            ExitCode::FAILURE
        }
    }
}
