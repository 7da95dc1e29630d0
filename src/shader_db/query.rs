//! The Shader Finder's search: the programs of the table that read given parameters, need
//! only the vertex attributes a mesh has, and have the flags asked for. Cheap (CPU, the 4008
//! programs scanned once a query).
use super::{ParamKind, Program, ShaderDatabase};

/// A program flag of the table, as the finder names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flag {
    /// `discard`: the alpha test.
    AlphaTest,
    Premultiplied,
    ReceivesShadow,
    /// Lit by the scene's spherical harmonics (ambient).
    Sh,
    /// Lit by the light set's direct lights.
    Lighting,
    AnisotropicRotation,
}

impl Flag {
    pub const ALL: [Flag; 6] = [
        Flag::AlphaTest,
        Flag::Premultiplied,
        Flag::ReceivesShadow,
        Flag::Sh,
        Flag::Lighting,
        Flag::AnisotropicRotation,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Flag::AlphaTest => "alpha test",
            Flag::Premultiplied => "premultiplied",
            Flag::ReceivesShadow => "receives shadow",
            Flag::Sh => "SH ambient",
            Flag::Lighting => "direct lights",
            Flag::AnisotropicRotation => "anisotropic rotation",
        }
    }

    pub fn of(self, p: &Program) -> bool {
        match self {
            Flag::AlphaTest => p.discard,
            Flag::Premultiplied => p.premultiplied,
            Flag::ReceivesShadow => p.receives_shadow,
            Flag::Sh => p.sh,
            Flag::Lighting => p.lighting,
            Flag::AnisotropicRotation => p.anisotropic_rotation,
        }
    }
}

/// A parameter named as the game does (`CustomVector11`, `Texture5`, `CustomFloat8`,
/// `CustomBoolean1`) or in the table's short form (`V11`, `T5`, `F8`, `B1`).
pub fn parse_param(token: &str) -> Option<(ParamKind, usize)> {
    // The game's names shortened to the table's forms, then read as the table reads them.
    let upper = token.to_ascii_uppercase();
    let short = [
        ("CUSTOMVECTOR", "V"),
        ("CUSTOMFLOAT", "F"),
        ("CUSTOMBOOLEAN", "B"),
        ("TEXTURE", "T"),
    ]
    .into_iter()
    .find_map(|(long, short)| {
        upper
            .strip_prefix(long)
            .map(|rest| format!("{short}{rest}"))
    })
    .unwrap_or(upper);
    let p = super::parse_param(&short)?;
    matches!(
        p.kind,
        ParamKind::Vector | ParamKind::Float | ParamKind::Boolean | ParamKind::Texture
    )
    .then_some((p.kind, p.index as usize))
}

#[derive(Debug, Clone, Default)]
pub struct Query {
    /// Part of the program name (case-insensitive); empty matches all.
    pub name: String,
    /// Parameters the program must read.
    pub params: Vec<(ParamKind, usize)>,
    /// Vertex attributes the program must require (`colorSet5`, `uvSet`).
    pub requires: Vec<String>,
    /// When set, the program may require only these vertex attributes (the mesh's).
    pub attributes: Option<Vec<String>>,
    /// Per flag: required on, required off, or either.
    pub flags: Vec<(Flag, bool)>,
}

impl Query {
    /// The words of `text`: parameter names become parameter filters, vertex attribute names
    /// (`colorSet5`, any case) attribute filters, another word the name part (the last one
    /// wins).
    pub fn set_text(&mut self, text: &str) {
        self.name.clear();
        self.params.clear();
        self.requires.clear();
        let attributes = ShaderDatabase::get().attribute_names();
        for word in text.split_whitespace() {
            if let Some(a) = attributes.iter().find(|a| a.eq_ignore_ascii_case(word)) {
                self.requires.push(a.clone());
            } else if let Some(p) = parse_param(word) {
                self.params.push(p);
            } else {
                self.name = word.to_ascii_lowercase();
            }
        }
    }

    pub fn matches(&self, p: &Program) -> bool {
        (self.name.is_empty() || p.name.to_ascii_lowercase().contains(&self.name))
            && self.params.iter().all(|&(k, i)| p.reads(k, i).is_some())
            && self.requires.iter().all(|a| p.requires_attribute(a))
            && self.flags.iter().all(|&(f, on)| f.of(p) == on)
            && self.attributes.as_ref().is_none_or(|have| {
                p.attributes
                    .iter()
                    .filter(|(a, _)| a != "ink_color_set")
                    .all(|(a, _)| have.iter().any(|h| h == a))
            })
    }

    /// The matching programs, simplest (lowest complexity) first, then by name.
    pub fn run(&self) -> Vec<&'static Program> {
        let mut found: Vec<&'static Program> = ShaderDatabase::get()
            .programs
            .values()
            .filter(|p| self.matches(p))
            .collect();
        found.sort_by(|a, b| {
            a.complexity
                .total_cmp(&b.complexity)
                .then_with(|| a.name.cmp(&b.name))
        });
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameter_words_filter_by_what_the_program_reads() {
        assert_eq!(parse_param("CustomVector11"), Some((ParamKind::Vector, 11)));
        assert_eq!(parse_param("t5"), Some((ParamKind::Texture, 5)));
        assert_eq!(parse_param("CB1"), None);
        let mut q = Query::default();
        q.set_text("CustomVector30 CustomVector11 Texture6");
        let found = q.run();
        assert!(!found.is_empty());
        assert!(found.iter().any(|p| p.name == "SFX_PBS_010000000800826b"));
        for p in &found {
            assert!(p.reads_vector(30) && p.reads_vector(11) && p.reads_texture(6));
        }
        assert!(found.windows(2).all(|w| w[0].complexity <= w[1].complexity));
    }

    #[test]
    fn flags_and_mesh_attributes_narrow_the_list() {
        let all = Query::default().run().len();
        assert_eq!(all, ShaderDatabase::get().len());
        let q = Query {
            flags: vec![(Flag::AlphaTest, true), (Flag::Premultiplied, false)],
            attributes: Some(vec!["map1".into()]),
            ..Query::default()
        };
        let found = q.run();
        assert!(!found.is_empty() && found.len() < all);
        for p in found {
            assert!(p.discard && !p.premultiplied);
            assert!(p
                .attributes
                .iter()
                .all(|(a, _)| a == "map1" || a == "ink_color_set"));
        }
        let mut by_attribute = Query::default();
        by_attribute.set_text("colorset5 Texture0");
        let found = by_attribute.run();
        assert!(!found.is_empty());
        assert!(found
            .iter()
            .all(|p| p.requires_attribute("colorSet5") && p.reads_texture(0)));
        let mut by_name = Query::default();
        by_name.set_text("0100000008008269");
        assert_eq!(by_name.run().len(), 1);
    }
}
