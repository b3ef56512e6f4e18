//! Parameters that drive the angles of part turns, as Live2D's angle
//! parameters drive its deformers.

use super::PartTurn;

/// Which angle of a part's turn a parameter drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TurnChannel {
    /// The pitch offset.
    Pitch,
    /// The yaw offset.
    Yaw,
    /// The roll.
    Roll,
}

/// A parameter driving one angle of a part's turn, as Live2D's angle
/// parameters drive its deformers: the angle gains `scale` × the value,
/// in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnBinding {
    /// Index of the parameter.
    pub parameter: usize,
    /// Index of the part.
    pub part: usize,
    /// The angle driven.
    pub channel: TurnChannel,
    /// Degrees per unit of the parameter.
    pub scale: f64,
}

/// `turns` with every binding's angle added at parameter `values` (a
/// missing or non-finite value adds nothing), written into `out`. A bound
/// part must be among `turns` (a zero turn holds its pivot).
pub fn bound_turns(
    turns: &[PartTurn],
    bindings: &[TurnBinding],
    values: &[f64],
    out: &mut Vec<PartTurn>,
) {
    out.clear();
    out.extend_from_slice(turns);
    for binding in bindings {
        let Some(&value) = values.get(binding.parameter).filter(|v| v.is_finite()) else {
            continue;
        };
        let Some(turn) = out.iter_mut().find(|t| t.part == binding.part) else {
            continue;
        };
        let angle = (binding.scale * value).to_radians();
        match binding.channel {
            TurnChannel::Pitch => turn.pitch += angle,
            TurnChannel::Yaw => turn.yaw += angle,
            TurnChannel::Roll => turn.roll += angle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec3;

    #[test]
    fn a_bound_parameter_adds_its_scaled_value_to_the_parts_angle() {
        let turn = PartTurn::new(3, [0.1, 0.2, 0.0], DVec3::ZERO);
        let bindings = [
            TurnBinding {
                parameter: 1,
                part: 3,
                channel: TurnChannel::Yaw,
                scale: 30.0,
            },
            TurnBinding {
                parameter: 0,
                part: 3,
                channel: TurnChannel::Roll,
                scale: -10.0,
            },
        ];
        let mut out = Vec::new();
        bound_turns(&[turn], &bindings, &[0.5, -1.0], &mut out);
        assert!((out[0].yaw - (0.2 - 30f64.to_radians())).abs() < 1e-12);
        assert!((out[0].roll - (-5f64).to_radians()).abs() < 1e-12);
        assert_eq!(out[0].pitch, 0.1);
        bound_turns(&[turn], &bindings, &[f64::NAN], &mut out);
        assert_eq!(out[0], turn, "NaN and missing values add nothing");
    }
}
