//! Running `render`: arguments checked before any GPU work, one renderer for the whole batch,
//! each input loaded and rendered on its own (an error or a panic in one is that input's
//! error and the batch goes on), one line per written file or a batch summary.
use super::anim_opt::{self, Sequence};
use super::batch::{self, Input, Manifest, Record};
use super::error::CliError;
use super::logging::error_line;
use super::output::{self, Output};
use super::pipeline::{self, Outcomes, Pending, WriteMsg, WriteSpec};
use super::render_cmd::{camera_for, output_name, settings_for, RenderArgs};
use crate::anim::Animation;
use crate::error::Error;
use crate::gpu::GpuContext;
use crate::load::{self, error::catch_panic};
use crate::render::{BoundAnimation, Renderer};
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
    let sequence = args.animation.sequence();
    let target = resolve_output(&args, single, sequence)?;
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
    let jobs = jobs(&args, &target, inputs, sequence);
    let mut manifest = Manifest::create(args.manifest.as_deref())?;
    let mut errors = 0;
    // Read once for the whole batch; a broken one is reported and makes the exit code 1,
    // and every model still renders (in its bind pose).
    let mut broken_animation = false;
    let animation = match &args.animation.anim {
        Some(path) => match Animation::from_file(path) {
            Ok(a) => Some(a),
            Err(e) => {
                error_line(&format!("{e}; the models render in their bind pose"));
                broken_animation = true;
                None
            }
        },
        None => None,
    };
    // Which frames, decided before the GPU starts: an absurd final frame or a range the
    // animation lacks is refused here, not after minutes of rendering (or an abort).
    let plan = args.animation.frames(
        animation
            .as_ref()
            .zip(args.animation.anim.as_deref())
            .map(|(a, path)| (path, a.final_frame)),
    );
    let frames = match plan {
        Ok(plan) => {
            if let Some(w) = &plan.warning {
                log::warn!("{w}");
            }
            plan.frames
        }
        Err(e) => {
            error_line(&e);
            return Ok(1);
        }
    };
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
    let work = Work {
        args: &args,
        animation: animation.as_ref(),
        frames: &frames,
        sequence,
    };
    let written = render_jobs(&mut renderer, &work, &jobs, &mut manifest, &mut errors)?;
    if !args.quiet {
        // Numbered frame files (--frames): how many each model got.
        let numbered = match sequence {
            Sequence::Images { numbered: true } => {
                Some(if animation.is_some() { frames.len() } else { 1 })
            }
            _ => None,
        };
        report(&target, &jobs, written, started, single, numbered);
    }
    if errors > 0 && !single {
        eprintln!("{errors} of {} inputs failed", jobs.len() + failed.len());
    }
    // The process ends next: every output is written and renamed into place, so tearing the
    // device down (waiting for idle, freeing each pipeline and texture) only delays the exit
    // (≈ 10–15 ms of a 0.5 s cold start here). The OS reclaims it all.
    std::mem::forget(renderer);
    Ok(i32::from(errors > 0 || broken_animation))
}

/// `-o` (or `--gif`/`--apng`) for these inputs, with the file types that output takes.
fn resolve_output(args: &RenderArgs, single: bool, sequence: Sequence) -> Result<Output, CliError> {
    let path = args
        .output
        .as_deref()
        .or(args.animation.animated_output())
        .ok_or_else(|| CliError::Output {
            path: PathBuf::new(),
            reason: "no output: pass -o, --gif or --apng".to_string(),
        })?;
    if sequence == (Sequence::Images { numbered: true })
        && crate::load::save::Target::of(path).is_stream()
    {
        return Err(CliError::Output {
            path: path.to_path_buf(),
            reason: "is a stream and takes one image, but --frames writes one file per frame; \
                     pass a directory, or --gif/--apng for one file"
                .to_string(),
        });
    }
    match sequence {
        Sequence::Gif => output::resolve_for(path, single, &["gif"]),
        Sequence::Apng => output::resolve_for(path, single, &["png", "apng"]),
        Sequence::Images { .. } => output::resolve(path, single),
    }
}

/// What every job of the run shares: the arguments, the animation and its frames.
struct Work<'a> {
    args: &'a RenderArgs,
    animation: Option<&'a Animation>,
    frames: &'a [f32],
    sequence: Sequence,
}

fn jobs(args: &RenderArgs, target: &Output, inputs: Vec<Input>, sequence: Sequence) -> Vec<Job> {
    let extension = match sequence {
        Sequence::Gif => "gif",
        _ => "png",
    };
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
            out: d.join("demo").with_extension(extension),
        }],
        Output::Dir(d) => inputs
            .into_iter()
            .map(|i| Job {
                out: d
                    .join(output_name(i.root.as_deref(), &i.path))
                    .with_extension(extension),
                input: Some(i.path),
            })
            .collect(),
    }
}

/// Success lines on stdout: the file for one model, a summary for a batch.
fn report(
    target: &Output,
    jobs: &[Job],
    written: usize,
    started: Instant,
    single: bool,
    numbered: Option<usize>,
) {
    // An image written to standard output owns it: the report goes to stderr.
    if let (Output::File(f), true) = (target, single && written == 1) {
        if crate::load::save::Target::of(f) == crate::load::save::Target::Stdout {
            eprintln!("wrote the image to standard output");
            return;
        }
    }
    match target {
        _ if single && written == 1 => match (jobs.first(), numbered) {
            (Some(j), Some(n)) if n > 1 => println!(
                "wrote {n} frames {} … {}",
                anim_opt::numbered(&j.out, 0).display(),
                anim_opt::numbered(&j.out, n - 1).display()
            ),
            (Some(j), Some(_)) => println!("wrote {}", anim_opt::numbered(&j.out, 0).display()),
            (Some(j), None) => println!("wrote {}", j.out.display()),
            (None, _) => {}
        },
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
    work: &Work,
    jobs: &[Job],
    manifest: &mut Manifest,
    errors: &mut usize,
) -> Result<usize, CliError> {
    // The bar counts frames: one a model without an animation.
    let total = jobs.len() * work.frames.len();
    let bar = (total > 1).then(|| progress_bar(total));
    super::logging::set_bar(bar.clone());
    let args = work.args;
    let spec = WriteSpec {
        sequence: work.sequence,
        fps: args.animation.fps,
    };
    // Reading the next input and writing the last images overlap the GPU's work
    // (cli/pipeline.rs); records are made in input order.
    let written = std::thread::scope(|scope| -> Result<usize, CliError> {
        let inputs = jobs.iter().map(|j| j.input.clone()).collect();
        let loads = pipeline::loader(scope, inputs, |input| match input {
            Some(path) => load_input(path, args),
            None => demo_scene(args),
        });
        let (to_writer, results) = pipeline::writer(scope, spec);
        let mut outcomes = Outcomes::default();
        let mut taken: HashMap<&Path, &Path> = HashMap::new();
        for job in jobs {
            let name = job.input.as_deref().unwrap_or(Path::new("demo"));
            if let Some(b) = &bar {
                b.set_message(name.display().to_string());
            }
            let before = bar.as_ref().map_or(0, |b| b.position());
            let t = Instant::now();
            let scene = loads.recv().unwrap_or_else(|_| {
                Err(Error::file(name, "the reading thread stopped".to_string()))
            });
            let result = match taken.insert(&job.out, name) {
                Some(first) => Err(Error::file(
                    name,
                    format!(
                        "its output {} is also {}'s; rename one of them",
                        job.out.display(),
                        first.display()
                    ),
                )),
                None => scene.and_then(|scene| {
                    // Each frame goes to the writer as it is read back (cli/pipeline.rs).
                    let stopped = |_| Error::file(name, "the writing thread stopped".to_string());
                    let frames = if work.animation.is_some() {
                        work.frames.len()
                    } else {
                        1
                    };
                    to_writer
                        .send(WriteMsg::Start {
                            out: job.out.clone(),
                            frames,
                        })
                        .map_err(stopped)?;
                    let rendered =
                        render_job(renderer, work, job, &scene, bar.as_ref(), &mut |img| {
                            to_writer.send(WriteMsg::Frame(img)).map_err(stopped)
                        });
                    match rendered {
                        Ok(()) => to_writer.send(WriteMsg::End).map_err(stopped),
                        Err(e) => {
                            // Nothing half-made is kept; no result comes back for it.
                            let _ = to_writer.send(WriteMsg::Abort);
                            Err(e)
                        }
                    }
                }),
            };
            // `None`: the writer has the job, and its result decides.
            let error = result.err().map(|e| e.to_string());
            outcomes.pending.push_back(Pending {
                name,
                out: &job.out,
                ms: t.elapsed().as_millis() as u64,
                error,
            });
            outcomes.report(&results, manifest, false)?;
            if let Some(b) = &bar {
                // Counts the frames a failed model did not get to as well.
                b.set_position(before + work.frames.len() as u64);
            }
        }
        drop(to_writer);
        outcomes.report(&results, manifest, true)?;
        *errors += outcomes.errors;
        Ok(outcomes.written)
    })?;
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

/// Renders one job's scene (every frame of it); a panic anywhere in it is this job's error.
/// Each image goes to `emit` as it is read back. An image of one flat colour is an error (the
/// model is outside the view): for one image before it is written, for a sequence when every
/// frame was (the numbered files already written stay; a GIF/APNG is not kept).
fn render_job(
    renderer: &mut Renderer,
    work: &Work,
    job: &Job,
    scene: &Scene,
    bar: Option<&indicatif::ProgressBar>,
    emit: &mut dyn FnMut(image::RgbaImage) -> crate::Result<()>,
) -> crate::Result<()> {
    // Errors another input left behind are not this one's.
    renderer.context().clear_errors();
    let subject = job.input.as_deref().unwrap_or(Path::new("demo"));
    let outside = || -> Error {
        load::LoadError::NothingToDraw {
            path: subject.to_path_buf(),
            reason: format!(
                "the image is one flat colour: {}",
                load::blank::why_blank(scene)
            ),
        }
        .into()
    };
    let one = work.animation.is_none() || work.frames.len() == 1;
    let mut all_blank = true;
    let mut checked = |img: image::RgbaImage| {
        let blank = is_blank(&img);
        all_blank &= blank;
        if one && blank {
            return Err(outside());
        }
        emit(img)
    };
    catch_panic(subject, "rendering", || {
        render_scene(renderer, scene, subject, work, bar, &mut checked)
    })?;
    if all_blank {
        return Err(outside());
    }
    Ok(())
}

/// `--light-set` over every mesh (a folder's default otherwise: `LightSet::for_folder`).
fn apply_light_set(scene: &mut Scene, args: &RenderArgs) {
    if let Some(set) = args.light_set {
        for m in &mut scene.meshes {
            m.light_set = set;
        }
    }
}

fn demo_scene(args: &RenderArgs) -> crate::Result<Scene> {
    let mut scene = load::demo::demo_scene();
    apply_light_set(&mut scene, args);
    if let Some(m) = &args.materials {
        load::matl_json::apply_overrides(&mut scene, m)?;
    }
    Ok(scene)
}

fn load_input(path: &Path, args: &RenderArgs) -> crate::Result<Scene> {
    let mut scene = load::load_model(path)?;
    apply_light_set(&mut scene, args);
    if let Some(m) = &args.materials {
        load::matl_json::apply_overrides(&mut scene, m)?;
    }
    load::ensure_drawable(&scene, path)?;
    let warnings = load::shader_warnings(&scene);
    scene.warnings.extend(warnings);
    Ok(scene)
}

/// The scene's images: one, or one a frame of the animation. The camera frames the bind pose
/// and stays put, so the model moves in the picture as it does in the game.
fn render_scene(
    renderer: &mut Renderer,
    scene: &Scene,
    subject: &Path,
    work: &Work,
    bar: Option<&indicatif::ProgressBar>,
    emit: &mut dyn FnMut(image::RgbaImage) -> crate::Result<()>,
) -> crate::Result<()> {
    let args = work.args;
    let mut gpu = renderer.upload_scene(scene);
    for w in scene.warnings.iter().chain(gpu.warnings.iter()) {
        warn_about(subject, w);
    }
    let camera = camera_for(scene, args);
    let settings = settings_for(args);
    let Some(animation) = work.animation else {
        let image = renderer.render(&gpu, &camera, &settings)?;
        renderer.context().check_errors()?;
        if let Some(b) = bar {
            b.inc(1);
        }
        emit(image)?;
        if let Some(timing) = args.profile {
            super::profile::print_profile(renderer, &scene.name, &gpu, &camera, &settings, timing)?;
        }
        return Ok(());
    };
    let bound = BoundAnimation::new(animation.clone(), scene, &gpu);
    for w in &bound.warnings {
        warn_about(subject, w);
    }
    let mut clamped = Vec::new();
    for &frame in work.frames {
        let time = renderer.apply_frame(&mut gpu, scene, &bound, frame);
        if time.clamped {
            clamped.push(frame);
        }
        let image = renderer.render(&gpu, &camera, &settings)?;
        // A validation error stops the sequence at the frame it hit (not after all of them).
        renderer.context().check_errors()?;
        emit(image)?;
        if let Some(b) = bar {
            b.inc(1);
        }
    }
    if !clamped.is_empty() {
        log::warn!(
            "{}: frame{} {} outside the animation (0..{}): clamped",
            subject.display(),
            if clamped.len() == 1 { "" } else { "s" },
            clamped
                .iter()
                .map(f32::to_string)
                .collect::<Vec<_>>()
                .join(", "),
            animation.final_frame
        );
    }
    if let Some(timing) = args.profile {
        super::profile::print_profile(renderer, &scene.name, &gpu, &camera, &settings, timing)?;
    }
    Ok(())
}

/// Every pixel the same: nothing of the model reached the image.
fn is_blank(img: &image::RgbaImage) -> bool {
    let mut pixels = img.pixels();
    match pixels.next() {
        Some(first) => pixels.all(|p| p == first),
        None => true,
    }
}

/// A warning about the model at `subject`, as one `warning: PATH: …` line: in a batch every
/// line says which model it is about (the loaders' own lines often name only a material).
fn warn_about(subject: &Path, w: &str) {
    let name = subject.display().to_string();
    if w.contains(&name) {
        log::warn!("{w}");
    } else {
        log::warn!("{name}: {w}");
    }
}

/// The one renderer of the run, with `--stage-render`, `--lut` and `--cubemap` applied.
fn make_renderer(args: &mut RenderArgs) -> Result<Renderer, CliError> {
    let ctx = GpuContext::new()?;
    let mut renderer = Renderer::new(ctx).map_err(|e| match e {
        // A device that cannot build the pipelines is as unusable as no device.
        Error::Validation(v) => Error::Device(crate::error_text::one_line(&v)),
        other => other,
    })?;
    args.shading.resolve_aa(renderer.context().is_software());
    if let Some(dir) = &args.shader_dir {
        renderer
            .reload_shaders_from_dir(dir)
            .map_err(|source| CliError::Shaders {
                path: dir.clone(),
                source,
            })?;
    }
    if let Some(dir) = &args.stage_render {
        (args.light, args.stage) = super::stage_opt::apply(&mut renderer, dir, args.stage_frame)?;
        super::stage_opt::check_overrides(args)?;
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
