//! The one error type of the command line: every command returns
//! `Result<(), CliError>` and uses `?`; [`exit`] prints the message and
//! turns it into the exit code (2 bad input, 1 anything else).

use crate::scene::SceneErrors;
use std::fmt;
use std::process::ExitCode;

/// Why a command failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CliError {
    /// Bad input — a scene, an SVG file, an argument: exit code 2.
    Input(String),
    /// Anything else — the file system, the renderer: exit code 1.
    Failed(String),
}

impl CliError {
    /// Bad input to `relief COMMAND`: `relief COMMAND: MESSAGE`.
    pub fn usage(command: &str, message: impl fmt::Display) -> Self {
        Self::Input(format!("relief {command}: {message}"))
    }

    /// A failure of `relief COMMAND`: `relief COMMAND: MESSAGE`.
    pub fn failed(command: &str, message: impl fmt::Display) -> Self {
        Self::Failed(format!("relief {command}: {message}"))
    }

    /// The exit code that says what went wrong.
    pub fn code(&self) -> ExitCode {
        match self {
            Self::Input(_) => ExitCode::from(2),
            Self::Failed(_) => ExitCode::FAILURE,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Self::Input(m) | Self::Failed(m) => f.write_str(m),
        }
    }
}

/// A scene's problems are bad input; they name their file and line.
impl From<SceneErrors> for CliError {
    fn from(errors: SceneErrors) -> Self {
        Self::Input(errors.to_string())
    }
}

/// The result of a command.
pub type CliResult = Result<(), CliError>;

/// Prints the error, if any, on standard error; the exit code.
pub fn exit(result: CliResult) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("{error}");
            error.code()
        }
    }
}

/// The message a panic carries (`panic!("…")` gives a `String` or a
/// `&str`), or "no message".
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or("no message")
}

/// Replaces Rust's panic report with a short one: a panic is a bug in
/// Relief, not something the user did, and a backtrace is for its
/// developers (printed only when `RUST_BACKTRACE` asks for it).
pub fn install_panic_message() {
    std::panic::set_hook(Box::new(|info| {
        let message = panic_message(info.payload());
        let place = info
            .location()
            .map_or_else(String::new, |l| format!(" at {}:{}", l.file(), l.line()));
        eprintln!(
            "relief: internal error (a bug in Relief, not in your files): {message}{place}\n\
             Files are written atomically, so none was left half written. Please report \
             this with the command and its input."
        );
        let wanted = std::env::var_os("RUST_BACKTRACE").is_some_and(|v| v != "0");
        if wanted {
            eprintln!("{}", std::backtrace::Backtrace::force_capture());
        }
    }));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_input_exits_2_and_other_failures_1() {
        let input = CliError::usage("render", "--orbit needs at least 1 frame");
        assert_eq!(
            input.to_string(),
            "relief render: --orbit needs at least 1 frame"
        );
        assert_eq!(input.code(), ExitCode::from(2));
        assert_eq!(
            CliError::failed("render", "no adapter").code(),
            ExitCode::FAILURE
        );
        assert_eq!(exit(Ok(())), ExitCode::SUCCESS);
    }

    #[test]
    fn a_panics_message_is_read_whether_formatted_or_literal() {
        let quiet = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let formatted = std::panic::catch_unwind(|| panic!("boom {}", 1)).unwrap_err();
        let literal = std::panic::catch_unwind(|| panic!("plain")).unwrap_err();
        let other = std::panic::catch_unwind(|| std::panic::panic_any(7u8)).unwrap_err();
        std::panic::set_hook(quiet);
        assert_eq!(panic_message(&*formatted), "boom 1");
        assert_eq!(panic_message(&*literal), "plain");
        assert_eq!(panic_message(&*other), "no message");
    }
}
