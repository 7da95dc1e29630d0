//! `smush-viewer matl export|import`: materials as ssbh_data_json JSON.
use crate::error::Error;
use crate::load::matl_json::{read_json_checked, write_json};
use crate::load::model_folder::MATL_FILE;
use crate::load::save::write_atomic;
use clap::Subcommand;
use ssbh_data::matl_data::MatlData;
use std::path::{Path, PathBuf};

#[derive(Subcommand, Debug, Clone)]
pub enum MatlCommand {
    /// model.numatb (or a model folder) → JSON.
    Export {
        /// A model.numatb or a model folder holding one.
        input: PathBuf,
        /// The JSON file to write.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// JSON → model.numatb, written atomically; the original is kept once as model.numatb.bak.
    Import {
        /// An ssbh_data_json material file.
        input: PathBuf,
        /// The model.numatb to write, or a model folder.
        #[arg(short, long)]
        output: PathBuf,
    },
}

fn numatb_path(p: &Path) -> PathBuf {
    if p.is_dir() {
        p.join(MATL_FILE)
    } else {
        p.to_path_buf()
    }
}

fn export(input: &Path, output: &Path) -> crate::Result<usize> {
    let path = numatb_path(input);
    let bytes = crate::limits::NUMATB.read(&path)?;
    let data = MatlData::read(&mut std::io::Cursor::new(bytes)).map_err(|e| {
        Error::file(
            &path,
            format!("cannot read: {}", crate::error_text::one_line(&e)),
        )
    })?;
    write_json(output, &data)?;
    Ok(data.entries.len())
}

fn import(input: &Path, output: &Path) -> crate::Result<usize> {
    let data = read_json_checked(input)?;
    let path = numatb_path(output);
    let mut buf = std::io::Cursor::new(Vec::new());
    data.write(&mut buf)
        .map_err(|e| Error::file(input, format!("cannot encode as numatb: {e}")))?;
    write_atomic(&path, &buf.into_inner())?;
    Ok(data.entries.len())
}

pub fn run(cmd: MatlCommand) -> i32 {
    let result = match &cmd {
        MatlCommand::Export { input, output } => export(input, output),
        MatlCommand::Import { input, output } => import(input, output),
    };
    match result {
        Ok(n) => {
            eprintln!("{n} material(s) written");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
