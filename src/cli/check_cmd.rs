//! `smush-viewer check PATH [--json]`.
use crate::validate::check_path;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Clone)]
pub struct CheckArgs {
    /// A model folder, or a directory searched for model folders.
    pub path: PathBuf,
    /// Print the report as JSON (severity, rule, file, subject, message, fix per finding).
    #[arg(long)]
    pub json: bool,
}

/// Exit code 1 when any finding is an error, 0 otherwise.
pub fn run(args: CheckArgs) -> i32 {
    let report = check_path(&args.path);
    if args.json {
        println!("{}", report.to_json());
    } else {
        print!("{}", report.to_text());
    }
    i32::from(report.has_errors())
}
