//! Smash model folders: `model.numshb` (meshes), `model.numdlb` (mesh → material),
//! `model.numatb` (materials), `*.nutexb`, `model.nusktb` (bones), `model.adjb` (RENORMAL
//! adjacency) and `model.numshexb` (draw flags), all through ssbh_data / nutexb.
//!
//! Reading never stops at the first broken file: [`read_folder`] keeps every file it could read
//! and lists the others in [`ModelFolder::errors`] with the reason. [`to_scene`] then builds what
//! the game would draw: a mesh whose material is missing is not drawn (and reported), a mesh
//! parented to a bone without skin weights sits at that bone's world transform.
use crate::error::{Error, Result};
use crate::error_text::one_line;
use crate::load::matl_json::from_entry;
use crate::load::nutexb;
use crate::load::LoadError;
use crate::scene::{Mesh, Scene, TextureData, UvSet};
use glam::{Mat4, Vec2, Vec3, Vec4};
use ssbh_data::adj_data::AdjData;
use ssbh_data::hlpb_data::HlpbData;
use ssbh_data::matl_data::MatlData;
use ssbh_data::mesh_data::{MeshData, MeshObjectData, VectorData};
use ssbh_data::meshex_data::MeshExData;
use ssbh_data::modl_data::ModlData;
use ssbh_data::skel_data::SkelData;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub const MESH_FILE: &str = "model.numshb";
pub const MODL_FILE: &str = "model.numdlb";
pub const MATL_FILE: &str = "model.numatb";
pub const SKEL_FILE: &str = "model.nusktb";
/// Helper bones (aim and orient constraints), optional.
pub const HLPB_FILE: &str = "model.nuhlpb";
pub const ADJ_FILE: &str = "model.adjb";
pub const MESHEX_FILE: &str = "model.numshexb";

/// A texture file of the folder: its path and the texture, or why it could not be read.
/// The reason is the one-line text of the file's error, without the path; the folder's `errors`
/// list has it as an `Error::File` beside the ssbh files' (see `crate::Error::File`).
pub type TextureFile = (PathBuf, std::result::Result<TextureData, String>);

/// Everything read from one model folder, as the game's files hold it.
#[derive(Debug, Default)]
pub struct ModelFolder {
    pub dir: PathBuf,
    pub mesh: Option<MeshData>,
    pub modl: Option<ModlData>,
    pub matl: Option<MatlData>,
    pub skel: Option<SkelData>,
    pub hlpb: Option<HlpbData>,
    pub adj: Option<AdjData>,
    pub meshex: Option<MeshExData>,
    /// Keyed by lower-case file stem (how material texture names match).
    pub textures: BTreeMap<String, TextureFile>,
    /// Files that exist but could not be read, each naming the file and the reason.
    pub errors: Vec<Error>,
}

impl ModelFolder {
    pub fn path(&self, file: &str) -> PathBuf {
        self.dir.join(file)
    }
}

/// A folder is a model folder when it holds `model.numshb`.
pub fn is_model_folder(dir: &Path) -> bool {
    dir.join(MESH_FILE).is_file()
}

/// A folder that holds a model's other files but not `model.numshb`: searches report it as a
/// broken model instead of skipping it without a word.
pub fn lacks_mesh_file(dir: &Path) -> bool {
    !is_model_folder(dir) && [MODL_FILE, MATL_FILE].iter().any(|f| dir.join(f).is_file())
}

/// Why a directory is not a model folder, for the error message.
pub fn missing_mesh_reason(dir: &Path) -> String {
    if lacks_mesh_file(dir) {
        format!("{MESH_FILE} is missing (the folder has the model's other files)")
    } else {
        format!("no {MESH_FILE} here; pass a model folder, .gltf or .glb")
    }
}

/// Reads one ssbh file when it exists. `Ok(None)` = absent; unreadable files go to `errors`.
fn read_opt<T>(
    dir: &Path,
    file: &str,
    errors: &mut Vec<Error>,
    read: impl FnOnce(&Path) -> std::result::Result<T, Box<dyn std::error::Error>>,
) -> Option<T> {
    let path = dir.join(file);
    if !path.is_file() {
        return None;
    }
    match std::fs::metadata(&path) {
        Ok(m) if m.len() == 0 => {
            errors.push(Error::file(&path, "empty file (0 bytes)"));
            return None;
        }
        Ok(m) if m.len() > crate::limits::MODEL_FILE.bytes => {
            if let Err(e) = crate::limits::MODEL_FILE.check(&path) {
                errors.push(e.into());
            }
            return None;
        }
        Err(e) => {
            errors.push(Error::file(&path, e));
            return None;
        }
        _ => {}
    }
    let len = std::fs::metadata(&path).map_or(0, |m| m.len());
    match read(&path) {
        Ok(v) => Some(v),
        Err(e) => {
            // The full binrw trace for `-v`; the line says what it means.
            log::debug!("{}: {e}", path.display());
            let reason = crate::ssbh_error::describe(e.as_ref(), len);
            errors.push(Error::file(&path, format!("cannot read: {reason}")));
            None
        }
    }
}

/// Reads every file of a model folder that is present. Fails only when the folder itself
/// cannot be listed.
pub fn read_folder(dir: &Path) -> Result<ModelFolder> {
    let entries = std::fs::read_dir(dir).map_err(|e| Error::file(dir, e))?;
    let mut errors = Vec::new();
    let mesh = read_opt(dir, MESH_FILE, &mut errors, |p| MeshData::from_file(p));
    let modl = read_opt(dir, MODL_FILE, &mut errors, |p| ModlData::from_file(p));
    let matl = read_opt(dir, MATL_FILE, &mut errors, |p| MatlData::from_file(p));
    let skel = read_opt(dir, SKEL_FILE, &mut errors, |p| SkelData::from_file(p));
    let hlpb = read_opt(dir, HLPB_FILE, &mut errors, |p| HlpbData::from_file(p));
    let adj = read_opt(dir, ADJ_FILE, &mut errors, |p| AdjData::from_file(p));
    let meshex = read_opt(dir, MESHEX_FILE, &mut errors, |p| MeshExData::from_file(p));
    let mut textures = BTreeMap::new();
    let mut paths: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.is_file()
                && p.extension()
                    .is_some_and(|e| e.eq_ignore_ascii_case("nutexb"))
        })
        .collect();
    paths.sort();
    for path in paths {
        let key = path
            .file_stem()
            .map(|s| s.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        // The reason without the path (the folder's report adds it).
        let tex = nutexb::read(&path).map_err(|e| match e {
            Error::Load(LoadError::Texture { source, .. }) => one_line(&source),
            Error::Load(LoadError::Io { source, .. }) => one_line(&source),
            other => one_line(&other),
        });
        if let Err(reason) = &tex {
            errors.push(Error::file(&path, reason));
        }
        textures.insert(key, (path, tex));
    }
    Ok(ModelFolder {
        dir: dir.to_path_buf(),
        mesh,
        modl,
        matl,
        skel,
        hlpb,
        adj,
        meshex,
        textures,
        errors,
    })
}

fn vec3s(d: &VectorData) -> Vec<Vec3> {
    match d {
        VectorData::Vector2(v) => v.iter().map(|a| Vec3::new(a[0], a[1], 0.0)).collect(),
        VectorData::Vector3(v) => v.iter().map(|a| Vec3::from_array(*a)).collect(),
        VectorData::Vector4(v) => v.iter().map(|a| Vec3::new(a[0], a[1], a[2])).collect(),
    }
}

fn vec4s(d: &VectorData, w: f32) -> Vec<Vec4> {
    match d {
        VectorData::Vector2(v) => v.iter().map(|a| Vec4::new(a[0], a[1], 0.0, w)).collect(),
        VectorData::Vector3(v) => v.iter().map(|a| Vec3::from_array(*a).extend(w)).collect(),
        VectorData::Vector4(v) => v.iter().map(|a| Vec4::from_array(*a)).collect(),
    }
}

fn vec2s(d: &VectorData) -> Vec<Vec2> {
    match d {
        VectorData::Vector2(v) => v.iter().map(|a| Vec2::from_array(*a)).collect(),
        VectorData::Vector3(v) => v.iter().map(|a| Vec2::new(a[0], a[1])).collect(),
        VectorData::Vector4(v) => v.iter().map(|a| Vec2::new(a[0], a[1])).collect(),
    }
}

/// The names a mesh object's attributes go by in the game (Position0, map1, colorSet1 ...).
pub fn attribute_names(o: &MeshObjectData) -> Vec<String> {
    o.positions
        .iter()
        .chain(&o.normals)
        .chain(&o.binormals)
        .chain(&o.tangents)
        .chain(&o.texture_coordinates)
        .chain(&o.color_sets)
        .map(|a| a.name.clone())
        .collect()
}

/// A numshb object as a scene mesh (attributes by their game names; Tangent0.w kept as the
/// game's bitangent sign).
pub fn convert_object(o: &MeshObjectData) -> Mesh {
    let mut m = Mesh::new(&o.name);
    if let Some(p) = o.positions.first() {
        m.positions = vec3s(&p.data);
    }
    m.normals = o
        .normals
        .iter()
        .find(|a| a.name == "Normal0")
        .or(o.normals.first())
        .map(|a| vec3s(&a.data));
    m.tangents = o
        .tangents
        .iter()
        .find(|a| a.name == "Tangent0")
        .or(o.tangents.first())
        .map(|a| vec4s(&a.data, 1.0));
    for a in &o.texture_coordinates {
        if let Some(set) = UvSet::ALL.into_iter().find(|s| s.name() == a.name) {
            m.uvs[set as usize] = Some(vec2s(&a.data));
        }
    }
    for a in &o.color_sets {
        if let Some(i) = a
            .name
            .strip_prefix("colorSet")
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|n| (1..=7).contains(n))
        {
            m.color_sets[i - 1] = Some(vec4s(&a.data, 1.0));
        }
    }
    m.indices = o.vertex_indices.clone();
    m
}

/// Smooth normals from `model.adjb` adjacency (material_facts.md 9.1): per vertex up to 9
/// triangles, each as the 2 other vertex indices; −1 or out of range = none. The game does this
/// every frame after skinning; without animation once at load is the same.
pub fn renormal(positions: &[Vec3], adjacency: &[i16]) -> Option<Vec<Vec3>> {
    if adjacency.len() < positions.len() * 18 {
        return None;
    }
    let at = |i: i16| usize::try_from(i).ok().and_then(|i| positions.get(i));
    Some(
        positions
            .iter()
            .enumerate()
            .map(|(v, p0)| {
                let mut n = Vec3::ZERO;
                for pair in adjacency[v * 18..v * 18 + 18].chunks_exact(2) {
                    if let (Some(p1), Some(p2)) = (at(pair[0]), at(pair[1])) {
                        n += (*p1 - *p0).cross(*p2 - *p0);
                    }
                }
                n.normalize_or_zero()
            })
            .collect(),
    )
}

/// numshexb's flags per mesh object index: (hidden = `draw_model` false, `cast_shadow`).
/// Without a numshexb every object is drawn and casts.
fn object_flags(mesh: &MeshData, meshex: Option<&MeshExData>) -> Vec<(bool, bool)> {
    let mut flags = vec![(false, true); mesh.objects.len()];
    let Some(ex) = meshex else { return flags };
    // Groups follow the numshb objects in order, one entry flag per object of the group.
    let mut i = 0;
    for g in &ex.mesh_object_groups {
        for f in &g.entry_flags {
            if let Some(h) = flags.get_mut(i) {
                *h = (!f.draw_model, f.cast_shadow);
            }
            i += 1;
        }
    }
    flags
}

/// The material label numdlb assigns to a mesh object.
fn modl_label(folder: &ModelFolder, o: &MeshObjectData) -> Option<String> {
    folder.modl.as_ref().and_then(|modl| {
        modl.entries
            .iter()
            .find(|e| e.mesh_object_name == o.name && e.mesh_object_subindex == o.subindex)
            .map(|e| e.material_label.clone())
    })
}

/// Why a mesh object gets no material (and is not drawn), naming the missing file; `None`
/// when `label` names a material of the scene.
fn material_problem(
    folder: &ModelFolder,
    scene: &Scene,
    o: &MeshObjectData,
    label: Option<&str>,
) -> Option<String> {
    let modl_path = folder.path(MODL_FILE);
    let modl = modl_path.display();
    match label {
        Some(l) if scene.material(l).is_some() => None,
        Some(l) if folder.matl.is_none() => Some(format!(
            "{modl}: mesh {} names material '{l}', but {} is missing or unreadable; the mesh is \
             not drawn",
            o.name,
            folder.path(MATL_FILE).display()
        )),
        Some(l) => Some(format!(
            "{modl}: mesh {} names material '{l}', which {MATL_FILE} lacks; the mesh is not drawn",
            o.name
        )),
        None if folder.modl.is_none() => Some(format!(
            "{modl}: is missing or unreadable, so mesh {} has no material; it is not drawn",
            o.name
        )),
        None => Some(format!(
            "{modl}: mesh {} (subindex {}) has no material entry; it is not drawn",
            o.name, o.subindex
        )),
    }
}

/// A mesh parented to a bone without skin weights sits at that bone's world transform.
fn place_at_parent_bone(folder: &ModelFolder, o: &MeshObjectData, m: &mut Mesh) {
    if !o.bone_influences.is_empty() || o.parent_bone_name.is_empty() {
        return;
    }
    let Some(skel) = &folder.skel else { return };
    if let Some(b) = skel.bones.iter().find(|b| b.name == o.parent_bone_name) {
        if let Ok(t) = skel.calculate_world_transform(b) {
            m.transform = Mat4::from_cols_array_2d(&t);
        }
    }
}

/// Binds `m` to the skeleton (skin weights or parent bone); problems become warnings and the
/// mesh stays where its file puts it.
fn bind_to_skeleton(
    folder: &ModelFolder,
    o: &MeshObjectData,
    skel: &crate::anim::Skeleton,
    m: &mut Mesh,
    warnings: &mut Vec<String>,
) {
    let file = folder.path(MESH_FILE);
    match crate::anim::bind(o, skel, m.positions.len()) {
        Ok(b) => {
            if !b.unknown_bones.is_empty() {
                warnings.push(format!(
                    "{}: mesh {} names bones {} lacks ({}); they do not move it",
                    file.display(),
                    o.name,
                    SKEL_FILE,
                    b.unknown_bones.join(", ")
                ));
            }
            m.binding = b.binding;
        }
        Err(e) => warnings.push(format!(
            "{}: {e}; the mesh does not follow the skeleton",
            file.display()
        )),
    }
}

/// Builds the scene the game would draw from a read folder.
pub fn to_scene(folder: &ModelFolder) -> Scene {
    let mut scene = Scene {
        name: folder
            .dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| folder.dir.display().to_string()),
        ..Default::default()
    };
    scene
        .warnings
        .extend(folder.errors.iter().map(|e| e.to_string()));
    if let Some(matl) = &folder.matl {
        scene.materials = matl.entries.iter().map(from_entry).collect();
    }
    for (key, (_, tex)) in &folder.textures {
        if let Ok(t) = tex {
            scene.add_texture(key, t.clone());
        }
    }
    let Some(mesh) = &folder.mesh else {
        return scene;
    };
    scene.skeleton = folder.skel.as_ref().and_then(|skel| {
        crate::anim::Skeleton::new(skel)
            .map_err(|e| {
                scene.warnings.push(format!(
                    "{}: {e}; the model is drawn in its stored pose and cannot be animated",
                    folder.path(SKEL_FILE).display()
                ))
            })
            .ok()
    });
    if let (Some(skel), Some(hlpb)) = (&mut scene.skeleton, &folder.hlpb) {
        for skipped in skel.set_helpers(hlpb) {
            scene.warnings.push(format!(
                "{}: constraint {skipped}; it is skipped",
                folder.path(HLPB_FILE).display()
            ));
        }
    }
    let flags = object_flags(mesh, folder.meshex.as_ref());
    // The light set model.xmb would name (no crate reads XMB): see `LightSet`.
    let light_set = crate::scene::LightSet::for_folder(&folder.dir);
    for (index, o) in mesh.objects.iter().enumerate() {
        let (hidden, cast_shadow) = flags[index];
        if hidden {
            continue;
        }
        let mut m = convert_object(o);
        m.cast_shadow = cast_shadow;
        m.light_set = light_set;
        let label = modl_label(folder, o);
        match material_problem(folder, &scene, o, label.as_deref()) {
            Some(warning) => scene.warnings.push(warning),
            None => m.material = label.clone(),
        }
        place_at_parent_bone(folder, o, &mut m);
        m.visible = crate::anim::default_visible(&o.name);
        if let Some(skel) = &scene.skeleton {
            bind_to_skeleton(folder, o, skel, &mut m, &mut scene.warnings);
        }
        if label.as_deref().is_some_and(|l| l.starts_with("RENORMAL_")) {
            let entry = folder
                .adj
                .as_ref()
                .and_then(|a| a.entries.iter().find(|e| e.mesh_object_index == index));
            if let Some(e) = entry {
                if let Some(n) = renormal(&m.positions, &e.vertex_adjacency) {
                    m.normals = Some(n);
                    m.adjacency = Some(e.vertex_adjacency.clone());
                }
            }
        }
        match m.check() {
            Ok(()) if m.indices.is_empty() => scene.warnings.push(format!(
                "{}: mesh {} has no triangles; it is skipped",
                folder.path(MESH_FILE).display(),
                o.name
            )),
            Ok(()) => scene.meshes.push(m),
            Err(e) => scene.warnings.push(format!(
                "{}: {e}; the mesh is skipped",
                folder.path(MESH_FILE).display()
            )),
        }
    }
    scene
}

/// Loads a model folder into a scene. Fails when `model.numshb` cannot be read (nothing could
/// be drawn); any other broken file is a warning in the scene and the rest still loads.
pub fn load(dir: &Path) -> Result<Scene> {
    let mut folder = read_folder(dir)?;
    if folder.mesh.is_none() {
        let path = folder.path(MESH_FILE);
        // The folder lists each file's problem as `Error::File` (see its doc): the mesh's is
        // the reason nothing can be drawn.
        return Err(folder
            .errors
            .drain(..)
            .find(|e| matches!(e, Error::File { path: p, .. } if *p == path))
            .unwrap_or_else(|| Error::file(&path, "missing")));
    }
    Ok(to_scene(&folder))
}
