//! Big glTF scenes: above [`MERGE_ABOVE`] drawn primitives, the primitives that share a
//! material become one mesh with the node transforms baked into the vertices. A file of 100,000
//! nodes then costs about what one mesh with the same vertices costs (one upload, one draw per
//! pass) instead of 100,000 meshes; the viewer lists one mesh per material for such files.
use crate::scene::{Mesh, UvSet};
use glam::{Mat3, Mat4, Vec2, Vec4};

/// Most primitive instances kept as separate meshes.
pub const MERGE_ABOVE: usize = 256;

/// The default a merged mesh gets for an attribute one of its parts lacks.
fn fill<T: Clone>(
    dst: &mut Option<Vec<T>>,
    src: Option<&Vec<T>>,
    before: usize,
    n: usize,
    default: T,
) {
    match (dst.as_mut(), src) {
        (Some(d), Some(s)) => d.extend_from_slice(s),
        (Some(d), None) => d.extend(std::iter::repeat_n(default, n)),
        (None, Some(s)) => {
            let mut v = vec![default; before];
            v.extend_from_slice(s);
            *dst = Some(v);
        }
        (None, None) => {}
    }
}

/// Appends `part` (in its own space) to `into` (world space), moved by `world`.
pub fn append(into: &mut Mesh, part: &Mesh, world: Mat4) {
    let before = into.positions.len();
    let n = part.positions.len();
    let normal_matrix = Mat3::from_mat4(world).inverse().transpose();
    let linear = Mat3::from_mat4(world);
    // A mirroring transform flips the bitangent sign too.
    let flip = if linear.determinant() < 0.0 {
        -1.0
    } else {
        1.0
    };
    into.positions
        .extend(part.positions.iter().map(|p| world.transform_point3(*p)));
    let normals = part.normals.as_ref().map(|v| {
        v.iter()
            .map(|n| (normal_matrix * *n).normalize_or_zero())
            .collect()
    });
    fill(
        &mut into.normals,
        normals.as_ref(),
        before,
        n,
        glam::Vec3::Z,
    );
    let tangents = part.tangents.as_ref().map(|v| {
        v.iter()
            .map(|t| {
                (linear * t.truncate())
                    .normalize_or_zero()
                    .extend(t.w * flip)
            })
            .collect()
    });
    fill(&mut into.tangents, tangents.as_ref(), before, n, Vec4::X);
    for set in [UvSet::Map1, UvSet::UvSet] {
        let i = set as usize;
        fill(
            &mut into.uvs[i],
            part.uvs[i].as_ref(),
            before,
            n,
            Vec2::ZERO,
        );
    }
    // colorSet1 is stored halved; 0.5 is neutral.
    fill(
        &mut into.color_sets[0],
        part.color_sets[0].as_ref(),
        before,
        n,
        Vec4::splat(0.5),
    );
    let offset = before as u32;
    into.indices.extend(part.indices.iter().map(|i| i + offset));
}
