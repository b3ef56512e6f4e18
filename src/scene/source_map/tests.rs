//! The source map's unit tests.

use super::*;

const DOC: &str = r##"#![enable(implicit_some)]
// a comment
(
    version: 1,
    views: [ (name: "front", pitch: 0.0, yaw: 0.0), /* inline */
             (name: "side", pitch: -1e3, yaw: 90) ],
    shapes: [
        (name: "a", outline: Some((width: 2.0, color: "#000000")),
         contours: { "front": "M 0 0 L 1 0 Z", "side": r"M 0 0" }),
    ],
)"##;

#[test]
fn positions_of_nested_values() {
    let map = SourceMap::new(DOC);
    let cases: [(SourcePath, (usize, usize)); 5] = [
        (vec![PathKey::Field("version")], (4, 14)),
        (
            vec![
                PathKey::Field("views"),
                PathKey::Index(1),
                PathKey::Field("pitch"),
            ],
            (6, 36),
        ),
        (
            vec![
                PathKey::Field("shapes"),
                PathKey::Index(0),
                PathKey::Field("outline"),
                PathKey::Field("width"),
            ],
            (8, 43),
        ),
        (
            vec![
                PathKey::Field("shapes"),
                PathKey::Index(0),
                PathKey::Field("contours"),
                PathKey::Key("side".into()),
            ],
            (9, 56),
        ),
        // Deeper than the document: the deepest value found.
        (
            vec![
                PathKey::Field("views"),
                PathKey::Index(0),
                PathKey::Field("nothing"),
            ],
            (5, 14),
        ),
    ];
    for (path, expected) in cases {
        assert_eq!(
            map.position(&path),
            Some(expected),
            "{}",
            describe_path(&path)
        );
    }
}

#[test]
fn the_innermost_value_at_a_position_is_found() {
    let map = SourceMap::new(DOC);
    // Column 35 is the space before the value, as RON reports some errors.
    let path = map.path_at(6, 35);
    assert_eq!(describe_path(&path), "views[1].pitch");
    assert_eq!(
        describe_path(&map.path_at(9, 60)),
        "shapes[0].contours[\"side\"]"
    );
    assert!(map.path_at(1, 1).is_empty());
}

#[test]
fn absurdly_deep_nesting_yields_no_positions_instead_of_overflowing() {
    let deep = "[".repeat(100_000);
    let map = SourceMap::new(&deep);
    assert_eq!(map.position(&[PathKey::Index(0)]), None);
    assert!(map.path_at(1, 5).is_empty());
}

#[test]
fn describe_path_reads_like_an_accessor() {
    let path = vec![
        PathKey::Field("shapes"),
        PathKey::Index(3),
        PathKey::Field("contours"),
        PathKey::Key("top".into()),
    ];
    assert_eq!(describe_path(&path), "shapes[3].contours[\"top\"]");
}

#[test]
fn no_cut_of_a_document_makes_the_scanner_fail() {
    // A file cut anywhere (a sync tool, a full disk): `#![en` used to index
    // past the end. Every prefix, at every character boundary.
    let text = include_str!("../../../assets/scenes/turtle.scene.ron");
    for end in (0..=text.len()).filter(|&e| text.is_char_boundary(e)) {
        let map = SourceMap::new(&text[..end]);
        let _ = map.path_at(1, 1);
        let _ = map.position(&[PathKey::Field("shapes"), PathKey::Index(0)]);
    }
    for cut in [
        "#![en",
        "#!",
        "#![enable(",
        "r#\"",
        "\"\\",
        "/*",
        "(a: r##\"x\"#",
    ] {
        let _ = SourceMap::new(cut).path_at(1, 1);
    }
}
