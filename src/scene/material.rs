//! A material as the game's `model.numatb` holds it, typed.
use super::params::{BOOLEAN_COUNT, FLOAT_COUNT, TEXTURE_COUNT, VECTOR_COUNT};
use glam::Vec4;
pub use ssbh_data::matl_data::{
    BlendFactor, BlendStateData, CullMode, FillMode, MagFilter, MaxAnisotropy, MinFilter,
    RasterizerStateData, SamplerData, WrapMode,
};

/// The render pass tag at the end of a shader label (guide, "Render Order").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RenderPass {
    Opaque,
    Far,
    Sort,
    Near,
}

impl RenderPass {
    pub const ALL: [RenderPass; 4] = [
        RenderPass::Opaque,
        RenderPass::Far,
        RenderPass::Sort,
        RenderPass::Near,
    ];

    pub fn tag(self) -> &'static str {
        match self {
            RenderPass::Opaque => "_opaque",
            RenderPass::Far => "_far",
            RenderPass::Sort => "_sort",
            RenderPass::Near => "_near",
        }
    }
}

/// A shader label split into the 24-character program name and its pass tag.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct ShaderLabel {
    pub program: String,
    /// `None` for an untagged label (the game's `nu::Final` variant); drawn with `_opaque`.
    pub pass: Option<RenderPass>,
    /// Whatever followed the program name when it was not a known tag, kept for saving.
    pub unknown_suffix: String,
}

impl ShaderLabel {
    pub fn new(program: &str, pass: RenderPass) -> Self {
        ShaderLabel {
            program: program.to_string(),
            pass: Some(pass),
            unknown_suffix: String::new(),
        }
    }

    pub fn parse(label: &str) -> Self {
        let split = label
            .char_indices()
            .nth(24)
            .map(|(i, _)| i)
            .unwrap_or(label.len());
        let (program, rest) = label.split_at(split);
        let pass = RenderPass::ALL.into_iter().find(|p| rest == p.tag());
        ShaderLabel {
            program: program.to_string(),
            pass,
            unknown_suffix: if pass.is_some() {
                String::new()
            } else {
                rest.to_string()
            },
        }
    }

    /// The pass the mesh is drawn in.
    pub fn render_pass(&self) -> RenderPass {
        self.pass.unwrap_or(RenderPass::Opaque)
    }

    pub fn to_label(&self) -> String {
        match self.pass {
            Some(p) => format!("{}{}", self.program, p.tag()),
            None => format!("{}{}", self.program, self.unknown_suffix),
        }
    }
}

/// One material. `None` means "not present in the material": the shader then reads zero for a
/// parameter (or the slot's default texture), exactly as the game does.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    pub label: String,
    pub shader: ShaderLabel,
    pub vectors: [Option<Vec4>; VECTOR_COUNT],
    pub floats: [Option<f32>; FLOAT_COUNT],
    pub booleans: [Option<bool>; BOOLEAN_COUNT],
    /// Texture names (file name without extension, a `/common/...` default or `#replace_cubemap`).
    pub textures: [Option<String>; TEXTURE_COUNT],
    /// Sampler N goes with Texture N.
    pub samplers: [Option<SamplerData>; TEXTURE_COUNT],
    pub blend_state: Option<BlendStateData>,
    pub rasterizer_state: Option<RasterizerStateData>,
    /// Parameters this type does not model (UVTransform, BlendState1.., ...), kept so saving
    /// writes them back unchanged.
    pub extra: Option<ssbh_data::matl_data::MatlEntryData>,
}

impl Material {
    pub fn new(label: &str, shader: ShaderLabel) -> Self {
        Material {
            label: label.to_string(),
            shader,
            vectors: [None; VECTOR_COUNT],
            floats: [None; FLOAT_COUNT],
            booleans: [None; BOOLEAN_COUNT],
            textures: Default::default(),
            samplers: Default::default(),
            blend_state: None,
            rasterizer_state: None,
            extra: None,
        }
    }

    /// CustomVectorN as the shader reads it (zero when absent).
    pub fn vector(&self, index: usize) -> Vec4 {
        self.vectors
            .get(index)
            .copied()
            .flatten()
            .unwrap_or(Vec4::ZERO)
    }

    pub fn float(&self, index: usize) -> f32 {
        self.floats.get(index).copied().flatten().unwrap_or(0.0)
    }

    pub fn boolean(&self, index: usize) -> bool {
        self.booleans.get(index).copied().flatten().unwrap_or(false)
    }

    pub fn with_vector(mut self, index: usize, v: Vec4) -> Self {
        self.vectors[index] = Some(v);
        self
    }

    pub fn with_float(mut self, index: usize, v: f32) -> Self {
        self.floats[index] = Some(v);
        self
    }

    pub fn with_boolean(mut self, index: usize, v: bool) -> Self {
        self.booleans[index] = Some(v);
        self
    }

    pub fn with_texture(mut self, slot: super::params::TextureSlot, name: &str) -> Self {
        self.textures[slot.index()] = Some(name.to_string());
        if self.samplers[slot.index()].is_none() {
            self.samplers[slot.index()] = Some(default_sampler(slot.is_cube()));
        }
        self
    }

    pub fn blend(&self) -> BlendStateData {
        self.blend_state.clone().unwrap_or_default()
    }

    pub fn rasterizer(&self) -> RasterizerStateData {
        self.rasterizer_state.clone().unwrap_or_default()
    }
}

/// Repeat for 2D slots, clamp for cubes (cube slots should clamp, material_facts.md 2.1).
pub fn default_sampler(cube: bool) -> SamplerData {
    let wrap = if cube {
        WrapMode::ClampToEdge
    } else {
        WrapMode::Repeat
    };
    SamplerData {
        wraps: wrap,
        wrapt: wrap,
        wrapr: wrap,
        ..SamplerData::default()
    }
}

/// The guide's alpha blending presets (Transparency, "Alpha Blending Presets").
pub mod blend_presets {
    use super::{BlendFactor, BlendStateData};

    fn preset(src: BlendFactor, dst: BlendFactor) -> BlendStateData {
        BlendStateData {
            source_color: src,
            destination_color: dst,
            ..BlendStateData::default()
        }
    }
    pub fn opaque() -> BlendStateData {
        preset(BlendFactor::One, BlendFactor::Zero)
    }
    pub fn additive() -> BlendStateData {
        preset(BlendFactor::One, BlendFactor::One)
    }
    pub fn premultiplied() -> BlendStateData {
        preset(BlendFactor::One, BlendFactor::OneMinusSourceAlpha)
    }
    pub fn straight_alpha() -> BlendStateData {
        preset(BlendFactor::SourceAlpha, BlendFactor::OneMinusSourceAlpha)
    }
    pub fn black() -> BlendStateData {
        preset(BlendFactor::Zero, BlendFactor::Zero)
    }
}
