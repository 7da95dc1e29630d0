//! The viewer's state and its frame: menus, panels, viewport, shortcuts, loading, reloading
//! and the unsaved-changes prompt. Free of eframe so tests drive it with egui_kittest.
use super::camera::OrbitCamera;
use super::document::{load_group, load_scene, Document, Layout};
use super::history::History;
use super::material_panel::MaterialPanel;
use super::save::{JsonSaver, MaterialSaver};
use super::settings_panel::ViewOptions;
use super::watch::FileWatcher;
use super::AppError;
use crate::render::Renderer;
use crate::scene::{Material, Scene};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};

/// Shows the renderer's output in egui. eframe registers it as a native texture; a test
/// harness without a window returns `None` and reads the renderer's output instead.
pub trait ViewportHost {
    fn texture(&mut self, renderer: &Renderer) -> Option<egui::TextureId>;
}

/// No window: the viewport is still rendered, only not shown.
pub struct NoHost;

impl ViewportHost for NoHost {
    fn texture(&mut self, _: &Renderer) -> Option<egui::TextureId> {
        None
    }
}

/// A question the user must answer before something happens.
#[derive(Debug, Clone, PartialEq)]
pub enum Prompt {
    /// The window was asked to close with unsaved changes.
    Close,
    /// A file of document `doc` changed on disk while it has unsaved edits.
    Reload { doc: usize, file: PathBuf },
}

/// The side panels' default widths (logical points, margins and scroll bars come on top): the
/// viewport gets two thirds of a 1280-px window.
pub const MATERIALS_WIDTH: f32 = 236.0;
pub const SETTINGS_WIDTH: f32 = 172.0;

/// The most models one directory opens at once.
pub const MAX_OPENED: usize = 16;

pub struct Viewer {
    pub docs: Vec<Document>,
    pub active: usize,
    pub camera: OrbitCamera,
    pub options: ViewOptions,
    pub panel: MaterialPanel,
    pub history: History,
    pub recent: Vec<PathBuf>,
    pub status: String,
    pub prompt: Option<Prompt>,
    /// Set once the user agreed to close (or nothing was unsaved).
    pub close_confirmed: bool,
    /// Frames the viewport has rendered.
    pub frames_rendered: u64,
    /// The viewport needs a new frame (camera, edit, size, settings).
    pub redraw: bool,
    pub saver: Box<dyn MaterialSaver>,
    /// Open / save dialogs (rfd in the window; tests answer with their own paths).
    pub dialogs: Box<dyn super::dialogs::Dialogs>,
    /// `--shader-dir` hot reload, when asked for.
    pub shader_reload: Option<super::shader_reload::ShaderReload>,
    /// The last "Profile frame" of the settings panel, shown there until the next one.
    pub profile: Option<crate::render::FrameProfile>,
    /// Whether the material panel (left) and the render settings panel (right) are open
    /// (View menu; dragging a panel's edge closed works too).
    pub show_materials: bool,
    pub show_settings: bool,
    /// Load warnings, check findings, saves and shader reloads (the Messages window).
    pub messages: super::messages::Messages,
    /// `check` running on the folders of opened models: (folder, its report).
    checking: Vec<(PathBuf, Receiver<crate::validate::check::CheckReport>)>,
    /// Models loading on worker threads: the document's path and the result.
    loading: Vec<(PathBuf, Receiver<crate::Result<Scene>>)>,
    /// Animations asked for (menu, drop, timeline) and opened at the next frame.
    pending_animation: Option<PathBuf>,
    /// The frame the pending animation opens at (`view --anim FILE --frame N`).
    pending_frame: Option<f32>,
    /// The window title last sent (sent again only when it changes).
    window_title: String,
    /// Help → Device info is open.
    pub show_device_info: bool,
    watcher: Option<FileWatcher>,
    /// The text of File → Open path.
    pub open_path: String,
    /// The stage render folder lighting the viewport ([`Viewer::open_stage`]), if one.
    pub stage: Option<PathBuf>,
    /// Whether the watcher wakes the window yet (set at the first frame).
    waker_set: bool,
    /// Files this process just wrote, with when: their change events are not reloads.
    written: Vec<(PathBuf, std::time::Instant)>,
    last_size: (u32, u32),
}

impl Viewer {
    /// With no inputs, the built-in demo scene; otherwise each input loads in the background.
    /// Anti-aliasing starts at the adapter's default (FXAA on lavapipe, 4× MSAA on a GPU:
    /// `scene::AntiAliasing::default_for`); [`Viewer::with_scene`] keeps 4× MSAA.
    pub fn new(renderer: &mut Renderer, inputs: &[PathBuf]) -> Self {
        let mut v = Viewer::empty();
        crate::scene::AntiAliasing::default_for(renderer.context().is_software())
            .apply(&mut v.options.settings);
        if inputs.is_empty() {
            v.add_document(renderer, None, crate::load::demo::demo_scene());
        }
        for p in inputs {
            v.open(p);
        }
        v
    }

    /// A viewer of one scene already in memory (tests, benchmarks).
    pub fn with_scene(renderer: &mut Renderer, scene: Scene) -> Self {
        let mut v = Viewer::empty();
        v.add_document(renderer, None, scene);
        v
    }

    fn empty() -> Self {
        Viewer {
            docs: Vec::new(),
            active: 0,
            camera: OrbitCamera::default(),
            options: ViewOptions::default(),
            panel: MaterialPanel::default(),
            history: History::default(),
            recent: super::recent::load(),
            status: String::new(),
            prompt: None,
            close_confirmed: false,
            frames_rendered: 0,
            redraw: true,
            saver: Box::new(JsonSaver),
            dialogs: Box::new(super::dialogs::RfdDialogs),
            shader_reload: None,
            profile: None,
            show_materials: true,
            show_settings: true,
            messages: Default::default(),
            checking: Vec::new(),
            loading: Vec::new(),
            pending_animation: None,
            pending_frame: None,
            window_title: String::new(),
            show_device_info: false,
            watcher: FileWatcher::new().ok(),
            waker_set: false,
            open_path: String::new(),
            stage: None,
            written: Vec::new(),
            last_size: (0, 0),
        }
    }

    pub fn doc(&self) -> Option<&Document> {
        self.docs.get(self.active)
    }

    /// Starts loading a model on a worker thread; the window keeps drawing meanwhile. A
    /// directory holding several models (a fighter's folder: body, weapons, effects) opens one
    /// document per costume slot, its folders drawn together as one scene (`c00`: body +
    /// weapons; `load::scene_group`), and a folder not named like a slot as its own; they are
    /// picked in the menu bar (the first [`MAX_OPENED`]).
    /// Recent files get the path (absolute) at once, and lose it again if it fails to open.
    pub fn open(&mut self, path: &Path) {
        self.open_as(path, true);
    }

    fn open_as(&mut self, path: &Path, remember: bool) {
        if let Some(groups) = super::document::scene_groups(path) {
            for g in groups.iter().take(MAX_OPENED) {
                match g.as_slice() {
                    [one] => self.open_as(one, false),
                    several => self.open_group(several),
                }
            }
            let models: usize = groups.iter().map(Vec::len).sum();
            self.status = format!(
                "loading {} of the {} scenes ({models} models) in {} …",
                groups.len().min(MAX_OPENED),
                groups.len(),
                path.display()
            );
            if remember {
                self.remember(path);
            }
            return;
        }
        let p = path.to_path_buf();
        self.load_in_background(path, move || load_scene(&p));
        self.status = format!("loading {} …", path.display());
        if remember {
            self.remember(path);
        }
    }

    /// Starts loading model folders `dirs` as one scene (the first names the document).
    pub fn open_group(&mut self, dirs: &[PathBuf]) {
        let Some(first) = dirs.first() else { return };
        let all = dirs.to_vec();
        self.load_in_background(first, move || load_group(&all));
        self.status = format!("loading {} folders as one scene …", dirs.len());
    }

    /// Runs `load` on a worker thread; its scene opens as document `path` when it arrives.
    fn load_in_background(
        &mut self,
        path: &Path,
        load: impl FnOnce() -> crate::Result<Scene> + Send + 'static,
    ) {
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            let _ = tx.send(load());
        });
        self.loading.push((path.to_path_buf(), rx));
    }

    /// Puts `path` first in File → Recent, absolute (a relative path means nothing once the
    /// viewer starts elsewhere), once.
    fn remember(&mut self, path: &Path) {
        let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        self.recent.retain(|r| *r != path);
        self.recent.insert(0, path);
        self.recent.truncate(10);
        super::recent::save(&self.recent);
    }

    /// Takes `path` out of File → Recent (it failed to open).
    fn forget(&mut self, path: &Path) {
        let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        let before = self.recent.len();
        self.recent.retain(|r| *r != path);
        if self.recent.len() != before {
            super::recent::save(&self.recent);
        }
    }

    pub fn is_loading(&self) -> bool {
        !self.loading.is_empty()
    }

    fn add_document(&mut self, renderer: &mut Renderer, path: Option<PathBuf>, mut scene: Scene) {
        // A reload (the watcher, or opening the path again) keeps the light sets chosen.
        if let Some(old) = path
            .as_ref()
            .and_then(|p| self.docs.iter().find(|d| d.path.as_ref() == Some(p)))
        {
            super::stage::keep_light_sets(&old.scene, &mut scene);
        }
        let warnings = scene.warnings.len();
        let doc = Document::new(path.clone(), scene, renderer);
        let warnings = warnings + doc.gpu.warnings.len();
        let title = doc.title();
        for w in doc.scene.warnings.iter().chain(&doc.gpu.warnings) {
            self.messages
                .push(super::messages::Level::Warning, &title, w.clone());
        }
        // `check` in the background: its findings reach the Messages window and the `(!)` markers.
        for dir in doc.folders() {
            if crate::load::model_folder::is_model_folder(&dir) {
                let (tx, rx) = channel();
                let d = dir.clone();
                std::thread::spawn(move || {
                    let _ = tx.send(crate::validate::check_path(&d));
                });
                self.checking.push((dir, rx));
            }
        }
        self.status = format!(
            "opened {}{}",
            doc.title(),
            if warnings > 0 {
                format!(" ({})", super::messages::count(warnings, "warning"))
            } else {
                String::new()
            }
        );
        if let Some(w) = self.watcher.as_mut() {
            for p in doc.folders() {
                if let Err(e) = w.watch(&p) {
                    log::warn!("not watching {}: {e}", p.display());
                }
            }
        }
        // Reopening a path (or a scene of folders) replaces its document.
        let group = !doc.scene.parts.is_empty();
        let existing = path.as_ref().and_then(|p| {
            self.docs
                .iter()
                .position(|d| d.path.as_ref() == Some(p) && d.scene.parts.is_empty() != group)
        });
        let index = match existing {
            Some(i) => {
                self.docs[i] = doc;
                self.history.forget_doc(i);
                i
            }
            None => {
                self.docs.push(doc);
                self.docs.len() - 1
            }
        };
        if existing.is_none() || index == self.active {
            self.active = index;
            self.camera.set_bounds(self.docs[index].scene.bounds());
            self.panel.selected = None;
        }
        self.redraw = true;
    }

    /// Opens finished loads in the order they were asked for (the slots of a folder as
    /// c00, c01, …, whichever thread finishes first): a load waits for the ones before it.
    fn poll_loading(&mut self, renderer: &mut Renderer) {
        while let Some((_, rx)) = self.loading.first() {
            let r = match rx.try_recv() {
                Ok(r) => r,
                Err(std::sync::mpsc::TryRecvError::Empty) => break,
                Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                    Err(crate::Error::Load(crate::load::LoadError::Panic {
                        path: self.loading[0].0.clone(),
                        stage: "loading",
                        message: "the loading thread ended without a result".into(),
                    }))
                }
            };
            let (path, _) = self.loading.remove(0);
            match r {
                Ok(scene) => self.add_document(renderer, Some(path), scene),
                Err(e) => {
                    self.status = format!("could not open: {e}");
                    self.forget(&path);
                }
            }
        }
    }

    /// Hands finished `check` reports to their documents and the Messages window.
    fn poll_checks(&mut self) {
        let mut i = 0;
        while i < self.checking.len() {
            let Ok(report) = self.checking[i].1.try_recv() else {
                i += 1;
                continue;
            };
            let (dir, _) = self.checking.remove(i);
            if let Some(doc) = self.docs.iter_mut().find(|d| d.folders().contains(&dir)) {
                let title = doc.title();
                for f in &report.findings {
                    self.messages.push_finding(&title, f);
                }
                doc.findings.extend(report.findings);
            }
        }
    }

    fn poll_watcher(&mut self) {
        let Some(w) = &mut self.watcher else { return };
        let now = std::time::Instant::now();
        self.written
            .retain(|(_, t)| now.duration_since(*t).as_secs_f32() < 2.0);
        for file in w.changed() {
            if self.written.iter().any(|(p, _)| p == &file) {
                continue;
            }
            let Some(doc) = self.docs.iter().position(|d| {
                d.folders()
                    .iter()
                    .any(|p| super::watch::belongs_to(p, &file))
            }) else {
                continue;
            };
            if self.docs[doc].is_modified() {
                self.prompt = Some(Prompt::Reload { doc, file });
            } else {
                self.reload(doc);
            }
        }
    }

    /// Loads document `doc` again from disk (its edits are dropped).
    pub fn reload(&mut self, doc: usize) {
        let Some(d) = self.docs.get(doc) else { return };
        if !d.scene.parts.is_empty() {
            let dirs = d.folders();
            self.open_group(&dirs);
        } else if let Some(p) = d.path.clone() {
            self.open(&p);
        }
    }

    /// Applies a material change to the scene and, cheaply, to the GPU.
    pub fn set_material(
        &mut self,
        renderer: &mut Renderer,
        doc: usize,
        index: usize,
        new: Material,
    ) {
        self.end_compare(renderer, doc);
        let Some(d) = self.docs.get_mut(doc) else {
            return;
        };
        let Some(old) = d.scene.materials.get(index).cloned() else {
            return;
        };
        renderer.apply_material_edit(&mut d.gpu, index, &old, &new);
        if old.label != new.label {
            // Meshes name their material: a rename (or its undo) carries them along. The GPU
            // assignment is by index and stays.
            for mesh in &mut d.scene.meshes {
                if mesh.material.as_deref() == Some(old.label.as_str()) {
                    mesh.material = Some(new.label.clone());
                }
            }
        }
        d.scene.materials[index] = new;
        if let Some(p) = &mut d.playback {
            // A whole-block write (program, textures) also reset the animated values.
            p.invalidate();
        }
        self.redraw = true;
    }

    /// Asks for animation `path` on the active model; it opens at the next frame. An empty
    /// path closes the animation.
    pub fn request_animation(&mut self, path: PathBuf) {
        self.pending_animation = Some(path);
    }

    /// [`Viewer::request_animation`] for the command line (`view MODEL --anim FILE --frame N`):
    /// opened, paused at `frame`, once the models given with it have loaded.
    pub fn request_animation_at(&mut self, path: PathBuf, frame: f32) {
        self.pending_animation = Some(path);
        self.pending_frame = Some(frame);
    }

    /// An animation asked for that waits for its model.
    pub fn has_pending_animation(&self) -> bool {
        self.pending_animation.is_some()
    }

    /// Reads `path` and plays it on the active model from frame 0 (paused); an unreadable
    /// file leaves the model as it was and says why in the status line.
    pub fn open_animation(&mut self, renderer: &mut Renderer, path: &Path) {
        let Some(doc) = self.docs.get_mut(self.active) else {
            self.status = "open a model before its animation".into();
            return;
        };
        match crate::anim::Animation::from_file(path) {
            Ok(a) => {
                doc.stop_animation(renderer);
                let p = super::playback::Playback::new(path, a, doc);
                let warnings = p.bound.warnings.len();
                self.status = format!(
                    "animation {}{}",
                    path.display(),
                    if warnings > 0 {
                        format!(
                            " ({}: {})",
                            super::messages::count(warnings, "warning"),
                            p.bound.warnings.join("; ")
                        )
                    } else {
                        String::new()
                    }
                );
                doc.playback = Some(p);
            }
            Err(e) => self.status = format!("could not open the animation: {e}"),
        }
        self.redraw = true;
    }

    /// The timeline (when the model has an animation or animations beside it) and the
    /// frame's playback step: advance, write the frame.
    fn playback_ui(&mut self, ui: &mut egui::Ui, renderer: &mut Renderer) {
        // An animation from the command line waits for the model it is for.
        let waiting = self.docs.is_empty() || self.is_loading();
        if let Some(path) = self.pending_animation.take_if(|_| !waiting) {
            if path.as_os_str().is_empty() {
                if let Some(d) = self.docs.get_mut(self.active) {
                    d.stop_animation(renderer);
                }
                self.redraw = true;
            } else {
                self.open_animation(renderer, &path);
                if let Some(f) = self.pending_frame.take() {
                    if let Some(p) = self
                        .docs
                        .get_mut(self.active)
                        .and_then(|d| d.playback.as_mut())
                    {
                        p.frame = f.clamp(0.0, p.final_frame());
                        p.invalidate();
                    }
                }
            }
        }
        let Some(doc) = self.docs.get_mut(self.active) else {
            return;
        };
        let dt = ui.ctx().input(|i| i.stable_dt).min(0.1);
        let mut chosen = None;
        let motion = &doc.motion;
        match &mut doc.playback {
            Some(p) => {
                p.advance(dt);
                egui::Panel::bottom("timeline").show(ui, |ui| {
                    super::playback::timeline(ui, p, motion, &mut chosen);
                });
                if p.playing {
                    ui.ctx().request_repaint();
                }
            }
            None if !motion.is_empty() => {
                egui::Panel::bottom("timeline").show(ui, |ui| {
                    ui.horizontal(|ui| {
                        super::playback::motion_combo(ui, motion, None, &mut chosen);
                    });
                });
            }
            None => {}
        }
        if let Some(p) = &mut doc.playback {
            if p.apply(&mut doc.gpu, &doc.scene, renderer) {
                self.redraw = true;
            }
        }
        if let Some(c) = chosen {
            self.pending_animation = Some(c);
            ui.ctx().request_repaint();
        }
    }

    /// An edit from the panel: applied and recorded (coalesced by `key` while dragging).
    pub fn edit_material(
        &mut self,
        renderer: &mut Renderer,
        index: usize,
        new: Material,
        key: &str,
    ) {
        let doc = self.active;
        let Some(old) = self
            .docs
            .get(doc)
            .and_then(|d| d.scene.materials.get(index))
            .cloned()
        else {
            return;
        };
        if old == new {
            return;
        }
        self.history.record(doc, index, old, new.clone(), key);
        self.set_material(renderer, doc, index, new);
    }

    pub fn undo(&mut self, renderer: &mut Renderer) {
        if let Some(c) = self.history.undo() {
            self.apply_change(renderer, c);
        }
    }

    pub fn redo(&mut self, renderer: &mut Renderer) {
        if let Some(c) = self.history.redo() {
            self.apply_change(renderer, c);
        }
    }

    fn apply_change(&mut self, renderer: &mut Renderer, c: super::history::Change) {
        match c {
            super::history::Change::Material {
                doc, material, to, ..
            } => self.set_material(renderer, doc, material, to),
            super::history::Change::Layout { doc, to } => self.set_layout(renderer, doc, *to),
        }
    }

    /// Costly (rebuilds the document's GPU materials): makes `layout` document `doc`'s
    /// material list. The selection follows the material it showed, when it is still there.
    pub fn set_layout(&mut self, renderer: &mut Renderer, doc: usize, layout: Layout) {
        self.end_compare(renderer, doc);
        let Some(d) = self.docs.get_mut(doc) else {
            return;
        };
        let selected = self
            .panel
            .selected
            .and_then(|i| d.scene.materials.get(i))
            .map(|m| m.label.clone());
        d.set_layout(layout);
        let warnings = renderer.rebuild_materials(&mut d.gpu, &d.scene);
        for w in warnings {
            self.messages
                .push(super::messages::Level::Warning, "materials", w);
        }
        if let Some(p) = &mut d.playback {
            // Material tracks are bound by index.
            p.rebind(&d.scene, &d.gpu);
        }
        if doc == self.active {
            self.panel.selected = selected.and_then(|l| d.scene.material_index(&l));
        }
        self.redraw = true;
    }

    /// A change of the active document's material list from the panel: applied and recorded
    /// as one undo step; `select` is the material to show afterwards.
    pub fn edit_layout(&mut self, renderer: &mut Renderer, layout: Layout, select: Option<usize>) {
        let doc = self.active;
        let Some(before) = self.docs.get(doc).map(Document::layout) else {
            return;
        };
        if before == layout {
            return;
        }
        self.history.record_layout(doc, before, layout.clone());
        self.set_layout(renderer, doc, layout);
        if select.is_some() {
            self.panel.selected = select;
        }
    }

    pub fn save(&mut self, doc: usize) -> super::error::Result<PathBuf> {
        let Some(d) = self.docs.get_mut(doc) else {
            return Err(AppError::NoDocument(doc));
        };
        if d.path.is_none() && d.save_as.is_none() {
            // The demo has no file: ask once where its materials JSON goes.
            let name = format!("{}.materials.json", d.title());
            match self.dialogs.save_file("materials JSON", "json", &name) {
                Some(p) => d.save_as = Some(p),
                None => return Err(AppError::SaveCancelled),
            }
        }
        let renames = d.renames();
        let relabels = d.mesh_relabels();
        let files = if d.scene.parts.is_empty() {
            let target = d.path.as_deref().or(d.save_as.as_deref());
            self.saver
                .save(target, &d.scene.materials, &renames, &relabels)?
        } else {
            // Each folder of the scene whose materials changed saves its own, under its own
            // names (renames are blocked here, so there are none).
            let mut files = Vec::new();
            for part in &d.scene.parts {
                let range = part.materials.clone();
                if d.saved.get(range.clone()) == d.scene.materials.get(range.clone()) {
                    continue;
                }
                let own = part.own_materials(&d.scene.materials);
                match self.saver.save(Some(&part.dir), &own, &[], &[]) {
                    Ok(f) => {
                        // That folder is saved even if a later one fails.
                        if let (Some(saved), Some(now)) =
                            (d.saved.get_mut(range.clone()), d.scene.materials.get(range))
                        {
                            saved.clone_from_slice(now);
                        }
                        files.extend(f);
                    }
                    Err(e) => {
                        let now = std::time::Instant::now();
                        self.written.extend(files.into_iter().map(|f| (f, now)));
                        return Err(e);
                    }
                }
            }
            files
        };
        d.mark_saved();
        let now = std::time::Instant::now();
        self.written.extend(files.iter().map(|f| (f.clone(), now)));
        let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
        self.status = format!("saved {}", names.join(", "));
        self.messages
            .push(super::messages::Level::Info, "save", self.status.clone());
        files
            .into_iter()
            .next()
            .ok_or_else(|| AppError::NothingWritten)
    }

    pub fn save_all(&mut self) -> super::error::Result<()> {
        for i in 0..self.docs.len() {
            if self.docs[i].is_modified() {
                self.save(i)?;
            }
        }
        Ok(())
    }

    /// The window title: the shown document, `*` when it has unsaved edits, and how many
    /// others do ("c00: body + sword * (+1 unsaved) — smush-viewer"). Cheap.
    pub fn title(&self) -> String {
        let Some(doc) = self.doc() else {
            return "smush-viewer".to_string();
        };
        let star = if doc.is_modified() { " *" } else { "" };
        let others = self
            .docs
            .iter()
            .enumerate()
            .filter(|(i, d)| *i != self.active && d.is_modified())
            .count();
        let more = if others > 0 {
            format!(" (+{others} unsaved)")
        } else {
            String::new()
        };
        format!("{}{star}{more} — smush-viewer", doc.title())
    }

    /// The title last sent to the window ([`Viewer::title`] as of the last frame).
    pub fn sent_title(&self) -> &str {
        &self.window_title
    }

    pub fn any_modified(&self) -> bool {
        self.docs.iter().any(Document::is_modified)
    }

    /// One frame of the whole window.
    pub fn ui(&mut self, ui: &mut egui::Ui, renderer: &mut Renderer, host: &mut dyn ViewportHost) {
        if !self.waker_set {
            // A file event or a finished load wakes the window (no waiting for the mouse).
            self.waker_set = true;
            if let Some(w) = &self.watcher {
                let ctx = ui.ctx().clone();
                w.set_waker(Box::new(move || ctx.request_repaint()));
            }
        }
        self.poll_loading(renderer);
        self.end_stale_compares(renderer);
        self.poll_checks();
        self.poll_watcher();
        let title = self.title();
        if title != self.window_title {
            ui.ctx()
                .send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.window_title = title;
        }
        if let Some(r) = &mut self.shader_reload {
            let before = r.error.clone();
            if r.poll(renderer) {
                self.redraw = true;
                self.messages
                    .push(super::messages::Level::Info, "shaders", "reloaded");
            }
            if r.error != before {
                if let Some(e) = &r.error {
                    self.messages
                        .push(super::messages::Level::Error, "shaders", e.clone());
                }
            }
            r.ui(ui.ctx());
        }
        self.messages.window(ui.ctx());
        self.shortcuts(ui, renderer);
        self.handle_dropped_files(ui, renderer);
        self.handle_close_request(ui);
        super::menu::menu_bar(self, ui, renderer);
        self.playback_ui(ui, renderer);
        egui::Panel::bottom("status").show(ui, |ui| {
            ui.horizontal(|ui| {
                self.messages.button(ui);
                if self.is_loading() {
                    ui.spinner();
                }
                ui.label(&self.status);
            });
        });
        // Side panels of stable widths: resizable by their edge, collapsible (View menu or
        // dragged shut). Their content wraps to the width given (nothing in them is wider
        // than it), so a selection or an open section never moves the viewport. The defaults
        // leave the viewport two thirds of a 1280-px window.
        let mut show = self.show_settings;
        egui::Panel::right("render settings")
            .resizable(true)
            .default_size(SETTINGS_WIDTH)
            .size_range(150.0..=480.0)
            .show_collapsible(ui, &mut show, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("render settings")
                    .show(ui, |ui| {
                        if super::settings_panel::ui(self, ui, renderer) {
                            self.redraw = true;
                        }
                    });
            });
        self.show_settings = show;
        let mut show = self.show_materials;
        egui::Panel::left("materials")
            .resizable(true)
            .default_size(MATERIALS_WIDTH)
            .size_range(180.0..=640.0)
            .show_collapsible(ui, &mut show, |ui| {
                // Its list and editor scroll (vertically) themselves.
                super::material_panel::ui(self, ui, renderer);
            });
        self.show_materials = show;
        egui::CentralPanel::default().show(ui, |ui| {
            super::viewport::ui(self, ui, renderer, host);
        });
        self.device_info(ui, renderer);
        self.prompts(ui, renderer);
        // A drag, or typing into one text field (label, shader), is one undo step.
        if !ui.ctx().input(|i| i.pointer.any_down()) && !ui.ctx().egui_wants_keyboard_input() {
            self.history.seal();
        }
        if self.is_loading() {
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_millis(50));
        }
    }

    fn shortcuts(&mut self, ui: &egui::Ui, renderer: &mut Renderer) {
        use egui::{Key, Modifiers};
        let typing = ui.ctx().egui_wants_keyboard_input();
        let (redo, undo, save_all, save, frame) = ui.ctx().input_mut(|i| {
            (
                i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z)
                    || i.consume_key(Modifiers::COMMAND, Key::Y),
                i.consume_key(Modifiers::COMMAND, Key::Z),
                i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, Key::S),
                i.consume_key(Modifiers::COMMAND, Key::S),
                !typing && i.consume_key(Modifiers::NONE, Key::F),
            )
        });
        if redo {
            self.redo(renderer);
        } else if undo {
            self.undo(renderer);
        }
        if save_all {
            let r = self.save_all();
            self.report(r);
        } else if save {
            let r = self.save(self.active).map(|_| ());
            self.report(r);
        }
        if frame {
            self.camera.frame_all();
            self.redraw = true;
        }
    }

    pub fn report(&mut self, r: super::error::Result<()>) {
        if let Err(e) = r {
            self.status = format!("error: {e}");
            self.messages
                .push(super::messages::Level::Error, "save", e.to_string());
        }
    }

    fn handle_dropped_files(&mut self, ui: &egui::Ui, renderer: &mut Renderer) {
        let dropped: Vec<PathBuf> = ui.ctx().input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_path_buf())
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        });
        for p in dropped {
            if super::playback::is_animation(&p) {
                self.request_animation(p);
            } else if super::stage::is_stage_folder(&p) {
                self.open_stage(renderer, &p);
            } else {
                self.open(&p);
            }
        }
    }

    fn handle_close_request(&mut self, ui: &egui::Ui) {
        if ui.ctx().input(|i| i.viewport().close_requested())
            && !self.close_confirmed
            && self.any_modified()
        {
            ui.ctx()
                .send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.prompt = Some(Prompt::Close);
        }
    }

    fn device_info(&mut self, ui: &egui::Ui, renderer: &Renderer) {
        if !self.show_device_info {
            return;
        }
        let rows = super::device_info::report(renderer.context());
        let mut open = true;
        if super::device_info::window(ui.ctx(), &mut open, &rows).is_some() {
            self.status = "copied the device info".into();
        }
        self.show_device_info = open;
    }

    fn prompts(&mut self, ui: &egui::Ui, renderer: &mut Renderer) {
        let Some(prompt) = self.prompt.clone() else {
            return;
        };
        let ctx = ui.ctx().clone();
        egui::Modal::new(egui::Id::unique("smush_viewer prompt")).show(&ctx, |ui| match &prompt {
            Prompt::Close => {
                ui.heading("Unsaved changes");
                for d in self.docs.iter().filter(|d| d.is_modified()) {
                    ui.label(format!("• {}", d.title()));
                }
                ui.horizontal(|ui| {
                    if ui.button("Save all and close").clicked() {
                        let r = self.save_all();
                        let ok = r.is_ok();
                        self.report(r);
                        if ok {
                            self.close_confirmed = true;
                            self.prompt = None;
                            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                        }
                    }
                    if ui.button("Close without saving").clicked() {
                        self.close_confirmed = true;
                        self.prompt = None;
                        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                    }
                    if ui.button("Cancel").clicked() {
                        self.prompt = None;
                    }
                });
            }
            Prompt::Reload { doc, file } => {
                ui.heading("File changed on disk");
                ui.label(format!(
                    "{} changed, but {} has unsaved edits.",
                    file.display(),
                    self.docs.get(*doc).map(|d| d.title()).unwrap_or_default()
                ));
                ui.horizontal(|ui| {
                    if ui.button("Reload (drop my edits)").clicked() {
                        self.prompt = None;
                        self.reload(*doc);
                    }
                    if ui.button("Keep my edits").clicked() {
                        self.prompt = None;
                    }
                });
            }
        });
        let _ = renderer;
    }

    /// The viewport's pixel size changed since the last frame.
    /// The viewport's size in pixels as last drawn ((0, 0) before the first frame).
    pub fn viewport_size(&self) -> (u32, u32) {
        self.last_size
    }

    pub(super) fn note_size(&mut self, size: (u32, u32)) -> bool {
        let changed = size != self.last_size;
        self.last_size = size;
        changed
    }
}
