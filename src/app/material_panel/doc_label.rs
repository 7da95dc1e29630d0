//! A parameter's name as the panel shows it: the game's name, the documented meaning, and a
//! tooltip; weak when the program never reads it. Shared by the parameter rows and the
//! texture/state rows (a leaf, so neither imports the other).
use crate::scene::param_docs::ParamDoc;

/// The label of one parameter row.
pub(super) fn doc_label(
    ui: &mut egui::Ui,
    game: &str,
    doc: Option<ParamDoc>,
    used: bool,
) -> egui::Response {
    let text = match doc {
        Some(d) => format!("{game} · {}", d.name),
        None => game.to_string(),
    };
    let rich = if used {
        egui::RichText::new(text).strong()
    } else {
        egui::RichText::new(text).weak()
    };
    let r = ui.label(rich);
    let mut tip = doc
        .map(|d| d.tooltip.to_string())
        .unwrap_or_else(|| "No documented meaning.".into());
    if !used {
        tip.push_str("\nThe program never reads this parameter.");
    }
    r.on_hover_text(tip)
}
