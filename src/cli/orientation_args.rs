//! `--pitch`, `--yaw` and `--roll`: the option groups that give the
//! orientation a command poses the model at, and [`Angles`], those values
//! checked.

use super::error::CliError;
use crate::math::orientation::Orientation;
use clap::Args;

/// `--pitch`, shared by `render` and `pose` (`export` takes `--pitches`).
#[derive(Args, Debug, Clone, Copy)]
pub struct PitchArg {
    /// Pitch in degrees, in [-90, 90]; positive looks from above.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub pitch: f64,
}

/// `--yaw` and `--roll`, shared by `render`, `pose` and `export`.
#[derive(Args, Debug, Clone, Copy)]
pub struct YawRollArgs {
    /// Yaw in degrees; 0 is the front, 90 looks from +x (with `render
    /// --orbit` or `export`, the yaw of the first frame).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub yaw: f64,
    /// Roll in degrees about the view axis: the picture (or `pose`'s points,
    /// about the model origin) turns counter-clockwise by R, a head tilting
    /// to its right.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub roll: f64,
}

/// `--pitch`, `--yaw` and `--roll`.
#[derive(Args, Debug, Clone, Copy)]
pub struct OrientationArgs {
    #[command(flatten)]
    pitch: PitchArg,
    #[command(flatten)]
    yaw_roll: YawRollArgs,
}

impl OrientationArgs {
    /// The angles given, checked (see [`Angles::checked`]).
    pub fn angles(&self, command: &str) -> Result<Angles, CliError> {
        Angles::checked(command, self.pitch.pitch, self.yaw_roll)
    }
}

/// A checked orientation and roll, in degrees as given.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Angles {
    /// Pitch, degrees in [-90, 90].
    pub pitch: f64,
    /// Yaw, degrees.
    pub yaw: f64,
    /// Roll, degrees.
    pub roll: f64,
}

impl Angles {
    /// `pitch` with `--yaw` and `--roll`, or a usage error of `command`
    /// naming the first option that is not a number (or a pitch outside
    /// [-90, 90]).
    pub fn checked(command: &str, pitch: f64, yaw_roll: YawRollArgs) -> Result<Self, CliError> {
        let YawRollArgs { yaw, roll } = yaw_roll;
        if !roll.is_finite() {
            return Err(CliError::usage(
                command,
                format!("--roll {roll} is not a finite number"),
            ));
        }
        if !pitch.is_finite() || !(-90.0..=90.0).contains(&pitch) {
            return Err(CliError::usage(
                command,
                format!("--pitch {pitch} is outside [-90, 90]"),
            ));
        }
        if !yaw.is_finite() {
            return Err(CliError::usage(
                command,
                format!("--yaw {yaw} is not a finite number"),
            ));
        }
        Ok(Self { pitch, yaw, roll })
    }

    /// The pitch and yaw as an orientation.
    pub fn orientation(&self) -> Orientation {
        Orientation::from_degrees(self.pitch, self.yaw)
    }

    /// The orientation at `yaw` degrees instead, at this pitch.
    pub fn at_yaw(&self, yaw: f64) -> Orientation {
        Orientation::from_degrees(self.pitch, yaw)
    }

    /// The roll in radians.
    pub fn roll_radians(&self) -> f64 {
        self.roll.to_radians()
    }
}
