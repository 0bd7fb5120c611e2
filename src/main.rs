//! The `seatrial` binary: everything lives in the library; this only maps the
//! outcome to the process exit status.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(seatrial::cli::main_with_args(std::env::args_os()))
}
