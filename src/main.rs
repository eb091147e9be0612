//! `shadecheck`: parses arguments, calls the libraries, prints, picks an exit code. No logic of its own.

mod cli;

use std::process::ExitCode;

use clap::Parser;
use grade::Exit;

fn main() -> ExitCode {
    let args = match cli::Args::try_parse() {
        Ok(args) => args,
        Err(error) => {
            let _ = error.print();
            // --help and --version are answers; anything else is a command the tool could not run.
            return if error.use_stderr() { Exit::ToolFailed } else { Exit::Passed }.into();
        }
    };
    match cli::run(args) {
        Ok(exit) => exit.into(),
        Err(error) => {
            eprintln!("error: {error}");
            // A cause whose text the message already quotes would only repeat it.
            let mut said = error.to_string();
            for cause in error.chain().skip(1) {
                let cause = cause.to_string();
                if !said.contains(&cause) {
                    eprintln!("  caused by: {cause}");
                    said.push_str(&cause);
                }
            }
            // Rejections and failures are results, never errors: an error is always the tool's.
            Exit::ToolFailed.into()
        }
    }
}
