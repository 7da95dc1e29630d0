//! glTF 2.0 (.gltf and .glb) → the game's material model.
//!
//! Mapping (each choice picks a real program from the game's table and fills every parameter
//! it reads, so a glTF material behaves like an in-game one):
//! - baseColor texture → Texture0 (sRGB), baseColorFactor.rgb → CustomVector13 (albedo tint);
//!   the factor's alpha is multiplied into the texture. No texture → a 1×1 Texture0 of the factor.
//! - metallic (B) + roughness (G) + occlusion (R) → one PRM (Texture6) packed on the CPU:
//!   R metal, G rough (both times their factors), B AO (with occlusion strength), A specular.
//!   Specular = f0 / 0.2 with f0 = ((1 − ior)/(1 + ior))² × KHR_materials_specular factor when
//!   either extension is present (the guide's IOR formula), else 0.16.
//! - normalTexture → Texture4 (NOR, unorm; glTF and the game both use OpenGL Y+ normal maps).
//! - emissive → Texture5 (sRGB), CustomVector3 = emissiveFactor × KHR_materials_emissive_strength.
//! - KHR_texture_transform of the base colour → CustomVector6 (rotation is not representable and is warned about).
//! - alphaMode OPAQUE → `SFX_PBS_010000080a008269_opaque`; MASK → `SFX_PBS_010000000a048269_opaque`
//!   (alpha test at the game's fixed 0.5; other cutoffs are warned about); BLEND →
//!   `SFX_PBS_010000080a008269_sort` with straight alpha (SrcAlpha, OneMinusSrcAlpha).
//! - doubleSided → RasterizerState0 cull none. TEXCOORD_0 → map1, TEXCOORD_1 → uvSet, COLOR_0 →
//!   colorSet1 (halved: the game scales colorSet1 by 2). Missing tangents are generated.
mod material;
mod merge;
mod validate;

pub use material::ior_to_prm_specular;

use crate::error::Result;
use crate::load::error::LoadError;
use crate::scene::{Mesh, Scene, TextureData, UvSet};
use glam::{Vec2, Vec3, Vec4};
use material::material_label;
use std::collections::HashMap;
use std::path::Path;

/// Reads and validates the document: the crate's own checks plus the ones its readers need
/// (see [`validate`]); nothing here panics on a malformed file.
fn read_document(path: &Path, bytes: &[u8]) -> Result<gltf::Gltf, LoadError> {
    let gltf_err = |source| LoadError::Gltf {
        path: path.to_path_buf(),
        source,
    };
    let glb = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"));
    validate::glb_header(bytes, glb).map_err(|e| LoadError::invalid(path, e))?;
    let unchecked = gltf::Gltf::from_slice_without_validation(bytes).map_err(gltf_err)?;
    validate::position_indices(unchecked.document.as_json())
        .map_err(|e| LoadError::invalid(path, e))?;
    let blob = unchecked.blob;
    let document = gltf::Document::from_json(unchecked.document.into_json()).map_err(gltf_err)?;
    Ok(gltf::Gltf { document, blob })
}

pub fn load(path: &Path) -> Result<Scene> {
    let bytes = crate::limits::GLTF.read(path)?;
    load_bytes(path, &bytes, Some(path.parent().unwrap_or(Path::new("."))))
}

/// Loads glTF bytes; `path` names the file in messages, `base` is the folder external buffers
/// and images are read from (`None`: only embedded data, as the fuzz targets use it).
pub fn load_bytes(path: &Path, bytes: &[u8], base: Option<&Path>) -> Result<Scene> {
    let gltf = read_document(path, bytes)?;
    let buffers = gltf::import_buffers(&gltf.document, base, gltf.blob.clone())
        .map_err(|e| LoadError::invalid(path, buffer_error(&gltf.document, base, e)))?;
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("model")
        .to_string();
    let mut loader = Loader {
        path,
        base,
        buffers: &buffers,
        images: HashMap::new(),
        scene: Scene {
            name,
            ..Default::default()
        },
    };
    loader.load_materials(&gltf.document);
    loader.load_meshes(&gltf.document)?;
    Ok(loader.scene)
}

/// The buffer error with the missing `.bin` named (the crate's message does not say which).
fn buffer_error(doc: &gltf::Document, base: Option<&Path>, e: gltf::Error) -> String {
    let missing: Vec<String> = doc
        .buffers()
        .filter_map(|b| match b.source() {
            gltf::buffer::Source::Uri(uri) if !uri.starts_with("data:") => {
                let file = base.map(|d| d.join(uri)).unwrap_or_else(|| uri.into());
                (!file.is_file()).then(|| file.display().to_string())
            }
            _ => None,
        })
        .collect();
    if missing.is_empty() {
        format!("buffer data: {}", crate::error_text::one_line(&e))
    } else {
        format!("buffer file missing: {}", missing.join(", "))
    }
}

/// An image embedded as `data:[<media type>];base64,<data>`: any format the image crate reads
/// (the media type is not trusted; the bytes say what they are).
fn decode_data_uri(uri: &str) -> std::result::Result<image::DynamicImage, String> {
    let rest = uri.strip_prefix("data:").unwrap_or(uri);
    let (header, payload) = rest
        .split_once(',')
        .ok_or("no ',' between the media type and the data")?;
    if !header.ends_with(";base64") {
        return Err(format!(
            "'{header}' is not base64; only base64 data URIs are supported"
        ));
    }
    let bytes = base64::decode(payload.trim()).map_err(|e| format!("bad base64: {e}"))?;
    image::load_from_memory(&bytes).map_err(|e| e.to_string())
}

pub(super) struct Loader<'a> {
    path: &'a Path,
    base: Option<&'a Path>,
    buffers: &'a [gltf::buffer::Data],
    /// Decoded images by index (`None` = failed, already warned).
    images: HashMap<usize, Option<image::RgbaImage>>,
    scene: Scene,
}

impl Loader<'_> {
    /// A warning in the scene (front ends show or log them; not logged here, once is enough).
    fn warn(&mut self, msg: String) {
        self.scene
            .warnings
            .push(format!("{}: {msg}", self.path.display()));
    }

    fn image(&mut self, texture: &gltf::Texture) -> Option<image::RgbaImage> {
        let source = texture.source();
        let index = source.index();
        if !self.images.contains_key(&index) {
            let decoded = match source.source() {
                gltf::image::Source::View { view, .. } => {
                    let (start, end) = (view.offset(), view.offset() + view.length());
                    let buf = self.buffers.get(view.buffer().index());
                    match buf.and_then(|b| b.get(start..end)) {
                        Some(bytes) => image::load_from_memory(bytes)
                            .map_err(|e| format!("image {index}: {e}")),
                        None => Err(format!("image {index}: buffer view out of range")),
                    }
                }
                gltf::image::Source::Uri { uri, .. } if uri.starts_with("data:") => {
                    decode_data_uri(uri).map_err(|e| format!("image {index}: data URI: {e}"))
                }
                gltf::image::Source::Uri { uri, .. } => match self.base {
                    Some(base) => {
                        let file = base.join(uri);
                        image::open(&file)
                            .map_err(|e| format!("texture file {}: {e}", file.display()))
                    }
                    None => Err(format!("image {index}: external files are not read here")),
                },
            };
            let entry = match decoded {
                Ok(img) => Some(img.to_rgba8()),
                Err(e) => {
                    self.warn(format!("{e}; using the default texture"));
                    None
                }
            };
            self.images.insert(index, entry);
        }
        self.images.get(&index).cloned().flatten()
    }

    fn add_image_texture(&mut self, name: &str, img: image::RgbaImage, srgb: bool) -> String {
        let data = TextureData::from_rgba8(img.width(), img.height(), img.into_raw(), srgb);
        self.scene.add_texture(name, data);
        name.to_string()
    }

    fn load_meshes(&mut self, doc: &gltf::Document) -> Result<()> {
        let nodes = validate::node_walk(doc).map_err(|e| LoadError::invalid(self.path, e))?;
        let instances: usize = nodes
            .iter()
            .filter_map(|(n, _)| n.mesh())
            .map(|m| m.primitives().len())
            .sum();
        let merge = instances > merge::MERGE_ABOVE;
        // Each primitive is read once, however many nodes draw it.
        let mut cache: HashMap<(usize, usize), Option<Mesh>> = HashMap::new();
        let mut merged: std::collections::BTreeMap<String, Mesh> = Default::default();
        for (node, world) in nodes {
            let Some(mesh) = node.mesh() else { continue };
            for prim in mesh.primitives() {
                let key = (mesh.index(), prim.index());
                let part = match cache.entry(key) {
                    std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
                    std::collections::hash_map::Entry::Vacant(e) => {
                        e.insert(self.load_primitive(&mesh, &prim)?)
                    }
                };
                let Some(part) = part else { continue };
                if merge {
                    let label = part.material.clone().unwrap_or_default();
                    let into = merged.entry(label.clone()).or_insert_with(|| {
                        let mut m = Mesh::new(&format!("merged_{label}"));
                        m.material = Some(label);
                        m
                    });
                    merge::append(into, part, world);
                } else {
                    let mut m = part.clone();
                    m.transform = world;
                    self.scene.meshes.push(m);
                }
            }
        }
        if merge {
            log::info!(
                "{}: {instances} primitive instances merged into {} meshes, one per material",
                self.path.display(),
                merged.len()
            );
            self.scene.meshes.extend(merged.into_values());
        }
        Ok(())
    }

    /// One primitive as a mesh in its own space (`None`: skipped with a warning).
    fn load_primitive(
        &mut self,
        mesh: &gltf::Mesh,
        prim: &gltf::Primitive,
    ) -> Result<Option<Mesh>> {
        let name = format!("{}_{}", mesh.name().unwrap_or("mesh"), prim.index());
        if prim.mode() != gltf::mesh::Mode::Triangles {
            self.warn(format!(
                "mesh {name}: primitive mode {} is not triangles; skipped",
                mode_name(prim.mode())
            ));
            return Ok(None);
        }
        let buffers = self.buffers;
        validate::primitive(prim, buffers)
            .map_err(|e| LoadError::invalid(self.path, format!("mesh {name}: {e}")))?;
        let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
        let Some(positions) = reader.read_positions() else {
            self.warn(format!("mesh {name}: no POSITION; skipped"));
            return Ok(None);
        };
        let mut out = Mesh::new(&name);
        out.positions = positions.map(Vec3::from).collect();
        let n = out.positions.len();
        out.indices = match reader.read_indices() {
            Some(i) => i.into_u32().collect(),
            None => (0..n as u32).collect(),
        };
        out.normals = reader.read_normals().map(|it| it.map(Vec3::from).collect());
        // glTF bitangent = (N × T)·w; the game's is −(N × T)·w, so the sign flips.
        out.tangents = reader
            .read_tangents()
            .map(|it| it.map(|t| Vec4::new(t[0], t[1], t[2], -t[3])).collect());
        for (set, uv) in [(0, UvSet::Map1), (1, UvSet::UvSet)] {
            out.uvs[uv as usize] = reader
                .read_tex_coords(set)
                .map(|t| t.into_f32().map(Vec2::from).collect());
        }
        out.color_sets[0] = reader
            .read_colors(0)
            .map(|c| c.into_rgba_f32().map(|v| Vec4::from(v) * 0.5).collect());
        out.check().map_err(|e| LoadError::invalid(self.path, e))?;
        if out.normals.is_none() {
            out.normals = Some(smooth_normals(&out.positions, &out.indices));
        }
        out.generate_tangents();
        let label = match prim.material().index() {
            Some(_) => material_label(&prim.material()),
            None => self.default_material(),
        };
        out.material = Some(label);
        Ok(Some(out))
    }
}

/// Area-weighted vertex normals, for meshes without NORMAL.
pub fn smooth_normals(positions: &[Vec3], indices: &[u32]) -> Vec<Vec3> {
    let mut normals = vec![Vec3::ZERO; positions.len()];
    for tri in indices.chunks_exact(3) {
        let [a, b, c] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        let n = (positions[b] - positions[a]).cross(positions[c] - positions[a]);
        for i in [a, b, c] {
            normals[i] += n;
        }
    }
    normals
        .into_iter()
        .map(|n| n.try_normalize().unwrap_or(Vec3::Z))
        .collect()
}

/// A primitive mode as the glTF spec writes it ("TRIANGLE_STRIP"), for messages.
fn mode_name(m: gltf::mesh::Mode) -> &'static str {
    use gltf::mesh::Mode;
    match m {
        Mode::Points => "POINTS",
        Mode::Lines => "LINES",
        Mode::LineLoop => "LINE_LOOP",
        Mode::LineStrip => "LINE_STRIP",
        Mode::Triangles => "TRIANGLES",
        Mode::TriangleStrip => "TRIANGLE_STRIP",
        Mode::TriangleFan => "TRIANGLE_FAN",
    }
}
