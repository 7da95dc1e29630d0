//! The meshes each model pass draws, keyed by the pass (guide, Render Order), with `_sort`
//! ordered back to front. Cheap: built on the CPU once per frame and view.
use super::GpuScene;
use crate::scene::{Camera, RenderPass};

/// Mesh indices per pass.
#[derive(Debug, Default, Clone)]
pub struct DrawLists {
    opaque: Vec<usize>,
    far: Vec<usize>,
    sort: Vec<usize>,
    near: Vec<usize>,
}

impl DrawLists {
    /// Every visible mesh with a material, in its material's pass; `_sort` back to front by mesh
    /// centre depth along the view direction.
    pub fn new(scene: &GpuScene, camera: &Camera) -> Self {
        let mut lists = DrawLists::default();
        for (i, mesh) in scene.meshes.iter().enumerate().filter(|(_, m)| m.visible) {
            if let Some((_, pass)) = mesh.material.and_then(|m| scene.material_state.get(m)) {
                lists.list_mut(*pass).push(i);
            }
        }
        let eye = camera.eye();
        let forward = (camera.target - eye).normalize_or_zero();
        let depth = |i: usize| (scene.meshes[i].center - eye).dot(forward);
        lists.sort.sort_by(|&a, &b| depth(b).total_cmp(&depth(a)));
        lists
    }

    /// The meshes `pass` draws, in order.
    pub fn list(&self, pass: RenderPass) -> &[usize] {
        match pass {
            RenderPass::Opaque => &self.opaque,
            RenderPass::Far => &self.far,
            RenderPass::Sort => &self.sort,
            RenderPass::Near => &self.near,
        }
    }

    fn list_mut(&mut self, pass: RenderPass) -> &mut Vec<usize> {
        match pass {
            RenderPass::Opaque => &mut self.opaque,
            RenderPass::Far => &mut self.far,
            RenderPass::Sort => &mut self.sort,
            RenderPass::Near => &mut self.near,
        }
    }
}
