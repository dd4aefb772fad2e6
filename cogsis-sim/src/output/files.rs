//! Writing result files atomically.
//!
//! Every file is rendered in memory first; then each is written to a temporary file in the
//! target folder, and only when all temporary files are complete are they renamed into place.
//! An interrupted or failed run therefore never leaves a half-written file, and a failure
//! before the renames leaves no file at all.

use std::io::Write;
use std::path::Path;

use crate::error::{SimError, SimErrorKind};
use crate::output::File;

/// Writes `files` into `dir` atomically (see the module doc), creating `dir` if needed. If
/// anything fails before the renames, nothing is left behind (a folder created here is
/// removed again).
///
/// # Errors
/// [`SimErrorKind::Io`] with a message naming the folder or file.
pub fn write_all(dir: &Path, files: &[File]) -> Result<(), SimError> {
    let io = |what: String| {
        move |e: std::io::Error| SimError::new(SimErrorKind::Io, format!("{what}: {e}"))
    };
    let existed = dir.exists();
    if existed && !dir.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!("output folder {} is not a folder", dir.display()),
        ));
    }
    std::fs::create_dir_all(dir)
        .map_err(io(format!("cannot create output folder {}", dir.display())))?;
    let staged: Result<Vec<_>, SimError> = files
        .iter()
        .map(|f| {
            // A name may hold a sub-folder ("published/summary.json").
            let target = dir.join(&f.name);
            let folder = target.parent().unwrap_or(dir);
            std::fs::create_dir_all(folder).map_err(io(format!(
                "cannot create output folder {}",
                folder.display()
            )))?;
            let leaf = target
                .file_name()
                .map_or_else(|| f.name.clone(), |n| n.to_string_lossy().into_owned());
            let prefix = format!(".{leaf}.");
            let mut builder = tempfile::Builder::new();
            builder.prefix(&prefix).suffix(".tmp");
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                builder.permissions(std::fs::Permissions::from_mode(0o644));
            }
            let mut tmp = builder.tempfile_in(folder).map_err(io(format!(
                "cannot write to output folder {}",
                dir.display()
            )))?;
            tmp.write_all(&f.bytes)
                .and_then(|()| tmp.as_file().sync_all())
                .map_err(io(format!("cannot write {}", dir.join(&f.name).display())))?;
            Ok((tmp, f))
        })
        .collect();
    let staged = match staged {
        Ok(s) => s,
        Err(e) => {
            if !existed {
                let _ = std::fs::remove_dir(dir);
            }
            return Err(e);
        }
    };
    for (tmp, f) in staged {
        let target = dir.join(&f.name);
        tmp.persist(&target).map_err(|e| {
            SimError::new(
                SimErrorKind::Io,
                format!("cannot write {}: {}", target.display(), e.error),
            )
        })?;
    }
    Ok(())
}

/// Checks, without leaving anything behind, that `dir` can be written: it is a folder (or
/// does not exist yet and its nearest existing ancestor is a folder) and a temporary file can
/// be created there. Used before a long run so that a bad `--out` fails at once.
///
/// # Errors
/// [`SimErrorKind::Io`] naming the folder.
pub fn check_writable(dir: &Path) -> Result<(), SimError> {
    let mut probe = dir;
    while !probe.exists() {
        match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => probe = p,
            _ => {
                probe = Path::new(".");
                break;
            }
        }
    }
    if !probe.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            if probe == dir {
                format!("output folder {} is not a folder", dir.display())
            } else {
                format!(
                    "cannot create output folder {}: {} is not a folder",
                    dir.display(),
                    probe.display()
                )
            },
        ));
    }
    tempfile::Builder::new()
        .prefix(".cogsis-sim-probe.")
        .tempfile_in(probe)
        .map(drop)
        .map_err(|e| {
            SimError::new(
                SimErrorKind::Io,
                format!("cannot write to output folder {}: {e}", dir.display()),
            )
        })
}

/// Writes one file atomically (temporary file in the same folder, then rename).
///
/// # Errors
/// [`SimErrorKind::Io`] naming the path.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| {
            SimError::new(
                SimErrorKind::Io,
                format!("{} is not a file name", path.display()),
            )
        })?;
    if !dir.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!(
                "cannot write {}: folder {} does not exist",
                path.display(),
                dir.display()
            ),
        ));
    }
    let files = [File {
        name,
        bytes: bytes.to_vec(),
    }];
    write_all(&dir, &files)
}
