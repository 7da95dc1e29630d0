//! Model folders from the command line (render trees, matl export/import, --stage-render),
//! BCn uploads against their CPU decode, RENORMAL normals.
use crate::common::*;
use glam::{Quat, Vec3, Vec4};
use smush_viewer::load::model_folder::{read_folder, renormal, to_scene};
use smush_viewer::load::nutexb::encode_rgba8;
use smush_viewer::load::sample_folder::{write_stage_render, SampleFolder, SampleLight};
use smush_viewer::load::{self, lut, stage};
use smush_viewer::scene::params::cv;
use smush_viewer::scene::settings::srgb_to_linear;
use smush_viewer::scene::{TextureData, TextureDimension, TextureFormat};
use ssbh_data::matl_data::MatlData;
use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        if e.path().is_file() {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn render_tree_finds_every_model_folder_and_names_outputs_by_path() {
    let sample = temp_dir("tree_sample");
    SampleFolder::new(4, 4).unwrap().write(&sample).unwrap();
    let root = temp_dir("tree_root");
    copy_dir(&sample, &root.join("mario/model/body/c00"));
    copy_dir(&sample, &root.join("mario/model/body/c01"));
    copy_dir(&sample, &root.join("luigi/model/body/c00"));
    // A folder inside a model folder is part of that model, not another model.
    copy_dir(&sample, &root.join("luigi/model/body/c00/nested"));
    let found = load::find_models(&root).unwrap();
    assert_eq!(found.len(), 3, "{found:?}");

    let out = temp_dir("tree_out");
    let status = bin()
        .args([
            "render",
            "--width",
            "48",
            "--height",
            "48",
            "--no-bloom",
            "-o",
        ])
        .arg(&out)
        .arg(&root)
        .status()
        .unwrap();
    assert!(status.success());
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "luigi_model_body_c00.png",
            "mario_model_body_c00.png",
            "mario_model_body_c01.png"
        ]
    );
    // Each image shows the four coloured quads over the background.
    let img = image::open(out.join("mario_model_body_c00.png"))
        .unwrap()
        .to_rgba8();
    let bg = *img.get_pixel(0, 0);
    let colored = img.pixels().filter(|p| **p != bg).count();
    assert!(
        colored > 48 * 48 / 4,
        "{colored} pixels differ from the background"
    );
}

#[test]
fn matl_export_edit_import_round_trip() {
    let dir = temp_dir("matl_cli");
    SampleFolder::new(2, 2).unwrap().write(&dir).unwrap();
    let json = dir.join("materials.json");
    let status = bin()
        .args(["matl", "export", "-o"])
        .arg(&json)
        .arg(&dir)
        .status()
        .unwrap();
    assert!(status.success());
    let before = MatlData::from_file(dir.join("model.numatb")).unwrap();
    let mut value: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    // ssbh_data_json's layout: entries[].vectors[] with param_id and data {x,y,z,w}.
    let vectors = value["entries"][1]["vectors"].as_array_mut().unwrap();
    let cv3 = vectors
        .iter_mut()
        .find(|v| v["param_id"] == "CustomVector3")
        .unwrap();
    cv3["data"]["x"] = serde_json::json!(0.25);
    std::fs::write(&json, serde_json::to_string(&value).unwrap()).unwrap();
    let status = bin()
        .args(["matl", "import", "-o"])
        .arg(dir.join("model.numatb"))
        .arg(&json)
        .status()
        .unwrap();
    assert!(status.success());
    assert!(dir.join("model.numatb.bak").exists());
    let after = MatlData::from_file(dir.join("model.numatb")).unwrap();
    assert_eq!(before.entries[0], after.entries[0]);
    let scene = load::load_model(&dir).unwrap();
    let v = scene.materials[1].vector(cv::EMISSION_COLOR);
    assert_eq!(v.x, 0.25);
    assert_eq!(
        v.y,
        smush_viewer::load::sample_folder::emission_for(SampleFolder::color(1)).y
    );

    // A bad JSON file is an error naming it, and the numatb is untouched.
    std::fs::write(&json, "{ not json").unwrap();
    let out = bin()
        .args(["matl", "import", "-o"])
        .arg(&dir)
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("materials.json"));
    assert_eq!(
        MatlData::from_file(dir.join("model.numatb")).unwrap(),
        after
    );
}

/// A LUT that maps every colour to `rgb`.
pub(crate) fn solid_lut(rgb: [u8; 3]) -> TextureData {
    let mut t = lut::identity();
    for px in t.data.chunks_exact_mut(4) {
        px[..3].copy_from_slice(&rgb);
    }
    t
}

/// An 8×8 cube map of one colour.
pub(crate) fn cube(rgba: [u8; 4]) -> TextureData {
    encode_rgba8(8, 8, 6, &rgba.repeat(8 * 8 * 6), TextureFormat::Rgba8Unorm).unwrap()
}

#[test]
fn stage_render_folder_reads_light_cube_and_lut() {
    let dir = temp_dir("stage_read");
    let q = Quat::from_rotation_x(0.7) * Quat::from_rotation_y(-0.4);
    write_stage_render(
        &dir,
        SampleLight {
            rotation: q.to_array(),
            color: [2.0, 3.0, 4.0, 1.0],
            intensity: 1.5,
        },
        &cube([10, 20, 30, 255]),
        &lut::identity(),
    )
    .unwrap();
    let s = stage::read(&dir).unwrap();
    assert!(s.errors.is_empty(), "{:?}", s.errors);
    let l = s.chr_light.unwrap();
    assert!(
        (l.direction - q * Vec3::Z).length() < 1e-3,
        "{:?}",
        l.direction
    );
    assert_eq!(l.color, Vec3::new(2.0, 3.0, 4.0));
    assert_eq!(l.intensity, 1.5);
    assert_eq!(s.stage_lights.len(), 1);
    assert_eq!(s.scene_vectors["CustomVector8"], Vec4::ONE);
    let c = s.reflection_cube.unwrap();
    assert_eq!(
        (c.dimension, c.depth_or_layers),
        (TextureDimension::Cube, 6)
    );
    // The LUT comes back exactly (a 16³ 3D nutexb).
    assert_eq!(s.lut.unwrap().data, lut::identity().data);

    // A broken light file (truncated, empty, random bytes) is an error naming it; the cube and
    // the LUT still read.
    let light_path = dir.join("light").join("light00.nuanmb");
    let good = std::fs::read(&light_path).unwrap();
    let random: Vec<u8> = (0..good.len()).map(|i| (i * 7919 % 251) as u8).collect();
    for bad in [good[..good.len() / 2].to_vec(), Vec::new(), random] {
        std::fs::write(&light_path, &bad).unwrap();
        let s = stage::read(&dir).unwrap();
        assert!(s.chr_light.is_none() && s.reflection_cube.is_some() && s.lut.is_some());
        assert!(
            s.errors[0].to_string().contains("light00.nuanmb"),
            "{:?}",
            s.errors
        );
    }
    std::fs::write(&light_path, &good).unwrap();

    // A LUT of the wrong shape is an error naming the file; the rest still reads.
    smush_viewer::load::nutexb::write(&dir.join("color_grading_lut.nutexb"), &cube([0; 4]))
        .unwrap();
    let s = stage::read(&dir).unwrap();
    assert!(s.chr_light.is_some() && s.lut.is_none());
    assert!(s.errors[0].to_string().contains("color_grading_lut.nutexb"));
}

#[test]
fn stage_render_lut_grades_the_cli_output() {
    let sample = temp_dir("stage_cli_sample");
    SampleFolder::new(1, 1).unwrap().write(&sample).unwrap();
    let stage_dir = temp_dir("stage_cli_stage");
    let light = SampleLight {
        rotation: [0.0, 0.0, 0.0, 1.0],
        color: [4.0, 4.0, 4.0, 1.0],
        intensity: 1.0,
    };
    write_stage_render(
        &stage_dir,
        light,
        &cube([0, 0, 0, 255]),
        &solid_lut([0, 255, 0]),
    )
    .unwrap();
    let out = temp_dir("stage_cli_out");
    let render = |extra: &[&str], png: &str| {
        let status = bin()
            .args(["render", "--width", "32", "--height", "32", "--no-bloom"])
            .args(["--background", "transparent", "-o"])
            .arg(out.join(png))
            .args(extra)
            .arg(&sample)
            .status()
            .unwrap();
        assert!(status.success());
        // A name without an extension is a directory: the model's image inside it.
        let entry = std::fs::read_dir(out.join(png))
            .unwrap()
            .flatten()
            .next()
            .unwrap();
        assert!(entry
            .file_name()
            .to_string_lossy()
            .ends_with("stage_cli_sample.png"));
        image::open(entry.path()).unwrap().to_rgba8()
    };
    let stage_arg = stage_dir.to_string_lossy().into_owned();
    let graded = render(&["--stage-render", &stage_arg], "graded");
    let plain = render(&[], "plain");
    let centre = |img: &image::RgbaImage| *img.get_pixel(16, 12);
    // A LUT that maps everything to pure green: the quad turns green, whatever its colour.
    let g = centre(&graded);
    assert!(g[0] < 8 && g[1] > 245 && g[2] < 8 && g[3] > 245, "{g:?}");
    let p = centre(&plain);
    assert!(
        p[0] > 8 || p[2] > 8,
        "without the stage LUT the quad keeps its colour: {p:?}"
    );
    // --lut accepts the LUT nutexb on its own.
    let lut_arg = stage_dir
        .join("color_grading_lut.nutexb")
        .to_string_lossy()
        .into_owned();
    let g = centre(&render(&["--lut", &lut_arg], "lut"));
    assert!(g[0] < 8 && g[1] > 245 && g[2] < 8, "{g:?}");
}

#[test]
fn bc_textures_render_like_their_cpu_decode() {
    // 16×16 uploads as BC1 directly; 6×6 is not a whole number of blocks and is decoded on
    // the CPU first. Both must show the decoded texel.
    for size in [16u32, 6] {
        let mut s = SampleFolder::new(1, 1).unwrap();
        let tex = encode_rgba8(
            size,
            size,
            1,
            &[200, 120, 40, 255].repeat((size * size) as usize),
            TextureFormat::Bc1Srgb,
        )
        .unwrap();
        let texel = tex.decode().unwrap().data[..4].to_vec();
        s.textures
            .iter_mut()
            .find(|(n, _)| n == "sample_emi")
            .unwrap()
            .1 = tex;
        let dir = temp_dir(&format!("bc_{size}"));
        s.write(&dir).unwrap();
        let mut scene = load::load_model(&dir).unwrap();
        assert_eq!(scene.textures["sample_emi"].format, TextureFormat::Bc1Srgb);
        scene.materials[0].vectors[cv::EMISSION_COLOR] =
            Some(smush_viewer::load::sample_folder::emission_for(Vec4::ONE));
        let mut r = renderer();
        let img = render_hdr(&mut r, &scene, &front_ortho(1.0), &settings(32, 32));
        let got = pixel(&img, 32, 16, 10);
        for c in 0..3 {
            let want = srgb_to_linear(texel[c] as f32 / 255.0);
            assert!(
                (got[c] - want).abs() < 0.02,
                "size {size} channel {c}: {got:?} vs {want}"
            );
        }
    }
}

#[test]
fn renormal_meshes_get_smooth_normals_from_adjb() {
    let mut s = SampleFolder::new(1, 1).unwrap().with_adjacency();
    s.matl.entries[0].material_label = "RENORMAL_sample_mat0".into();
    s.modl.entries[0].material_label = "RENORMAL_sample_mat0".into();
    // Exported normals point sideways; the game recomputes them from the faces.
    s.mesh.objects[0].normals[0].data =
        ssbh_data::mesh_data::VectorData::Vector3(vec![[1.0, 0.0, 0.0]; 4]);
    let dir = temp_dir("renormal");
    s.write(&dir).unwrap();
    let scene = to_scene(&read_folder(&dir).unwrap());
    for n in scene.meshes[0].normals.as_ref().unwrap() {
        assert!((*n - Vec3::Z).length() < 1e-5, "{n:?}");
    }
    // No adjacency data: no normals.
    assert!(renormal(&[Vec3::ZERO], &[]).is_none());
}

#[test]
fn numshexb_draw_model_off_hides_the_mesh_and_missing_materials_are_not_drawn() {
    let mut s = SampleFolder::new(3, 3).unwrap();
    s.meshex.as_mut().unwrap().mesh_object_groups[0].entry_flags[0].draw_model = false;
    s.modl.entries[2].material_label = "no_such_material".into();
    let dir = temp_dir("meshex");
    s.write(&dir).unwrap();
    let scene = to_scene(&read_folder(&dir).unwrap());
    let names: Vec<_> = scene.meshes.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["sample_mesh1", "sample_mesh2"]);
    assert_eq!(scene.meshes[1].material, None);
    assert!(scene
        .warnings
        .iter()
        .any(|w| w.contains("model.numdlb") && w.contains("no_such_material")));
}

#[test]
fn stage_frame_picks_the_light_animations_frame() {
    let dir = temp_dir("stage_frames");
    let at = |color: [f32; 4]| SampleLight {
        rotation: [0.0, 0.0, 0.0, 1.0],
        color,
        intensity: 1.0,
    };
    smush_viewer::load::sample_folder::write_stage_render_frames(
        &dir,
        &[at([4.0, 4.0, 4.0, 1.0]), at([6.0, 0.5, 0.5, 1.0])],
        &cube([40, 40, 40, 255]),
        &lut::identity(),
    )
    .unwrap();
    let s = stage::read_at(&dir, 1).unwrap();
    assert_eq!(s.chr_light.unwrap().color, Vec3::new(6.0, 0.5, 0.5));
    assert_eq!(s.stage_lights[0].1.color, Vec3::new(6.0, 0.5, 0.5));
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    assert_eq!(
        stage::read(&dir).unwrap().chr_light.unwrap().color,
        Vec3::splat(4.0)
    );
    // Past the end: the last frame, with a warning naming the file and both frames.
    let s = stage::read_at(&dir, 9).unwrap();
    assert_eq!(s.chr_light.unwrap().color, Vec3::new(6.0, 0.5, 0.5));
    assert!(
        s.warnings[0].contains("light00.nuanmb") && s.warnings[0].contains("frame 9"),
        "{:?}",
        s.warnings
    );

    // The CLI lights the demo with the frame asked for: the red frame reddens it.
    let out = temp_dir("stage_frames_out");
    let stage_arg = dir.to_string_lossy().into_owned();
    let render = |frame: &str| {
        let png = out.join(format!("f{frame}.png"));
        let o = bin()
            .args(["render", "--width", "48", "--height", "48", "--no-bloom"])
            .args(["--stage-render", &stage_arg, "--stage-frame", frame, "-o"])
            .arg(&png)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (
            image::open(&png).unwrap().to_rgba8(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let (white, _) = render("0");
    let (red, _) = render("1");
    let balance = |img: &image::RgbaImage| {
        img.pixels()
            .map(|p| i64::from(p[0]) - i64::from(p[2]))
            .sum::<i64>()
    };
    assert!(
        balance(&red) > balance(&white) + 48 * 48 * 4,
        "frame 1's red light: {} vs {}",
        balance(&red),
        balance(&white)
    );
    let (_, stderr) = render("7");
    assert!(stderr.contains("frame 7"), "{stderr}");
    // --stage-frame needs a stage.
    let o = bin()
        .args(["render", "--stage-frame", "1", "-o"])
        .arg(out.join("none.png"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn stage_lights_light_stage_models_and_the_cli_moves_and_colours_them() {
    let dir = temp_dir("stage_lights_cli");
    write_stage_render(
        &dir,
        SampleLight {
            rotation: [0.0, 0.0, 0.0, 1.0],
            color: [4.0, 4.0, 4.0, 1.0],
            intensity: 1.0,
        },
        &cube([40, 40, 40, 255]),
        &lut::identity(),
    )
    .unwrap();
    let out = temp_dir("stage_lights_cli_out");
    let stage_arg = dir.to_string_lossy().into_owned();
    let render = |extra: &[&str], name: &str| {
        let png = out.join(format!("{name}.png"));
        let o = bin()
            .args(["render", "--width", "48", "--height", "48", "--no-bloom"])
            .args(["--stage-render", &stage_arg])
            .args(extra)
            .arg("-o")
            .arg(&png)
            .output()
            .unwrap();
        (
            o.status.code(),
            png,
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let blue_of = |png: &std::path::Path| {
        image::open(png)
            .unwrap()
            .to_rgba8()
            .pixels()
            .map(|p| i64::from(p[2]) - i64::from(p[0]))
            .sum::<i64>()
    };
    let (code, plain, e) = render(&[], "plain");
    assert_eq!(code, Some(0), "{e}");
    // A blue LightStg0 leaves the demo (fighter models: LightChr) as it was ...
    let blue = ["--stage-light-color", "0:0.2,0.2,8"];
    let (code, fighter, e) = render(&blue, "fighter");
    assert_eq!(code, Some(0), "{e}");
    assert_eq!(
        image::open(&plain).unwrap().to_rgba8(),
        image::open(&fighter).unwrap().to_rgba8()
    );
    // ... and turns it blue once its light set is the stage's.
    let staged: Vec<&str> = blue
        .iter()
        .copied()
        .chain(["--light-set", "stage0"])
        .collect();
    let (code, stage_png, e) = render(&staged, "stage");
    assert_eq!(code, Some(0), "{e}");
    assert!(
        blue_of(&stage_png) > blue_of(&plain) + 48 * 48 * 4,
        "{} vs {}",
        blue_of(&stage_png),
        blue_of(&plain)
    );
    // Turning that light away darkens what it lit.
    let away: Vec<&str> = staged
        .iter()
        .copied()
        .chain(["--stage-light", "0:180,-60,1"])
        .collect();
    let (code, away_png, e) = render(&away, "away");
    assert_eq!(code, Some(0), "{e}");
    assert!(
        blue_of(&away_png) < blue_of(&stage_png),
        "the light turned away"
    );
    // A light the stage lacks is refused, naming it.
    let (code, _, e) = render(&["--stage-light", "3:0,0"], "missing");
    assert_eq!(code, Some(2), "{e}");
    assert!(
        e.contains("LightStg3") && e.contains("1 stage light"),
        "{e}"
    );
    let (code, _, e) = render(&["--light-set", "sun"], "badset");
    assert_eq!(code, Some(2), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
