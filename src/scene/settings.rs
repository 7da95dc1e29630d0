//! Render settings and the light.
use super::SceneError;
use glam::Vec3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Background {
    Transparent,
    /// Linear RGB.
    Color(Vec3),
}

impl Background {
    /// Parses `transparent` or `#rrggbb` (sRGB hex, as a colour picker shows it).
    pub fn parse(s: &str) -> Result<Self, SceneError> {
        if s.eq_ignore_ascii_case("transparent") {
            return Ok(Background::Transparent);
        }
        let hex = s.strip_prefix('#').unwrap_or(s);
        if hex.len() != 6 || !hex.chars().all(|c| c.is_ascii_hexdigit()) {
            return Err(SceneError::BadBackground(s.to_string()));
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).unwrap_or(0);
        let c = Vec3::new(byte(0) as f32, byte(2) as f32, byte(4) as f32) / 255.0;
        Ok(Background::Color(Vec3::new(
            srgb_to_linear(c.x),
            srgb_to_linear(c.y),
            srgb_to_linear(c.z),
        )))
    }
}

pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// One directional light. Defaults follow the reference viewer's training-stage `LightChr`
/// (material_facts.md 6.1): colour (4,4,4) times strength, direction = the node quaternion applied to +Z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Direction from the scene toward the light (the model shader's L in N·L).
    pub direction: Vec3,
    pub color: Vec3,
    pub intensity: f32,
}

impl Default for Light {
    fn default() -> Self {
        let q = glam::Quat::from_xyzw(-0.453154, -0.365998, -0.211309, 0.784886).normalize();
        Light {
            direction: (q * Vec3::Z).normalize(),
            color: Vec3::splat(4.0),
            intensity: 1.0,
        }
    }
}

impl Light {
    /// The direction toward a light at `yaw`, `pitch` degrees in the camera's convention
    /// (yaw 0, pitch 0: on +Z; yaw 90: on +X; pitch 90: straight above). Cheap.
    pub fn direction_from_yaw_pitch(yaw: f32, pitch: f32) -> Vec3 {
        let (y, p) = (yaw.to_radians(), pitch.to_radians());
        Vec3::new(y.sin() * p.cos(), p.sin(), y.cos() * p.cos())
    }

    /// The inverse of [`Light::direction_from_yaw_pitch`]: (yaw, pitch) in degrees, yaw in
    /// (−180, 180]: a light behind the model is yaw 180 (sin(180°) leaves x a hair below zero,
    /// which atan2 would call −180).
    pub fn yaw_pitch(&self) -> (f32, f32) {
        let d = self.direction.normalize_or_zero();
        let yaw = d.x.atan2(d.z).to_degrees();
        (
            if yaw <= -179.9995 { yaw + 360.0 } else { yaw },
            d.y.clamp(-1.0, 1.0).asin().to_degrees(),
        )
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct RenderSettings {
    pub width: u32,
    pub height: u32,
    pub background: Background,
    pub bloom: bool,
    /// Colour grading (the guide's post-processing function). Off = raw linear HDR to sRGB.
    pub post_processing: bool,
    /// LightChr: the fighter light (fighter models' light set).
    pub light: Light,
    /// The stage's lights and scene parameters (`--stage-render`); empty without a stage.
    pub stage: super::StageLighting,
    pub debug_mode: super::DebugMode,
    /// R = 1, G = 2, B = 4, A = 8; 15 shows everything.
    pub channel_mask: u8,
    /// A material transition and its threshold 0..1.
    pub transition: Option<(super::Transition, f32)>,
    pub toggles: super::Toggles,
    /// Elapsed seconds, for UV scrolling and sprite sheets.
    pub time_seconds: f32,
    /// The floor grid overlay (y = 0 around the orbit target; not the game's).
    pub grid: bool,
    /// The skeleton overlay: a line from each bone's parent to the bone, over the models.
    pub skeleton: bool,
    /// MSAA samples per pixel: 4 (default; the anchor editor's choice) or 1 (off). Other
    /// values count as 4 when above 1 (every adapter supports 1 and 4). A scene with an
    /// alpha-to-coverage material is drawn with 4 whatever this says: coverage needs samples.
    pub msaa: u32,
    /// Post-process anti-aliasing (shaders/fxaa.wgsl) after colour grading, in shaded views.
    /// [`AntiAliasing`] names the useful combinations with `msaa`.
    pub fxaa: bool,
}

/// How edges are smoothed: the `render --aa` choices and the viewer's *Anti-aliasing* box.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AntiAliasing {
    /// 4 samples a pixel in the model passes (the anchor editor's choice): the best edges, and
    /// on a CPU rasterizer (lavapipe) ≈ 1.8× the model passes' cost (BENCHMARKS.md).
    Msaa4,
    /// One post-process pass over the graded image (FXAA-class): the model passes at their
    /// no-AA cost, edges a little softer than MSAA's.
    Fxaa,
    Off,
}

impl AntiAliasing {
    pub const ALL: [AntiAliasing; 3] = [AntiAliasing::Msaa4, AntiAliasing::Fxaa, AntiAliasing::Off];

    /// The name `--aa` takes.
    pub fn name(self) -> &'static str {
        match self {
            AntiAliasing::Msaa4 => "msaa",
            AntiAliasing::Fxaa => "fxaa",
            AntiAliasing::Off => "off",
        }
    }

    /// For menus.
    pub fn label(self) -> &'static str {
        match self {
            AntiAliasing::Msaa4 => "4× MSAA",
            AntiAliasing::Fxaa => "FXAA",
            AntiAliasing::Off => "Off",
        }
    }

    /// One line on what it costs, for tooltips.
    pub fn describe(self) -> &'static str {
        match self {
            AntiAliasing::Msaa4 => "4 samples a pixel in the model passes",
            AntiAliasing::Fxaa => "one post-process pass after grading",
            AntiAliasing::Off => "no anti-aliasing",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.name() == name.trim())
    }

    /// The default for an adapter: FXAA on a software rasterizer (lavapipe, llvmpipe, SwiftShader:
    /// there 4× MSAA costs ≈ 1.8× the model passes, its per-sample coverage and resolve run on
    /// the CPU), 4× MSAA on a GPU (where samples are nearly free).
    /// `software`: the adapter is a CPU rasterizer (`GpuContext::is_software`).
    pub fn default_for(software: bool) -> Self {
        if software {
            AntiAliasing::Fxaa
        } else {
            AntiAliasing::Msaa4
        }
    }

    /// `msaa` and `fxaa` of `settings` set to this choice.
    pub fn apply(self, settings: &mut RenderSettings) {
        (settings.msaa, settings.fxaa) = match self {
            AntiAliasing::Msaa4 => (4, false),
            AntiAliasing::Fxaa => (1, true),
            AntiAliasing::Off => (1, false),
        };
    }
}

impl RenderSettings {
    /// The anti-aliasing `msaa` and `fxaa` say (both on reads as MSAA: FXAA after MSAA adds
    /// little).
    pub fn anti_aliasing(&self) -> AntiAliasing {
        match (self.samples(), self.fxaa) {
            (4, _) => AntiAliasing::Msaa4,
            (_, true) => AntiAliasing::Fxaa,
            _ => AntiAliasing::Off,
        }
    }

    /// The sample count `msaa` asks for: 1 or 4.
    pub fn samples(&self) -> u32 {
        if self.msaa > 1 {
            4
        } else {
            1
        }
    }
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            width: 1280,
            height: 720,
            background: Background::Color(Vec3::splat(srgb_to_linear(0.2))),
            bloom: true,
            post_processing: true,
            light: Light::default(),
            stage: Default::default(),
            debug_mode: Default::default(),
            channel_mask: 15,
            transition: None,
            toggles: Default::default(),
            time_seconds: 0.0,
            grid: false,
            skeleton: false,
            msaa: 4,
            fxaa: false,
        }
    }
}
