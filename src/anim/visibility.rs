//! Which mesh objects are shown: the rest-pose rule and visibility tracks.
//!
//! A fighter's model holds every expression and variant at once (open, half and closed eyes,
//! mouths, hands, low-poly copies...); in game its animations' visibility tracks pick which ones
//! show. Without an animation, a viewer needs a rule for the fighter at rest. [`default_visible`]
//! uses SSBH Editor's "hide expressions" convention: a mesh object whose lower-cased name
//! contains one of [`EXPRESSION_WORDS`] is hidden, unless it contains one of [`SHOWN_AT_REST`]
//! (the open-eyed face `Openblink`, the neutral face `FaceN`, and `Belly_low`, which SSBH Editor
//! also keeps despite its `_low`). It is a naming heuristic: a stage model or a mod with unusual
//! names can be hidden wrongly, so any visibility track overrides it, and so should the viewer's
//! per-mesh toggles (not built yet).
//!
//! Visibility tracks name mesh objects by the part of their name before `_VIS_` (a track
//! `EyeL` drives `EyeL_VIS_O_OBJShape`; every mesh object of that name, whatever its subindex).
//! A name without `_VIS_` is matched whole. The comparison ignores ASCII case (hand-edited
//! animations and models do not always agree on it). ssbh_wgpu matches by plain prefix (`Eye`
//! would also drive `EyeL_…`); matching the whole key avoids that.
use super::animation::Animation;

/// Name fragments of meshes the game shows only during some animations (lower case).
pub const EXPRESSION_WORDS: &[&str] = &[
    // Faces and eyes.
    "blink",
    "_bink",
    "half",
    "harf",
    "laugh",
    "talk",
    "voice",
    "breath",
    "swell",
    // Faces of particular actions.
    "attack",
    "ouch",
    "capture",
    "catch",
    "cliff",
    "damage",
    "camerahit",
    "down",
    "bound",
    "escape",
    "fall",
    "fura",
    "heavy",
    "hot",
    "ottotto",
    "sorori",
    "steppose",
    "appeal",
    "final",
    "result",
    "flip",
    // Variants: texture patterns, low-poly copies, ink overlays.
    "pattern",
    "_low",
    "inkmesh",
];

/// Name fragments that keep a mesh shown at rest even when it matches [`EXPRESSION_WORDS`].
pub const SHOWN_AT_REST: &[&str] = &["openblink", "facen", "belly_low"];

/// Whether a mesh object is shown when no animation says otherwise.
pub fn default_visible(mesh_object_name: &str) -> bool {
    let name = mesh_object_name.to_ascii_lowercase();
    if SHOWN_AT_REST.iter().any(|w| name.contains(w)) {
        return true;
    }
    !EXPRESSION_WORDS.iter().any(|w| name.contains(w))
}

/// The part of a mesh object's name a visibility track names: everything before `_VIS_`
/// (any case; with the trailing underscore so `Helmet_Visor_VIS_O_OBJShape` keeps its
/// `_Visor`), or the whole name.
pub fn visibility_key(mesh_object_name: &str) -> &str {
    let lower = mesh_object_name.to_ascii_lowercase();
    match lower.find("_vis_") {
        // ASCII lower-casing keeps byte offsets, so the index is valid in the original.
        Some(i) => mesh_object_name.get(..i).unwrap_or(mesh_object_name),
        None => mesh_object_name,
    }
}

impl Animation {
    /// The visibility the animation gives a mesh object at `frame` (clamped), or `None` when
    /// no track names it. With several matching tracks the last one in the file wins.
    pub fn visibility_at(&self, mesh_object_name: &str, frame: f32) -> Option<bool> {
        let f = self.clamp(frame).frame;
        self.visibility_track(mesh_object_name)
            .and_then(|t| self.visibility.get(t))
            .map(|t| t.sample(f))
    }

    /// The index in [`Animation::visibility`] of the track that drives a mesh object (the last
    /// matching one), for callers that match once and sample every frame.
    pub fn visibility_track(&self, mesh_object_name: &str) -> Option<usize> {
        let key = visibility_key(mesh_object_name);
        self.visibility
            .iter()
            .rposition(|t| t.name().eq_ignore_ascii_case(key))
    }
}

/// Whether a mesh object is drawn at `frame`: its visibility track if the animation has one,
/// the rest-pose rule otherwise.
pub fn visible_at(mesh_object_name: &str, anim: Option<&Animation>, frame: f32) -> bool {
    anim.and_then(|a| a.visibility_at(mesh_object_name, frame))
        .unwrap_or_else(|| default_visible(mesh_object_name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rest_rule_hides_expressions_and_keeps_the_neutral_face() {
        for shown in [
            "Body_VIS_O_OBJShape",
            "HeadOpenblink_VIS_O_OBJShape",
            "Mario_FaceN_VIS_O_OBJShape",
            "Belly_low_VIS_O_OBJShape",
            "EyeL_VIS_O_OBJShape",
        ] {
            assert!(default_visible(shown), "{shown} should show at rest");
        }
        for hidden in [
            "HeadBlink_VIS_O_OBJShape",
            "EyeLHalfblink_VIS_O_OBJShape",
            "Mouth_Talk_VIS_O_OBJShape",
            "FaceOuch_VIS_O_OBJShape",
            "Body_low_VIS_O_OBJShape",
            "HandAppeal_VIS_O_OBJShape",
        ] {
            assert!(!default_visible(hidden), "{hidden} should hide at rest");
        }
    }

    #[test]
    fn key_is_the_name_before_vis() {
        assert_eq!(visibility_key("EyeL_VIS_O_OBJShape"), "EyeL");
        assert_eq!(visibility_key("eyel_vis_o_objshape"), "eyel");
        assert_eq!(visibility_key("Body"), "Body");
        assert_eq!(
            visibility_key("Helmet_Visor_VIS_O_OBJShape"),
            "Helmet_Visor"
        );
    }
}
