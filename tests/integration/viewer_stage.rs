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
