//! Short names and tooltips for every documented material parameter (after
//! `material_facts.md` sections 1–2 and the rendering guide), restated for the editor.
//! `None` means nothing is known about the parameter.
use super::params::TextureSlot;

/// What the editor shows for one parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamDoc {
    /// A few words, shown next to the parameter's game name.
    pub name: &'static str,
    /// The tooltip: what the components do.
    pub tooltip: &'static str,
    /// Edited with a colour picker (RGB, alpha where the fourth component is alpha-like).
    pub color: bool,
}

const fn doc(name: &'static str, tooltip: &'static str) -> Option<ParamDoc> {
    Some(ParamDoc {
        name,
        tooltip,
        color: false,
    })
}

const fn color(name: &'static str, tooltip: &'static str) -> Option<ParamDoc> {
    Some(ParamDoc {
        name,
        tooltip,
        color: true,
    })
}

pub fn vector(index: usize) -> Option<ParamDoc> {
    match index {
        0 => doc("Alpha floor", "X raises texture alpha before the alpha test (alpha = max(alpha, X); pixels under 0.5 are discarded, so X = 1 disables the test). Y: Ryu/Ken focus intensity. Z unknown, W unused."),
        1 | 2 => color("Colour (pikmin_planet)", "An orange/yellow RGBA value on a few pikmin_planet stage models; effect unknown."),
        3 => color("Emission colour", "Multiplies the emissive maps (Texture5/14). Values above 1 drive bloom; 0 removes emission. Some shaders also scale alpha with it."),
        4 | 5 => color("Colour (single model)", "White on a single model each; effect unknown."),
        6 => doc("UV transform map1", "Layer 1 (map1) UVs: X/Y scale, Z/W translation."),
        8 => color("Final colour multiplier", "Multiplies the final RGB after diffuse, specular, emission and rim. The reference viewer also multiplies alpha by W."),
        9 => doc("Unknown (fog?)", "Always (1,1,1,1) or (0.262,-0.643,-0.720,0) in the game files; X may be a fog intensity (unverified)."),
        11 => color("Skin colour", "Fake subsurface scattering colour (RGB) for skin materials, blended by CustomVector30.x and the PRM red channel."),
        13 => color("Albedo tint", "Multiplies the albedo (diffuse) colour; may affect alpha. Present on most materials."),
        14 => color("Rim light", "RGB = rim light colour, A = how strongly it blends in."),
        18 => doc("Sprite sheet", "X columns, Y rows, Z frames per sprite, W sprite count (X·Y = W for a full sheet)."),
        19 => color("Colour (unknown)", "RGBA, usually (1,1,1,1); effect unknown."),
        20..=25 => doc("Stage parameter", "Used only by stages and barely understood. CV20 RGB reaches 10; CV23 RGB looks like a fog colour with W up to 2400."),
        27 => doc("Distance fog", "X = fog intensity; Y/Z/W unknown."),
        28 => doc("Unknown", "Required by exactly one program (all components); meaning unknown."),
        29 => doc("Model rotation", "Rotating stage models: X = angle (e.g. 30, -60, 720), W = 300 or 0."),
        30 => doc("Skin parameters", "X = subsurface blend factor, Y = diffuse smoothing (sharpness of the light falloff). Z/W unused."),
        31 => doc("UV transform uvSet", "Layer 2 (uvSet) UVs: X/Y scale, Z/W translation."),
        32 => doc("UV transform uvSet1", "Layer 3 (uvSet1) UVs: X/Y scale, Z/W translation."),
        33 => doc("UV transform (4 colour maps)", "Probably a UV transform for materials with four base colour maps (unverified)."),
        34 => doc("UV transform dual normal", "Scale (X/Y) and translation (Z/W) of the second normal map sample (water)."),
        35 => color("Colour (with CF11/CF12)", "RGBA with A 0 or 1, used together with CustomFloat11 and 12; effect unknown."),
        37..=39 => doc("Vegetation warp", "Rotation/warp effect for plants, with CustomFloat18 and colorSet6."),
        40 => doc("Unknown", "Always (1,25,1,25) in the game files."),
        42 => doc("Rim-like term", "A rim-like effect smoothed between Z (start) and W (end); X/Y unused."),
        43 => doc("Height gradient range", "X/Y = start and end height of a vertex-height colour gradient (with CustomVector44/45)."),
        44 => color("Height gradient start", "RGB colour at the gradient's start height (CustomVector43.x)."),
        45 => color("Height gradient end", "RGB colour at the gradient's end height (CustomVector43.y)."),
        46 => color("Colour (Bayonetta)", "RGBA on Bayonetta's body animation mesh; effect unknown."),
        47 => doc("Constant PRM", "Replaces the PRM texture: X metalness, Y roughness, Z ambient occlusion, W specular. Only the components the program reads take effect."),
        _ => None,
    }
}

pub fn float(index: usize) -> Option<ParamDoc> {
    match index {
        1 => doc("AO map intensity", "Strength of the baked AO map (Texture3); the source's wording is ambiguous (unverified)."),
        4 => doc("Normal UV distortion", "How strongly the normal map distorts UVs (water, dUdV effects)."),
        8 => doc("Rim albedo tint", "How much the albedo tints the rim light (SSBH Editor's default material uses 0.4)."),
        9 => doc("Unknown", "Used by 20 programs; meaning unknown."),
        10 => doc("Anisotropy", "Specular anisotropy: 0 is a round highlight, larger values stretch it (like Blender Principled's anisotropy)."),
        11 | 12 => doc("Distance-like range", "Large ranges (0..20000, -100..100000) used with CustomVector35; meaning unverified."),
        16 => doc("Depth offset", "Vertex shader depth offset used for sorting overlapping meshes."),
        17 => doc("Unknown", "0.5 on two stage models; meaning unknown."),
        18 => doc("Vegetation warp", "Plant warp effect, with CustomVector37–39."),
        19 => doc("Angle fade (IOR-like)", "An IOR-like value: higher is more opaque with stronger reflections at grazing angles."),
        _ => None,
    }
}

pub fn boolean(index: usize) -> Option<ParamDoc> {
    match index {
        1 => doc("PRM specular", "On: specular comes from the PRM alpha channel. Off: a constant 0.16 (F0 = 0.032)."),
        2 => doc("Alpha override", "On writes an output alpha of 0 (premultiplied programs)."),
        3 => doc("Direct specular", "Specular highlight from the light on/off."),
        4 => doc("Cube map specular", "Indirect specular from the specular cube map (Texture7) on/off."),
        5 => doc("Scroll map1", "Scroll CustomVector6's translation with time."),
        6 => doc("Scroll uvSet", "Scroll CustomVector31's translation with time."),
        7 => doc("Scroll uvSet1", "Scroll CustomVector32's translation with time."),
        8 => doc("Unknown", "On for a couple of stage models; meaning unknown."),
        9 => doc("Sprite select", "Sprite sheets: CustomVector18.z picks the sprite instead of animating (some shaders ignore it)."),
        10 => doc("Unknown", "Off for spirits floor models; meaning unknown."),
        11 => doc("Additive layer", "Layer blending: on = additive, off = alpha over."),
        12 => doc("Unknown", "Used by 861 programs; meaning unknown."),
        _ => None,
    }
}

pub fn texture(index: usize) -> Option<ParamDoc> {
    let d = |name, tooltip| doc(name, tooltip);
    let slot = |s: TextureSlot| s.index();
    match index {
        i if i == slot(TextureSlot::Col) => d(
            "Col",
            "Albedo layer 1 (RGB) with opacity in alpha; map1 UVs; sRGB.",
        ),
        i if i == slot(TextureSlot::Col2) => d(
            "Col layer 2",
            "Second albedo layer (e.g. irises) over layer 1; uvSet UVs; sRGB.",
        ),
        i if i == slot(TextureSlot::IrradianceCube) => d(
            "Irradiance cube",
            "Diffuse image-based light, a small cube map; not sRGB.",
        ),
        i if i == slot(TextureSlot::BakedAo) => d(
            "Baked AO",
            "Baked ambient occlusion for stages, may hold coloured light; bake1 UVs.",
        ),
        i if i == slot(TextureSlot::Nor) => d(
            "NOR",
            "RG = normal X/Y, B = transition mask, A = cavity; map1 UVs; not sRGB.",
        ),
        i if i == slot(TextureSlot::Emi) => d(
            "Emissive",
            "Emission layer 1, multiplied by CustomVector3; sRGB.",
        ),
        i if i == slot(TextureSlot::Prm) => d(
            "PRM",
            "R metalness (skin: subsurface mask), G roughness, B AO, A specular; not sRGB.",
        ),
        i if i == slot(TextureSlot::SpecularCube) => d(
            "Specular cube",
            "Mipmapped HDR reflection cube; roughness picks the mip.",
        ),
        i if i == slot(TextureSlot::DiffuseCube) => d(
            "Diffuse cube",
            "Replaces albedo RGB with a cube lookup (skyboxes).",
        ),
        i if i == slot(TextureSlot::BakeLit) => d(
            "Baked lighting",
            "RGB = ambient light ×8, A = shadow mask for direct light; bake1 UVs.",
        ),
        i if i == slot(TextureSlot::Diffuse) => {
            d("Diffuse layer 1", "Colour layer, mask or effect; map1 UVs.")
        }
        i if i == slot(TextureSlot::Diffuse2) => d(
            "Diffuse layer 2",
            "Colour layer, mask or effect; uvSet UVs.",
        ),
        i if i == slot(TextureSlot::Diffuse3) => d(
            "Diffuse layer 3",
            "Colour layer; uvSet1 UVs in the reference viewer.",
        ),
        i if i == slot(TextureSlot::ProjectionLight) => d(
            "Projection light",
            "Multiplies specular on some stages; projected from positions.",
        ),
        i if i == slot(TextureSlot::Emi2) => {
            d("Emissive layer 2", "Emission layer 2 on uvSet; sRGB.")
        }
        i if i == slot(TextureSlot::Shadow) => d(
            "Shadow map",
            "Reserved by the game for the shadow map; not a material texture.",
        ),
        i if i == slot(TextureSlot::InkNor) => {
            d("Ink normal", "Ink normal map for stage ink meshes.")
        }
        17..=19 => d("Unused", "No program reads this slot."),
        _ => None,
    }
}

pub const BLEND_STATE: ParamDoc = ParamDoc {
    name: "Blending",
    tooltip: "How the colour combines with what is behind it: source and destination factors, and alpha to coverage.",
    color: false,
};

pub const RASTERIZER_STATE: ParamDoc = ParamDoc {
    name: "Rasterizer",
    tooltip: "Polygon fill (solid or wireframe), face culling and depth bias.",
    color: false,
};

#[cfg(test)]
mod tests {
    #[test]
    fn every_program_vector_with_a_known_meaning_has_a_doc() {
        for i in [0, 3, 6, 8, 11, 13, 14, 18, 30, 31, 32, 47] {
            assert!(super::vector(i).is_some(), "CustomVector{i}");
        }
        assert!(super::vector(7).is_none());
        assert!(super::vector(13).is_some_and(|d| d.color));
        assert!(super::float(10).is_some() && super::boolean(1).is_some());
        for i in 0..17 {
            assert!(super::texture(i).is_some(), "Texture{i}");
        }
    }
}
