//! Model folders: sample folder → load → render (pixels) → edit → save → reload; broken files.
use crate::common::*;
use glam::{Vec3, Vec4};
use smush_viewer::load::model_folder::{read_folder, to_scene};
use smush_viewer::load::sample_folder::{SampleFolder, SAMPLE_BONE_OFFSET};
use smush_viewer::load::{self, save};
use smush_viewer::scene::params::cv;
use smush_viewer::scene::{TextureDimension, TextureFormat};
use ssbh_data::matl_data::{MatlData, ParamId};
use std::path::Path;

/// Quad `i` of a 2×2 sample sits at (±0.5, ±0.5) + the bone offset; this is its centre pixel
/// for a `front_ortho(1.5)` camera at `size`×`size`.
fn quad_center_pixel(i: usize, size: u32) -> (u32, u32) {
    let x = if i.is_multiple_of(2) { -0.5 } else { 0.5 };
    let y = if i < 2 { 0.5 } else { -0.5 } + SAMPLE_BONE_OFFSET[1];
    let px = ((x / 1.5) * 0.5 + 0.5) * size as f32;
    let py = (0.5 - (y / 1.5) * 0.5) * size as f32;
    (px as u32, py as u32)
}

fn assert_close(got: [f32; 4], want: Vec4, tol: f32, what: &str) {
    for c in 0..3 {
        assert!(
            (got[c] - want[c]).abs() <= tol,
            "{what}: channel {c} is {} (want {}, ±{tol}); pixel {got:?}",
            got[c],
            want[c]
        );
    }
}

#[test]
fn sample_folder_loads_with_its_textures_bones_and_materials() {
    let dir = temp_dir("mf_load");
    SampleFolder::new(4, 2).unwrap().write(&dir).unwrap();
    let folder = read_folder(&dir).unwrap();
    assert!(folder.errors.is_empty(), "{:?}", folder.errors);
    let scene = to_scene(&folder);
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    assert_eq!(scene.meshes.len(), 4);
    assert_eq!(scene.materials.len(), 2);
    assert_eq!(scene.meshes[3].material.as_deref(), Some("sample_mat1"));
    // Parented to SampleBone without skin weights: the bone's world transform.
    let t = scene.meshes[0].transform.w_axis.truncate();
    assert_eq!(t, Vec3::from(SAMPLE_BONE_OFFSET));
    let col = &scene.textures["sample_col"];
    assert_eq!(col.format, TextureFormat::Bc7Srgb);
    assert_eq!(col.mip_count, 5);
    let cube = &scene.textures["sample_cube"];
    assert_eq!(cube.dimension, TextureDimension::Cube);
    assert_eq!(cube.depth_or_layers, 6);
    // Tangent0.w and the UVs come through as stored.
    assert_eq!(scene.meshes[0].tangents.as_ref().unwrap()[0].w, 1.0);
    assert!(scene.meshes[0].uvs[0].is_some());
}

#[test]
fn sample_folder_renders_each_quad_in_its_material_colour_with_no_texture_warnings() {
    let dir = temp_dir("mf_render");
    SampleFolder::new(4, 4).unwrap().write(&dir).unwrap();
    let scene = load::load_model(&dir).unwrap();
    let mut r = renderer();
    let gpu = r.upload_scene(&scene);
    // BC7 textures, the cube and the mixed-case names all resolve.
    assert!(gpu.warnings.is_empty(), "{:?}", gpu.warnings);
    let s = settings(64, 64);
    let img = render_hdr(&mut r, &scene, &front_ortho(1.5), &s);
    for i in 0..4 {
        let (x, y) = quad_center_pixel(i, 64);
        // Unlit twin: black albedo, no specular, emission white × CustomVector3.
        assert_close(
            pixel(&img, 64, x, y),
            SampleFolder::color(i),
            0.02,
            &format!("quad {i}"),
        );
    }
}

#[test]
fn edit_save_reload_changes_only_the_edited_vector() {
    let dir = temp_dir("mf_roundtrip");
    SampleFolder::new(4, 4).unwrap().write(&dir).unwrap();
    let numatb = dir.join("model.numatb");
    let original_bytes = std::fs::read(&numatb).unwrap();
    let before = MatlData::from_file(&numatb).unwrap();

    let mut scene = load::load_model(&dir).unwrap();
    // CustomVector3 = 2 × what the HDR shows (the shader's emission scale is 0.5).
    let new_color = Vec4::new(0.9, 0.1, 0.4, 1.0);
    let i = scene.material_index("sample_mat2").unwrap();
    scene.materials[i].vectors[cv::EMISSION_COLOR] = Some(new_color);
    save::save_numatb(&numatb, &scene.materials, &[]).unwrap();

    // The original is kept once, byte for byte; a second save leaves the backup alone.
    assert_eq!(
        std::fs::read(save::backup_path(&numatb)).unwrap(),
        original_bytes
    );
    save::save_numatb(&numatb, &scene.materials, &[]).unwrap();
    assert_eq!(
        std::fs::read(save::backup_path(&numatb)).unwrap(),
        original_bytes
    );
    // No temporary file is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());

    let after = MatlData::from_file(&numatb).unwrap();
    assert_eq!(before.entries.len(), after.entries.len());
    for (b, a) in before.entries.iter().zip(&after.entries) {
        if b.material_label != "sample_mat2" {
            assert_eq!(b, a, "untouched material {} changed", b.material_label);
            continue;
        }
        let mut expected = b.clone();
        let v = expected
            .vectors
            .iter_mut()
            .find(|p| p.param_id == ParamId::CustomVector3)
            .unwrap();
        v.data = ssbh_data::Vector4::new(0.9, 0.1, 0.4, 1.0);
        assert_eq!(&expected, a, "only CustomVector3 may change");
    }

    // The reloaded folder renders the new colour where the old one was.
    let scene = load::load_model(&dir).unwrap();
    let mut r = renderer();
    let img = render_hdr(&mut r, &scene, &front_ortho(1.5), &settings(64, 64));
    let (x, y) = quad_center_pixel(2, 64);
    let shown = (new_color.truncate() * twin_emission()).extend(1.0);
    assert_close(pixel(&img, 64, x, y), shown, 0.02, "edited quad");
    let (x, y) = quad_center_pixel(1, 64);
    assert_close(
        pixel(&img, 64, x, y),
        SampleFolder::color(1),
        0.02,
        "other quad",
    );
}

#[test]
fn saving_an_untouched_folder_writes_the_same_bytes() {
    let dir = temp_dir("mf_untouched");
    SampleFolder::new(3, 3).unwrap().write(&dir).unwrap();
    let numatb = dir.join("model.numatb");
    let bytes = std::fs::read(&numatb).unwrap();
    let scene = load::load_model(&dir).unwrap();
    save::save_numatb(&numatb, &scene.materials, &[]).unwrap();
    assert_eq!(std::fs::read(&numatb).unwrap(), bytes);
}

fn corruptions(original: &[u8]) -> Vec<(&'static str, Vec<u8>)> {
    // A fixed-seed xorshift, so a failure reproduces.
    let mut state = 0x9e37_79b9_7f4a_7c15u64 ^ original.len() as u64;
    let random: Vec<u8> = (0..original.len().max(256))
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state as u8
        })
        .collect();
    vec![
        ("truncated", original[..original.len() / 2].to_vec()),
        ("zero-length", Vec::new()),
        ("random bytes", random),
    ]
}

fn file_named_in(errors: &[String], file: &Path) -> bool {
    let name = file.file_name().unwrap().to_string_lossy().to_string();
    errors.iter().any(|e| e.contains(&name))
}

#[test]
fn broken_files_are_reported_by_name_and_the_rest_still_loads() {
    let files = [
        "model.numshb",
        "model.numdlb",
        "model.numatb",
        "model.nusktb",
        "model.adjb",
        "model.numshexb",
        "sample_col.nutexb",
        "sample_cube.nutexb",
    ];
    let clean = temp_dir("mf_bad_src");
    SampleFolder::new(2, 2)
        .unwrap()
        .with_adjacency()
        .write(&clean)
        .unwrap();
    for file in files {
        let original = std::fs::read(clean.join(file)).unwrap();
        for (kind, bytes) in corruptions(&original) {
            let dir = temp_dir(&format!("mf_bad_{file}_{}", kind.replace(' ', "_")));
            for e in std::fs::read_dir(&clean).unwrap().flatten() {
                std::fs::copy(e.path(), dir.join(e.file_name())).unwrap();
            }
            std::fs::write(dir.join(file), &bytes).unwrap();
            let folder = read_folder(&dir).unwrap();
            let errors: Vec<String> = folder.errors.iter().map(|e| e.to_string()).collect();
            assert!(
                file_named_in(&errors, &dir.join(file)),
                "{file} {kind}: no error names it: {errors:?}"
            );
            let loaded = load::load_model(&dir);
            if file == "model.numshb" {
                let e = loaded
                    .expect_err("a broken numshb cannot be drawn")
                    .to_string();
                assert!(e.contains(file), "{e}");
            } else {
                let scene = loaded.unwrap();
                assert!(file_named_in(&scene.warnings, &dir.join(file)));
                // The meshes still load (they are only undrawn when their materials are gone).
                assert_eq!(scene.meshes.len(), 2, "{file} {kind}");
            }
            // The check command reports it as an error as well.
            let report = smush_viewer::validate::check_path(&dir);
            assert!(report.has_errors(), "{file} {kind}: check found no error");
        }
    }
}

fn twin_emission() -> f32 {
    smush_viewer::twin::EMISSION_SCALE
}
