//! A shape in the scene file: its contours per view, its style, outline,
//! per-view styles, shading constraints and boolean.

use super::*;

/// One shape of the model: a filled region (or an open stroke) drawn in some views.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeDef {
    /// Unique name.
    pub name: String,
    /// Name of one of the scene's materials.
    pub material: String,
    /// A closed, filled region (true) or an open stroke (false). Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub closed: bool,
    /// A closed shape's inside is painted (true) or only its outline (false,
    /// which needs an `outline`). Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub filled: bool,
    /// An open shape (`closed: false`) is also filled, as SVG fills an open
    /// path: the region closed by the straight line from its end back to its
    /// start. Its outline stays open. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub open_fill: bool,
    /// Which points a self-intersecting closed contour fills. Default: `NonZero`.
    #[serde(default, skip_serializing_if = "FillRule::is_non_zero")]
    pub fill_rule: FillRule,
    /// Left/right symmetric: its drawing at yaw −ψ is the mirror of yaw ψ. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub symmetric: bool,
    /// Has a 3D anchor (true), or moves by 2D interpolation of its drawn
    /// centres only, like ears that always face the camera (false). Its
    /// depth then comes from its part or from overlap rules; a part whose
    /// shapes are all anchorless is anchorless. Default: true.
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub anchored: bool,
    /// Samples per contour, overriding the scene's. Default: the scene's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<usize>,
    /// Outline stroke. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outline: Option<OutlineDef>,
    /// View name → how that key view paints the shape, where it differs
    /// from the shape's own fill and outline; blended between views with
    /// the contour's weights. Default: none (every view as the shape).
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub styles: OrderedMap<ViewStyleDef>,
    /// View name → SVG path data of the contour in that view (one subpath).
    /// A view not listed does not show the shape.
    pub contours: OrderedMap<String>,
    /// Views whose contour is kept for interpolation but not shown. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub hidden: Vec<String>,
    /// Its drawings at parameters' key values, each in one key view where
    /// the shape has a contour. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variants: Vec<VariantDef>,
    /// Shading-constraint curves inside the shape. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constraints: Vec<ConstraintDef>,
    /// Optional: fur drawn over the shape's effect. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fur: Option<FurDef>,
    /// The region shown, as a boolean expression of closed shapes posed at
    /// the current orientation (usually naming this shape itself, e.g.
    /// `Intersection([Shape("Tongue"), Shape("Mouth")])` keeps a tongue in
    /// its mouth). An `Intersection` or `Difference` masks the shape: it
    /// keeps its own normal field, cut to the region; a `Union` shades as
    /// one new region, its field and outline taken from the union's
    /// boundary, with no seam or outline inside. Default: none (the shape's
    /// own contour).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanDef>,
    /// The groups the shape belongs to, outermost first (e.g. from SVG `<g>`
    /// elements). Those listed in the scene's `parts` hold it together with
    /// their other shapes; the others only organise. Default: none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<String>,
}

/// A region built from named shapes (see [`ShapeDef::boolean`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum BooleanDef {
    /// The region of a closed shape, by name.
    Shape(String),
    /// Where every operand is (at least one operand).
    Intersection(Vec<BooleanDef>),
    /// Where any operand is (at least one operand).
    Union(Vec<BooleanDef>),
    /// The first without the second.
    Difference(Box<BooleanDef>, Box<BooleanDef>),
}

/// The fill rule of a closed contour (as in SVG's `fill-rule`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FillRule {
    /// Inside where the contour winds around the point a non-zero number of times.
    #[default]
    NonZero,
    /// Inside where a ray from the point crosses the contour an odd number of times.
    EvenOdd,
}

impl FillRule {
    fn is_non_zero(&self) -> bool {
        *self == FillRule::NonZero
    }
}

/// An outline stroke around a shape.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutlineDef {
    /// Width, > 0, in `units`.
    pub width: f64,
    /// Stroke colour.
    pub color: Color,
    /// What the width is measured in. Default: `Pixels`.
    #[serde(default, skip_serializing_if = "StrokeUnits::is_pixels")]
    pub units: StrokeUnits,
}

/// How one key view paints a shape (see [`ShapeDef::styles`]); a field
/// left out is the shape's own.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewStyleDef {
    /// Fill colour (its alpha times `fill_opacity` is the fill's opacity).
    /// Default: the material's base colour.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill: Option<Color>,
    /// Fill opacity in [0, 1]; 0: the inside is not painted in this view.
    /// Default: 1 where the shape is filled (`filled`, or `open_fill`), else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill_opacity: Option<f64>,
    /// Stroke colour (its alpha times `stroke_opacity` is the stroke's
    /// opacity). Default: the outline's colour (an open curve without an
    /// outline: the material's base colour).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke: Option<Color>,
    /// Stroke opacity in [0, 1]; 0: no stroke in this view. Default: 1
    /// where the shape has a stroke, else 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_opacity: Option<f64>,
    /// Stroke width, ≥ 0, in the outline's `units` (pixels without an
    /// outline). Default: the outline's width (an open curve without an
    /// outline: 2 pixels; else 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_width: Option<f64>,
}

/// The unit of an outline's width.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum StrokeUnits {
    /// Screen pixels: the same width at any zoom (hand-made scenes).
    #[default]
    Pixels,
    /// Model units: the stroke scales with the drawing, as in SVG.
    Model,
}

impl StrokeUnits {
    fn is_pixels(&self) -> bool {
        *self == StrokeUnits::Pixels
    }
}

/// A curve inside a shape that adds its own normals to the normal field (paper Fig. 9).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintDef {
    /// The view the curve is drawn in.
    pub view: String,
    /// What the curve does to the relief.
    pub kind: ConstraintKind,
    /// SVG path data, in the same units as the contours.
    pub path: String,
    /// How strongly it bends the normals; finite. Default: 1.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub strength: f64,
}

/// Whether a shape's inside is painted: a closed one when `filled`, an
/// open one when `open_fill` (the region closed by its chord).
pub fn paints_fill(closed: bool, filled: bool, open_fill: bool) -> bool {
    if closed { filled } else { open_fill }
}

impl ShapeDef {
    /// Whether its inside is painted ([`paints_fill`]).
    pub fn paints_fill(&self) -> bool {
        paints_fill(self.closed, self.filled, self.open_fill)
    }

    /// A shape called `name` of `material`, drawn in no view yet, every
    /// other field at the default a file that omits it gets (closed, filled,
    /// anchored, no outline, …): the value of
    /// `(name: NAME, material: MATERIAL, contours: {})`.
    pub fn new(name: impl Into<String>, material: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            material: material.into(),
            closed: yes(),
            filled: yes(),
            open_fill: false,
            fill_rule: FillRule::default(),
            symmetric: false,
            anchored: yes(),
            samples: None,
            outline: None,
            styles: OrderedMap::default(),
            contours: OrderedMap::default(),
            hidden: Vec::new(),
            variants: Vec::new(),
            constraints: Vec::new(),
            fur: None,
            boolean: None,
            groups: Vec::new(),
        }
    }

    /// Whether `self` differs from `was` at most in its drawings' path data
    /// (drawn in the same views, in the same order) and its groups. Every
    /// field is named, so that a new one cannot be forgotten here.
    pub fn same_but_path_data_and_groups(&self, was: &ShapeDef) -> bool {
        let ShapeDef {
            name,
            material,
            closed,
            filled,
            open_fill,
            fill_rule,
            symmetric,
            anchored,
            samples,
            outline,
            styles,
            contours,
            hidden,
            variants,
            constraints,
            fur,
            boolean,
            groups: _,
        } = self;
        *name == was.name
            && *material == was.material
            && *closed == was.closed
            && *filled == was.filled
            && *open_fill == was.open_fill
            && *fill_rule == was.fill_rule
            && *symmetric == was.symmetric
            && *anchored == was.anchored
            && *samples == was.samples
            && *outline == was.outline
            && *styles == was.styles
            && contours.len() == was.contours.len()
            && contours
                .iter()
                .zip(was.contours.iter())
                .all(|((view, _), (was_view, _))| view == was_view)
            && *hidden == was.hidden
            && *variants == was.variants
            && *constraints == was.constraints
            && *fur == was.fur
            && *boolean == was.boolean
    }

    /// The number of samples per contour for this shape in `scene`.
    pub fn sample_count(&self, scene: &SceneDef) -> usize {
        self.samples.unwrap_or(scene.samples)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_shape_holds_the_defaults_of_a_file_that_names_only_the_required_fields() {
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let read: ShapeDef = options
            .from_str(r#"(name: "x", material: "clay", contours: {})"#)
            .unwrap();
        assert_eq!(ShapeDef::new("x", "clay"), read);
    }
}
