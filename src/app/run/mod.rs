//! Running the solver for the explorer: the job protocol and its driver
//! ([`job`]), the runner that starts, streams and cancels jobs ([`runner`]),
//! a finished run ([`run_result`]) and the app's state as JSON ([`status`]).

pub mod job;
pub mod run_result;
pub mod runner;
pub mod status;
