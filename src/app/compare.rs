//! A/B compare: the viewport shows a document's materials as last saved (B) instead of as
//! edited (A), without touching the edits. Only the GPU side changes, through the same cheap
//! updates an edit makes (a parameter difference is a few queue writes); the scene keeps the
//! edited materials, so saving, undo and the panel see A. Any edit returns to A first.
use super::document::Document;
use super::state::Viewer;
use crate::render::Renderer;
use crate::scene::Material;

/// The saved state of material `i` of `d`, when it has one that differs from the edited one.
fn saved_differing(d: &Document, i: usize) -> Option<&Material> {
    d.saved_of(i).filter(|_| d.material_modified(i))
}

impl Viewer {
    /// Shows document `doc` as saved (`on`) or as edited. Cheap (only a `Queue`) for parameter
    /// differences; a texture or state difference costs what that edit costs. A material added
    /// since the save has no saved state and shows as edited.
    pub fn set_compare(&mut self, renderer: &mut Renderer, doc: usize, on: bool) {
        let Some(d) = self.docs.get_mut(doc) else {
            return;
        };
        match (on, d.comparing.take()) {
            (true, None) => {
                let shown: Vec<Option<Material>> = (0..d.scene.materials.len())
                    .map(|i| saved_differing(d, i).cloned())
                    .collect();
                for (i, s) in shown.iter().enumerate() {
                    if let Some(s) = s {
                        let edited = d.scene.materials[i].clone();
                        renderer.apply_material_edit(&mut d.gpu, i, &edited, s);
                    }
                }
                d.comparing = Some(shown);
            }
            (false, Some(shown)) => {
                // Back from what is shown (even if a save changed the saved state since).
                for (i, s) in shown.iter().enumerate() {
                    if let (Some(s), Some(edited)) = (s, d.scene.materials.get(i).cloned()) {
                        renderer.apply_material_edit(&mut d.gpu, i, s, &edited);
                    }
                }
            }
            (_, same) => {
                d.comparing = same;
                return;
            }
        }
        if let Some(p) = &mut d.playback {
            p.invalidate();
        }
        self.redraw = true;
    }

    /// Ends the compare of every document saved since it started (A and B are the same
    /// again). Cheap when nothing compares; called once a frame.
    pub(super) fn end_stale_compares(&mut self, renderer: &mut Renderer) {
        for doc in 0..self.docs.len() {
            if self.docs[doc].comparing.is_some() && !self.docs[doc].is_modified() {
                self.set_compare(renderer, doc, false);
            }
        }
    }

    /// Back to the edited materials before anything changes them.
    pub(super) fn end_compare(&mut self, renderer: &mut Renderer, doc: usize) {
        self.set_compare(renderer, doc, false);
    }
}

/// The toggle: a button that reads "Compare: edited (A)" or "Compare: saved (B)".
pub fn toggle(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    let doc = v.active;
    let Some(d) = v.docs.get(doc) else {
        return;
    };
    let on = d.comparing.is_some();
    let text = if on {
        "Compare: saved (B)"
    } else {
        "Compare: edited (A)"
    };
    let r = ui
        .add_enabled(on || d.is_modified(), egui::Button::selectable(on, text))
        .on_hover_text(
            "Show the materials as last saved (B) or as edited (A), to see what the edits do. \
             Any edit returns to A.",
        )
        .on_disabled_hover_text("Nothing is edited since the last save.");
    if r.clicked() {
        v.set_compare(renderer, doc, !on);
    }
}
