//! The 2.5D model in the ECS: components, and the systems that run the pure
//! stages of [`crate::math`] when their inputs change.

pub mod boolean_shapes;
pub mod build;
pub mod components;
pub mod instance_overrides;
pub mod look_at;
pub mod parameters;
pub mod part_turns;
pub mod physics;
pub mod spawn;
pub mod systems;
pub mod view_styles;
mod write_pose;

pub use build::Model;
pub use components::*;
pub use instance_overrides::{EffectOverride, LightOverride};
pub use look_at::LookAt;
pub use parameters::{ModelParameters, ParameterError, SceneExpressions, ShapeVariant};
pub use part_turns::PartTurns;
pub use physics::{InstanceTranslation, LivePhysics, PhysicsDrivers, PhysicsRig};
pub use spawn::{ReliefScene, SceneLight, SceneShading, SceneTimeline};
pub use systems::{ModelRoot, ModelSystems};
pub use view_styles::{OPEN_CURVE_WIDTH, PosedStyle, ViewStyles};

use bevy::prelude::*;

/// Spawns loaded scenes, samples contours, builds orientation spaces and poses shapes.
pub struct ModelPlugin;

impl Plugin for ModelPlugin {
    fn build(&self, app: &mut App) {
        // Loaded (or modified) scene assets become entities before the frame's systems.
        // The parameters are declared in the same frame, so that the
        // timeline's first application finds them.
        app.add_systems(
            PreUpdate,
            (
                spawn::spawn_loaded_scenes,
                parameters::keep_parameters_declared,
            )
                .chain(),
        );
        // After the timeline and any app system: an instance's overrides win.
        app.add_systems(PostUpdate, instance_overrides::apply_instance_overrides);
        app.configure_sets(
            Update,
            (
                ModelSystems::Sample,
                ModelSystems::BuildSpace,
                ModelSystems::Pose,
                ModelSystems::PlaceConstraints,
            )
                .chain(),
        )
        .add_systems(
            Update,
            (
                // The chain's sync points apply each stage's commands before the next reads them.
                systems::sample_changed_shapes.in_set(ModelSystems::Sample),
                (
                    systems::rebuild_orientation_spaces,
                    physics::build_physics_rigs,
                )
                    .chain()
                    .in_set(ModelSystems::BuildSpace),
                (
                    look_at::follow_look_at,
                    physics::step_live_physics,
                    systems::clamp_to_range,
                    (systems::pose_shapes, view_styles::pose_view_styles),
                )
                    .chain()
                    .in_set(ModelSystems::Pose),
                systems::place_shading_constraints.in_set(ModelSystems::PlaceConstraints),
                boolean_shapes::evaluate_boolean_shapes.in_set(ModelSystems::PlaceConstraints),
            ),
        );
    }
}
