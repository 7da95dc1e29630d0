//! The command line (clap). Exit codes: 0 success, 1 some input failed (the rest were still
//! rendered) or nothing the user asked for was produced, 2 no usable GPU adapter or bad
//! arguments, 101 an internal error outside any input (a bug).
//!
//! Errors are one line on stderr (no colour when stderr is not a terminal); `-v` adds the
//! debug log with full parser traces.
mod anim_opt;
mod batch;
mod check_cmd;
pub mod error;
mod logging;
mod matl_cmd;
mod output;
mod pipeline;
pub mod profile;
mod render_cmd;
mod render_run;
mod stage_opt;
mod texture_cmd;
mod validate_cmd;
mod view_cmd;

pub use crate::scene::command_line::render_command;
pub use render_cmd::{camera_for, output_name, settings_for, RenderArgs, ShadingArgs};

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "smush-viewer",
    version,
    about = "Viewer and material editor for Super Smash Bros. Ultimate models"
)]
pub struct Cli {
    /// More log output: -v this tool's debug log (full error traces), -vv everything.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    pub verbose: u8,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Render models (or the built-in demo scene) to PNG files, headless.
    Render(Box<render_cmd::RenderArgs>),
    /// Validate WGSL shaders with naga (all back ends, bindings); exit code 1 on any error.
    ValidateShaders(validate_cmd::ValidateArgs),
    /// Open the interactive viewer and live material editor.
    View(view_cmd::ViewArgs),
    /// Check model folders against the game's program table (exit 1 when there are errors).
    Check(check_cmd::CheckArgs),
    /// Export or import materials as ssbh_data_json JSON.
    #[command(subcommand)]
    Matl(matl_cmd::MatlCommand),
    /// Write one mip of one layer of a texture (.nutexb) as a PNG, and print its format.
    Texture(texture_cmd::TextureArgs),
}

pub fn main() -> i32 {
    crate::gpu::context::quiet_headless_env();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            logging::init(0);
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    logging::init(cli.verbose);
    install_panic_hook();
    let command = cli.command;
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| dispatch(command))) {
        Ok(code) => code,
        Err(payload) => {
            let msg = crate::load::error::panic_message(payload.as_ref());
            eprintln!("error: internal error: {msg} (a bug; please report it with the input)");
            101
        }
    }
}

fn dispatch(command: Command) -> i32 {
    match command {
        Command::Render(args) => render_cmd::run(*args),
        Command::ValidateShaders(args) => validate_cmd::run(args),
        Command::View(args) => view_cmd::run(args),
        Command::Check(args) => check_cmd::run(args),
        Command::Matl(cmd) => matl_cmd::run(cmd),
        Command::Texture(args) => texture_cmd::run(args),
    }
}

/// Panics are caught and reported as one error line (per input in a batch); the hook only
/// logs where it happened, at debug level (`-v`).
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        log::debug!("panic: {info}");
    }));
}

/// The `render` arguments a plain `smush-viewer render -o out.png --width W --height H` gets:
/// lets other front ends and tests frame a scene exactly as `render` does.
pub fn render_args(width: u32, height: u32) -> RenderArgs {
    RenderArgs::new(width, height)
}
