//! Where "`behind` before `front`" acts among the sorted units: the level
//! at which two shapes' paths through the parts part, and their units there.

use super::{PaintOrder, Unit};

/// A sorted level's constraint: unit `behind` before unit `front` at `level`
/// (0: the top level, 1 + p: inside part p).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LevelConstraint {
    /// The level.
    pub level: usize,
    /// Drawn first.
    pub behind: Unit,
    /// Drawn after.
    pub front: Unit,
}

impl PaintOrder {
    /// Where "`behind` before `front`" acts: the level at which the two
    /// shapes' paths through the parts part, and the unit of each there.
    /// `None` for a shape with itself, or two shapes inside one part chain
    /// that cannot be told apart (never, for distinct shapes).
    pub fn level_constraint(&self, behind: usize, front: usize) -> Option<LevelConstraint> {
        if behind == front {
            return None;
        }
        let a = self.unit_path(behind);
        let b = self.unit_path(front);
        let split = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
        let (Some(&behind), Some(&front)) = (a.get(split), b.get(split)) else {
            return None;
        };
        let level = match split {
            0 => 0,
            n => match a[n - 1] {
                Unit::Part(p) => p + 1,
                Unit::Shape(_) => return None,
            },
        };
        Some(LevelConstraint {
            level,
            behind,
            front,
        })
    }

    /// The units from the top level down to shape `s`: its parts, outermost
    /// first, then the shape.
    fn unit_path(&self, s: usize) -> Vec<Unit> {
        let mut path = vec![Unit::Shape(s)];
        let mut part = self.shape_parts.get(s).copied().flatten();
        for _ in 0..=self.part_parents.len() {
            let Some(p) = part else { break };
            path.push(Unit::Part(p));
            part = self.part_parents.get(p).copied().flatten();
        }
        path.reverse();
        path
    }
}
