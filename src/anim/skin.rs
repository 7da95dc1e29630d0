//! CPU skinning: the reference the GPU skinning pass is tested against.
//!
//! A mesh object is bound one of three ways ([`Binding`]):
//! - **skinned**: it has bone influences (ssbh_data `BoneInfluence`: a bone name and
//!   `(vertex, weight)` pairs). Each vertex keeps at most [`MAX_INFLUENCES`] = 4 influences, the
//!   game's limit (shared/reference/material_facts.md §9.3); a vertex with more keeps its 4
//!   largest weights and is counted so `check` can report it. Weights are used as stored, not
//!   renormalised, so a model shows what its file holds; `check` is the place that warns when
//!   they do not sum to 1. A vertex no influence names stays where it is.
//!   `p' = Σ wᵢ Sᵢ p` with `Sᵢ` the bone's skinning matrix (world × inverse rest world).
//! - **rigid**: no influences but a parent bone. Such vertices are stored in the bone's space
//!   (ssbh_data: "transformed by the parent bone's world transform"), so they take the bone's
//!   animated world matrix. The loader today bakes the rest world matrix into them instead; the
//!   GPU pass must start from the stored vertices.
//! - **unbound**: neither (or an unknown parent bone): drawn as stored.
//!
//! Normals use each bone's normal matrix (the inverse transpose, [`super::pose::normal_matrix`])
//! blended by the same weights and renormalised, so they stay perpendicular to the surface under
//! non-uniform scale. Tangents are surface directions: they take the skinning matrix itself and
//! are renormalised, keeping w (the bitangent sign). The normal and tangent are not
//! re-orthogonalised here: the model shader normalises its frame per fragment and rebuilds the
//! bitangent (material_facts §9.2).
use glam::{Mat3, Mat4, Vec3, Vec4};
use ssbh_data::mesh_data::{AttributeData, MeshObjectData, VectorData};

use super::error::AnimError;
use super::pose::{Pose, Skeleton};

/// The game's number of bone influences per vertex.
pub const MAX_INFLUENCES: usize = 4;

/// Up to four `(bone, weight)` pairs per vertex, in the layout the GPU pass uploads; unused
/// slots have weight 0 and bone 0.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VertexInfluences {
    pub bones: Vec<[u32; MAX_INFLUENCES]>,
    pub weights: Vec<[f32; MAX_INFLUENCES]>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Binding {
    Skinned(VertexInfluences),
    Rigid { bone: usize },
    Unbound,
}

/// A mesh object's binding, with what had to be dropped (for `check` and warnings).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshBinding {
    pub binding: Binding,
    /// Influence or parent bone names the skeleton lacks (their influences are skipped).
    pub unknown_bones: Vec<String>,
    /// Vertices that had more than [`MAX_INFLUENCES`] influences.
    pub truncated_vertices: usize,
}

/// Binds a mesh object to a skeleton; `vertex_count` is the object's vertex count.
pub fn bind(
    object: &MeshObjectData,
    skel: &Skeleton,
    vertex_count: usize,
) -> Result<MeshBinding, AnimError> {
    let mut unknown_bones = Vec::new();
    if object.bone_influences.is_empty() {
        let binding = if object.parent_bone_name.is_empty() {
            Binding::Unbound
        } else if let Some(bone) = skel.bone_index(&object.parent_bone_name) {
            Binding::Rigid { bone }
        } else {
            unknown_bones.push(object.parent_bone_name.clone());
            Binding::Unbound
        };
        return Ok(MeshBinding {
            binding,
            unknown_bones,
            truncated_vertices: 0,
        });
    }

    // Gather every influence per vertex, then keep the largest four.
    let mut all: Vec<Vec<(u32, f32)>> = vec![Vec::new(); vertex_count];
    for influence in &object.bone_influences {
        let Some(bone) = skel.bone_index(&influence.bone_name) else {
            if !unknown_bones.contains(&influence.bone_name) {
                unknown_bones.push(influence.bone_name.clone());
            }
            continue;
        };
        for w in &influence.vertex_weights {
            let slot =
                all.get_mut(w.vertex_index as usize)
                    .ok_or_else(|| AnimError::InfluenceVertex {
                        mesh: object.name.clone(),
                        bone: influence.bone_name.clone(),
                        vertex: w.vertex_index,
                        count: vertex_count,
                    })?;
            if !w.vertex_weight.is_finite() {
                return Err(AnimError::BadWeight {
                    mesh: object.name.clone(),
                    bone: influence.bone_name.clone(),
                    vertex: w.vertex_index,
                });
            }
            slot.push((bone as u32, w.vertex_weight));
        }
    }
    let mut out = VertexInfluences {
        bones: Vec::with_capacity(vertex_count),
        weights: Vec::with_capacity(vertex_count),
    };
    let mut truncated_vertices = 0;
    for mut list in all {
        if list.len() > MAX_INFLUENCES {
            truncated_vertices += 1;
            // Largest weights first; a stable sort keeps the file's order among equal weights.
            list.sort_by(|a, b| b.1.total_cmp(&a.1));
            list.truncate(MAX_INFLUENCES);
        }
        let mut bones = [0u32; MAX_INFLUENCES];
        let mut weights = [0f32; MAX_INFLUENCES];
        for (k, (b, w)) in list.into_iter().enumerate() {
            bones[k] = b;
            weights[k] = w;
        }
        out.bones.push(bones);
        out.weights.push(weights);
    }
    Ok(MeshBinding {
        binding: Binding::Skinned(out),
        unknown_bones,
        truncated_vertices,
    })
}

/// A mesh object's vertex attributes (Position0, Normal0, Tangent0). Normals and tangents may
/// be empty when the mesh lacks them; otherwise they have one value per position.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SkinVertices {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub tangents: Vec<Vec4>,
}

impl SkinVertices {
    /// The object's first position, normal and tangent attributes (Position0, Normal0,
    /// Tangent0). A tangent keeps its stored w (the bitangent sign; ssbh_data's
    /// `to_vec4_with_w` would overwrite it); one stored without w gets w = 1.
    pub fn from_object(object: &MeshObjectData) -> SkinVertices {
        let first = |a: &[AttributeData]| -> Vec<Vec4> {
            match a.first().map(|a| &a.data) {
                Some(VectorData::Vector4(v)) => v.iter().map(|x| Vec4::from(*x)).collect(),
                Some(VectorData::Vector3(v)) => {
                    v.iter().map(|x| Vec3::from(*x).extend(1.0)).collect()
                }
                Some(VectorData::Vector2(v)) => {
                    v.iter().map(|[x, y]| Vec4::new(*x, *y, 0.0, 1.0)).collect()
                }
                None => Vec::new(),
            }
        };
        SkinVertices {
            positions: first(&object.positions)
                .iter()
                .map(|v| v.truncate())
                .collect(),
            normals: first(&object.normals)
                .iter()
                .map(|v| v.truncate())
                .collect(),
            tangents: first(&object.tangents),
        }
    }
}

/// Moves `input` with `pose` as `binding` says.
pub fn skin(
    mesh: &str,
    input: &SkinVertices,
    binding: &Binding,
    pose: &Pose,
) -> Result<SkinVertices, AnimError> {
    let n = input.positions.len();
    for (attribute, found) in [
        ("Normal0", input.normals.len()),
        ("Tangent0", input.tangents.len()),
    ] {
        if found != 0 && found != n {
            return Err(AnimError::AttributeLength {
                mesh: mesh.to_string(),
                attribute,
                found,
                count: n,
            });
        }
    }
    match binding {
        Binding::Unbound => Ok(input.clone()),
        Binding::Rigid { bone } => {
            let m = pose.world.get(*bone).copied().unwrap_or(Mat4::IDENTITY);
            let nm = super::pose::normal_matrix(Mat3::from_mat4(m));
            Ok(transform_all(input, |_| (m, nm)))
        }
        Binding::Skinned(inf) => {
            if inf.bones.len() != n {
                return Err(AnimError::AttributeLength {
                    mesh: mesh.to_string(),
                    attribute: "bone influences",
                    found: inf.bones.len(),
                    count: n,
                });
            }
            Ok(transform_all(input, |v| blend(inf, v, pose)))
        }
    }
}

/// The weighted sum of the vertex's skinning and normal matrices; identity for a vertex no
/// influence names.
fn blend(inf: &VertexInfluences, v: usize, pose: &Pose) -> (Mat4, Mat3) {
    let (Some(bones), Some(weights)) = (inf.bones.get(v), inf.weights.get(v)) else {
        return (Mat4::IDENTITY, Mat3::IDENTITY);
    };
    if weights.iter().all(|w| *w == 0.0) {
        return (Mat4::IDENTITY, Mat3::IDENTITY);
    }
    let mut m = Mat4::ZERO;
    let mut nm = Mat3::ZERO;
    for (b, w) in bones.iter().zip(weights) {
        if *w == 0.0 {
            continue;
        }
        let b = *b as usize;
        m += pose.skinning.get(b).copied().unwrap_or(Mat4::IDENTITY) * *w;
        nm += pose
            .skinning_normal
            .get(b)
            .copied()
            .unwrap_or(Mat3::IDENTITY)
            * *w;
    }
    (m, nm)
}

fn transform_all(input: &SkinVertices, matrices: impl Fn(usize) -> (Mat4, Mat3)) -> SkinVertices {
    let mut out = SkinVertices {
        positions: Vec::with_capacity(input.positions.len()),
        normals: Vec::with_capacity(input.normals.len()),
        tangents: Vec::with_capacity(input.tangents.len()),
    };
    for (v, p) in input.positions.iter().enumerate() {
        let (m, nm) = matrices(v);
        out.positions.push(m.transform_point3(*p));
        if let Some(n) = input.normals.get(v) {
            out.normals.push((nm * *n).normalize_or_zero());
        }
        if let Some(t) = input.tangents.get(v) {
            let d = m.transform_vector3(t.truncate()).normalize_or_zero();
            out.tangents.push(d.extend(t.w));
        }
    }
    out
}
