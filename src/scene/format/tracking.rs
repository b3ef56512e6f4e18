//! The scene's `tracking` section: how face tracking (`relief live`)
//! drives the model. Every field has a default, and a scene without the
//! section is driven by [`TrackingDef::default`] plus the parameters found
//! by name (see `docs/live.md`).

use super::*;

/// How a tracked face drives the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackingDef {
    /// The head's yaw, pitch and roll. Default: see [`HeadBindingDef`].
    #[serde(default, skip_serializing_if = "HeadBindingDef::is_default")]
    pub head: HeadBindingDef,
    /// Blend shapes and features → parameters. Default: none listed, and
    /// then the scene's parameters named `blink`, `mouth_open`, `smile`
    /// and `mouth_wide` follow the usual names (docs/live.md).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<ParameterBindingDef>,
    /// The filter of the head's angles (degrees) where an angle names none
    /// of its own. Default:
    /// `OneEuro(min_cutoff: 1.0, beta: 0.02, derivative_cutoff: 1.0)`.
    #[serde(default, skip_serializing_if = "SmoothingDef::is_default")]
    pub smoothing: SmoothingDef,
    /// The filter of the parameter bindings (values of about 0 to 1, which
    /// move faster: a blink) that name none of their own. Default:
    /// `OneEuro(min_cutoff: 3.0, beta: 1.5, derivative_cutoff: 1.0)`.
    #[serde(
        default = "SmoothingDef::parameter_default",
        skip_serializing_if = "SmoothingDef::is_parameter_default"
    )]
    pub parameter_smoothing: SmoothingDef,
    /// What happens when the tracker goes quiet. Default: see [`LossDef`].
    #[serde(default, skip_serializing_if = "LossDef::is_default")]
    pub loss: LossDef,
}

impl Default for TrackingDef {
    fn default() -> Self {
        Self {
            head: HeadBindingDef::default(),
            parameters: Vec::new(),
            smoothing: SmoothingDef::default(),
            parameter_smoothing: SmoothingDef::parameter_default(),
            loss: LossDef::default(),
        }
    }
}

/// Where the head's angles go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadBindingDef {
    /// A part (group path in `parts`) turned by the head, relative to its
    /// parent; `None`: the model's orientation (and roll). Default: `None`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub part: Option<String>,
    /// Head yaw (degrees) → yaw. Default: ±90° → ±90°.
    #[serde(
        default = "AxisBindingDef::wide",
        skip_serializing_if = "AxisBindingDef::is_wide"
    )]
    pub yaw: AxisBindingDef,
    /// Head pitch → pitch. Default: ±90° → ±90°.
    #[serde(
        default = "AxisBindingDef::wide",
        skip_serializing_if = "AxisBindingDef::is_wide"
    )]
    pub pitch: AxisBindingDef,
    /// Head roll → roll. Default: ±90° → ±90°.
    #[serde(
        default = "AxisBindingDef::wide",
        skip_serializing_if = "AxisBindingDef::is_wide"
    )]
    pub roll: AxisBindingDef,
}

impl Default for HeadBindingDef {
    fn default() -> Self {
        Self {
            part: None,
            yaw: AxisBindingDef::wide(),
            pitch: AxisBindingDef::wide(),
            roll: AxisBindingDef::wide(),
        }
    }
}

impl HeadBindingDef {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// One head angle's map: degrees in, degrees out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisBindingDef {
    /// The tracker's degrees mapped to the ends of `output`. Default: (−90, 90).
    #[serde(default = "wide_range")]
    pub input: (f64, f64),
    /// The model's degrees (the orientation range still clamps). Default: (−90, 90).
    #[serde(default = "wide_range")]
    pub output: (f64, f64),
    /// Turn the other way. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub invert: bool,
    /// Off: the angle is not tracked. Default: true.
    #[serde(default = "yes", skip_serializing_if = "Clone::clone")]
    pub enabled: bool,
    /// This angle's own filter. Default: the section's `smoothing`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<SmoothingDef>,
}

fn wide_range() -> (f64, f64) {
    (-90.0, 90.0)
}

fn yes() -> bool {
    true
}

impl AxisBindingDef {
    /// ±90° → ±90°, enabled, the section's smoothing.
    pub fn wide() -> Self {
        Self {
            input: wide_range(),
            output: wide_range(),
            invert: false,
            enabled: true,
            smoothing: None,
        }
    }

    fn is_wide(&self) -> bool {
        *self == Self::wide()
    }
}

/// A tracked value driving a parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterBindingDef {
    /// The scene's parameter.
    pub parameter: String,
    /// The blend shape or feature read (VMC's blend name, `blink`, `eye_l`,
    /// `mouth_open`, … for OpenSeeFace), any case.
    pub source: String,
    /// The tracker's values mapped to the ends of `output`. Default: (0, 1).
    #[serde(default = "unit_range")]
    pub input: (f64, f64),
    /// The parameter's values. Default: from its rest to its max.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub output: Option<(f64, f64)>,
    /// Map the input's low end to the output's high one. Default: false.
    #[serde(default, skip_serializing_if = "is_false")]
    pub invert: bool,
    /// This binding's own filter. Default: the section's `smoothing`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<SmoothingDef>,
}

fn unit_range() -> (f64, f64) {
    (0.0, 1.0)
}

/// A smoothing filter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SmoothingDef {
    /// The one-euro filter ([`crate::math::one_euro`]).
    OneEuro {
        /// Cut-off when still, Hz, > 0. Default: 1 (the head's; 3 for parameters).
        #[serde(default = "default_min_cutoff")]
        min_cutoff: f64,
        /// Cut-off added per unit/s of speed, ≥ 0. Default: 0.02 (1.5 for parameters).
        #[serde(default = "default_beta")]
        beta: f64,
        /// The speed's own cut-off, Hz, > 0. Default: 1.
        #[serde(default = "default_derivative_cutoff")]
        derivative_cutoff: f64,
    },
    /// The values as they arrive.
    Off,
}

fn default_min_cutoff() -> f64 {
    1.0
}
fn default_beta() -> f64 {
    0.02
}
fn default_derivative_cutoff() -> f64 {
    1.0
}

impl Default for SmoothingDef {
    fn default() -> Self {
        SmoothingDef::OneEuro {
            min_cutoff: default_min_cutoff(),
            beta: default_beta(),
            derivative_cutoff: default_derivative_cutoff(),
        }
    }
}

impl SmoothingDef {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// The parameters' default filter.
    pub fn parameter_default() -> Self {
        SmoothingDef::OneEuro {
            min_cutoff: 3.0,
            beta: 1.5,
            derivative_cutoff: 1.0,
        }
    }

    fn is_parameter_default(&self) -> bool {
        *self == Self::parameter_default()
    }

    /// The filter's settings; `None` when off.
    pub fn settings(&self) -> Option<crate::math::one_euro::OneEuroSettings> {
        match *self {
            SmoothingDef::OneEuro {
                min_cutoff,
                beta,
                derivative_cutoff,
            } => Some(crate::math::one_euro::OneEuroSettings {
                min_cutoff,
                beta,
                derivative_cutoff,
            }),
            SmoothingDef::Off => None,
        }
    }
}

/// Tracking loss: the last pose is held, then eased to rest.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LossDef {
    /// Seconds without a packet before the pose starts easing, ≥ 0. Default: 0.5.
    #[serde(default = "default_hold")]
    pub hold: f64,
    /// Seconds the ease to rest takes, ≥ 0. Default: 1.
    #[serde(default = "default_ease")]
    pub ease: f64,
}

fn default_hold() -> f64 {
    0.5
}
fn default_ease() -> f64 {
    1.0
}

impl Default for LossDef {
    fn default() -> Self {
        Self {
            hold: default_hold(),
            ease: default_ease(),
        }
    }
}

impl LossDef {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}
