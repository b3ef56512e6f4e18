//! The effect table: every reference-sphere effect's number, name, preset
//! and help, in one place.
//!
//! Each entry gives
//! - the *kind*, the number the sphere shader knows the effect by
//!   (`GpuMaterial::kind`; the shader gets it as the shader def
//!   `EFFECT_<ID>`, so WGSL writes `case #{EFFECT_PHONG}:`);
//! - the *name*, as `--effect NAME` and the preset's `name` write it;
//! - the *preset*, `assets/materials/<name>.material.ron`, built into the
//!   binary;
//! - a one-line *help*, for the command line.
//!
//! A new effect is one line here, its case in
//! `shaders/reference_sphere/reference_sphere.wgsl` and its preset file
//! (plus, when it has parameters of its own, its variant of
//! [`super::effect::Effect`] and how the renderer packs them). Tests check
//! that the kinds are distinct and contiguous, that every preset reads as
//! its entry, and that the shader has a case for every kind.

/// One effect of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EffectInfo {
    /// The number the sphere shader knows it by (see [`kind`]).
    pub kind: u32,
    /// The shader def that carries `kind` to the WGSL: `EFFECT_<ID>`.
    pub shader_def: &'static str,
    /// The name `--effect` takes and the preset's `name`.
    pub name: &'static str,
    /// The preset's file in `assets/materials/`: `<name>.material.ron`.
    pub preset_file: &'static str,
    /// The preset's text (built in).
    pub preset: &'static str,
    /// What it looks like, in one line.
    pub help: &'static str,
}

/// Builds [`kind`] and [`EFFECTS`] from one list of
/// `ID = kind, "name", "help";`.
macro_rules! effect_table {
    ($($id:ident = $kind:literal, $name:literal, $help:literal;)*) => {
        /// The effect kinds by their table id, as the sphere shader numbers
        /// them (the shader defs `EFFECT_<ID>`).
        pub mod kind {
            $(
                #[doc = $help]
                pub const $id: u32 = $kind;
            )*
        }

        /// Every effect, in the order of its kind.
        pub const EFFECTS: &[EffectInfo] = &[$(
            EffectInfo {
                kind: $kind,
                shader_def: concat!("EFFECT_", stringify!($id)),
                name: $name,
                preset_file: concat!($name, ".material.ron"),
                preset: include_str!(concat!("../../assets/materials/", $name, ".material.ron")),
                help: $help,
            },
        )*];
    };
}

effect_table! {
    SOLID = 0, "solid", "the base colour, flat (no normal field)";
    PHONG = 1, "phong", "a soft diffuse with a white highlight";
    GOOCH = 2, "gooch", "warm towards the light, cool away from it (technical illustration)";
    CEL = 3, "cel", "three flat tones of the base colour, as in cartoons";
    ENVIRONMENT = 4, "environment", "a polished surface reflecting a procedural sky and ground";
    TEXTURE = 5, "texture", "a checker in the surface's own coordinates";
    LAVA = 6, "lava", "animated: glowing noise scrolling under a dark crust";
    HATCH_OBJECT = 7, "hatching", "pen strokes on the surface, denser where darker";
    HATCH_SCREEN = 8, "screen_hatching", "pen strokes fixed in the image, shifted as the model turns";
}

/// The entry named `name` (as `--effect` writes it).
pub fn effect_info(name: &str) -> Option<&'static EffectInfo> {
    EFFECTS.iter().find(|e| e.name == name)
}

/// The names, comma-separated: "solid, phong, …".
pub fn names() -> String {
    let names: Vec<&str> = EFFECTS.iter().map(|e| e.name).collect();
    names.join(", ")
}

/// One line per effect: its name and its help.
pub fn described() -> String {
    let lines: Vec<String> = EFFECTS
        .iter()
        .map(|e| format!("  {}: {}", e.name, e.help))
        .collect();
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kinds_are_distinct_and_contiguous_from_zero() {
        let mut kinds: Vec<u32> = EFFECTS.iter().map(|e| e.kind).collect();
        kinds.sort_unstable();
        let expected: Vec<u32> = (0..EFFECTS.len() as u32).collect();
        assert_eq!(kinds, expected);
    }

    #[test]
    fn names_and_shader_defs_are_distinct_and_help_is_one_line() {
        for (i, a) in EFFECTS.iter().enumerate() {
            for b in &EFFECTS[i + 1..] {
                assert_ne!(a.name, b.name);
                assert_ne!(a.shader_def, b.shader_def);
            }
            assert!(
                !a.help.is_empty() && !a.help.contains('\n'),
                "{}: {:?}",
                a.name,
                a.help
            );
            assert!(a.shader_def.starts_with("EFFECT_"), "{}", a.shader_def);
            assert_eq!(effect_info(a.name), Some(a));
        }
        assert_eq!(effect_info("marble"), None);
    }

    #[test]
    fn the_help_lists_every_effect() {
        let (names, described) = (names(), described());
        assert!(names.starts_with("solid, phong, "), "{names}");
        assert_eq!(described.lines().count(), EFFECTS.len());
        for e in EFFECTS {
            assert!(names.contains(e.name) && described.contains(e.help));
        }
    }
}
