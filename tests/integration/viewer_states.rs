//! The panel's texture, sampler, BlendState0 and RasterizerState0 editors, the material label,
//! the hover tint and the menu's dialog paths, driven through egui_kittest like a user.
use crate::common::*;
use crate::viewer_features::{
    center_pixel, click, harness, one_quad, open, pick, settle, step_until, Answers, State,
};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::app::Viewer;
use smush_viewer::gpu::counters;
use smush_viewer::load::sample_folder::SampleFolder;
use smush_viewer::scene::material::{blend_presets, BlendFactor, CullMode, FillMode, WrapMode};
use smush_viewer::scene::params::TextureSlot;
use smush_viewer::scene::{RenderPass, Scene};

const BLACK: &str = "/common/shader/sfxpbs/default_black";

fn glow(h: &Harness<'_, State>) -> smush_viewer::scene::Material {
    let scene = &h.state().0.docs[0].scene;
    scene.material("glow").cloned().expect("glow")
}

fn material(h: &Harness<'_, State>) -> smush_viewer::scene::Material {
    h.state().0.docs[0].scene.materials[0].clone()
}

#[test]
fn texture_sampler_blend_and_raster_editors_work_through_the_panel() {
    // A blue quad behind the grey glow quad, drawn first, so blending shows.
    let mut scene = Scene::default();
    let back = unlit_material(&mut scene, "back", RenderPass::Opaque, [0, 0, 160], 255);
    add_quad(
        &mut scene,
        back,
        Vec3::new(0.0, 0.0, -1.0),
        Vec2::splat(6.0),
    );
    let mut grey = unlit_material(&mut scene, "glow", RenderPass::Opaque, [200, 200, 200], 255);
    grey.vectors[smush_viewer::scene::params::cv::EMISSION_COLOR] =
        Some(Vec4::new(0.25, 0.25, 0.25, 1.0));
    add_quad(&mut scene, grey, Vec3::ZERO, Vec2::splat(4.0));
    let mut h = harness(|r| Viewer::with_scene(r, scene));
    h.get_by_label_contains("glow").click();
    settle(&mut h);
    // Off the list, so the hover tint is not in the pixels.
    h.hover_at(egui::pos2(600.0, 650.0));
    settle(&mut h);
    let lit = center_pixel(&h.state().1);
    assert!(
        lit[0] > 60 && lit[0] < 200 && lit[2] < 200,
        "the emissive quad is drawn, grey: {lit:?}"
    );

    let emi = TextureSlot::Emi.index();
    texture_edit_rebinds_one_material(&mut h, emi, lit);
    sampler_edits(&mut h, emi);
    blend_edits(&mut h, lit);
    raster_edits(&mut h);
    assert!(h.state().0.docs[0].is_modified());
    assert_no_gpu_errors(&h.state().1);
}

/// Texture5 → default_black: one bind group (this material's), no buffer, no pipeline; undo
/// restores the pixels.
fn texture_edit_rebinds_one_material(h: &mut Harness<'_, State>, emi: usize, lit: [u8; 4]) {
    click(h, "Textures and samplers");
    let (pipes, base) = (h.state().1.pipeline_count(), counters::counts());
    pick(h, &format!("Texture{emi}"), BLACK);
    assert_eq!(glow(h).textures[emi].as_deref(), Some(BLACK));
    let after = counters::counts();
    assert_eq!(after.bind_groups, base.bind_groups + 1, "one bind group");
    assert_eq!(after.buffers, base.buffers, "no buffer for a texture edit");
    assert_eq!(h.state().1.pipeline_count(), pipes, "no pipeline");
    let dark = center_pixel(&h.state().1);
    assert!(dark[0] < 5 && dark[1] < 5, "emission now black: {dark:?}");
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    settle(h);
    assert_ne!(glow(h).textures[emi].as_deref(), Some(BLACK), "undo");
    assert_eq!(center_pixel(&h.state().1), lit, "undo restores the pixels");
}

/// Sampler5: wrap S (rebinds, no buffer), LOD bias, max anisotropy and border colour.
fn sampler_edits(h: &mut Harness<'_, State>, emi: usize) {
    click(h, &format!("Sampler{emi}"));
    let base = counters::counts();
    pick(h, &format!("Sampler{emi} wrap S"), "Clamp to edge");
    let s = glow(h).samplers[emi].clone().expect("sampler");
    assert_eq!(s.wraps, WrapMode::ClampToEdge);
    let after = counters::counts();
    assert_eq!(
        after.bind_groups,
        base.bind_groups + 1,
        "the sampler rebinds"
    );
    assert_eq!(after.buffers, base.buffers);
    let bias = format!("Sampler{emi} LOD bias");
    h.get_by_label(&bias).focus();
    settle(h);
    h.get_by_label(&bias).type_text("2");
    h.key_press(egui::Key::Enter);
    settle(h);
    let s = glow(h).samplers[emi].clone().expect("sampler");
    assert!(
        (s.lod_bias - 2.0).abs() < 1e-6,
        "typed LOD bias: {}",
        s.lod_bias
    );
    // Max anisotropy and the border colour (what "Clamp to border" returns).
    pick(h, &format!("Sampler{emi} max anisotropy"), "4");
    let s = glow(h).samplers[emi].clone().expect("sampler");
    assert_eq!(
        s.max_anisotropy,
        smush_viewer::scene::material::MaxAnisotropy::Four
    );
    let red = format!("Sampler{emi} border R");
    h.get_by_label(&red).focus();
    settle(h);
    h.get_by_label(&red).type_text("0.5");
    h.key_press(egui::Key::Enter);
    settle(h);
    let s = glow(h).samplers[emi].clone().expect("sampler");
    assert!(
        (s.border_color.r - 0.5).abs() < 1e-6,
        "typed border red: {}",
        s.border_color.r
    );
}

/// BlendState0: a preset, then a raw factor (pixels over the blue quad), then alpha to
/// coverage.
fn blend_edits(h: &mut Harness<'_, State>, lit: [u8; 4]) {
    click(h, "BlendState0");
    let base = counters::counts();
    click(h, "Additive");
    let b = glow(h).blend();
    let add = blend_presets::additive();
    assert_eq!(
        (b.source_color, b.destination_color),
        (add.source_color, add.destination_color)
    );
    assert_eq!(
        counters::counts(),
        base,
        "a blend edit creates no buffer or bind group"
    );
    let added = center_pixel(&h.state().1);
    assert!(
        added[2] as i32 > lit[2] as i32 + 50 && added[0].abs_diff(lit[0]) < 8,
        "additive over the blue quad: {lit:?} → {added:?}"
    );
    pick(h, "BlendState0 source colour", "Zero");
    assert_eq!(glow(h).blend().source_color, BlendFactor::Zero);
    let zero = center_pixel(&h.state().1);
    assert!(
        zero[0] < 5 && zero[2] > 100,
        "zero × source + the blue quad: {zero:?}"
    );
    click(h, "Alpha to coverage");
    assert!(glow(h).blend().alpha_sample_to_coverage);
}

/// RasterizerState0: fill, cull and depth bias.
fn raster_edits(h: &mut Harness<'_, State>) {
    click(h, "RasterizerState0");
    pick(h, "RasterizerState0 fill", "Line");
    assert_eq!(glow(h).rasterizer().fill_mode, FillMode::Line);
    pick(h, "RasterizerState0 cull", "None");
    assert_eq!(glow(h).rasterizer().cull_mode, CullMode::Disabled);
    let depth = "RasterizerState0 depth bias";
    h.get_by_label(depth).focus();
    settle(h);
    h.get_by_label(depth).type_text("0.5");
    h.key_press(egui::Key::Enter);
    settle(h);
    assert!((glow(h).rasterizer().depth_bias - 0.5).abs() < 1e-6);
}

#[test]
fn hovering_a_material_tints_only_its_meshes_and_creates_nothing() {
    let mut scene = one_quad();
    let other = unlit_material(&mut scene, "other", RenderPass::Opaque, [10, 200, 10], 255);
    add_quad(
        &mut scene,
        other,
        Vec3::new(1.5, 1.5, 0.5),
        Vec2::splat(0.4),
    );
    let mut h = harness(|r| Viewer::with_scene(r, scene));
    settle(&mut h);
    let plain = h.state().1.read_output().expect("viewport");
    let (w, hgt) = plain.dimensions();
    let base = (h.state().1.pipeline_count(), counters::counts());

    h.get_by_label_contains("other").hover();
    settle(&mut h);
    assert_eq!(h.state().0.docs[0].gpu.highlighted, Some(1));
    assert_eq!(
        (h.state().1.pipeline_count(), counters::counts()),
        base,
        "the hover created a pipeline, bind group or buffer"
    );
    let tinted = h.state().1.read_output().expect("viewport");
    // The centre is material 0's quad: unchanged. Some of "other"'s pixels turned yellow.
    assert_eq!(
        tinted.get_pixel(w / 2, hgt / 2),
        plain.get_pixel(w / 2, hgt / 2),
        "another material's mesh is not tinted"
    );
    let yellowed = plain
        .pixels()
        .zip(tinted.pixels())
        .filter(|(a, b)| {
            let (a, b) = (a.0.map(i32::from), b.0.map(i32::from));
            b[0] > a[0] + 60 && b[1] >= a[1] && b[2] <= a[2]
        })
        .count();
    assert!(yellowed > 20, "tinted pixels: {yellowed}");
    let changed = plain
        .pixels()
        .zip(tinted.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        changed <= yellowed + yellowed / 5,
        "only the hovered mesh changes: {changed} changed, {yellowed} yellowed"
    );

    // Off the list: the tint goes and the frame is the plain one again.
    h.hover_at(egui::pos2(600.0, 650.0));
    settle(&mut h);
    assert_eq!(h.state().0.docs[0].gpu.highlighted, None);
    assert_eq!(
        h.state().1.read_output().expect("viewport").as_raw(),
        plain.as_raw()
    );
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn renaming_a_material_moves_its_meshes_and_saves_numatb_and_numdlb() {
    let dir = temp_dir("rename");
    SampleFolder::new(2, 2).unwrap().write(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    h.get_by_label_contains("sample_mat0").click();
    settle(&mut h);
    let px = center_of_mesh0(&h);

    // Another material's label is refused (meshes find materials by label), and kept as a draft.
    h.get_by_label("Material label").focus();
    settle(&mut h);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Material label").type_text("sample_mat1");
    settle(&mut h);
    assert_eq!(
        material(&h).label,
        "sample_mat0",
        "a duplicate is not applied"
    );
    assert!(h
        .query_by_label("Not applied: another material has this label.")
        .is_some());

    // A new label: the material and its mesh follow, one undo step for the typing.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Material label").type_text("hero_body");
    h.key_press(egui::Key::Enter);
    settle(&mut h);
    let v = &h.state().0;
    assert_eq!(v.docs[0].scene.materials[0].label, "hero_body");
    assert_eq!(
        v.docs[0].scene.meshes[0].material.as_deref(),
        Some("hero_body")
    );
    assert_eq!(v.docs[0].meshes_of(0), vec![0]);
    assert_eq!(v.history.undo_len(), 1, "typing a label is one step");
    assert_eq!(center_of_mesh0(&h), px, "still drawn with its material");

    // Undo brings the label and the mesh back; redo renames again.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    settle(&mut h);
    assert_eq!(material(&h).label, "sample_mat0");
    assert_eq!(
        h.state().0.docs[0].scene.meshes[0].material.as_deref(),
        Some("sample_mat0")
    );
    h.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    settle(&mut h);
    assert_eq!(material(&h).label, "hero_body");

    // Save: numatb and numdlb both carry the new label; reopening draws the mesh the same.
    let modl_before = std::fs::read(dir.join("model.numdlb")).unwrap();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    let status = h.state().0.status.clone();
    assert!(status.contains("model.numdlb"), "{status}");
    assert!(!h.state().0.docs[0].is_modified());
    assert_eq!(
        std::fs::read(dir.join("model.numdlb.bak")).unwrap(),
        modl_before
    );
    let back = smush_viewer::load::load_model(&dir).unwrap();
    assert_eq!(back.materials[0].label, "hero_body");
    assert_eq!(back.materials[1].label, "sample_mat1");
    assert_eq!(back.meshes[0].material.as_deref(), Some("hero_body"));
    assert_eq!(back.meshes[1].material.as_deref(), Some("sample_mat1"));
    assert_eq!(
        back.materials[0].vectors,
        h.state().0.docs[0].scene.materials[0].vectors,
        "the parameters survive the rename"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn center_of_mesh0(h: &Harness<'_, State>) -> [u8; 4] {
    // Two quads side by side: mesh 0 is the left one.
    let img = h.state().1.read_output().expect("viewport");
    img.get_pixel(img.width() / 2 - img.width() / 8, img.height() / 2)
        .0
}

#[test]
fn a_gltf_label_is_read_only_with_the_reason() {
    let dir = temp_dir("label_gltf");
    let path = dir.join("plain.glb");
    crate::gltf_import::write_glb(&path, crate::gltf_import::OPAQUE_MATERIAL);
    let p = path.clone();
    let mut h = harness(move |r| Viewer::new(r, &[p]));
    open(&mut h);
    h.get_by_label("plain  (1 mesh)").click();
    settle(&mut h);
    assert!(h.query_by_label("Material label").is_none());
    assert!(h.query_by_label("plain").is_some(), "the label is shown");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_file_menu_opens_and_screenshots_through_its_dialogs() {
    let dir = temp_dir("menu_dialogs");
    let glb = dir.join("menu.glb");
    crate::gltf_import::write_glb(&glb, crate::gltf_import::OPAQUE_MATERIAL);
    let folder = dir.join("folder");
    SampleFolder::new(1, 1).unwrap().write(&folder).unwrap();
    let shot = dir.join("shot.png");
    let answers = Answers {
        files: Some(vec![glb.clone()]),
        folder: Some(folder.clone()),
        save: Some(shot.clone()),
        ..Answers::default()
    };
    let mut h = harness(|r| Viewer::with_scene(r, Scene::default()));
    h.state_mut().0.dialogs = Box::new(answers.clone());
    let menu = |h: &mut Harness<'_, State>, item: &str| {
        h.get_by_label("File").click();
        settle(h);
        h.get_by_label(item).click();
        settle(h);
    };

    menu(&mut h, "Open file…");
    step_until(&mut h, "the glb opens", |v| {
        !v.is_loading() && v.docs.iter().any(|d| d.path.as_ref() == Some(&glb))
    });
    menu(&mut h, "Open folder…");
    step_until(&mut h, "the folder opens", |v| {
        !v.is_loading() && v.docs.iter().any(|d| d.path.as_ref() == Some(&folder))
    });
    {
        let v = &mut h.state_mut().0;
        v.options.shot_width = 40;
        v.options.shot_height = 24;
    }
    menu(&mut h, "Screenshot of the viewport…");
    let img = image::open(&shot).expect("the screenshot").to_rgba8();
    assert_eq!(img.dimensions(), (40, 24));
    assert_eq!(answers.asked(), 3, "each item asked its dialog once");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn saving_the_demo_asks_where_once_and_a_cancel_writes_nothing() {
    let dir = temp_dir("demo_save");
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let cancel = Answers::default();
    h.state_mut().0.dialogs = Box::new(cancel.clone());
    edit_emission(&mut h, Vec4::new(0.5, 0.5, 0.5, 1.0));
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    assert_eq!(cancel.asked(), 1);
    assert!(
        h.state().0.status.contains("cancelled"),
        "{}",
        h.state().0.status
    );
    assert!(h.state().0.any_modified(), "nothing saved");
    assert!(!std::path::Path::new("demo.materials.json").exists());

    let target = dir.join("mine.json");
    let answers = Answers::saving_to(target.clone());
    h.state_mut().0.dialogs = Box::new(answers.clone());
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    assert!(!h.state().0.any_modified(), "{}", h.state().0.status);
    assert!(target.is_file());
    edit_emission(&mut h, Vec4::new(0.25, 0.5, 0.5, 1.0));
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    assert_eq!(answers.asked(), 1, "the second save goes to the same file");
    let data = smush_viewer::load::matl_json::read_json(&target).unwrap();
    let m = smush_viewer::load::matl_json::from_entry(&data.entries[0]);
    assert_eq!(
        m.vectors[smush_viewer::scene::params::cv::EMISSION_COLOR],
        Some(Vec4::new(0.25, 0.5, 0.5, 1.0))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn edit_emission(h: &mut Harness<'_, State>, value: Vec4) {
    let s = h.state_mut();
    let mut m = s.0.docs[0].scene.materials[0].clone();
    m.vectors[smush_viewer::scene::params::cv::EMISSION_COLOR] = Some(value);
    s.0.edit_material(&mut s.1, 0, m, "test");
    settle(h);
}
