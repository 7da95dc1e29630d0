//! `smush-viewer render [INPUT...] -o OUT`.
use crate::scene::{
    AntiAliasing, Background, Camera, DebugMode, Projection, RenderSettings, Scene, Transition,
};
use clap::Args;
use glam::Vec3;
use std::path::{Path, PathBuf};

pub use super::render_run::run;

#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// Models (.gltf/.glb), model folders, or directories searched for them. None: the
    /// built-in demo scene.
    pub inputs: Vec<PathBuf>,
    /// One model and a .png/.jpg name: that image. Otherwise a directory receiving one
    /// NAME.png per model. An image name for several models is refused. (`--gif`/`--apng`
    /// take the place of `-o`.)
    #[arg(short, long, required_unless_present_any = ["gif", "apng"])]
    pub output: Option<PathBuf>,
    #[arg(long, default_value_t = 1280, value_parser = clap::value_parser!(u32).range(1..=MAX_SIZE))]
    pub width: u32,
    #[arg(long, default_value_t = 720, value_parser = clap::value_parser!(u32).range(1..=MAX_SIZE))]
    pub height: u32,
    /// yaw,pitch,distance in degrees and model units (yaw 0 pitch 0: on +Z looking toward −Z);
    /// the distance must be above 0.
    #[arg(long, value_parser = parse_camera, allow_hyphen_values = true)]
    pub camera: Option<Vec3>,
    /// Orbit target x,y,z (default: the bounds centre).
    #[arg(long, value_parser = parse_vec3, allow_hyphen_values = true)]
    pub target: Option<Vec3>,
    /// Vertical field of view in degrees (above 0, below 180).
    #[arg(long, default_value_t = DEFAULT_FOV, value_parser = parse_fov)]
    pub fov: f32,
    /// Orthographic projection.
    #[arg(long)]
    pub ortho: bool,
    /// `transparent` or `#rrggbb`.
    #[arg(long, default_value = DEFAULT_BACKGROUND, value_parser = Background::parse)]
    pub background: Background,
    #[arg(long)]
    pub no_bloom: bool,
    /// Draw the floor grid overlay (y = 0 around the orbit target, lines every power of ten
    /// of the view distance; not the game's).
    #[arg(long)]
    pub grid: bool,
    /// Draw the skeleton over the model: a line from each bone's parent to the bone, at the
    /// pose rendered (`--anim`), not hidden by the meshes.
    #[arg(long)]
    pub skeleton: bool,
    /// After each image, print what each pass of its frame costs (milliseconds) to stderr.
    /// `--profile` (= `auto`) uses GPU timestamps where the adapter has them; `--profile=cpu`
    /// submits each pass alone and waits for it (wall time, comparable with older builds).
    #[arg(long, value_enum, num_args = 0..=1, require_equals = true, default_missing_value = "auto")]
    pub profile: Option<ProfileTiming>,
    /// Render with the WGSL of this folder instead of the built-in shaders (a copy of
    /// `shaders/`, edited; files it lacks keep the built-in text). Validated as the viewer's hot
    /// reload does: on any error nothing is rendered and every error is printed.
    #[arg(long)]
    pub shader_dir: Option<PathBuf>,
    /// Colour grading LUT: a 256×16 strip PNG, a .cube file or a color_grading_lut.nutexb.
    #[arg(long)]
    pub lut: Option<PathBuf>,
    /// A stage's render folder: light/light00.nuanmb (LightChr), reflection_cubemap.nutexb and
    /// color_grading_lut.nutexb (`--lut` wins over its LUT).
    #[arg(long, value_name = "DIR")]
    pub stage_render: Option<PathBuf>,
    /// The frame of the stage's light animation (light00.nuanmb) to light with; a frame past
    /// its end uses the last one, with a warning.
    #[arg(long, value_name = "N", default_value_t = 0, requires = "stage_render")]
    pub stage_frame: usize,
    /// The light to draw with (set from `--stage-render`); `None` = the training stage's LightChr.
    #[arg(skip)]
    pub light: Option<crate::scene::Light>,
    /// The stage's lights and scene parameters (set from `--stage-render`).
    #[arg(skip)]
    pub stage: crate::scene::StageLighting,
    /// Moves stage light N (LightStg N of `--stage-render`): N:YAW,PITCH[,INTENSITY], as
    /// `--light`. Repeat it for several lights.
    #[arg(long = "stage-light", value_name = "N:YAW,PITCH[,INTENSITY]", value_parser = super::stage_opt::parse_stage_light, allow_hyphen_values = true, requires = "stage_render")]
    pub stage_light: Vec<(usize, LightDir)>,
    /// Colours stage light N: N:R,G,B in linear units, as `--light-color`. Repeatable.
    #[arg(long = "stage-light-color", value_name = "N:R,G,B", value_parser = super::stage_opt::parse_stage_light_color, requires = "stage_render")]
    pub stage_light_color: Vec<(usize, Vec3)>,
    /// The light the models are lit by: fighter (LightChr), stage (LightStg0) or stageN
    /// (LightStg N). Default: stage0 for model folders under a `stage` folder, else fighter. A
    /// stage light the stage lacks (or no `--stage-render`) falls back to LightChr.
    #[arg(long, value_name = "fighter|stageN", value_parser = crate::scene::LightSet::parse)]
    pub light_set: Option<crate::scene::LightSet>,
    /// Where the light is: yaw,pitch in degrees (the camera's convention: 0,0 on +Z, 90,0 on
    /// +X, pitch 90 above) and optionally an intensity (default 1). Wins over the stage's and
    /// the default light's direction; the viewer's Light sliders are the same numbers.
    #[arg(long = "light", value_name = "YAW,PITCH[,INTENSITY]", value_parser = parse_light, allow_hyphen_values = true)]
    pub light_dir: Option<LightDir>,
    /// The light's colour, linear RGB (the training stage's LightChr is 4,4,4; it is
    /// multiplied by the intensity). Wins over the stage's.
    #[arg(long, value_name = "R,G,B", value_parser = parse_light_color)]
    pub light_color: Option<Vec3>,
    /// Material overrides in ssbh_data_json format, replacing materials by label.
    #[arg(long)]
    pub materials: Option<PathBuf>,
    /// Environment for `#replace_cubemap`: an equirectangular .hdr (or .png/.jpg) panorama,
    /// GGX-prefiltered on the GPU into the game's 64×64, 7-mip specular cube.
    #[arg(long)]
    pub cubemap: Option<PathBuf>,
    #[command(flatten)]
    pub shading: ShadingArgs,
    #[command(flatten)]
    pub animation: super::anim_opt::AnimArgs,
    /// Render only slice I of N (0-based) of the sorted input list, for fanning a batch out
    /// over machines (see the README).
    #[arg(long, value_name = "I/N", value_parser = super::batch::parse_shard)]
    pub shard: Option<(usize, usize)>,
    /// Write one JSON line per input: input, output, status, error, ms.
    #[arg(long, value_name = "FILE.jsonl")]
    pub manifest: Option<PathBuf>,
    /// Print nothing on success (errors still go to stderr).
    #[arg(short, long)]
    pub quiet: bool,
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
    /// MSAA samples per pixel: 4 or 1 (no MSAA, and no FXAA unless `--aa fxaa`).
    #[arg(long, value_name = "1|4", value_parser = parse_msaa)]
    pub msaa: Option<u32>,
    /// Anti-aliasing: `msaa` (4 samples a pixel in the model passes), `fxaa` (one
    /// post-process pass after grading) or `off`. Default: `fxaa` on a software adapter
    /// (lavapipe: 4× MSAA costs it ≈ 1.8× the model passes), `msaa` on a GPU; with `--msaa`
    /// alone, what it says.
    #[arg(long, value_name = "msaa|fxaa|off", value_parser = parse_aa, conflicts_with = "msaa")]
    pub aa: Option<AntiAliasing>,
}

fn parse_aa(s: &str) -> Result<AntiAliasing, String> {
    AntiAliasing::from_name(s).ok_or_else(|| format!("'{s}': anti-aliasing is msaa, fxaa or off"))
}

fn parse_msaa(s: &str) -> Result<u32, String> {
    match s.trim() {
        "1" => Ok(1),
        "4" => Ok(4),
        _ => Err(format!("'{s}': MSAA takes 1 (off) or 4 samples")),
    }
}

// The `parse_*` functions here are clap value parsers: clap prints the `String` as the
// argument's error, so a typed error would only be turned back into text.
fn parse_transition(s: &str) -> Result<(Transition, f32), String> {
    let (kind, threshold) = s.split_once(':').unwrap_or((s, "1"));
    let t: f32 = threshold
        .parse()
        .map_err(|_| format!("transition threshold '{threshold}' is not a number"))?;
    if !(0.0..=1.0).contains(&t) {
        return Err(format!("transition threshold {t} is outside 0..1"));
    }
    Ok((Transition::from_name(kind).map_err(|e| e.to_string())?, t))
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
        match (self.aa, self.msaa) {
            (Some(aa), _) => aa.apply(s),
            (None, msaa) => {
                s.msaa = msaa.unwrap_or(DEFAULT_MSAA);
                s.fxaa = false;
            }
        }
    }

    /// Fills in the adapter's default anti-aliasing ([`AntiAliasing::default_for`]) when
    /// neither `--aa` nor `--msaa` was given.
    pub fn resolve_aa(&mut self, software_adapter: bool) {
        if self.aa.is_none() && self.msaa.is_none() {
            self.aa = Some(AntiAliasing::default_for(software_adapter));
        }
    }
}

impl RenderArgs {
    /// The defaults clap gives, for an output of `width`×`height`.
    pub fn new(width: u32, height: u32) -> Self {
        RenderArgs {
            inputs: Vec::new(),
            output: Some(PathBuf::from("out.png")),
            width,
            height,
            camera: None,
            target: None,
            fov: DEFAULT_FOV,
            ortho: false,
            background: Background::parse(DEFAULT_BACKGROUND).unwrap_or(Background::Transparent),
            no_bloom: false,
            grid: false,
            skeleton: false,
            profile: None,
            shader_dir: None,
            lut: None,
            stage_render: None,
            stage_frame: 0,
            light: None,
            stage: Default::default(),
            stage_light: Vec::new(),
            stage_light_color: Vec::new(),
            light_set: None,
            light_dir: None,
            light_color: None,
            materials: None,
            shading: ShadingArgs::default(),
            animation: Default::default(),
            cubemap: None,
            shard: None,
            manifest: None,
            quiet: false,
        }
    }
}

pub use crate::scene::camera::DEFAULT_FOV;
/// `--msaa` when neither it nor `--aa` is resolved: 4× (the anchor editor's choice).
pub const DEFAULT_MSAA: u32 = 4;
pub const DEFAULT_BACKGROUND: &str = "#333333";
/// The largest output side (the 2D texture limit of common adapters, lavapipe included).
const MAX_SIZE: i64 = 16384;

fn three_numbers(s: &str, names: &str) -> Result<Vec3, String> {
    let bad = || format!("'{s}': expected three numbers {names}");
    let v: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    match v.as_slice() {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok(Vec3::new(*x, *y, *z)),
        _ => Err(bad()),
    }
}

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    three_numbers(s, "x,y,z")
}

fn parse_camera(s: &str) -> Result<Vec3, String> {
    let c = three_numbers(s, "yaw,pitch,distance")?;
    if c.z <= 0.0 {
        return Err(format!(
            "'{s}': the distance {} must be above 0 (the camera would sit inside the target)",
            c.z
        ));
    }
    Ok(c)
}

/// `--light`: where the light is and how strong.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightDir {
    pub yaw: f32,
    pub pitch: f32,
    pub intensity: Option<f32>,
}

pub(super) fn parse_light(s: &str) -> Result<LightDir, String> {
    let bad =
        || format!("'{s}': expected yaw,pitch or yaw,pitch,intensity (degrees, intensity ≥ 0)");
    let v: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    if !v.iter().all(|c| c.is_finite()) {
        return Err(bad());
    }
    match v.as_slice() {
        [yaw, pitch] => Ok(LightDir {
            yaw: *yaw,
            pitch: *pitch,
            intensity: None,
        }),
        [yaw, pitch, i] if *i >= 0.0 => Ok(LightDir {
            yaw: *yaw,
            pitch: *pitch,
            intensity: Some(*i),
        }),
        _ => Err(bad()),
    }
}

pub(super) fn parse_light_color(s: &str) -> Result<Vec3, String> {
    let c = three_numbers(s, "r,g,b")?;
    if c.min_element() < 0.0 {
        return Err(format!("'{s}': light colours are 0 or more"));
    }
    Ok(c)
}

/// The stage's (or the default) light with `--light` and `--light-color` applied.
fn light_for(args: &RenderArgs) -> crate::scene::Light {
    let mut light = args.light.unwrap_or_default();
    if let Some(d) = args.light_dir {
        light.direction = crate::scene::Light::direction_from_yaw_pitch(d.yaw, d.pitch);
        if let Some(i) = d.intensity {
            light.intensity = i;
        }
    }
    if let Some(c) = args.light_color {
        light.color = c;
    }
    light
}

fn parse_fov(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if f > 0.0 && f < 180.0 => Ok(f),
        _ => Err(format!("'{s}': expected degrees above 0 and below 180")),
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
        light: light_for(args),
        stage: super::stage_opt::lighting_for(args),
        grid: args.grid,
        skeleton: args.skeleton,
        ..Default::default()
    };
    args.shading.apply(&mut s);
    s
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

/// How `render --profile` times each pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ProfileTiming {
    /// GPU timestamps where the adapter has them, else CPU.
    Auto,
    /// GPU timestamps (CPU where the adapter has none; the header says which).
    Gpu,
    /// Each pass submitted alone, the wall time until the queue is idle.
    Cpu,
}
