//! `smush-viewer validate-shaders [DIR] [--json]`: naga validation of every WGSL file, the
//! binding check against the renderer's layouts, and the SPIR-V, MSL, HLSL and GLSL back ends
//! for every entry point. No GPU needed. Exit code 0 = all good, 1 = any error.
use crate::gpu::shaders::builtin_set;
use crate::render::interfaces::pipeline_interfaces;
use crate::validate::shaders::{default_capabilities, ShaderSet};
use crate::validate::{validate_set, Checks, Report};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct ValidateArgs {
    /// Folder of .wgsl files. Files named as in shaders/ (common, model, bloom, post) replace
    /// the built-in ones and are composed the way the renderer composes them; any other .wgsl
    /// is validated on its own. Default: the built-in shaders.
    pub dir: Option<PathBuf>,
    /// Print a machine-readable report (JSON) on stdout instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: ValidateArgs) -> i32 {
    let builtin = builtin_set();
    let set = match &args.dir {
        Some(dir) => match ShaderSet::from_dir(dir, &builtin) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: {e}");
                return 1;
            }
        },
        None => builtin,
    };
    let strict_bindings = args.dir.is_none();
    let report = match on_big_stack(move || {
        let interfaces = pipeline_interfaces();
        validate_set(
            &set,
            default_capabilities(),
            &Checks {
                backends: true,
                pipelines: &interfaces,
                strict_bindings,
            },
        )
    }) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    if args.json {
        match serde_json::to_string_pretty(&report) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: writing the report: {e}");
                return 1;
            }
        }
    } else {
        print_text(&report);
    }
    if report.ok {
        0
    } else {
        1
    }
}

/// Stack for naga: [`crate::validate::wgsl_guard`] keeps expressions small enough for 2 MiB;
/// the margin covers naga versions that need more per level.
const VALIDATION_STACK: usize = 64 << 20;

/// Runs `f` on a thread with [`VALIDATION_STACK`] of stack; a panic in naga is an error (its
/// panic message: a panic payload has no error type).
fn on_big_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> Result<T, String> {
    let handle = std::thread::Builder::new()
        .name("validate-shaders".into())
        .stack_size(VALIDATION_STACK)
        .spawn(f)
        .map_err(|e| format!("cannot start the validation thread: {e}"))?;
    handle.join().map_err(|p| {
        format!(
            "internal error in shader validation: {}",
            crate::load::error::panic_message(p.as_ref())
        )
    })
}

fn print_text(report: &Report) {
    for m in &report.modules {
        let files = m.files.join(" + ");
        if let Some(why) = &m.skipped {
            println!("skipped {} ({files}): {why}", m.name);
            continue;
        }
        if m.errors.is_empty() {
            let backends = if m.backends.is_empty() {
                String::new()
            } else {
                format!(
                    "; SPIR-V, MSL, HLSL, GLSL written for {}",
                    m.entry_points.join(", ")
                )
            };
            let kind = if m.include { "include " } else { "" };
            println!("ok {kind}{} ({files}){backends}", m.name);
        } else {
            println!("FAILED {} ({files}): {} error(s)", m.name, m.errors.len());
            for e in &m.errors {
                eprintln!("{e}\n");
            }
        }
    }
    let errors = report.errors().count();
    if errors == 0 {
        println!("all shaders valid");
    } else {
        eprintln!("{errors} shader error(s)");
    }
}
