//! The viewer driven like a user (egui_kittest) on the shared lavapipe renderer, and the real
//! binary under Xvfb.
use crate::common::*;
use crate::viewer_features::center_pixel;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::app::{NoHost, Viewer};
use smush_viewer::gpu::counters;
use smush_viewer::scene::params::cv;
use smush_viewer::scene::{Background, RenderPass, Scene};

/// One emission-only quad filling the view: its colour is Texture5 × CustomVector3 exactly.
fn glow_scene() -> Scene {
    let mut scene = Scene::default();
    let mut m = unlit_material(&mut scene, "glow", RenderPass::Opaque, [200, 200, 200], 255);
    m.vectors[cv::EMISSION_COLOR] = Some(Vec4::new(0.25, 0.25, 0.25, 1.0));
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(4.0));
    scene
}

type State = (Viewer, SharedRenderer);

fn cv3(h: &Harness<'_, State>) -> Vec4 {
    h.state().0.docs[0].scene.materials[0].vector(cv::EMISSION_COLOR)
}

fn gpu_counts(h: &Harness<'_, State>) -> (usize, counters::Counts) {
    (h.state().1.pipeline_count(), counters::counts())
}

#[test]
fn panel_edits_are_live_cheap_and_undoable() {
    std::env::set_var("SMUSH_VIEWER_NO_STATE", "1");
    let mut guard = renderer();
    let mut viewer = Viewer::with_scene(&mut guard, glow_scene());
    viewer.options.settings.bloom = false;
    viewer.options.settings.background = Background::Transparent;
    let mut h = Harness::builder()
        .with_size([1100.0, 800.0])
        .build_ui_state(
            |ui, s: &mut State| s.0.ui(ui, &mut s.1, &mut NoHost),
            (viewer, guard),
        );
    h.run();
    let before_px = center_pixel(&h.state().1);
    assert!(h.state().0.frames_rendered >= 1);

    h.get_by_label_contains("glow").click();
    h.run();
    let (dragged, dragged_px) = drag_cv3_x(&mut h, before_px);
    let b4 = type_float_and_toggle_boolean(&mut h);
    undo_all_then_redo_the_drag(&mut h, b4, before_px);
    assert_eq!(cv3(&h), dragged, "redo");
    assert_eq!(
        center_pixel(&h.state().1),
        dragged_px,
        "redo restores the pixels"
    );
    assert_no_gpu_errors(&h.state().1);
}

/// Drags CustomVector3.x to the right: one coalesced undo step, value up, red up, no new GPU
/// objects. Returns the value and the centre pixel after the drag.
fn drag_cv3_x(h: &mut Harness<'_, State>, before_px: [u8; 4]) -> (Vec4, [u8; 4]) {
    let base = gpu_counts(h);
    let start = h.get_by_label("CustomVector3.x").rect().center();
    h.drag_at(start);
    h.step();
    for dx in [10.0, 20.0, 30.0, 40.0] {
        h.hover_at(start + egui::vec2(dx, 0.0));
        h.step();
    }
    h.drop_at(start + egui::vec2(40.0, 0.0));
    h.run();
    let v = cv3(h);
    assert!(v.x > 0.45, "CustomVector3.x after the drag: {v}");
    assert_eq!((v.y, v.z), (0.25, 0.25), "only X was dragged");
    assert_eq!(h.state().0.history.undo_len(), 1, "a drag is one undo step");
    assert_eq!(
        gpu_counts(h),
        base,
        "a CustomVector drag created a pipeline, bind group or buffer"
    );
    let dragged_px = center_pixel(&h.state().1);
    // 200/255 sRGB texel × CV3: red grows with X, green and blue stay.
    assert!(
        dragged_px[0] > before_px[0] + 20,
        "{before_px:?} → {dragged_px:?}"
    );
    assert!(
        dragged_px[1].abs_diff(before_px[1]) <= 1,
        "{before_px:?} → {dragged_px:?}"
    );
    (v, dragged_px)
}

/// Types CustomFloat8 = 0.75 and toggles CustomBoolean4; returns CustomBoolean4 before.
fn type_float_and_toggle_boolean(h: &mut Harness<'_, State>) -> Option<bool> {
    let base = gpu_counts(h);
    let f = h.get_by_label("CustomFloat8");
    f.focus();
    h.run();
    h.get_by_label("CustomFloat8").type_text("0.75");
    h.key_press(egui::Key::Enter);
    h.run();
    let m = h.state().0.docs[0].scene.materials[0].clone();
    assert_eq!(m.floats[8], Some(0.75), "typed CustomFloat8");
    let b4 = m.booleans[4];
    h.get_by_label("CustomBoolean4").scroll_to_me();
    h.run();
    h.get_by_label("CustomBoolean4").click();
    h.run();
    assert_eq!(
        h.state().0.docs[0].scene.materials[0].booleans[4],
        b4.map(|b| !b)
    );
    assert!(h.state().0.docs[0].is_modified());
    assert_eq!(gpu_counts(h), base, "float/bool edits created GPU objects");
    b4
}

/// Undoes three times (boolean, float, vector) back to the saved state and pixels, then redoes
/// the vector; neither creates GPU objects.
fn undo_all_then_redo_the_drag(h: &mut Harness<'_, State>, b4: Option<bool>, before_px: [u8; 4]) {
    let base = gpu_counts(h);
    for _ in 0..3 {
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
        h.run();
    }
    let m = h.state().0.docs[0].scene.materials[0].clone();
    assert_eq!(m.booleans[4], b4);
    assert_ne!(m.floats[8], Some(0.75));
    assert_eq!(cv3(h), Vec4::new(0.25, 0.25, 0.25, 1.0));
    assert!(
        !h.state().0.docs[0].is_modified(),
        "undo back to the saved state"
    );
    assert_eq!(gpu_counts(h), base, "undo created GPU objects");
    let undone_px = center_pixel(&h.state().1);
    assert_eq!(undone_px, before_px, "undo restores the pixels");
    let base = gpu_counts(h);
    h.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    h.run();
    assert_eq!(gpu_counts(h), base);
}

#[test]
fn a_texture_edit_rebinds_one_material_and_a_blend_edit_creates_no_buffers() {
    let mut r = renderer();
    let mut scene = glow_scene();
    let mut other = unlit_material(&mut scene, "other", RenderPass::Opaque, [10, 200, 10], 255);
    other.label = "other".into();
    add_quad(
        &mut scene,
        other,
        Vec3::new(0.0, 0.0, -1.0),
        Vec2::splat(0.5),
    );
    let mut gpu = r.upload_scene(&scene);
    let old = scene.materials[0].clone();
    let mut new = old.clone();
    new.textures[smush_viewer::scene::params::TextureSlot::Emi.index()] =
        Some("/common/shader/sfxpbs/default_black".into());
    let before = counters::counts();
    let cost = r.apply_material_edit(&mut gpu, 0, &old, &new);
    let after = counters::counts();
    assert!(cost.rebound && !cost.pipeline_changed);
    assert_eq!(
        after.bind_groups,
        before.bind_groups + 1,
        "one bind group, this material's"
    );
    assert_eq!(
        after.buffers, before.buffers,
        "no buffer for a texture edit"
    );
    let s = settings(32, 32);
    let cam = front_ortho(1.0);
    let px = r.render(&gpu, &cam, &s).unwrap().get_pixel(16, 16).0;
    assert!(px[0] < 3 && px[1] < 3, "emission now black: {px:?}");
    let mut blended = new.clone();
    blended.blend_state = Some(smush_viewer::scene::material::blend_presets::additive());
    let before = counters::counts();
    let cost = r.apply_material_edit(&mut gpu, 0, &new, &blended);
    assert!(cost.pipeline_changed && !cost.rebound);
    assert_eq!(counters::counts(), before);
    r.render_frame(&gpu, &cam, &s).unwrap();
    assert_no_gpu_errors(&r);
}

/// Runs the real binary in a virtual X server at 1280×800 and checks the window screenshot
/// shows the panel (text on the left), a non-empty viewport (many colours in the middle), and
/// that the viewport (its #333333 background along a row above the model) spans ≥ 65 % of the
/// width.
#[test]
fn the_real_window_screenshots_panel_and_viewport_under_xvfb() {
    let ci = std::env::var_os("CI").is_some();
    let xvfb = std::process::Command::new("xvfb-run")
        .arg("--help")
        .output();
    if xvfb.is_err() {
        assert!(
            !ci,
            "CI is set but xvfb-run is missing: scripts/ensure-vulkan.sh installs xvfb"
        );
        eprintln!(
            "SKIPPED: xvfb-run not found, so no X server can be started (apt-get install xvfb)"
        );
        return;
    }
    let dir = temp_dir("xvfb");
    let out = dir.join("window.png");
    let o = std::process::Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1360x900x24"])
        .arg(env!("CARGO_BIN_EXE_smush-viewer"))
        .args([
            "view",
            "--after-frames",
            "3",
            "--width",
            "1280",
            "--height",
            "800",
            "--screenshot",
        ])
        .arg(&out)
        .env("SMUSH_VIEWER_NO_STATE", "1")
        .env("XDG_CONFIG_HOME", &dir)
        .output()
        .expect("run xvfb-run");
    let stderr = String::from_utf8_lossy(&o.stderr);
    if !o.status.success() && !ci && stderr.contains("xvfb-run: error") {
        eprintln!("SKIPPED: Xvfb could not start: {stderr}");
        return;
    }
    assert!(o.status.success(), "view --screenshot failed: {stderr}");
    let img = image::open(&out).expect("screenshot PNG").to_rgba8();
    assert_eq!((img.width(), img.height()), (1280, 800), "the whole window");
    // The material panel (left): light text on a dark panel.
    let text = (0..300)
        .flat_map(|x| (40..240).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let p = img.get_pixel(x, y).0;
            p[0] as u32 + p[1] as u32 + p[2] as u32 > 450
        })
        .count();
    assert!(text > 200, "no panel text found ({text} light pixels)");
    // The viewport (centre): the demo spheres, saturated warm pixels on a grey background.
    let (cx, cy) = (img.width() / 2, img.height() / 2);
    let warm = (cx - 60..cx + 60)
        .flat_map(|x| (cy - 150..cy + 150).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let p = img.get_pixel(x, y).0;
            p[0] as i32 - p[2] as i32 > 40
        })
        .count();
    assert!(warm > 1500, "viewport looks empty ({warm} sphere pixels)");
    let bg = img.get_pixel(cx, 45).0;
    assert!(
        (bg[0] as i32 - 51).abs() <= 3,
        "viewport background should be #333333, got {bg:?}"
    );
    let is_bg = |x: u32| {
        let p = img.get_pixel(x, 45).0;
        (0..3).all(|c| (p[c] as i32 - 51).abs() <= 3)
    };
    let left = (0..img.width()).find(|&x| is_bg(x)).unwrap();
    let right = (0..img.width()).rev().find(|&x| is_bg(x)).unwrap();
    let share = (right + 1 - left) as f32 / img.width() as f32;
    assert!(
        share >= 0.65,
        "the viewport spans x {left}..={right}: {:.0} % of the window",
        share * 100.0
    );
}

#[test]
fn view_shader_dir_reloads_broken_then_fixed_shaders() {
    use smush_viewer::app::shader_reload::ShaderReload;
    let dir = crate::common::temp_dir("view_shader_dir");
    let model = dir.join("model.wgsl");
    let builtin = smush_viewer::shader_interface::registry::builtin_files()
        .into_iter()
        .find(|f| f.name == "model.wgsl")
        .expect("model.wgsl is built in")
        .source;
    let builtin = builtin.as_str();
    std::fs::write(&model, builtin).expect("write");
    // The folder's shaders replace the built-in ones: the guard puts them back.
    let mut r = crate::common::renderer().restoring(crate::common::Shared::Shaders);
    let mut reload = ShaderReload::new(&dir, &mut r).expect("watch");
    assert!(reload.error.is_none(), "{:?}", reload.error);
    // Polls until a reload happened (switched, or failed with an error); returns whether the
    // pipelines switched.
    let wait = |reload: &mut ShaderReload, r: &mut smush_viewer::render::Renderer| {
        reload.error = None;
        let mut changed = false;
        crate::common::wait_until(std::time::Duration::from_secs(10), || {
            changed = reload.poll(r);
            changed || reload.error.is_some()
        });
        changed
    };
    std::fs::write(&model, builtin.replace("fn fs_main(", "fn fs_main(broken")).expect("write");
    assert!(
        !wait(&mut reload, &mut r),
        "a broken shader must not switch pipelines"
    );
    let e = reload.error.clone().expect("the error is shown");
    assert!(e.contains("model.wgsl"), "{e}");
    std::fs::write(&model, builtin).expect("write");
    assert!(wait(&mut reload, &mut r), "the fixed shader is picked up");
    assert!(reload.error.is_none());
    crate::common::assert_no_gpu_errors(&r);
}
