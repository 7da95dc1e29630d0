//! The skeleton and animation rules of `check`: skin weights, influences and parent bones
//! against the skeleton, and nuanmb tracks against the model. All warnings: the game draws
//! the model, wrongly (a vertex whose weights do not sum to 1 shrinks toward the origin or
//! overshoots; an influence of a bone the skeleton lacks does not move its vertices; a track
//! naming nothing animates nothing).
use super::check::{CheckReport, Severity};
use crate::anim::{visibility_key, Animation, Skeleton, MAX_INFLUENCES, MAX_WHOLE_FRAMES};
use crate::load::model_folder::{ModelFolder, HLPB_FILE, MESH_FILE, SKEL_FILE};
use std::path::Path;

/// How far a vertex's weights may sum from 1 (the files store weights as 32-bit floats;
/// exporters normalise to about 1e-6).
pub const WEIGHT_SUM_TOLERANCE: f32 = 0.01;

/// The skinning rules for one folder (and its helper bones).
pub fn check_skinning(folder: &ModelFolder, r: &mut CheckReport) {
    let skel = folder.skel.as_ref().and_then(|s| Skeleton::new(s).ok());
    if let (Some(mut s), Some(h)) = (skel.clone(), &folder.hlpb) {
        for skipped in s.set_helpers(h) {
            r.push(
                Severity::Warning,
                "helper-unknown-bone",
                &folder.path(HLPB_FILE),
                "helper bones",
                format!("constraint {skipped} in {SKEL_FILE}: the constraint does nothing"),
                "rename the bones in model.nuhlpb to match the skeleton, or re-export it with it",
            );
        }
    }
    if let Some(s) = &skel {
        check_degenerate(folder, s, r);
    }
    let Some(mesh) = &folder.mesh else { return };
    let mesh_path = folder.path(MESH_FILE);
    for o in &mesh.objects {
        let subject = format!("mesh '{}'", o.name);
        let has_bone = |name: &str| skel.as_ref().is_none_or(|s| s.bone_index(name).is_some());
        if o.bone_influences.is_empty() {
            if !o.parent_bone_name.is_empty() && !has_bone(&o.parent_bone_name) {
                r.push(
                    Severity::Warning,
                    "unknown-bone",
                    &mesh_path,
                    &subject,
                    format!(
                        "its parent bone '{}' is not in {SKEL_FILE}: the mesh stays at the origin \
                         and follows no bone",
                        o.parent_bone_name
                    ),
                    "re-export the mesh parented to a bone of this skeleton",
                );
            }
            continue;
        }
        let mut unknown: Vec<&str> = o
            .bone_influences
            .iter()
            .map(|i| i.bone_name.as_str())
            .filter(|b| !has_bone(b))
            .collect();
        unknown.dedup();
        if !unknown.is_empty() {
            r.push(
                Severity::Warning,
                "unknown-bone",
                &mesh_path,
                &subject,
                format!(
                    "skin weights name bones {SKEL_FILE} lacks ({}): their vertices do not move \
                     with the skeleton",
                    unknown.join(", ")
                ),
                "re-export the mesh with this skeleton, or rename the bones to match",
            );
        }
        let n = o.positions.first().map_or(0, |p| p.data.len());
        let mut sums = vec![0f32; n];
        let mut counts = vec![0usize; n];
        for inf in &o.bone_influences {
            for w in &inf.vertex_weights {
                if let Some(s) = sums.get_mut(w.vertex_index as usize) {
                    *s += w.vertex_weight;
                    counts[w.vertex_index as usize] += 1;
                }
            }
        }
        let off: Vec<(usize, f32)> = sums
            .iter()
            .enumerate()
            .filter(|(_, s)| (**s - 1.0).abs() > WEIGHT_SUM_TOLERANCE)
            .map(|(v, s)| (v, *s))
            .collect();
        if let Some(&(v, s)) = off.first() {
            r.push(
                Severity::Warning,
                "skin-weights-sum",
                &mesh_path,
                &subject,
                format!(
                    "{} of {n} vertices have skin weights that do not sum to 1 (vertex {v}: \
                     {s:.3}); they shrink toward the bone or overshoot when it moves",
                    off.len()
                ),
                "normalise the weights in your 3D tool before exporting",
            );
        }
        let over = counts.iter().filter(|c| **c > MAX_INFLUENCES).count();
        if over > 0 {
            r.push(
                Severity::Warning,
                "too-many-influences",
                &mesh_path,
                &subject,
                format!(
                    "{over} vertices have more than {MAX_INFLUENCES} bone influences; the game \
                     (and this viewer) keep the {MAX_INFLUENCES} largest"
                ),
                format!("limit influences to {MAX_INFLUENCES} a vertex before exporting"),
            );
        }
    }
}

/// Bones whose rest transform cannot be inverted (`Skeleton::degenerate_bones`): an error when
/// a mesh follows one (its vertices are not drawn), a warning otherwise.
fn check_degenerate(folder: &ModelFolder, skel: &Skeleton, r: &mut CheckReport) {
    let objects = folder.mesh.as_ref().map_or(&[][..], |m| &m.objects[..]);
    for bone in skel.degenerate_bones() {
        let Some(name) = skel.names().get(bone) else {
            continue;
        };
        let followers: Vec<&str> = objects
            .iter()
            .filter(|o| {
                o.parent_bone_name == *name
                    || o.bone_influences.iter().any(|i| i.bone_name == *name)
            })
            .map(|o| o.name.as_str())
            .collect();
        let (severity, effect) = if followers.is_empty() {
            (Severity::Warning, "no mesh follows it yet".to_string())
        } else {
            (
                Severity::Error,
                format!(
                    "the meshes that follow it ({}) collapse or vanish when posed",
                    followers.join(", ")
                ),
            )
        };
        r.push(
            severity,
            "degenerate-bone",
            &folder.path(SKEL_FILE),
            format!("bone '{name}'"),
            format!(
                "its rest transform (with its parents') is zero or singular, so it cannot be \
                 inverted for skinning: {effect}"
            ),
            "give the bone a non-zero scale in your 3D tool and re-export the skeleton",
        );
    }
}

/// The rules for one animation played on `folder`'s model; `path` names the nuanmb.
pub fn check_animation(folder: &ModelFolder, path: &Path, r: &mut CheckReport) {
    let anim = match Animation::from_file(path) {
        Ok(a) => a,
        Err(e) => {
            // The report names the file; the error's own prefix would say it twice.
            let text = e.to_string();
            let prefix = format!("{}: ", path.display());
            r.push(
                Severity::Error,
                "unreadable-file",
                path,
                "",
                text.strip_prefix(&prefix).unwrap_or(&text).to_string(),
                "re-export the animation or restore it from a backup",
            );
            return;
        }
    };
    if anim.is_absurdly_long() {
        r.push(
            Severity::Warning,
            "anim-absurd-length",
            path,
            "",
            format!(
                "the final frame index is {} ({} frames at 60 fps is {:.0} minutes): longer than \
                 any motion the game plays, so the header is likely damaged; render --gif/--apng \
                 refuse the whole animation beyond {MAX_WHOLE_FRAMES} frames",
                anim.final_frame,
                anim.frame_count(),
                anim.frame_count() / 3600.0
            ),
            "set final_frame_index to the last key frame (ssbh_editor or ssbh_data_json), or \
             render a part with --frames A..B",
        );
    }
    if let Some(skel) = folder.skel.as_ref().and_then(|s| Skeleton::new(s).ok()) {
        let missing = skel.missing_bones(&anim);
        if !missing.is_empty() {
            r.push(
                Severity::Warning,
                "anim-unknown-bone",
                path,
                "",
                format!(
                    "transform tracks name bones {} lacks: {}",
                    folder.path(SKEL_FILE).display(),
                    missing.join(", ")
                ),
                "check that the animation belongs to this model (or its skeleton)",
            );
        }
    }
    let objects: Vec<&str> = folder
        .mesh
        .as_ref()
        .map(|m| m.objects.iter().map(|o| o.name.as_str()).collect())
        .unwrap_or_default();
    let unmatched: Vec<&str> = anim
        .visibility
        .iter()
        .map(|t| t.name())
        .filter(|n| {
            !objects
                .iter()
                .any(|o| visibility_key(o).eq_ignore_ascii_case(n))
        })
        .collect();
    if !unmatched.is_empty() {
        r.push(
            Severity::Warning,
            "anim-unknown-mesh",
            path,
            "",
            format!(
                "visibility tracks name mesh objects the model lacks: {}",
                unmatched.join(", ")
            ),
            "a track drives the mesh objects named TRACK_VIS_…; rename the track or the mesh",
        );
    }
    let labels: Vec<&str> = folder
        .matl
        .as_ref()
        .map(|m| {
            m.entries
                .iter()
                .map(|e| e.material_label.as_str())
                .collect()
        })
        .unwrap_or_default();
    let mut missing: Vec<&str> = anim
        .materials
        .iter()
        .map(|t| t.material())
        .filter(|m| !labels.contains(m))
        .collect();
    missing.dedup();
    if !missing.is_empty() {
        r.push(
            Severity::Warning,
            "anim-unknown-material",
            path,
            "",
            format!(
                "material tracks name materials the model lacks: {}",
                missing.join(", ")
            ),
            "material tracks name materials by label: rename the track or the material",
        );
    }
}
