//! What a variant target holds in each key view, as the Parameters panel
//! lists it: the shapes drawn there (a variant of their own), those it
//! reveals (hidden at rest, shown there) and hides (the other way round),
//! and the pairs of shapes the view's paint order there swaps.

use crate::editor::parameters::combination::{hidden_at_rest, shown_at, variant_of};
use crate::editor::shapes::variant_order::{swapped_pairs, variant_order};
use crate::scene::SceneDef;
use crate::scene::ordered_map::OrderedMap;

/// One key view at a variant target.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewAtTarget {
    /// The key view.
    pub view: String,
    /// The shapes with a variant of their own there.
    pub drawn: Vec<String>,
    /// The shapes hidden at rest and shown there.
    pub reveals: Vec<String>,
    /// The shapes shown at rest and hidden there.
    pub hides: Vec<String>,
    /// Whether the view has a paint order of its own there.
    pub ordered: bool,
    /// The pairs that order puts the other way round from the view's, as
    /// (in front, behind).
    pub swaps: Vec<(String, String)>,
}

impl ViewAtTarget {
    /// Whether the target changes nothing in this view.
    pub fn is_empty(&self) -> bool {
        self.drawn.is_empty() && self.reveals.is_empty() && self.hides.is_empty() && !self.ordered
    }

    /// One line: `draws mouth · reveals teeth · order: tongue over teeth`.
    pub fn text(&self) -> String {
        let list = |names: &[String]| names.join(", ");
        let mut parts = Vec::new();
        if !self.drawn.is_empty() {
            parts.push(format!("draws {}", list(&self.drawn)));
        }
        if !self.reveals.is_empty() {
            parts.push(format!("reveals {}", list(&self.reveals)));
        }
        if !self.hides.is_empty() {
            parts.push(format!("hides {}", list(&self.hides)));
        }
        if self.ordered {
            let swaps: Vec<String> = self
                .swaps
                .iter()
                .map(|(front, behind)| format!("{front} over {behind}"))
                .collect();
            parts.push(if swaps.is_empty() {
                "own paint order (as at rest)".into()
            } else {
                format!("own paint order: {}", swaps.join(", "))
            });
        } else {
            parts.push("paint order as at rest".into());
        }
        parts.join(" · ")
    }
}

/// Every key view at `at`, in the scene's order of views.
pub fn target_summary(scene: &SceneDef, at: &OrderedMap<f64>) -> Vec<ViewAtTarget> {
    scene
        .views
        .iter()
        .map(|view| {
            let mut here = ViewAtTarget {
                view: view.name.clone(),
                ..ViewAtTarget::default()
            };
            for s in scene
                .shapes
                .iter()
                .filter(|s| s.contours.get(&view.name).is_some())
            {
                if variant_of(s, &view.name, at).is_some() {
                    here.drawn.push(s.name.clone());
                }
                match (hidden_at_rest(s, &view.name), shown_at(s, &view.name, at)) {
                    (true, true) => here.reveals.push(s.name.clone()),
                    (false, false) => here.hides.push(s.name.clone()),
                    _ => {}
                }
            }
            if let Some(entry) = variant_order(view, at) {
                here.ordered = true;
                here.swaps = swapped_pairs(&entry.order, &view.order);
            }
            here
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_scene;

    #[test]
    fn the_summary_names_what_a_target_draws_reveals_hides_and_reorders() {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0, order: ["mouth", "tongue", "teeth"],
                variant_orders: [(at: {"mouth_open": 1.0}, order: ["mouth", "teeth", "tongue"])]),
                (name: "side", pitch: 0, yaw: 90)],
            materials: [(name: "m", base_color: "#808080")],
            shapes: [
                (name: "mouth", material: "m", contours: {"front": "M 0 0 L 4 0 L 4 1 L 0 1 Z"},
                    variants: [(view: "front", at: {"mouth_open": 1.0},
                        contour: "M 0 0 L 4 0 L 4 3 L 0 3 Z")]),
                (name: "tongue", material: "m", contours: {"front": "M 1 0 L 3 0 L 3 1 Z"},
                    hidden: ["front"],
                    variants: [(view: "front", at: {"mouth_open": 1.0},
                        contour: "M 1 0 L 3 0 L 3 1 Z", hidden: false)]),
                (name: "teeth", material: "m", contours: {"front": "M 1 0 L 3 0 L 3 0.5 Z"},
                    variants: [(view: "front", at: {"mouth_open": 1.0},
                        contour: "M 1 0 L 3 0 L 3 0.5 Z", hidden: true)]),
            ],
            parameters: [(name: "mouth_open", min: 0, max: 1, keys: [1.0])])"##;
        let scene = parse_scene(text, "test").unwrap().def;
        let at = OrderedMap(vec![("mouth_open".to_string(), 1.0)]);
        let summary = target_summary(&scene, &at);
        assert_eq!(summary.len(), 2);
        let front = &summary[0];
        assert_eq!(front.drawn, ["mouth", "tongue", "teeth"]);
        assert_eq!(
            (front.reveals.as_slice(), front.hides.as_slice()),
            (&["tongue".to_string()][..], &["teeth".to_string()][..])
        );
        assert_eq!(
            front.text(),
            "draws mouth, tongue, teeth · reveals tongue · hides teeth · own paint order: tongue over teeth"
        );
        assert!(summary[1].is_empty());
        assert_eq!(summary[1].text(), "paint order as at rest");
    }
}
