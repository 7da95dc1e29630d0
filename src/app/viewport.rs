//! The viewport: drawn by the same `render::Renderer` as `render` into its output target,
//! shown as a native texture. Camera input, the hover highlight of a material's meshes (tinted
//! by the model shader, `Renderer::set_highlight`), the name of the bone under the pointer when
//! the skeleton is shown, and the viewport screenshot.
use super::state::{Viewer, ViewportHost};
use crate::render::Renderer;
use crate::scene::Background;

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
    if let Some(doc) = v.docs.get_mut(v.active) {
        // The hovered material's meshes are tinted by the shader: two 4-byte queue writes when
        // the hover changes, nothing else.
        if doc.gpu.highlighted != v.panel.hovered {
            renderer.set_highlight(&mut doc.gpu, v.panel.hovered);
            v.redraw = true;
        }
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
        if v.options.settings.skeleton {
            if let Some(pos) = response.hover_pos() {
                let camera = v.camera.camera(size.0 as f32 / size.1 as f32);
                if let Some(name) = bone_under(doc, &camera, rect, pos) {
                    response.on_hover_text_at_pointer(name);
                }
            }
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

/// Renders the viewport at the chosen size (optionally on a transparent background) and saves
/// a PNG. The next frame renders at the window size again.
pub fn screenshot(
    v: &mut Viewer,
    renderer: &mut Renderer,
    path: &std::path::Path,
) -> super::error::Result<()> {
    let Some(doc) = v.docs.get_mut(v.active) else {
        return Err(super::AppError::NothingToScreenshot);
    };
    // The shot shows the model as rendered, without the hover tint (the next frame restores it).
    renderer.set_highlight(&mut doc.gpu, None);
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
    img.save(path).map_err(|source| super::AppError::Image {
        path: path.to_path_buf(),
        source,
    })?;
    v.redraw = true;
    v.status = format!("screenshot saved to {}", path.display());
    Ok(())
}

/// The bone whose joint is within 8 points of `pos` (the nearest), by name.
pub fn bone_under(
    doc: &super::document::Document,
    camera: &crate::scene::Camera,
    rect: egui::Rect,
    pos: egui::Pos2,
) -> Option<String> {
    let lines = doc.gpu.bones.as_ref()?;
    let skel = doc.scene.skeleton.as_ref()?;
    let vp = camera.view_projection(rect.width() / rect.height().max(1.0));
    let mut best: Option<(f32, usize)> = None;
    for (b, joint) in lines.joints.iter().enumerate() {
        let clip = vp * joint.extend(1.0);
        if clip.w <= 0.0 {
            continue;
        }
        let ndc = clip.truncate() / clip.w;
        let screen = egui::pos2(
            rect.left() + (ndc.x * 0.5 + 0.5) * rect.width(),
            rect.top() + (0.5 - ndc.y * 0.5) * rect.height(),
        );
        let d = screen.distance(pos);
        if d <= 8.0 && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, b));
        }
    }
    best.and_then(|(_, b)| skel.names().get(b).cloned())
}
