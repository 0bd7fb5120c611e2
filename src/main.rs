//! The `seatrial` binary: everything lives in the library; this only removes
//! half-written files on SIGINT/SIGTERM and maps the outcome to the process
//! exit status.

fn main() -> std::process::ExitCode {
    seatrial::report::atomic::install_signal_cleanup();
    std::process::ExitCode::from(seatrial::cli::main_with_args(std::env::args_os()))
}
