//! The game's shader program table (4008 programs), embedded from `assets/shader_programs.txt`
//! (converted from ssbh_wgpu's shaders.json, MIT). Looked up by the 24-character base name.
use std::collections::HashMap;
use std::sync::OnceLock;

pub mod query;

const TABLE: &str = include_str!("../../assets/shader_programs.txt");

/// Kind of a required parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParamKind {
    Vector,
    Float,
    Boolean,
    Texture,
    BlendState,
    RasterizerState,
}

/// A parameter a program reads, with the channels it reads (bit 0 = x .. bit 3 = w).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ProgramParam {
    pub kind: ParamKind,
    pub index: u8,
    pub channels: u8,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    pub name: String,
    pub discard: bool,
    pub premultiplied: bool,
    pub receives_shadow: bool,
    pub sh: bool,
    pub lighting: bool,
    pub anisotropic_rotation: bool,
    pub complexity: f32,
    /// Required vertex attributes (e.g. "map1", "colorSet5") with their channel masks.
    pub attributes: Vec<(String, u8)>,
    pub params: Vec<ProgramParam>,
}

impl Program {
    pub fn reads(&self, kind: ParamKind, index: usize) -> Option<u8> {
        self.params
            .iter()
            .find(|p| p.kind == kind && p.index as usize == index)
            .map(|p| p.channels)
    }
    pub fn reads_vector(&self, index: usize) -> bool {
        self.reads(ParamKind::Vector, index).is_some()
    }
    pub fn reads_float(&self, index: usize) -> bool {
        self.reads(ParamKind::Float, index).is_some()
    }
    pub fn reads_boolean(&self, index: usize) -> bool {
        self.reads(ParamKind::Boolean, index).is_some()
    }
    pub fn reads_texture(&self, index: usize) -> bool {
        self.reads(ParamKind::Texture, index).is_some()
    }
    pub fn requires_attribute(&self, name: &str) -> bool {
        self.attributes.iter().any(|(a, _)| a == name)
    }

    /// A program with no light input at all: no direct light, no SH, no baked lighting
    /// (Texture9), no irradiance cube (Texture2) and no emission (Texture5/14). 188 programs,
    /// mostly stage backgrounds and skyboxes (Texture8); the game shows them unlit, their
    /// albedo (times colorSet2, the baked vertex light, where they read it) as the colour.
    pub fn unlit(&self) -> bool {
        !self.lighting && !self.sh && ![2, 5, 9, 14].iter().any(|&t| self.reads_texture(t))
    }
}

fn channels(s: Option<&str>) -> u8 {
    match s {
        None => 0b1111,
        Some(c) => c.chars().fold(0, |m, ch| {
            m | match ch {
                'x' => 1,
                'y' => 2,
                'z' => 4,
                'w' => 8,
                _ => 0,
            }
        }),
    }
}

fn parse_param(p: &str) -> Option<ProgramParam> {
    let (name, ch) = match p.split_once('.') {
        Some((n, c)) => (n, Some(c)),
        None => (p, None),
    };
    let (kind, rest) = [
        ("BS", ParamKind::BlendState),
        ("RS", ParamKind::RasterizerState),
        ("V", ParamKind::Vector),
        ("F", ParamKind::Float),
        ("B", ParamKind::Boolean),
        ("T", ParamKind::Texture),
    ]
    .into_iter()
    .find_map(|(prefix, kind)| name.strip_prefix(prefix).map(|r| (kind, r)))?;
    Some(ProgramParam {
        kind,
        index: rest.parse().ok()?,
        channels: channels(ch),
    })
}

fn parse_line(line: &str) -> Option<Program> {
    let mut parts = line.split(' ');
    let name = parts.next()?.to_string();
    let flags: Vec<bool> = parts.next()?.chars().map(|c| c == '1').collect();
    let complexity = parts.next()?.parse().ok()?;
    let list = |s: Option<&str>| -> Vec<String> {
        match s {
            Some("-") | None => Vec::new(),
            Some(s) => s.split(',').map(str::to_string).collect(),
        }
    };
    let attributes = list(parts.next())
        .into_iter()
        .map(|a| match a.split_once('.') {
            Some((n, c)) => (n.to_string(), channels(Some(c))),
            None => (a, 0b1111),
        })
        .collect();
    let params = list(parts.next())
        .iter()
        .filter_map(|p| parse_param(p))
        .collect();
    Some(Program {
        name,
        discard: *flags.first()?,
        premultiplied: *flags.get(1)?,
        receives_shadow: *flags.get(2)?,
        sh: *flags.get(3)?,
        lighting: *flags.get(4)?,
        anisotropic_rotation: *flags.get(5)?,
        complexity,
        attributes,
        params,
    })
}

/// The parsed table. Parsing takes a few milliseconds and happens on first use only.
pub struct ShaderDatabase {
    programs: HashMap<String, Program>,
}

impl ShaderDatabase {
    pub fn get() -> &'static ShaderDatabase {
        static DB: OnceLock<ShaderDatabase> = OnceLock::new();
        DB.get_or_init(|| ShaderDatabase {
            programs: TABLE
                .lines()
                .filter(|l| !l.starts_with('#') && !l.is_empty())
                .filter_map(parse_line)
                .map(|p| (p.name.clone(), p))
                .collect(),
        })
    }

    pub fn len(&self) -> usize {
        self.programs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.programs.is_empty()
    }

    /// Every vertex attribute name some program requires, sorted (found once).
    pub fn attribute_names(&'static self) -> &'static [String] {
        static NAMES: OnceLock<Vec<String>> = OnceLock::new();
        NAMES.get_or_init(|| {
            let mut names: Vec<String> = self
                .programs
                .values()
                .flat_map(|p| p.attributes.iter().map(|(a, _)| a.clone()))
                .collect();
            names.sort();
            names.dedup();
            names
        })
    }

    /// The first program (in name order) matching a predicate.
    pub fn find(&self, f: impl Fn(&Program) -> bool) -> Option<&Program> {
        let mut names: Vec<&String> = self.programs.keys().collect();
        names.sort();
        names
            .into_iter()
            .filter_map(|n| self.programs.get(n))
            .find(|p| f(p))
    }

    /// Looks a program up by a shader label or base name (first 24 characters, tag ignored).
    pub fn program(&self, label: &str) -> Option<&Program> {
        let base = label.get(..24).unwrap_or(label);
        self.programs.get(base)
    }
}

/// The programs the glTF importer and the demo scene use, picked from the table so that every
/// parameter they fill is one the program reads (see `load::gltf`).
pub mod known {
    /// ssbh_editor's default material: Col, NOR, PRM, specular cube, rim; no emission.
    pub const PBR: &str = "SFX_PBS_0100000008008269";
    /// PBR + emission (Texture5 × CustomVector3) + map1 UV transform (CustomVector6); no alpha test.
    pub const PBR_EMISSIVE_UV: &str = "SFX_PBS_010000080a008269";
    /// PBR + emission with the alpha test (discard).
    pub const PBR_EMISSIVE_DISCARD: &str = "SFX_PBS_010000000a048269";
    /// Skin: CustomVector30/CustomVector11.
    pub const SKIN: &str = "SFX_PBS_010000000800826b";
    /// Anisotropic specular: CustomFloat10.
    pub const HAIR: &str = "SFX_PBS_0100080008008269";
    /// Emissive PBR for the demo's glowing sphere.
    pub const EMISSIVE: &str = "SFX_PBS_010000000a008269";
}
