//! The `ringlab` command line. Errors are reported once, here. With no
//! subcommand (and the `gui` feature) it opens the explorer. Built for
//! wasm32 it is the web explorer's entry point (`scripts/build-web.sh`).

#[cfg(target_arch = "wasm32")]
fn main() {
    #[cfg(feature = "gui")]
    ringlab::app::platform::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    #[cfg(feature = "gui")]
    if std::env::args_os().len() <= 1 {
        return match ringlab::app::run_native() {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: cannot open the explorer window: {e}");
                std::process::ExitCode::FAILURE
            }
        };
    }
    ringlab_cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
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
