//! The viewer's animation playback through egui_kittest: File → Open animation…, the
//! timeline (frame step, play/pause, loop, the frame slider), the viewport pixels following
//! the tracks, edits during playback, the "animated" marker, the motion list, and closing.
use crate::viewer_features::{click, harness, settle, step_until, Answers, State};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use smush_viewer::app::Viewer;
use smush_viewer::load::sample_animated::{self as sample, write_animated};
use smush_viewer::scene::params::cv;

fn frame(h: &Harness<'_, State>) -> image::RgbaImage {
    h.state().1.read_output().expect("read the viewport")
}

/// Mean x of the pixels where blue leads (the ball) or red leads (the body), and how many.
fn mean_x(img: &image::RgbaImage, ball: bool) -> (f32, usize) {
    let xs: Vec<f32> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| {
            let (r, b) = (i32::from(p[0]), i32::from(p[2]));
            if ball {
                b > r + 60
            } else {
                r > b + 60
            }
        })
        .map(|(x, _, _)| x as f32)
        .collect();
    let n = xs.len();
    (xs.iter().sum::<f32>() / n.max(1) as f32, n)
}

/// The pointer over the viewport: off the material list, whose hover tints a material.
fn away(h: &mut Harness<'_, State>) {
    h.hover_at(egui::pos2(560.0, 100.0));
    settle(h);
}

/// Clicks a timeline button, then moves the pointer off the panels.
fn press(h: &mut Harness<'_, State>, label: &str) {
    click(h, label);
    away(h);
}

fn playback<'a>(h: &'a mut Harness<'_, State>) -> &'a mut smush_viewer::app::playback::Playback {
    let v = &mut h.state_mut().0;
    let active = v.active;
    v.docs[active]
        .playback
        .as_mut()
        .expect("an animation is open")
}

fn click_checkbox(h: &mut Harness<'_, State>, label: &str) {
    h.get_by_label(label).click();
    settle(h);
}

fn shown_frame(h: &Harness<'_, State>) -> f32 {
    let v = &h.state().0;
    v.doc()
        .and_then(|d| d.playback.as_ref())
        .map(|p| p.frame)
        .unwrap_or(-1.0)
}

fn open_sample(
    name: &str,
) -> (
    Harness<'static, State>,
    std::path::PathBuf,
    std::path::PathBuf,
) {
    let dir = crate::common::temp_dir(name);
    let anim = write_animated(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    step_until(&mut h, "the model loads", |v| {
        !v.is_loading() && v.doc().is_some()
    });
    (h, dir, anim)
}

#[test]
fn the_timeline_steps_plays_and_the_viewport_follows_the_tracks() {
    let (mut h, dir, anim) = open_sample("viewer_anim");
    // The animation beside the model files is offered before any is open.
    assert!(
        h.query_by_label("Animation").is_some(),
        "the motion list offers the sample"
    );
    assert!(mean_x(&frame(&h), true).1 > 50, "the ball shows at rest");

    h.state_mut().0.dialogs = Box::new(Answers {
        file: Some(anim.clone()),
        ..Answers::default()
    });
    click(&mut h, "File");
    click(&mut h, "Open animation…");
    away(&mut h);
    assert_eq!(shown_frame(&h), 0.0);
    assert!(
        h.query_by_label("0.0 / 2").is_some(),
        "the timeline shows frame 0 of 2"
    );
    // Issue 28 item 7: the frame slider takes the timeline's width (it was ≈ 95 px, narrower
    // than the speed slider).
    let frame_w = h
        .get_by_role_and_label(Role::Slider, "Frame")
        .rect()
        .width();
    let speed_w = h
        .get_by_role_and_label(Role::Slider, "Speed")
        .rect()
        .width();
    let window_w = h.ctx.content_rect().width();
    assert!(
        frame_w > speed_w && frame_w > 0.6 * window_w,
        "frame slider {frame_w} px, speed {speed_w} px, window {window_w} px"
    );
    // Frame 0 is the rest pose (measured again: the timeline made the viewport shorter).
    let (ball_rest, n) = mean_x(&frame(&h), true);
    assert!(n > 50, "the ball shows at frame 0 ({n} px)");

    // Next frame: Trans slid right, the ball with it.
    press(&mut h, "Next frame");
    assert_eq!(shown_frame(&h), 1.0);
    let (ball1, _) = mean_x(&frame(&h), true);
    assert!(
        ball1 > ball_rest + 3.0,
        "the ball moved right: {ball_rest} → {ball1}"
    );

    // Frame 2: the ball's visibility track hides it.
    press(&mut h, "Next frame");
    assert_eq!(shown_frame(&h), 2.0);
    assert_eq!(
        mean_x(&frame(&h), true).1,
        0,
        "the ball is hidden at frame 2"
    );
    // Past the end wraps to 0 (the ball is back where it rests).
    press(&mut h, "Next frame");
    assert_eq!(shown_frame(&h), 0.0);
    let (back, _) = mean_x(&frame(&h), true);
    assert!((back - ball_rest).abs() < 1.0, "{back} vs {ball_rest}");

    // Play advances the frame with time (the harness steps 0.25 s, capped at 0.1 s a frame
    // by the viewer: 6 game frames, 1.2 at speed 0.2): fractional frames, Pause, no loop.
    playback(&mut h).speed = 0.2;
    playback(&mut h).playing = true;
    h.step();
    let f = shown_frame(&h);
    assert!(
        (f - 1.2).abs() < 1e-3,
        "one 0.1 s step at speed 0.2 is 1.2 frames ({f})"
    );
    playback(&mut h).playing = false;
    settle(&mut h);
    // (One step each: settling would play on for as long as the harness allows.)
    h.get_by_label("Play").click();
    h.step();
    h.step();
    assert!(playback(&mut h).playing);
    h.get_by_label("Pause").click();
    h.step();
    assert!(!playback(&mut h).playing);
    let paused = shown_frame(&h);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(shown_frame(&h), paused, "paused stays");
    // Without Loop, playing stops on the last frame.
    click_checkbox(&mut h, "Loop");
    assert!(!playback(&mut h).looping);
    click(&mut h, "Play");
    for _ in 0..4 {
        h.step();
    }
    assert_eq!(shown_frame(&h), 2.0);
    assert!(!playback(&mut h).playing, "stopped at the end");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn edits_survive_playback_unless_a_track_animates_them_and_the_panel_says_which() {
    let (mut h, dir, anim) = open_sample("viewer_anim_edit");
    {
        let (v, r) = h.state_mut();
        v.request_animation(anim.clone());
        let _ = r;
    }
    settle(&mut h);
    assert!(h.state().0.doc().unwrap().playback.is_some());
    let ball = h
        .state()
        .0
        .doc()
        .unwrap()
        .scene
        .material_index(sample::BALL_MATERIAL)
        .unwrap();
    let body = h
        .state()
        .0
        .doc()
        .unwrap()
        .scene
        .material_index(sample::BODY_MATERIAL)
        .unwrap();

    // The body's CustomVector3 is animated: the panel marks it; the ball's is not.
    h.state_mut().0.panel.selected = Some(body);
    settle(&mut h);
    assert_eq!(
        h.query_all_by_label("(animated)").count(),
        2,
        "CustomVector3 and CustomVector13 of the body are marked"
    );
    h.state_mut().0.panel.selected = Some(ball);
    settle(&mut h);
    assert!(
        h.query_by_label("(animated)").is_none(),
        "nothing of the ball is animated"
    );

    // Edit the ball's emission to red (no track sets it) and the body's to blue (a track
    // does), then step: the ball stays red, the body is back to its track's colour.
    {
        let (v, r) = h.state_mut();
        let mut m = v.doc().unwrap().scene.materials[ball].clone();
        m.vectors[cv::EMISSION_COLOR] = Some(glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
        v.edit_material(r, ball, m, "test ball");
        let mut m = v.doc().unwrap().scene.materials[body].clone();
        m.vectors[cv::EMISSION_COLOR] = Some(glam::Vec4::new(0.0, 0.0, 1.0, 1.0));
        v.edit_material(r, body, m, "test body");
    }
    settle(&mut h);
    press(&mut h, "Next frame");
    let img = frame(&h);
    let (_, blue) = mean_x(&img, true);
    assert_eq!(
        blue, 0,
        "neither quad is blue: the body's track overwrote the edit"
    );
    let (_, reddish) = mean_x(&img, false);
    assert!(
        reddish > 100,
        "the red ball and the yellow body both lead in red ({reddish})"
    );
    let red = img
        .pixels()
        .filter(|p| p[0] > 150 && p[1] < 40 && p[2] < 40)
        .count();
    assert!(
        red > 50,
        "the ball keeps its edited red during playback ({red} px)"
    );

    // Closing the animation returns the rest pose: the ball back at rest, in its edit.
    press(&mut h, "Close animation");
    settle(&mut h);
    assert!(h.state().0.doc().unwrap().playback.is_none());
    let img = frame(&h);
    let red_again = img
        .pixels()
        .filter(|p| p[0] > 150 && p[1] < 40 && p[2] < 40)
        .count();
    assert!(red_again > 50);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_mesh_list_hides_and_shows_a_mesh_and_names_the_ones_a_track_drives() {
    let (mut h, dir, anim) = open_sample("viewer_anim_meshes");
    click(&mut h, "Meshes (2 of 2 shown)");
    away(&mut h);
    assert!(mean_x(&frame(&h), true).1 > 50);
    click(&mut h, sample::BALL);
    away(&mut h);
    assert!(h.query_by_label("Meshes (1 of 2 shown)").is_some());
    assert_eq!(
        mean_x(&frame(&h), true).1,
        0,
        "the unchecked ball is not drawn"
    );
    click(&mut h, sample::BALL);
    away(&mut h);
    assert!(mean_x(&frame(&h), true).1 > 50, "checked again, it is back");
    h.state_mut().0.request_animation(anim);
    settle(&mut h);
    assert!(
        h.query_by_label(&format!("{} (animated)", sample::BALL))
            .is_some(),
        "the ball's visibility track is named in the list"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn view_skeleton_draws_the_bones_and_names_the_one_under_the_pointer() {
    let (mut h, dir, _) = open_sample("viewer_anim_bones");
    let orange = |img: &image::RgbaImage| {
        img.pixels()
            // Orange: red well above green and blue (the yellow body has red ≈ green).
            .filter(|p| {
                let (r, g, b) = (i32::from(p[0]), i32::from(p[1]), i32::from(p[2]));
                r > 120 && r - g > 30 && r - b > 60
            })
            .count()
    };
    let plain = frame(&h);
    let before = orange(&plain);
    h.get_by_label("View").click();
    settle(&mut h);
    h.get_by_label("Skeleton").click();
    away(&mut h);
    assert!(h.state().0.options.settings.skeleton);
    // A one-pixel line: with MSAA it is orange where it covers a pixel column and paler
    // where it straddles two (which depends on the viewport's width), so the changed pixels
    // count it, and their mean shows its colour (red well above blue).
    let lined = frame(&h);
    let changed: Vec<[u8; 4]> = plain
        .pixels()
        .zip(lined.pixels())
        .filter(|(a, b)| a != b)
        .map(|(_, b)| b.0)
        .collect();
    assert!(
        changed.len() > 100,
        "the bone line shows ({} px changed)",
        changed.len()
    );
    let mean =
        |c: usize| changed.iter().map(|p| f32::from(p[c])).sum::<f32>() / changed.len() as f32;
    assert!(
        mean(0) > mean(2) + 40.0,
        "the line is orange: mean rgb {:.0} {:.0} {:.0} ({before} orange px before)",
        mean(0),
        mean(1),
        mean(2)
    );

    // The joint of SampleBone, projected into the viewport, names it; far from any joint, none.
    let v = &h.state().0;
    let doc = v.doc().unwrap();
    let (w, hgt) = v.viewport_size();
    let rect = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(w as f32, hgt as f32));
    let camera = v.camera.camera(w as f32 / hgt as f32);
    let joint = doc.gpu.bones.as_ref().unwrap().joints[1];
    let clip = camera.view_projection(w as f32 / hgt as f32) * joint.extend(1.0);
    let ndc = clip.truncate() / clip.w;
    let at = egui::pos2(
        (ndc.x * 0.5 + 0.5) * w as f32 + 3.0,
        (0.5 - ndc.y * 0.5) * hgt as f32,
    );
    use smush_viewer::app::viewport::bone_under;
    assert_eq!(
        bone_under(doc, &camera, rect, at).as_deref(),
        Some(smush_viewer::load::sample_folder::SAMPLE_BONE)
    );
    assert_eq!(bone_under(doc, &camera, rect, egui::pos2(2.0, 2.0)), None);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Mean x and count of the warm (red over blue) pixels in the rows `from..to` (fractions of
/// the height): the sample materials come out pale yellow, the ball pale blue.
fn warm_in(img: &image::RgbaImage, from: f32, to: f32) -> (f32, usize) {
    let (y0, y1) = (
        (from * img.height() as f32) as u32,
        (to * img.height() as f32) as u32,
    );
    let xs: Vec<f32> = img
        .enumerate_pixels()
        .filter(|(_, y, p)| (y0..y1).contains(y) && i32::from(p[0]) > i32::from(p[2]) + 60)
        .map(|(x, _, _)| x as f32)
        .collect();
    (xs.iter().sum::<f32>() / xs.len().max(1) as f32, xs.len())
}

/// `view fighter/`: the folders of costume slot c00 (body + sword) open as one scene, the
/// other slot's body as its own document. In the scene both models are drawn, the body's
/// animation moves the body and not the sword (its bones are its own), and saving writes the
/// sword's edit into the sword's folder only.
#[test]
fn a_fighters_folders_of_one_slot_open_as_one_scene() {
    let root = crate::common::temp_dir("viewer_anim_tree");
    let model = root.join("fighter/model");
    write_animated(&model.join("body/c00")).unwrap();
    write_animated(&model.join("body/c01")).unwrap();
    smush_viewer::load::sample_folder::SampleFolder::new(1, 1)
        .unwrap()
        .write(&model.join("sword/c00"))
        .unwrap();
    let body_numatb = std::fs::read(model.join("body/c00/model.numatb")).unwrap();
    let r2 = root.clone();
    let mut h = harness(move |r| Viewer::new(r, &[r2.join("fighter")]));
    step_until(&mut h, "both documents load", |v| {
        !v.is_loading() && v.docs.len() == 2
    });
    assert!(
        h.query_by_label("Document").is_some(),
        "the menu bar picks between them"
    );
    let v = &h.state().0;
    let titles: Vec<String> = v.docs.iter().map(|d| d.title()).collect();
    // Issue 28 item 7: in slot order, though c01 (one folder) finishes loading first.
    assert_eq!(titles, ["c00: body + sword", "c01"], "slot order");
    let group = titles
        .iter()
        .position(|t| t == "c00: body + sword")
        .unwrap_or_else(|| panic!("{titles:?}"));
    assert!(titles.contains(&"c01".to_string()), "{titles:?}");
    let doc = &v.docs[group];
    assert_eq!(doc.scene.parts.len(), 2);
    assert_eq!(doc.gpu.meshes.len(), 3, "body, ball and the sword's quad");
    assert!(doc.rename_blocked().is_some());
    // Picking the other document in the menu bar: the status line names it.
    let other = titles[1 - v.active].clone();
    click(&mut h, "Document");
    click(&mut h, &other);
    assert_eq!(h.state().0.status, format!("showing {other}"));
    if h.state().0.active != group {
        click(&mut h, "Document");
        click(&mut h, "c00: body + sword");
    }
    assert_eq!(h.state().0.active, group);
    // The body's animation (opened first: the timeline takes its height from the viewport).
    let anim = model.join("body/c00").join(sample::ANIM_FILE);
    {
        let (v, r) = h.state_mut();
        v.open_animation(r, &anim);
        let p = v.docs[group].playback.as_ref().unwrap();
        assert!(p.bound.warnings.is_empty(), "{:?}", p.bound.warnings);
    }
    away(&mut h);
    let rest = frame(&h);
    // The sword's quad sits above the body (on its own SampleBone, 0.5 up): the top of the
    // picture is the sword's, the bottom the body's.
    let sword_rest = warm_in(&rest, 0.0, 0.45);
    assert!(sword_rest.1 > 50, "the sword is drawn: {sword_rest:?}");
    let (body_x0, body_n) = warm_in(&rest, 0.6, 1.0);
    assert!(body_n > 20, "the body is drawn too");

    // Frame 1: the body slid, the sword stayed (its bones are its own).
    settle(&mut h);
    press(&mut h, "Next frame");
    let moved = frame(&h);
    let (body_x1, _) = warm_in(&moved, 0.6, 1.0);
    assert!(
        body_x1 > body_x0 + 2.0,
        "the body slid: {body_x0} → {body_x1}"
    );
    let sword_moved = warm_in(&moved, 0.0, 0.45);
    assert!(
        (sword_moved.0 - sword_rest.0).abs() < 0.5 && sword_moved.1 == sword_rest.1,
        "the sword stayed: {sword_rest:?} → {sword_moved:?}"
    );

    // Edit the sword's material and save: its own folder changes, the body's does not.
    let blue = glam::Vec4::new(0.0, 0.0, 1.0, 1.0);
    {
        let (v, r) = h.state_mut();
        let d = &v.docs[group];
        let i = d.scene.parts[1].materials.start;
        let mut m = d.scene.materials[i].clone();
        m.vectors[cv::EMISSION_COLOR] = Some(blue);
        v.edit_material(r, i, m, "test sword");
        let written = v.save(group).unwrap();
        assert!(written.ends_with("sword/c00/model.numatb"), "{written:?}");
        assert!(!v.docs[group].is_modified());
    }
    let sword = smush_viewer::load::load_model(&model.join("sword/c00")).unwrap();
    assert_eq!(sword.materials[0].label, "sample_mat0");
    assert_eq!(sword.materials[0].vectors[cv::EMISSION_COLOR], Some(blue));
    assert_eq!(
        std::fs::read(model.join("body/c00/model.numatb")).unwrap(),
        body_numatb,
        "the body's materials are untouched"
    );
    let _ = std::fs::remove_dir_all(&root);
}
