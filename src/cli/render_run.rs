//! Running `render`: arguments checked before any GPU work, one renderer for the whole batch,
//! each input loaded and rendered on its own (an error or a panic in one is that input's
//! error and the batch goes on), one line per written file or a batch summary.
use super::batch::{self, Input, Manifest, Record};
use super::error::CliError;
use super::logging::error_line;
use super::output::{self, Output};
use super::render_cmd::{camera_for, output_name, settings_for, RenderArgs};
use crate::error::Error;
use crate::gpu::GpuContext;
use crate::load::{self, error::catch_panic};
use crate::render::Renderer;
use crate::scene::Scene;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Exit code 0: everything asked for was written; 1: an input failed or nothing was
/// rendered; 2: impossible arguments or no GPU.
pub fn run(args: RenderArgs) -> i32 {
    match run_checked(args) {
        Ok(code) => code,
        Err(e) => {
            error_line(&e.to_string());
            e.exit_code()
        }
    }
}

/// One unit of work: the model (`None`: the demo scene) and where its image goes.
struct Job {
    input: Option<PathBuf>,
    out: PathBuf,
}

fn run_checked(mut args: RenderArgs) -> Result<i32, CliError> {
    let single = batch::is_single(&args.inputs);
    let target = output::resolve(&args.output, single)?;
    let (inputs, failed) = batch::expand(&args.inputs);
    if let (Some(first), true) = (args.inputs.first(), inputs.is_empty() && failed.is_empty()) {
        return Err(CliError::NoModels {
            path: first.clone(),
        });
    }
    let (inputs, failed) = match args.shard {
        Some(s) => (batch::shard(inputs, s), batch::shard(failed, s)),
        None => (inputs, failed),
    };
    let jobs = jobs(&args, &target, inputs);
    let mut manifest = Manifest::create(args.manifest.as_deref())?;
    let mut errors = 0;
    for (path, e) in &failed {
        error_line(e);
        manifest.write(&Record {
            input: path,
            output: None,
            status: "error",
            error: Some(e.clone()),
            ms: 0,
        })?;
        errors += 1;
    }
    let mut renderer = make_renderer(&mut args)?;
    let started = Instant::now();
    let written = render_jobs(&mut renderer, &args, &jobs, &mut manifest, &mut errors)?;
    if !args.quiet {
        report(&target, &jobs, written, started, single);
    }
    if errors > 0 && !single {
        eprintln!("{errors} of {} inputs failed", jobs.len() + failed.len());
    }
    // The process ends next: every output is written and renamed into place, so tearing the
    // device down (waiting for idle, freeing each pipeline and texture) only delays the exit
    // (≈ 10–15 ms of a 0.5 s cold start here). The OS reclaims it all.
    std::mem::forget(renderer);
    Ok(i32::from(errors > 0))
}

fn jobs(args: &RenderArgs, target: &Output, inputs: Vec<Input>) -> Vec<Job> {
    match target {
        Output::File(f) => {
            let input = inputs.into_iter().next().map(|i| i.path);
            vec![Job {
                input,
                out: f.clone(),
            }]
        }
        Output::Dir(d) if args.inputs.is_empty() => vec![Job {
            input: None,
            out: d.join("demo.png"),
        }],
        Output::Dir(d) => inputs
            .into_iter()
            .map(|i| Job {
                out: d.join(output_name(i.root.as_deref(), &i.path)),
                input: Some(i.path),
            })
            .collect(),
    }
}

/// Success lines on stdout: the file for one model, a summary for a batch.
fn report(target: &Output, jobs: &[Job], written: usize, started: Instant, single: bool) {
    match target {
        _ if single && written == 1 => {
            if let Some(j) = jobs.first() {
                println!("wrote {}", j.out.display());
            }
        }
        Output::Dir(d) => println!(
            "rendered {written} of {} model(s) into {} in {:.1} s",
            jobs.len(),
            d.display(),
            started.elapsed().as_secs_f64()
        ),
        Output::File(_) => {}
    }
}

fn render_jobs(
    renderer: &mut Renderer,
    args: &RenderArgs,
    jobs: &[Job],
    manifest: &mut Manifest,
    errors: &mut usize,
) -> Result<usize, CliError> {
    let bar = (jobs.len() > 1).then(|| progress_bar(jobs.len()));
    super::logging::set_bar(bar.clone());
    let mut taken: HashMap<&Path, &Path> = HashMap::new();
    let mut written = 0;
    for job in jobs {
        let name = job.input.as_deref().unwrap_or(Path::new("demo"));
        if let Some(b) = &bar {
            b.set_message(name.display().to_string());
        }
        let t = Instant::now();
        let result = match taken.insert(&job.out, name) {
            Some(first) => Err(Error::file(
                name,
                format!(
                    "its output {} is also {}'s; rename one of them",
                    job.out.display(),
                    first.display()
                ),
            )),
            None => render_job(renderer, args, job),
        };
        let ms = t.elapsed().as_millis() as u64;
        let error = result.as_ref().err().map(|e| e.to_string());
        if let Some(e) = &error {
            error_line(e);
            *errors += 1;
        } else {
            written += 1;
        }
        manifest.write(&Record {
            input: name,
            output: error.is_none().then_some(job.out.as_path()),
            status: if error.is_none() { "ok" } else { "error" },
            error,
            ms,
        })?;
        if let Some(b) = &bar {
            b.inc(1);
        }
    }
    super::logging::set_bar(None);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(written)
}

fn progress_bar(len: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

/// Loads, renders and writes one job; a panic anywhere in it is this job's error.
fn render_job(renderer: &mut Renderer, args: &RenderArgs, job: &Job) -> crate::Result<()> {
    // Errors another input left behind are not this one's.
    renderer.context().clear_errors();
    let scene = match &job.input {
        Some(path) => load_input(path, args)?,
        None => demo_scene(args)?,
    };
    let subject = job.input.as_deref().unwrap_or(Path::new("demo"));
    let image = catch_panic(subject, "rendering", || {
        render_scene(renderer, &scene, args)
    })?;
    if is_blank(&image) {
        return Err(load::LoadError::NothingToDraw {
            path: subject.to_path_buf(),
            reason: "the image is one flat colour: the model is outside the view (check \
                     --camera, --target and --fov)"
                .to_string(),
        }
        .into());
    }
    output::write_image(&image, &job.out)
}

fn demo_scene(args: &RenderArgs) -> crate::Result<Scene> {
    let mut scene = load::demo::demo_scene();
    if let Some(m) = &args.materials {
        load::matl_json::apply_overrides(&mut scene, m)?;
    }
    Ok(scene)
}

fn load_input(path: &Path, args: &RenderArgs) -> crate::Result<Scene> {
    let mut scene = load::load_model(path)?;
    if let Some(m) = &args.materials {
        load::matl_json::apply_overrides(&mut scene, m)?;
    }
    load::ensure_drawable(&scene, path)?;
    let warnings = load::shader_warnings(&scene);
    scene.warnings.extend(warnings);
    Ok(scene)
}

fn render_scene(
    renderer: &mut Renderer,
    scene: &Scene,
    args: &RenderArgs,
) -> crate::Result<image::RgbaImage> {
    let gpu = renderer.upload_scene(scene);
    for w in scene.warnings.iter().chain(gpu.warnings.iter()) {
        log::warn!("{w}");
    }
    let camera = camera_for(scene, args);
    let settings = settings_for(args);
    let image = renderer.render(&gpu, &camera, &settings)?;
    renderer.context().check_errors()?;
    if let Some(timing) = args.profile {
        super::profile::print_profile(renderer, &scene.name, &gpu, &camera, &settings, timing)?;
    }
    Ok(image)
}

/// Every pixel the same: nothing of the model reached the image.
fn is_blank(img: &image::RgbaImage) -> bool {
    let mut pixels = img.pixels();
    match pixels.next() {
        Some(first) => pixels.all(|p| p == first),
        None => true,
    }
}

/// The one renderer of the run, with `--stage-render`, `--lut` and `--cubemap` applied.
fn make_renderer(args: &mut RenderArgs) -> Result<Renderer, CliError> {
    let ctx = GpuContext::new()?;
    let mut renderer = Renderer::new(ctx).map_err(|e| match e {
        // A device that cannot build the pipelines is as unusable as no device.
        Error::Validation(v) => Error::Device(load::error::one_line(&v)),
        other => other,
    })?;
    if let Some(dir) = &args.shader_dir {
        renderer
            .reload_shaders_from_dir(dir)
            .map_err(|source| CliError::Shaders {
                path: dir.clone(),
                source,
            })?;
    }
    if let Some(dir) = &args.stage_render {
        args.light = super::stage_opt::apply(&mut renderer, dir)?;
    }
    if let Some(lut) = &args.lut {
        load::lut::load(lut).and_then(|l| renderer.set_lut(&l))?;
    }
    if let Some(path) = &args.cubemap {
        set_cubemap(&mut renderer, path)?;
    }
    Ok(renderer)
}

/// Loads and prefilters `--cubemap`; errors name the file.
fn set_cubemap(renderer: &mut Renderer, path: &Path) -> crate::Result<()> {
    let env = load::environment::load(path)?;
    let ctx = renderer.context();
    let cube = renderer
        .prefilter()
        .from_environment(&ctx.device, &ctx.queue, &env)
        .map_err(|e| Error::file(path, e))?;
    ctx.check_errors().map_err(|e| Error::file(path, e))?;
    renderer.set_stage_cube_texture(cube);
    Ok(())
}
