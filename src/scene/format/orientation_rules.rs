//! Where the model turns and what the artist says of it there: the
//! orientation range, and the overlap and visibility rules.

use super::*;

/// Where the model can be turned.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum RangeDef {
    /// The drawn views (and their mirrors in a symmetric model): pitch
    /// from the lowest to the highest, yaw over the shortest arc holding
    /// them all (views at a pole count for pitch only), each widened by
    /// `margin` degrees.
    Drawn {
        /// Degrees added on every side, ≥ 0.
        margin: f64,
    },
    /// Every orientation: derived views everywhere.
    Everywhere,
    /// Explicit limits in degrees: pitch min ≤ max within [−90, 90]; yaw
    /// from `yaw.0` increasing to `yaw.1` (which may pass ±180: `(150.0,
    /// 210.0)` is the back).
    Limits {
        /// (min, max).
        pitch: (f64, f64),
        /// (from, to), going up.
        yaw: (f64, f64),
    },
}

/// The margin of the default range, degrees.
pub const DEFAULT_RANGE_MARGIN: f64 = 20.0;

impl Default for RangeDef {
    fn default() -> Self {
        Self::Drawn {
            margin: DEFAULT_RANGE_MARGIN,
        }
    }
}

impl RangeDef {
    pub(super) fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Where order swaps between views happen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SwapPlacement {
    /// Where the blended depths cross.
    #[default]
    Crossing,
    /// Where the two overlap least along the edge of the orientation space.
    LeastOverlap,
}

impl SwapPlacement {
    pub(super) fn is_crossing(&self) -> bool {
        *self == SwapPlacement::Crossing
    }
}

/// A region of orientation space, drawn on the pitch–yaw map.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum RegionDef {
    /// Every orientation.
    #[default]
    Everywhere,
    /// Inside a polygon of `(yaw, pitch)` vertices in degrees; an edge goes
    /// the short way round in yaw, so a polygon may cross the ±180° seam.
    Polygon(Vec<(f64, f64)>),
}

impl RegionDef {
    fn is_everywhere(&self) -> bool {
        *self == RegionDef::Everywhere
    }
}

/// "`above` is drawn over `below`" wherever `region` holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverlapDef {
    /// The shape (or group) drawn over.
    pub above: String,
    /// The shape (or group) drawn under.
    pub below: String,
    /// Where the rule holds. Default: `Everywhere`.
    #[serde(default, skip_serializing_if = "RegionDef::is_everywhere")]
    pub region: RegionDef,
}

/// A visibility rule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum VisibilityDef {
    /// `target` (a shape, or every shape of a group) is shown exactly where
    /// its `Shown` regions hold, whatever its drawings say.
    Shown {
        /// Shape name or group path.
        target: String,
        /// Where it shows.
        region: RegionDef,
    },
    /// `target` is hidden wherever `region` holds (over any `Shown`).
    Hidden {
        /// Shape name or group path.
        target: String,
        /// Where it hides.
        region: RegionDef,
    },
}
