//! Names of the parameters and texture slots the renderer reads, after the rendering guide and
//! `material_facts.md`. Use these instead of raw indices or strings.
use glam::Vec4;

/// Number of CustomVector, CustomFloat, CustomBoolean and Texture parameters a material can hold.
pub const VECTOR_COUNT: usize = 64;
pub const FLOAT_COUNT: usize = 20;
pub const BOOLEAN_COUNT: usize = 20;
pub const TEXTURE_COUNT: usize = 20;

/// CustomVector indices with a known meaning.
pub mod cv {
    /// X: alpha floor for the alpha test (`max(alpha, CustomVector0.x)`).
    pub const ALPHA_FLOOR: usize = 0;
    /// Emission colour multiplier (Texture5/14).
    pub const EMISSION_COLOR: usize = 3;
    /// UV transform of map1: scale xy, translation zw.
    pub const UV_TRANSFORM_MAP1: usize = 6;
    /// UV transform of uvSet (layer 2).
    pub const UV_TRANSFORM_UV_SET: usize = 31;
    /// UV transform of uvSet1 (layer 3).
    pub const UV_TRANSFORM_UV_SET1: usize = 32;
    /// Final colour multiplier.
    pub const FINAL_COLOR: usize = 8;
    /// Skin (fake subsurface) colour.
    pub const SKIN_COLOR: usize = 11;
    /// Albedo tint.
    pub const ALBEDO_TINT: usize = 13;
    /// Rim light colour (rgb) and blend (a).
    pub const RIM_COLOR: usize = 14;
    /// Skin: x = blend, y = diffuse wrap.
    pub const SKIN_PARAMS: usize = 30;
    /// Constant PRM values in place of Texture6.
    pub const CONSTANT_PRM: usize = 47;
}

/// CustomFloat indices with a known meaning.
pub mod cf {
    /// How much albedo tints the rim light.
    pub const RIM_ALBEDO_TINT: usize = 8;
    /// Specular anisotropy.
    pub const ANISOTROPY: usize = 10;
    /// Depth offset used for sorting.
    pub const DEPTH_OFFSET: usize = 16;
}

/// CustomBoolean indices with a known meaning.
pub mod cb {
    /// true = PRM.a specular, false = constant 0.16.
    pub const PRM_SPECULAR: usize = 1;
    /// Direct light specular.
    pub const DIRECT_SPECULAR: usize = 3;
    /// Specular cube map.
    pub const INDIRECT_SPECULAR: usize = 4;
}

/// The texture slots: Texture0..Texture19.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum TextureSlot {
    Col = 0,
    Col2 = 1,
    IrradianceCube = 2,
    BakedAo = 3,
    Nor = 4,
    Emi = 5,
    Prm = 6,
    SpecularCube = 7,
    DiffuseCube = 8,
    BakeLit = 9,
    Diffuse = 10,
    Diffuse2 = 11,
    Diffuse3 = 12,
    ProjectionLight = 13,
    Emi2 = 14,
    Shadow = 15,
    InkNor = 16,
}

impl TextureSlot {
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The slot of `TextureN`; `None` past Texture16 (17–19 are unused).
    pub fn from_index(n: usize) -> Option<TextureSlot> {
        use TextureSlot::*;
        const ALL: [TextureSlot; 17] = [
            Col,
            Col2,
            IrradianceCube,
            BakedAo,
            Nor,
            Emi,
            Prm,
            SpecularCube,
            DiffuseCube,
            BakeLit,
            Diffuse,
            Diffuse2,
            Diffuse3,
            ProjectionLight,
            Emi2,
            Shadow,
            InkNor,
        ];
        ALL.get(n).copied()
    }

    /// Whether the slot holds a cube map (Texture2/7/8).
    pub const fn is_cube(self) -> bool {
        matches!(
            self,
            TextureSlot::IrradianceCube | TextureSlot::SpecularCube | TextureSlot::DiffuseCube
        )
    }

    /// The CustomVector that transforms the UVs the slot samples (material_facts 4.3 and the
    /// slot table: map1 → CV6, uvSet → CV31, uvSet1 → CV32); `None` for cube maps, bake1, the
    /// projection light map and slots with no known UVs. Every slot on one UV set shares it.
    pub const fn uv_transform(self) -> Option<usize> {
        match self {
            TextureSlot::Col
            | TextureSlot::Nor
            | TextureSlot::Emi
            | TextureSlot::Prm
            | TextureSlot::Diffuse => Some(cv::UV_TRANSFORM_MAP1),
            TextureSlot::Col2 | TextureSlot::Diffuse2 | TextureSlot::Emi2 => {
                Some(cv::UV_TRANSFORM_UV_SET)
            }
            TextureSlot::Diffuse3 => Some(cv::UV_TRANSFORM_UV_SET1),
            _ => None,
        }
    }

    /// Whether the slot holds colour data and should use an sRGB format (guide, "Recommended Formats").
    pub const fn expects_srgb(self) -> bool {
        matches!(
            self,
            TextureSlot::Col
                | TextureSlot::Col2
                | TextureSlot::BakedAo
                | TextureSlot::Emi
                | TextureSlot::DiffuseCube
                | TextureSlot::BakeLit
                | TextureSlot::Diffuse
                | TextureSlot::Diffuse2
                | TextureSlot::Diffuse3
                | TextureSlot::Emi2
        )
    }

    /// The default texture ssbh_editor assigns (material_facts.md 2.1), used for a required slot
    /// the material lacks.
    pub const fn default_texture(self) -> &'static str {
        match self {
            TextureSlot::IrradianceCube | TextureSlot::SpecularCube | TextureSlot::DiffuseCube => {
                REPLACE_CUBEMAP
            }
            TextureSlot::Nor => "/common/shader/sfxpbs/fighter/default_normal",
            TextureSlot::Prm => "/common/shader/sfxpbs/fighter/default_params",
            TextureSlot::Emi | TextureSlot::Emi2 | TextureSlot::BakeLit => {
                "/common/shader/sfxpbs/default_black"
            }
            _ => "/common/shader/sfxpbs/default_white",
        }
    }
}

/// The stage's reflection cube map.
pub const REPLACE_CUBEMAP: &str = "#replace_cubemap";

/// Solid default textures from `/common/shader/sfxpbs` (material_facts.md 2.2), by the last path
/// component(s) after `sfxpbs/`, lower case.
pub fn default_texture_rgba(name: &str) -> Option<[u8; 4]> {
    let lower = name.to_ascii_lowercase();
    let key = lower.rsplit_once("sfxpbs/").map(|(_, k)| k)?;
    Some(match key {
        "default_black" => [0, 0, 0, 255],
        "default_color" | "default_color2" | "default_color3" | "default_color4" => [255; 4],
        "default_gray" => [123, 121, 123, 255],
        "default_metallicbg" | "default_params" | "fighter/default_params" => [0, 255, 255, 58],
        "default_params_r000_g025_b100" => [0, 65, 255, 255],
        "default_params_r100_g025_b100" => [255, 65, 255, 255],
        "default_params2" => [255, 255, 255, 255],
        // Listed twice in the sources; the PRM-like reading is taken.
        "default_params3" => [0, 117, 255, 58],
        "default_normal" => [132, 120, 255, 255],
        "fighter/default_normal" => [128, 128, 255, 255],
        "default_white" => [255; 4],
        // Not solid in the game (mixed yellow/transparent texels); its average is used.
        "default_diffuse2" => [128, 128, 0, 13],
        _ => return None,
    })
}

/// The value with no effect for a CustomVector the program never reads (material_facts.md 1.1).
pub fn vector_default(index: usize) -> Vec4 {
    match index {
        cv::EMISSION_COLOR | cv::FINAL_COLOR | cv::ALBEDO_TINT | 18 => Vec4::ONE,
        cv::UV_TRANSFORM_MAP1 | 31 | 32 | 33 | 34 => Vec4::new(1.0, 1.0, 0.0, 0.0),
        cv::SKIN_COLOR | cv::SKIN_PARAMS => Vec4::new(0.0, 0.0, 0.0, 1.0),
        _ => Vec4::ZERO,
    }
}

pub fn float_default(index: usize) -> f32 {
    if index == 1 {
        1.0
    } else {
        0.0
    }
}

pub fn boolean_default(index: usize) -> bool {
    matches!(
        index,
        cb::PRM_SPECULAR | cb::DIRECT_SPECULAR | cb::INDIRECT_SPECULAR
    )
}
