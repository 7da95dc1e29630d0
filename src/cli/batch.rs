//! `render`'s input list: directory expansion, `--shard I/N` and `--manifest FILE.jsonl`.
//!
//! The list is every model found, sorted by path, without duplicates; shard `I` of `N`
//! (0-based, like Kubernetes' `JOB_COMPLETION_INDEX`) is the contiguous slice
//! `[I·len/N, (I+1)·len/N)`, so N processes on N machines together render each input once and
//! the slices depend only on the input list. The manifest has one JSON line per input of the
//! slice: `{"input","output","status":"ok"|"error","error","ms"}`, written as each input
//! finishes (a killed run keeps the lines of the inputs it did).
use super::error::CliError;
use std::io::Write;
use std::path::{Path, PathBuf};

/// One model to render: where it was found (for the output name) and its path.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Input {
    pub path: PathBuf,
    pub root: Option<PathBuf>,
}

/// An input that failed before rendering (a path that does not exist, an unreadable folder).
pub type Failed = (PathBuf, String);

/// Whether the command line names one model (a file or a model folder), not a search.
pub fn is_single(inputs: &[PathBuf]) -> bool {
    match inputs {
        [] => true,
        [p] => {
            !p.is_dir()
                || crate::load::model_folder::is_model_folder(p)
                || crate::load::model_folder::lacks_mesh_file(p)
        }
        _ => false,
    }
}

/// Expands directories into the models below them; sorted, duplicates removed.
pub fn expand(args: &[PathBuf]) -> (Vec<Input>, Vec<Failed>) {
    let mut inputs = Vec::new();
    let mut failed = Vec::new();
    for p in args {
        let is_search = p.is_dir()
            && !crate::load::model_folder::is_model_folder(p)
            && !crate::load::model_folder::lacks_mesh_file(p);
        if !is_search {
            inputs.push(Input {
                path: p.clone(),
                root: None,
            });
            continue;
        }
        match crate::load::find_models(p) {
            Ok(found) => inputs.extend(found.into_iter().map(|f| Input {
                path: f,
                root: Some(p.clone()),
            })),
            Err(e) => failed.push((p.clone(), e.to_string())),
        }
    }
    inputs.sort_by(|a, b| a.path.cmp(&b.path));
    inputs.dedup_by(|a, b| a.path == b.path);
    (inputs, failed)
}

/// `I/N` with `0 ≤ I < N`. A clap value parser: clap prints the `String` as the argument's error.
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("'{s}': expected I/N with 0 <= I < N (e.g. 0/4; I is 0-based)");
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

/// Shard `i` of `n` of a sorted list (see the module docs).
pub fn shard<T>(items: Vec<T>, (i, n): (usize, usize)) -> Vec<T> {
    let len = items.len();
    let (start, end) = (i * len / n, (i + 1) * len / n);
    items
        .into_iter()
        .enumerate()
        .filter(|(k, _)| (start..end).contains(k))
        .map(|(_, t)| t)
        .collect()
}

/// One manifest line.
#[derive(Debug, serde::Serialize)]
pub struct Record<'a> {
    pub input: &'a Path,
    pub output: Option<&'a Path>,
    pub status: &'static str,
    pub error: Option<String>,
    pub ms: u64,
}

/// The `--manifest` file (or nothing).
pub struct Manifest {
    file: Option<(PathBuf, std::fs::File)>,
}

impl Manifest {
    pub fn create(path: Option<&Path>) -> Result<Self, CliError> {
        let file = match path {
            None => None,
            Some(p) => {
                let err = |source| CliError::Manifest {
                    path: p.to_path_buf(),
                    source,
                };
                if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
                    std::fs::create_dir_all(dir).map_err(err)?;
                }
                Some((p.to_path_buf(), std::fs::File::create(p).map_err(err)?))
            }
        };
        Ok(Manifest { file })
    }

    pub fn write(&mut self, r: &Record) -> Result<(), CliError> {
        let Some((path, f)) = &mut self.file else {
            return Ok(());
        };
        let line = serde_json::to_string(r).map_err(|e| CliError::Manifest {
            path: path.clone(),
            source: e.into(),
        })?;
        writeln!(f, "{line}")
            .and_then(|()| f.flush())
            .map_err(|source| CliError::Manifest {
                path: path.clone(),
                source,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_cover_the_list_once_in_order() {
        let items: Vec<u32> = (0..10).collect();
        let mut all = Vec::new();
        for i in 0..4 {
            all.extend(shard(items.clone(), (i, 4)));
        }
        assert_eq!(all, items);
        let holding: Vec<usize> = (0..4)
            .filter(|&i| !shard(vec![1], (i, 4)).is_empty())
            .collect();
        assert_eq!(
            holding.len(),
            1,
            "one input is in exactly one of four shards"
        );
        assert_eq!(parse_shard("2/4"), Ok((2, 4)));
        for bad in ["4/4", "1/0", "a/2", "3"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }
}
