//! Changes of the material list: add, duplicate, delete, move, sort. Each is a function from
//! one [`Layout`] to the next, so the viewer records the pair as one undo step and saving
//! writes the list in its new order. Meshes find their material by label, so they follow a
//! move by themselves; a delete moves the deleted material's meshes to the material the user
//! picks (or refuses while meshes use it and none is picked).
use crate::app::document::Layout;
use crate::scene::Material;

/// `base`, or `base_copy`, `base_copy2`, … : the first label no material in `materials` has.
pub fn unique_label(materials: &[Material], base: &str) -> String {
    let taken = |l: &str| materials.iter().any(|m| m.label == l);
    if !taken(base) {
        return base.to_string();
    }
    (1..)
        .map(|n| {
            if n == 1 {
                format!("{base}_copy")
            } else {
                format!("{base}_copy{n}")
            }
        })
        .find(|l| !taken(l))
        .unwrap_or_else(|| base.to_string())
}

/// `m` inserted at `at` (clamped to the end) under a label of its own. Returns the layout and
/// the new material's index.
pub fn insert(layout: &Layout, mut m: Material, at: usize) -> (Layout, usize) {
    let mut next = layout.clone();
    m.label = unique_label(&next.materials, &m.label);
    let at = at.min(next.materials.len());
    next.materials.insert(at, m);
    next.origin.insert(at, None);
    (next, at)
}

/// A copy of material `i` right after it, labelled `<label>_copy`; no mesh uses it yet.
pub fn duplicate(layout: &Layout, i: usize) -> Option<(Layout, usize)> {
    let m = layout.materials.get(i)?.clone();
    Some(insert(layout, m, i + 1))
}

/// Why a delete was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DeleteRefused {
    NoSuchMaterial,
    /// Meshes use the material and no other material was picked for them.
    MeshesNeedAMaterial(usize),
}

impl std::fmt::Display for DeleteRefused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DeleteRefused::NoSuchMaterial => write!(f, "no such material"),
            DeleteRefused::MeshesNeedAMaterial(n) => write!(
                f,
                "{n} mesh{} use{} this material: pick the material {} move{} to",
                if *n == 1 { "" } else { "es" },
                if *n == 1 { "s" } else { "" },
                if *n == 1 { "it" } else { "they" },
                if *n == 1 { "s" } else { "" },
            ),
        }
    }
}

/// Material `i` removed; its meshes move to material `meshes_to` (an index in the list before
/// the delete). Returns the layout and the index `meshes_to` has afterwards.
pub fn delete(
    layout: &Layout,
    i: usize,
    meshes_to: Option<usize>,
) -> Result<(Layout, Option<usize>), DeleteRefused> {
    let label = &layout
        .materials
        .get(i)
        .ok_or(DeleteRefused::NoSuchMaterial)?
        .label;
    let users = layout
        .mesh_materials
        .iter()
        .filter(|l| l.as_deref() == Some(label.as_str()))
        .count();
    let target = meshes_to.filter(|&t| t != i && t < layout.materials.len());
    if users > 0 && target.is_none() {
        return Err(DeleteRefused::MeshesNeedAMaterial(users));
    }
    let mut next = layout.clone();
    if let Some(t) = target {
        let to = layout.materials[t].label.clone();
        for l in &mut next.mesh_materials {
            if l.as_deref() == Some(label.as_str()) {
                *l = Some(to.clone());
            }
        }
    }
    next.materials.remove(i);
    next.origin.remove(i);
    Ok((next, target.map(|t| if t > i { t - 1 } else { t })))
}

/// Material `i` moved to index `to` (clamped). Returns the layout and its new index.
pub fn move_to(layout: &Layout, i: usize, to: usize) -> Option<(Layout, usize)> {
    if i >= layout.materials.len() {
        return None;
    }
    let mut next = layout.clone();
    let to = to.min(next.materials.len() - 1);
    let m = next.materials.remove(i);
    let o = next.origin.remove(i);
    next.materials.insert(to, m);
    next.origin.insert(to, o);
    Some((next, to))
}

/// The list sorted by label (case-insensitive, stable), as SSBH Editor's sort does.
pub fn sort_by_label(layout: &Layout) -> Layout {
    let mut order: Vec<usize> = (0..layout.materials.len()).collect();
    order.sort_by_key(|&i| layout.materials[i].label.to_lowercase());
    Layout {
        materials: order.iter().map(|&i| layout.materials[i].clone()).collect(),
        origin: order.iter().map(|&i| layout.origin[i]).collect(),
        mesh_materials: layout.mesh_materials.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{RenderPass, ShaderLabel};

    fn layout(labels: &[&str], meshes: &[&str]) -> Layout {
        let shader = ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque);
        Layout {
            materials: labels
                .iter()
                .map(|l| Material::new(l, shader.clone()))
                .collect(),
            mesh_materials: meshes.iter().map(|m| Some(m.to_string())).collect(),
            origin: (0..labels.len()).map(Some).collect(),
        }
    }

    fn labels(l: &Layout) -> Vec<&str> {
        l.materials.iter().map(|m| m.label.as_str()).collect()
    }

    #[test]
    fn duplicate_inserts_a_copy_with_a_free_label_after_the_original() {
        let l = layout(&["a", "a_copy", "b"], &["a"]);
        let (next, i) = duplicate(&l, 0).unwrap();
        assert_eq!(labels(&next), ["a", "a_copy2", "a_copy", "b"]);
        assert_eq!(i, 1);
        assert_eq!(next.origin, [Some(0), None, Some(1), Some(2)]);
        assert_eq!(next.mesh_materials, l.mesh_materials, "no mesh moves");
    }

    #[test]
    fn delete_moves_the_meshes_or_refuses_without_a_target() {
        let l = layout(&["a", "b", "c"], &["a", "b", "b", "c"]);
        assert_eq!(
            delete(&l, 1, None).unwrap_err(),
            DeleteRefused::MeshesNeedAMaterial(2)
        );
        assert!(delete(&l, 1, Some(1)).is_err(), "not onto itself");
        let (next, to) = delete(&l, 1, Some(2)).unwrap();
        assert_eq!(labels(&next), ["a", "c"]);
        assert_eq!(to, Some(1));
        assert_eq!(next.origin, [Some(0), Some(2)]);
        let meshes: Vec<_> = next.mesh_materials.iter().flatten().cloned().collect();
        assert_eq!(meshes, ["a", "c", "c", "c"]);
        let unused = layout(&["a", "b"], &["a"]);
        assert_eq!(labels(&delete(&unused, 1, None).unwrap().0), ["a"]);
    }

    #[test]
    fn move_and_sort_keep_each_material_with_its_origin() {
        let l = layout(&["b", "C", "a"], &[]);
        let (next, i) = move_to(&l, 0, 2).unwrap();
        assert_eq!((labels(&next), i), (vec!["C", "a", "b"], 2));
        assert_eq!(next.origin, [Some(1), Some(2), Some(0)]);
        let sorted = sort_by_label(&l);
        assert_eq!(labels(&sorted), ["a", "b", "C"]);
        assert_eq!(sorted.origin, [Some(2), Some(0), Some(1)]);
    }
}
