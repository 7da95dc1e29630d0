//! Saving materials from the viewer. A model folder saves its `model.numatb` (through
//! ssbh_data, atomically, the original kept once as `model.numatb.bak`: `load::save`), and its
//! `model.numdlb` too when meshes changed material label (a rename, or a deleted material's
//! meshes moved to another); a glTF or
//! the demo scene saves `<model>.materials.json` (the demo: where the user chose, asked once) in
//! ssbh_data_json's format, which
//! `render --materials` and `view` read back. Parameters the editor does not model
//! (`Material::extra`) are written back unchanged.
use super::error::Result;
use super::AppError;
use crate::load::matl_json::{to_matl, write_json};
use crate::load::save::{save_numatb, save_numdlb_renames};
use crate::scene::Material;
use std::path::{Path, PathBuf};

pub trait MaterialSaver {
    /// Writes the materials of the model at `model` (or of a demo scene with no path) and
    /// returns the files written, the material file first. `renames` lists the materials
    /// relabelled since the last save as (old, new), to find their original entries;
    /// `mesh_relabels` the (old, new) material labels of the meshes, for the mesh assignment.
    fn save(
        &self,
        model: Option<&Path>,
        materials: &[Material],
        renames: &[(String, String)],
        mesh_relabels: &[(String, String)],
    ) -> Result<Vec<PathBuf>>;
}

/// The default saver: `model.numatb` (and `model.numdlb` after a rename) for a model folder,
/// else ssbh_data_json.
pub struct JsonSaver;

impl MaterialSaver for JsonSaver {
    fn save(
        &self,
        model: Option<&Path>,
        materials: &[Material],
        renames: &[(String, String)],
        mesh_relabels: &[(String, String)],
    ) -> Result<Vec<PathBuf>> {
        if let Some(dir) = model.filter(|m| m.join("model.numatb").is_file()) {
            let path = dir.join("model.numatb");
            let modl = dir.join("model.numdlb");
            // The numdlb also names materials for mesh objects the viewer did not load (hidden
            // by the numshexb): the renames reach those, the mesh relabels (a deleted
            // material's meshes moved) the loaded ones.
            let mut relabels: Vec<(String, String)> = renames.to_vec();
            for (old, new) in mesh_relabels {
                if !relabels.iter().any(|(o, _)| o == old) {
                    relabels.push((old.clone(), new.clone()));
                }
            }
            if !relabels.is_empty() && !modl.is_file() {
                return Err(AppError::RenameWithoutMeshes(modl));
            }
            save_numatb(&path, materials, renames)?;
            if relabels.is_empty() {
                return Ok(vec![path]);
            }
            save_numdlb_renames(&modl, &relabels)?;
            return Ok(vec![path, modl]);
        }
        if !renames.is_empty() || !mesh_relabels.is_empty() {
            return Err(AppError::RenameNeedsModelFolder);
        }
        let path = json_path(model);
        write_json(&path, &to_matl(materials, None))?;
        Ok(vec![path])
    }
}

/// Where [`JsonSaver`] writes the JSON for a model that is not a model folder.
pub fn json_path(model: Option<&Path>) -> PathBuf {
    match model {
        Some(m) if m.is_dir() => m.join("materials.json"),
        // Already the JSON (the demo's "save as" answer).
        Some(m)
            if m.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("json")) =>
        {
            m.to_path_buf()
        }
        Some(m) => {
            let stem = m
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_default();
            m.with_file_name(format!("{stem}.materials.json"))
        }
        // Not reached from the viewer, which asks where the demo saves.
        None => PathBuf::from("demo.materials.json"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::matl_json::{from_entry, to_entry};
    use crate::scene::{RenderPass, ShaderLabel};
    use glam::Vec4;

    #[test]
    fn entries_round_trip_through_ssbh_data() {
        let m = Material::new(
            "skin",
            ShaderLabel::new("SFX_PBS_010000000800826b", RenderPass::Sort),
        )
        .with_vector(13, Vec4::new(1.0, 0.5, 0.25, 1.0))
        .with_vector(30, Vec4::new(0.5, 1.0, 0.0, 0.0))
        .with_float(8, 0.4)
        .with_boolean(1, true)
        .with_texture(crate::scene::params::TextureSlot::Prm, "def_prm");
        let back = from_entry(&to_entry(&m, None));
        assert_eq!(back.vectors, m.vectors);
        assert_eq!(back.floats, m.floats);
        assert_eq!(back.booleans, m.booleans);
        assert_eq!(back.textures, m.textures);
        assert_eq!(back.shader, m.shader);
    }

    #[test]
    fn a_model_folder_saves_its_numatb_and_keeps_a_backup() {
        let dir = std::env::temp_dir().join(format!("smush_app_save_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let sample = crate::load::sample_folder::SampleFolder::new(1, 1).expect("sample");
        sample.write(&dir).expect("write");
        let mut scene = crate::load::load_model(&dir).expect("load");
        let before = std::fs::read(dir.join("model.numatb")).expect("numatb");
        scene.materials[0].vectors[3] = Some(Vec4::new(0.25, 0.5, 0.75, 1.0));
        let written = JsonSaver
            .save(Some(&dir), &scene.materials, &[], &[])
            .expect("save");
        assert_eq!(written, vec![dir.join("model.numatb")]);
        assert_eq!(
            std::fs::read(dir.join("model.numatb.bak")).expect("bak"),
            before
        );
        let back = crate::load::load_model(&dir).expect("reload");
        assert_eq!(
            back.materials[0].vectors[3],
            Some(Vec4::new(0.25, 0.5, 0.75, 1.0))
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_rename_reaches_the_numdlb_even_when_no_loaded_mesh_changed_label() {
        // Mesh objects the numshexb hides are not loaded, so no mesh relabel names them; the
        // rename must still reach their numdlb entries.
        let dir = std::env::temp_dir().join(format!("smush_app_rename_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        crate::load::sample_folder::SampleFolder::new(1, 1)
            .expect("sample")
            .write(&dir)
            .expect("write");
        let mut scene = crate::load::load_model(&dir).expect("load");
        let old = scene.materials[0].label.clone();
        scene.materials[0].label = "renamed".into();
        let written = JsonSaver
            .save(
                Some(&dir),
                &scene.materials,
                &[(old, "renamed".to_string())],
                &[],
            )
            .expect("save");
        assert_eq!(written.len(), 2, "{written:?}");
        let modl =
            ssbh_data::modl_data::ModlData::from_file(dir.join("model.numdlb")).expect("modl");
        assert_eq!(modl.entries[0].material_label, "renamed");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
