//! `relief`: the command line (see `relief --help`).

fn main() -> std::process::ExitCode {
    relief::cli::run(std::env::args_os())
}
