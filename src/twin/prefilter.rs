//! CPU twin of shaders/prefilter.wgsl: cube addressing, seamless trilinear cube sampling, the
//! inverse of RoughnessToLod and the GGX importance-sampled prefilter of one direction.
use glam::{Vec2, Vec3, Vec4};
use std::f32::consts::PI;

/// The roughness whose RoughnessToLod (guide, Specular Cube) is `lod`, clamped to [0.01, 1]:
/// lod = 4 − 0.4545·log2(2/r² − 2) ⇔ r² = 2 / (2 + 2^((4 − lod)/0.4545)).
pub fn lod_to_roughness(lod: f32) -> f32 {
    let x = ((4.0 - lod) / 0.4545).exp2();
    (2.0 / (2.0 + x)).sqrt().clamp(0.01, 1.0)
}

/// shaders/prefilter.wgsl `cube_direction`: faces +X −X +Y −Y +Z −Z, uv top-left origin.
pub fn cube_direction(face: u32, uv: Vec2) -> Vec3 {
    let a = uv * 2.0 - Vec2::ONE;
    match face {
        0 => Vec3::new(1.0, -a.y, -a.x),
        1 => Vec3::new(-1.0, -a.y, a.x),
        2 => Vec3::new(a.x, 1.0, a.y),
        3 => Vec3::new(a.x, -1.0, -a.y),
        4 => Vec3::new(a.x, -a.y, 1.0),
        _ => Vec3::new(-a.x, -a.y, -1.0),
    }
    .normalize()
}

/// The face and uv (0..1) a direction addresses (the inverse of [`cube_direction`]).
pub fn direction_to_face(d: Vec3) -> (u32, Vec2) {
    let a = d.abs();
    let (face, ma, sc, tc) = if a.x >= a.y && a.x >= a.z {
        if d.x > 0.0 {
            (0, a.x, -d.z, -d.y)
        } else {
            (1, a.x, d.z, -d.y)
        }
    } else if a.y >= a.z {
        if d.y > 0.0 {
            (2, a.y, d.x, d.z)
        } else {
            (3, a.y, d.x, -d.z)
        }
    } else if d.z > 0.0 {
        (4, a.z, d.x, -d.y)
    } else {
        (5, a.z, -d.x, -d.y)
    };
    let ma = ma.max(1e-20);
    (face, Vec2::new(sc / ma + 1.0, tc / ma + 1.0) * 0.5)
}

fn f16_round(v: Vec4) -> Vec4 {
    let h = |c: f32| half::f16::from_f32(c).to_f32();
    Vec4::new(h(v.x), h(v.y), h(v.z), h(v.w))
}

/// A cube with its full mip chain, as the GPU source cube holds it (Rgba16Float, each level a
/// 2×2 box average of the one above: shaders/prefilter.wgsl `downsample`).
#[derive(Debug, Clone)]
pub struct CpuCube {
    pub size: u32,
    /// `mips[m][face][y * size_m + x]`.
    pub mips: Vec<Vec<Vec<Vec4>>>,
}

impl CpuCube {
    /// `faces`: 6 row-major faces of `size`² linear RGBA values.
    pub fn new(size: u32, faces: &[Vec<Vec4>]) -> Self {
        let level0: Vec<Vec<Vec4>> = faces
            .iter()
            .map(|f| f.iter().map(|v| f16_round(*v)).collect())
            .collect();
        let mut mips = vec![level0];
        let count = 32 - size.leading_zeros();
        for m in 1..count {
            let s = (size >> m).max(1) as usize;
            let ps = (size >> (m - 1)).max(1) as usize;
            let prev = &mips[m as usize - 1];
            let level = prev
                .iter()
                .map(|face| {
                    (0..s * s)
                        .map(|i| {
                            let (x, y) = (i % s * 2, i / s * 2);
                            let t = |dx: usize, dy: usize| face[(y + dy) * ps + x + dx];
                            let avg = (t(0, 0) + t(1, 0) + t(0, 1) + t(1, 1)) * 0.25;
                            f16_round(avg.truncate().extend(1.0))
                        })
                        .collect()
                })
                .collect();
            mips.push(level);
        }
        CpuCube { size, mips }
    }

    pub fn mip_count(&self) -> u32 {
        self.mips.len() as u32
    }

    /// One texel of a level; texel coordinates one step outside the face read across the edge
    /// into the neighbouring face (seamless filtering, as Vulkan cube sampling does; a corner
    /// averages its three texels).
    fn fetch(&self, mip: usize, face: u32, x: i32, y: i32) -> Vec3 {
        let n = (self.size >> mip).max(1) as i32;
        let inside = |c: i32| (0..n).contains(&c);
        let texel = |f: u32, x: i32, y: i32| {
            self.mips[mip][f as usize][(y.clamp(0, n - 1) * n + x.clamp(0, n - 1)) as usize]
                .truncate()
        };
        let across = |x: i32, y: i32| {
            let uv = Vec2::new((x as f32 + 0.5) / n as f32, (y as f32 + 0.5) / n as f32);
            let (f, uv) = direction_to_face(cube_direction(face, uv));
            let p = (uv * n as f32).floor();
            texel(f, p.x as i32, p.y as i32)
        };
        match (inside(x), inside(y)) {
            (true, true) => texel(face, x, y),
            (false, false) => {
                let (cx, cy) = (x.clamp(0, n - 1), y.clamp(0, n - 1));
                (texel(face, cx, cy) + across(x, cy) + across(cx, y)) / 3.0
            }
            _ => across(x, y),
        }
    }

    fn bilinear(&self, mip: usize, d: Vec3) -> Vec3 {
        let n = (self.size >> mip).max(1) as f32;
        let (face, uv) = direction_to_face(d);
        let p = uv * n - Vec2::splat(0.5);
        let p0 = p.floor();
        let t = p - p0;
        let (x, y) = (p0.x as i32, p0.y as i32);
        let top = self
            .fetch(mip, face, x, y)
            .lerp(self.fetch(mip, face, x + 1, y), t.x);
        let bottom = self
            .fetch(mip, face, x, y + 1)
            .lerp(self.fetch(mip, face, x + 1, y + 1), t.x);
        top.lerp(bottom, t.y)
    }

    /// Trilinear sample at an explicit lod (`textureSampleLevel` with linear filters).
    pub fn sample(&self, d: Vec3, lod: f32) -> Vec3 {
        let lod = lod.clamp(0.0, (self.mip_count() - 1) as f32);
        let l0 = lod.floor() as usize;
        let l1 = (l0 + 1).min(self.mips.len() - 1);
        self.bilinear(l0, d)
            .lerp(self.bilinear(l1, d), lod - l0 as f32)
    }
}

/// shaders/prefilter.wgsl `radical_inverse`.
pub fn radical_inverse(i: u32) -> f32 {
    i.reverse_bits() as f32 * 2.328_306_4e-10
}

/// shaders/prefilter.wgsl `importance_sample_ggx`.
pub fn importance_sample_ggx(xi: Vec2, alpha: f32, n: Vec3) -> Vec3 {
    let phi = 2.0 * PI * xi.x;
    let a2 = alpha * alpha;
    let cos_theta = ((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y)).sqrt();
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    let up = if n.z.abs() >= 0.999 { Vec3::X } else { Vec3::Z };
    let t = up.cross(n).normalize();
    let b = n.cross(t);
    t * (sin_theta * phi.cos()) + b * (sin_theta * phi.sin()) + n * cos_theta
}

/// shaders/prefilter.wgsl `prefilter_ggx`: the N·L-weighted GGX-filtered environment around
/// `n` (n = v = r), filtered importance sampling from `cube`'s mips.
pub fn prefilter_ggx(cube: &CpuCube, n: Vec3, roughness: f32, sample_count: u32) -> Vec3 {
    let alpha = (roughness * roughness).max(1e-4);
    let a2 = alpha * alpha;
    let texel_solid_angle = 4.0 * PI / (6.0 * (cube.size * cube.size) as f32);
    let mut sum = Vec3::ZERO;
    let mut weight = 0.0;
    for i in 0..sample_count {
        let xi = Vec2::new(i as f32 / sample_count as f32, radical_inverse(i));
        let h = importance_sample_ggx(xi, alpha, n);
        let n_dot_h = n.dot(h).max(0.0);
        let l = 2.0 * n_dot_h * h - n;
        let n_dot_l = n.dot(l);
        if n_dot_l > 0.0 {
            let d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            let pdf = a2 / (PI * d * d) * 0.25;
            let sample_solid_angle = 1.0 / (sample_count as f32 * pdf + 1e-6);
            let lod = (0.5 * (sample_solid_angle / texel_solid_angle).log2() + 1.0)
                .clamp(0.0, (cube.mip_count() - 1) as f32);
            sum += cube.sample(l, lod) * n_dot_l;
            weight += n_dot_l;
        }
    }
    sum / weight.max(1e-6)
}

/// shaders/prefilter.wgsl `prefilter`: texel (x, y) of `face` in output `mip` of a cube whose
/// mip 0 is `base_size`² (64 in the game).
pub fn prefilter_texel(
    cube: &CpuCube,
    base_size: u32,
    mip: u32,
    face: u32,
    x: u32,
    y: u32,
    sample_count: u32,
) -> Vec3 {
    let size = (base_size >> mip).max(1);
    let uv = (Vec2::new(x as f32, y as f32) + Vec2::splat(0.5)) / size as f32;
    let n = cube_direction(face, uv);
    if mip == 0 {
        let lod = (cube.size as f32 / size as f32).log2();
        cube.sample(n, lod)
    } else {
        prefilter_ggx(cube, n, lod_to_roughness(mip as f32), sample_count)
    }
}
