//! The material presets in `assets/materials/` (one per entry of the effect
//! table, [`super::effect_table::EFFECTS`]) and the fur presets in
//! `assets/fur/`, built into the binary so that `--effect NAME` and
//! `--fur NAME` work from any folder.

use super::effect_table::EFFECTS;
use super::format::{Effect, FurDef, MaterialDef};

/// (name, text) of every fur preset.
const FUR_FILES: [(&str, &str); 2] = [
    ("soft", include_str!("../../assets/fur/soft.fur.ron")),
    ("shaggy", include_str!("../../assets/fur/shaggy.fur.ron")),
];

/// Fur preset `name`, or a message listing the presets.
pub fn fur_preset(name: &str) -> Result<FurDef, String> {
    let Some((_, text)) = FUR_FILES.iter().find(|(n, _)| *n == name) else {
        let names: Vec<&str> = FUR_FILES.iter().map(|(n, _)| *n).collect();
        return Err(format!(
            "unknown fur preset {name:?} (the presets: {})",
            names.join(", ")
        ));
    };
    let fur: FurDef = ron::from_str(text).map_err(|e| format!("assets/fur/{name}.fur.ron: {e}"))?;
    match fur.problems().into_iter().next() {
        Some((_, problem)) => Err(format!("assets/fur/{name}.fur.ron: {problem}")),
        None => Ok(fur),
    }
}

/// Every preset, parsed, in the order of the effect table; an error names
/// the file (a broken preset is a bug of this build, caught by its tests).
pub fn presets() -> Result<Vec<MaterialDef>, String> {
    EFFECTS
        .iter()
        .map(|entry| {
            let file = entry.preset_file;
            let material: MaterialDef =
                ron::from_str(entry.preset).map_err(|e| format!("assets/materials/{file}: {e}"))?;
            if let Some((field, problem)) = material.effect.problems().into_iter().next() {
                return Err(format!("assets/materials/{file}: {field}: {problem}"));
            }
            Ok(material)
        })
        .collect()
}

/// The built-in presets, then every `*.material.ron` in `folder` whose name
/// is not among them (presets the user saved; files that do not read as a
/// material are listed in the second vector with their problem).
pub fn library(folder: &std::path::Path) -> (Vec<MaterialDef>, Vec<String>) {
    let mut all = presets().unwrap_or_default();
    let mut problems = Vec::new();
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(folder)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.to_string_lossy().ends_with(".material.ron"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    for file in files {
        let read = std::fs::read_to_string(&file).map_err(|e| e.to_string());
        match read.and_then(|t| ron::from_str::<MaterialDef>(&t).map_err(|e| e.to_string())) {
            Ok(m) if m.effect.problems().is_empty() => {
                if !all.iter().any(|p| p.name == m.name) {
                    all.push(m);
                }
            }
            Ok(m) => problems.push(format!("{}: {:?}", file.display(), m.effect.problems())),
            Err(e) => problems.push(format!("{}: {e}", file.display())),
        }
    }
    (all, problems)
}

/// The names of the presets.
pub fn preset_names() -> Vec<String> {
    presets()
        .map(|p| p.into_iter().map(|m| m.name).collect())
        .unwrap_or_default()
}

/// The effect of preset `name`, or a message listing the presets.
pub fn preset_effect(name: &str) -> Result<Effect, String> {
    let all = presets()?;
    all.iter()
        .find(|m| m.name == name)
        .map(|m| m.effect.clone())
        .ok_or_else(|| {
            let names: Vec<&str> = all.iter().map(|m| m.name.as_str()).collect();
            format!(
                "unknown effect preset {name:?} (the presets: {})",
                names.join(", ")
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_library_adds_saved_presets_to_the_built_in_ones() {
        let dir = std::env::temp_dir().join(format!("relief-library-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("rust.material.ron"),
            "(name: \"rust\", base_color: \"#aa4411\", effect: Phong(shininess: 8.0))",
        )
        .unwrap();
        std::fs::write(dir.join("broken.material.ron"), "(name: ").unwrap();
        let (all, problems) = library(&dir);
        assert_eq!(all.len(), presets().unwrap().len() + 1);
        assert_eq!(all.last().unwrap().name, "rust");
        assert_eq!(problems.len(), 1);
        assert!(problems[0].contains("broken.material.ron"), "{problems:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn every_preset_parses_validates_and_is_named_after_its_file() {
        let all = presets().unwrap();
        assert_eq!(all.len(), EFFECTS.len());
        for (material, entry) in all.iter().zip(EFFECTS) {
            assert_eq!(material.name, entry.name);
            assert_eq!(format!("{}.material.ron", material.name), entry.preset_file);
        }
        let names: Vec<&str> = all.iter().map(|m| m.effect.name()).collect();
        for effect in [
            "Solid",
            "Phong",
            "Gooch",
            "Cel",
            "Environment",
            "Texture",
            "Lava",
            "Hatching",
        ] {
            assert!(names.contains(&effect), "no preset for {effect}");
        }
    }

    #[test]
    fn fur_presets_parse_and_validate() {
        for (name, _) in FUR_FILES {
            fur_preset(name).unwrap();
        }
        assert!(fur_preset("bald").unwrap_err().contains("soft"));
        let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/fur");
        assert_eq!(std::fs::read_dir(folder).unwrap().count(), FUR_FILES.len());
    }

    #[test]
    fn an_unknown_preset_lists_the_known_ones() {
        let e = preset_effect("marble").unwrap_err();
        assert!(
            e.contains("\"marble\"") && e.contains("phong") && e.contains("lava"),
            "{e}"
        );
    }

    #[test]
    fn the_presets_folder_holds_exactly_the_built_in_presets() {
        let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/materials");
        let mut files: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        files.sort();
        let mut built_in: Vec<String> = EFFECTS.iter().map(|e| e.preset_file.to_string()).collect();
        built_in.sort();
        assert_eq!(files, built_in);
    }
}
