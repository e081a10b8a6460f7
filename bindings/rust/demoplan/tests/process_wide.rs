//! The two process-wide settings, the log sink and the input size limits, in a test
//! binary of their own (one test function: cargo runs the functions of a binary on
//! parallel threads, which would see each other's settings).

mod common;

use std::sync::{Arc, Mutex};

use common::{assert_err, example, scratch};
use demoplan::{
    clear_log_callback, input_limit, set_input_limit, set_log_callback, InputKind, LogLevel, Scene,
    Status,
};

/// The shipped L scene with absolute mesh paths and one key the format does not know,
/// which loads with a warning naming it.
fn scene_with_a_warning(dir: &std::path::Path) -> std::path::PathBuf {
    let shipped = example("scenes/l_insertion");
    let text = std::fs::read_to_string(shipped.join("scene.json")).unwrap();
    let text = text
        .replace("\"G.stl\"", &format!("{:?}", shipped.join("G.stl")))
        .replace("\"L.stl\"", &format!("{:?}", shipped.join("L.stl")));
    let end = text.rfind('}').unwrap();
    let text = format!("{}, \"unknown_key_for_a_warning\": 1}}\n", &text[..end]);
    let path = dir.join("scene_with_a_warning.json");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn log_sink_and_input_limits() {
    let dir = scratch("process_wide");
    let scene = scene_with_a_warning(&dir);
    let messages: Arc<Mutex<Vec<(LogLevel, String)>>> = Arc::default();

    // Warnings reach the closure, with their level and text.
    let sink = messages.clone();
    set_log_callback(
        move |level, text| sink.lock().unwrap().push((level, text.to_string())),
        LogLevel::Debug,
    )
    .unwrap();
    Scene::load(&scene).unwrap();
    let got = messages.lock().unwrap().clone();
    assert!(
        got.iter()
            .any(|(l, t)| *l == LogLevel::Warning && t.contains("unknown_key_for_a_warning")),
        "no warning naming the key in {:?}",
        got
    );

    // Below min_level nothing arrives; after clearing, nothing either.
    messages.lock().unwrap().clear();
    let sink = messages.clone();
    set_log_callback(
        move |level, text| sink.lock().unwrap().push((level, text.to_string())),
        LogLevel::Error,
    )
    .unwrap();
    Scene::load(&scene).unwrap();
    assert!(messages
        .lock()
        .unwrap()
        .iter()
        .all(|(l, _)| *l == LogLevel::Error));
    clear_log_callback().unwrap();
    messages.lock().unwrap().clear();
    Scene::load(&scene).unwrap();
    assert!(messages.lock().unwrap().is_empty());

    // A sink that panics loses the message, not the process, and the call succeeds.
    set_log_callback(|_, _| panic!("a sink that panics"), LogLevel::Debug).unwrap();
    Scene::load(&scene).unwrap();
    clear_log_callback().unwrap();

    // Input limits: a JSON limit below the scene file's size refuses it before reading;
    // 0 restores the default.
    let default = input_limit(InputKind::Json);
    assert_eq!(default, 256 << 20);
    set_input_limit(InputKind::Json, 100).unwrap();
    assert_eq!(input_limit(InputKind::Json), 100);
    assert_err(Scene::load(&scene), Status::Io, "scene_with_a_warning.json");
    set_input_limit(InputKind::Json, 0).unwrap();
    assert_eq!(input_limit(InputKind::Json), default);
    Scene::load(&scene).unwrap();
    assert_eq!(input_limit(InputKind::Mesh), 1 << 30);
}
