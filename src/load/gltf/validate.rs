//! Structural checks of a glTF document before the gltf crate reads it. The crate's readers
//! panic (`unreachable!`, slice bounds, `count - 1` overflow) on accessor types they do not
//! expect, on empty accessors and on data past the end of a buffer, and its own validation
//! indexes `accessors` with the POSITION index unchecked: each is turned into a message here.
//! The `String` errors are the rules' own wording (no foreign cause to carry); the loader makes
//! each a `LoadError::Invalid` with the path.
use gltf::accessor::{DataType, Dimensions};
use gltf::json;
use gltf::Semantic;

/// A GLB header whose total length is shorter than the header itself (the crate subtracts
/// without a check). Text glTF passes.
pub fn glb_header(bytes: &[u8], glb: bool) -> Result<(), String> {
    if !bytes.starts_with(b"glTF") {
        // Without the tag the crate parses the bytes as JSON text and says so
        // ("expected value at line 1 column 1"), which is no help for a .glb.
        return match glb {
            true => Err("not a binary glTF: the file does not start with the tag glTF".into()),
            false => Ok(()),
        };
    }
    let declared = bytes
        .get(8..12)
        .and_then(|b| <[u8; 4]>::try_from(b).ok())
        .map(u32::from_le_bytes)
        .ok_or("GLB header truncated (under 12 bytes)")?;
    if declared < 12 {
        return Err(format!(
            "GLB header declares a total length of {declared} bytes, less than the 12-byte header"
        ));
    }
    Ok(())
}

/// The POSITION indices of every primitive are in range (checked before the crate's
/// validation, which would panic on them).
pub fn position_indices(root: &json::Root) -> Result<(), String> {
    for (mi, mesh) in root.meshes.iter().enumerate() {
        for (pi, prim) in mesh.primitives.iter().enumerate() {
            for (semantic, index) in &prim.attributes {
                if index.value() >= root.accessors.len() {
                    return Err(format!(
                        "meshes[{mi}].primitives[{pi}] attribute {} names accessor {}, \
                         but the file has {} accessor(s)",
                        semantic.to_string(),
                        index.value(),
                        root.accessors.len()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Accessor types (glTF 2.0 §3.7.2.1) of the attributes the loader reads.
fn expected(semantic: &Semantic) -> Option<(&'static [Dimensions], &'static [DataType])> {
    use DataType::{F32, U16, U8};
    use Dimensions::{Vec2, Vec3, Vec4};
    match semantic {
        Semantic::Positions | Semantic::Normals => Some((&[Vec3], &[F32])),
        Semantic::Tangents => Some((&[Vec4], &[F32])),
        Semantic::TexCoords(0 | 1) => Some((&[Vec2], &[F32, U8, U16])),
        Semantic::Colors(0) => Some((&[Vec3, Vec4], &[F32, U8, U16])),
        _ => None,
    }
}

/// Every accessor the loader will read from this primitive has the type its reader expects,
/// at least one element and data inside its buffer view and buffer.
pub fn primitive(prim: &gltf::Primitive, buffers: &[gltf::buffer::Data]) -> Result<(), String> {
    use DataType::{U16, U32, U8};
    if let Some(a) = prim.indices() {
        check_accessor(
            &a,
            "indices",
            &[Dimensions::Scalar],
            &[U8, U16, U32],
            buffers,
        )?;
    }
    for (semantic, a) in prim.attributes() {
        if let Some((dims, types)) = expected(&semantic) {
            check_accessor(&a, &semantic.to_string(), dims, types, buffers)?;
        }
    }
    Ok(())
}

fn check_accessor(
    a: &gltf::Accessor,
    what: &str,
    dims: &[Dimensions],
    types: &[DataType],
    buffers: &[gltf::buffer::Data],
) -> Result<(), String> {
    let index = a.index();
    if !dims.contains(&a.dimensions()) || !types.contains(&a.data_type()) {
        return Err(format!(
            "{what} uses accessor {index} of type {} {}; glTF requires {} of {}",
            dims_name(a.dimensions()),
            type_name(a.data_type()),
            dims.iter()
                .map(|d| dims_name(*d))
                .collect::<Vec<_>>()
                .join(" or "),
            types
                .iter()
                .map(|t| type_name(*t))
                .collect::<Vec<_>>()
                .join(" or "),
        ));
    }
    if a.count() == 0 {
        return Err(format!(
            "{what} uses accessor {index}, which is empty (count 0)"
        ));
    }
    let size = a.size();
    if let Some(view) = a.view() {
        view_range(&view, a.offset(), a.count(), size, buffers)
            .map_err(|e| format!("{what}: accessor {index}: {e}"))?;
    }
    if let Some(sparse) = a.sparse() {
        let n = sparse.count();
        if n == 0 || n > a.count() {
            return Err(format!(
                "{what}: accessor {index}: sparse count {n} for {} elements",
                a.count()
            ));
        }
        let indices = sparse.indices();
        view_range(
            &indices.view(),
            indices.offset(),
            n,
            indices.index_type().size(),
            buffers,
        )
        .map_err(|e| format!("{what}: accessor {index}: sparse indices: {e}"))?;
        let values = sparse.values();
        view_range(&values.view(), values.offset(), n, size, buffers)
            .map_err(|e| format!("{what}: accessor {index}: sparse values: {e}"))?;
    }
    Ok(())
}

/// `count` elements of `size` bytes from `offset` fit in the view, and the view in its buffer.
fn view_range(
    view: &gltf::buffer::View,
    offset: usize,
    count: usize,
    size: usize,
    buffers: &[gltf::buffer::Data],
) -> Result<(), String> {
    let stride = view.stride().unwrap_or(size);
    if stride < size {
        return Err(format!(
            "byte stride {stride} is smaller than an element ({size} bytes)"
        ));
    }
    let end = count
        .checked_sub(1)
        .and_then(|c| c.checked_mul(stride))
        .and_then(|b| b.checked_add(offset))
        .and_then(|b| b.checked_add(size));
    match end {
        Some(end) if end <= view.length() => {}
        _ => {
            return Err(format!(
                "{count} elements from byte {offset} do not fit in buffer view {} ({} bytes)",
                view.index(),
                view.length()
            ))
        }
    }
    let buffer_len = buffers.get(view.buffer().index()).map_or(0, |d| d.len());
    if view.offset().saturating_add(view.length()) > buffer_len {
        return Err(format!(
            "buffer view {} ends past its buffer ({buffer_len} bytes)",
            view.index()
        ));
    }
    Ok(())
}

/// The nodes to draw with their world transforms, each visited once: linear in the node
/// count, and a node reached twice (a cycle, or two parents, both forbidden by glTF §3.5.3)
/// is an error instead of an endless walk.
pub fn node_walk(doc: &gltf::Document) -> Result<Vec<(gltf::Node<'_>, glam::Mat4)>, String> {
    let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(s) => s.nodes().collect(),
        None => {
            // No scene: draw the nodes that are nobody's child.
            let mut child = vec![false; doc.nodes().len()];
            for c in doc.nodes().flat_map(|n| n.children()) {
                if let Some(f) = child.get_mut(c.index()) {
                    *f = true;
                }
            }
            doc.nodes().filter(|n| !child[n.index()]).collect()
        }
    };
    let mut seen = vec![false; doc.nodes().len()];
    let mut out = Vec::new();
    let mut stack: Vec<(gltf::Node, glam::Mat4)> = roots
        .into_iter()
        .map(|n| (n, glam::Mat4::IDENTITY))
        .collect();
    while let Some((node, parent)) = stack.pop() {
        let Some(flag) = seen.get_mut(node.index()) else {
            return Err(format!("node {} does not exist", node.index()));
        };
        if *flag {
            return Err(format!(
                "node {} is reached twice: the node hierarchy has a cycle or a node with two \
                 parents (glTF requires disjoint trees)",
                node.index()
            ));
        }
        *flag = true;
        let world = parent * glam::Mat4::from_cols_array_2d(&node.transform().matrix());
        stack.extend(node.children().map(|c| (c, world)));
        out.push((node, world));
    }
    Ok(out)
}

/// An accessor type as the glTF spec writes it ("VEC3"), for messages.
fn dims_name(d: Dimensions) -> &'static str {
    match d {
        Dimensions::Scalar => "SCALAR",
        Dimensions::Vec2 => "VEC2",
        Dimensions::Vec3 => "VEC3",
        Dimensions::Vec4 => "VEC4",
        Dimensions::Mat2 => "MAT2",
        Dimensions::Mat3 => "MAT3",
        Dimensions::Mat4 => "MAT4",
    }
}

/// A component type as the glTF spec writes it ("FLOAT"), for messages.
fn type_name(t: DataType) -> &'static str {
    match t {
        DataType::I8 => "BYTE",
        DataType::U8 => "UNSIGNED_BYTE",
        DataType::I16 => "SHORT",
        DataType::U16 => "UNSIGNED_SHORT",
        DataType::U32 => "UNSIGNED_INT",
        DataType::F32 => "FLOAT",
    }
}
