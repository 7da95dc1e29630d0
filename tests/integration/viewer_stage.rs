//! A stage's render folder in the viewer: File → Open stage render… (and a dropped stage
//! folder) lights and grades the viewport as `render --stage-render` does, and its light stays
//! editable.
use crate::common::*;
use crate::folder_cli::{cube, solid_lut};
use crate::viewer_features::{center_pixel, click, harness_on, settle, Answers};
use egui_kittest::kittest::Queryable;
use glam::{Quat, Vec3};
use smush_viewer::app::Viewer;
use smush_viewer::load::lut;
use smush_viewer::load::sample_folder::{write_stage_render, SampleLight};

#[test]
fn a_stage_folder_lights_and_grades_the_viewport_and_its_light_stays_editable() {
    let dir = temp_dir("viewer_stage");
    let q = Quat::from_rotation_x(0.5) * Quat::from_rotation_y(-0.3);
    write_stage_render(
        &dir,
        SampleLight {
            rotation: q.to_array(),
            color: [6.0, 1.0, 1.0, 1.0],
            intensity: 1.5,
        },
        &cube([60, 60, 60, 255]),
        &solid_lut([0, 255, 0]),
    )
    .unwrap();
    assert!(smush_viewer::app::stage::is_stage_folder(&dir));
    let answers = Answers {
        folder: Some(dir.clone()),
        ..Answers::default()
    };
    let guard = renderer()
        .restoring(Shared::Lut)
        .restoring(Shared::StageCube);
    let mut h = harness_on(guard, move |r| {
        let mut v = Viewer::with_scene(r, crate::viewer_features::one_quad());
        v.dialogs = Box::new(answers);
        v
    });
    settle(&mut h);
    let plain = center_pixel(&h.state().1);
    click(&mut h, "File");
    click(&mut h, "Open stage render…");
    h.hover_at(egui::pos2(600.0, 300.0));
    settle(&mut h);

    let v = &h.state().0;
    assert_eq!(v.stage.as_deref(), Some(dir.as_path()), "{}", v.status);
    let light = &v.options.settings.light;
    assert_eq!(light.color, Vec3::new(6.0, 1.0, 1.0));
    assert_eq!(light.intensity, 1.5);
    assert!(
        (light.direction - q * Vec3::Z).length() < 1e-3,
        "LightChr's direction: {}",
        light.direction
    );
    // The stage's LUT grades the viewport: everything green.
    let p = center_pixel(&h.state().1);
    assert!(p[1] > 240 && p[0] < 10 && p[2] < 10, "{plain:?} → {p:?}");
    let line = smush_viewer::app::settings_panel::viewport_command(v);
    assert!(line.contains("--stage-render"), "{line}");
    assert!(line.contains("--light-color '6,1,1'"), "{line}");

    // The light colour is editable in the settings panel.
    h.get_by_label("light colour R").scroll_to_me();
    settle(&mut h);
    h.get_by_label("light colour R").focus();
    settle(&mut h);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.event(egui::Event::Text("0.5".into()));
    h.key_press(egui::Key::Enter);
    settle(&mut h);
    assert_eq!(h.state().0.options.settings.light.color.x, 0.5);
    assert_no_gpu_errors(&h.state().1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_dropped_stage_folder_opens_as_a_stage_not_a_model() {
    let dir = temp_dir("viewer_stage_drop");
    write_stage_render(
        &dir,
        SampleLight {
            rotation: [0.0, 0.0, 0.0, 1.0],
            color: [2.0, 3.0, 4.0, 1.0],
            intensity: 0.75,
        },
        &cube([60, 60, 60, 255]),
        &lut::identity(),
    )
    .unwrap();
    let guard = renderer()
        .restoring(Shared::Lut)
        .restoring(Shared::StageCube);
    let mut h = harness_on(guard, |r| {
        Viewer::with_scene(r, crate::viewer_features::one_quad())
    });
    settle(&mut h);
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(crate::viewer_features::Dropped(
            dir.clone(),
        )));
    settle(&mut h);
    let v = &h.state().0;
    assert_eq!(v.docs.len(), 1, "no model was opened from it");
    assert!(!v.is_loading());
    assert_eq!(v.stage.as_deref(), Some(dir.as_path()));
    assert_eq!(v.options.settings.light.color, Vec3::new(2.0, 3.0, 4.0));
    assert_eq!(v.options.settings.light.intensity, 0.75);
    assert!(v.status.starts_with("stage "), "{}", v.status);
    assert_no_gpu_errors(&h.state().1);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A viewer over [`lit_quad`] that opened, through File → Open stage render…, a stage folder
/// written to `dir` whose LightChr and LightStg0 are `light`.
fn open_stage_over_lit_quad(
    dir: &std::path::Path,
    light: SampleLight,
) -> egui_kittest::Harness<'static, crate::viewer_features::State> {
    write_stage_render(dir, light, &cube([60, 60, 60, 255]), &lut::identity()).unwrap();
    let answers = Answers {
        folder: Some(dir.to_path_buf()),
        ..Answers::default()
    };
    let guard = renderer()
        .restoring(Shared::Lut)
        .restoring(Shared::StageCube);
    let mut h = harness_on(guard, move |r| {
        let mut v = Viewer::with_scene(r, lit_quad());
        v.dialogs = Box::new(answers);
        v
    });
    settle(&mut h);
    click(&mut h, "File");
    click(&mut h, "Open stage render…");
    h.hover_at(egui::pos2(600.0, 300.0));
    settle(&mut h);
    h
}

/// A quad of grey PBR material (lit, unlike the viewer tests' glowing quad).
fn lit_quad() -> smush_viewer::scene::Scene {
    let mut scene = smush_viewer::scene::Scene::default();
    let m = smush_viewer::load::demo::pbr_material(
        &mut scene,
        "grey",
        smush_viewer::shader_db::known::PBR,
        smush_viewer::scene::RenderPass::Opaque,
        [120, 120, 120, 255],
        [0.0, 1.0, 1.0, 0.0],
    );
    add_quad(&mut scene, m, Vec3::ZERO, glam::Vec2::splat(4.0));
    scene
}

#[test]
fn stage_lights_are_editable_and_light_a_model_whose_light_set_is_the_stages() {
    let dir = temp_dir("viewer_stage_lights");
    let light = SampleLight {
        rotation: [0.0, 0.0, 0.0, 1.0],
        color: [4.0, 4.0, 4.0, 1.0],
        intensity: 1.0,
    };
    let mut h = open_stage_over_lit_quad(&dir, light);
    assert_eq!(h.state().0.options.settings.stage.lights.len(), 1);
    let lit = center_pixel(&h.state().1);

    // LightStg0's editors: its section opens to sliders named after it.
    h.get_by_label("LightStg0").scroll_to_me();
    settle(&mut h);
    click(&mut h, "LightStg0");
    let sliders = h.get_all_by_label("LightStg0 intensity").count();
    assert!(sliders > 0, "LightStg0's intensity slider");
    assert!(h.get_all_by_label("LightStg0 yaw°").count() > 0);
    // The quad is a fighter model: LightStg0 does not reach it.
    h.state_mut().0.options.settings.stage.lights[0].1.intensity = 0.0;
    h.state_mut().0.redraw = true;
    settle(&mut h);
    assert_eq!(
        center_pixel(&h.state().1),
        lit,
        "a fighter ignores LightStg0"
    );

    // Its light set made the stage's, the dark LightStg0 lights it.
    {
        let (v, r) = h.state_mut();
        smush_viewer::app::stage::set_light_set(
            &mut v.docs[0],
            r,
            smush_viewer::scene::LightSet::Stage(0),
        );
        v.redraw = true;
    }
    settle(&mut h);
    let dark = center_pixel(&h.state().1);
    assert!(
        u32::from(dark[0]) + 20 < u32::from(lit[0]),
        "LightStg0 at intensity 0: {lit:?} → {dark:?}"
    );
    let line = smush_viewer::app::settings_panel::viewport_command(&h.state().0);
    assert!(line.contains("--stage-light '0:0,0,0'"), "{line}");
    // LightStg0 as LightChr (same colour and direction): the fighter's picture again.
    h.state_mut().0.options.settings.stage.lights[0].1.intensity = 1.0;
    h.state_mut().0.redraw = true;
    settle(&mut h);
    assert_eq!(center_pixel(&h.state().1), lit);
    assert!(line.contains("--stage-light-color '0:4,4,4'"), "{line}");
    assert!(line.contains("--light-set stage0"), "{line}");
    assert_no_gpu_errors(&h.state().1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_stage_lights_values_outside_the_sliders_survive_opening_its_editor() {
    let dir = temp_dir("viewer_stage_strong");
    // A strong light (strength 40) from straight above (pitch past the slider's 89°).
    let light = SampleLight {
        rotation: Quat::from_rotation_x(-std::f32::consts::FRAC_PI_2).to_array(),
        color: [80.0, 80.0, 80.0, 1.0],
        intensity: 40.0,
    };
    let mut h = open_stage_over_lit_quad(&dir, light);
    let loaded = h.state().0.options.settings.stage.lights[0].1;
    assert_eq!(loaded.intensity, 40.0);
    h.get_by_label("LightStg0").scroll_to_me();
    settle(&mut h);
    click(&mut h, "LightStg0");
    settle(&mut h);
    assert!(h.get_all_by_label("LightStg0 intensity").count() > 0);
    let shown = h.state().0.options.settings.stage.lights[0].1;
    assert_eq!(shown, loaded, "opening the editor changed nothing");
    // LightChr (the same light) keeps its strength and its pitch of 90° too.
    let chr = h.state().0.options.settings.light;
    assert_eq!(chr.intensity, 40.0);
    assert!(
        (chr.direction - loaded.direction).length() < 1e-5,
        "{chr:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
