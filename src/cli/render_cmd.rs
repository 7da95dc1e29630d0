//! `smush-viewer render [INPUT...] -o OUT`.
use crate::error::Error;
use crate::gpu::GpuContext;
use crate::load;
use crate::render::Renderer;
use crate::scene::{Background, Camera, DebugMode, Projection, RenderSettings, Scene, Transition};
use clap::Args;
use glam::Vec3;
use std::path::{Path, PathBuf};

#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// Models (.gltf/.glb) or directories searched for them. None: the built-in demo scene.
    pub inputs: Vec<PathBuf>,
    /// Output PNG for one model; output directory for several models or a directory input.
    #[arg(short, long)]
    pub output: PathBuf,
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    #[arg(long, default_value_t = 720)]
    pub height: u32,
    /// yaw,pitch,distance in degrees and model units (yaw 0 pitch 0: on +Z looking toward −Z).
    #[arg(long, value_parser = parse_vec3, allow_hyphen_values = true)]
    pub camera: Option<Vec3>,
    /// Orbit target x,y,z (default: the bounds centre).
    #[arg(long, value_parser = parse_vec3, allow_hyphen_values = true)]
    pub target: Option<Vec3>,
    /// Vertical field of view in degrees.
    #[arg(long, default_value_t = DEFAULT_FOV)]
    pub fov: f32,
    /// Orthographic projection.
    #[arg(long)]
    pub ortho: bool,
    /// `transparent` or `#rrggbb`.
    #[arg(long, default_value = DEFAULT_BACKGROUND, value_parser = Background::parse)]
    pub background: Background,
    #[arg(long)]
    pub no_bloom: bool,
    /// Colour grading LUT: a 256×16 strip PNG, a .cube file or a color_grading_lut.nutexb.
    #[arg(long)]
    pub lut: Option<PathBuf>,
    /// A stage's render folder: light/light00.nuanmb (LightChr), reflection_cubemap.nutexb and
    /// color_grading_lut.nutexb (`--lut` wins over its LUT).
    #[arg(long, value_name = "DIR")]
    pub stage_render: Option<PathBuf>,
    /// The light to draw with (set from `--stage-render`); `None` = the training stage's LightChr.
    #[arg(skip)]
    pub light: Option<crate::scene::Light>,
    /// Material overrides in ssbh_data_json format, replacing materials by label.
    #[arg(long)]
    pub materials: Option<PathBuf>,
    /// Environment for `#replace_cubemap`: an equirectangular .hdr (or .png/.jpg) panorama,
    /// GGX-prefiltered on the GPU into the game's 64×64, 7-mip specular cube.
    #[arg(long)]
    pub cubemap: Option<PathBuf>,
    #[command(flatten)]
    pub shading: ShadingArgs,
}

/// Render settings shared by `render` and `view`.
#[derive(Args, Debug, Clone, Default)]
pub struct ShadingArgs {
    /// Debug view: shaded, basic, normals, bitangents, unlit, albedo, position0, normal0,
    /// tangent0, complexity, texture0..texture16, map1, uvset, uvset1, uvset2, bake1,
    /// colorset1..7 (scaled) or colorset1_raw..colorset7_raw. Debug views skip bloom and grading.
    #[arg(long, value_parser = DebugMode::parse, default_value = "shaded")]
    pub debug_mode: DebugMode,
    /// Show only these channels (e.g. `r`, `a`, `rgb`); one channel shows as grey.
    #[arg(long, value_parser = crate::scene::debug::parse_channel_mask)]
    pub channels: Option<u8>,
    /// Material transition KIND:THRESHOLD, KIND one of ink, metal-box, gold, ditto; threshold 0..1.
    #[arg(long, value_parser = parse_transition)]
    pub transition: Option<(Transition, f32)>,
    #[arg(long)]
    pub no_diffuse: bool,
    #[arg(long)]
    pub no_specular: bool,
    #[arg(long)]
    pub no_emission: bool,
    #[arg(long)]
    pub no_rim: bool,
    /// Ignore vertex colour (colour sets read as neutral).
    #[arg(long)]
    pub no_vertex_color: bool,
    /// Show raw colour-set values instead of the game's scaled ones.
    #[arg(long)]
    pub no_vertex_color_scale: bool,
    /// Skip colour grading (the guide's post-processing function).
    #[arg(long)]
    pub no_post: bool,
    /// Skip the variance shadow map.
    #[arg(long)]
    pub no_shadows: bool,
}

fn parse_transition(s: &str) -> Result<(Transition, f32), String> {
    let (kind, threshold) = s.split_once(':').unwrap_or((s, "1"));
    let t: f32 = threshold
        .parse()
        .map_err(|_| format!("transition threshold '{threshold}' is not a number"))?;
    if !(0.0..=1.0).contains(&t) {
        return Err(format!("transition threshold {t} is outside 0..1"));
    }
    Ok((Transition::parse(kind)?, t))
}

impl ShadingArgs {
    pub fn apply(&self, s: &mut RenderSettings) {
        s.debug_mode = self.debug_mode;
        s.channel_mask = self.channels.unwrap_or(15);
        s.transition = self.transition;
        s.post_processing = !self.no_post;
        let t = &mut s.toggles;
        t.diffuse = !self.no_diffuse;
        t.specular = !self.no_specular;
        t.emission = !self.no_emission;
        t.rim = !self.no_rim;
        t.vertex_color = !self.no_vertex_color;
        t.vertex_color_scale = !self.no_vertex_color_scale;
        t.shadows = !self.no_shadows;
    }
}

impl RenderArgs {
    /// The defaults clap gives, for an output of `width`×`height`.
    pub fn new(width: u32, height: u32) -> Self {
        RenderArgs {
            inputs: Vec::new(),
            output: PathBuf::from("out.png"),
            width,
            height,
            camera: None,
            target: None,
            fov: DEFAULT_FOV,
            ortho: false,
            background: Background::parse(DEFAULT_BACKGROUND).unwrap_or(Background::Transparent),
            no_bloom: false,
            lut: None,
            stage_render: None,
            light: None,
            materials: None,
            shading: ShadingArgs::default(),
            cubemap: None,
        }
    }
}

pub const DEFAULT_FOV: f32 = 30.0;
pub const DEFAULT_BACKGROUND: &str = "#333333";

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    let v: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("'{s}': expected three numbers x,y,z"))?;
    match v.as_slice() {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok(Vec3::new(*x, *y, *z)),
        _ => Err(format!("'{s}': expected three numbers x,y,z")),
    }
}

/// The camera `render` uses for a scene with these arguments.
pub fn camera_for(scene: &Scene, args: &RenderArgs) -> Camera {
    let (lo, hi) = scene
        .bounds()
        .unwrap_or((Vec3::splat(-1.0), Vec3::splat(1.0)));
    let center = (lo + hi) * 0.5;
    let radius = ((hi - lo).length() * 0.5).max(1e-3);
    let target = args.target.unwrap_or(center);
    let (yaw, pitch) = args.camera.map(|c| (c.x, c.y)).unwrap_or((0.0, 0.0));
    // Frame the bounds as seen from the target (which may be off-centre).
    let radius_from_target = radius + (center - target).length();
    let mut cam = Camera::framing(target, radius_from_target, yaw, pitch, args.fov, args.ortho);
    let aspect = args.width as f32 / args.height.max(1) as f32;
    if aspect < 1.0 {
        // Portrait: the horizontal field of view is the narrow one.
        cam.distance /= aspect;
        if let Projection::Orthographic { half_height } = &mut cam.projection {
            *half_height /= aspect;
        }
    }
    if let Some(c) = args.camera {
        cam.distance = c.z.max(1e-4);
    }
    cam.fit_clip_planes(center, radius);
    cam
}

pub fn settings_for(args: &RenderArgs) -> RenderSettings {
    let mut s = RenderSettings {
        width: args.width.max(1),
        height: args.height.max(1),
        background: args.background,
        bloom: !args.no_bloom,
        light: args.light.unwrap_or_default(),
        ..Default::default()
    };
    args.shading.apply(&mut s);
    s
}

fn load_input(path: &Path, args: &RenderArgs) -> crate::Result<Scene> {
    let mut scene = load::load_model(path)?;
    if let Some(m) = &args.materials {
        load::matl_json::apply_overrides(&mut scene, m)?;
    }
    Ok(scene)
}

fn render_one(
    renderer: &mut Renderer,
    scene: &Scene,
    args: &RenderArgs,
    out: &Path,
) -> crate::Result<()> {
    let gpu = renderer.upload_scene(scene);
    for w in scene.warnings.iter().chain(gpu.warnings.iter()) {
        log::warn!("{w}");
    }
    let camera = camera_for(scene, args);
    let image = renderer.render(&gpu, &camera, &settings_for(args))?;
    renderer.context().check_errors()?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::file(dir, e))?;
    }
    image.save(out).map_err(|e| Error::file(out, e))
}

pub fn run(mut args: RenderArgs) -> i32 {
    // Expand directories into the models below them.
    let mut inputs = Vec::new();
    let mut batch = args.inputs.len() > 1;
    let mut failed = 0usize;
    for p in &args.inputs {
        if p.is_dir() {
            batch = true;
            match load::find_models(p) {
                Ok(found) => inputs.extend(found.into_iter().map(|f| (Some(p.clone()), f))),
                Err(e) => {
                    eprintln!("error: {e}");
                    failed += 1;
                }
            }
        } else {
            inputs.push((None, p.clone()));
        }
    }

    let ctx = match GpuContext::new() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    let mut renderer = match Renderer::new(ctx) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return 2;
        }
    };
    if let Some(dir) = &args.stage_render {
        match super::stage_opt::apply(&mut renderer, dir) {
            Ok(light) => args.light = light,
            Err(e) => {
                eprintln!("error: {e}");
                return 1;
            }
        }
    }
    if let Some(lut) = &args.lut {
        if let Err(e) = load::lut::load(lut).and_then(|l| renderer.set_lut(&l)) {
            eprintln!("error: {e}");
            return 1;
        }
    }

    if let Some(path) = &args.cubemap {
        if let Err(e) = set_cubemap(&mut renderer, path) {
            eprintln!("error: {e}");
            return 1;
        }
    }

    if args.inputs.is_empty() {
        let mut scene = load::demo::demo_scene();
        if let Some(m) = &args.materials {
            if let Err(e) = load::matl_json::apply_overrides(&mut scene, m) {
                eprintln!("error: {e}");
                return 1;
            }
        }
        return match render_one(&mut renderer, &scene, &args, &args.output) {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("error: {e}");
                1
            }
        };
    }

    if !batch {
        let (_, path) = &inputs[0];
        return match load_input(path, &args)
            .and_then(|s| render_one(&mut renderer, &s, &args, &args.output))
        {
            Ok(()) => failed.min(1) as i32,
            Err(e) => {
                eprintln!("error: {e}");
                1
            }
        };
    }

    if let Err(e) = std::fs::create_dir_all(&args.output) {
        eprintln!("error: {}: {e}", args.output.display());
        return 1;
    }
    let bar = indicatif::ProgressBar::new(inputs.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    for (root, path) in &inputs {
        let out = args.output.join(output_name(root.as_deref(), path));
        bar.set_message(path.display().to_string());
        if let Err(e) =
            load_input(path, &args).and_then(|s| render_one(&mut renderer, &s, &args, &out))
        {
            bar.suspend(|| eprintln!("error: {e}"));
            failed += 1;
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if failed > 0 {
        eprintln!("{failed} of {} inputs failed", inputs.len());
        1
    } else {
        0
    }
}

/// Loads and prefilters `--cubemap`; errors name the file.
fn set_cubemap(renderer: &mut Renderer, path: &Path) -> crate::Result<()> {
    let env = load::environment::load(path)?;
    let ctx = renderer.context();
    let cube = crate::render::prefilter::Prefilter::new(&ctx.device)
        .from_environment(&ctx.device, &ctx.queue, &env)
        .map_err(|e| Error::file(path, e))?;
    ctx.check_errors().map_err(|e| Error::file(path, e))?;
    renderer.set_stage_cube_texture(cube);
    Ok(())
}

/// `dir/sub/model.glb` under root `dir` → `sub_model.png`; a plain file → `model.png`; a model
/// folder `dir/mario/c00` → `mario_c00.png` (the root folder itself → its name).
pub fn output_name(root: Option<&Path>, path: &Path) -> String {
    let rel = root
        .and_then(|r| path.strip_prefix(r).ok())
        .filter(|r| !r.as_os_str().is_empty())
        .unwrap_or_else(|| Path::new(path.file_name().unwrap_or_default()));
    // Folder names may contain dots ("c00.v2"): only files lose their extension.
    let stem = if path.is_dir() {
        rel.to_path_buf()
    } else {
        rel.with_extension("")
    };
    let parts: Vec<String> = stem
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    format!("{}.png", parts.join("_"))
}
