//! Group paths: a shape's `groups` joined by `/` (`"Head/RightEye"`).

use super::format::ShapeDef;

/// The path of the `depth` outermost groups of `groups`, joined by `/`.
pub fn group_path(groups: &[String], depth: usize) -> String {
    groups[..depth.min(groups.len())].join("/")
}

/// Every group path of `shapes` (`Head`, `Head/RightEye`, …), outer paths
/// first, in the order the shapes name them.
pub fn group_paths(shapes: &[ShapeDef]) -> Vec<String> {
    let mut paths: Vec<String> = Vec::new();
    for shape in shapes {
        for depth in 1..=shape.groups.len() {
            let path = group_path(&shape.groups, depth);
            if !paths.contains(&path) {
                paths.push(path);
            }
        }
    }
    paths
}
