//! Animation on the GPU: the skinning pass against the CPU twin, and frames of the animated
//! sample (load::sample_animated) read back as pixels: the mesh moved by the projected amount,
//! the hidden mesh gone at its frame, the material darker at its frame, fractional frames.
use crate::common::*;
use glam::{Vec3, Vec4};
use smush_viewer::anim::{skin, Animation, SkinVertices};
use smush_viewer::load::model_folder::{read_folder, renormal, to_scene};
use smush_viewer::load::sample_animated::{self as sample, write_animated};
use smush_viewer::render::{BoundAnimation, Renderer};
use smush_viewer::scene::{Camera, RenderSettings, Scene};
use ssbh_data::mesh_data::MeshObjectData;
use std::path::PathBuf;

const SIZE: u32 = 64;
/// `front_ortho(HALF_VIEW)`: one world unit is SIZE / (2 HALF_VIEW) pixels.
const HALF_VIEW: f32 = 1.0;

struct Sample {
    dir: PathBuf,
    scene: Scene,
    objects: Vec<MeshObjectData>,
    anim: Animation,
}

fn sample(name: &str, renormal_body: bool) -> Sample {
    let dir = temp_dir(name);
    let anim_path = write_animated(&dir).unwrap();
    if renormal_body {
        let mut f = sample::animated_folder().unwrap().with_adjacency();
        let label = format!("RENORMAL_{}", sample::BODY_MATERIAL);
        f.modl.entries[0].material_label = label.clone();
        f.matl.entries[0].material_label = label;
        f.write(&dir).unwrap();
    }
    let folder = read_folder(&dir).unwrap();
    assert!(folder.errors.is_empty(), "{:?}", folder.errors);
    let objects = folder.mesh.as_ref().unwrap().objects.clone();
    let scene = to_scene(&folder);
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    Sample {
        dir,
        scene,
        objects,
        anim: Animation::from_file(&anim_path).unwrap(),
    }
}

fn body_index(scene: &Scene) -> usize {
    scene
        .meshes
        .iter()
        .position(|m| m.name == sample::BODY)
        .unwrap()
}

fn close3(a: [f32; 3], b: Vec3, what: &str) {
    let d = (Vec3::from(a) - b).abs().max_element();
    assert!(d <= 1e-4, "{what}: GPU {a:?}, CPU {b:?} (differ by {d})");
}

#[test]
fn gpu_skinning_matches_the_cpu_twin_at_whole_and_fractional_frames() {
    for renormal_body in [false, true] {
        let s = sample("anim_twin", renormal_body);
        let mut r = renderer();
        let mut gpu = r.upload_scene(&s.scene);
        assert!(gpu.warnings.is_empty(), "{:?}", gpu.warnings);
        assert_eq!(gpu.skinning.as_ref().map(|j| j.mesh_count()), Some(1));
        let bound = BoundAnimation::new(s.anim.clone(), &s.scene, &gpu);
        // The renamed body material leaves the material tracks without a target (warned).
        assert_eq!(
            bound.warnings.len(),
            if renormal_body { 2 } else { 0 },
            "{:?}",
            bound.warnings
        );
        let body = body_index(&s.scene);
        let object = s.objects.iter().find(|o| o.name == sample::BODY).unwrap();
        let skel = s.scene.skeleton.as_ref().unwrap();
        for frame in [2.0, 1.5, 1.0, 0.0] {
            r.apply_frame(&mut gpu, &s.scene, &bound, frame);
            r.render_frame(&gpu, &front_ortho(HALF_VIEW), &settings(SIZE, SIZE))
                .unwrap();
            let got = r.read_vertices(&gpu.meshes[body]).unwrap();
            let pose = skel.pose(&s.anim, frame);
            let mut want = skin(
                sample::BODY,
                &SkinVertices::from_object(object),
                &s.scene.meshes[body].binding,
                &pose,
            )
            .unwrap();
            if renormal_body {
                let adj = s.scene.meshes[body].adjacency.as_ref().unwrap();
                want.normals = renormal(&want.positions, adj).unwrap();
            }
            assert_eq!(got.len(), want.positions.len());
            for (v, g) in got.iter().enumerate() {
                let at = format!("frame {frame} renormal {renormal_body} vertex {v}");
                close3(g.position, want.positions[v], &format!("{at} position"));
                close3(g.normal, want.normals[v], &format!("{at} normal"));
                let t = want.tangents[v];
                close3(
                    [g.tangent[0], g.tangent[1], g.tangent[2]],
                    t.truncate(),
                    &format!("{at} tangent"),
                );
                assert_eq!(g.tangent[3], t.w, "{at}: the bitangent sign is kept");
            }
        }
        // At frame 2 the right edge has bent away from the rest pose: the pass did move it.
        r.apply_frame(&mut gpu, &s.scene, &bound, 2.0);
        r.render_frame(&gpu, &front_ortho(HALF_VIEW), &settings(SIZE, SIZE))
            .unwrap();
        let bent = r.read_vertices(&gpu.meshes[body]).unwrap();
        assert!(
            (bent[1].position[0] - 0.5).abs() < 1e-4,
            "{:?}",
            bent[1].position
        );
        assert_no_gpu_errors(&r);
        let _ = std::fs::remove_dir_all(&s.dir);
    }
}

/// HDR pixels of the sample at `frame`.
fn frame_pixels(r: &mut Renderer, s: &Sample, frame: f32) -> Vec<[f32; 4]> {
    let mut gpu = r.upload_scene(&s.scene);
    let bound = BoundAnimation::new(s.anim.clone(), &s.scene, &gpu);
    let time = r.apply_frame(&mut gpu, &s.scene, &bound, frame);
    assert!(!time.clamped);
    let camera: Camera = front_ortho(HALF_VIEW);
    let settings = RenderSettings {
        bloom: false,
        ..settings(SIZE, SIZE)
    };
    r.render_frame(&gpu, &camera, &settings).unwrap();
    let hdr = r.read_hdr().unwrap();
    assert_no_gpu_errors(r);
    hdr
}

fn near(p: [f32; 4], c: Vec4, tol: f32) -> bool {
    (0..3).all(|i| (p[i] - c[i]).abs() <= tol) && p[3] > 0.5
}

/// The columns of row `y` whose pixel shows `color`: (first, last), or `None`.
fn span(img: &[[f32; 4]], y: u32, color: Vec4) -> Option<(u32, u32)> {
    let xs: Vec<u32> = (0..SIZE)
        .filter(|&x| near(pixel(img, SIZE, x, y), color, 0.03))
        .collect();
    Some((*xs.first()?, *xs.last()?))
}

fn to_px(world_x: f32) -> f32 {
    (world_x / HALF_VIEW * 0.5 + 0.5) * SIZE as f32
}

#[test]
fn frames_of_the_animated_sample_move_hide_and_darken_as_the_tracks_say() {
    let s = sample("anim_pixels", false);
    let mut r = renderer();
    // The row through y = 0.1: inside both quads in every frame that shows them.
    let row = ((0.5 - 0.1 / HALF_VIEW * 0.5) * SIZE as f32) as u32;
    let f0 = frame_pixels(&mut r, &s, 0.0);
    let f1 = frame_pixels(&mut r, &s, 1.0);
    let half = frame_pixels(&mut r, &s, 0.5);
    let f2 = frame_pixels(&mut r, &s, 2.0);

    // Frame 0 is the rest pose: each quad where the folder puts it.
    let (b0, e0) = span(&f0, row, sample::BODY_COLOR).expect("body at frame 0");
    let want_left = to_px(sample::BODY_CENTER[0] - sample::HALF);
    assert!(
        (b0 as f32 - want_left).abs() <= 1.0,
        "body starts at {b0}, want {want_left}"
    );
    let ball0 = span(&f0, row, sample::BALL_COLOR).expect("ball at frame 0");
    let want_ball = to_px(sample::BALL_CENTER[0] - sample::HALF);
    assert!(
        (ball0.0 as f32 - want_ball).abs() <= 1.0,
        "ball at {ball0:?}"
    );

    // Trans slides SLIDE a frame: both quads move by its projection, a half frame by half.
    let px = sample::SLIDE * SIZE as f32 / (2.0 * HALF_VIEW);
    for (img, frames, what) in [(&f1, 1.0, "frame 1"), (&half, 0.5, "frame 0.5")] {
        let (b, e) = span(img, row, sample::BODY_COLOR).expect(what);
        let ball = span(img, row, sample::BALL_COLOR).expect(what);
        for (moved, from, part) in [
            (b, b0, "body left"),
            (e, e0, "body right"),
            (ball.0, ball0.0, "ball"),
        ] {
            let shift = moved as f32 - from as f32;
            assert!(
                (shift - px * frames).abs() <= 1.0,
                "{what}: {part} moved {shift} px, want {}",
                px * frames
            );
        }
    }

    // Frame 2: the ball's visibility track hides it; the body's CustomVector3 track darkens it.
    let ball_pixels = f2
        .iter()
        .filter(|p| near(**p, sample::BALL_COLOR, 0.05))
        .count();
    assert_eq!(ball_pixels, 0, "the ball is hidden at frame 2");
    let x = to_px(0.0) as u32;
    let dark = pixel(&f2, SIZE, x, row);
    let want = (sample::BODY_COLOR * sample::DARKER).truncate().extend(1.0);
    assert!(
        near(dark, want, 0.02),
        "body at frame 2: {dark:?}, want {want:?}"
    );
    assert!(
        span(&f2, row, sample::BODY_COLOR).is_none(),
        "no full-colour body left"
    );
    let _ = std::fs::remove_dir_all(&s.dir);
}

#[test]
fn a_frame_outside_the_animation_is_clamped_and_says_so() {
    let s = sample("anim_clamp", false);
    let mut r = renderer();
    let mut gpu = r.upload_scene(&s.scene);
    let bound = BoundAnimation::new(s.anim.clone(), &s.scene, &gpu);
    let t = r.apply_frame(&mut gpu, &s.scene, &bound, 7.5);
    assert!(t.clamped);
    assert_eq!(t.frame, 2.0);
    let t = r.apply_frame(&mut gpu, &s.scene, &bound, -1.0);
    assert!(t.clamped);
    assert_eq!(t.frame, 0.0);
    let _ = std::fs::remove_dir_all(&s.dir);
}

#[test]
fn the_skeleton_overlay_draws_each_bone_at_the_pose_shown() {
    let s = sample("anim_bones", false);
    let mut r = renderer();
    let mut gpu = r.upload_scene(&s.scene);
    let bound = BoundAnimation::new(s.anim.clone(), &s.scene, &gpu);
    let orange = |p: [f32; 4]| p[0] > 0.9 && (p[1] - 0.45).abs() < 0.05 && p[2] < 0.1;
    // Pixels of the column through world x, between y = 0.1 and 0.4 (on the Trans →
    // SampleBone line, which runs from y 0 to 0.5), that show the overlay's colour.
    let on_line = |img: &[[f32; 4]], x: f32| {
        let px = to_px(x) as i32;
        let rows = ((0.5 - 0.4 / HALF_VIEW * 0.5) * SIZE as f32) as u32
            ..((0.5 - 0.1 / HALF_VIEW * 0.5) * SIZE as f32) as u32;
        rows.filter(|&y| (px - 1..=px).any(|x| x >= 0 && orange(pixel(img, SIZE, x as u32, y))))
            .count()
    };
    let mut draw = |gpu: &mut smush_viewer::render::GpuScene, frame: f32, skeleton: bool| {
        r.apply_frame(gpu, &s.scene, &bound, frame);
        let settings = RenderSettings {
            bloom: false,
            skeleton,
            msaa: 1,
            ..settings(SIZE, SIZE)
        };
        r.render_frame(gpu, &front_ortho(HALF_VIEW), &settings)
            .unwrap();
        let hdr = r.read_hdr().unwrap();
        assert_no_gpu_errors(&r);
        hdr
    };
    let off = draw(&mut gpu, 0.0, false);
    let rest = draw(&mut gpu, 0.0, true);
    let slid = draw(&mut gpu, 1.0, true);
    let rows = (0.3 / HALF_VIEW * 0.5 * SIZE as f32) as usize;
    assert_eq!(on_line(&off, 0.0), 0, "no overlay unless asked");
    assert!(
        on_line(&rest, 0.0) + 1 >= rows,
        "the bone at x = 0: {}",
        on_line(&rest, 0.0)
    );
    assert_eq!(on_line(&slid, 0.0), 0, "frame 1 moved it away from x = 0");
    assert!(on_line(&slid, sample::SLIDE) + 1 >= rows, "…to x = SLIDE");
    let _ = std::fs::remove_dir_all(&s.dir);
}

/// The shadow light box and the `_sort` centres follow the pose: at every frame the scene bounds
/// hold every vertex where the GPU put it (skinned body read back, rigid ball at its bone), and
/// once the sample has slid they are no longer the bind-pose box.
#[test]
fn scene_bounds_and_mesh_centres_follow_the_pose() {
    let s = sample("anim_bounds", false);
    let mut r = renderer();
    let mut gpu = r.upload_scene(&s.scene);
    let rest = gpu.bounds.unwrap();
    let bound = BoundAnimation::new(s.anim.clone(), &s.scene, &gpu);
    let skel = s.scene.skeleton.as_ref().unwrap();
    let body = body_index(&s.scene);
    let ball = s
        .scene
        .meshes
        .iter()
        .position(|m| m.name == sample::BALL)
        .unwrap();
    for frame in [0.0, 1.0, 1.5, 2.0] {
        r.apply_frame(&mut gpu, &s.scene, &bound, frame);
        r.render_frame(&gpu, &front_ortho(HALF_VIEW), &settings(SIZE, SIZE))
            .unwrap();
        let (lo, hi) = gpu.bounds.unwrap();
        let inside = |p: Vec3, what: &str| {
            assert!(
                p.cmpge(lo - 1e-4).all() && p.cmple(hi + 1e-4).all(),
                "frame {frame}: {what} {p} outside {lo}..{hi}"
            );
        };
        for v in r.read_vertices(&gpu.meshes[body]).unwrap() {
            inside(Vec3::from(v.position), "body vertex");
        }
        let smush_viewer::anim::Binding::Rigid { bone } = s.scene.meshes[ball].binding else {
            panic!("the ball is rigid");
        };
        let world = skel.pose(&s.anim, frame).world[bone];
        let mut sum = Vec3::ZERO;
        for p in &s.scene.meshes[ball].positions {
            let p = world.transform_point3(*p);
            inside(p, "ball vertex");
            sum += p;
        }
        let centre = sum / s.scene.meshes[ball].positions.len() as f32;
        let d = (gpu.meshes[ball].center - centre).length();
        assert!(
            d < 1e-4,
            "frame {frame}: ball centre {} vs {centre}",
            gpu.meshes[ball].center
        );
    }
    r.apply_frame(&mut gpu, &s.scene, &bound, 1.0);
    let slid = gpu.bounds.unwrap();
    assert!(
        (slid.1.x - rest.1.x - sample::SLIDE).abs() < 1e-4,
        "bounds slid from {rest:?} to {slid:?}"
    );
    assert_no_gpu_errors(&r);
    let _ = std::fs::remove_dir_all(&s.dir);
}

/// A UV transform track (`nfTexture5[0]`, the emission map on map1) writes CustomVector6: the
/// half-white texture slides half a quad at frame 1, and the panel's marker names CustomVector6.
#[test]
fn a_uv_transform_track_slides_the_texture_through_custom_vector6() {
    use smush_viewer::scene::params::TextureSlot;
    use smush_viewer::scene::{RenderPass, TextureData};
    use ssbh_data::anim_data::{AnimData, GroupData, GroupType, TrackValues, UvTransform};
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "uv_mat", RenderPass::Opaque, [255; 3], 255);
    let emi = m.textures[TextureSlot::Emi.index()].clone().unwrap();
    // 8×8: the left half white, the right half black.
    let texels: Vec<u8> = (0..64)
        .flat_map(|i| {
            if i % 8 < 4 {
                [255u8; 4]
            } else {
                [0, 0, 0, 255]
            }
        })
        .collect();
    scene.add_texture(&emi, TextureData::from_rgba8(8, 8, texels, true));
    add_quad(&mut scene, m, Vec3::ZERO, glam::Vec2::splat(HALF_VIEW));
    let shift = |u: f32| UvTransform {
        scale_u: 1.0,
        scale_v: 1.0,
        rotation: 0.0,
        translate_u: u,
        translate_v: 0.0,
    };
    let data = AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index: 1.0,
        groups: vec![GroupData {
            group_type: GroupType::Material,
            nodes: vec![sample::node(
                "uv_mat",
                vec![sample::track(
                    "nfTexture5[0]",
                    TrackValues::UvTransform(vec![shift(0.0), shift(0.5)]),
                )],
            )],
        }],
    };
    let anim = Animation::from_data(&data).unwrap();
    let mut r = renderer();
    let mut gpu = r.upload_scene(&scene);
    let bound = BoundAnimation::new(anim, &scene, &gpu);
    assert!(bound.warnings.is_empty(), "{:?}", bound.warnings);
    assert_eq!(
        bound.material_targets()[0].param.to_string(),
        "CustomVector6"
    );
    let row = SIZE / 2;
    let (left, right) = (SIZE / 8, SIZE - SIZE / 8);
    let mut seen = Vec::new();
    for frame in [0.0, 1.0] {
        r.apply_frame(&mut gpu, &scene, &bound, frame);
        r.render_frame(&gpu, &front_ortho(HALF_VIEW), &settings(SIZE, SIZE))
            .unwrap();
        let img = r.read_hdr().unwrap();
        seen.push((
            pixel(&img, SIZE, left, row)[0],
            pixel(&img, SIZE, right, row)[0],
        ));
    }
    let ((l0, r0), (l1, r1)) = (seen[0], seen[1]);
    assert!(
        l0 > 0.9 && r0 < 0.05,
        "frame 0: white left, black right: {seen:?}"
    );
    assert!(l1 < 0.05 && r1 > 0.9, "frame 1: slid by half: {seen:?}");
    assert_no_gpu_errors(&r);
}

/// A `model.nuhlpb` beside the model is read and applied on the GPU: an orient constraint
/// that makes `SampleBone` copy `Trans`'s rotation cancels its 90° turn at frame 2, so the
/// body's right edge, half on `SampleBone`, does not bend; the vertices match the CPU twin.
#[test]
fn helper_bones_from_the_folder_steer_the_skinned_mesh() {
    use ssbh_data::hlpb_data::{HlpbData, OrientConstraintData};
    use ssbh_data::{Vector3, Vector4};
    let dir = temp_dir("anim_hlpb");
    let anim_path = write_animated(&dir).unwrap();
    let mut f = sample::animated_folder().unwrap();
    f.hlpb = Some(HlpbData {
        major_version: 1,
        minor_version: 0,
        aim_constraints: vec![],
        orient_constraints: vec![OrientConstraintData {
            name: "nuHelperBoneRotateInterp1".into(),
            parent_bone_name1: "Trans".into(),
            parent_bone_name2: "Trans".into(),
            source_bone_name: "Trans".into(),
            target_bone_name: smush_viewer::load::sample_folder::SAMPLE_BONE.into(),
            unk_type: 1,
            constraint_axes: Vector3::new(1.0, 1.0, 1.0),
            quat1: Vector4::new(0.0, 0.0, 0.0, 1.0),
            quat2: Vector4::new(0.0, 0.0, 0.0, 1.0),
            range_min: Vector3::new(-180.0, -180.0, -180.0),
            range_max: Vector3::new(180.0, 180.0, 180.0),
        }],
    });
    f.write(&dir).unwrap();
    let folder = read_folder(&dir).unwrap();
    assert!(folder.errors.is_empty(), "{:?}", folder.errors);
    let scene = to_scene(&folder);
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let skel = scene.skeleton.as_ref().unwrap();
    assert!(skel.has_helpers());
    let anim = Animation::from_file(&anim_path).unwrap();
    let mut r = renderer();
    let mut gpu = r.upload_scene(&scene);
    let bound = BoundAnimation::new(anim.clone(), &scene, &gpu);
    r.apply_frame(&mut gpu, &scene, &bound, 2.0);
    r.render_frame(&gpu, &front_ortho(HALF_VIEW), &settings(SIZE, SIZE))
        .unwrap();
    let body = body_index(&scene);
    let got = r.read_vertices(&gpu.meshes[body]).unwrap();
    let object = folder
        .mesh
        .as_ref()
        .unwrap()
        .objects
        .iter()
        .find(|o| o.name == sample::BODY)
        .unwrap();
    let want = skin(
        sample::BODY,
        &SkinVertices::from_object(object),
        &scene.meshes[body].binding,
        &skel.pose(&anim, 2.0),
    )
    .unwrap();
    for (v, g) in got.iter().enumerate() {
        close3(g.position, want.positions[v], &format!("vertex {v}"));
    }
    // Unbent: the right edge sits where Trans alone puts it (x = -0.25 + 2 slides).
    let x = sample::BODY_CENTER[0] + sample::HALF + 2.0 * sample::SLIDE;
    assert!(
        (got[1].position[0] - x).abs() < 1e-4,
        "right edge at {:?}, want x = {x}",
        got[1].position
    );
    assert_no_gpu_errors(&r);
    let _ = std::fs::remove_dir_all(&dir);
}
