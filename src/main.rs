//! The `ringlab` command line. Errors are reported once, here.

fn main() -> std::process::ExitCode {
    ringlab_cli::main()
}

mod ringlab_cli {
    pub fn main() -> std::process::ExitCode {
        match ringlab::cli::run_cli(std::env::args_os()) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e:#}");
                std::process::ExitCode::FAILURE
            }
        }
    }
}
