use glam::{Vec2, Vec3, Vec4};
use smush_viewer::gpu::GpuContext;
use smush_viewer::load::demo::{pbr_material, quad};
use smush_viewer::render::Renderer;
use smush_viewer::scene::params::{cv, TextureSlot};
use smush_viewer::scene::{
    Background, Camera, Material, Projection, RenderPass, RenderSettings, Scene,
};
use smush_viewer::shader_db::known;
use std::sync::{Mutex, MutexGuard, OnceLock};

/// The shared renderer. Panics (failing the test) when no adapter exists: CI must have one.
pub fn renderer() -> MutexGuard<'static, Renderer> {
    static R: OnceLock<Mutex<Renderer>> = OnceLock::new();
    let m = R.get_or_init(|| {
        let ctx = GpuContext::new().unwrap_or_else(|e| panic!("{e}"));
        let r = Renderer::new(ctx).unwrap_or_else(|e| panic!("{e}"));
        let errors = r.context().take_errors();
        assert!(
            errors.is_empty(),
            "creating the renderer reported wgpu errors: {errors:#?}"
        );
        Mutex::new(r)
    });
    let guard = m.lock().unwrap_or_else(|p| p.into_inner());
    // Errors left by a test that panicked belong to that test, not this one.
    guard.context().take_errors();
    guard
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

/// An emission-only ("unlit") material: black albedo, no specular, emission = `color` × 1,
/// so the shaded colour is exactly `color` (guide, Emi: CustomVector3 = 1 is shadeless).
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
    m.vectors[cv::EMISSION_COLOR] = Some(Vec4::ONE);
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
