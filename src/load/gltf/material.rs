//! glTF materials → the game's material model (the mapping is documented in the parent
//! module). One function per part: program, base colour, UV transform, PRM, normal, emission.
use super::Loader;
use crate::scene::material::{blend_presets, BlendStateData, CullMode, RasterizerStateData};
use crate::scene::material::{MagFilter, MinFilter, SamplerData, WrapMode};
use crate::scene::params::{cb, cf, cv, TextureSlot};
use crate::scene::{Material, RenderPass, ShaderLabel, TextureData};
use crate::shader_db::known;
use glam::{Vec3, Vec4};

pub(super) fn material_label(m: &gltf::Material) -> String {
    match (m.name(), m.index()) {
        (Some(n), _) => n.to_string(),
        (None, Some(i)) => format!("material{i}"),
        (None, None) => "gltf_default".to_string(),
    }
}

fn encode_srgb(c: f32) -> u8 {
    (crate::scene::settings::linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8
}

pub(super) fn unorm(c: f32) -> u8 {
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

/// PRM specular from KHR_materials_ior / KHR_materials_specular (0.16 without either).
fn prm_specular(m: &gltf::Material) -> f32 {
    let ior = m.ior();
    let spec_ext = m.specular().map(|s| s.specular_factor());
    if ior.is_some() || spec_ext.is_some() {
        ior_to_prm_specular(ior.unwrap_or(1.5)) * spec_ext.unwrap_or(1.0)
    } else {
        0.16
    }
}

/// Resizes to `(w, h)` when the size differs (PRM channels come from images of any size).
fn resized(img: &Option<image::RgbaImage>, (w, h): (u32, u32)) -> Option<image::RgbaImage> {
    img.as_ref().map(|i| {
        if i.dimensions() == (w, h) {
            i.clone()
        } else {
            image::imageops::resize(i, w, h, image::imageops::FilterType::Triangle)
        }
    })
}

impl Loader<'_> {
    pub(super) fn load_materials(&mut self, doc: &gltf::Document) {
        for m in doc.materials() {
            let mat = self.convert_material(&m, m.index().unwrap_or(0));
            self.scene.materials.push(mat);
        }
    }

    pub(super) fn default_material(&mut self) -> String {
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
            crate::load::program_params::fill_program_params(&mut m);
            self.scene.materials.push(m);
        }
        label
    }

    fn convert_material(&mut self, m: &gltf::Material, index: usize) -> Material {
        let label = material_label(m);
        let tag = format!("{index}");
        let (program, pass, blend) = self.program_for(m, &label);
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
        let mat = self.base_color(m, &tag, mat);
        let mat = self.uv_transform(m, &label, mat);
        let mat = self.prm(m, &tag, mat);
        let mat = self.normal_map(m, &tag, mat);
        let mat = self.emission(m, &tag, mat);
        finish(mat)
    }

    /// The program and pass for the alpha mode (MASK cutoffs other than 0.5 are warned about).
    fn program_for(
        &mut self,
        m: &gltf::Material,
        label: &str,
    ) -> (&'static str, RenderPass, BlendStateData) {
        use gltf::material::AlphaMode;
        match m.alpha_mode() {
            AlphaMode::Opaque => (
                known::PBR_EMISSIVE_UV,
                RenderPass::Opaque,
                blend_presets::opaque(),
            ),
            AlphaMode::Mask => {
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
            AlphaMode::Blend => (
                known::PBR_EMISSIVE_UV,
                RenderPass::Sort,
                blend_presets::straight_alpha(),
            ),
        }
    }

    /// Col: the texture (factor alpha baked in) + CustomVector13 tint, or a solid texture.
    fn base_color(&mut self, m: &gltf::Material, tag: &str, mat: Material) -> Material {
        let pbr = m.pbr_metallic_roughness();
        let factor = pbr.base_color_factor();
        let base = pbr.base_color_texture();
        let name = format!("gltf_col{tag}");
        let mut mat = match base.as_ref().and_then(|info| self.image(&info.texture())) {
            Some(mut img) => {
                if factor[3] < 1.0 {
                    for p in img.pixels_mut() {
                        p[3] = (p[3] as f32 * factor[3]).round() as u8;
                    }
                }
                self.add_image_texture(&name, img, true);
                mat.with_texture(TextureSlot::Col, &name).with_vector(
                    cv::ALBEDO_TINT,
                    Vec4::new(factor[0], factor[1], factor[2], 1.0),
                )
            }
            None => {
                let rgba = [
                    encode_srgb(factor[0]),
                    encode_srgb(factor[1]),
                    encode_srgb(factor[2]),
                    unorm(factor[3]),
                ];
                self.scene
                    .add_texture(&name, TextureData::solid(rgba, true));
                mat.with_texture(TextureSlot::Col, &name)
                    .with_vector(cv::ALBEDO_TINT, Vec4::ONE)
            }
        };
        if let Some(info) = &base {
            mat.samplers[TextureSlot::Col.index()] = Some(sampler_from(&info.texture().sampler()));
        }
        mat
    }

    /// KHR_texture_transform of the base colour → CustomVector6 (rotation is warned about).
    fn uv_transform(&mut self, m: &gltf::Material, label: &str, mat: Material) -> Material {
        let Some(t) = m
            .pbr_metallic_roughness()
            .base_color_texture()
            .and_then(|info| info.texture_transform())
        else {
            return mat;
        };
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
        mat.with_vector(
            cv::UV_TRANSFORM_MAP1,
            Vec4::new(sx, sy, -ox / sx, (oy - 1.0 + sy) / sy),
        )
    }

    /// PRM packed on the CPU from metallicRoughness + occlusion + specular.
    fn prm(&mut self, m: &gltf::Material, tag: &str, mat: Material) -> Material {
        let pbr = m.pbr_metallic_roughness();
        let specular = prm_specular(m);
        let mr = pbr
            .metallic_roughness_texture()
            .and_then(|i| self.image(&i.texture()));
        let occlusion = m.occlusion_texture();
        let occ_strength = occlusion.as_ref().map(|o| o.strength()).unwrap_or(1.0);
        let occ = occlusion.and_then(|o| self.image(&o.texture()));
        let size = [&mr, &occ]
            .iter()
            .filter_map(|i| i.as_ref().map(|i| (i.width(), i.height())))
            .max()
            .unwrap_or((1, 1));
        let (mr, occ) = (resized(&mr, size), resized(&occ, size));
        let (metal_f, rough_f) = (pbr.metallic_factor(), pbr.roughness_factor());
        let (w, h) = size;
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
        let mut mat = mat.with_texture(TextureSlot::Prm, &prm_name);
        if let Some(info) = pbr.metallic_roughness_texture() {
            mat.samplers[TextureSlot::Prm.index()] = Some(sampler_from(&info.texture().sampler()));
        }
        mat
    }

    /// normalTexture → Texture4 (the default normal map without one).
    fn normal_map(&mut self, m: &gltf::Material, tag: &str, mat: Material) -> Material {
        if let Some(n) = m.normal_texture() {
            if let Some(img) = self.image(&n.texture()) {
                let name = format!("gltf_nor{tag}");
                self.add_image_texture(&name, img, false);
                let mut mat = mat.with_texture(TextureSlot::Nor, &name);
                mat.samplers[TextureSlot::Nor.index()] = Some(sampler_from(&n.texture().sampler()));
                return mat;
            }
        }
        mat.with_texture(TextureSlot::Nor, TextureSlot::Nor.default_texture())
    }

    /// emissive → Texture5, CustomVector3 = emissiveFactor × emissive strength.
    fn emission(&mut self, m: &gltf::Material, tag: &str, mat: Material) -> Material {
        let strength = m.emissive_strength().unwrap_or(1.0);
        let emission = Vec3::from(m.emissive_factor()) * strength;
        let texture = match m.emissive_texture().and_then(|i| self.image(&i.texture())) {
            Some(img) => {
                let name = format!("gltf_emi{tag}");
                self.add_image_texture(&name, img, true);
                name
            }
            None if emission != Vec3::ZERO => "/common/shader/sfxpbs/default_white".to_string(),
            None => "/common/shader/sfxpbs/default_black".to_string(),
        };
        mat.with_texture(TextureSlot::Emi, &texture)
            .with_vector(cv::EMISSION_COLOR, emission.extend(1.0))
    }
}

/// The parameters every converted material sets the same way, then the program's defaults.
fn finish(mat: Material) -> Material {
    let mut mat = mat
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
    crate::load::program_params::fill_program_params(&mut mat);
    mat
}
