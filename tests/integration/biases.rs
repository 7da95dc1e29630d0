//! RasterizerState0 depth bias and SamplerN LOD bias reach the GPU: pixels read back.
use crate::common::*;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::gpu::counters;
use smush_viewer::gpu::pipelines::depth_bias_units;
use smush_viewer::scene::material::{MagFilter, MinFilter, SamplerData};
use smush_viewer::scene::params::{cv, TextureSlot};
use smush_viewer::scene::{
    Material, RenderPass, Scene, TextureData, TextureDimension, TextureFormat,
};

const W: u32 = 16;
/// The colour of each mip of [`mip_texture`]: red, green, blue, white, black.
const MIP_COLORS: [[u8; 4]; 5] = [
    [255, 0, 0, 255],
    [0, 255, 0, 255],
    [0, 0, 255, 255],
    [255, 255, 255, 255],
    [0, 0, 0, 255],
];

/// A 16² unorm texture with 5 mips, each one solid colour of [`MIP_COLORS`].
fn mip_texture() -> TextureData {
    let mut data = Vec::new();
    for (level, color) in MIP_COLORS.iter().enumerate() {
        let side = (W >> level) as usize;
        for _ in 0..side * side {
            data.extend_from_slice(color);
        }
    }
    TextureData {
        width: W,
        height: W,
        depth_or_layers: 1,
        mip_count: MIP_COLORS.len() as u32,
        format: TextureFormat::Rgba8Unorm,
        dimension: TextureDimension::D2,
        data,
    }
}

/// An emission-only quad filling the view, one texel per pixel (level 0 without bias).
fn lod_scene(lod_bias: f32) -> Scene {
    let mut scene = Scene::default();
    scene.add_texture("mips", mip_texture());
    let mut m = unlit_material(&mut scene, "m", RenderPass::Opaque, [0, 0, 0], 255);
    m.textures[TextureSlot::Emi.index()] = Some("mips".into());
    m.samplers[TextureSlot::Emi.index()] = Some(SamplerData {
        min_filter: MinFilter::LinearMipmapLinear,
        mag_filter: MagFilter::Linear,
        lod_bias,
        ..SamplerData::default()
    });
    // 2 × the shader's emission scale: the HDR shows the texel.
    m.vectors[cv::EMISSION_COLOR] =
        Some(smush_viewer::load::sample_folder::emission_for(Vec4::ONE));
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::ONE);
    scene
}

fn no_bloom() -> smush_viewer::scene::RenderSettings {
    let mut s = settings(W, W);
    s.bloom = false;
    s
}

fn assert_color(px: [f32; 4], level: usize, what: &str) {
    let e = MIP_COLORS[level];
    for c in 0..3 {
        assert!(
            (px[c] - e[c] as f32 / 255.0).abs() < 0.05,
            "{what}: {px:?}, expected mip {level} {e:?}"
        );
    }
}

#[test]
fn sampler_lod_bias_selects_coarser_mips_and_an_edit_is_one_write() {
    let mut r = renderer();
    for (bias, level) in [(0.0, 0), (1.0, 1), (2.0, 2), (3.0, 3)] {
        let hdr = render_hdr(&mut r, &lod_scene(bias), &front_ortho(1.0), &no_bloom());
        assert_color(pixel(&hdr, W, 8, 8), level, &format!("LOD bias {bias}"));
    }
    // A live LOD-bias edit writes 4 bytes: no pipeline, bind group or buffer.
    let scene = lod_scene(0.0);
    let mut gpu = r.upload_scene(&scene);
    r.render_frame(&gpu, &front_ortho(1.0), &no_bloom())
        .expect("render");
    let old: Material = scene.materials[0].clone();
    let mut new = old.clone();
    if let Some(s) = new.samplers[TextureSlot::Emi.index()].as_mut() {
        s.lod_bias = 2.0;
    }
    let (pipelines, before) = (r.pipeline_count(), counters::counts());
    let cost = r.apply_material_edit(&mut gpu, 0, &old, &new);
    assert_eq!(cost.queue_writes, 1, "{cost:?}");
    assert!(!cost.rebound && !cost.pipeline_changed, "{cost:?}");
    r.render_frame(&gpu, &front_ortho(1.0), &no_bloom())
        .expect("render");
    assert_eq!(
        (r.pipeline_count(), counters::counts()),
        (pipelines, before)
    );
    let hdr = r.read_hdr().expect("hdr");
    assert_no_gpu_errors(&r);
    assert_color(pixel(&hdr, W, 8, 8), 2, "after the edit");
}

/// Two coplanar full-view quads, red then green in draw order; `bias` = (red's, green's)
/// RasterizerState0 depth bias.
fn coplanar_scene(red_first: bool, bias: (f32, f32)) -> Scene {
    let mut scene = Scene::default();
    let mut quads = Vec::new();
    for (label, color, b) in [("red", [255, 0, 0], bias.0), ("green", [0, 255, 0], bias.1)] {
        let mut m = unlit_material(&mut scene, label, RenderPass::Opaque, color, 255);
        m.label = label.into();
        let mut raster = m.rasterizer();
        raster.depth_bias = b;
        m.rasterizer_state = Some(raster);
        quads.push(m);
    }
    if !red_first {
        quads.reverse();
    }
    for m in quads {
        add_quad(&mut scene, m, Vec3::ZERO, Vec2::ONE);
    }
    scene
}

#[test]
fn depth_bias_decides_between_coplanar_meshes() {
    let mut r = renderer();
    let red = |px: [f32; 4]| px[0] > 0.5 && px[1] < 0.1;
    let green = |px: [f32; 4]| px[1] > 0.5 && px[0] < 0.1;
    for red_first in [true, false] {
        let order = if red_first {
            "red first"
        } else {
            "green first"
        };
        // A negative bias pulls a mesh towards the camera: it wins whatever the draw order.
        let hdr = render_hdr(
            &mut r,
            &coplanar_scene(red_first, (-5.0, 0.0)),
            &front_ortho(1.0),
            &no_bloom(),
        );
        assert!(
            red(pixel(&hdr, W, 8, 8)),
            "{order}, red biased: {:?}",
            pixel(&hdr, W, 8, 8)
        );
        let hdr = render_hdr(
            &mut r,
            &coplanar_scene(red_first, (0.0, -5.0)),
            &front_ortho(1.0),
            &no_bloom(),
        );
        assert!(
            green(pixel(&hdr, W, 8, 8)),
            "{order}, green biased: {:?}",
            pixel(&hdr, W, 8, 8)
        );
        // A positive bias pushes it behind.
        let hdr = render_hdr(
            &mut r,
            &coplanar_scene(red_first, (5.0, 0.0)),
            &front_ortho(1.0),
            &no_bloom(),
        );
        assert!(green(pixel(&hdr, W, 8, 8)), "{order}, red pushed back");
    }
    assert_eq!(depth_bias_units(-5.0), -5);
    assert_eq!(depth_bias_units(0.4), 0);
    assert_eq!(depth_bias_units(f32::NAN), 0);
}
