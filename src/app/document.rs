//! An open model: its scene, its GPU upload, and what was last saved.
use crate::load;
use crate::render::{GpuScene, Renderer};
use crate::scene::Scene;
use std::path::{Path, PathBuf};

pub struct Document {
    /// `None` for the built-in demo scene.
    pub path: Option<PathBuf>,
    pub scene: Scene,
    pub gpu: GpuScene,
    /// The materials as last loaded or saved, for the modified marker.
    pub saved: Vec<crate::scene::Material>,
    /// Per material now: its index in `saved` (`None`: added since). Identity until the list
    /// changes; it tells a moved material from an edited one and finds a renamed one's entry.
    pub origin: Vec<Option<usize>>,
    /// Per scene mesh: the material label it had when last loaded or saved; the mesh
    /// assignment `model.numdlb` needs follows from it ([`Document::mesh_relabels`]).
    pub saved_mesh_labels: Vec<Option<String>>,
    /// Where a model without a file (the demo) saves its materials JSON, once asked.
    pub save_as: Option<PathBuf>,
    /// The animation playing on the model, if one was opened.
    pub playback: Option<super::playback::Playback>,
    /// The fighter's animations found beside the model (`motion/…`), for the timeline.
    pub motion: Vec<PathBuf>,
    /// `check`'s findings for the model's folders (filled in the background after opening).
    pub findings: Vec<crate::validate::check::Finding>,
    /// While the viewport shows the saved materials (A/B compare, [`super::compare`]): per
    /// material, what its GPU block shows instead of the scene's (`None`: the scene's).
    pub comparing: Option<Vec<Option<crate::scene::Material>>>,
    rename_blocked: Option<&'static str>,
}

impl Document {
    /// Costly: uploads the scene (meshes, textures, one block per material).
    pub fn new(path: Option<PathBuf>, scene: Scene, renderer: &mut Renderer) -> Self {
        let gpu = renderer.upload_scene(&scene);
        let motion = path
            .as_deref()
            .filter(|p| p.is_dir())
            .map(super::playback::motion_files)
            .unwrap_or_default();
        Document {
            rename_blocked: if scene.parts.is_empty() {
                rename_blocked(path.as_deref())
            } else {
                Some(
                    "this scene is several model folders: rename a material in its folder's \
                     own document",
                )
            },
            playback: None,
            comparing: None,
            findings: Vec::new(),
            motion,
            path,
            saved: scene.materials.clone(),
            origin: (0..scene.materials.len()).map(Some).collect(),
            saved_mesh_labels: mesh_labels(&scene),
            save_as: None,
            scene,
            gpu,
        }
    }

    pub fn title(&self) -> String {
        if !self.scene.parts.is_empty() {
            return self.scene.name.clone();
        }
        match &self.path {
            Some(p) => p
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_else(|| p.display().to_string()),
            None => "demo".to_string(),
        }
    }

    /// The saved state of material `i` (`None` for one added since).
    pub fn saved_of(&self, i: usize) -> Option<&crate::scene::Material> {
        self.saved.get(self.origin.get(i).copied().flatten()?)
    }

    /// Whether material `i` differs from what was saved (an added one always does).
    pub fn material_modified(&self, i: usize) -> bool {
        let saved = self.saved_of(i);
        saved.is_none() || saved != self.scene.materials.get(i)
    }

    /// Cheap (no allocation: the menu bar asks every frame).
    pub fn is_modified(&self) -> bool {
        self.saved != self.scene.materials
            || self.saved_mesh_labels.len() != self.scene.meshes.len()
            || self
                .saved_mesh_labels
                .iter()
                .zip(&self.scene.meshes)
                .any(|(saved, mesh)| *saved != mesh.material)
    }

    /// Materials renamed since the last load or save, as (old label, new label): what finds a
    /// renamed material's original `model.numatb` entry.
    pub fn renames(&self) -> Vec<(String, String)> {
        self.origin
            .iter()
            .zip(&self.scene.materials)
            .filter_map(|(o, m)| Some((self.saved.get((*o)?)?, m)))
            .filter(|(a, b)| a.label != b.label)
            .map(|(a, b)| (a.label.clone(), b.label.clone()))
            .collect()
    }

    /// How the meshes' material labels changed since the last load or save, as (old, new)
    /// label pairs for `model.numdlb`: a rename, or a deleted material's meshes moved to
    /// another. Meshes move as a whole label group, so one old label has one new one.
    pub fn mesh_relabels(&self) -> Vec<(String, String)> {
        let mut pairs: Vec<(String, String)> = Vec::new();
        for (old, mesh) in self.saved_mesh_labels.iter().zip(&self.scene.meshes) {
            let (Some(old), Some(new)) = (old, &mesh.material) else {
                continue;
            };
            if old != new && !pairs.iter().any(|(o, _)| o == old) {
                pairs.push((old.clone(), new.clone()));
            }
        }
        pairs
    }

    /// The material list as it is now, for an undo step.
    pub fn layout(&self) -> Layout {
        Layout {
            materials: self.scene.materials.clone(),
            mesh_materials: mesh_labels(&self.scene),
            origin: self.origin.clone(),
        }
    }

    /// Cheap (CPU): makes `layout` the scene's material list and mesh assignment; the caller
    /// rebuilds the GPU materials ([`Renderer::rebuild_materials`]).
    pub fn set_layout(&mut self, layout: Layout) {
        for (mesh, label) in self.scene.meshes.iter_mut().zip(layout.mesh_materials) {
            mesh.material = label;
        }
        self.scene.materials = layout.materials;
        self.origin = layout.origin;
    }

    /// What was written is now the saved state.
    pub fn mark_saved(&mut self) {
        self.saved = self.scene.materials.clone();
        self.origin = (0..self.saved.len()).map(Some).collect();
        self.saved_mesh_labels = mesh_labels(&self.scene);
    }

    /// Why material labels cannot be edited here, or `None` when they can.
    pub fn rename_blocked(&self) -> Option<&'static str> {
        self.rename_blocked
    }

    /// `check`'s findings about material `i` (its `(!)` marker in the list).
    pub fn material_findings(&self, i: usize) -> Vec<&crate::validate::check::Finding> {
        let Some(m) = self.scene.materials.get(i) else {
            return Vec::new();
        };
        // In a scene of several folders, a finding names the label the folder itself uses.
        let part = self.scene.parts.iter().find(|p| p.materials.contains(&i));
        let own = part
            .and_then(|p| {
                p.renamed_labels
                    .iter()
                    .find(|(merged, _)| *merged == m.label)
            })
            .map_or(m.label.as_str(), |(_, own)| own.as_str());
        // Subjects read `material 'LABEL'` (validate::check); compared without formatting one
        // per material per frame.
        let names_own = |f: &&crate::validate::check::Finding| {
            f.subject
                .strip_prefix("material '")
                .and_then(|s| s.strip_suffix('\''))
                == Some(own)
        };
        self.findings
            .iter()
            .filter(names_own)
            .filter(|f| part.is_none_or(|p| f.file.starts_with(&p.dir)))
            .collect()
    }

    /// Meshes that use material `i`, by index.
    pub fn meshes_of(&self, i: usize) -> Vec<usize> {
        let Some(label) = self.scene.materials.get(i).map(|m| m.label.as_str()) else {
            return Vec::new();
        };
        (0..self.scene.meshes.len())
            .filter(|&m| self.scene.meshes[m].material.as_deref() == Some(label))
            .collect()
    }
}

/// A document's material list and which material each mesh uses: what a structural edit
/// (add, duplicate, delete, move) changes, kept whole in its undo step.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub materials: Vec<crate::scene::Material>,
    /// Per scene mesh, its material label.
    pub mesh_materials: Vec<Option<String>>,
    /// [`Document::origin`].
    pub origin: Vec<Option<usize>>,
}

fn mesh_labels(scene: &Scene) -> Vec<Option<String>> {
    scene.meshes.iter().map(|m| m.material.clone()).collect()
}

/// Material labels can be edited only in a model folder, whose `model.numdlb` (the mesh →
/// material assignment) is saved with the new labels. A glTF's labels are its own material
/// names, which the JSON beside it cannot rename.
fn rename_blocked(path: Option<&Path>) -> Option<&'static str> {
    match path {
        Some(p) if p.join("model.numatb").is_file() && p.join("model.numdlb").is_file() => None,
        Some(p) if p.is_dir() => {
            Some("this folder has no model.numatb and model.numdlb to save a rename into")
        }
        _ => Some("a glTF's or the demo's labels come from the model itself; rename it there"),
    }
}

impl Document {
    /// The folders the document's files are in: each part of a scene of several, else its
    /// own path.
    pub fn folders(&self) -> Vec<PathBuf> {
        if self.scene.parts.is_empty() {
            self.path.iter().cloned().collect()
        } else {
            self.scene.parts.iter().map(|p| p.dir.clone()).collect()
        }
    }
}

/// The scenes a directory of several models opens as (`Viewer::open`): its model folders
/// grouped by costume slot (`load::scene_group::slot_groups`), a group of one for a folder not
/// named like a slot. `None` when `path` is one model (a model folder or a file), or a folder
/// in which no model was found. Costs a directory walk.
pub fn scene_groups(path: &Path) -> Option<Vec<Vec<PathBuf>>> {
    if !path.is_dir() || load::model_folder::is_model_folder(path) {
        return None;
    }
    let found = load::find_models(path).ok()?;
    (found.len() > 1 || found.first().is_some_and(|f| f != path))
        .then(|| load::scene_group::slot_groups(&found))
}

/// A group of [`scene_groups`] as its scene: [`load_scene`] for one folder, [`load_group`]
/// for several.
pub fn load_scene_group(group: &[PathBuf]) -> crate::Result<Scene> {
    match group {
        [one] => load_scene(one),
        several => load_group(several),
    }
}

/// [`load_scene`] of each folder, merged into one scene (`load::scene_group`). A folder that
/// cannot be read is left out with a warning naming it; an error only when none can be.
pub fn load_group(dirs: &[PathBuf]) -> crate::Result<Scene> {
    let mut parts = Vec::new();
    let mut failed = Vec::new();
    let mut first_error = None;
    for d in dirs {
        match load_scene(d) {
            Ok(s) => parts.push((d.clone(), s)),
            Err(e) => {
                failed.push(format!("{}: not opened: {e}", d.display()));
                first_error.get_or_insert(e);
            }
        }
    }
    if parts.is_empty() {
        if let Some(e) = first_error {
            return Err(e);
        }
    }
    let mut scene = load::scene_group::merge(parts);
    scene.warnings.extend(failed);
    Ok(scene)
}

/// CPU side of opening a model (parse + decode), run on a worker thread so the window keeps
/// drawing. A `<model>.materials.json` saved by the editor is applied on top.
pub fn load_scene(path: &Path) -> crate::Result<Scene> {
    let mut scene = load::load_model(path)?;
    let json = super::save::json_path(Some(path));
    if json.is_file() {
        load::matl_json::apply_overrides(&mut scene, &json)?;
    }
    Ok(scene)
}
