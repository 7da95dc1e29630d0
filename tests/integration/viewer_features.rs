//! Viewer features behind the menus and prompts, driven through egui_kittest: closing with
//! unsaved changes, saving, the panel's parameter cleanup buttons, reload from disk and the
//! recent list. Dialogs (rfd) cannot run headless, so their code paths are called directly.
use crate::common::*;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::app::dialogs::Dialogs;
use smush_viewer::app::save::{JsonSaver, MaterialSaver};
use smush_viewer::app::state::Prompt;
use smush_viewer::app::{AppError, NoHost, Viewer};
use smush_viewer::load::sample_folder::SampleFolder;
use smush_viewer::render::Renderer;
use smush_viewer::scene::params::cv;
use smush_viewer::scene::{RenderPass, Scene};
use smush_viewer::shader_db::ShaderDatabase;
use std::path::{Path, PathBuf};
use std::time::Duration;

pub type State = (Viewer, SharedRenderer);

pub fn harness(make: impl FnOnce(&mut Renderer) -> Viewer) -> Harness<'static, State> {
    harness_on(renderer(), make)
}

/// [`harness`] on a renderer guard the test chose, e.g. `renderer().restoring(Shared::Lut)`
/// for a test that changes renderer-wide state through the panel.
pub fn harness_on(
    guard: SharedRenderer,
    make: impl FnOnce(&mut Renderer) -> Viewer,
) -> Harness<'static, State> {
    harness_sized(guard, [1000.0, 700.0], make)
}

/// [`harness_on`] in a window of `size` logical points.
pub fn harness_sized(
    mut guard: SharedRenderer,
    size: [f32; 2],
    make: impl FnOnce(&mut Renderer) -> Viewer,
) -> Harness<'static, State> {
    std::env::set_var("SMUSH_VIEWER_NO_STATE", "1");
    let mut viewer = make(&mut guard);
    viewer.options.settings.bloom = false;
    let mut h = Harness::builder().with_size(size).build_ui_state(
        |ui, s: &mut State| s.0.ui(ui, &mut s.1, &mut NoHost),
        (viewer, guard),
    );
    settle(&mut h);
    h
}

/// Runs frames until egui is idle; a background load keeps the spinner going, so this does not
/// insist on idleness (the assertions after it do the checking).
pub fn settle(h: &mut Harness<'_, State>) {
    let _ = h.try_run();
}

/// Steps until `done` holds (background loads, file events), failing after 10 s.
pub fn step_until(h: &mut Harness<'_, State>, what: &str, done: impl Fn(&Viewer) -> bool) {
    let held = wait_until(Duration::from_secs(10), || {
        done(&h.state().0) || {
            h.step();
            false
        }
    });
    assert!(held, "timed out: {what}");
    settle(h);
}

/// Scrolls the widget into its panel's view (the editor is taller than the window), clicks it.
pub fn click(h: &mut Harness<'_, State>, label: &str) {
    h.get_by_label(label).scroll_to_me();
    settle(h);
    h.get_by_label(label).click();
    settle(h);
}

/// Opens a combo box by its accessible name and picks `option` from its popup.
pub fn pick(h: &mut Harness<'_, State>, combo: &str, option: &str) {
    click(h, combo);
    h.get_all_by_label(option)
        .last()
        .unwrap_or_else(|| panic!("no option {option:?} in {combo}"))
        .click();
    settle(h);
}

/// The viewport's centre pixel, as last rendered.
pub fn center_pixel(r: &Renderer) -> [u8; 4] {
    let img = r.read_output().expect("read viewport");
    img.get_pixel(img.width() / 2, img.height() / 2).0
}

pub fn open(h: &mut Harness<'_, State>) {
    step_until(h, "the model loads", |v| {
        !v.is_loading() && !v.docs.is_empty()
    });
}

/// An edit of CustomVector3 of material 0 in the active document, as the panel makes it.
fn edit_cv3(h: &mut Harness<'_, State>, value: Vec4) {
    let s = h.state_mut();
    let mut m = s.0.docs[s.0.active].scene.materials[0].clone();
    m.vectors[cv::EMISSION_COLOR] = Some(value);
    s.0.edit_material(&mut s.1, 0, m, "test");
    settle(h);
}

fn cv3(v: &Viewer, doc: usize) -> Option<Vec4> {
    v.docs[doc].scene.materials[0].vectors[cv::EMISSION_COLOR]
}

/// Sends the window's close button and runs one frame; the viewport commands of that frame.
fn request_close(h: &mut Harness<'_, State>) -> Vec<egui::ViewportCommand> {
    h.input_mut()
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .events
        .push(egui::ViewportEvent::Close);
    h.step();
    root_commands(h)
}

fn root_commands(h: &Harness<'_, State>) -> Vec<egui::ViewportCommand> {
    h.output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map(|o| o.commands.clone())
        .unwrap_or_default()
}

pub fn one_quad() -> Scene {
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "glow", RenderPass::Opaque, [200, 200, 200], 255);
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(4.0));
    scene
}

/// The file dialogs, answered by the test; `asked` counts the questions.
#[derive(Default, Clone)]
pub struct Answers {
    pub files: Option<Vec<PathBuf>>,
    /// The answer to "open one file" (a LUT).
    pub file: Option<PathBuf>,
    pub folder: Option<PathBuf>,
    pub save: Option<PathBuf>,
    pub asked: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl Answers {
    pub fn saving_to(path: PathBuf) -> Self {
        Answers {
            save: Some(path),
            ..Answers::default()
        }
    }

    pub fn asked(&self) -> usize {
        self.asked.load(std::sync::atomic::Ordering::Relaxed)
    }

    fn ask(&self) {
        self.asked
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }
}

impl Dialogs for Answers {
    fn open_files(&self) -> Option<Vec<PathBuf>> {
        self.ask();
        self.files.clone()
    }
    fn open_folder(&self) -> Option<PathBuf> {
        self.ask();
        self.folder.clone()
    }
    fn open_file(&self, _: &str, _: &[&str]) -> Option<PathBuf> {
        self.ask();
        self.file.clone()
    }
    fn save_file(&self, _: &str, _: &str, _: &str) -> Option<PathBuf> {
        self.ask();
        self.save.clone()
    }
}

fn saved_json_cv3(path: &Path) -> Option<Vec4> {
    let data = smush_viewer::load::matl_json::read_json(path).unwrap();
    let m = smush_viewer::load::matl_json::from_entry(&data.entries[0]);
    m.vectors[cv::EMISSION_COLOR]
}

#[test]
fn close_with_unsaved_changes_prompts_and_save_all_then_closes() {
    let dir = temp_dir("close_prompt");
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    h.state_mut().0.dialogs = Box::new(Answers::saving_to(dir.join("demo.materials.json")));

    // Nothing edited: the close goes through at once.
    let cmds = request_close(&mut h);
    assert!(
        !cmds.contains(&egui::ViewportCommand::CancelClose),
        "{cmds:?}"
    );
    assert_eq!(h.state().0.prompt, None);
    settle(&mut h);

    // Edited: the close is cancelled and the prompt asks.
    let edited = Vec4::new(0.5, 0.25, 0.125, 1.0);
    edit_cv3(&mut h, edited);
    assert!(h.state().0.any_modified());
    let cmds = request_close(&mut h);
    assert!(
        cmds.contains(&egui::ViewportCommand::CancelClose),
        "{cmds:?}"
    );
    assert_eq!(h.state().0.prompt, Some(Prompt::Close));
    settle(&mut h);

    // Cancel keeps the window and the edits.
    h.get_by_label("Cancel").click();
    h.step();
    assert!(!root_commands(&h).contains(&egui::ViewportCommand::Close));
    assert_eq!(h.state().0.prompt, None);
    assert!(h.state().0.any_modified());
    settle(&mut h);

    // Ask again, then "Save all and close": written, unmodified, and the window closes.
    request_close(&mut h);
    assert_eq!(h.state().0.prompt, Some(Prompt::Close));
    settle(&mut h);
    h.get_by_label("Save all and close").click();
    h.step();
    let cmds = root_commands(&h);
    assert!(cmds.contains(&egui::ViewportCommand::Close), "{cmds:?}");
    let v = &h.state().0;
    assert_eq!(v.prompt, None);
    assert!(v.close_confirmed);
    assert!(!v.any_modified(), "saved before closing");
    assert_eq!(
        saved_json_cv3(&dir.join("demo.materials.json")),
        Some(edited)
    );
    // Once confirmed, the close is not stopped again.
    let cmds = request_close(&mut h);
    assert!(
        !cmds.contains(&egui::ViewportCommand::CancelClose),
        "{cmds:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn close_without_saving_closes_and_writes_nothing() {
    let dir = temp_dir("close_nosave");
    let mut h = harness(|r| Viewer::with_scene(r, one_quad()));
    h.state_mut().0.dialogs = Box::new(Answers::saving_to(dir.join("demo.materials.json")));
    edit_cv3(&mut h, Vec4::new(0.5, 0.5, 0.5, 1.0));
    request_close(&mut h);
    assert_eq!(h.state().0.prompt, Some(Prompt::Close));
    settle(&mut h);
    h.get_by_label("Close without saving").click();
    h.step();
    assert!(root_commands(&h).contains(&egui::ViewportCommand::Close));
    assert!(h.state().0.close_confirmed);
    assert!(h.state().0.any_modified(), "the edits were not saved");
    assert!(!dir.join("demo.materials.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ctrl_s_on_a_glb_writes_its_materials_json_and_clears_the_marker() {
    let dir = temp_dir("save_glb");
    let path = dir.join("plain.glb");
    crate::gltf_import::write_glb(&path, crate::gltf_import::OPAQUE_MATERIAL);
    let p = path.clone();
    let mut h = harness(move |r| Viewer::new(r, &[p]));
    open(&mut h);
    let title = |h: &Harness<'_, State>| h.state().0.title();
    assert_eq!(title(&h), "plain.glb — smush-viewer");
    let edited = Vec4::new(0.75, 0.5, 0.25, 1.0);
    edit_cv3(&mut h, edited);
    assert!(h.state().0.docs[0].is_modified());
    // Issue 28 item 7: the window title names the document and its unsaved state.
    assert_eq!(title(&h), "plain.glb * — smush-viewer");
    h.run();
    assert_eq!(h.state().0.sent_title(), "plain.glb * — smush-viewer");
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    settle(&mut h);
    assert_eq!(title(&h), "plain.glb — smush-viewer");
    let json = dir.join("plain.materials.json");
    let v = &h.state().0;
    assert!(!v.docs[0].is_modified(), "status: {}", v.status);
    assert!(v.status.contains("plain.materials.json"), "{}", v.status);
    assert_eq!(saved_json_cv3(&json), Some(edited));
    // Opening the model again applies the saved JSON.
    let back = smush_viewer::app::document::load_scene(&path).unwrap();
    assert_eq!(back.materials[0].vectors[cv::EMISSION_COLOR], Some(edited));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn save_all_on_a_model_folder_writes_numatb_and_a_backup_and_reloads_edited() {
    let dir = temp_dir("save_folder");
    SampleFolder::new(1, 1).unwrap().write(&dir).unwrap();
    let original = std::fs::read(dir.join("model.numatb")).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    assert_eq!(
        cv3(&h.state().0, 0),
        Some(smush_viewer::load::sample_folder::emission_for(
            SampleFolder::color(0)
        ))
    );
    let edited = Vec4::new(0.1, 0.9, 0.3, 1.0);
    edit_cv3(&mut h, edited);
    h.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::S,
    );
    settle(&mut h);
    assert!(!h.state().0.any_modified(), "{}", h.state().0.status);
    assert!(h.state().0.status.contains("model.numatb"));
    assert_eq!(
        std::fs::read(dir.join("model.numatb.bak")).unwrap(),
        original
    );
    assert!(
        !dir.join("materials.json").exists(),
        "a folder saves its numatb"
    );
    let back = smush_viewer::load::load_model(&dir).unwrap();
    assert_eq!(back.materials[0].vectors[cv::EMISSION_COLOR], Some(edited));
    // Our own write is no reload; an explicit reload shows the saved value.
    assert_eq!(h.state().0.prompt, None);
    h.state_mut().0.reload(0);
    open(&mut h);
    assert_eq!(cv3(&h.state().0, 0), Some(edited));
    assert!(!h.state().0.docs[0].is_modified());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn add_missing_and_remove_unused_follow_the_shader_database() {
    let mut scene = one_quad();
    let program = ShaderDatabase::get()
        .program(&scene.materials[0].shader.program)
        .cloned()
        .unwrap();
    let m = &mut scene.materials[0];
    // Missing one parameter the program reads, holding one vector and one float it never reads.
    assert!(program.reads_vector(cv::EMISSION_COLOR));
    m.vectors[cv::EMISSION_COLOR] = None;
    let unread_v = (0..m.vectors.len())
        .find(|&i| !program.reads_vector(i))
        .unwrap();
    let unread_f = (0..m.floats.len())
        .find(|&i| !program.reads_float(i))
        .unwrap();
    m.vectors[unread_v] = Some(Vec4::new(0.1, 0.2, 0.3, 0.4));
    m.floats[unread_f] = Some(0.5);
    let before = m.clone();
    let mut h = harness(move |r| Viewer::with_scene(r, scene));
    h.get_by_label_contains("glow").click();
    settle(&mut h);

    h.get_by_label("Add missing required").click();
    settle(&mut h);
    let added = h.state().0.docs[0].scene.materials[0].clone();
    assert_every_read_parameter_added(&added, &before, &program, unread_f);
    assert_eq!(
        added.vectors[unread_v], before.vectors[unread_v],
        "adding keeps extras"
    );
    assert_eq!(h.state().0.history.undo_len(), 1);

    h.get_by_label("Remove unused").click();
    settle(&mut h);
    let cleaned = h.state().0.docs[0].scene.materials[0].clone();
    for i in 0..cleaned.vectors.len() {
        assert_eq!(
            cleaned.vectors[i].is_some(),
            program.reads_vector(i),
            "CustomVector{i}"
        );
    }
    for i in 0..cleaned.floats.len() {
        assert_eq!(
            cleaned.floats[i].is_some(),
            program.reads_float(i),
            "CustomFloat{i}"
        );
    }
    assert_eq!(cleaned.vectors[unread_v], None);
    assert_eq!(cleaned.floats[unread_f], None);
    // What stays is what "add missing" gave.
    assert_eq!(
        cleaned.vectors[cv::EMISSION_COLOR],
        added.vectors[cv::EMISSION_COLOR]
    );
    assert_eq!(h.state().0.history.undo_len(), 2);
    assert_no_gpu_errors(&h.state().1);
}

/// After "add missing": every parameter the program reads is there, and what the material had
/// (also the float it never reads, `unread_f`) is unchanged.
fn assert_every_read_parameter_added(
    added: &smush_viewer::scene::Material,
    before: &smush_viewer::scene::Material,
    program: &smush_viewer::shader_db::Program,
    unread_f: usize,
) {
    for i in 0..added.vectors.len() {
        if program.reads_vector(i) {
            assert!(
                added.vectors[i].is_some(),
                "CustomVector{i} is read but missing"
            );
        }
        if before.vectors[i].is_some() {
            assert_eq!(
                added.vectors[i], before.vectors[i],
                "CustomVector{i} changed"
            );
        }
    }
    for i in 0..added.floats.len() {
        assert_eq!(
            added.floats[i].is_some(),
            program.reads_float(i) || i == unread_f
        );
    }
    for i in 0..added.booleans.len() {
        assert_eq!(added.booleans[i].is_some(), program.reads_boolean(i));
    }
    for i in 0..added.textures.len() {
        assert_eq!(
            added.textures[i].is_some(),
            program.reads_texture(i),
            "texture {i}"
        );
    }
}

#[test]
fn the_file_watcher_reports_a_file_again_only_when_its_content_changed() {
    use smush_viewer::app::watch::FileWatcher;
    let dir = temp_dir("watch_content");
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    std::fs::write(&a, "1").unwrap();
    let mut w = FileWatcher::new().unwrap();
    w.watch(&a).unwrap();
    let mut seen: Vec<PathBuf> = Vec::new();
    let reported = |w: &mut FileWatcher, seen: &mut Vec<PathBuf>, p: &Path| {
        wait_until(Duration::from_secs(10), || {
            seen.extend(w.changed());
            seen.iter().any(|s| s == p)
        })
    };
    std::fs::write(&a, "2").unwrap();
    assert!(reported(&mut w, &mut seen, &a), "a change is reported");
    seen.clear();
    // The same bytes again (what the late events of one save look like), then another file:
    // events arrive in order, so when b's is in, a's was delivered and dropped.
    std::fs::write(&a, "2").unwrap();
    std::fs::write(&b, "x").unwrap();
    assert!(reported(&mut w, &mut seen, &b));
    assert!(
        !seen.contains(&a),
        "unchanged content was reported: {seen:?}"
    );
    seen.clear();
    std::fs::write(&a, "3").unwrap();
    assert!(reported(&mut w, &mut seen, &a), "a real change is reported");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_model_changed_on_disk_reloads_or_asks_when_edited() {
    let dir = temp_dir("reload_disk");
    SampleFolder::new(1, 1).unwrap().write(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    let mut on_disk = smush_viewer::load::load_model(&dir).unwrap().materials;

    // Unedited: another program rewrites the numatb, and the scene follows.
    let outside = Vec4::new(0.2, 0.4, 0.6, 1.0);
    on_disk[0].vectors[cv::EMISSION_COLOR] = Some(outside);
    JsonSaver.save(Some(&dir), &on_disk, &[], &[]).unwrap();
    step_until(&mut h, "the reload", |v| {
        !v.is_loading() && cv3(v, 0) == Some(outside)
    });
    assert_eq!(h.state().0.prompt, None);
    assert!(!h.state().0.docs[0].is_modified());

    // Edited at once: late events of that same write (an atomic save raises several) find
    // the content already loaded and ask nothing; a change on disk asks instead of dropping
    // the edits.
    let mine = Vec4::new(0.9, 0.1, 0.1, 1.0);
    edit_cv3(&mut h, mine);
    on_disk[0].vectors[cv::EMISSION_COLOR] = Some(Vec4::new(0.3, 0.3, 0.3, 1.0));
    JsonSaver.save(Some(&dir), &on_disk, &[], &[]).unwrap();
    step_until(&mut h, "the reload prompt", |v| v.prompt.is_some());
    assert!(
        matches!(&h.state().0.prompt, Some(Prompt::Reload { doc: 0, .. })),
        "{:?}",
        h.state().0.prompt
    );
    assert_eq!(
        cv3(&h.state().0, 0),
        Some(mine),
        "the edits are kept while asking"
    );
    h.get_by_label("Keep my edits").click();
    settle(&mut h);
    assert_eq!(h.state().0.prompt, None);
    assert_eq!(cv3(&h.state().0, 0), Some(mine));
    assert!(h.state().0.docs[0].is_modified());

    // Asked again, "Reload" drops the edits for what is on disk.
    let theirs = Vec4::new(0.7, 0.6, 0.5, 1.0);
    on_disk[0].vectors[cv::EMISSION_COLOR] = Some(theirs);
    JsonSaver.save(Some(&dir), &on_disk, &[], &[]).unwrap();
    step_until(&mut h, "the second prompt", |v| v.prompt.is_some());
    h.get_by_label("Reload (drop my edits)").click();
    settle(&mut h);
    step_until(&mut h, "the reload", |v| {
        !v.is_loading() && cv3(v, 0) == Some(theirs)
    });
    assert!(!h.state().0.docs[0].is_modified());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_recent_list_records_opened_files_newest_first_once() {
    let dir = temp_dir("recent");
    let a = dir.join("a.glb");
    let b = dir.join("b.glb");
    crate::gltf_import::write_glb(&a, crate::gltf_import::OPAQUE_MATERIAL);
    crate::gltf_import::write_glb(&b, crate::gltf_import::OPAQUE_MATERIAL);
    let first = a.clone();
    let mut h = harness(move |r| Viewer::new(r, &[first]));
    assert_eq!(h.state().0.recent.first(), Some(&a));
    h.state_mut().0.open(&b);
    h.state_mut().0.open(&a);
    step_until(&mut h, "both load", |v| {
        !v.is_loading() && v.docs.len() == 2
    });
    let recent = &h.state().0.recent;
    assert_eq!(recent.iter().filter(|p| **p == a).count(), 1, "{recent:?}");
    assert_eq!(&recent[..2], &[a.clone(), b.clone()], "newest first");
    let _ = std::fs::remove_dir_all(&dir);
}

/// File → Recent keeps absolute paths (a relative one means nothing once the viewer starts
/// elsewhere) and drops an open that failed.
#[test]
fn the_recent_list_keeps_absolute_paths_and_drops_failed_opens() {
    let rel = PathBuf::from("target").join(format!("recent_rel_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&rel);
    std::fs::create_dir_all(&rel).unwrap();
    let a = rel.join("a.glb");
    crate::gltf_import::write_glb(&a, crate::gltf_import::OPAQUE_MATERIAL);
    let missing = rel.join("missing.glb");
    let (a2, m2) = (a.clone(), missing.clone());
    let mut h = harness(move |r| Viewer::new(r, &[a2, m2]));
    step_until(&mut h, "the good file opens and the bad one fails", |v| {
        !v.is_loading() && v.docs.len() == 1
    });
    let recent = h.state().0.recent.clone();
    let abs = std::fs::canonicalize(&a).unwrap();
    assert!(abs.is_absolute());
    assert_eq!(recent.first(), Some(&abs), "{recent:?}");
    assert!(
        !recent.iter().any(|p| p.ends_with("missing.glb")),
        "a failed open is not kept: {recent:?}"
    );
    let _ = std::fs::remove_dir_all(&rel);
}

/// A change on disk wakes the window by itself: no input is needed for the reload to run.
#[test]
fn a_file_change_requests_a_repaint_without_input() {
    let dir = temp_dir("wake_on_change");
    SampleFolder::new(1, 1).unwrap().write(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    settle(&mut h);
    assert!(!h.ctx.has_requested_repaint(), "idle after settling");
    let mut on_disk = smush_viewer::load::load_model(&dir).unwrap().materials;
    on_disk[0].vectors[cv::EMISSION_COLOR] = Some(Vec4::new(0.1, 0.2, 0.3, 1.0));
    JsonSaver.save(Some(&dir), &on_disk, &[], &[]).unwrap();
    assert!(
        wait_until(Duration::from_secs(10), || h.ctx.has_requested_repaint()),
        "the watcher asked for a frame"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A texture the folder lacks: the load warning and `check`'s finding reach the Messages
/// window (opened from the status bar), and the material gets a (!) marker whose tooltip names
/// the finding.
#[test]
fn messages_list_load_warnings_and_findings_and_mark_the_material() {
    use smush_viewer::app::messages::Level;
    use ssbh_data::matl_data::ParamId;
    let dir = temp_dir("messages");
    let mut s = SampleFolder::new(1, 1).unwrap();
    s.matl.entries[0]
        .textures
        .iter_mut()
        .find(|t| t.param_id == ParamId::Texture0)
        .unwrap()
        .data = "no_such_texture".into();
    s.write(&dir).unwrap();
    let d = dir.clone();
    let mut h = harness(move |r| Viewer::new(r, &[d]));
    open(&mut h);
    step_until(&mut h, "check's findings arrive", |v| {
        !v.docs[0].findings.is_empty()
    });
    settle(&mut h);
    let v = &h.state().0;
    let list = &v.messages.list;
    assert!(
        list.iter()
            .any(|m| m.level == Level::Warning && m.text.contains("no_such_texture")),
        "the load warning: {list:?}"
    );
    assert!(
        list.iter()
            .any(|m| m.level == Level::Error && m.text.contains("[missing-texture]")),
        "the finding: {list:?}"
    );
    assert_eq!(v.docs[0].material_findings(0).len(), 1);
    let marker = h.get_by_label_contains("(!) sample_mat0");
    marker.hover();
    settle(&mut h);
    assert!(
        h.query_by_label_contains("[missing-texture]").is_some(),
        "tooltip"
    );
    h.hover_at(egui::pos2(600.0, 300.0));
    settle(&mut h);
    assert!(
        h.query_by_label("Clear").is_none(),
        "the window starts closed"
    );
    h.get_by_label_contains("Messages:").click();
    settle(&mut h);
    assert!(h.query_by_label("Clear").is_some(), "the window opened");
    assert!(
        h.query_all_by_label_contains("[missing-texture]").count() >= 1,
        "the window lists the finding"
    );
    h.get_by_label("Clear").click();
    settle(&mut h);
    assert!(h.state().0.messages.list.is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

/// File → Open path, the way in where the platform dialog cannot open (no XDG portal): a typed
/// folder opens; a path that does not exist is reported and opens nothing.
#[test]
fn a_typed_path_opens_from_the_file_menu() {
    let dir = temp_dir("open_path");
    SampleFolder::new(1, 1).unwrap().write(&dir).unwrap();
    let mut h = harness(|r| Viewer::new(r, &[]));
    settle(&mut h);
    assert_eq!(h.state().0.docs.len(), 1, "the demo");
    let typed = |h: &mut Harness<'_, State>, text: &str| {
        click(h, "File");
        h.get_by_label("Path to open").focus();
        settle(h);
        h.get_by_label("Path to open").type_text(text);
        settle(h);
        click(h, "Open");
    };
    typed(&mut h, &dir.join("nothing_here").display().to_string());
    assert!(
        h.state().0.status.starts_with("no such file or folder"),
        "{}",
        h.state().0.status
    );
    assert_eq!(h.state().0.docs.len(), 1);
    h.state_mut().0.open_path.clear();
    typed(&mut h, &dir.display().to_string());
    step_until(&mut h, "the typed folder opens", |v| {
        !v.is_loading() && v.docs.len() == 2
    });
    assert_eq!(h.state().0.docs[1].path.as_deref(), Some(dir.as_path()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_prm_converters_edit_customvector47_and_draw_their_labels() {
    let mut scene = one_quad();
    scene.materials[0].vectors[cv::CONSTANT_PRM] = Some(Vec4::new(0.0, 0.25, 1.0, 0.2));
    let mut h = harness(move |r| Viewer::with_scene(r, scene));
    h.get_by_label_contains("glow").click();
    settle(&mut h);
    click(&mut h, "Converters");
    // Its rows into view (the editor is taller than the window).
    h.get_by_label("Converters").scroll_to_me();
    settle(&mut h);
    // Drawing the open section and its tooltips needs every glyph in egui's fonts.
    for i in 0..2 {
        h.get_all_by_label("to specular").nth(i).unwrap().hover();
        settle(&mut h);
    }
    h.get_by_label("square").hover();
    settle(&mut h);
    h.get_by_label("square root").hover();
    settle(&mut h);
    assert!(
        h.query_by_label_contains("√r").is_some(),
        "the tooltip is drawn"
    );
    h.get_by_label("square root").click();
    settle(&mut h);
    let prm = h.state().0.docs[0].scene.materials[0].vectors[cv::CONSTANT_PRM].unwrap();
    assert!((prm.y - 0.5).abs() < 1e-6, "sqrt(0.25): {prm}");
    assert_eq!(
        (prm.x, prm.z, prm.w),
        (0.0, 1.0, 0.2),
        "only roughness changed"
    );
    h.get_by_label("square").click();
    settle(&mut h);
    let prm = h.state().0.docs[0].scene.materials[0].vectors[cv::CONSTANT_PRM].unwrap();
    assert!((prm.y - 0.25).abs() < 1e-6, "0.5²: {prm}");
}

/// A file dropped from the desktop, as a windowing integration hands it to egui.
#[derive(Debug)]
pub struct Dropped(pub PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn dropping_a_file_on_the_window_opens_it() {
    let dir = temp_dir("drop");
    let a = dir.join("dropped.glb");
    crate::gltf_import::write_glb(&a, crate::gltf_import::OPAQUE_MATERIAL);
    let mut h = harness(|r| Viewer::with_scene(r, Scene::default()));
    let before = h.state().0.docs.len();
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(a.clone())));
    step_until(&mut h, "the dropped model loads", |v| {
        !v.is_loading() && v.docs.len() == before + 1
    });
    let v = &h.state().0;
    assert_eq!(v.docs.last().and_then(|d| d.path.clone()), Some(a.clone()));
    assert!(v
        .docs
        .last()
        .is_some_and(|d| d.scene.material("plain").is_some()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn viewport_screenshot_uses_the_chosen_size_and_transparent_background() {
    let dir = temp_dir("shot");
    let mut h = harness(|r| Viewer::new(r, &[]));
    let s = h.state_mut();
    s.0.options.shot_width = 96;
    s.0.options.shot_height = 40;
    s.0.options.shot_transparent = true;
    let path = dir.join("shot.png");
    smush_viewer::app::viewport::screenshot(&mut s.0, &mut s.1, &path).expect("screenshot");
    let img = image::open(&path).expect("png").to_rgba8();
    assert_eq!(img.dimensions(), (96, 40), "the chosen size");
    assert_eq!(img.get_pixel(0, 0)[3], 0, "transparent background");
    assert!(img.pixels().any(|p| p[3] == 255), "the demo scene is drawn");
    s.0.options.shot_transparent = false;
    smush_viewer::app::viewport::screenshot(&mut s.0, &mut s.1, &path).expect("screenshot");
    assert_eq!(
        image::open(&path).expect("png").to_rgba8().get_pixel(0, 0)[3],
        255,
        "opaque background"
    );
    // A folder that does not exist: the typed error names the file, nothing panics.
    let bad = dir.join("missing").join("shot.png");
    let e = smush_viewer::app::viewport::screenshot(&mut s.0, &mut s.1, &bad).unwrap_err();
    assert!(
        matches!(&e, AppError::Image { path, .. } if *path == bad),
        "{e:?}"
    );
    assert!(e.to_string().contains("shot.png"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn viewer_errors_without_a_document_or_a_model_folder_are_typed() {
    let mut h = harness(|r| Viewer::with_scene(r, Scene::default()));
    let s = h.state_mut();
    s.0.docs.clear();
    let path = temp_dir("no_doc").join("shot.png");
    let e = smush_viewer::app::viewport::screenshot(&mut s.0, &mut s.1, &path).unwrap_err();
    assert!(matches!(e, AppError::NothingToScreenshot), "{e:?}");
    assert!(!path.exists());
    let e = s.0.save(3).unwrap_err();
    assert!(matches!(e, AppError::NoDocument(3)), "{e:?}");
    // A rename in a model that is not a model folder: refused, nothing written.
    let dir = temp_dir("rename_json");
    let m = smush_viewer::load::demo::pbr_material(
        &mut Scene::default(),
        "a",
        smush_viewer::shader_db::known::PBR,
        RenderPass::Opaque,
        [1, 2, 3, 255],
        [0.0, 0.5, 1.0, 0.0],
    );
    let renames = [("a".to_string(), "b".to_string())];
    let e = JsonSaver
        .save(Some(&dir), &[m], &renames, &renames)
        .unwrap_err();
    assert!(matches!(e, AppError::RenameNeedsModelFolder), "{e:?}");
    assert!(!dir.join("materials.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
