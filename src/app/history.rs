//! Undo / redo of material edits. A step holds the whole material before and after (a
//! material is a few kilobytes), so undo can hand the renderer exactly the change to apply.
//! A drag is one step: consecutive records with the same key coalesce until [`History::seal`].
use crate::scene::Material;

#[derive(Debug, Clone)]
pub struct Step {
    /// Document and material index.
    pub doc: usize,
    pub material: usize,
    pub before: Material,
    pub after: Material,
    key: String,
    open: bool,
}

#[derive(Debug, Default)]
pub struct History {
    undo: Vec<Step>,
    redo: Vec<Step>,
}

/// What undo or redo asks the caller to apply: material `material` of `doc` goes `from` → `to`.
pub struct Change {
    pub doc: usize,
    pub material: usize,
    pub from: Material,
    pub to: Material,
}

impl History {
    /// Records an edit. `key` names the widget; while the step is open (not sealed) another
    /// record with the same key and material extends it instead of adding a step.
    pub fn record(
        &mut self,
        doc: usize,
        material: usize,
        before: Material,
        after: Material,
        key: &str,
    ) {
        self.redo.clear();
        if let Some(last) = self.undo.last_mut() {
            if last.open && last.key == key && last.doc == doc && last.material == material {
                last.after = after;
                return;
            }
            last.open = false;
        }
        self.undo.push(Step {
            doc,
            material,
            before,
            after,
            key: key.to_string(),
            open: true,
        });
    }

    /// Ends the open step (called when the pointer is released).
    pub fn seal(&mut self) {
        if let Some(last) = self.undo.last_mut() {
            last.open = false;
        }
    }

    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    pub fn undo_len(&self) -> usize {
        self.undo.len()
    }

    pub fn undo(&mut self) -> Option<Change> {
        let mut step = self.undo.pop()?;
        step.open = false;
        let change = Change {
            doc: step.doc,
            material: step.material,
            from: step.after.clone(),
            to: step.before.clone(),
        };
        self.redo.push(step);
        Some(change)
    }

    pub fn redo(&mut self) -> Option<Change> {
        let step = self.redo.pop()?;
        let change = Change {
            doc: step.doc,
            material: step.material,
            from: step.before.clone(),
            to: step.after.clone(),
        };
        self.undo.push(step);
        Some(change)
    }

    /// Forgets the steps of one document (it was reloaded from disk).
    pub fn forget_doc(&mut self, doc: usize) {
        self.undo.retain(|s| s.doc != doc);
        self.redo.retain(|s| s.doc != doc);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{RenderPass, ShaderLabel};
    use glam::Vec4;

    fn mat(x: f32) -> Material {
        Material::new(
            "m",
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_vector(13, Vec4::splat(x))
    }

    #[test]
    fn a_drag_is_one_step_and_undo_redo_restore_it() {
        let mut h = History::default();
        for i in 1..=5 {
            h.record(0, 0, mat(i as f32 - 1.0), mat(i as f32), "cv13");
        }
        h.seal();
        h.record(0, 0, mat(5.0), mat(6.0), "cv13");
        assert_eq!(h.undo_len(), 2);
        let c = h.undo().unwrap();
        assert_eq!((c.from.vector(13).x, c.to.vector(13).x), (6.0, 5.0));
        let c = h.undo().unwrap();
        assert_eq!((c.from.vector(13).x, c.to.vector(13).x), (5.0, 0.0));
        assert!(h.undo().is_none());
        let c = h.redo().unwrap();
        assert_eq!(c.to.vector(13).x, 5.0);
        h.record(0, 0, mat(5.0), mat(9.0), "cf1");
        assert!(!h.can_redo(), "a new edit drops the redo steps");
    }
}
