//! The viewport: drawn by the same `render::Renderer` as `render` into its output target,
//! shown as a native texture. Camera input, the hover highlight of a material's meshes (its
//! meshes' screen-space bounds outlined), and the viewport screenshot.
use super::state::{Viewer, ViewportHost};
use crate::render::Renderer;
use crate::scene::Background;
use glam::Vec3;

pub fn ui(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer, host: &mut dyn ViewportHost) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    let ppp = ui.ctx().pixels_per_point();
    let size = (
        ((rect.width() * ppp) as u32).max(1),
        ((rect.height() * ppp) as u32).max(1),
    );
    let cam_before = v.camera.clone();
    let input = ui.input(|i| (i.pointer.delta(), i.modifiers, i.smooth_scroll_delta.y));
    if response.dragged_by(egui::PointerButton::Primary) && !input.1.shift {
        v.camera.orbit(input.0.x, input.0.y);
    } else if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || (response.dragged_by(egui::PointerButton::Primary) && input.1.shift)
    {
        v.camera.pan(input.0.x, input.0.y, rect.height());
    }
    if response.hovered() && input.2 != 0.0 {
        v.camera.zoom(input.2 / 50.0);
    }
    if response.double_clicked() {
        v.camera.frame_all();
    }
    if v.camera != cam_before || v.note_size(size) {
        v.redraw = true;
    }
    if let Some(doc) = v.docs.get(v.active) {
        if v.redraw {
            let mut settings = v.options.settings.clone();
            settings.width = size.0;
            settings.height = size.1;
            let camera = v.camera.camera(size.0 as f32 / size.1 as f32);
            match renderer.render_frame(&doc.gpu, &camera, &settings) {
                Ok(()) => v.frames_rendered += 1,
                Err(e) => v.status = format!("render: {e}"),
            }
            v.redraw = false;
        }
        match host.texture(renderer) {
            Some(id) => {
                ui.painter().image(
                    id,
                    rect,
                    egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                    egui::Color32::WHITE,
                );
            }
            None => {
                ui.painter()
                    .rect_filled(rect, 0.0, egui::Color32::from_gray(40));
            }
        }
        if let Some(h) = v.panel.hovered {
            highlight(v, ui, rect, h);
        }
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "Open a model (File > Open) or drop one here",
            egui::FontId::proportional(16.0),
            egui::Color32::GRAY,
        );
    }
}

/// Outlines the screen-space bounds of the meshes using material `index`.
fn highlight(v: &Viewer, ui: &egui::Ui, rect: egui::Rect, index: usize) {
    let Some(doc) = v.doc() else { return };
    let aspect = rect.width() / rect.height().max(1.0);
    let vp = v.camera.camera(aspect).view_projection(aspect);
    for m in doc.meshes_of(index) {
        let Some((lo, hi)) = doc.scene.meshes[m].world_bounds() else {
            continue;
        };
        let mut min = egui::pos2(f32::MAX, f32::MAX);
        let mut max = egui::pos2(f32::MIN, f32::MIN);
        for c in 0..8 {
            let p = Vec3::new(
                if c & 1 == 0 { lo.x } else { hi.x },
                if c & 2 == 0 { lo.y } else { hi.y },
                if c & 4 == 0 { lo.z } else { hi.z },
            );
            let clip = vp * p.extend(1.0);
            if clip.w <= 0.0 {
                continue;
            }
            let ndc = clip.truncate() / clip.w;
            let s = egui::pos2(
                rect.left() + (ndc.x * 0.5 + 0.5) * rect.width(),
                rect.top() + (0.5 - ndc.y * 0.5) * rect.height(),
            );
            min = min.min(s);
            max = max.max(s);
        }
        if min.x <= max.x {
            ui.painter().rect_stroke(
                egui::Rect::from_min_max(min, max).intersect(rect),
                2.0,
                egui::Stroke::new(2.0, egui::Color32::from_rgb(255, 200, 0)),
                egui::StrokeKind::Outside,
            );
        }
    }
}

/// Renders the viewport at the chosen size (optionally on a transparent background) and saves
/// a PNG. The next frame renders at the window size again.
pub fn screenshot(
    v: &mut Viewer,
    renderer: &mut Renderer,
    path: &std::path::Path,
) -> crate::Result<()> {
    let Some(doc) = v.doc() else {
        return Err(crate::Error::Other("nothing to screenshot".into()));
    };
    let mut settings = v.options.settings.clone();
    settings.width = v.options.shot_width.max(1);
    settings.height = v.options.shot_height.max(1);
    if v.options.shot_transparent {
        settings.background = Background::Transparent;
    }
    let camera = v
        .camera
        .camera(settings.width as f32 / settings.height as f32);
    let img = renderer.render(&doc.gpu, &camera, &settings)?;
    img.save(path).map_err(|e| crate::Error::file(path, e))?;
    v.redraw = true;
    v.status = format!("screenshot saved to {}", path.display());
    Ok(())
}
