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
use crate::error::{Error, Result};
use crate::scene::material::{blend_presets, CullMode, RasterizerStateData, SamplerData, WrapMode};
use crate::scene::material::{MagFilter, MinFilter};
use crate::scene::params::{cb, cf, cv, TextureSlot};
use crate::scene::{Material, Mesh, RenderPass, Scene, ShaderLabel, TextureData, UvSet};
use crate::shader_db::known;
use glam::{Mat4, Vec2, Vec3, Vec4};
use std::collections::HashMap;
use std::path::Path;

pub fn load(path: &Path) -> Result<Scene> {
    let bytes = std::fs::read(path).map_err(|e| Error::file(path, e))?;
    let gltf = gltf::Gltf::from_slice(&bytes)
        .map_err(|e| Error::file(path, format!("not a valid glTF: {e}")))?;
    let base = path.parent();
    let buffers = gltf::import_buffers(&gltf.document, base, gltf.blob.clone())
        .map_err(|e| Error::file(path, format!("buffer data: {e}")))?;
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

struct Loader<'a> {
    path: &'a Path,
    base: Option<&'a Path>,
    buffers: &'a [gltf::buffer::Data],
    /// Decoded images by index (`None` = failed, already warned).
    images: HashMap<usize, Option<image::RgbaImage>>,
    scene: Scene,
}

fn material_label(m: &gltf::Material) -> String {
    match (m.name(), m.index()) {
        (Some(n), _) => n.to_string(),
        (None, Some(i)) => format!("material{i}"),
        (None, None) => "gltf_default".to_string(),
    }
}

fn encode_srgb(c: f32) -> u8 {
    (crate::scene::settings::linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8
}

fn unorm(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The guide's IOR → PRM specular conversion (PRM, "IOR").
pub fn ior_to_prm_specular(ior: f32) -> f32 {
    let f0 = ((1.0 - ior) / (1.0 + ior)).powi(2);
    f0 / 0.2
}

fn sampler_from(s: &gltf::texture::Sampler) -> SamplerData {
    use gltf::texture::{MagFilter as GM, MinFilter as Gm, WrappingMode as W};
    let wrap = |w: W| match w {
        W::ClampToEdge => WrapMode::ClampToEdge,
        W::MirroredRepeat => WrapMode::MirroredRepeat,
        W::Repeat => WrapMode::Repeat,
    };
    SamplerData {
        wraps: wrap(s.wrap_s()),
        wrapt: wrap(s.wrap_t()),
        wrapr: WrapMode::Repeat,
        min_filter: match s.min_filter() {
            Some(Gm::Nearest) | Some(Gm::NearestMipmapNearest) => MinFilter::Nearest,
            _ => MinFilter::LinearMipmapLinear,
        },
        mag_filter: match s.mag_filter() {
            Some(GM::Nearest) => MagFilter::Nearest,
            _ => MagFilter::Linear,
        },
        ..SamplerData::default()
    }
}

impl<'a> Loader<'a> {
    fn warn(&mut self, msg: String) {
        log::warn!("{}: {msg}", self.path.display());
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
                    let buf = &self.buffers[view.buffer().index()];
                    let (start, end) = (view.offset(), view.offset() + view.length());
                    match buf.get(start..end) {
                        Some(bytes) => image::load_from_memory(bytes)
                            .map_err(|e| format!("image {index}: {e}")),
                        None => Err(format!("image {index}: buffer view out of range")),
                    }
                }
                gltf::image::Source::Uri { uri, .. } => {
                    let file = self.base.map(|b| b.join(uri)).unwrap_or_else(|| uri.into());
                    if uri.starts_with("data:") {
                        Err(format!("image {index}: data URIs are not supported"))
                    } else {
                        image::open(&file)
                            .map_err(|e| format!("texture file {}: {e}", file.display()))
                    }
                }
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

    fn load_materials(&mut self, doc: &gltf::Document) {
        for m in doc.materials() {
            let mat = self.convert_material(&m, m.index().unwrap_or(0));
            self.scene.materials.push(mat);
        }
    }

    fn default_material(&mut self) -> String {
        let label = "gltf_default".to_string();
        if self.scene.material(&label).is_none() {
            // glTF's default material: white, metallic 1, roughness 1.
            let mut m = Material::new(
                &label,
                ShaderLabel::new(known::PBR_EMISSIVE_UV, RenderPass::Opaque),
            );
            self.scene.add_texture(
                "gltf_default_prm",
                TextureData::solid([255, 255, 255, unorm(0.16)], false),
            );
            m = m
                .with_texture(TextureSlot::Col, "/common/shader/sfxpbs/default_white")
                .with_texture(TextureSlot::Prm, "gltf_default_prm");
            super::program_params::fill_program_params(&mut m);
            self.scene.materials.push(m);
        }
        label
    }

    fn convert_material(&mut self, m: &gltf::Material, index: usize) -> Material {
        let label = material_label(m);
        let tag = format!("{index}");
        let pbr = m.pbr_metallic_roughness();
        let (program, pass, blend) = match m.alpha_mode() {
            gltf::material::AlphaMode::Opaque => (
                known::PBR_EMISSIVE_UV,
                RenderPass::Opaque,
                blend_presets::opaque(),
            ),
            gltf::material::AlphaMode::Mask => {
                if (m.alpha_cutoff().unwrap_or(0.5) - 0.5).abs() > 1e-3 {
                    self.warn(format!(
                        "material {label}: alpha cutoff {:?} differs from the game's fixed 0.5",
                        m.alpha_cutoff()
                    ));
                }
                (
                    known::PBR_EMISSIVE_DISCARD,
                    RenderPass::Opaque,
                    blend_presets::opaque(),
                )
            }
            gltf::material::AlphaMode::Blend => (
                known::PBR_EMISSIVE_UV,
                RenderPass::Sort,
                blend_presets::straight_alpha(),
            ),
        };
        let mut mat = Material::new(&label, ShaderLabel::new(program, pass));
        mat.blend_state = Some(blend);
        mat.rasterizer_state = Some(RasterizerStateData {
            cull_mode: if m.double_sided() {
                CullMode::Disabled
            } else {
                CullMode::Back
            },
            ..RasterizerStateData::default()
        });

        // Col: texture (factor alpha baked in) + CustomVector13 tint, or a solid texture.
        let factor = pbr.base_color_factor();
        let base = pbr.base_color_texture();
        let col = base.as_ref().and_then(|info| self.image(&info.texture()));
        match col {
            Some(mut img) => {
                if factor[3] < 1.0 {
                    for p in img.pixels_mut() {
                        p[3] = (p[3] as f32 * factor[3]).round() as u8;
                    }
                }
                let name = self.add_image_texture(&format!("gltf_col{tag}"), img, true);
                mat = mat.with_texture(TextureSlot::Col, &name).with_vector(
                    cv::ALBEDO_TINT,
                    Vec4::new(factor[0], factor[1], factor[2], 1.0),
                );
            }
            None => {
                let name = format!("gltf_col{tag}");
                let rgba = [
                    encode_srgb(factor[0]),
                    encode_srgb(factor[1]),
                    encode_srgb(factor[2]),
                    unorm(factor[3]),
                ];
                self.scene
                    .add_texture(&name, TextureData::solid(rgba, true));
                mat = mat
                    .with_texture(TextureSlot::Col, &name)
                    .with_vector(cv::ALBEDO_TINT, Vec4::ONE);
            }
        }
        if let Some(info) = &base {
            mat.samplers[TextureSlot::Col.index()] = Some(sampler_from(&info.texture().sampler()));
            if let Some(t) = info.texture_transform() {
                let [sx, sy] = t.scale();
                let [ox, oy] = t.offset();
                if t.rotation().abs() > 1e-6 {
                    self.warn(format!(
                        "material {label}: KHR_texture_transform rotation is not supported"
                    ));
                }
                let (sx, sy) = (
                    if sx.abs() < 1e-6 { 1.0 } else { sx },
                    if sy.abs() < 1e-6 { 1.0 } else { sy },
                );
                // Inverts the game's u' = sx(u − tx), v' = 1 − sy(1 − v − ty) for u' = sx·u + ox, v' = sy·v + oy.
                mat = mat.with_vector(
                    cv::UV_TRANSFORM_MAP1,
                    Vec4::new(sx, sy, -ox / sx, (oy - 1.0 + sy) / sy),
                );
            }
        }

        // PRM packed from metallicRoughness + occlusion + specular.
        let specular = {
            let ior = m.ior();
            let spec_ext = m.specular().map(|s| s.specular_factor());
            if ior.is_some() || spec_ext.is_some() {
                ior_to_prm_specular(ior.unwrap_or(1.5)) * spec_ext.unwrap_or(1.0)
            } else {
                0.16
            }
        };
        let mr = pbr
            .metallic_roughness_texture()
            .and_then(|i| self.image(&i.texture()));
        let occlusion = m.occlusion_texture();
        let occ_strength = occlusion.as_ref().map(|o| o.strength()).unwrap_or(1.0);
        let occ = occlusion.and_then(|o| self.image(&o.texture()));
        let (w, h) = [&mr, &occ]
            .iter()
            .filter_map(|i| i.as_ref().map(|i| (i.width(), i.height())))
            .max()
            .unwrap_or((1, 1));
        let resize = |img: &Option<image::RgbaImage>| {
            img.as_ref().map(|i| {
                if i.dimensions() == (w, h) {
                    i.clone()
                } else {
                    image::imageops::resize(i, w, h, image::imageops::FilterType::Triangle)
                }
            })
        };
        let (mr, occ) = (resize(&mr), resize(&occ));
        let (metal_f, rough_f) = (pbr.metallic_factor(), pbr.roughness_factor());
        let mut prm = Vec::with_capacity((w * h * 4) as usize);
        for i in 0..(w * h) as usize {
            let (x, y) = ((i as u32) % w, (i as u32) / w);
            let (metal, rough) = match &mr {
                Some(t) => {
                    let p = t.get_pixel(x, y);
                    (p[2] as f32 / 255.0 * metal_f, p[1] as f32 / 255.0 * rough_f)
                }
                None => (metal_f, rough_f),
            };
            let ao = occ
                .as_ref()
                .map(|t| 1.0 + occ_strength * (t.get_pixel(x, y)[0] as f32 / 255.0 - 1.0))
                .unwrap_or(1.0);
            prm.extend_from_slice(&[unorm(metal), unorm(rough), unorm(ao), unorm(specular)]);
        }
        let prm_name = format!("gltf_prm{tag}");
        self.scene
            .add_texture(&prm_name, TextureData::from_rgba8(w, h, prm, false));
        mat = mat.with_texture(TextureSlot::Prm, &prm_name);
        if let Some(info) = pbr.metallic_roughness_texture() {
            mat.samplers[TextureSlot::Prm.index()] = Some(sampler_from(&info.texture().sampler()));
        }

        if let Some(n) = m.normal_texture() {
            if let Some(img) = self.image(&n.texture()) {
                let name = self.add_image_texture(&format!("gltf_nor{tag}"), img, false);
                mat = mat.with_texture(TextureSlot::Nor, &name);
                mat.samplers[TextureSlot::Nor.index()] = Some(sampler_from(&n.texture().sampler()));
            }
        }

        let e = m.emissive_factor();
        let strength = m.emissive_strength().unwrap_or(1.0);
        let emission = Vec3::from(e) * strength;
        let emissive_tex = m.emissive_texture().and_then(|i| self.image(&i.texture()));
        match emissive_tex {
            Some(img) => {
                let name = self.add_image_texture(&format!("gltf_emi{tag}"), img, true);
                mat = mat.with_texture(TextureSlot::Emi, &name);
            }
            None if emission != Vec3::ZERO => {
                mat = mat.with_texture(TextureSlot::Emi, "/common/shader/sfxpbs/default_white");
            }
            None => {
                mat = mat.with_texture(TextureSlot::Emi, "/common/shader/sfxpbs/default_black");
            }
        }
        mat = mat.with_vector(cv::EMISSION_COLOR, emission.extend(1.0));
        let nor = mat.textures[TextureSlot::Nor.index()]
            .clone()
            .unwrap_or_else(|| TextureSlot::Nor.default_texture().to_string());
        mat = mat
            .with_texture(TextureSlot::Nor, &nor)
            .with_texture(
                TextureSlot::SpecularCube,
                crate::scene::params::REPLACE_CUBEMAP,
            )
            .with_vector(cv::ALPHA_FLOOR, Vec4::ZERO)
            .with_vector(cv::FINAL_COLOR, Vec4::ONE)
            .with_vector(cv::RIM_COLOR, Vec4::ZERO)
            .with_float(cf::RIM_ALBEDO_TINT, 0.0)
            .with_boolean(cb::PRM_SPECULAR, true)
            .with_boolean(cb::DIRECT_SPECULAR, true)
            .with_boolean(cb::INDIRECT_SPECULAR, true);
        super::program_params::fill_program_params(&mut mat);
        mat
    }

    fn load_meshes(&mut self, doc: &gltf::Document) -> Result<()> {
        let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
            Some(s) => s.nodes().collect(),
            None => doc.nodes().collect(),
        };
        let mut stack: Vec<(gltf::Node, Mat4)> =
            roots.into_iter().map(|n| (n, Mat4::IDENTITY)).collect();
        let mut visited = 0usize;
        while let Some((node, parent)) = stack.pop() {
            visited += 1;
            if visited > 1_000_000 {
                return Err(Error::file(self.path, "node hierarchy too deep or cyclic"));
            }
            let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
            if let Some(mesh) = node.mesh() {
                for prim in mesh.primitives() {
                    self.load_primitive(&mesh, &prim, world)?;
                }
            }
            for child in node.children() {
                stack.push((child, world));
            }
        }
        Ok(())
    }

    fn load_primitive(
        &mut self,
        mesh: &gltf::Mesh,
        prim: &gltf::Primitive,
        world: Mat4,
    ) -> Result<()> {
        let name = format!("{}_{}", mesh.name().unwrap_or("mesh"), prim.index());
        if prim.mode() != gltf::mesh::Mode::Triangles {
            self.warn(format!(
                "mesh {name}: primitive mode {:?} is not triangles; skipped",
                prim.mode()
            ));
            return Ok(());
        }
        let buffers = self.buffers;
        let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
        let Some(positions) = reader.read_positions() else {
            self.warn(format!("mesh {name}: no POSITION; skipped"));
            return Ok(());
        };
        let mut out = Mesh::new(&name);
        out.transform = world;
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
        if let Err(e) = out.validate() {
            return Err(Error::file(self.path, e));
        }
        if out.normals.is_none() {
            out.normals = Some(smooth_normals(&out.positions, &out.indices));
        }
        out.generate_tangents();
        let label = match prim.material().index() {
            Some(_) => material_label(&prim.material()),
            None => self.default_material(),
        };
        out.material = Some(label);
        self.scene.meshes.push(out);
        Ok(())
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
