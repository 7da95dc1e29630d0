//! Debug views and other render toggles (`render --debug-mode NAME`, the viewer's settings).
use super::SceneError;

/// What the model shader outputs ([`DebugMode::code`] is its `DEBUG_*` code).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum DebugMode {
    #[default]
    Shaded,
    Basic,
    Normals,
    Bitangents,
    Unlit,
    Albedo,
    Position0,
    Normal0,
    Tangent0,
    ShaderComplexity,
    /// TextureN as sampled (0..=16).
    Texture(u8),
    /// A UV set drawn as a test pattern: 0 map1, 1 uvSet, 2 uvSet1, 3 uvSet2, 4 bake1.
    Uv(u8),
    /// colorSet1..7 with the game's scale.
    ColorSet(u8),
    /// colorSet1..7 raw.
    ColorSetRaw(u8),
}

const UV_NAMES: [&str; 5] = ["map1", "uvset", "uvset1", "uvset2", "bake1"];

impl DebugMode {
    /// The `DEBUG_*` code the model shader switches on (shaders/frame.wgsl, generated).
    pub fn code(self) -> u32 {
        use crate::shader_interface::frame::*;
        match self {
            DebugMode::Shaded => DEBUG_SHADED,
            DebugMode::Basic => DEBUG_BASIC,
            DebugMode::Normals => DEBUG_NORMALS,
            DebugMode::Bitangents => DEBUG_BITANGENTS,
            DebugMode::Unlit => DEBUG_UNLIT,
            DebugMode::Albedo => DEBUG_ALBEDO,
            DebugMode::Position0 => DEBUG_POSITION0,
            DebugMode::Normal0 => DEBUG_NORMAL0,
            DebugMode::Tangent0 => DEBUG_TANGENT0,
            DebugMode::ShaderComplexity => DEBUG_COMPLEXITY,
            DebugMode::Texture(n) => DEBUG_TEXTURE + n.min(16) as u32,
            DebugMode::Uv(n) => DEBUG_UV + n.min(4) as u32,
            DebugMode::ColorSet(n) => DEBUG_COLOR_SET + n.clamp(1, 7) as u32 - 1,
            DebugMode::ColorSetRaw(n) => DEBUG_COLOR_SET_RAW + n.clamp(1, 7) as u32 - 1,
        }
    }

    /// Every mode, for listings, golden images and the viewer's menu.
    pub fn all() -> Vec<DebugMode> {
        let mut v = vec![
            DebugMode::Shaded,
            DebugMode::Basic,
            DebugMode::Normals,
            DebugMode::Bitangents,
            DebugMode::Unlit,
            DebugMode::Albedo,
            DebugMode::Position0,
            DebugMode::Normal0,
            DebugMode::Tangent0,
            DebugMode::ShaderComplexity,
        ];
        v.extend((0..=16).filter(|&n| n != 15).map(DebugMode::Texture));
        v.extend((0..5).map(DebugMode::Uv));
        v.extend((1..=7).map(DebugMode::ColorSet));
        v.extend((1..=7).map(DebugMode::ColorSetRaw));
        v
    }

    pub fn name(self) -> String {
        match self {
            DebugMode::Shaded => "shaded".into(),
            DebugMode::Basic => "basic".into(),
            DebugMode::Normals => "normals".into(),
            DebugMode::Bitangents => "bitangents".into(),
            DebugMode::Unlit => "unlit".into(),
            DebugMode::Albedo => "albedo".into(),
            DebugMode::Position0 => "position0".into(),
            DebugMode::Normal0 => "normal0".into(),
            DebugMode::Tangent0 => "tangent0".into(),
            DebugMode::ShaderComplexity => "complexity".into(),
            DebugMode::Texture(n) => format!("texture{n}"),
            DebugMode::Uv(n) => UV_NAMES[n.min(4) as usize].into(),
            DebugMode::ColorSet(n) => format!("colorset{n}"),
            DebugMode::ColorSetRaw(n) => format!("colorset{n}_raw"),
        }
    }

    /// The group the viewer lists the mode under.
    pub fn group(self) -> &'static str {
        match self {
            DebugMode::Shaded
            | DebugMode::Basic
            | DebugMode::Unlit
            | DebugMode::Albedo
            | DebugMode::ShaderComplexity => "Shading",
            DebugMode::Normals | DebugMode::Bitangents => "Surface vectors",
            DebugMode::Position0 | DebugMode::Normal0 | DebugMode::Tangent0 => "Vertex attributes",
            DebugMode::Texture(_) => "Textures",
            DebugMode::Uv(_) => "UV sets",
            DebugMode::ColorSet(_) | DebugMode::ColorSetRaw(_) => "Colour sets",
        }
    }

    /// The groups in the order the viewer lists them.
    pub const GROUPS: [&'static str; 6] = [
        "Shading",
        "Surface vectors",
        "Vertex attributes",
        "Textures",
        "UV sets",
        "Colour sets",
    ];

    /// What the viewer calls the mode: the game's name with what it holds
    /// (material_facts §2 and §4: "Texture6 (PRM)", "colorSet5 (layer blend)").
    pub fn label(self) -> String {
        const TEXTURES: [&str; 17] = [
            "Col",
            "Col layer 2",
            "irradiance cube",
            "baked AO",
            "NOR",
            "Emi",
            "PRM",
            "specular cube",
            "diffuse cube",
            "baked light",
            "diffuse layer 1",
            "diffuse layer 2",
            "diffuse layer 3",
            "projection light",
            "Emi layer 2",
            "shadow",
            "ink NOR",
        ];
        const COLOR_SETS: [&str; 7] = [
            "vertex colour",
            "baked light",
            "vertex colour 2",
            "specular tint?",
            "layer blend",
            "plant warp",
            "fog",
        ];
        let uv = ["map1", "uvSet", "uvSet1", "uvSet2", "bake1"];
        match self {
            DebugMode::Shaded => "Shaded (the game's look)".into(),
            DebugMode::Basic => "Basic (plain lighting)".into(),
            DebugMode::Unlit => "Unlit".into(),
            DebugMode::Albedo => "Albedo".into(),
            DebugMode::ShaderComplexity => "Shader complexity".into(),
            DebugMode::Normals => "Normals (after NOR)".into(),
            DebugMode::Bitangents => "Bitangents".into(),
            DebugMode::Position0 => "Position0".into(),
            DebugMode::Normal0 => "Normal0".into(),
            DebugMode::Tangent0 => "Tangent0".into(),
            DebugMode::Texture(n) => {
                let n = n.min(16);
                format!("Texture{n} ({})", TEXTURES[n as usize])
            }
            DebugMode::Uv(n) => format!("{} (test pattern)", uv[n.min(4) as usize]),
            DebugMode::ColorSet(n) => {
                let n = n.clamp(1, 7);
                format!("colorSet{n} ({})", COLOR_SETS[n as usize - 1])
            }
            DebugMode::ColorSetRaw(n) => {
                let n = n.clamp(1, 7);
                format!("colorSet{n} raw ({})", COLOR_SETS[n as usize - 1])
            }
        }
    }

    /// Parses a mode name (case-insensitive), as listed by [`DebugMode::all`].
    pub fn parse(s: &str) -> Result<Self, SceneError> {
        let lower = s.to_ascii_lowercase();
        DebugMode::all()
            .into_iter()
            .find(|m| m.name() == lower)
            .ok_or_else(|| {
                let names: Vec<String> = DebugMode::all().iter().map(|m| m.name()).collect();
                SceneError::UnknownDebugMode {
                    given: s.to_string(),
                    known: names.join(", "),
                }
            })
    }
}

/// A material transition (guide, Material Transitions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transition {
    Ink,
    MetalBox,
    Gold,
    Ditto,
}

impl Transition {
    /// The `TRANSITION_*` code (shaders/frame.wgsl, generated).
    pub fn code(self) -> u32 {
        use crate::shader_interface::frame::*;
        match self {
            Transition::Ink => TRANSITION_INK,
            Transition::MetalBox => TRANSITION_METAL_BOX,
            Transition::Gold => TRANSITION_GOLD,
            Transition::Ditto => TRANSITION_DITTO,
        }
    }

    /// Parses `ink`, `metal-box` (or `metal`), `gold`, `ditto`; case, `-`, `_` and spaces ignored.
    pub fn from_name(s: &str) -> Result<Self, SceneError> {
        match s.to_ascii_lowercase().replace(['-', '_', ' '], "").as_str() {
            "ink" => Ok(Transition::Ink),
            "metalbox" | "metal" => Ok(Transition::MetalBox),
            "gold" => Ok(Transition::Gold),
            "ditto" => Ok(Transition::Ditto),
            _ => Err(SceneError::UnknownTransition(s.to_string())),
        }
    }
}

/// Parses a channel mask like `r`, `rgb`, `a` into bits (R = 1, G = 2, B = 4, A = 8).
pub fn parse_channel_mask(s: &str) -> Result<u8, SceneError> {
    let mut m = 0;
    for c in s.to_ascii_lowercase().chars() {
        m |= match c {
            'r' => 1,
            'g' => 2,
            'b' => 4,
            'a' => 8,
            _ => return Err(SceneError::BadChannelMask(s.to_string())),
        };
    }
    if m == 0 {
        return Err(SceneError::EmptyChannelMask);
    }
    Ok(m)
}

/// Render toggles (all on by default).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Toggles {
    pub diffuse: bool,
    pub specular: bool,
    pub emission: bool,
    pub rim: bool,
    pub vertex_color: bool,
    /// Off shows raw colour-set values (the guide's "Vertex Color" advice).
    pub vertex_color_scale: bool,
    pub shadows: bool,
}

impl Default for Toggles {
    fn default() -> Self {
        Toggles {
            diffuse: true,
            specular: true,
            emission: true,
            rim: true,
            vertex_color: true,
            vertex_color_scale: true,
            shadows: true,
        }
    }
}

impl Toggles {
    /// Bits of `RENDER_*` (shaders/frame.wgsl, generated).
    pub fn bits(self) -> u32 {
        use crate::shader_interface::frame::*;
        [
            (self.diffuse, RENDER_DIFFUSE),
            (self.specular, RENDER_SPECULAR),
            (self.emission, RENDER_EMISSION),
            (self.rim, RENDER_RIM),
            (self.vertex_color, RENDER_VERTEX_COLOR),
            (self.vertex_color_scale, RENDER_VERTEX_COLOR_SCALE),
            (self.shadows, RENDER_SHADOWS),
        ]
        .iter()
        .fold(0, |m, (on, bit)| if *on { m | bit } else { m })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_debug_mode_is_grouped_and_named_by_meaning() {
        let all = DebugMode::all();
        let mut labels: Vec<String> = all.iter().map(|m| m.label()).collect();
        for m in &all {
            assert!(DebugMode::GROUPS.contains(&m.group()), "{m:?}");
        }
        assert_eq!(DebugMode::Texture(6).label(), "Texture6 (PRM)");
        assert_eq!(DebugMode::Texture(4).label(), "Texture4 (NOR)");
        assert_eq!(DebugMode::ColorSet(5).label(), "colorSet5 (layer blend)");
        assert_eq!(DebugMode::Uv(4).label(), "bake1 (test pattern)");
        labels.sort();
        let n = labels.len();
        labels.dedup();
        assert_eq!(labels.len(), n, "labels are unique");
    }
}
