//! Meshes with the game's named vertex attributes.
use super::SceneError;
use crate::anim::Binding;
use glam::{Mat4, Vec2, Vec3, Vec4};

/// Texture coordinate attributes, by their names in the game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UvSet {
    Map1 = 0,
    UvSet = 1,
    UvSet1 = 2,
    UvSet2 = 3,
    Bake1 = 4,
}

impl UvSet {
    pub const ALL: [UvSet; 5] = [
        UvSet::Map1,
        UvSet::UvSet,
        UvSet::UvSet1,
        UvSet::UvSet2,
        UvSet::Bake1,
    ];
    pub fn name(self) -> &'static str {
        match self {
            UvSet::Map1 => "map1",
            UvSet::UvSet => "uvSet",
            UvSet::UvSet1 => "uvSet1",
            UvSet::UvSet2 => "uvSet2",
            UvSet::Bake1 => "bake1",
        }
    }
}

/// colorSet1..colorSet7.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ColorSet(pub u8);

impl ColorSet {
    /// The 0-based index into [`Mesh::color_sets`] (colorSet1 is 0).
    pub fn index(self) -> usize {
        (self.0 as usize).saturating_sub(1)
    }
    pub fn name(self) -> String {
        format!("colorSet{}", self.0)
    }
}

#[derive(Debug, Clone)]
pub struct Mesh {
    pub name: String,
    /// Label of the material (numdlb assignment); `None` = not drawn, as in the game.
    pub material: Option<String>,
    /// Object to world.
    pub transform: Mat4,
    pub positions: Vec<Vec3>,
    pub normals: Option<Vec<Vec3>>,
    /// xyz tangent, w bitangent sign.
    pub tangents: Option<Vec<Vec4>>,
    /// Indexed by [`UvSet`].
    pub uvs: [Option<Vec<Vec2>>; 5],
    /// colorSet1..7, raw values in 0..1 (before the per-set scale).
    pub color_sets: [Option<Vec<Vec4>>; 7],
    pub indices: Vec<u32>,
    /// Drawn into the shadow map (numshexb `cast_shadow`; true without a numshexb), whatever
    /// its render pass: the game decides casting per mesh, not per pass.
    pub cast_shadow: bool,
    /// How the mesh follows the scene's skeleton ([`super::Scene::skeleton`]): skinned by its
    /// bone influences, rigid under a parent bone (its vertices are in the bone's space and
    /// `transform` is the bone's rest world matrix), or unbound. glTF and the demo: unbound.
    pub binding: Binding,
    /// `model.adjb` adjacency of a `RENORMAL_` mesh (9 pairs of vertex indices a vertex, −1 =
    /// none): its normals are recomputed from the skinned positions every frame.
    pub adjacency: Option<Vec<i16>>,
    /// Shown when no animation says otherwise ([`crate::anim::default_visible`] for model
    /// folders: expression and variant meshes start hidden); a visibility track overrides it.
    pub visible: bool,
    /// Which of the scene's lights it is lit by ([`super::LightSet`]): fighter (LightChr) or
    /// a stage light. Model folders under a `stage` folder default to LightStg0.
    pub light_set: super::LightSet,
}

impl Mesh {
    /// Whether the mesh has the game's vertex attribute `name` (`map1`, `colorSet5`,
    /// `Normal0`…); `None` for one this viewer does not keep (`colorSet2_1`…) or that the game
    /// makes at run time (`ink_color_set`), which cannot be checked.
    pub fn has_attribute(&self, name: &str) -> Option<bool> {
        if let Some(set) = UvSet::ALL.into_iter().find(|s| s.name() == name) {
            return Some(self.uvs[set as usize].is_some());
        }
        match name {
            "Position0" => return Some(!self.positions.is_empty()),
            "Normal0" => return Some(self.normals.is_some()),
            "Tangent0" => return Some(self.tangents.is_some()),
            _ => {}
        }
        let n: usize = name.strip_prefix("colorSet")?.parse().ok()?;
        (1..=7)
            .contains(&n)
            .then(|| self.color_sets[n - 1].is_some())
    }

    pub fn new(name: &str) -> Self {
        Mesh {
            name: name.to_string(),
            material: None,
            transform: Mat4::IDENTITY,
            positions: Vec::new(),
            normals: None,
            tangents: None,
            uvs: Default::default(),
            color_sets: Default::default(),
            indices: Vec::new(),
            cast_shadow: true,
            binding: Binding::Unbound,
            adjacency: None,
            visible: true,
            light_set: Default::default(),
        }
    }

    pub fn uv(&self, set: UvSet) -> Option<&[Vec2]> {
        self.uvs[set as usize].as_deref()
    }

    pub fn world_bounds(&self) -> Option<(Vec3, Vec3)> {
        let mut it = self
            .positions
            .iter()
            .map(|p| self.transform.transform_point3(*p));
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
    }

    /// Checks that every attribute and index fits the vertex count. Loaders call this so the GPU
    /// never sees out-of-range data.
    pub fn check(&self) -> Result<(), SceneError> {
        let n = self.positions.len();
        let check = |name: &str, len: Option<usize>| match len {
            Some(l) if l != n => Err(SceneError::AttributeLength {
                mesh: self.name.clone(),
                attribute: name.to_string(),
                len: l,
                vertices: n,
            }),
            _ => Ok(()),
        };
        check("Normal0", self.normals.as_ref().map(|v| v.len()))?;
        check("Tangent0", self.tangents.as_ref().map(|v| v.len()))?;
        for set in UvSet::ALL {
            check(set.name(), self.uv(set).map(|v| v.len()))?;
        }
        for (i, c) in self.color_sets.iter().enumerate() {
            check(&format!("colorSet{}", i + 1), c.as_ref().map(|v| v.len()))?;
        }
        if !self.indices.len().is_multiple_of(3) {
            return Err(SceneError::IndexCount {
                mesh: self.name.clone(),
                count: self.indices.len(),
            });
        }
        if let Some(&bad) = self.indices.iter().find(|&&i| i as usize >= n) {
            return Err(SceneError::IndexOutOfRange {
                mesh: self.name.clone(),
                index: bad,
                vertices: n,
            });
        }
        Ok(())
    }

    /// Fills `tangents` from positions, normals and map1 when missing (per-triangle UV
    /// derivatives accumulated per vertex, then Gram-Schmidt against the normal). The sign is in
    /// the game's convention: the shader's bitangent −(N × T)·w points toward decreasing v, the
    /// top of the texture, where OpenGL (Y+) normal maps put +Y.
    pub fn generate_tangents(&mut self) {
        if self.tangents.is_some() {
            return;
        }
        let n = self.positions.len();
        let normals = self.normals.clone().unwrap_or_else(|| vec![Vec3::Z; n]);
        let uvs = self.uv(UvSet::Map1).map(|u| u.to_vec());
        let mut tan = vec![Vec3::ZERO; n];
        let mut bit = vec![Vec3::ZERO; n];
        if let Some(uvs) = &uvs {
            for tri in self.indices.chunks_exact(3) {
                let [a, b, c] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
                let (p0, p1, p2) = (self.positions[a], self.positions[b], self.positions[c]);
                let (t0, t1, t2) = (uvs[a], uvs[b], uvs[c]);
                let (e1, e2) = (p1 - p0, p2 - p0);
                let (d1, d2) = (t1 - t0, t2 - t0);
                let det = d1.x * d2.y - d2.x * d1.y;
                if det.abs() < 1e-12 {
                    continue;
                }
                let r = 1.0 / det;
                let t = (e1 * d2.y - e2 * d1.y) * r;
                let bt = (e2 * d1.x - e1 * d2.x) * r;
                for i in [a, b, c] {
                    tan[i] += t;
                    bit[i] += bt;
                }
            }
        }
        let tangents = (0..n)
            .map(|i| {
                let nrm = normals[i].normalize_or_zero();
                let mut t = tan[i] - nrm * nrm.dot(tan[i]);
                if t.length_squared() < 1e-12 {
                    // No usable UVs: any vector perpendicular to the normal.
                    t = nrm.any_orthonormal_vector();
                }
                let t = t.normalize_or_zero();
                let w = if nrm.cross(t).dot(bit[i]) < 0.0 {
                    -1.0
                } else {
                    1.0
                };
                t.extend(w)
            })
            .collect();
        self.tangents = Some(tangents);
    }
}
