//! The built-in demo scene, made in code: a 4×4 grid of spheres sweeping metalness (columns)
//! × roughness (rows), a column with a skin, an emissive and an anisotropic (hair) sphere, and
//! an alpha-blended plane in front.
use super::program_params::fill_program_params;
use crate::scene::material::{blend_presets, CullMode, RasterizerStateData};
use crate::scene::params::{cb, cf, cv, TextureSlot};
use crate::scene::{Material, Mesh, RenderPass, Scene, ShaderLabel, TextureData, UvSet};
use crate::shader_db::known;
use glam::{Mat4, Vec2, Vec3, Vec4};

pub const METALNESS: [f32; 4] = [0.0, 0.33, 0.67, 1.0];
pub const ROUGHNESS: [f32; 4] = [0.1, 0.35, 0.6, 0.9];
pub const SPACING: f32 = 2.2;
pub const RADIUS: f32 = 0.9;

/// A UV sphere with normals, map1 and generated tangents.
pub fn sphere(name: &str, center: Vec3, radius: f32, segments: u32, rings: u32) -> Mesh {
    let mut mesh = Mesh::new(name);
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    for r in 0..=rings {
        let v = r as f32 / rings as f32;
        let theta = v * std::f32::consts::PI;
        for s in 0..=segments {
            let u = s as f32 / segments as f32;
            let phi = u * std::f32::consts::TAU;
            let n = Vec3::new(
                theta.sin() * phi.sin(),
                theta.cos(),
                theta.sin() * phi.cos(),
            );
            mesh.positions.push(n * radius);
            normals.push(n);
            uvs.push(Vec2::new(u, v));
        }
    }
    let row = segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let (a, b) = (r * row + s, (r + 1) * row + s);
            mesh.indices
                .extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    mesh.normals = Some(normals);
    mesh.uvs[UvSet::Map1 as usize] = Some(uvs);
    mesh.transform = Mat4::from_translation(center);
    mesh.generate_tangents();
    mesh
}

/// A quad in the XY plane facing +Z.
pub fn quad(name: &str, center: Vec3, half: Vec2) -> Mesh {
    let mut mesh = Mesh::new(name);
    mesh.positions = vec![
        Vec3::new(-half.x, -half.y, 0.0),
        Vec3::new(half.x, -half.y, 0.0),
        Vec3::new(half.x, half.y, 0.0),
        Vec3::new(-half.x, half.y, 0.0),
    ];
    mesh.normals = Some(vec![Vec3::Z; 4]);
    mesh.uvs[UvSet::Map1 as usize] = Some(vec![
        Vec2::new(0.0, 1.0),
        Vec2::new(1.0, 1.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 0.0),
    ]);
    mesh.indices = vec![0, 1, 2, 0, 2, 3];
    mesh.transform = Mat4::from_translation(center);
    mesh.generate_tangents();
    mesh
}

fn byte(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// A PRM texture name for constant values, adding the 1×1 texture to the scene.
pub fn prm_texture(scene: &mut Scene, metal: f32, rough: f32, ao: f32, spec: f32) -> String {
    let name = format!(
        "demo_prm_{}_{}_{}_{}",
        byte(metal),
        byte(rough),
        byte(ao),
        byte(spec)
    );
    scene.add_texture(
        &name,
        TextureData::solid([byte(metal), byte(rough), byte(ao), byte(spec)], false),
    );
    name
}

/// A solid sRGB colour texture (values as 8-bit sRGB, as a Col map stores them).
pub fn col_texture(scene: &mut Scene, rgba: [u8; 4]) -> String {
    let name = format!("demo_col_{}_{}_{}_{}", rgba[0], rgba[1], rgba[2], rgba[3]);
    scene.add_texture(&name, TextureData::solid(rgba, true));
    name
}

/// A material for `program` with Col and PRM set, every other parameter the program reads at
/// its no-effect default.
pub fn pbr_material(
    scene: &mut Scene,
    label: &str,
    program: &str,
    pass: RenderPass,
    col: [u8; 4],
    prm: [f32; 4],
) -> Material {
    let col = col_texture(scene, col);
    let prm = prm_texture(scene, prm[0], prm[1], prm[2], prm[3]);
    let mut m = Material::new(label, ShaderLabel::new(program, pass))
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Prm, &prm)
        .with_boolean(cb::PRM_SPECULAR, true);
    fill_program_params(&mut m);
    m
}

/// Grid position of the sphere with metalness column `col` and roughness row `row`.
pub fn grid_center(col: usize, row: usize) -> Vec3 {
    Vec3::new(
        (col as f32 - 1.5) * SPACING,
        (1.5 - row as f32) * SPACING,
        0.0,
    )
}

pub fn demo_scene() -> Scene {
    let mut scene = Scene {
        name: "demo".into(),
        ..Default::default()
    };
    let albedo = [180, 120, 80, 255];
    for (row, &rough) in ROUGHNESS.iter().enumerate() {
        for (col, &metal) in METALNESS.iter().enumerate() {
            let label = format!("pbr_m{col}_r{row}");
            let m = pbr_material(
                &mut scene,
                &label,
                known::PBR,
                RenderPass::Opaque,
                albedo,
                [metal, rough, 1.0, 0.16],
            );
            scene.materials.push(m);
            let mut s = sphere(&label, grid_center(col, row), RADIUS, 32, 16);
            s.material = Some(label);
            scene.meshes.push(s);
        }
    }
    add_special_spheres(&mut scene);
    add_alpha_plane(&mut scene);
    scene
}

/// The skin, emissive and hair spheres right of the grid.
fn add_special_spheres(scene: &mut Scene) {
    let x = 2.5 * SPACING + 0.4;
    let mut skin = pbr_material(
        scene,
        "skin",
        known::SKIN,
        RenderPass::Opaque,
        [180, 130, 110, 255],
        [1.0, 0.6, 1.0, 0.16],
    );
    skin.vectors[cv::SKIN_PARAMS] = Some(Vec4::new(1.0, 3.0, 0.0, 0.0));
    skin.vectors[cv::SKIN_COLOR] = Some(Vec4::new(0.6, 0.12, 0.06, 1.0));
    scene.materials.push(skin);

    let mut emissive = pbr_material(
        scene,
        "emissive",
        known::EMISSIVE,
        RenderPass::Opaque,
        [40, 40, 40, 255],
        [0.0, 0.5, 1.0, 0.16],
    );
    let emi = col_texture(scene, [255, 190, 60, 255]);
    emissive.textures[TextureSlot::Emi.index()] = Some(emi);
    emissive.vectors[cv::EMISSION_COLOR] = Some(Vec4::new(3.0, 3.0, 3.0, 1.0));
    scene.materials.push(emissive);

    let mut hair = pbr_material(
        scene,
        "hair",
        known::HAIR,
        RenderPass::Opaque,
        [90, 55, 30, 255],
        [0.0, 0.35, 1.0, 0.5],
    );
    hair.floats[cf::ANISOTROPY] = Some(0.8);
    scene.materials.push(hair);

    for (i, label) in ["skin", "emissive", "hair"].into_iter().enumerate() {
        let mut s = sphere(
            label,
            Vec3::new(x, (1.0 - i as f32) * SPACING, 0.0),
            RADIUS,
            32,
            16,
        );
        s.material = Some(label.into());
        scene.meshes.push(s);
    }
}

/// The straight-alpha plane in front of the grid.
fn add_alpha_plane(scene: &mut Scene) {
    let mut glass = pbr_material(
        scene,
        "alpha_plane",
        known::PBR_EMISSIVE_UV,
        RenderPass::Sort,
        [60, 120, 200, 110],
        [0.0, 0.2, 1.0, 0.5],
    );
    glass.blend_state = Some(blend_presets::straight_alpha());
    glass.rasterizer_state = Some(RasterizerStateData {
        cull_mode: CullMode::Disabled,
        ..Default::default()
    });
    glass.vectors[cv::EMISSION_COLOR] = Some(Vec4::ZERO);
    scene.materials.push(glass);
    let mut plane = quad(
        "alpha_plane",
        Vec3::new(-1.6 * SPACING / 2.0 - 0.6, -SPACING, 1.5),
        Vec2::new(2.0, 1.6),
    );
    plane.material = Some("alpha_plane".into());
    // Glass: the game's transparent models turn numshexb cast_shadow off (docs/design.md,
    // Variance shadow map), so the pane does not shade the spheres behind it.
    plane.cast_shadow = false;
    scene.meshes.push(plane);
}
