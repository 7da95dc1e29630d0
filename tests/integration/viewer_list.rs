//! The material list's structure through the panel: new from a preset, duplicate, move, sort,
//! delete with the meshes moved, undo of each, and saving the list into `model.numatb` and the
//! mesh assignment into `model.numdlb`. Presets: whole ones switch the shader; import and
//! export in SSBH Editor's format.
use crate::common::*;
use crate::viewer_features::{click, harness, open, pick, settle, Answers};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use smush_viewer::app::Viewer;
use smush_viewer::load::sample_folder::SampleFolder;

type H = Harness<'static, crate::viewer_features::State>;

fn labels(h: &H) -> Vec<String> {
    let d = &h.state().0.docs[0];
    d.scene.materials.iter().map(|m| m.label.clone()).collect()
}

fn mesh_labels(h: &H) -> Vec<String> {
    let d = &h.state().0.docs[0];
    d.scene
        .meshes
        .iter()
        .map(|m| m.material.clone().unwrap_or_default())
        .collect()
}

/// The viewport pixels at the centres of the two side-by-side quads.
fn quad_pixels(h: &H) -> [[u8; 4]; 2] {
    let img = h.state().1.read_output().expect("viewport");
    let (w, y) = (img.width(), img.height() / 2);
    [
        img.get_pixel(w / 2 - w / 8, y).0,
        img.get_pixel(w / 2 + w / 8, y).0,
    ]
}

fn select(h: &mut H, label: &str) {
    h.get_by_label_contains(&format!("{label}  (")).click();
    settle(h);
}

#[test]
fn the_material_list_changes_undo_and_save_with_the_mesh_assignment() {
    let dir = temp_dir("list_ops");
    SampleFolder::new(2, 2).unwrap().write(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    settle(&mut h);
    let before = quad_pixels(&h);
    assert_ne!(before[0], before[1], "two materials, two colours");

    // Duplicate: a copy after the original, used by no mesh; the picture is the same.
    select(&mut h, "sample_mat0");
    click(&mut h, "Duplicate");
    assert_eq!(
        labels(&h),
        ["sample_mat0", "sample_mat0_copy", "sample_mat1"]
    );
    assert_eq!(h.state().0.panel.selected, Some(1), "the copy is selected");
    assert_eq!(h.state().0.docs[0].gpu.materials.len(), 3);
    assert_eq!(quad_pixels(&h), before);
    assert!(h.state().0.docs[0].material_modified(1));
    assert!(
        !h.state().0.docs[0].material_modified(0),
        "the original is as saved"
    );

    // Down: the copy goes below sample_mat1; the meshes keep their materials.
    click(&mut h, "Down");
    assert_eq!(
        labels(&h),
        ["sample_mat0", "sample_mat1", "sample_mat0_copy"]
    );
    assert_eq!(quad_pixels(&h), before);

    // Delete sample_mat0: refused until its mesh has somewhere to go, then the mesh is drawn
    // with sample_mat1.
    select(&mut h, "sample_mat0");
    click(&mut h, "Delete");
    assert_eq!(
        labels(&h).len(),
        3,
        "a used material is not deleted without a target"
    );
    pick(&mut h, "Move its meshes to", "sample_mat1");
    click(&mut h, "Delete");
    assert_eq!(labels(&h), ["sample_mat1", "sample_mat0_copy"]);
    assert_eq!(mesh_labels(&h), ["sample_mat1", "sample_mat1"]);
    let after = quad_pixels(&h);
    assert_eq!(after[0], before[1], "mesh 0 now has sample_mat1's colour");
    assert_eq!(after[1], before[1]);

    // Undo brings the material and its mesh back; redo deletes again.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    settle(&mut h);
    assert_eq!(
        labels(&h),
        ["sample_mat0", "sample_mat1", "sample_mat0_copy"]
    );
    assert_eq!(mesh_labels(&h), ["sample_mat0", "sample_mat1"]);
    assert_eq!(quad_pixels(&h), before);
    h.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    settle(&mut h);
    assert_eq!(labels(&h), ["sample_mat1", "sample_mat0_copy"]);

    // New from a whole preset, after the selected material; Sort orders by label.
    pick(&mut h, "New material preset", "Skin (fake SSS)");
    click(&mut h, "New");
    assert!(
        labels(&h).contains(&"skin__fake_sss".to_string()),
        "{:?}",
        labels(&h)
    );
    let skin = h.state().0.docs[0]
        .scene
        .material("skin__fake_sss")
        .cloned()
        .unwrap();
    assert_eq!(skin.shader.to_label(), "SFX_PBS_010000000800826b_opaque");
    click(&mut h, "Sort");
    assert_eq!(
        labels(&h),
        ["sample_mat0_copy", "sample_mat1", "skin__fake_sss"]
    );
    assert_no_gpu_errors(&h.state().1);

    // Save: the list in its order into model.numatb, the moved mesh into model.numdlb.
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    let status = h.state().0.status.clone();
    assert!(status.contains("model.numdlb"), "{status}");
    assert!(!h.state().0.docs[0].is_modified(), "{status}");
    let back = smush_viewer::load::load_model(&dir).unwrap();
    let back_labels: Vec<&str> = back.materials.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(
        back_labels,
        ["sample_mat0_copy", "sample_mat1", "skin__fake_sss"]
    );
    assert_eq!(back.meshes[0].material.as_deref(), Some("sample_mat1"));
    assert_eq!(back.meshes[1].material.as_deref(), Some("sample_mat1"));
    assert_eq!(
        back.materials[0].vectors,
        smush_viewer::load::matl_json::from_entry(
            &SampleFolder::new(2, 2).unwrap().matl.entries[0]
        )
        .vectors,
        "the duplicate carries the original's values"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_list_cannot_change_where_the_mesh_assignment_cannot_be_saved() {
    let mut h = harness(|r| Viewer::with_scene(r, crate::viewer_features::one_quad()));
    settle(&mut h);
    h.state_mut().0.panel.selected = Some(0);
    settle(&mut h);
    let n = labels(&h).len();
    click(&mut h, "Duplicate");
    assert_eq!(
        labels(&h).len(),
        n,
        "the demo has no model.numdlb to save a list into"
    );
}

#[test]
fn presets_import_and_export_in_ssbh_editors_format() {
    let dir = temp_dir("presets_io");
    let file = dir.join("theirs.json");
    // An SSBH Editor presets file: an ssbh_data_json material file of two entries.
    let theirs = [
        smush_viewer::scene::Material::new(
            "Their glass",
            smush_viewer::scene::ShaderLabel::parse("SFX_PBS_0100000008018279_sort"),
        )
        .with_float(19, 1.2),
        smush_viewer::scene::Material::new(
            "Their skin",
            smush_viewer::scene::ShaderLabel::parse("SFX_PBS_010000000800826b_opaque"),
        )
        .with_float(8, 0.7),
    ];
    smush_viewer::load::matl_json::write_json(
        &file,
        &smush_viewer::load::matl_json::to_matl(&theirs, None),
    )
    .unwrap();
    let exported = dir.join("exported.json");
    let user = dir.join("config/presets.json");
    let answers = Answers {
        file: Some(file.clone()),
        save: Some(exported.clone()),
        ..Answers::default()
    };
    let mut h = harness(move |r| {
        let mut v = Viewer::with_scene(r, crate::viewer_features::one_quad());
        v.dialogs = Box::new(answers);
        v.panel.presets_path = Some(user);
        v.panel.selected = Some(0);
        v
    });
    settle(&mut h);
    click(&mut h, "Presets");
    click(&mut h, "Import presets");
    let names: Vec<String> = h
        .state()
        .0
        .panel
        .user_presets
        .clone()
        .unwrap_or_default()
        .iter()
        .map(|p| p.name.clone())
        .collect();
    assert_eq!(names, ["Their glass", "Their skin"]);
    assert!(
        dir.join("config/presets.json").is_file(),
        "imported presets are kept"
    );

    // Applying one switches the shader (one undo step) and keeps the label.
    click(&mut h, "Their glass");
    let m = h.state().0.docs[0].scene.materials[0].clone();
    assert_eq!(m.shader.to_label(), "SFX_PBS_0100000008018279_sort");
    assert_eq!(m.floats[19], Some(1.2));
    assert_eq!(h.state().0.history.undo_len(), 1);

    // Delete one, export the rest: SSBH Editor's format back.
    h.get_all_by_label("x").next().unwrap().click();
    settle(&mut h);
    click(&mut h, "Export presets");
    let data = smush_viewer::load::matl_json::read_json(&exported).unwrap();
    let labels: Vec<&str> = data
        .entries
        .iter()
        .map(|e| e.material_label.as_str())
        .collect();
    assert_eq!(labels, ["Their skin"]);
    assert_eq!(
        data.entries[0].shader_label,
        "SFX_PBS_010000000800826b_opaque"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_shader_finder_searches_and_applies_and_the_info_marks_missing_attributes() {
    let mut h = harness(|r| Viewer::with_scene(r, crate::viewer_features::one_quad()));
    h.get_by_label_contains("glow").click();
    settle(&mut h);
    click(&mut h, "Shader info");
    assert!(h.query_by_label("map1: present").is_some());

    // A program by name: it needs colorSet5, which the quad lacks; the info says so.
    click(&mut h, "Shader Finder");
    h.get_by_label("Shader search").focus();
    h.get_by_label("Shader search")
        .type_text("0000000000000084");
    settle(&mut h);
    assert!(h.query_by_label("1 programs").is_some());
    h.get_by_label_contains("SFX_PBS_0000000000000084  (")
        .click();
    settle(&mut h);
    let m = h.state().0.docs[0].scene.materials[0].clone();
    assert_eq!(m.shader.program, "SFX_PBS_0000000000000084");
    assert_eq!(m.label, "glow");
    let p = smush_viewer::shader_db::ShaderDatabase::get()
        .program(&m.shader.program)
        .unwrap();
    for i in 0..m.vectors.len() {
        assert_eq!(p.reads_vector(i), m.vectors[i].is_some(), "CustomVector{i}");
    }
    assert_eq!(h.state().0.history.undo_len(), 1, "one undo step");
    assert!(h.query_by_label_contains("colorSet5: missing in").is_some());
    assert_no_gpu_errors(&h.state().1);

    // Parameter words and the mesh filter: every program listed reads them and needs only
    // what the quad has.
    h.get_by_label("Shader search").focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_label("Shader search")
        .type_text("CustomVector30 CustomVector11");
    settle(&mut h);
    let count = |h: &H| -> usize {
        // A label's text is its accesskit value.
        let n = h.get_by(|n| {
            n.role() == egui::accesskit::Role::Label
                && n.value().is_some_and(|l| l.ends_with(" programs"))
        });
        let text = n.accesskit_node().value().unwrap_or_default();
        text.split(' ').next().unwrap().parse().unwrap()
    };
    let all = count(&h);
    let mut q = smush_viewer::shader_db::query::Query::default();
    q.set_text("CustomVector30 CustomVector11");
    assert_eq!(all, q.run().len());
    assert!(all > 1 && all < smush_viewer::shader_db::ShaderDatabase::get().len());
    click(&mut h, "Only programs the meshes have the attributes for");
    let fitting = count(&h);
    assert!(fitting < all && fitting > 0, "{fitting} of {all}");
}

#[test]
fn compare_shows_the_saved_materials_and_an_edit_returns_to_the_edited_ones() {
    use smush_viewer::gpu::counters;
    use smush_viewer::scene::params::cv;
    let mut h = harness(|r| Viewer::with_scene(r, crate::viewer_features::one_quad()));
    settle(&mut h);
    let center = |h: &H| crate::viewer_features::center_pixel(&h.state().1);
    let saved = center(&h);
    assert!(
        h.get_by_label("Compare: edited (A)")
            .accesskit_node()
            .is_disabled(),
        "nothing to compare before an edit"
    );
    let edit = |h: &mut H, value: glam::Vec4| {
        let s = h.state_mut();
        let mut m = s.0.docs[0].scene.materials[0].clone();
        m.vectors[cv::EMISSION_COLOR] = Some(value);
        s.0.edit_material(&mut s.1, 0, m, "test");
        settle(h);
    };
    edit(&mut h, glam::Vec4::new(0.1, 0.1, 0.1, 1.0));
    let edited = center(&h);
    assert_ne!(edited, saved);

    // B: the saved look, through queue writes only; the scene keeps the edit.
    let before = (h.state().1.pipeline_count(), counters::counts());
    click(&mut h, "Compare: edited (A)");
    assert_eq!(
        (h.state().1.pipeline_count(), counters::counts()),
        before,
        "no pipeline, bind group or buffer for a compare"
    );
    assert_eq!(center(&h), saved);
    assert_eq!(
        h.state().0.docs[0].scene.materials[0].vectors[cv::EMISSION_COLOR],
        Some(glam::Vec4::new(0.1, 0.1, 0.1, 1.0))
    );
    assert!(h.state().0.docs[0].is_modified());
    // A again.
    click(&mut h, "Compare: saved (B)");
    assert_eq!(center(&h), edited);

    // An edit while B is shown returns to A with the edit on it.
    click(&mut h, "Compare: edited (A)");
    assert_eq!(center(&h), saved);
    edit(&mut h, glam::Vec4::new(0.4, 0.4, 0.4, 1.0));
    assert!(h.state().0.docs[0].comparing.is_none());
    assert!(h.query_by_label("Compare: edited (A)").is_some());
    let brighter = center(&h);
    assert!(brighter[0] > edited[0], "{brighter:?} vs {edited:?}");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn texture_pickers_list_the_slots_dimension_with_thumbnails() {
    use smush_viewer::scene::TextureData;
    let mut scene = crate::viewer_features::one_quad();
    scene.add_texture(
        "my_2d",
        TextureData::from_rgba8(8, 8, [200, 30, 30, 255].repeat(64), true),
    );
    scene.add_texture("my_cube", crate::folder_cli::cube([40, 40, 200, 255]));
    let mut h = harness(|r| Viewer::with_scene(r, scene));
    h.get_by_label_contains("glow").click();
    settle(&mut h);
    click(&mut h, "Textures and samplers");
    assert!(
        h.state().0.panel.thumbnails.len() >= 2,
        "a picture for each texture of the model"
    );
    // Texture0 (Col) is 2D: the cube is not offered.
    click(&mut h, "Texture0");
    assert!(h.query_by_label("my_2d").is_some());
    assert!(h.query_by_label("my_cube").is_none());
    h.key_press(egui::Key::Escape);
    settle(&mut h);
    // Texture7 (the specular cube) takes cube maps only.
    click(&mut h, "Texture7");
    assert!(h.query_by_label("my_cube").is_some());
    assert!(h.query_by_label("my_2d").is_none());
    h.get_by_label("my_cube").click();
    settle(&mut h);
    assert_eq!(
        h.state().0.docs[0].scene.materials[0].textures[7].as_deref(),
        Some("my_cube")
    );
    assert_no_gpu_errors(&h.state().1);
}

/// The viewport's width in the last frame (the renderer's output is the viewport's size).
fn viewport_width(h: &H) -> u32 {
    h.state()
        .1
        .read_output()
        .expect("read the viewport")
        .width()
}

/// At 1280×800 the viewport gets ≥ 65 % of the width; selecting a material and opening its
/// textures (wide rows) does not move the panels; the View menu closes and reopens each panel.
#[test]
fn the_viewport_keeps_two_thirds_of_the_window_and_the_panels_stay_put() {
    let dir = temp_dir("layout");
    SampleFolder::new(4, 3).unwrap().write(&dir).unwrap();
    let d = dir.clone();
    let mut h = crate::viewer_features::harness_sized(renderer(), [1280.0, 800.0], move |r| {
        Viewer::new(r, &[d])
    });
    open(&mut h);
    settle(&mut h);
    let away = egui::pos2(640.0, 300.0);
    let w0 = viewport_width(&h);
    assert!(
        w0 as f32 >= 0.65 * 1280.0,
        "viewport {w0} px of 1280 ({:.0} %)",
        w0 as f32 / 12.8
    );
    select(&mut h, "sample_mat1");
    click(&mut h, "Textures and samplers");
    click(&mut h, "Presets");
    h.hover_at(away);
    settle(&mut h);
    assert_eq!(h.state().0.panel.selected, Some(1));
    assert_eq!(viewport_width(&h), w0, "the editor moved the panels");
    click(&mut h, "View");
    click(&mut h, "Material panel");
    h.hover_at(away);
    settle(&mut h);
    assert!(!h.state().0.show_materials);
    let wide = viewport_width(&h);
    assert!(
        wide >= w0 + 200,
        "the closed panel gave its width: {w0} → {wide}"
    );
    click(&mut h, "View");
    click(&mut h, "Material panel");
    click(&mut h, "View");
    click(&mut h, "Render settings panel");
    h.hover_at(away);
    settle(&mut h);
    assert!(h.state().0.show_materials && !h.state().0.show_settings);
    assert!(
        viewport_width(&h) >= w0 + 150,
        "the settings panel gave its width"
    );
    click(&mut h, "View");
    click(&mut h, "Render settings panel");
    h.hover_at(away);
    settle(&mut h);
    assert_eq!(viewport_width(&h), w0, "both reopened at their widths");
    let _ = std::fs::remove_dir_all(&dir);
}
