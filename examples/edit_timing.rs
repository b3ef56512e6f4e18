//! Edits on a big character (issue #28, item 6): the generated character
//! of `examples/scale.rs` (`relief::scene::generated`, 200 parts in 25 key
//! views, 500 samples by default), dragged with the move tool as the editor
//! does, timing for each pointer event of the drag:
//!
//! - **event**: the move tool's handling of one pointer move (the edit of
//!   the document and its validation);
//! - **hand-off**: what the editor does next to show it without a respawn
//!   (`Document::loaded`, `updatable_in_place`, the copy it keeps,
//!   `update_in_place` into the ECS);
//! - **rebuild**: the ECS update after it (the model systems resampling
//!   and rebuilding the one shape).
//!
//! Two drags: one anchor of one shape's drawing, and one whole shape.
//! Prints the median, the fastest and the slowest of each, as a Markdown
//! table (BENCHMARKS.md, "Edits on a big character").
//!
//! ```sh
//! cargo run --example edit_timing
//! cargo run --example edit_timing -- --parts 50 --views 9 --events 40
//! ```

#[path = "support/model_app.rs"]
mod model_app;

use bevy::app::App;
use bevy::ecs::entity::Entity;
use bevy::ecs::hierarchy::Children;
use bevy::ecs::system::{In, Query};
use model_app::posed_model_app;
use relief::editor::document::Document;
use relief::editor::live_update::{RootParts, updatable_in_place, update_in_place};
use relief::editor::shapes::commands::contour;
use relief::editor::shapes::move_tool::MoveTool;
use relief::editor::shapes::path_edit::{Grip, grip_position};
use relief::editor::shapes::select::pick_shapes;
use relief::editor::tool_input::{EditingTool, PointerEvent, ToolContext};
use relief::math::DVec2;
use relief::model::ShapePose;
use relief::model::{ShadingMaterial, Shape, ShapeContour};
use relief::scene::generated::generated_character;
use relief::scene::{LoadedScene, SceneDef, parse_scene};
use std::collections::BTreeSet;
use std::time::Instant;

/// Options.
struct Options {
    parts: usize,
    views: usize,
    samples: usize,
    events: usize,
    seed: u64,
}

fn options() -> Result<Options, String> {
    let mut o = Options {
        parts: 200,
        views: 25,
        samples: 500,
        events: 25,
        seed: 1,
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        let number = value
            .parse::<usize>()
            .ok()
            .filter(|n| *n > 0)
            .ok_or_else(|| format!("{flag}: {value:?} is not a positive whole number"))?;
        match flag.as_str() {
            "--parts" => o.parts = number,
            "--views" => o.views = number,
            "--samples" => o.samples = number,
            "--events" => o.events = number,
            "--seed" => o.seed = number as u64,
            other => {
                return Err(format!(
                    "unknown option {other:?} (see the file's doc comment)"
                ));
            }
        }
    }
    Ok(o)
}

fn ms(since: Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}

/// Median, fastest and slowest.
fn spread(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |i: usize| v.get(i).copied().unwrap_or(f64::NAN);
    (at(v.len() / 2), at(0), at(v.len().saturating_sub(1)))
}

/// The editor's in-place update, as a system fed the scene and the root.
fn write_in_place(
    In((scene, root)): In<(LoadedScene, Entity)>,
    mut roots: Query<RootParts>,
    shapes: Query<(&Shape, &Children)>,
    mut contours: Query<&mut ShapeContour>,
    mut materials: Query<&mut ShadingMaterial>,
) {
    update_in_place(
        &scene,
        root,
        &mut roots,
        &shapes,
        &mut contours,
        &mut materials,
    );
}

/// One drag's times (ms per pointer event), how many of its events the
/// document took, and how many were in the dragged shape's pose after the
/// one update that followed.
#[derive(Default)]
struct Drag {
    event: Vec<f64>,
    hand_off: Vec<f64>,
    rebuild: Vec<f64>,
    accepted: usize,
    shown: usize,
}

/// The editor and the model it shows.
struct Editor {
    document: Document,
    shown: SceneDef,
    app: App,
    root: Entity,
    writer: bevy::ecs::system::SystemId<In<(LoadedScene, Entity)>>,
}

impl Editor {
    fn new(scene: LoadedScene) -> Result<Self, String> {
        let document = Document::new(scene.def.clone(), None);
        let shown = scene.def.clone();
        let (mut app, root) = posed_model_app(scene)?;
        let writer = app.world_mut().register_system(write_in_place);
        Ok(Self {
            document,
            shown,
            app,
            root,
            writer,
        })
    }

    /// The pose centre of the shape at `index` in the scene.
    fn center(&mut self, index: usize) -> Option<DVec2> {
        let world = self.app.world_mut();
        let mut shapes = world.query::<(&Shape, &ShapePose)>();
        shapes
            .iter(world)
            .find(|(s, _)| s.index == index)
            .map(|(_, p)| p.center)
    }

    /// Feeds `tool` the press at `from`, a move to each of `path` (each
    /// timed with what follows it) and the release at the last.
    fn drag(
        &mut self,
        tool: &mut MoveTool,
        selection: &mut BTreeSet<String>,
        view: &str,
        reach: f64,
        from: DVec2,
        path: &[DVec2],
    ) -> Result<Drag, String> {
        let shapes = pick_shapes(self.document.scene(), view);
        let mut out = Drag::default();
        let mut cx = ToolContext {
            document: &mut self.document,
            view,
            selection,
            shapes: &shapes,
            reach,
        };
        tool.pointer(
            PointerEvent::Down {
                at: from,
                shift: false,
            },
            &mut cx,
        );
        if !tool.busy() {
            return Err(format!("the press at {from} started no drag"));
        }
        // The shape dragged (the first selected: the only one here).
        let scene = self.document.scene();
        let shape = selection
            .iter()
            .next()
            .and_then(|name| scene.shapes.iter().position(|s| s.name == *name))
            .ok_or("the press selected nothing")?;
        for &at in path {
            let revision = self.document.revision();
            let start = Instant::now();
            let mut cx = ToolContext {
                document: &mut self.document,
                view,
                selection,
                shapes: &shapes,
                reach,
            };
            tool.pointer(PointerEvent::Move { at }, &mut cx);
            out.event.push(ms(start));
            if self.document.revision() != revision {
                out.accepted += 1;
            }

            // What `show_document` does with the new revision.
            let start = Instant::now();
            let scene = self.document.loaded().map_err(|e| e.to_string())?;
            if !updatable_in_place(&self.shown, &scene.def) {
                return Err("a move was not updatable in place".into());
            }
            self.shown = scene.def.clone();
            self.app
                .world_mut()
                .run_system_with(self.writer, (scene, self.root))
                .map_err(|e| e.to_string())?;
            out.hand_off.push(ms(start));

            let before = self.center(shape);
            let start = Instant::now();
            self.app.update();
            out.rebuild.push(ms(start));
            if self.center(shape) != before {
                out.shown += 1;
            }
        }
        let mut cx = ToolContext {
            document: &mut self.document,
            view,
            selection,
            shapes: &shapes,
            reach,
        };
        let last = path.last().copied().unwrap_or(from);
        tool.pointer(PointerEvent::Up { at: last }, &mut cx);
        Ok(out)
    }
}

fn run() -> Result<(), String> {
    let o = options()?;
    let text = generated_character(o.parts, o.views, o.samples, o.seed);
    let start = Instant::now();
    let loaded = parse_scene(&text, "generated").map_err(|e| e.to_string())?;
    eprintln!(
        "{} parts × {} views: parsed in {:.0} ms; building the model …",
        o.parts,
        o.views,
        ms(start)
    );
    let mut editor = Editor::new(loaded)?;
    let view = editor.document.scene().views[0].name.clone();
    let index = editor.document.scene().shapes.len() / 2;
    let name = editor.document.scene().shapes[index].name.clone();
    let drawing = contour(editor.document.scene(), &name, &view)
        .ok_or_else(|| format!("{name} is not drawn in {view}"))?;
    let size = drawing.extent().max(1e-6);
    let reach = size * 1e-3;
    // Small steps round a circle of a fiftieth of the shape's size.
    let steps = |from: DVec2| -> Vec<DVec2> {
        (1..=o.events)
            .map(|k| {
                let t = k as f64 / o.events as f64 * std::f64::consts::TAU;
                from + DVec2::new(t.cos() - 1.0, t.sin()) * size * 0.02
            })
            .collect()
    };
    let mut rows = Vec::new();

    // One anchor of the shape's drawing (the shape selected first).
    let anchor = grip_position(&drawing, Grip::Anchor(0)).ok_or("the drawing has no anchor")?;
    let mut selection = BTreeSet::from([name.clone()]);
    let mut tool = MoveTool::default();
    let drag = editor.drag(
        &mut tool,
        &mut selection,
        &view,
        reach,
        anchor,
        &steps(anchor),
    )?;
    rows.push(("one anchor", drag));

    // The whole shape: a press inside it, nothing selected before.
    let inside = pick_shapes(editor.document.scene(), &view)
        .into_iter()
        .find(|s| s.name == name)
        .map(|s| s.points.iter().copied().sum::<DVec2>() / s.points.len() as f64)
        .ok_or("the shape is not pickable")?;
    let mut selection = BTreeSet::new();
    let drag = editor.drag(
        &mut tool,
        &mut selection,
        &view,
        reach,
        inside,
        &steps(inside),
    )?;
    rows.push(("one whole shape", drag));

    println!(
        "{} parts × {} views × {} samples, {} pointer moves per drag (ms per event: median, fastest–slowest)\n",
        o.parts, o.views, o.samples, o.events
    );
    println!("| drag | event | hand-off | rebuild | edits taken | shown after one update |");
    println!("|---|---|---|---|---|---|");
    let cell = |v: &[f64]| {
        let (median, lo, hi) = spread(v.to_vec());
        format!("{median:.1} ({lo:.1}–{hi:.1})")
    };
    for (what, d) in &rows {
        println!(
            "| {what} | {} | {} | {} | {} of {} | {} |",
            cell(&d.event),
            cell(&d.hand_off),
            cell(&d.rebuild),
            d.accepted,
            d.event.len(),
            d.shown
        );
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("edit_timing: {e}");
        std::process::exit(2);
    }
}
