use glam::{Vec2, Vec3, Vec4};
use smush_viewer::gpu::shaders::builtin_set;
use smush_viewer::gpu::GpuContext;
use smush_viewer::load::demo::{pbr_material, quad};
use smush_viewer::load::{builtin, lut};
use smush_viewer::render::Renderer;
use smush_viewer::scene::params::{cv, TextureSlot};
use smush_viewer::scene::{
    Background, Camera, Material, Projection, RenderPass, RenderSettings, Scene,
};
use smush_viewer::shader_db::known;
use std::sync::{Mutex, MutexGuard, OnceLock};
use std::time::{Duration, Instant};

/// Renderer-wide state a test may change. Every test expects the defaults: the neutral LUT,
/// the built-in stage cube and the built-in shaders.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shared {
    Lut,
    StageCube,
    Shaders,
}

impl Shared {
    /// Puts the default back.
    fn restore(self, r: &mut Renderer) -> Result<(), String> {
        match self {
            Shared::Lut => r.set_lut(&lut::neutral()).map_err(|e| e.to_string()),
            Shared::StageCube => builtin::stage_cube()
                .and_then(|c| r.set_stage_cube(&c))
                .map_err(|e| e.to_string()),
            Shared::Shaders => r.reload_shaders(&builtin_set()).map_err(|e| e.to_string()),
        }
    }
}

/// The renderer and what a test declared it changes (restored when its guard drops).
pub struct SharedState {
    renderer: Renderer,
    changed: Vec<Shared>,
}

/// The shared renderer, locked for one test. State declared with
/// [`SharedRenderer::restoring`] is put back when the guard drops, also when the test panics,
/// so a failing test cannot leave a wrong LUT, cube or shader for the next one. What could not
/// be restored stays marked and is retried before the next test gets the renderer.
pub struct SharedRenderer(MutexGuard<'static, SharedState>);

impl SharedRenderer {
    /// Declares that this test changes `what`, before changing it.
    pub fn restoring(mut self, what: Shared) -> Self {
        if !self.0.changed.contains(&what) {
            self.0.changed.push(what);
        }
        self
    }

    /// Restores everything marked changed; returns what failed.
    fn restore_all(&mut self) -> Vec<String> {
        let state = &mut *self.0;
        let mut failed = Vec::new();
        state
            .changed
            .retain(|what| match what.restore(&mut state.renderer) {
                Ok(()) => false,
                Err(e) => {
                    failed.push(format!("restoring {what:?}: {e}"));
                    true
                }
            });
        // Errors the restore raised belong to no test.
        state.renderer.context().clear_errors();
        failed
    }
}

impl std::ops::Deref for SharedRenderer {
    type Target = Renderer;
    fn deref(&self) -> &Renderer {
        &self.0.renderer
    }
}

impl std::ops::DerefMut for SharedRenderer {
    fn deref_mut(&mut self) -> &mut Renderer {
        &mut self.0.renderer
    }
}

impl Drop for SharedRenderer {
    fn drop(&mut self) {
        let failed = self.restore_all();
        if !failed.is_empty() && !std::thread::panicking() {
            panic!("{}", failed.join("\n"));
        }
    }
}

/// The shared renderer. Panics (failing the test) when no adapter exists: CI must have one.
pub fn renderer() -> SharedRenderer {
    static R: OnceLock<Mutex<SharedState>> = OnceLock::new();
    let m = R.get_or_init(|| {
        let ctx = GpuContext::new().unwrap_or_else(|e| panic!("{e}"));
        let r = Renderer::new(ctx).unwrap_or_else(|e| panic!("{e}"));
        let errors = r.context().take_errors();
        assert!(
            errors.is_empty(),
            "creating the renderer reported wgpu errors: {errors:#?}"
        );
        Mutex::new(SharedState {
            renderer: r,
            changed: Vec::new(),
        })
    });
    let mut guard = SharedRenderer(m.lock().unwrap_or_else(|p| p.into_inner()));
    // A restore that failed after an earlier test: try again, and fail this test if the
    // renderer still is not in its default state.
    let failed = guard.restore_all();
    assert!(failed.is_empty(), "{}", failed.join("\n"));
    // Errors left by a test that panicked belong to that test, not this one.
    guard.context().clear_errors();
    guard
}

/// Calls `condition` until it holds or `timeout` has passed; returns whether it held. For what
/// arrives from other threads (file events, background loads, watchers): waits on the event,
/// never for a fixed time. Checks every 20 ms.
pub fn wait_until(timeout: Duration, mut condition: impl FnMut() -> bool) -> bool {
    let start = Instant::now();
    loop {
        if condition() {
            return true;
        }
        if start.elapsed() >= timeout {
            return false;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Fails the test on any wgpu validation error reported so far.
pub fn assert_no_gpu_errors(r: &Renderer) {
    let errors = r.context().take_errors();
    assert!(errors.is_empty(), "wgpu validation errors: {errors:#?}");
}

pub fn settings(w: u32, h: u32) -> RenderSettings {
    RenderSettings {
        width: w,
        height: h,
        background: Background::Transparent,
        ..Default::default()
    }
}

/// An orthographic camera on +Z looking at the origin, showing `half_height` units up and down.
pub fn front_ortho(half_height: f32) -> Camera {
    Camera {
        target: Vec3::ZERO,
        yaw_degrees: 0.0,
        pitch_degrees: 0.0,
        distance: 10.0,
        projection: Projection::Orthographic { half_height },
        near: 0.1,
        far: 100.0,
    }
}

/// Renders a scene and returns the HDR pixels (premultiplied linear RGBA).
pub fn render_hdr(
    r: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    s: &RenderSettings,
) -> Vec<[f32; 4]> {
    let gpu = r.upload_scene(scene);
    r.render_frame(&gpu, camera, s).expect("render");
    let hdr = r.read_hdr().expect("read hdr");
    assert_no_gpu_errors(r);
    hdr
}

/// An emission-only ("unlit") material: black albedo, no specular, emission = `color` × 2 × the
/// shader's 0.5, so the HDR colour is exactly `color` (guide, Emi: CustomVector3 = 1 is
/// shadeless on screen, where post-processing doubles it).
pub fn unlit_material(
    scene: &mut Scene,
    label: &str,
    pass: RenderPass,
    color: [u8; 3],
    alpha: u8,
) -> Material {
    let mut m = pbr_material(
        scene,
        label,
        known::PBR_EMISSIVE_UV,
        pass,
        [0, 0, 0, alpha],
        [0.0, 1.0, 1.0, 0.0],
    );
    let emi = smush_viewer::load::demo::col_texture(scene, [color[0], color[1], color[2], 255]);
    m.textures[TextureSlot::Emi.index()] = Some(emi);
    m.vectors[cv::EMISSION_COLOR] =
        Some(smush_viewer::load::sample_folder::emission_for(Vec4::ONE));
    m
}

pub fn add_quad(scene: &mut Scene, material: Material, center: Vec3, half: Vec2) {
    let mut q = quad(&material.label, center, half);
    q.material = Some(material.label.clone());
    scene.materials.push(material);
    scene.meshes.push(q);
}

pub fn pixel(img: &[[f32; 4]], width: u32, x: u32, y: u32) -> [f32; 4] {
    img[(y * width + x) as usize]
}

pub fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("smush_viewer_test_{}_{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Process `pid`'s peak resident set so far (`VmHWM` in /proc, KiB), a high-water mark: a late
/// reading still sees an earlier peak. `None` once the process is gone.
pub fn peak_rss_kib(pid: u32) -> Option<u64> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    text.lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
}
