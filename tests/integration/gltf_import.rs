//! glTF files written by the tests themselves: attributes, material mapping, bad input.
use crate::common::*;
use glam::{Vec3, Vec4};
use smush_viewer::load;
use smush_viewer::scene::params::{cv, TextureSlot};
use smush_viewer::scene::{RenderPass, UvSet};
use smush_viewer::shader_db::{known, ShaderDatabase};
use std::path::Path;

fn b64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for i in 0..4 {
            if i <= c.len() {
                s.push(T[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// A unit quad facing +Z: positions, normals, uvs, colours, u16 indices; returns the bytes and
/// the (offset, length) of each part.
pub fn quad_buffer() -> (Vec<u8>, [(usize, usize); 5]) {
    let f = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    let parts = [
        f(&[
            -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0, -1.0, 1.0, 0.0,
        ]),
        f(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]),
        f(&[0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]),
        f(&[
            1.0, 0.5, 0.25, 1.0, 1.0, 0.5, 0.25, 1.0, 1.0, 0.5, 0.25, 1.0, 1.0, 0.5, 0.25, 1.0,
        ]),
        [0u16, 1, 2, 0, 2, 3]
            .iter()
            .flat_map(|x| x.to_le_bytes())
            .collect(),
    ];
    let mut buf = Vec::new();
    let mut ranges = [(0, 0); 5];
    for (i, p) in parts.iter().enumerate() {
        ranges[i] = (buf.len(), p.len());
        buf.extend_from_slice(p);
    }
    (buf, ranges)
}

pub fn gltf_json(
    buffer_uri: Option<&str>,
    buffer_len: usize,
    r: &[(usize, usize); 5],
    material: &str,
    images: &str,
) -> String {
    let uri = buffer_uri
        .map(|u| format!(r#","uri":"{u}""#))
        .unwrap_or_default();
    format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
"nodes":[{{"mesh":0,"translation":[0,0,0]}}],
"meshes":[{{"name":"quad","primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2,"COLOR_0":3}},"indices":4,"material":0}}]}}],
"buffers":[{{"byteLength":{buffer_len}{uri}}}],
"bufferViews":[{{"buffer":0,"byteOffset":{},"byteLength":{}}},{{"buffer":0,"byteOffset":{},"byteLength":{}}},{{"buffer":0,"byteOffset":{},"byteLength":{}}},{{"buffer":0,"byteOffset":{},"byteLength":{}}},{{"buffer":0,"byteOffset":{},"byteLength":{}}}],
"accessors":[
 {{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]}},
 {{"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"}},
 {{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"}},
 {{"bufferView":3,"componentType":5126,"count":4,"type":"VEC4"}},
 {{"bufferView":4,"componentType":5123,"count":6,"type":"SCALAR"}}],
"materials":[{material}]{images}
}}"#,
        r[0].0, r[0].1, r[1].0, r[1].1, r[2].0, r[2].1, r[3].0, r[3].1, r[4].0, r[4].1
    )
}

const BLEND_MATERIAL: &str = r#"{"name":"glassy","alphaMode":"BLEND","doubleSided":true,
 "pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1.0,0.5],"metallicFactor":0.25,"roughnessFactor":0.75,
   "baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":{"scale":[2,2],"offset":[0.5,0.25]}}}},
 "emissiveFactor":[1.0,0.5,0.0],
 "extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4.0},"KHR_materials_ior":{"ior":1.4}}}"#;

fn write_png(path: &Path, rgba: [u8; 4]) {
    image::RgbaImage::from_pixel(4, 4, image::Rgba(rgba))
        .save(path)
        .expect("png");
}

fn write_gltf(dir: &Path, texture_file: &str) -> std::path::PathBuf {
    let (buf, ranges) = quad_buffer();
    let uri = format!("data:application/octet-stream;base64,{}", b64(&buf));
    let images = format!(r#","textures":[{{"source":0}}],"images":[{{"uri":"{texture_file}"}}]"#);
    let json = gltf_json(Some(&uri), buf.len(), &ranges, BLEND_MATERIAL, &images);
    let path = dir.join("quad.gltf");
    std::fs::write(&path, json).expect("write");
    path
}

pub fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
    let mut j = json.as_bytes().to_vec();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = bin.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let total = 12 + 8 + j.len() + 8 + b.len();
    let mut out = Vec::new();
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out.extend_from_slice(&(b.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&b);
    out
}

pub fn write_glb(path: &Path, material: &str) {
    let (buf, ranges) = quad_buffer();
    let json = gltf_json(None, buf.len(), &ranges, material, "");
    std::fs::write(path, glb(&json, &buf)).expect("write");
}

pub const OPAQUE_MATERIAL: &str = r#"{"name":"plain","pbrMetallicRoughness":{"baseColorFactor":[0.8,0.2,0.1,1.0],"metallicFactor":0.0,"roughnessFactor":0.5}}"#;

#[test]
fn gltf_attributes_and_material_mapping() {
    let dir = temp_dir("gltf_map");
    write_png(&dir.join("col.png"), [200, 100, 50, 255]);
    let scene = load::load_model(&write_gltf(&dir, "col.png")).expect("load");
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    assert_eq!(scene.meshes.len(), 1);
    let mesh = &scene.meshes[0];
    assert_eq!(mesh.positions.len(), 4);
    assert_eq!(mesh.indices, vec![0, 1, 2, 0, 2, 3]);
    assert!(mesh.uv(UvSet::Map1).is_some() && mesh.uv(UvSet::UvSet).is_none());
    let cs1 = mesh.color_sets[0].as_ref().expect("colorSet1");
    assert!(
        (cs1[0] - Vec4::new(0.5, 0.25, 0.125, 0.5))
            .abs()
            .max_element()
            < 1e-6,
        "COLOR_0 is halved into colorSet1: {:?}",
        cs1[0]
    );
    let tangents = mesh.tangents.as_ref().expect("generated tangents");
    assert!(
        (tangents[0].truncate() - Vec3::X).length() < 1e-4,
        "tangent follows +u: {:?}",
        tangents[0]
    );

    let m = scene.material("glassy").expect("material by glTF name");
    assert_eq!(m.shader.program, known::PBR_EMISSIVE_UV);
    assert_eq!(m.shader.render_pass(), RenderPass::Sort);
    let program = ShaderDatabase::get()
        .program(&m.shader.program)
        .expect("real program");
    // Every parameter the program reads is filled, nothing else.
    for i in 0..64 {
        assert_eq!(
            m.vectors[i].is_some(),
            program.reads_vector(i),
            "CustomVector{i}"
        );
    }
    let blend = m.blend();
    assert_eq!(
        blend.source_color as u32,
        ssbh_data::matl_data::BlendFactor::SourceAlpha as u32
    );
    assert_eq!(
        m.rasterizer().cull_mode,
        ssbh_data::matl_data::CullMode::Disabled
    );
    assert_eq!(
        m.vectors[cv::ALBEDO_TINT],
        Some(Vec4::new(0.5, 0.25, 1.0, 1.0))
    );
    assert_eq!(
        m.vectors[cv::EMISSION_COLOR],
        Some(Vec4::new(4.0, 2.0, 0.0, 1.0))
    );
    // KHR_texture_transform: u' = 2u + 0.5 = 2(u − tx) → tx = −0.25; v' = 2v + 0.25 → ty = (0.25 − 1 + 2)/2.
    assert_eq!(
        m.vectors[cv::UV_TRANSFORM_MAP1],
        Some(Vec4::new(2.0, 2.0, -0.25, 0.625))
    );

    // Col keeps the texture with the factor's alpha baked in; PRM is packed on the CPU.
    let col = &scene.textures[m.textures[TextureSlot::Col.index()]
        .as_ref()
        .unwrap()
        .as_str()];
    assert!(col.is_srgb());
    assert_eq!(&col.data[..4], &[200, 100, 50, 128]);
    let prm = &scene.textures[m.textures[TextureSlot::Prm.index()]
        .as_ref()
        .unwrap()
        .as_str()];
    assert!(!prm.is_srgb());
    let spec = smush_viewer::load::gltf::ior_to_prm_specular(1.4);
    assert!((spec - ((0.4f32 / 2.4).powi(2) / 0.2)).abs() < 1e-6);
    assert_eq!(
        &prm.data[..4],
        &[64, 191, 255, (spec * 255.0).round() as u8]
    );
    assert_eq!(
        m.textures[TextureSlot::Emi.index()].as_deref(),
        Some("/common/shader/sfxpbs/default_white")
    );
}

#[test]
fn glb_loads_and_renders() {
    let dir = temp_dir("glb");
    let path = dir.join("plain.glb");
    write_glb(&path, OPAQUE_MATERIAL);
    let scene = load::load_model(&path).expect("load glb");
    let m = scene.material("plain").expect("material");
    assert_eq!(m.shader.render_pass(), RenderPass::Opaque);
    let mut r = renderer();
    let hdr = render_hdr(&mut r, &scene, &front_ortho(1.5), &settings(32, 32));
    let c = pixel(&hdr, 32, 16, 16);
    assert!(
        c[3] > 0.99 && c[0] > c[1] && c[0] > c[2],
        "the red quad is drawn: {c:?}"
    );
    assert_eq!(
        pixel(&hdr, 32, 0, 0)[3],
        0.0,
        "outside the quad stays empty"
    );
}

#[test]
fn mask_material_uses_an_alpha_tested_program() {
    let dir = temp_dir("mask");
    let path = dir.join("mask.glb");
    write_glb(
        &path,
        r#"{"name":"cut","alphaMode":"MASK","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.25]}}"#,
    );
    let scene = load::load_model(&path).expect("load");
    let m = scene.material("cut").expect("material");
    assert_eq!(m.shader.program, known::PBR_EMISSIVE_DISCARD);
    assert!(
        ShaderDatabase::get()
            .program(&m.shader.program)
            .expect("program")
            .discard
    );
    let mut r = renderer();
    let hdr = render_hdr(&mut r, &scene, &front_ortho(1.5), &settings(16, 16));
    assert_eq!(
        pixel(&hdr, 16, 8, 8)[3],
        0.0,
        "alpha 0.25 < 0.5 is discarded"
    );
}

#[test]
fn truncated_glb_is_an_error_naming_the_file() {
    let dir = temp_dir("trunc");
    let good = dir.join("good.glb");
    write_glb(&good, OPAQUE_MATERIAL);
    let bytes = std::fs::read(&good).expect("read");
    for cut in [0, 10, 30, bytes.len() / 2, bytes.len() - 4] {
        let bad = dir.join(format!("cut{cut}.glb"));
        std::fs::write(&bad, &bytes[..cut]).expect("write");
        let err = load::load_model(&bad)
            .expect_err("truncated file must fail")
            .to_string();
        assert!(
            err.contains(&format!("cut{cut}.glb")),
            "error does not name the file: {err}"
        );
    }
}

#[test]
fn missing_file_is_an_error_naming_it() {
    let err = load::load_model(Path::new("/nonexistent/dir/model.gltf"))
        .expect_err("missing")
        .to_string();
    assert!(err.contains("/nonexistent/dir/model.gltf"), "{err}");
}

#[test]
fn missing_texture_uses_the_default_and_names_the_file() {
    let dir = temp_dir("missing_tex");
    let scene = load::load_model(&write_gltf(&dir, "not_here.png"))
        .expect("a missing texture is not fatal");
    assert!(
        scene.warnings.iter().any(|w| w.contains("not_here.png")),
        "{:?}",
        scene.warnings
    );
    let m = scene.material("glassy").expect("material");
    let col = &scene.textures[m.textures[TextureSlot::Col.index()]
        .as_ref()
        .unwrap()
        .as_str()];
    assert_eq!(
        (col.width, col.height),
        (1, 1),
        "falls back to a solid base colour"
    );
    let mut r = renderer();
    let _ = render_hdr(&mut r, &scene, &front_ortho(1.5), &settings(16, 16));
}

#[test]
fn material_override_json_replaces_by_label() {
    let dir = temp_dir("override");
    let path = dir.join("plain.glb");
    write_glb(&path, OPAQUE_MATERIAL);
    let json = r#"{"major_version":1,"minor_version":6,"entries":[{"material_label":"plain","shader_label":"SFX_PBS_0100000008008269_opaque",
      "blend_states":[],"floats":[],"booleans":[],"vectors":[{"param_id":"CustomVector13","data":{"x":0.1,"y":0.2,"z":0.3,"w":1.0}}],
      "rasterizer_states":[],"samplers":[],"textures":[{"param_id":"Texture0","data":"/common/shader/sfxpbs/default_white"}]}]}"#;
    let mpath = dir.join("mat.json");
    std::fs::write(&mpath, json).expect("write");
    let mut scene = load::load_model(&path).expect("load");
    let n = load::matl_json::apply_overrides(&mut scene, &mpath).expect("apply");
    assert_eq!(n, 1);
    let m = scene.material("plain").expect("material");
    assert_eq!(m.shader.program, known::PBR);
    assert_eq!(m.vectors[13], Some(Vec4::new(0.1, 0.2, 0.3, 1.0)));
    std::fs::write(&mpath, "{ not json").expect("write");
    let err = load::matl_json::apply_overrides(&mut scene, &mpath)
        .expect_err("bad json")
        .to_string();
    assert!(err.contains("mat.json"), "{err}");
}

/// A quad whose base colour is image 0 at `image_uri`, written as `name.gltf` in `dir`.
fn write_embedded_image_gltf(dir: &Path, name: &str, image_uri: &str) -> std::path::PathBuf {
    let (buf, ranges) = quad_buffer();
    let uri = format!(
        "data:application/octet-stream;base64,{}",
        base64::encode(&buf)
    );
    let material = r#"{"name":"embedded","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,1],
      "baseColorTexture":{"index":0},"metallicFactor":0.0,"roughnessFactor":1.0}}"#;
    let images = format!(r#","textures":[{{"source":0}}],"images":[{{"uri":"{image_uri}"}}]"#);
    let json = gltf_json(Some(&uri), buf.len(), &ranges, material, &images);
    let path = dir.join(format!("{name}.gltf"));
    std::fs::write(&path, json).expect("write");
    path
}

#[test]
fn gltf_data_uri_images_are_decoded_and_a_broken_one_warns_once() {
    let dir = temp_dir("data_uri");
    let mut png = Vec::new();
    image::RgbaImage::from_pixel(4, 4, image::Rgba([200, 60, 30, 255]))
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .expect("png");
    let uri = format!("data:image/png;base64,{}", base64::encode(&png));
    let scene = load::load_model(&write_embedded_image_gltf(&dir, "good", &uri)).expect("load");
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let mut s = settings(16, 16);
    s.bloom = false;
    s.debug_mode = smush_viewer::scene::DebugMode::Albedo;
    let hdr = {
        let mut r = renderer();
        render_hdr(&mut r, &scene, &front_ortho(1.0), &s)
    };
    let lin = smush_viewer::scene::settings::srgb_to_linear;
    let expected = [lin(200.0 / 255.0), lin(60.0 / 255.0), lin(30.0 / 255.0)];
    let got = pixel(&hdr, 16, 8, 8);
    for c in 0..3 {
        assert!(
            (got[c] - expected[c]).abs() < 0.01,
            "embedded PNG colour: {got:?} vs {expected:?}"
        );
    }
    // A broken one: the default texture and one warning naming the problem.
    for bad in [
        "data:image/png;base64,@@not base64@@",
        "data:image/png,rawbytes",
    ] {
        let scene = load::load_model(&write_embedded_image_gltf(&dir, "bad", bad))
            .expect("a broken image is not fatal");
        let about: Vec<_> = scene
            .warnings
            .iter()
            .filter(|w| w.contains("image 0"))
            .collect();
        assert_eq!(about.len(), 1, "{bad}: {:?}", scene.warnings);
        assert!(about[0].contains("data URI"), "{}", about[0]);
    }
}
