//! The command line (clap). Exit codes: 0 success, 1 some input failed (the rest were still
//! rendered), 2 no usable GPU adapter or bad arguments.
mod check_cmd;
mod matl_cmd;
mod render_cmd;
mod stage_opt;
mod validate_cmd;
mod view_cmd;

pub use render_cmd::{camera_for, output_name, settings_for, RenderArgs, ShadingArgs};

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "smush-viewer",
    version,
    about = "Viewer and material editor for Super Smash Bros. Ultimate models"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Render models (or the built-in demo scene) to PNG files, headless.
    Render(render_cmd::RenderArgs),
    /// Validate WGSL shaders with naga (all back ends, bindings); exit code 1 on any error.
    ValidateShaders(validate_cmd::ValidateArgs),
    /// Open the interactive viewer and live material editor.
    View(view_cmd::ViewArgs),
    /// Check model folders against the game's program table (exit 1 when there are errors).
    Check(check_cmd::CheckArgs),
    /// Export or import materials as ssbh_data_json JSON.
    #[command(subcommand)]
    Matl(matl_cmd::MatlCommand),
}

pub fn main() -> i32 {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    match cli.command {
        Command::Render(args) => render_cmd::run(args),
        Command::ValidateShaders(args) => validate_cmd::run(args),
        Command::View(args) => view_cmd::run(args),
        Command::Check(args) => check_cmd::run(args),
        Command::Matl(cmd) => matl_cmd::run(cmd),
    }
}

/// The `render` arguments a plain `smush-viewer render -o out.png --width W --height H` gets:
/// lets other front ends and tests frame a scene exactly as `render` does.
pub fn render_args(width: u32, height: u32) -> RenderArgs {
    RenderArgs::new(width, height)
}
