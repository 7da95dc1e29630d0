//! The frame as passes: several views of different sizes in one submit, the compute slot
//! running before the model passes, the floor grid in the overlay slot, the per-pass profile.
use crate::common::{
    add_quad, assert_no_gpu_errors, front_ortho, renderer, settings, unlit_material,
};
use glam::{Vec2, Vec3};
use smush_viewer::render::recorder::Recorder;
use smush_viewer::render::{ComputeJob, FramePass, Renderer, Timing};
use smush_viewer::scene::{Camera, Projection, RenderPass, Scene};
use std::sync::Arc;

fn quad_scene(color: [u8; 3]) -> Scene {
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "unlit", RenderPass::Opaque, color, 255);
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(2.0));
    scene
}

#[test]
fn two_views_of_different_sizes_render_in_one_submit() {
    let mut r = renderer();
    let scene = quad_scene([200, 60, 10]);
    let gpu = r.upload_scene(&scene);
    let cam = front_ortho(1.0);
    let s = settings(8, 8);
    let mut a = r.create_view(32, 32, gpu.sample_count);
    let mut b = r.create_view(64, 16, gpu.sample_count);
    let ca = r.encode_frame(&mut a, &gpu, &cam, &s).unwrap();
    let cb = r.encode_frame(&mut b, &gpu, &cam, &s).unwrap();
    r.context().queue.submit([ca, cb]);
    let ia = r.read_view_output(&a).unwrap();
    let ib = r.read_view_output(&b).unwrap();
    assert_eq!(ia.dimensions(), (32, 32));
    assert_eq!(ib.dimensions(), (64, 16));
    // Both show the quad (the camera fills each view's height with it).
    for img in [&ia, &ib] {
        let (w, h) = img.dimensions();
        let p = img.get_pixel(w / 2, h / 2).0;
        assert!(p[0] > 150 && p[2] < 60, "{p:?}");
    }
    // The same frame through the renderer's own view gives the same pixels.
    r.render_frame(&gpu, &cam, &settings(32, 32)).unwrap();
    assert_eq!(r.read_output().unwrap(), ia);
    assert_no_gpu_errors(&r);
}

/// Writes CustomVector3 (emission colour) of one material's block: green only.
struct WriteEmission {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
}

impl ComputeJob for WriteEmission {
    fn label(&self) -> &str {
        "write emission"
    }
    fn encode(&self, encoder: &mut Recorder) {
        let mut pass = encoder.compute_pass("write emission");
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }
}

fn write_emission_job(r: &Renderer, block: &wgpu::Buffer) -> WriteEmission {
    let device = &r.context().device;
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("write emission"),
        source: wgpu::ShaderSource::Wgsl(
            "@group(0) @binding(0) var<storage, read_write> block: array<vec4<f32>>;\n\
             @compute @workgroup_size(1) fn main() { block[3] = vec4<f32>(0.0, 2.0, 0.0, 1.0); }"
                .into(),
        ),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("write emission"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: block.as_entire_binding(),
        }],
    });
    WriteEmission {
        pipeline,
        bind_group,
    }
}

#[test]
fn the_compute_slot_runs_before_the_model_passes_of_the_same_frame() {
    let mut r = renderer();
    let scene = quad_scene([200, 200, 200]);
    let mut gpu = r.upload_scene(&scene);
    let (cam, s) = (front_ortho(1.0), settings(16, 16));
    r.render_frame(&gpu, &cam, &s).unwrap();
    let before = r.read_hdr().unwrap()[8 * 16 + 8];
    assert!(before[0] > 0.3 && before[1] > 0.3, "{before:?}");
    let job = write_emission_job(&r, &gpu.materials[0].buffer);
    gpu.compute.push(Arc::new(job));
    r.render_frame(&gpu, &cam, &s).unwrap();
    let after = r.read_hdr().unwrap()[8 * 16 + 8];
    // Emission = Texture5 × CustomVector3: only green is left, in this very frame.
    assert!(after[0] < 0.01 && after[2] < 0.01, "{after:?}");
    assert!((after[1] - before[1]).abs() < 0.02, "{before:?} {after:?}");
    assert_no_gpu_errors(&r);
}

/// A camera almost straight above the origin, orthographic, showing x and z in [−2, 2].
fn top_down() -> Camera {
    Camera {
        target: Vec3::ZERO,
        yaw_degrees: 0.0,
        pitch_degrees: 89.0,
        distance: 10.0,
        projection: Projection::Orthographic { half_height: 2.0 },
        near: 0.1,
        far: 100.0,
    }
}

/// Grey grid pixels (alpha > 0.05, r ≈ g ≈ b) in columns `xs` of a `w`-wide HDR image.
fn grid_pixels(hdr: &[[f32; 4]], w: usize, xs: std::ops::Range<usize>) -> usize {
    hdr.chunks(w)
        .flat_map(|row| row[xs.clone()].iter())
        .filter(|p| p[3] > 0.05 && (p[0] - p[1]).abs() < 0.01 && (p[1] - p[2]).abs() < 0.01)
        .count()
}

#[test]
fn the_floor_grid_overlay_draws_lines_that_models_hide() {
    let mut r = renderer();
    // An opaque red quad lying 0.5 above the floor over x < 0.
    let mut scene = quad_scene([220, 30, 30]);
    for p in &mut scene.meshes[0].positions {
        *p = Vec3::new(p.x * 0.5 - 1.0, 0.5, -p.y);
    }
    if let Some(n) = &mut scene.meshes[0].normals {
        n.iter_mut().for_each(|n| *n = Vec3::Y);
    }
    let gpu = r.upload_scene(&scene);
    let cam = top_down();
    let mut s = settings(64, 64);
    s.bloom = false;
    let mut render = |grid: bool| {
        s.grid = grid;
        r.render_frame(&gpu, &cam, &s).unwrap();
        r.read_hdr().unwrap()
    };
    let off = render(false);
    let on = render(true);
    assert_eq!(grid_pixels(&off, 64, 0..64), 0);
    // Lines every unit: x = 0, 1, 2 and z = −2..2 cross the uncovered half.
    assert!(
        grid_pixels(&on, 64, 36..64) > 60,
        "{}",
        grid_pixels(&on, 64, 36..64)
    );
    // The quad hides the floor under it: no grid pixel there, and the quad is unchanged.
    assert_eq!(grid_pixels(&on, 64, 4..28), 0);
    assert_eq!(on[32 * 64 + 16], off[32 * 64 + 16]);
    assert_no_gpu_errors(&r);
}

#[test]
fn the_profile_names_every_pass_that_ran_and_draws_the_same_frame() {
    let mut r = renderer();
    let scene = quad_scene([200, 60, 10]);
    let gpu = r.upload_scene(&scene);
    let (cam, s) = (front_ortho(1.0), settings(32, 32));
    r.render_frame(&gpu, &cam, &s).unwrap();
    let frame = r.read_output().unwrap();
    // Timestamp queries where the device has them (lavapipe does), and CPU timing on request.
    let auto = r.profile_frame(&gpu, &cam, &s).unwrap();
    let want = if r.has_gpu_timing() {
        Timing::Gpu
    } else {
        Timing::Cpu
    };
    assert_eq!(auto.timing, want);
    let cpu = r.profile_frame_with(&gpu, &cam, &s, Timing::Cpu).unwrap();
    assert_eq!(cpu.timing, Timing::Cpu);
    for profile in [&auto, &cpu] {
        let names: Vec<&str> = profile.passes.iter().map(|(n, _)| *n).collect();
        // Steady frames: the shadow map of a still quad is not redrawn in them; its redraw is
        // timed apart.
        assert_eq!(names, ["opaque+far+sort", "bloom", "post"]);
        assert!(profile.shadow_redraw_ms.is_some_and(|ms| ms >= 0.0));
        assert_eq!(profile.frames, smush_viewer::render::MEASURED);
        assert!(profile.floor_ms >= 0.0 && profile.floor_ms.is_finite());
        // The counts are those of a steady frame: no shadow pass, nothing created.
        assert!(!profile.stats.ran(FramePass::Shadow), "{:?}", profile.stats);
        assert_eq!(profile.stats.created, Default::default());
        assert!(profile
            .passes
            .iter()
            .all(|(_, ms)| *ms >= 0.0 && ms.is_finite()));
        assert_eq!((profile.width, profile.height), (32, 32));
        assert_eq!(r.read_output().unwrap(), frame);
    }
    // Timestamps measure work: the frame is not free.
    assert!(auto.total_ms() > 0.0, "{auto:?}");
    assert_no_gpu_errors(&r);
}

#[test]
fn render_grid_and_profile_options_work_from_the_command_line() {
    let bin = env!("CARGO_BIN_EXE_smush-viewer");
    let dir = crate::common::temp_dir("cli_grid_profile");
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let o = std::process::Command::new(bin)
            .args([
                "render", "--width", "96", "--height", "96", "--camera", "0,35,30",
            ])
            .args(extra)
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        (
            image::open(&out).unwrap().to_rgba8(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (plain, _) = run("plain.png", &[]);
    let (grid, stderr) = run("grid.png", &["--grid", "--profile"]);
    let changed = plain
        .pixels()
        .zip(grid.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0.iter()).any(|(x, y)| x.abs_diff(*y) > 8))
        .count();
    assert!(changed > 30, "the grid changed {changed} pixels");
    for pass in ["opaque+far+sort", "bloom", "post", "overlays", "total"] {
        assert!(stderr.contains(pass), "profile lacks {pass}: {stderr}");
    }
    // The header says how the times were measured (lavapipe has timestamp queries).
    let header = stderr
        .lines()
        .find(|l| l.starts_with("profile "))
        .unwrap_or_else(|| panic!("no profile header: {stderr}"));
    assert!(
        header.contains(Timing::Gpu.describe()) || header.contains(Timing::Cpu.describe()),
        "{header}"
    );
    // Each pass line ends with a non-negative time in milliseconds.
    let rows: Vec<f64> = stderr
        .lines()
        .filter_map(|l| l.trim().strip_suffix(" ms"))
        .map(|l| l.split_whitespace().last().unwrap().parse().unwrap())
        .collect();
    assert!(
        rows.len() >= 5 && rows.iter().all(|ms| *ms >= 0.0),
        "{stderr}"
    );
    // `--profile=cpu` asks for wall-clock timing whatever the adapter has.
    let (_, stderr) = run("cpu.png", &["--profile=cpu"]);
    let header = stderr
        .lines()
        .find(|l| l.starts_with("profile "))
        .unwrap_or_else(|| panic!("no profile header: {stderr}"));
    assert!(header.contains(Timing::Cpu.describe()), "{header}");
    assert!(stderr.contains("opaque+far+sort"), "{stderr}");
}

/// Where pixel centre (px, py) of a `size`² image sees the plane y = 0 (`None`: above the
/// horizon or past the far plane): the CPU twin of shaders/grid.wgsl's ray cut.
fn plane_point(inv: glam::Mat4, size: f32, px: f32, py: f32) -> Option<Vec2> {
    let ndc = Vec2::new(2.0 * px / size - 1.0, 1.0 - 2.0 * py / size);
    let near = inv * glam::Vec4::new(ndc.x, ndc.y, 0.0, 1.0);
    let far = inv * glam::Vec4::new(ndc.x, ndc.y, 1.0, 1.0);
    let d = -near.y / (far.y - near.y);
    let p = near + (far - near) * d;
    ((0.0..=1.0).contains(&d) && p.w > 0.0).then(|| Vec2::new(p.x / p.w, p.z / p.w))
}

// Issues 26 (item 4) and 28 (item 7). Before: two triangles drew the plane, with a dashed line
// along their shared diagonal, a square's hard edge, and every line the same full white.
#[test]
fn the_floor_grid_is_seam_free_fades_out_and_colours_the_axes() {
    let mut r = renderer();
    let scene = quad_scene([0, 0, 0]);
    // The quad (at the origin, facing +Z) stays; it hides a little of the grid in the middle.
    let gpu = r.upload_scene(&scene);
    let cam = Camera {
        target: Vec3::ZERO,
        yaw_degrees: 35.0,
        pitch_degrees: 30.0,
        distance: 10.0,
        projection: Projection::Perspective {
            fov_y_degrees: 50.0,
        },
        near: 0.1,
        far: 400.0,
    };
    const N: usize = 128;
    let mut s = settings(N as u32, N as u32);
    s.bloom = false;
    s.grid = true;
    r.render_frame(&gpu, &cam, &s).unwrap();
    let on = r.read_hdr().unwrap();
    s.grid = false;
    r.render_frame(&gpu, &cam, &s).unwrap();
    let off = r.read_hdr().unwrap();
    let inv = cam.view_projection(1.0).inverse();
    let radius = 4.0 * cam.distance;
    let (mut strays, mut plane_pixels) = (0, 0);
    let (mut red, mut blue) = (0, 0);
    let (mut inner_max, mut rim_max, mut beyond_max) = (0f32, 0f32, 0f32);
    for y in 0..N {
        for x in 0..N {
            let i = y * N + x;
            if on[i] == off[i] && off[i][3] > 0.0 {
                continue; // the quad covers it
            }
            let c = |dx: f32, dy: f32| {
                plane_point(inv, N as f32, x as f32 + 0.5 + dx, y as f32 + 0.5 + dy)
            };
            let (Some(p), Some(px), Some(py)) = (c(0.0, 0.0), c(1.0, 0.0), c(0.0, 1.0)) else {
                assert!(
                    on[i][3] < 0.01,
                    "pixel {x},{y} above the horizon: {:?}",
                    on[i]
                );
                continue;
            };
            plane_pixels += 1;
            // Pixels per unit-spaced line, as fwidth sees it.
            let w = (px - p).abs() + (py - p).abs();
            let dist = |q: f32, w: f32| (q - q.round()).abs() / w.max(1e-6);
            let to_line = dist(p.x, w.x).min(dist(p.y, w.y));
            let a = on[i][3];
            let r_frac = p.length() / radius;
            if to_line > 3.0 && w.max_element() < 0.15 {
                // Far from every line (and not near the horizon, where lines are faded out).
                if a > 0.02 {
                    strays += 1;
                }
                continue;
            }
            if r_frac < 0.25 {
                inner_max = inner_max.max(a);
            } else if (0.85..1.0).contains(&r_frac) {
                rim_max = rim_max.max(a);
            } else if r_frac > 1.0 {
                beyond_max = beyond_max.max(a);
            }
            let [cr, _, cb, _] = on[i];
            if dist(p.y, w.y) < 0.4 && dist(p.x, w.x) > 4.0 && r_frac < 0.25 && cr > 2.0 * cb {
                red += 1; // the X axis, z = 0
            }
            if dist(p.x, w.x) < 0.4 && dist(p.y, w.y) > 4.0 && r_frac < 0.25 && cb > 2.0 * cr {
                blue += 1; // the Z axis, x = 0
            }
        }
    }
    assert!(plane_pixels > N * N / 3, "{plane_pixels}");
    assert_eq!(strays, 0, "grid pixels away from every line (a seam?)");
    assert!(inner_max > 0.3, "{inner_max}");
    assert!(
        rim_max < 0.35 * inner_max,
        "a hard edge: {rim_max} against {inner_max}"
    );
    assert!(
        beyond_max < 0.01,
        "drawn past the fade radius: {beyond_max}"
    );
    assert!(red >= 5 && blue >= 5, "axis pixels: {red} red, {blue} blue");
    assert_no_gpu_errors(&r);
}
