//! Undo / redo of material edits. A step holds the whole material before and after (a
//! material is a few kilobytes), so undo can hand the renderer exactly the change to apply; a
//! change of the list itself (add, duplicate, delete, move) holds the whole list before and
//! after ([`Layout`]).
//! A drag is one step: consecutive records with the same key coalesce until [`History::seal`].
use super::document::Layout;
use crate::scene::Material;

/// What one step changed.
// Nearly every step is a material edit; the rare list change is the boxed one.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Edit {
    /// One material's content.
    Material {
        material: usize,
        before: Material,
        after: Material,
    },
    /// The material list (and which material each mesh uses).
    Layout {
        before: Box<Layout>,
        after: Box<Layout>,
    },
}

#[derive(Debug, Clone)]
pub struct Step {
    pub doc: usize,
    pub edit: Edit,
    key: String,
    open: bool,
}

#[derive(Debug, Default)]
pub struct History {
    undo: Vec<Step>,
    redo: Vec<Step>,
}

/// What undo or redo asks the caller to apply to document `doc`.
#[allow(clippy::large_enum_variant)]
pub enum Change {
    /// Material `material` goes `from` → `to`.
    Material {
        doc: usize,
        material: usize,
        from: Material,
        to: Material,
    },
    /// The material list becomes `to`.
    Layout { doc: usize, to: Box<Layout> },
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
            if let Edit::Material {
                material: m,
                after: a,
                ..
            } = &mut last.edit
            {
                if last.open && last.key == key && last.doc == doc && *m == material {
                    *a = after;
                    return;
                }
            }
            last.open = false;
        }
        self.undo.push(Step {
            doc,
            edit: Edit::Material {
                material,
                before,
                after,
            },
            key: key.to_string(),
            open: true,
        });
    }

    /// Records a change of document `doc`'s material list: always a step of its own.
    pub fn record_layout(&mut self, doc: usize, before: Layout, after: Layout) {
        self.redo.clear();
        self.seal();
        self.undo.push(Step {
            doc,
            edit: Edit::Layout {
                before: Box::new(before),
                after: Box::new(after),
            },
            key: String::new(),
            open: false,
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
        let change = change(&step, true);
        self.redo.push(step);
        Some(change)
    }

    pub fn redo(&mut self) -> Option<Change> {
        let step = self.redo.pop()?;
        let change = change(&step, false);
        self.undo.push(step);
        Some(change)
    }

    /// Forgets the steps of one document (it was reloaded from disk).
    pub fn forget_doc(&mut self, doc: usize) {
        self.undo.retain(|s| s.doc != doc);
        self.redo.retain(|s| s.doc != doc);
    }
}

/// The change that takes `step` back (`undo`) or does it again.
fn change(step: &Step, undo: bool) -> Change {
    match &step.edit {
        Edit::Material {
            material,
            before,
            after,
        } => {
            let (from, to) = if undo {
                (after, before)
            } else {
                (before, after)
            };
            Change::Material {
                doc: step.doc,
                material: *material,
                from: from.clone(),
                to: to.clone(),
            }
        }
        Edit::Layout { before, after } => Change::Layout {
            doc: step.doc,
            to: if undo { before.clone() } else { after.clone() },
        },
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
        let xs = |c: Change| match c {
            Change::Material { from, to, .. } => (from.vector(13).x, to.vector(13).x),
            Change::Layout { .. } => panic!("a material step"),
        };
        assert_eq!(xs(h.undo().unwrap()), (6.0, 5.0));
        assert_eq!(xs(h.undo().unwrap()), (5.0, 0.0));
        assert!(h.undo().is_none());
        assert_eq!(xs(h.redo().unwrap()).1, 5.0);
        h.record(0, 0, mat(5.0), mat(9.0), "cf1");
        assert!(!h.can_redo(), "a new edit drops the redo steps");
    }
}
