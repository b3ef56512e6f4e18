//! Scene files: round trips and atomic saves.

use super::{BUNDLED_SCENES, bundled_scene};
use relief::scene::{load_scene_file, parse_scene, save_scene_file, scene_to_ron};

#[test]
fn load_save_load_is_value_identical() {
    for stem in BUNDLED_SCENES {
        let first = load_scene_file(&bundled_scene(stem)).unwrap();
        let text = scene_to_ron(&first.def).unwrap();
        let second = parse_scene(&text, "saved").unwrap_or_else(|e| panic!("{stem}: {e}\n{text}"));
        assert_eq!(first.def, second.def, "{stem}");
        assert_eq!(first.parsed, second.parsed, "{stem}");
        // Saving the reloaded scene gives the same text: the format is stable.
        assert_eq!(scene_to_ron(&second.def).unwrap(), text);
    }
}

#[test]
fn saving_is_atomic_and_leaves_no_temporary_file() {
    let folder = super::support::temp_folder("save");
    let path = folder.join("model.scene.ron");
    std::fs::write(&path, "previous contents").unwrap();
    let scene = load_scene_file(&bundled_scene("chair")).unwrap();
    save_scene_file(&path, &scene.def).unwrap();
    let entries: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        entries,
        vec![std::ffi::OsString::from("model.scene.ron")],
        "only the scene remains"
    );
    assert_eq!(load_scene_file(&path).unwrap().def, scene.def);

    // A save that fails (its temporary file cannot be made: a folder is in
    // the way) leaves the old file as it was.
    let blocker = folder.join(format!(".model.scene.ron.{}.tmp", std::process::id()));
    std::fs::create_dir(&blocker).unwrap();
    let other = load_scene_file(&bundled_scene("turtle")).unwrap();
    assert!(save_scene_file(&path, &other.def).is_err());
    assert_eq!(
        load_scene_file(&path).unwrap().def,
        scene.def,
        "the old file is intact"
    );
    std::fs::remove_dir(&blocker).unwrap();

    // A save into a folder that does not exist fails.
    let missing = folder.join("missing/model.scene.ron");
    assert!(save_scene_file(&missing, &scene.def).is_err());
    std::fs::remove_dir_all(&folder).unwrap();
}

#[test]
fn defaults_are_omitted_when_saving() {
    let scene = load_scene_file(&bundled_scene("chair")).unwrap();
    let text = scene_to_ron(&scene.def).unwrap();
    assert!(text.starts_with("#![enable(implicit_some)]"));
    assert!(
        !text.contains("closed: true"),
        "default fields are left out"
    );
    assert!(!text.contains("Some("), "options are written implicitly");
}

#[test]
fn the_documented_example_is_a_valid_scene() {
    let doc = std::fs::read_to_string(super::crate_root().join("docs/scene-format.md")).unwrap();
    let start = doc.find("```ron\n").expect("an example") + "```ron\n".len();
    let end = start + doc[start..].find("```").unwrap();
    let loaded =
        parse_scene(&doc[start..end], "docs/scene-format.md").unwrap_or_else(|e| panic!("{e}"));
    let model = relief::model::Model::build(&loaded).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.names, vec!["body", "eye"]);
    assert_eq!(loaded.parsed.shapes[0].samples, 800);
    assert_eq!(loaded.parsed.shapes[0].constraints.len(), 1);
    assert!(loaded.parsed.shapes[1].contours[1].as_ref().unwrap().hidden);
    // Every optional field of the example survives a save.
    let text = scene_to_ron(&loaded.def).unwrap();
    assert_eq!(parse_scene(&text, "saved").unwrap().def, loaded.def);
}

#[test]
fn every_scene_in_assets_loads_and_builds() {
    let folder = super::crate_root().join("assets/scenes");
    let mut count = 0;
    for entry in std::fs::read_dir(&folder).unwrap() {
        let path = entry.unwrap().path();
        if path.to_string_lossy().ends_with(".scene.ron") {
            let loaded = load_scene_file(&path).unwrap_or_else(|e| panic!("{e}"));
            relief::model::Model::build(&loaded).unwrap_or_else(|e| panic!("{e}"));
            count += 1;
        }
    }
    assert!(count >= 3, "{count} scenes");
}
