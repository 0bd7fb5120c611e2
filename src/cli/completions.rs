//! `seatrial completions`: a shell completion script.

use super::*;

pub(super) fn completions(shell: clap_complete::Shell) -> u8 {
    use clap::CommandFactory;
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "seatrial", &mut script);
    raw_status(&script)
}
