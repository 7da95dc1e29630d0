//! Help → Device info: the adapter the viewport draws with (name, backend, device type,
//! driver), the optional features the renderer asked for and got, and the limits it depends
//! on, as the reference editor shows them. Cheap to build (no GPU work); copyable for bug
//! reports.
use crate::gpu::context::{GpuContext, REQUESTED_FEATURES};

/// The rows of the window, label and value.
pub fn report(ctx: &GpuContext) -> Vec<(&'static str, String)> {
    let info = &ctx.adapter_info;
    let features = ctx.device.features();
    let limits = ctx.device.limits();
    let got: Vec<String> = REQUESTED_FEATURES
        .iter_names()
        .map(|(name, f)| {
            let mark = if features.contains(f) { "yes" } else { "no" };
            format!("{name}: {mark}")
        })
        .collect();
    vec![
        ("Adapter", info.name.clone()),
        ("Backend", format!("{:?}", info.backend)),
        ("Device type", format!("{:?}", info.device_type)),
        (
            "Driver",
            format!("{} {}", info.driver, info.driver_info)
                .trim()
                .to_string(),
        ),
        (
            "Vendor / device id",
            format!("{:#06x} / {:#06x}", info.vendor, info.device),
        ),
        ("Optional features", got.join(", ")),
        (
            "Max texture size",
            format!(
                "{} (2D), {} (3D)",
                limits.max_texture_dimension_2d, limits.max_texture_dimension_3d
            ),
        ),
        (
            "Max storage buffer binding",
            format!("{} MiB", limits.max_storage_buffer_binding_size >> 20),
        ),
        (
            "Max bind groups / samplers a stage",
            format!(
                "{} / {}",
                limits.max_bind_groups, limits.max_samplers_per_shader_stage
            ),
        ),
        (
            "Max colour attachments",
            limits.max_color_attachments.to_string(),
        ),
    ]
}

/// The report as text (the window's Copy button, bug reports).
pub fn text(rows: &[(&'static str, String)]) -> String {
    rows.iter()
        .map(|(k, v)| format!("{k}: {v}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The window, while `open`. Returns the text when its Copy button was pressed.
pub fn window(
    ctx: &egui::Context,
    open: &mut bool,
    rows: &[(&'static str, String)],
) -> Option<String> {
    let mut copied = None;
    egui::Window::new("Device info")
        .open(open)
        .resizable(true)
        .default_width(460.0)
        .show(ctx, |ui| {
            egui::Grid::new("device info")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (k, v) in rows {
                        ui.label(*k);
                        ui.add(egui::Label::new(v.as_str()).wrap());
                        ui.end_row();
                    }
                });
            if ui.button("Copy device info").clicked() {
                let t = text(rows);
                ui.ctx().copy_text(t.clone());
                copied = Some(t);
            }
        });
    copied
}
