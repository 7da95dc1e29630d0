//! The guide's value converters (PRM, "Specular" and "Roughness"), shown next to the parameters
//! they apply to.

/// F0 of a dielectric with this index of refraction: ((1 − ior) / (1 + ior))².
pub fn ior_to_f0(ior: f32) -> f32 {
    ((1.0 - ior) / (1.0 + ior)).powi(2)
}

/// PRM specular (0..1 maps to F0 0..0.2) from an IOR.
pub fn ior_to_prm_specular(ior: f32) -> f32 {
    ior_to_f0(ior) / 0.2
}

/// The IOR whose F0 is `0.2 × specular` (the guide's inverse of the formula above).
pub fn prm_specular_to_ior(specular: f32) -> f32 {
    let f0 = (specular * 0.2).clamp(0.0, 0.999_999);
    -(f0 + 1.0 + 2.0 * f0.sqrt()) / (f0 - 1.0)
}

/// Blender Principled specular (0..1 = 0..8 %) to Smash specular (0..1 = 0..20 %).
pub fn blender_to_smash_specular(blender: f32) -> f32 {
    blender * 0.4
}

pub fn smash_to_blender_specular(smash: f32) -> f32 {
    smash * 2.5
}

/// Smash squares roughness; a renderer that does not needs the square.
pub fn roughness_squared(r: f32) -> f32 {
    r * r
}

/// The roughness to enter here for a value from a renderer that squares nothing.
pub fn roughness_sqrt(r: f32) -> f32 {
    r.max(0.0).sqrt()
}

/// The converter rows under a parameter: IOR ↔ specular, Blender ↔ Smash specular, and the
/// roughness square/root. `spec` and `rough` are edited in place when a button is pressed;
/// returns whether a value changed.
pub fn ui(ui: &mut egui::Ui, spec: Option<&mut f32>, rough: Option<&mut f32>) -> bool {
    let mut changed = false;
    let id = ui.scope_id().with("converters");
    if let Some(spec) = spec {
        let mut ior =
            ui.data_mut(|d| *d.get_temp_mut_or(id.with("ior"), prm_specular_to_ior(*spec)));
        ui.horizontal(|ui| {
            ui.label("IOR");
            ui.add(egui::DragValue::new(&mut ior).speed(0.01).range(1.0..=3.0))
                .accessible_name("IOR");
            if ui
                .button("to specular")
                .on_hover_text("PRM specular = ((1 − IOR)/(1 + IOR))² / 0.2")
                .clicked()
            {
                *spec = ior_to_prm_specular(ior).clamp(0.0, 1.0);
                changed = true;
            }
            ui.weak(format!("(now IOR {:.3})", prm_specular_to_ior(*spec)));
        });
        ui.data_mut(|d| d.insert_temp(id.with("ior"), ior));
        let mut blender =
            ui.data_mut(|d| *d.get_temp_mut_or(id.with("bl"), smash_to_blender_specular(*spec)));
        ui.horizontal(|ui| {
            ui.label("Blender specular");
            ui.add(
                egui::DragValue::new(&mut blender)
                    .speed(0.01)
                    .range(0.0..=2.5),
            )
            .accessible_name("Blender specular");
            if ui
                .button("to specular")
                .on_hover_text("Smash = Blender × 0.4 (20 % vs 8 % ranges)")
                .clicked()
            {
                *spec = blender_to_smash_specular(blender).clamp(0.0, 1.0);
                changed = true;
            }
        });
        ui.data_mut(|d| d.insert_temp(id.with("bl"), blender));
    }
    if let Some(rough) = rough {
        ui.horizontal(|ui| {
            ui.label("Roughness");
            if ui
                .button("square")
                .on_hover_text("r -> r²: from a renderer that does not square roughness")
                .clicked()
            {
                *rough = roughness_squared(*rough);
                changed = true;
            }
            if ui.button("square root").on_hover_text("r -> √r").clicked() {
                *rough = roughness_sqrt(*rough);
                changed = true;
            }
        });
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converters_match_the_guide_and_invert() {
        // IOR 1.5 → F0 0.04 → PRM specular 0.2.
        assert!((ior_to_prm_specular(1.5) - 0.2).abs() < 1e-6);
        assert!((prm_specular_to_ior(0.2) - 1.5).abs() < 1e-4);
        assert!((blender_to_smash_specular(0.5) - 0.2).abs() < 1e-6);
        assert!((smash_to_blender_specular(0.2) - 0.5).abs() < 1e-6);
        assert!((roughness_sqrt(roughness_squared(0.3)) - 0.3).abs() < 1e-6);
    }
}
