//! Animation benchmarks: `cargo bench --bench anim [-- NAME...]`.
//!
//! - `skinning`: a model folder with four `RENORMAL_` mesh objects of 25 600 vertices each
//!   (160² grids, 102 400 in all, 4 influences a vertex) on a 150-bone chain, posed by a 60-frame nuanmb rotating every
//!   bone: the CPU pose, `apply_frame` (pose + GPU writes), the compute slot's GPU time
//!   (skinning + renormal, `profile_frame_with(Cpu)`), and the 512² frame with a new frame of
//!   the animation every time vs the same model still (the target: ≤ 1.15×). Then the
//!   renderer's playback rate at 1280×720 (no egui: the viewer has no timeline yet).
//! - `viewer`: the viewer's whole frame (egui + viewport, 1280×720) with the animated sample
//!   playing vs paused.
//! - `frames`: `smush-viewer render --anim` of the animated sample at 256²: one frame vs
//!   `--frames 0..59` in one process (frames per second of the sequence, marginal cost a frame).
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
mod common;
use common::{binary, median, ms, renderer};
use glam::{Mat4, Quat, Vec3};
use smush_viewer::anim::Animation;

use smush_viewer::load::sample_animated::{node, track, transform};
use smush_viewer::load::sample_folder::{sample_material, SampleFolder};
use smush_viewer::render::{BoundAnimation, Renderer, Timing};
use smush_viewer::scene::RenderSettings;
use ssbh_data::adj_data::{AdjData, AdjEntryData};
use ssbh_data::anim_data::{AnimData, GroupData, GroupType, TrackValues};
use ssbh_data::matl_data::MatlData;
use ssbh_data::mesh_data::{
    AttributeData, BoneInfluence, MeshObjectData, VectorData, VertexWeight,
};
use ssbh_data::meshex_data::MeshExData;
use ssbh_data::modl_data::ModlEntryData;
use ssbh_data::skel_data::{BillboardType, BoneData, SkelData};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// Four sheets of GRID² vertices: model.adjb stores vertex indices as i16, so a RENORMAL_
/// mesh object has at most 32 768 vertices (the game's are hair and cloth, far smaller).
const GRID: usize = 160;
const SHEETS: usize = 4;
const BONES: usize = 150;
const FRAMES: usize = 60;

fn attr(name: &str, data: VectorData) -> AttributeData {
    AttributeData {
        name: name.into(),
        data,
    }
}

/// A GRID² vertex sheet in x/y, each vertex weighted to 4 consecutive bones of the chain by
/// its row.
fn big_mesh(sheet: usize) -> MeshObjectData {
    let mut p = Vec::with_capacity(GRID * GRID);
    let mut uv = Vec::with_capacity(GRID * GRID);
    for j in 0..GRID {
        for i in 0..GRID {
            let (u, v) = (i as f32 / (GRID - 1) as f32, j as f32 / (GRID - 1) as f32);
            p.push([u - 0.5 + sheet as f32 * 1.1, v * 3.0, 0.0]);
            uv.push([u, 1.0 - v]);
        }
    }
    let mut idx = Vec::new();
    for j in 0..GRID - 1 {
        for i in 0..GRID - 1 {
            let a = (j * GRID + i) as u32;
            let (b, c, d) = (a + 1, a + GRID as u32, a + GRID as u32 + 1);
            idx.extend([a, b, c, b, d, c]);
        }
    }
    let mut weights: Vec<Vec<VertexWeight>> = vec![Vec::new(); BONES];
    for v in 0..GRID * GRID {
        let row = v / GRID;
        let first = row * (BONES - 4) / GRID;
        for (k, w) in [0.4, 0.3, 0.2, 0.1].into_iter().enumerate() {
            weights[first + k].push(VertexWeight {
                vertex_index: v as u32,
                vertex_weight: w,
            });
        }
    }
    let n = p.len();
    MeshObjectData {
        name: format!("Big{sheet}_VIS_O_OBJShape"),
        vertex_indices: idx,
        positions: vec![attr("Position0", VectorData::Vector3(p))],
        normals: vec![attr(
            "Normal0",
            VectorData::Vector3(vec![[0.0, 0.0, 1.0]; n]),
        )],
        tangents: vec![attr(
            "Tangent0",
            VectorData::Vector4(vec![[1.0, 0.0, 0.0, 1.0]; n]),
        )],
        texture_coordinates: vec![attr("map1", VectorData::Vector2(uv))],
        bone_influences: weights
            .into_iter()
            .enumerate()
            .map(|(b, vertex_weights)| BoneInfluence {
                bone_name: format!("B{b}"),
                vertex_weights,
            })
            .collect(),
        ..MeshObjectData::default()
    }
}

fn chain() -> SkelData {
    let step = 3.0 / BONES as f32;
    SkelData {
        major_version: 1,
        minor_version: 0,
        bones: (0..BONES)
            .map(|b| BoneData {
                name: format!("B{b}"),
                transform: Mat4::from_translation(Vec3::new(
                    0.0,
                    if b == 0 { 0.0 } else { step },
                    0.0,
                ))
                .to_cols_array_2d(),
                parent_index: b.checked_sub(1),
                billboard_type: BillboardType::Disabled,
            })
            .collect(),
    }
}

/// Every bone bends a little about z, more with each frame.
fn bend() -> AnimData {
    let step = 3.0 / BONES as f32;
    let nodes = (0..BONES)
        .map(|b| {
            let keys = (0..FRAMES)
                .map(|f| {
                    let t = Vec3::new(0.0, if b == 0 { 0.0 } else { step }, 0.0);
                    transform(t, Quat::from_rotation_z(0.004 * f as f32), Vec3::ONE)
                })
                .collect();
            node(
                &format!("B{b}"),
                vec![track("Transform", TrackValues::Transform(keys))],
            )
        })
        .collect();
    AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index: (FRAMES - 1) as f32,
        groups: vec![GroupData {
            group_type: GroupType::Transform,
            nodes,
        }],
    }
}

/// model.adjb's layout: for each vertex up to 9 of its faces as the other two corners, −1 for
/// none.
fn adjacency(indices: &[u32], vertices: usize) -> Vec<i16> {
    let mut adj = vec![-1i16; vertices * 18];
    let mut used = vec![0usize; vertices];
    for t in indices.chunks_exact(3) {
        for k in 0..3 {
            let v = t[k] as usize;
            if used[v] < 9 {
                let s = v * 18 + used[v] * 2;
                adj[s] = t[(k + 1) % 3] as i16;
                adj[s + 1] = t[(k + 2) % 3] as i16;
                used[v] += 1;
            }
        }
    }
    adj
}

fn write_big(dir: &Path) {
    let mut s = SampleFolder::new(0, 1).unwrap();
    let objects: Vec<MeshObjectData> = (0..SHEETS).map(big_mesh).collect();
    let mat = sample_material("RENORMAL_big", glam::Vec4::new(0.6, 0.5, 0.4, 1.0));
    s.modl.entries = objects
        .iter()
        .map(|o| ModlEntryData {
            mesh_object_name: o.name.clone(),
            mesh_object_subindex: 0,
            material_label: mat.label.clone(),
        })
        .collect();
    s.matl = MatlData {
        major_version: 1,
        minor_version: 6,
        entries: vec![smush_viewer::load::matl_json::to_entry(&mat, None)],
    };
    s.meshex = Some(MeshExData::from_mesh_objects(&objects));
    s.mesh.objects = objects;
    s.skel = chain();
    // ssbh_data's AdjEntryData::from_mesh_object searches every face for every vertex
    // (quadratic: minutes here); the same table from one pass over the faces.
    s.adj = Some(AdjData {
        entries: s
            .mesh
            .objects
            .iter()
            .enumerate()
            .map(|(i, o)| AdjEntryData {
                mesh_object_index: i,
                vertex_adjacency: adjacency(&o.vertex_indices, GRID * GRID),
            })
            .collect(),
    });
    s.write(dir).unwrap();
}

fn bench_skinning() {
    let dir = std::env::temp_dir().join("smush_bench_skin");
    let _ = std::fs::remove_dir_all(&dir);
    write_big(&dir);
    let scene = smush_viewer::load::load_model(&dir).unwrap();
    let anim = Animation::from_data(&bend()).unwrap();
    let mut r = renderer();
    let mut gpu = r.upload_scene(&scene);
    assert!(gpu.warnings.is_empty(), "{:?}", gpu.warnings);
    let bound = BoundAnimation::new(anim.clone(), &scene, &gpu);
    let skel = scene.skeleton.as_ref().unwrap();
    let vertices: usize = scene.meshes.iter().map(|m| m.positions.len()).sum();

    let poses: Vec<Duration> = (0..FRAMES)
        .map(|f| {
            let t = Instant::now();
            std::hint::black_box(skel.pose(&anim, f as f32 + 0.5));
            t.elapsed()
        })
        .collect();
    let settings = |w, h| RenderSettings {
        width: w,
        height: h,
        ..Default::default()
    };
    let cam = smush_viewer::cli::camera_for(&scene, &smush_viewer::cli::render_args(512, 512));
    let s512 = settings(512, 512);
    // Warm: pipelines built, the first skinning done.
    for f in 0..3 {
        r.apply_frame(&mut gpu, &scene, &bound, f as f32);
        r.render_frame(&gpu, &cam, &s512).unwrap();
        r.context().wait_idle();
    }
    let mut apply = Vec::new();
    let mut compute = Vec::new();
    for f in 0..7 {
        let t = Instant::now();
        r.apply_frame(&mut gpu, &scene, &bound, f as f32 + 0.25);
        apply.push(t.elapsed());
        let p = r
            .profile_frame_with(&gpu, &cam, &s512, Timing::Cpu)
            .unwrap();
        let c = p
            .passes
            .iter()
            .find(|(n, _)| *n == "compute")
            .map_or(0.0, |(_, m)| *m);
        compute.push(Duration::from_secs_f64(c / 1000.0));
    }
    println!(
        "skinning {vertices} vertices, {BONES} bones, RENORMAL: pose {:.3} ms (CPU), apply_frame {:.3} ms (CPU), compute slot {:.1} ms (GPU wall)",
        ms(median(poses.clone())),
        ms(median(apply.clone())),
        ms(median(compute.clone()))
    );
    let frame = |r: &mut Renderer,
                 gpu: &mut smush_viewer::render::GpuScene,
                 s: &RenderSettings,
                 animate: bool| {
        let mut times = Vec::new();
        for f in 0..5 {
            let t = Instant::now();
            if animate {
                r.apply_frame(gpu, &scene, &bound, (f % FRAMES) as f32);
            }
            r.render_frame(gpu, &cam, s).unwrap();
            r.context().wait_idle();
            times.push(t.elapsed());
        }
        median(times)
    };
    // Where an animated frame's extra time goes, pass by pass (msaa 1).
    let s1 = RenderSettings {
        msaa: 1,
        ..s512.clone()
    };
    for (what, animate) in [("still", false), ("animated", true)] {
        if animate {
            r.apply_frame(&mut gpu, &scene, &bound, 3.5);
        } else {
            r.render_frame(&gpu, &cam, &s1).unwrap();
        }
        let p = r.profile_frame_with(&gpu, &cam, &s1, Timing::Cpu).unwrap();
        let passes: Vec<String> = p
            .passes
            .iter()
            .map(|(n, m)| format!("{n} {m:.1}"))
            .collect();
        println!(
            "profile of a {what} frame, --msaa 1 (ms): {}",
            passes.join(", ")
        );
    }
    for msaa in [4, 1] {
        let s = RenderSettings {
            msaa,
            ..s512.clone()
        };
        // Interleaved, one still frame then one new animation frame, so that the machine's
        // drift (a 2-core box) falls on both alike.
        frame(&mut r, &mut gpu, &s, false);
        let (mut still, mut moving) = (Vec::new(), Vec::new());
        for f in 0..7 {
            let t = Instant::now();
            r.render_frame(&gpu, &cam, &s).unwrap();
            r.context().wait_idle();
            still.push(t.elapsed());
            let t = Instant::now();
            r.apply_frame(&mut gpu, &scene, &bound, (f % FRAMES) as f32 + 0.5);
            r.render_frame(&gpu, &cam, &s).unwrap();
            r.context().wait_idle();
            moving.push(t.elapsed());
        }
        let (still, moving) = (median(still), median(moving));
        println!(
            "frame 512x512 of that model, --msaa {msaa}: still {:.1} ms, animated {:.1} ms ({:.2}x)",
            ms(still),
            ms(moving),
            ms(moving) / ms(still)
        );
    }
    let s720 = RenderSettings {
        msaa: 1,
        ..settings(1280, 720)
    };
    frame(&mut r, &mut gpu, &s720, true);
    let playback = frame(&mut r, &mut gpu, &s720, true);
    println!(
        "renderer playback 1280x720 --msaa 1 (apply_frame + frame, waited): {:.1} ms = {:.2} fps",
        ms(playback),
        1000.0 / ms(playback)
    );
    assert!(r.context().take_errors().is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

fn bench_frames() {
    let bin = binary();
    let dir = std::env::temp_dir().join("smush_bench_frames");
    let _ = std::fs::remove_dir_all(&dir);
    let anim = smush_viewer::load::sample_animated::write_animated(&dir.join("model")).unwrap();
    let run = |extra: &[&str]| {
        let t = Instant::now();
        let o = Command::new(&bin)
            .args(["render", "--width", "256", "--height", "256", "--quiet"])
            .arg(dir.join("model"))
            .arg("--anim")
            .arg(&anim)
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        t.elapsed()
    };
    let out = dir.join("out/f.png");
    let out = out.to_str().unwrap();
    // 0..2 in 60 steps: 60 frames of the three-frame animation.
    let step = format!("0..2:{}", 2.0 / 59.0);
    run(&["--frame", "1", "-o", out]);
    let single = median((0..5).map(|_| run(&["--frame", "1", "-o", out])).collect());
    let seq = median(
        (0..3)
            .map(|_| run(&["--frames", &step, "-o", out]))
            .collect(),
    );
    let written = std::fs::read_dir(dir.join("out")).unwrap().count();
    assert!(written >= 60, "{written} files");
    let marginal = (ms(seq) - ms(single)) / 59.0;
    println!(
        "render --anim 256x256: one frame {:.0} ms (process), --frames x60 {:.0} ms = {:.1} frames/s, {:.1} ms a further frame",
        ms(single),
        ms(seq),
        60.0 / seq.as_secs_f64(),
        marginal
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The viewer's whole frame (egui panels + viewport at 1280×720, msaa 1) with the animated
/// sample playing vs paused.
fn bench_viewer() {
    use smush_viewer::app::{NoHost, Viewer};
    std::env::set_var("SMUSH_VIEWER_NO_STATE", "1");
    let dir = std::env::temp_dir().join("smush_bench_viewer_anim");
    let _ = std::fs::remove_dir_all(&dir);
    let anim = smush_viewer::load::sample_animated::write_animated(&dir).unwrap();
    let mut r = renderer();
    let mut viewer = Viewer::new(&mut r, std::slice::from_ref(&dir));
    viewer.options.settings.msaa = 1;
    let egui_ctx = egui::Context::default();
    let input = || egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(1280.0, 720.0),
        )),
        ..Default::default()
    };
    let frame = |viewer: &mut Viewer, r: &mut Renderer| {
        let t = Instant::now();
        let mut out = egui_ctx.run_ui(input(), |ui| viewer.ui(ui, r, &mut NoHost));
        let _ = egui_ctx.tessellate(std::mem::take(&mut out.shapes), out.pixels_per_point);
        // Painting belongs to the window.
        out.textures_delta.clear();
        r.context().wait_idle();
        t.elapsed()
    };
    let start = Instant::now();
    while (viewer.is_loading() || viewer.doc().is_none()) && start.elapsed().as_secs() < 30 {
        frame(&mut viewer, &mut r);
    }
    viewer.request_animation(anim);
    for _ in 0..3 {
        frame(&mut viewer, &mut r);
    }
    let measure = |viewer: &mut Viewer, r: &mut Renderer, playing: bool| {
        let times: Vec<Duration> = (0..30)
            .map(|_| {
                if let Some(p) = viewer.docs[0].playback.as_mut() {
                    p.playing = playing;
                }
                // A paused viewer redraws only on change: ask for the frame either way.
                viewer.redraw = true;
                frame(viewer, r)
            })
            .collect();
        median(times)
    };
    let paused = measure(&mut viewer, &mut r, false);
    let playing = measure(&mut viewer, &mut r, true);
    assert!(r.context().take_errors().is_empty());
    println!(
        "viewer frame 1280x720 (panels + viewport, --msaa 1), animated sample: paused {:.1} ms, playing {:.1} ms = {:.1} fps",
        ms(paused),
        ms(playing),
        1000.0 / ms(playing)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn main() {
    let want = common::wanted();
    if want("skinning") {
        bench_skinning();
    }
    if want("frames") {
        bench_frames();
    }
    if want("viewer") {
        bench_viewer();
    }
}
