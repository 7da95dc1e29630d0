//! The render settings panel, the material presets and the viewport camera, driven through
//! egui_kittest like a user: each test checks the values the widgets set and, where the
//! renderer shows them, the viewport pixels.
use crate::common::*;
use crate::viewer_features::{
    click, harness, harness_on, one_quad, pick, settle, step_until, Answers, State,
};
use egui::accesskit::Role;
use egui::{pos2, vec2, Modifiers, PointerButton, Pos2};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::app::presets::{self, Preset};
use smush_viewer::app::Viewer;
use smush_viewer::load::demo::pbr_material;
use smush_viewer::scene::params::cv;
use smush_viewer::scene::{Background, DebugMode, Material, RenderPass, Scene, Transition};
use smush_viewer::shader_db::known;
use std::path::Path;

/// A point inside the viewport (between the 380-point material panel and the settings panel),
/// away from every panel and so from the material list's hover tint.
const VIEWPORT: Pos2 = pos2(560.0, 360.0);

type Rgba = [u8; 4];

fn frame(h: &Harness<'_, State>) -> image::RgbaImage {
    h.state().1.read_output().expect("read the viewport")
}

fn center(img: &image::RgbaImage) -> Rgba {
    img.get_pixel(img.width() / 2, img.height() / 2).0
}

/// The top middle of the viewport: background in every scene here (the framing leaves room).
fn top(img: &image::RgbaImage) -> Rgba {
    img.get_pixel(img.width() / 2, 1).0
}

fn brightness(p: Rgba) -> u32 {
    p[..3].iter().map(|&c| u32::from(c)).sum()
}

fn changed_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels().zip(b.pixels()).filter(|(x, y)| x != y).count()
}

/// Fails with the count and the first of the differing pixels (not a dump of both images).
#[track_caller]
fn assert_same(a: &image::RgbaImage, b: &image::RgbaImage, what: &str) {
    assert_eq!(a.dimensions(), b.dimensions(), "{what}: sizes");
    let diff = a
        .enumerate_pixels()
        .zip(b.pixels())
        .find(|((_, _, p), q)| p != q);
    if let Some(((x, y, p), q)) = diff {
        panic!(
            "{what}: {} pixels differ, first at ({x}, {y}): {:?} vs {:?}",
            changed_pixels(a, b),
            p.0,
            q.0
        );
    }
}

fn click_checkbox(h: &mut Harness<'_, State>, label: &str) {
    h.get_by_role_and_label(Role::CheckBox, label).click();
    settle(h);
}

fn checked(h: &Harness<'_, State>, label: &str) -> bool {
    h.get_by_role_and_label(Role::CheckBox, label)
        .accesskit_node()
        .toggled()
        .is_some_and(|t| t == egui::accesskit::Toggled::True)
}

/// Presses and releases the primary button at `pos`, one frame each, as a mouse does.
fn press_at(h: &mut Harness<'_, State>, pos: Pos2) {
    h.hover_at(pos);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    settle(h);
}

/// Clicks the start or the end of a slider's rail: its minimum or maximum.
fn slider_to_end(h: &mut Harness<'_, State>, label: &str, max: bool) {
    // Into view first: the settings panel scrolls.
    h.get_by_role_and_label(Role::Slider, label).scroll_to_me();
    settle(h);
    let r = h.get_by_role_and_label(Role::Slider, label).rect();
    let x = if max { r.right() - 1.0 } else { r.left() + 1.0 };
    press_at(h, pos2(x, r.center().y));
}

/// Types a value into the number field beside a slider (or any drag value) and presses Enter.
fn type_number(h: &mut Harness<'_, State>, label: &str, text: &str) {
    h.get_by_role_and_label(Role::SpinButton, label).focus();
    settle(h);
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::A);
    h.event(egui::Event::Text(text.into()));
    h.key_press(egui::Key::Enter);
    settle(h);
}

/// Drags with `button` (holding `modifiers`) from `from` to `to` in two moves, a frame each.
fn drag(
    h: &mut Harness<'_, State>,
    button: PointerButton,
    modifiers: Modifiers,
    from: Pos2,
    to: Pos2,
) {
    h.event(egui::Event::ModifiersChanged(modifiers));
    h.hover_at(from);
    h.event(egui::Event::PointerButton {
        pos: from,
        button,
        pressed: true,
        modifiers,
    });
    h.hover_at(from + (to - from) * 0.5);
    h.hover_at(to);
    h.event(egui::Event::PointerButton {
        pos: to,
        button,
        pressed: false,
        modifiers,
    });
    h.event(egui::Event::ModifiersChanged(Modifiers::NONE));
    settle(h);
}

/// A lit (PBR, not emissive) quad facing +Z, the camera's default side.
fn lit_quad() -> Scene {
    let mut scene = Scene::default();
    let m = pbr_material(
        &mut scene,
        "lit",
        known::PBR,
        RenderPass::Opaque,
        [90, 60, 40, 255],
        [0.0, 0.6, 1.0, 0.16],
    );
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(4.0));
    scene
}

// ---------------------------------------------------------------------------------------------
// Render settings panel

#[test]
fn the_debug_mode_combo_switches_the_view_and_the_pixels() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let shaded = frame(&h);
    let grey = center(&shaded);
    assert!(
        grey[0] > 100 && grey[0] == grey[1],
        "the grey quad: {grey:?}"
    );

    // Normals: the +Z quad's normal (0, 0, 1) shows as (0.5, 0.5, 1).
    pick(&mut h, "Debug mode", "Normals (after NOR)");
    assert_eq!(h.state().0.options.settings.debug_mode, DebugMode::Normals);
    let n = center(&frame(&h));
    assert_eq!(n[2], 255, "normal z = 1: {n:?}");
    assert!(
        n[0] == n[1] && n[0].abs_diff(188) <= 1,
        "normal x = y = 0 → 0.5, 188 in the sRGB target: {n:?}"
    );

    // Albedo: the emission-only material's albedo is black.
    pick(&mut h, "Debug mode", "Albedo");
    assert_eq!(h.state().0.options.settings.debug_mode, DebugMode::Albedo);
    let a = center(&frame(&h));
    assert_eq!(&a[..3], &[0, 0, 0], "black albedo: {a:?}");

    pick(&mut h, "Debug mode", "Shaded (the game's look)");
    assert_eq!(h.state().0.options.settings.debug_mode, DebugMode::Shaded);
    assert_same(&frame(&h), &shaded, "back to shaded");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn channel_checkboxes_mask_the_model_and_a_lone_channel_shows_as_grey() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let all = frame(&h);
    let (quad, bg) = (center(&all), top(&all));

    // R off: G, B and A stay, red is zeroed where the model is drawn (not the background).
    click_checkbox(&mut h, "R");
    assert_eq!(h.state().0.options.settings.channel_mask, 0b1110);
    assert!(!checked(&h, "R"));
    let img = frame(&h);
    let p = center(&img);
    assert_eq!(p, [0, quad[1], quad[2], quad[3]], "was {quad:?}");
    assert_eq!(top(&img), bg, "the background is not masked");

    // A alone: alpha (1) as grey.
    click_checkbox(&mut h, "G");
    click_checkbox(&mut h, "B");
    assert_eq!(h.state().0.options.settings.channel_mask, 0b1000);
    assert_eq!(center(&frame(&h)), [255, 255, 255, 255], "alpha 1 as white");

    // Nothing left on shows everything again.
    click_checkbox(&mut h, "A");
    assert_eq!(h.state().0.options.settings.channel_mask, 15);
    assert!(["R", "G", "B", "A"].iter().all(|c| checked(&h, c)));
    assert_same(&frame(&h), &all, "unchanged");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn the_emission_toggle_darkens_an_emission_only_quad() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let on = frame(&h);
    assert!(center(&on)[0] > 100, "{:?}", center(&on));
    click_checkbox(&mut h, "Emission");
    assert!(!h.state().0.options.settings.toggles.emission);
    let off = center(&frame(&h));
    assert!(
        off[..3].iter().all(|&c| c < 5),
        "no emission, black albedo: {off:?}"
    );
    click_checkbox(&mut h, "Emission");
    assert!(h.state().0.options.settings.toggles.emission);
    assert_same(&frame(&h), &on, "unchanged");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn transition_checkbox_kind_and_threshold_set_the_transition() {
    let mut h = harness(|r| Viewer::with_scene(r, lit_quad()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let plain = frame(&h);
    assert_eq!(h.state().0.options.settings.transition, None);

    click_checkbox(&mut h, "Transition");
    assert_eq!(
        h.state().0.options.settings.transition,
        Some((Transition::Ink, 0.0))
    );
    pick(&mut h, "Kind", "Gold");
    assert_eq!(
        h.state().0.options.settings.transition,
        Some((Transition::Gold, 0.0))
    );
    slider_to_end(&mut h, "Threshold", true);
    assert_eq!(
        h.state().0.options.settings.transition,
        Some((Transition::Gold, 1.0))
    );
    // Fully gold: the albedo (90, 60, 40) becomes the gold metal's.
    let gold = frame(&h);
    let (p, g) = (center(&plain), center(&gold));
    assert!(
        g[0] > p[0] + 30 && g[2] < p[2],
        "gold is brighter and less blue: {p:?} → {g:?}"
    );

    // Off: the kind and threshold are kept for next time, the frame is the plain one.
    click_checkbox(&mut h, "Transition");
    assert_eq!(h.state().0.options.settings.transition, None);
    assert_eq!(h.state().0.options.transition_kind, Transition::Gold);
    assert_same(&frame(&h), &plain, "unchanged");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn background_transparent_checkbox_and_colour_change_the_background() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let before = frame(&h);
    let bg = top(&before);
    assert_eq!(bg[3], 255, "opaque by default: {bg:?}");

    click_checkbox(&mut h, "transparent");
    assert_eq!(
        h.state().0.options.settings.background,
        Background::Transparent
    );
    let img = frame(&h);
    assert_eq!(top(&img)[3], 0, "transparent background");
    assert_eq!(center(&img), center(&before), "the model is unchanged");

    click_checkbox(&mut h, "transparent");
    assert!(matches!(
        h.state().0.options.settings.background,
        Background::Color(_)
    ));
    assert_eq!(top(&frame(&h)), bg, "opaque again, the default grey");

    // The colour button's picker: red to full. egui's own copy button there is "📋", which
    // egui's fonts lack: tofu, as in the window, instead of the harness's panic.
    h.ctx
        .set_missing_glyph_policy(egui::MissingGlyphPolicy::Tofu);
    h.get_by_role(Role::ColorWell).click();
    settle(&mut h);
    // The picker's R field (not the light colour's, which also reads "R …").
    h.get_by(|n| {
        n.role() == Role::SpinButton
            && n.value().is_some_and(|v| v.starts_with("R "))
            && n.label().is_none_or(|l| !l.starts_with("light colour"))
    })
    .focus();
    settle(&mut h);
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::A);
    h.event(egui::Event::Text("255".into()));
    h.key_press(egui::Key::Enter);
    settle(&mut h);
    let Background::Color(c) = h.state().0.options.settings.background else {
        panic!("a colour: {:?}", h.state().0.options.settings.background);
    };
    assert!((c.x - 1.0).abs() < 1e-3, "red full: {c}");
    let p = top(&frame(&h));
    assert_eq!(p[0], 255, "red background: {p:?}");
    assert!(p[1].abs_diff(bg[1]) <= 2, "green kept: {bg:?} → {p:?}");
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn light_sliders_set_direction_and_intensity_and_relight_a_lit_quad() {
    let mut h = harness(|r| Viewer::with_scene(r, lit_quad()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    // The default light (above, in front, to the left) shows as a positive pitch and is kept.
    let o = &h.state().0.options;
    let default = smush_viewer::scene::Light::default().direction;
    assert!(
        o.settings.light.direction.abs_diff_eq(default, 1e-5),
        "{} vs {default}",
        o.settings.light.direction
    );
    assert!(
        (o.light_pitch - 60.0).abs() < 0.01 && (o.light_yaw + 50.0).abs() < 0.01,
        "yaw {} pitch {}",
        o.light_yaw,
        o.light_pitch
    );

    // yaw 0, pitch 0: the light is where the camera is, in front of the +Z quad.
    type_number(&mut h, "yaw°", "0");
    type_number(&mut h, "pitch°", "0");
    let o = &h.state().0.options;
    assert_eq!((o.light_yaw, o.light_pitch), (0.0, 0.0));
    assert!(
        o.settings.light.direction.abs_diff_eq(Vec3::Z, 1e-6),
        "toward the light, as the shader uses it: {}",
        o.settings.light.direction
    );
    let front = center(&frame(&h));

    // yaw 180: the light is behind the quad, which keeps only its ambient light.
    type_number(&mut h, "yaw°", "180");
    let o = &h.state().0.options;
    assert!(o.settings.light.direction.abs_diff_eq(-Vec3::Z, 1e-6));
    let behind = center(&frame(&h));
    assert!(
        brightness(front) > brightness(behind) + 30,
        "lit from the front {front:?}, from behind {behind:?}"
    );

    // pitch slider to its minimum: the light is below.
    slider_to_end(&mut h, "pitch°", false);
    let o = &h.state().0.options;
    assert_eq!(o.light_pitch, -89.0);
    let d = o.settings.light.direction;
    assert!(
        (d.y - (-89f32).to_radians().sin()).abs() < 1e-5,
        "below: {d}"
    );

    // Back to the front light; intensity 0 and 4.
    type_number(&mut h, "yaw°", "0");
    type_number(&mut h, "pitch°", "0");
    assert_eq!(center(&frame(&h)), front);
    slider_to_end(&mut h, "intensity", false);
    assert_eq!(h.state().0.options.settings.light.intensity, 0.0);
    let dark = center(&frame(&h));
    slider_to_end(&mut h, "intensity", true);
    assert_eq!(h.state().0.options.settings.light.intensity, 4.0);
    let bright = center(&frame(&h));
    assert_eq!(
        dark, behind,
        "intensity 0 leaves the ambient light, as a light behind does"
    );
    assert!(
        brightness(bright) > brightness(front),
        "{bright:?} > {front:?}"
    );
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn load_lut_goes_through_the_dialog_and_identity_restores() {
    let dir = temp_dir("panel_lut");
    // A 256×16 strip (red = x mod 16, green = x div 16, blue = y) that zeroes red.
    let lut = dir.join("no_red.png");
    image::RgbaImage::from_fn(256, 16, |x, y| {
        image::Rgba([0, (x / 16 * 17) as u8, (y * 17) as u8, 255])
    })
    .save(&lut)
    .unwrap();
    let answers = Answers {
        file: Some(lut.clone()),
        ..Answers::default()
    };
    // The LUT is the shared renderer's: the guard puts the identity back whatever happens.
    let mut h = harness_on(renderer().restoring(Shared::Lut), |r| {
        Viewer::with_scene(r, one_quad())
    });
    h.state_mut().0.dialogs = Box::new(answers.clone());
    let graded = frame(&h);
    let grey = center(&graded);

    click(&mut h, "Load LUT…");
    assert_eq!(answers.asked(), 1);
    assert_eq!(h.state().0.options.lut_path.as_ref(), Some(&lut));
    assert!(
        h.query_by_label(&lut.display().to_string()).is_some(),
        "the panel names the LUT"
    );
    let img = frame(&h);
    assert_eq!(
        img.dimensions(),
        graded.dimensions(),
        "the LUT's path does not widen the panel into the viewport"
    );
    let p = center(&img);
    assert!(
        p[0] < 3 && p[1].abs_diff(grey[1]) <= 3 && p[2].abs_diff(grey[2]) <= 3,
        "red graded away: {grey:?} → {p:?}"
    );
    assert_eq!(top(&img), top(&graded), "the background is not graded");

    // A cancelled dialog keeps the LUT.
    h.state_mut().0.dialogs = Box::new(Answers::default());
    click(&mut h, "Load LUT…");
    assert_eq!(h.state().0.options.lut_path.as_ref(), Some(&lut));
    assert_eq!(center(&frame(&h)), p);

    // A strip of the wrong size is refused and named; the LUT stays.
    let bad = dir.join("small.png");
    image::RgbaImage::new(16, 16).save(&bad).unwrap();
    h.state_mut().0.dialogs = Box::new(Answers {
        file: Some(bad),
        ..Answers::default()
    });
    click(&mut h, "Load LUT…");
    let status = h.state().0.status.clone();
    assert!(status.contains("256×16"), "{status}");
    assert_eq!(h.state().0.options.lut_path.as_ref(), Some(&lut));

    click(&mut h, "Neutral");
    assert_eq!(h.state().0.options.lut_path, None);
    assert_same(&frame(&h), &graded, "identity restores");
    assert_no_gpu_errors(&h.state().1);
    drop(h);
    let _ = std::fs::remove_dir_all(&dir);
}

// ---------------------------------------------------------------------------------------------
// Material presets

/// The glow quad of `one_quad` and a small green one in front of its corner.
fn two_materials() -> Scene {
    let mut scene = one_quad();
    // Dim, so that a stronger emission shows (1 is already white after grading).
    scene.materials[0].vectors[cv::EMISSION_COLOR] = Some(Vec4::new(0.1, 0.1, 0.1, 1.0));
    let other = unlit_material(&mut scene, "other", RenderPass::Opaque, [10, 120, 10], 255);
    add_quad(
        &mut scene,
        other,
        Vec3::new(1.5, 1.5, 0.5),
        Vec2::splat(0.6),
    );
    scene
}

fn mat(h: &Harness<'_, State>, i: usize) -> smush_viewer::scene::Material {
    h.state().0.docs[0].scene.materials[i].clone()
}

#[test]
fn presets_apply_builtin_values_and_save_the_current_material_to_the_user_file() {
    let dir = temp_dir("panel_presets");
    let file = dir.join("presets.json");
    let f = file.clone();
    let mut h = harness(move |r| {
        let mut v = Viewer::with_scene(r, two_materials());
        v.panel.presets_path = Some(f);
        v
    });
    h.get_by_label_contains("glow").click();
    settle(&mut h);
    click(&mut h, "Presets");
    h.hover_at(VIEWPORT);
    settle(&mut h);
    apply_a_builtin_preset(&mut h);
    let glow = save_the_current_material_as_a_preset(&mut h, &file);
    apply_the_user_preset_to_the_other_material(&mut h, &glow);
    assert_no_gpu_errors(&h.state().1);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A built-in preset sets exactly its parameters, as one undo step, and the pixels follow.
fn apply_a_builtin_preset(h: &mut Harness<'_, State>) {
    let before = mat(h, 0);
    let plain = frame(h);
    let strong = presets::builtin()
        .iter()
        .find(|p| p.name == "Strong bloom emission")
        .unwrap();
    click(h, &strong.name);
    assert!(!strong.whole, "a parameter preset");
    let mut expected = before.clone();
    for i in 0..expected.vectors.len() {
        expected.vectors[i] = strong.material.vectors[i].or(expected.vectors[i]);
    }
    for i in 0..expected.floats.len() {
        expected.floats[i] = strong.material.floats[i].or(expected.floats[i]);
    }
    assert_eq!(mat(h, 0), expected);
    assert_eq!(
        mat(h, 0).vectors[cv::EMISSION_COLOR],
        Some(Vec4::new(4.0, 4.0, 4.0, 1.0))
    );
    assert_eq!(h.state().0.history.undo_len(), 1);
    h.hover_at(VIEWPORT);
    settle(h);
    let strong_px = center(&frame(h));
    assert!(
        strong_px[0] > center(&plain)[0] + 20,
        "emission ×4: {:?} → {strong_px:?}",
        center(&plain)
    );
}

/// Saves the current material as "mine": written to the user file, nothing edited. Returns
/// the material saved.
fn save_the_current_material_as_a_preset(h: &mut Harness<'_, State>, file: &Path) -> Material {
    h.get_by_label("Preset name").focus();
    settle(h);
    h.get_by_label("Preset name").type_text("mine");
    settle(h);
    click(h, "Save current as preset");
    let saved = presets::load_user(file).expect("the presets file");
    let glow = mat(h, 0);
    assert_eq!(saved, vec![Preset::from_material("mine", &glow)]);
    assert!(std::fs::read_to_string(file).unwrap().contains("\"mine\""));
    assert!(
        h.state().0.status.contains("presets.json"),
        "{}",
        h.state().0.status
    );
    assert_eq!(h.state().0.history.undo_len(), 1, "saving edits nothing");
    glow
}

/// The user preset ("mine", offered as a button) applied to the other material: glow's
/// whole material (shader and parameters), the other's own textures; undo takes back only
/// that step.
fn apply_the_user_preset_to_the_other_material(h: &mut Harness<'_, State>, glow: &Material) {
    h.get_by_label_contains("other").click();
    settle(h);
    let other = mat(h, 1);
    let before_other = frame(h);
    click(h, "mine");
    let got = mat(h, 1);
    assert_eq!(got.shader, glow.shader);
    assert_eq!(
        got.textures, other.textures,
        "a material keeps its own textures in the slots it fills"
    );
    assert_eq!(got.label, "other");
    assert_eq!(
        (got.vectors, got.floats, got.booleans),
        (glow.vectors, glow.floats, glow.booleans),
        "the whole preset's parameters"
    );
    assert_eq!(h.state().0.history.undo_len(), 2);
    h.hover_at(VIEWPORT);
    settle(h);
    assert!(
        changed_pixels(&before_other, &frame(h)) > 20,
        "the other quad got brighter"
    );
    // Undo takes back only that step.
    h.key_press_modifiers(Modifiers::COMMAND, egui::Key::Z);
    settle(h);
    assert_eq!(mat(h, 1), other);
    assert_eq!(&mat(h, 0), glow);
}

// ---------------------------------------------------------------------------------------------
// Camera and viewport input

/// A small grey quad in front of a large green one: depth that perspective shows and
/// orthographic does not.
fn two_depths() -> Scene {
    let mut scene = Scene::default();
    let back = unlit_material(&mut scene, "back", RenderPass::Opaque, [20, 160, 20], 255);
    add_quad(
        &mut scene,
        back,
        Vec3::new(0.0, 0.0, -1.5),
        Vec2::splat(2.5),
    );
    let front = unlit_material(
        &mut scene,
        "front",
        RenderPass::Opaque,
        [200, 200, 200],
        255,
    );
    add_quad(
        &mut scene,
        front,
        Vec3::new(0.0, 0.0, 1.5),
        Vec2::splat(1.0),
    );
    scene
}

#[test]
fn dragging_the_viewport_orbits_and_shift_or_secondary_drag_pans() {
    let mut h = harness(|r| Viewer::with_scene(r, two_depths()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let start = h.state().0.camera.clone();
    let img0 = frame(&h);

    drag(
        &mut h,
        PointerButton::Primary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(50.0, 20.0),
    );
    let c = h.state().0.camera.clone();
    assert!(
        (c.yaw - 340.0).abs() < 1e-3,
        "50 points right: yaw −20°: {}",
        c.yaw
    );
    assert!(
        (c.pitch - 8.0).abs() < 1e-3,
        "20 points down: pitch 8°: {}",
        c.pitch
    );
    assert_eq!(c.target, start.target, "orbiting does not pan");
    assert_eq!(c.distance, start.distance);
    let img1 = frame(&h);
    assert!(changed_pixels(&img0, &img1) > 1000, "the view turned");

    // Shift + primary drag pans: the target moves, the angles stay.
    let before = h.state().0.camera.clone();
    drag(
        &mut h,
        PointerButton::Primary,
        Modifiers::SHIFT,
        VIEWPORT,
        VIEWPORT + vec2(40.0, 0.0),
    );
    let c = h.state().0.camera.clone();
    assert_eq!((c.yaw, c.pitch), (before.yaw, before.pitch), "no orbit");
    assert_ne!(c.target, before.target, "panned");
    assert!(changed_pixels(&img1, &frame(&h)) > 1000);

    // Secondary drag pans too; dragging up moves the target down.
    let before = h.state().0.camera.clone();
    drag(
        &mut h,
        PointerButton::Secondary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(0.0, -30.0),
    );
    let c = h.state().0.camera.clone();
    assert_eq!((c.yaw, c.pitch), (before.yaw, before.pitch));
    assert!(
        c.target.y < before.target.y - 0.01,
        "{} → {}",
        before.target,
        c.target
    );
    assert_no_gpu_errors(&h.state().1);
}

#[test]
fn the_scroll_wheel_zooms_and_f_frames_all_unless_a_text_field_has_focus() {
    let mut h = harness(|r| Viewer::with_scene(r, two_depths()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let framed = h.state().0.camera.clone();
    let img0 = frame(&h);

    // One 50-point wheel step over the viewport: 0.9 × the distance.
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: vec2(0.0, 50.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: Modifiers::NONE,
    });
    let want = framed.distance * 0.9;
    step_until(&mut h, "the zoom", |v| {
        (v.camera.distance - want).abs() < want * 1e-3
    });
    let img1 = frame(&h);
    assert!(changed_pixels(&img0, &img1) > 1000, "closer");

    // Pan away, then F while typing in the filter: the letter goes to the field.
    drag(
        &mut h,
        PointerButton::Secondary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(40.0, 30.0),
    );
    let panned = h.state().0.camera.clone();
    assert_ne!(panned.target, framed.center);
    h.get_by_label("Filter materials").focus();
    settle(&mut h);
    h.key_down(egui::Key::F);
    h.event(egui::Event::Text("f".into()));
    h.key_up(egui::Key::F);
    settle(&mut h);
    assert_eq!(h.state().0.panel.filter, "f");
    assert_eq!(h.state().0.camera, panned, "F while typing does not frame");

    // Out of the field, F frames all: the target back at the centre, the framing distance.
    h.key_press(egui::Key::Escape);
    settle(&mut h);
    h.key_press(egui::Key::F);
    settle(&mut h);
    let c = h.state().0.camera.clone();
    assert_eq!(c.target, c.center);
    assert_eq!(c.distance, framed.distance);
    assert_same(&frame(&h), &img0, "the framed view again");

    // A double click frames all too.
    drag(
        &mut h,
        PointerButton::Secondary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(-30.0, 10.0),
    );
    assert_ne!(h.state().0.camera.target, framed.center);
    // Both clicks in one frame: the harness steps 0.25 s a frame, past egui's double-click delay.
    h.hover_at(VIEWPORT);
    settle(&mut h);
    for pressed in [true, false, true, false] {
        h.input_mut().events.push(egui::Event::PointerButton {
            pos: VIEWPORT,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.step();
    settle(&mut h);
    assert_eq!(h.state().0.camera.target, framed.center);
    assert_no_gpu_errors(&h.state().1);
}

/// Opens the View menu (if it is not open) and clicks `item`.
fn view_menu(h: &mut Harness<'_, State>, item: &str) {
    if h.query_by_label(item).is_none() {
        h.get_by_label("View").click();
        settle(h);
    }
    h.get_by_label(item).click();
    settle(h);
}

#[test]
fn view_menu_floor_grid_draws_the_overlay_and_turns_off_again() {
    let mut h = harness(|r| Viewer::with_scene(r, two_depths()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    // Orbit above the floor (at pitch 0 the y = 0 plane is edge-on).
    drag(
        &mut h,
        PointerButton::Primary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(0.0, 60.0),
    );
    settle(&mut h);
    assert!(h.state().0.camera.pitch.abs() > 5.0);
    let plain = frame(&h);
    view_menu(&mut h, "Floor grid");
    assert!(h.state().0.options.settings.grid);
    h.key_press(egui::Key::Escape);
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let grid = frame(&h);
    assert!(
        changed_pixels(&plain, &grid) > 50,
        "the grid lines show in the viewport"
    );
    view_menu(&mut h, "Floor grid");
    assert!(!h.state().0.options.settings.grid);
    h.key_press(egui::Key::Escape);
    h.hover_at(VIEWPORT);
    settle(&mut h);
    assert_same(&frame(&h), &plain, "the grid is gone");
}

#[test]
fn view_menu_presets_orthographic_and_field_of_view() {
    let mut h = harness(|r| Viewer::with_scene(r, two_depths()));
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let front = frame(&h);
    // Turned first, so each preset has something to undo.
    drag(
        &mut h,
        PointerButton::Primary,
        Modifiers::NONE,
        VIEWPORT,
        VIEWPORT + vec2(30.0, 30.0),
    );
    assert_ne!(h.state().0.camera.yaw, 0.0);

    for (item, yaw) in [("Side", 90.0), ("Back", 180.0), ("Front", 0.0)] {
        view_menu(&mut h, item);
        let c = &h.state().0.camera;
        assert_eq!((c.yaw, c.pitch), (yaw, 0.0), "{item}");
        assert_eq!(c.target, c.center, "{item} frames all");
    }
    assert_same(&frame(&h), &front, "Front is the start view");

    // Orthographic, in the View menu: the near quad no longer looks bigger.
    if h.query_by_label("Side").is_none() {
        h.get_by_label("View").click();
        settle(&mut h);
    }
    let menu_ortho = h
        .get_all_by_role_and_label(Role::CheckBox, "Orthographic")
        .min_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
        .unwrap();
    assert!(
        menu_ortho.rect().left() < 380.0,
        "the View menu's, not the panel's"
    );
    menu_ortho.click();
    settle(&mut h);
    assert!(h.state().0.camera.ortho);
    h.key_press(egui::Key::Escape);
    h.hover_at(VIEWPORT);
    settle(&mut h);
    let ortho = frame(&h);
    assert!(
        changed_pixels(&front, &ortho) > 500,
        "the projection changed"
    );

    // The settings panel's checkbox turns it back.
    let panel_ortho = h
        .get_all_by_role_and_label(Role::CheckBox, "Orthographic")
        .max_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
        .unwrap();
    panel_ortho.scroll_to_me();
    settle(&mut h);
    let panel_ortho = h
        .get_all_by_role_and_label(Role::CheckBox, "Orthographic")
        .max_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
        .unwrap();
    panel_ortho.click();
    settle(&mut h);
    assert!(!h.state().0.camera.ortho);
    assert_same(&frame(&h), &front, "unchanged");

    // Field of view: its maximum shows the scene smaller.
    slider_to_end(&mut h, "field of view°", true);
    assert_eq!(h.state().0.camera.fov, 120.0);
    let wide = frame(&h);
    assert!(changed_pixels(&front, &wide) > 1000);
    let green = |img: &image::RgbaImage| {
        img.pixels()
            .filter(|p| i32::from(p[1]) > i32::from(p[0]) + 50)
            .count()
    };
    assert!(green(&wide) < green(&front), "smaller at 120°");
    slider_to_end(&mut h, "field of view°", false);
    assert_eq!(h.state().0.camera.fov, 10.0);
    assert_no_gpu_errors(&h.state().1);
}

/// Settings → "Profile frame": the viewport's frame measured pass by pass, as `render
/// --profile` does, shown as a table with every pass that ran, its non-negative time and how it
/// was measured.
#[test]
fn profile_frame_button_shows_every_pass_with_its_time() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    assert!(h.query_by_label("Profile frame").is_some());
    assert!(
        h.query_by_label("total").is_none(),
        "no table before a profile"
    );
    click(&mut h, "Profile frame");
    let profile = h
        .state()
        .0
        .profile
        .clone()
        .expect("the button profiled a frame");
    let names: Vec<&str> = profile.passes.iter().map(|(n, _)| *n).collect();
    // bloom is off in the harness; the quad is opaque and the frame is graded.
    for pass in ["opaque+far+sort", "post"] {
        assert!(names.contains(&pass), "{names:?}");
    }
    assert!(!names.contains(&"bloom"), "{names:?}");
    for pass in &names {
        assert!(h.query_by_label(pass).is_some(), "no row for {pass}");
    }
    assert!(h.query_by_label("total").is_some());
    // One time per row, each a non-negative number of milliseconds (labels ending in " ms";
    // the command line's `--aa msaa` contains the letters too).
    let times: Vec<f64> = h
        .query_all_by_label_contains(" ms")
        .filter_map(|n| n.accesskit_node().value())
        .filter(|l| l.ends_with(" ms"))
        .map(|l| {
            l.strip_suffix(" ms")
                .and_then(|t| t.parse().ok())
                .unwrap_or_else(|| panic!("not a time: {l:?}"))
        })
        .collect();
    // The passes, the total, the pass floor and (when the frame has a shadow) its redraw.
    let rows = names.len() + 2 + profile.shadow_redraw_ms.is_some() as usize;
    assert_eq!(times.len(), rows, "{times:?}");
    assert!(h.query_by_label("pass floor").is_some());
    assert_eq!(profile.frames, smush_viewer::render::MEASURED);
    assert!(times.iter().all(|t| *t >= 0.0), "{times:?}");
    let (w, h_px) = h.state().0.viewport_size();
    assert_eq!((profile.width, profile.height), (w, h_px));
    let how = profile.timing.describe();
    assert!(
        h.query_by_label_contains(how).is_some(),
        "the table says how it measured ({how})"
    );
}

/// Settings → "Command line": the `render` command for the viewport is shown, follows the
/// panel (a light slider moves it) and "Copy" says so in the status bar.
#[test]
fn the_settings_panel_shows_the_render_command_for_the_view() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    let shown =
        |h: &Harness<'_, State>| smush_viewer::app::settings_panel::viewport_command(&h.state().0);
    let before = shown(&h);
    let (w, hh) = h.state().0.viewport_size();
    assert!(
        before.starts_with("smush-viewer render -o demo.png")
            && before.contains(&format!("--width {w} --height {hh}")),
        "{before}"
    );
    assert!(
        h.query_by_label(&before).is_some(),
        "the panel shows {before}"
    );
    h.state_mut().0.options.light_yaw = 45.0;
    h.run();
    let after = shown(&h);
    assert_ne!(after, before);
    let (yaw, _) = h.state().0.options.settings.light.yaw_pitch();
    assert!(
        (yaw - 45.0).abs() < 1e-3,
        "the slider moved the light: {yaw}"
    );
    assert!(after.contains("--light '45,"), "{after}");
    assert!(
        h.query_by_label(&after).is_some(),
        "the panel shows {after}"
    );
    click(&mut h, "Copy");
    assert_eq!(h.state().0.status, "copied the render command line");
    // Issue 28 item 7: a light behind the model is written 180, not -180.
    h.state_mut().0.options.light_yaw = 180.0;
    h.run();
    let behind = shown(&h);
    assert!(behind.contains("--light '180,"), "{behind}");
}

/// Render settings → "Anti-aliasing": each choice sets the view's MSAA and FXAA, the frame
/// records the FXAA pass only for FXAA, and the command line carries `--aa`.
#[test]
fn the_anti_aliasing_box_switches_msaa_fxaa_and_off() {
    use smush_viewer::render::FramePass;
    use smush_viewer::scene::AntiAliasing;
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    for aa in [AntiAliasing::Fxaa, AntiAliasing::Off, AntiAliasing::Msaa4] {
        pick(&mut h, "Anti-aliasing", aa.label());
        let s = &h.state().0.options.settings;
        assert_eq!(s.anti_aliasing(), aa);
        assert_eq!(
            (s.samples(), s.fxaa),
            match aa {
                AntiAliasing::Msaa4 => (4, false),
                AntiAliasing::Fxaa => (1, true),
                AntiAliasing::Off => (1, false),
            }
        );
        frame(&h);
        let stats = h.state().1.last_frame_stats().cloned().unwrap_or_default();
        assert_eq!(
            stats.ran(FramePass::Antialias),
            aa == AntiAliasing::Fxaa,
            "{aa:?}: {}",
            stats.table()
        );
        let command = smush_viewer::app::settings_panel::viewport_command(&h.state().0);
        assert!(
            command.contains(&format!("--aa {}", aa.name())),
            "{command}"
        );
    }
    assert_no_gpu_errors(&h.state().1);
}

// Issue 28 item 7: at 1280×800 the Channels row wrapped "A" onto a line of its own.
#[test]
fn the_channel_boxes_share_one_row() {
    let mut h = crate::viewer_features::harness_sized(renderer(), [1280.0, 800.0], |r| {
        Viewer::with_scene(r, one_quad())
    });
    h.get_by_role_and_label(Role::CheckBox, "A").scroll_to_me();
    settle(&mut h);
    let y = |c: &str| h.get_by_role_and_label(Role::CheckBox, c).rect().center().y;
    for c in ["G", "B", "A"] {
        assert!(
            (y(c) - y("R")).abs() < 1.0,
            "{c} at y {} but R at {}",
            y(c),
            y("R")
        );
    }
}

// Issue 28 item 7: at 1280×800 "Light set" was squeezed into a one-letter column beside a
// ≈ 90 px tall combo.
#[test]
fn the_light_set_label_reads_on_one_line() {
    let mut h = crate::viewer_features::harness_sized(renderer(), [1280.0, 800.0], |r| {
        Viewer::with_scene(r, one_quad())
    });
    h.get_by_label("Light set").scroll_to_me();
    settle(&mut h);
    let label = h.get_by_label("Light set").rect();
    assert!(
        label.width() > 2.0 * label.height(),
        "the label is {} × {} px",
        label.width(),
        label.height()
    );
    // The combo is the first one below the label.
    let combo = h
        .get_all_by_role(Role::ComboBox)
        .map(|n| n.rect())
        .filter(|r| r.top() >= label.bottom() - 1.0)
        .min_by(|a, b| a.top().total_cmp(&b.top()))
        .expect("a combo below the label");
    assert!(
        combo.top() - label.bottom() < 12.0,
        "{combo:?} under {label:?}"
    );
    assert!(
        combo.height() < 30.0,
        "the combo is {} px tall",
        combo.height()
    );
}

// Issue 28 item 7: the command line broke mid-token and the panel's scroll bar covered the end
// of its lines.
#[test]
fn the_command_line_wraps_between_words_clear_of_the_scroll_bar() {
    let command = "smush-viewer render model -o model.png --width 1234 --height 567 \
                   --camera '35.5,20.25,12.125' --target '0,8.5,0' --light '180,-45,1.5'"
        .to_string();
    let ctx = egui::Context::default();
    let mut rows: Vec<String> = Vec::new();
    let mut bar_clear = false;
    let mut out = ctx.run_ui(Default::default(), |ui| {
        ui.set_width(230.0);
        let job = smush_viewer::app::settings_panel::command_line_job(command.clone(), ui);
        bar_clear = job.wrap.max_width + ui.spacing().scroll.bar_width <= ui.available_width();
        let galley = ui.fonts_mut(|f| f.layout_job(job));
        rows = galley.rows.iter().map(|r| r.row.text()).collect();
    });
    out.textures_delta.clear();
    assert!(bar_clear, "the text runs under the scroll bar");
    assert!(rows.len() > 1, "{rows:?}");
    // Every row but the last ends at a word's end (the space kept on the row or dropped).
    let words: Vec<&str> = command.split(' ').collect();
    for r in &rows[..rows.len() - 1] {
        let last = r.trim_end().rsplit(' ').next().unwrap_or("");
        assert!(
            words.contains(&last),
            "a row ends mid-token: {r:?} (rows {rows:?})"
        );
    }
    assert_eq!(rows.concat().replace(' ', ""), command.replace(' ', ""));
}

// Issue 28 item 6: Help → Device info shows the adapter, backend, driver, features and limits.
#[test]
fn help_device_info_names_the_adapter_and_copies() {
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    click(&mut h, "Help");
    click(&mut h, "Device info…");
    settle(&mut h);
    let name = h.state().1.context().adapter_info.name.clone();
    for label in [
        "Adapter",
        "Backend",
        "Driver",
        "Optional features",
        "Max texture size",
    ] {
        assert!(h.query_by_label(label).is_some(), "no {label} row");
    }
    assert!(
        h.query_by_label(&name).is_some(),
        "the adapter {name} is not shown"
    );
    assert!(h.query_by_label("Vulkan").is_some(), "the backend");
    click(&mut h, "Copy device info");
    assert_eq!(h.state().0.status, "copied the device info");
}
