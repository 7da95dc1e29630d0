//! Why a render came out as one flat colour, for the error that says so. "The model is
//! outside the view" is only the last guess: a skeleton whose bones cannot be inverted or
//! materials that lack the values their programs read (a JSON with an empty `vectors` list:
//! every CustomVector reads zero, so the colour is black and the alpha 0) give the same image.
use crate::anim::Binding;
use crate::scene::Scene;
use crate::shader_db::ShaderDatabase;

/// The likely reason a render of `scene` is blank, most specific first. Cheap (CPU only).
pub fn why_blank(scene: &Scene) -> String {
    degenerate_bones(scene)
        .or_else(|| missing_values(scene))
        .unwrap_or_else(|| {
            "the model is outside the view (check --camera, --target and --fov)".to_string()
        })
}

/// Drawn meshes that follow a bone with a zero or singular rest transform.
fn degenerate_bones(scene: &Scene) -> Option<String> {
    let skel = scene.skeleton.as_ref()?;
    let bad = skel.degenerate_bones();
    if bad.is_empty() {
        return None;
    }
    let follows_bad = |b: &Binding| match b {
        Binding::Rigid { bone } => bad.contains(bone),
        Binding::Skinned(inf) => inf.bones.iter().zip(&inf.weights).any(|(bones, w)| {
            bones
                .iter()
                .zip(w)
                .any(|(b, w)| *w > 0.0 && bad.contains(&(*b as usize)))
        }),
        Binding::Unbound => false,
    };
    let meshes: Vec<&str> = scene
        .meshes
        .iter()
        .filter(|m| m.material.is_some() && follows_bad(&m.binding))
        .map(|m| m.name.as_str())
        .collect();
    if meshes.is_empty() {
        return None;
    }
    let names: Vec<&str> = bad
        .iter()
        .take(3)
        .filter_map(|&i| skel.names().get(i).map(String::as_str))
        .collect();
    Some(format!(
        "bone(s) {} have a zero or singular transform in the skeleton, and {} mesh(es) ({}) \
         follow them (`check` reports degenerate-bone)",
        quoted(&names, bad.len()),
        meshes.len(),
        quoted(&meshes, meshes.len())
    ))
}

/// Every drawn material lacks CustomVector values its program reads.
fn missing_values(scene: &Scene) -> Option<String> {
    let db = ShaderDatabase::get();
    let mut lacking = Vec::new();
    let mut drawn = 0;
    for m in &scene.materials {
        if !scene
            .meshes
            .iter()
            .any(|mesh| mesh.material.as_ref() == Some(&m.label))
        {
            continue;
        }
        drawn += 1;
        let p = db.program(&m.shader.program)?;
        let missing: Vec<String> = (0..m.vectors.len())
            .filter(|&i| m.vectors[i].is_none() && p.reads_vector(i))
            .map(|i| format!("CustomVector{i}"))
            .collect();
        if missing.is_empty() {
            return None;
        }
        lacking.push((m.label.as_str(), missing));
    }
    let (label, first) = lacking.first()?;
    (lacking.len() == drawn).then(|| {
        format!(
            "every material lacks CustomVector values its program reads, which read as zero \
             (material '{label}' lacks {})",
            first.join(", ")
        )
    })
}

/// `'a', 'b', 'c'`, with "and N more" past what is shown.
fn quoted(names: &[&str], total: usize) -> String {
    let mut s = names
        .iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ");
    if total > names.len() {
        s.push_str(&format!(" and {} more", total - names.len()));
    }
    s
}
