//! The `rotorgen` binary.

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    // Never a backtrace for a user: a panic is a bug, reported on one line.
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string().replace('\n', " ");
        eprintln!("error: internal error, please report: {msg}");
    }));
    match rotorgen_cli::run(std::env::args_os()) {
        Err(clap_error) => {
            let _ = clap_error.print();
            ExitCode::from(if clap_error.use_stderr() { 2 } else { 0 })
        }
        Ok(Ok(text)) => {
            let mut out = std::io::stdout().lock();
            // A closed pipe (`| head`) is not an error.
            let _ = out.write_all(text.as_bytes()).and_then(|()| out.flush());
            ExitCode::SUCCESS
        }
        Ok(Err(e)) => {
            for line in e.to_string().lines() {
                eprintln!("error: {line}");
            }
            ExitCode::FAILURE
        }
    }
}
