//! Several model folders as one scene: a fighter's body with its weapon and effect folders
//! (`…/model/body/c00`, `…/model/sword/c00`), drawn together the way the game shows them.
//!
//! Which folders go together ([`slot_groups`]): the model folders under one directory that end
//! in the same costume slot (`c00`, `c01`, …) form one scene, the `body` folder first; a folder
//! not named like a slot stays on its own.
//!
//! Merging ([`merge`]) keeps every name it can, so an animation made for the body still finds
//! its bones, meshes and materials:
//! - materials and meshes are appended folder by folder (each folder's ranges are kept in
//!   [`ScenePart`]); a material label an earlier folder already used becomes `part/label`;
//! - textures are shared by name when the data is the same; a name an earlier folder used for
//!   other data becomes `part/name` in this folder's materials;
//! - skeletons are laid end to end ([`Skeleton::concat`]): bone lookups by name find the first
//!   folder's bone, and each mesh's binding moves by the bones before its folder.
//!
//! Saving gives each folder its own labels and texture names back
//! ([`ScenePart::own_materials`]).
use crate::anim::{Binding, Skeleton};
use crate::scene::{Scene, ScenePart};
use std::path::{Path, PathBuf};

/// Model folders grouped into scenes by costume slot (see the module docs), in `found`'s
/// order of first appearance; a group of one is a folder shown alone.
pub fn slot_groups(found: &[PathBuf]) -> Vec<Vec<PathBuf>> {
    let mut groups: Vec<(Option<String>, Vec<PathBuf>)> = Vec::new();
    for f in found {
        let slot = slot_of(f);
        match slot
            .as_ref()
            .and_then(|s| groups.iter_mut().find(|(k, _)| k.as_ref() == Some(s)))
        {
            Some((_, g)) => g.push(f.clone()),
            None => groups.push((slot, vec![f.clone()])),
        }
    }
    groups
        .into_iter()
        .map(|(_, mut g)| {
            // The body first: its skeleton's names win, and it names the scene.
            g.sort_by_key(|p| (part_name(p) != "body", p.clone()));
            g
        })
        .collect()
}

/// `c00`…`c99` (any case) when the folder is a costume slot.
fn slot_of(dir: &Path) -> Option<String> {
    let name = dir.file_name()?.to_str()?.to_ascii_lowercase();
    let digits = name.strip_prefix('c')?;
    (digits.len() == 2 && digits.bytes().all(|b| b.is_ascii_digit())).then_some(name)
}

/// The folder above a costume slot (`body` for `…/body/c00`), else the folder's own name.
pub fn part_name(dir: &Path) -> String {
    let own = dir.file_name().map(|n| n.to_string_lossy().into_owned());
    let above = dir
        .parent()
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned());
    match (slot_of(dir), above, own) {
        (Some(_), Some(above), _) => above,
        (_, _, Some(own)) => own,
        _ => dir.display().to_string(),
    }
}

/// One scene of `parts` (each a folder and its loaded scene), in order.
pub fn merge(parts: Vec<(PathBuf, Scene)>) -> Scene {
    let names: Vec<String> = parts.iter().map(|(d, _)| part_name(d)).collect();
    let slot = parts.first().and_then(|(d, _)| slot_of(d));
    let mut out = Scene {
        name: match slot {
            Some(s) => format!("{s}: {}", names.join(" + ")),
            None => names.join(" + "),
        },
        ..Default::default()
    };
    let (skeleton, offsets) = {
        let skeletons: Vec<&Skeleton> = parts
            .iter()
            .filter_map(|(_, s)| s.skeleton.as_ref())
            .collect();
        Skeleton::concat(&skeletons)
    };
    let mut next_offset = offsets.into_iter();
    for ((dir, mut scene), name) in parts.into_iter().zip(names) {
        let bone_offset = if scene.skeleton.is_some() {
            next_offset.next().unwrap_or(0)
        } else {
            0
        };
        let mut part = ScenePart {
            dir,
            name: name.clone(),
            materials: 0..0,
            meshes: 0..0,
            renamed_labels: Vec::new(),
            renamed_textures: Vec::new(),
        };
        // Textures: shared when equal, renamed in this folder's materials when not.
        let mut texture_renames: Vec<(String, String)> = Vec::new();
        for (key, data) in std::mem::take(&mut scene.textures) {
            match out.textures.get(&key) {
                Some(existing) if *existing == data => {}
                Some(_) => {
                    let merged = format!("{name}/{key}");
                    out.textures.insert(merged.to_ascii_lowercase(), data);
                    texture_renames.push((key, merged));
                }
                None => {
                    out.textures.insert(key, data);
                }
            }
        }
        // Labels: renamed when an earlier folder has them.
        let start = out.materials.len();
        let mut label_renames: Vec<(String, String)> = Vec::new();
        for mut m in scene.materials {
            if out.material_index(&m.label).is_some() {
                let merged = format!("{name}/{}", m.label);
                label_renames.push((m.label.clone(), merged.clone()));
                part.renamed_labels.push((merged.clone(), m.label.clone()));
                m.label = merged;
            }
            for t in m.textures.iter_mut().flatten() {
                let key = t.to_ascii_lowercase();
                if let Some((_, merged)) = texture_renames.iter().find(|(k, _)| *k == key) {
                    part.renamed_textures.push((merged.clone(), t.clone()));
                    *t = merged.clone();
                }
            }
            out.materials.push(m);
        }
        part.materials = start..out.materials.len();
        let start = out.meshes.len();
        for mut mesh in scene.meshes {
            if let Some(label) = &mesh.material {
                if let Some((_, merged)) = label_renames.iter().find(|(own, _)| own == label) {
                    mesh.material = Some(merged.clone());
                }
            }
            offset_binding(&mut mesh.binding, bone_offset);
            out.meshes.push(mesh);
        }
        part.meshes = start..out.meshes.len();
        out.warnings
            .extend(scene.warnings.into_iter().map(|w| format!("{name}: {w}")));
        out.parts.push(part);
    }
    out.skeleton = (!skeleton.is_empty()).then_some(skeleton);
    out
}

fn offset_binding(binding: &mut Binding, by: usize) {
    match binding {
        Binding::Skinned(inf) => {
            for b in inf.bones.iter_mut().flatten() {
                *b += by as u32;
            }
        }
        Binding::Rigid { bone } => *bone += by,
        Binding::Unbound => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::demo::quad;
    use crate::scene::params::TextureSlot;
    use crate::scene::{Material, RenderPass, ShaderLabel, TextureData};
    use glam::{Mat4, Vec2, Vec3};
    use ssbh_data::skel_data::{BillboardType, BoneData, SkelData};

    fn skeleton(names: &[&str]) -> Skeleton {
        let bones = names
            .iter()
            .enumerate()
            .map(|(i, n)| BoneData {
                name: n.to_string(),
                transform: Mat4::from_translation(Vec3::X * i as f32).to_cols_array_2d(),
                parent_index: i.checked_sub(1),
                billboard_type: BillboardType::Disabled,
            })
            .collect();
        let data = SkelData {
            major_version: 1,
            minor_version: 0,
            bones,
        };
        Skeleton::new(&data).unwrap()
    }

    /// A folder's scene: one quad with material `label` using texture `tex` (1 pixel `rgba`),
    /// rigid under its skeleton's last bone.
    fn folder(label: &str, tex: &str, rgba: [u8; 4], bones: &[&str]) -> Scene {
        let mut s = Scene {
            skeleton: Some(skeleton(bones)),
            ..Default::default()
        };
        s.add_texture(tex, TextureData::solid(rgba, true));
        let m = Material::new(
            label,
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_texture(TextureSlot::Col, tex);
        let mut q = quad(label, Vec3::ZERO, Vec2::ONE);
        q.material = Some(label.into());
        q.binding = Binding::Rigid {
            bone: bones.len() - 1,
        };
        s.materials.push(m);
        s.meshes.push(q);
        s
    }

    #[test]
    fn folders_of_one_slot_go_together_body_first() {
        let p = |s: &str| PathBuf::from(s);
        let found = [
            p("m/model/arrow/c00"),
            p("m/model/arrow/c01"),
            p("m/model/body/c00"),
            p("m/model/body/c01"),
            p("m/model/extra"),
        ];
        assert_eq!(
            slot_groups(&found),
            vec![
                vec![p("m/model/body/c00"), p("m/model/arrow/c00")],
                vec![p("m/model/body/c01"), p("m/model/arrow/c01")],
                vec![p("m/model/extra")],
            ]
        );
        assert_eq!(part_name(&p("m/model/arrow/c00")), "arrow");
        assert_eq!(part_name(&p("m/model/extra")), "extra");
    }

    #[test]
    fn clashing_labels_and_textures_are_renamed_and_saving_gives_them_back() {
        let body = folder("mat", "col", [255, 0, 0, 255], &["Trans", "Hip"]);
        // Same label, same texture name with other pixels, a bone name the body has too.
        let sword = folder("mat", "col", [0, 0, 255, 255], &["Trans", "Blade", "Tip"]);
        // Same texture data as the body's: shared.
        let shield = folder("shield_mat", "col", [255, 0, 0, 255], &["Shield"]);
        let scene = merge(vec![
            (PathBuf::from("f/body/c00"), body),
            (PathBuf::from("f/sword/c00"), sword),
            (PathBuf::from("f/shield/c00"), shield),
        ]);
        assert_eq!(scene.name, "c00: body + sword + shield");
        let labels: Vec<&str> = scene.materials.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(labels, ["mat", "sword/mat", "shield_mat"]);
        let mesh_mats: Vec<_> = scene.meshes.iter().map(|m| m.material.clone()).collect();
        assert_eq!(
            mesh_mats,
            [
                Some("mat".into()),
                Some("sword/mat".into()),
                Some("shield_mat".into())
            ]
        );
        let col = |i: usize| scene.materials[i].textures[TextureSlot::Col.index()].clone();
        assert_eq!(col(0).as_deref(), Some("col"));
        assert_eq!(col(1).as_deref(), Some("sword/col"));
        assert_eq!(col(2).as_deref(), Some("col"));
        assert_eq!(scene.textures.len(), 2);
        assert_eq!(scene.textures["sword/col"].data, vec![0, 0, 255, 255]);
        // Bones end to end: the sword's bones follow the body's two, the shield's its three.
        let skel = scene.skeleton.as_ref().unwrap();
        assert_eq!(skel.len(), 6);
        assert_eq!(skel.bone_index("Trans"), Some(0), "the body's Trans wins");
        assert_eq!(skel.bone_index("Tip"), Some(4));
        assert_eq!(skel.parent(3), Some(2));
        let bones: Vec<_> = scene.meshes.iter().map(|m| m.binding.clone()).collect();
        assert_eq!(
            bones,
            [
                Binding::Rigid { bone: 1 },
                Binding::Rigid { bone: 4 },
                Binding::Rigid { bone: 5 }
            ]
        );
        // Saving: each folder gets its own names back.
        let sword = &scene.parts[1];
        assert_eq!(sword.materials, 1..2);
        let own = sword.own_materials(&scene.materials);
        assert_eq!(own[0].label, "mat");
        assert_eq!(
            own[0].textures[TextureSlot::Col.index()].as_deref(),
            Some("col")
        );
        assert_eq!(
            scene.parts[0].own_materials(&scene.materials)[0].label,
            "mat"
        );
    }
}
