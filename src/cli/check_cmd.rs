//! `smush-viewer check PATH [--json]`.
use crate::validate::check_path_with;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Clone)]
pub struct CheckArgs {
    /// A model folder, or a directory searched for model folders.
    pub path: PathBuf,
    /// Print the report as JSON (severity, rule, file, subject, message, fix per finding).
    #[arg(long)]
    pub json: bool,
    /// Also check this animation against each model: tracks naming bones, mesh objects or
    /// materials the model lacks (repeatable).
    #[arg(long, value_name = "FILE.nuanmb")]
    pub anim: Vec<PathBuf>,
}

/// Exit code 1 when any finding is an error, 0 otherwise.
pub fn run(args: CheckArgs) -> i32 {
    let report = check_path_with(&args.path, &args.anim);
    if args.json {
        println!("{}", report.to_json());
    } else {
        print!("{}", report.to_text());
    }
    i32::from(report.has_errors())
}
