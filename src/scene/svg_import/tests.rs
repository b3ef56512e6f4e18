//! The importer's unit tests.

use super::*;

fn view(name: &str, pitch: f64, yaw: f64, text: &str) -> SvgView {
    SvgView {
        name: name.into(),
        pitch,
        yaw,
        file: format!("{name}.svg"),
        text: text.into(),
    }
}

const FRONT: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <circle id="body" cx="50" cy="60" r="30" fill="#2080f0"/>
        <rect id="hat" x="35" y="10" width="30" height="20" fill="#000000" stroke="#ff0000" stroke-width="2"/>
    </svg>"##;
const SIDE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <ellipse id="body" cx="50" cy="60" rx="20" ry="30" fill="#2080f0"/>
    </svg>"##;

#[test]
fn views_are_matched_by_id_and_placed_in_model_space() {
    let imported = import_svg_views(
        &[
            view("front", 0.0, 0.0, FRONT),
            view("side", 0.0, 90.0, SIDE),
        ],
        &ImportOptions::default(),
    )
    .unwrap();
    let scene = &imported.scene;
    assert_eq!(scene.shapes.len(), 2);
    let body = &scene.shapes[0];
    assert_eq!(body.name, "body");
    assert_eq!(body.contours.len(), 2);
    assert_eq!(
        scene.shapes[1].contours.len(),
        1,
        "the hat is only in the front view"
    );
    // The front drawing spans x 20..80, y 10..90: 80 px tall, the largest
    // extent → 2 units. It is centred on the shapes shared with the side
    // view (the body, box y 30..90), not on the hat drawn only here.
    let path = ContourPath::parse_svg(body.contours.get("front").unwrap(), true).unwrap();
    let (lo, hi) = path.segments.iter().flat_map(|c| [c.p0, c.p3]).fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(DVec2::new(p.x, p.y)), hi.max(DVec2::new(p.x, p.y))),
    );
    // Centre (50, 60) maps to 0; y up; 30 px = 0.75 units.
    assert!((lo - DVec2::new(-0.75, -0.75)).length() < 1e-3, "{lo}");
    assert!((hi - DVec2::new(0.75, 0.75)).length() < 1e-3, "{hi}");
    assert_eq!(scene.materials.len(), 2);
    assert_eq!(
        scene.shapes[1].outline,
        Some(OutlineDef {
            width: 2.0 * 2.0 / 80.0,
            color: Color::rgb(255, 0, 0),
            units: StrokeUnits::Model,
        })
    );
}

#[test]
fn editor_styles_and_matrix_transforms_are_resolved() {
    // Illustrator writes CSS classes, Inkscape style="…" attributes and matrix() transforms.
    let illustrator = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
            <defs><style>.st0{fill:#00ff00;stroke:#0000ff;stroke-width:4}</style></defs>
            <rect id="box" class="st0" x="0" y="0" width="10" height="10" transform="matrix(2 0 0 2 40 40)"/>
        </svg>"##;
    let inkscape = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
            <path id="box" style="fill:#ff0000;stroke:none" d="m 45,40 h 10 v 20 h -10 z"/>
            <circle id="dot" style="fill:#00ff00;fill-opacity:0.5" cx="10" cy="10" r="5"/>
        </svg>"##;
    let options = ImportOptions {
        origin: Origin::Page,
        scale: Scale::Factor(1.0),
        ..Default::default()
    };
    let imported = import_svg_views(
        &[
            view("front", 0.0, 0.0, illustrator),
            view("side", 0.0, 90.0, inkscape),
        ],
        &options,
    )
    .unwrap();
    let shape = &imported.scene.shapes[0];
    assert_eq!(
        shape.outline,
        Some(OutlineDef {
            width: 8.0,
            color: Color::rgb(0, 0, 255),
            units: StrokeUnits::Model,
        }),
        "width 4 scaled by 2, at 1 model unit per pixel"
    );
    let front = ContourPath::parse_svg(shape.contours.get("front").unwrap(), true).unwrap();
    let corners: Vec<_> = front.segments.iter().map(|c| (c.p0.x, c.p0.y)).collect();
    assert!(
        corners.contains(&(40.0, -40.0)) && corners.contains(&(60.0, -60.0)),
        "{corners:?}"
    );
    let colours: Vec<String> = imported
        .scene
        .materials
        .iter()
        .map(|m| m.base_color.to_string())
        .collect();
    assert_eq!(
        colours,
        ["#00ff00", "#00ff0080"],
        "the box keeps the style of the first view it is in; the dot its opacity"
    );
}

#[test]
fn styles_are_read_as_an_svg_renderer_paints_them() {
    let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
                xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100" height="100">
            <defs><circle id="dot" r="3"/></defs>
            <g id="layer1" inkscape:label="Everything">
              <path id="cup" d="M 10 10 C 10 40 40 40 40 10" fill="#ff0000" stroke="#000000" stroke-width="2"/>
              <path id="line" d="M 50 10 Q 60 30 70 10" style="fill:#ff0000;fill-opacity:0;stroke:#000000"/>
              <g id="g42" opacity="0.5"><rect id="faded" x="10" y="50" width="20" height="20" fill="#0000ff"/></g>
              <g id="Eyes_1_"><use id="pupil_1_" xlink:href="#dot" x="80" y="80" fill="#101010"/></g>
              <rect id="sketch" x="0" y="0" width="5" height="5" style="display:none"/>
              <rect id="guide" x="0" y="0" width="5" height="5" visibility="hidden"/>
            </g>
        </svg>"##;
    let imported =
        import_svg_views(&[view("front", 0.0, 0.0, svg)], &ImportOptions::default()).unwrap();
    let scene = &imported.scene;
    let names: Vec<&str> = scene.shapes.iter().map(|s| s.name.as_str()).collect();
    // The layer around everything and the made-up id g42 name nothing;
    // Illustrator's `_1_` is dropped; the <use> copy is named by the use.
    assert_eq!(names, ["cup", "line", "faded", "Eyes/pupil"]);
    assert_eq!(scene.parts, ["Eyes"]);
    assert_eq!(scene.views[0].order, names);
    let shape = |name: &str| scene.shapes.iter().find(|s| s.name == name).unwrap();
    // Open, filled and stroked: filled to its chord, its stroke open.
    let cup = shape("cup");
    assert!(!cup.closed && cup.open_fill && cup.outline.is_some());
    // An invisible fill is no fill: an open stroke.
    let line = shape("line");
    assert!(!line.closed && !line.open_fill);
    let material = |name: &str| {
        scene
            .materials
            .iter()
            .find(|m| m.name == shape(name).material)
            .unwrap()
            .base_color
    };
    assert_eq!(
        material("line"),
        Color::rgb(0, 0, 0),
        "a stroke takes the stroke colour"
    );
    // The group's opacity multiplies the fill's.
    assert_eq!(material("faded").a, 128);
    let warned = |what: &str| imported.warnings.iter().any(|w| w.contains(what));
    assert!(
        warned("\"sketch\", which is not shown (display:none)"),
        "{:?}",
        imported.warnings
    );
    assert!(
        warned("\"guide\", which is not shown (visibility:hidden)"),
        "{:?}",
        imported.warnings
    );
}

#[test]
fn colours_get_readable_distinct_names() {
    let mut materials = Vec::new();
    assert_eq!(
        material_for(Color::rgb(30, 100, 30), &mut materials),
        "dark_green"
    );
    assert_eq!(
        material_for(Color::rgb(35, 95, 35), &mut materials),
        "dark_green_2"
    );
    assert_eq!(
        material_for(Color::rgb(30, 100, 30), &mut materials),
        "dark_green"
    );
    assert_eq!(
        material_for(Color::rgb(250, 250, 250), &mut materials),
        "white"
    );
}
