//! A stage's lighting beside the fighter light ([`super::RenderSettings::light`], LightChr):
//! its lights LightStg0.. and the scene parameters that reach shading, and the light set that
//! picks which light a mesh takes (material_facts.md 6.1). Plain data, cheap to change: the
//! renderer writes it into the frame's light array every frame.
use super::Light;
use glam::{Vec3, Vec4};

/// Which light of the scene a mesh's program takes its direct light (`lightDirColor1`) and
/// specular highlight from. In the game `model.xmb` names a model's type and light set; no
/// crate reads XMB, so a model folder under a `stage` folder counts as a stage model using
/// LightStg0 and anything else as a fighter (`render --light-set` and the viewer change it).
/// Programs whose table entry has no `lighting` flag take no direct light from any set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LightSet {
    /// LightChr, the fighter light.
    #[default]
    Fighter,
    /// LightStg N; LightChr when the stage has no such light (or no stage is loaded).
    Stage(u8),
}

impl LightSet {
    /// The index in the frame's light array (0 = LightChr, 1 + N = LightStg N).
    pub fn index(self) -> u32 {
        match self {
            LightSet::Fighter => 0,
            LightSet::Stage(n) => 1 + n as u32,
        }
    }

    /// Parses `fighter` (or `chr`) and `stage` / `stageN` (LightStg N, default 0).
    pub fn parse(s: &str) -> Result<Self, String> {
        let t = s.trim().to_ascii_lowercase();
        if t == "fighter" || t == "chr" {
            return Ok(LightSet::Fighter);
        }
        if let Some(n) = t.strip_prefix("stage") {
            let n = n.trim_start_matches(':');
            if n.is_empty() {
                return Ok(LightSet::Stage(0));
            }
            return n
                .parse::<u8>()
                .map(LightSet::Stage)
                .map_err(|_| format!("{s:?}: the stage light number must be 0..255"));
        }
        Err(format!(
            "{s:?}: expected fighter, stage or stageN (LightStg N)"
        ))
    }

    /// The words `parse` reads back.
    pub fn word(self) -> String {
        match self {
            LightSet::Fighter => "fighter".into(),
            LightSet::Stage(n) => format!("stage{n}"),
        }
    }

    /// The set a model folder at `dir` gets by default: a stage model under a `stage` folder.
    pub fn for_folder(dir: &std::path::Path) -> Self {
        // A relative path may start below the `stage` folder.
        let full = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
        // The nearest `stage` or `fighter` folder above decides (`~/stage/fighter/mario/...`
        // is a fighter).
        let kind = full
            .components()
            .rev()
            .map(|c| c.as_os_str().to_ascii_lowercase())
            .find(|c| c == "stage" || c == "fighter");
        if kind.is_some_and(|k| k == "stage") {
            LightSet::Stage(0)
        } else {
            LightSet::Fighter
        }
    }
}

/// The scene parameters (`sceneAttributesForShaderFX`) that reach shading. Others the file
/// carries are kept by the loader for display only: their effect is not known well enough
/// (material_facts.md 6.1 lists them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneAttributes {
    /// CustomVector8 `g_fresnelColor`: the rim light's colour (rgb) and amount (a).
    pub fresnel_color: Vec4,
    /// CustomVector5 `g_IBL_ColorGain` × CustomVector15 `g_IBL_Scale` (rgb): the specular
    /// cube's multiplier.
    pub ibl_gain: Vec3,
    /// The direction toward the shadow-casting light when the stage overrides it: CustomVector16's
    /// quaternion applied to +Z, used when CustomBoolean1 is false.
    pub shadow_direction: Option<Vec3>,
}

impl Default for SceneAttributes {
    /// No stage: every multiplier 1, the shadow from the light.
    fn default() -> Self {
        SceneAttributes {
            fresnel_color: Vec4::ONE,
            ibl_gain: Vec3::ONE,
            shadow_direction: None,
        }
    }
}

/// A stage's lights and scene parameters; empty (the default) without a stage.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StageLighting {
    /// LightStg0.. in the light file's order, by node name.
    pub lights: Vec<(String, Light)>,
    pub scene: SceneAttributes,
}

impl StageLighting {
    /// The direction toward the light the shadow map is cast from (material_facts.md 6.7):
    /// CustomVector16 when the scene's CustomBoolean1 is false, else LightStg0; `fighter`
    /// (LightChr) without a stage light.
    pub fn shadow_direction(&self, fighter: &Light) -> Vec3 {
        self.scene
            .shadow_direction
            .or_else(|| self.lights.first().map(|(_, l)| l.direction))
            .unwrap_or(fighter.direction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_sets_parse_and_index() {
        assert_eq!(LightSet::parse("fighter"), Ok(LightSet::Fighter));
        assert_eq!(LightSet::parse("Stage"), Ok(LightSet::Stage(0)));
        assert_eq!(LightSet::parse("stage3"), Ok(LightSet::Stage(3)));
        assert!(LightSet::parse("stage999").is_err());
        assert!(LightSet::parse("sun").is_err());
        assert_eq!(LightSet::Stage(3).index(), 4);
        assert_eq!(
            LightSet::parse(&LightSet::Stage(7).word()),
            Ok(LightSet::Stage(7))
        );
        let dir = std::path::Path::new("/mods/stage/battlefield/normal/model/bg");
        assert_eq!(LightSet::for_folder(dir), LightSet::Stage(0));
        let dir = std::path::Path::new("/mods/fighter/mario/model/body/c00");
        assert_eq!(LightSet::for_folder(dir), LightSet::Fighter);
        let dir = std::path::Path::new("/home/stage/fighter/mario/model/body/c00");
        assert_eq!(LightSet::for_folder(dir), LightSet::Fighter);
    }

    #[test]
    fn the_shadow_comes_from_lightstg0_unless_the_scene_overrides_it() {
        let chr = Light::default();
        let mut s = StageLighting::default();
        assert_eq!(s.shadow_direction(&chr), chr.direction);
        let stg = Light {
            direction: Vec3::Y,
            ..chr
        };
        s.lights.push(("LightStg0".into(), stg));
        assert_eq!(s.shadow_direction(&chr), Vec3::Y);
        s.scene.shadow_direction = Some(Vec3::X);
        assert_eq!(s.shadow_direction(&chr), Vec3::X);
    }
}
