//! Writing results: a result set is published all or nothing, one file atomically.
//!
//! **A result set** ([`publish`], [`write_all`]) is written into a fresh hidden folder
//! beside the output folder `NAME` (`.NAME.new-…`, in the same parent, so on the same file
//! system), every file synced to disk, its files' names relative to the output folder (a
//! name may hold sub-folders: `published/summary.json`). Only when the whole set is there
//! is it swapped in by renames of folders: the old folder (if any) is renamed to
//! `.NAME.old-…`, the new one to `NAME`, and the old one is then removed. So the output
//! folder holds the old set or the new one, never a mixture:
//!
//! - a failure or a stop request ([`publish`]'s `stop`) before the swap removes the staging
//!   folder and leaves the old set as it was;
//! - if the second rename fails, the old set is renamed back;
//! - signals are the caller's to defer around the call (the CLI records SIGINT, SIGTERM and
//!   SIGHUP while it publishes and asks `stop` between files; it then dies of the signal
//!   once the staging folder is gone); only a kill that cannot be caught (SIGKILL, power
//!   loss) can leave a `.NAME.new-…` folder behind, or, between the two renames, the old set
//!   in `.NAME.old-…` with no `NAME`.
//!
//! Because the output folder is replaced as a whole, it may hold only a result set: files
//! this simulator writes ([`RESULT_FILES`], the names of the set being published, and the
//! `.NAME.….tmp` leftovers of older versions), at the top or in a model's sub-folder
//! (`published/`, `intended/`). Anything else (another file, a folder named like a result
//! file, a symbolic link, …) is refused before anything is written, so that an `--out` that
//! names a folder with other contents never deletes them. An output folder reached through
//! a symbolic link is replaced at the link's target (the link stays); an existing output
//! folder keeps its permissions.
//!
//! **One file** ([`write_file`]) is written to a temporary file beside it, synced, then
//! renamed over it: only a regular file (or nothing) is ever replaced. A symbolic link to a
//! regular file is written through (its target is replaced, the link stays); folders,
//! FIFOs, sockets, devices, dangling links and links to any of these are refused. An
//! existing file keeps its permissions.

use std::io::Write;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::config::kind_of;
use crate::error::{SimError, SimErrorKind};
use crate::experiments::Model;
use crate::output::File;

/// The file names of a result set ([`crate::output::render`]'s names), at the top of the
/// output folder or in a model's sub-folder. A folder holding only these (and the set being
/// published) can be replaced; add a name here when `render` gains a file.
pub const RESULT_FILES: &[&str] = &[
    "summary.json",
    "survival.csv",
    "training.csv",
    "boxplot.svg",
    "trace.svg",
    "timeline.svg",
    "ablation.csv",
    "ablation.svg",
    "replay.html",
    "sweep.csv",
    "sweep.json",
    "heatmap.svg",
    "line.svg",
    "faults.csv",
    "faults-noise.svg",
    "faults-dropout.svg",
    "faults-stuck.svg",
    "faults-drift.svg",
    "relocation.csv",
    "sharing.csv",
    "paths.svg",
    "knowledge.svg",
];

/// The sub-folders a result set may hold: one per model (`published/`, `intended/`), as a
/// comparison of both models writes them.
pub const RESULT_FOLDERS: [&str; 2] = [Model::Published.name(), Model::Intended.name()];

fn io_err(msg: String) -> SimError {
    SimError::new(SimErrorKind::Io, msg)
}

fn io(what: String) -> impl FnOnce(std::io::Error) -> SimError {
    move |e| io_err(format!("{what}: {e}"))
}

/// A name unique to this process: `.{name}.{tag}-{pid}-{n}`.
fn sibling_name(name: &str, tag: &str) -> String {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    format!(".{name}.{tag}-{}-{n}", std::process::id())
}

/// Creates a fresh empty folder `.{name}.{tag}-…` in `parent` and returns its path.
fn fresh_folder(parent: &Path, name: &str, tag: &str) -> std::io::Result<PathBuf> {
    loop {
        let path = parent.join(sibling_name(name, tag));
        match std::fs::create_dir(&path) {
            Ok(()) => return Ok(path),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
            Err(e) => return Err(e),
        }
    }
}

/// A folder removed (with everything in it) when dropped, unless disarmed.
struct Scratch {
    path: PathBuf,
    armed: bool,
}

impl Scratch {
    fn new(path: PathBuf) -> Self {
        Scratch { path, armed: true }
    }

    fn disarm(&mut self) {
        self.armed = false;
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if self.armed {
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}

/// Folders created (outermost first) by [`create_parents`]; removed again, innermost first
/// and only while empty, when dropped unless disarmed.
struct Created {
    folders: Vec<PathBuf>,
    armed: bool,
}

impl Drop for Created {
    fn drop(&mut self) {
        if self.armed {
            for f in self.folders.iter().rev() {
                let _ = std::fs::remove_dir(f);
            }
        }
    }
}

/// Creates `dir` and its missing ancestors, remembering which it created.
fn create_parents(dir: &Path) -> std::io::Result<Created> {
    let mut missing = Vec::new();
    let mut p = dir;
    while !p.as_os_str().is_empty() && std::fs::symlink_metadata(p).is_err() {
        missing.push(p.to_path_buf());
        match p.parent() {
            Some(q) => p = q,
            None => break,
        }
    }
    missing.reverse();
    let mut created = Created {
        folders: Vec::new(),
        armed: true,
    };
    for f in missing {
        match std::fs::create_dir(&f) {
            Ok(()) => created.folders.push(f),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && f.is_dir() => {}
            Err(e) => return Err(e),
        }
    }
    Ok(created)
}

/// Whether `name` is a temporary file an older version of this writer left behind
/// (`.summary.json.XXXXXX.tmp`).
fn is_old_temp(name: &str) -> bool {
    name.strip_prefix('.')
        .and_then(|n| n.strip_suffix(".tmp"))
        .is_some_and(|n| {
            RESULT_FILES
                .iter()
                .any(|r| n.strip_prefix(r).is_some_and(|rest| rest.starts_with('.')))
        })
}

/// Checks that `dir` (an existing folder) holds nothing but a result set: see the module
/// docs. `extra` are the names of the set about to be published.
fn check_replaceable(dir: &Path, shown: &Path, extra: &[File]) -> Result<(), SimError> {
    fn scan(
        dir: &Path,
        prefix: &str,
        shown: &Path,
        extra: &[File],
        depth: usize,
    ) -> Result<(), SimError> {
        let entries = std::fs::read_dir(dir)
            .map_err(io(format!("cannot read output folder {}", shown.display())))?;
        for (count, entry) in entries.enumerate() {
            let entry =
                entry.map_err(io(format!("cannot read output folder {}", shown.display())))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let path = format!("{prefix}{name}");
            let kind = entry
                .file_type()
                .map_err(io(format!("cannot read output folder {}", shown.display())))?;
            let known_file = RESULT_FILES.contains(&name.as_str())
                || is_old_temp(&name)
                || extra.iter().any(|f| f.name == path);
            let known_folder = depth == 0
                && (RESULT_FOLDERS.contains(&name.as_str())
                    || extra
                        .iter()
                        .any(|f| f.name.starts_with(&format!("{path}/"))));
            let ok = if kind.is_file() {
                known_file
            } else if kind.is_dir() && known_folder {
                scan(&entry.path(), &format!("{path}/"), shown, extra, depth + 1)?;
                true
            } else {
                false
            };
            if count >= 10_000 {
                return Err(io_err(format!(
                    "output folder {} holds more than 10000 entries, more than a cogsis-sim result set: nothing was written",
                    shown.display()
                )));
            }
            if !ok {
                return Err(io_err(format!(
                    "output folder {} holds {path}, {}, which is not part of a cogsis-sim result set: nothing was written (a result set replaces the whole folder; remove it or choose another folder)",
                    shown.display(),
                    kind_of(kind),
                )));
            }
        }
        Ok(())
    }
    scan(dir, "", shown, extra, 0)
}

/// Where a result set for `dir` goes: the real folder (a symbolic link to a folder
/// resolved), its parent and its name; `None` for the folder if it does not exist yet.
struct Target {
    folder: Option<PathBuf>,
    parent: PathBuf,
    name: String,
}

fn target(dir: &Path) -> Result<Target, SimError> {
    let no_name = || {
        io_err(format!(
            "cannot publish into {}: it has no parent folder to stage the results in",
            dir.display()
        ))
    };
    match std::fs::metadata(dir) {
        Ok(meta) if meta.is_dir() => {
            let real = std::fs::canonicalize(dir)
                .map_err(io(format!("cannot read output folder {}", dir.display())))?;
            let parent = real.parent().ok_or_else(no_name)?.to_path_buf();
            let name = real
                .file_name()
                .ok_or_else(no_name)?
                .to_string_lossy()
                .into_owned();
            Ok(Target {
                folder: Some(real),
                parent,
                name,
            })
        }
        Ok(_) => Err(io_err(format!(
            "output folder {} is not a folder",
            dir.display()
        ))),
        Err(_) if std::fs::symlink_metadata(dir).is_ok() => Err(io_err(format!(
            "output folder {} is a symbolic link to nothing",
            dir.display()
        ))),
        Err(_) => {
            let name = match dir.components().next_back() {
                Some(Component::Normal(n)) => n.to_string_lossy().into_owned(),
                _ => return Err(no_name()),
            };
            let parent = match dir.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            Ok(Target {
                folder: None,
                parent,
                name,
            })
        }
    }
}

/// A result file's name as a relative path of plain components, or an error.
fn relative_name(name: &str) -> Result<&Path, SimError> {
    let p = Path::new(name);
    if name.is_empty() || !p.components().all(|c| matches!(c, Component::Normal(_))) {
        return Err(io_err(format!(
            "cannot write result file '{name}': not a plain relative name"
        )));
    }
    Ok(p)
}

fn new_file(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(0o644);
    }
    options.open(path)
}

fn sync_folder(path: &Path) {
    // Durability of the renames; not every platform or file system can sync a folder.
    if let Ok(f) = std::fs::File::open(path) {
        let _ = f.sync_all();
    }
}

/// Publishes `files` as the result set in `dir`, all or nothing (see the module docs);
/// `dir` and its missing ancestors are created. `stop` is asked before each file and
/// before the swap: once it says `true`, the staging folder is removed, the old set stays
/// and the call fails.
///
/// # Errors
/// [`SimErrorKind::Io`] naming the folder or file: `dir` is not a folder or holds more than
/// a result set, a file cannot be written, a rename fails, or `stop` said so.
pub fn publish(dir: &Path, files: &[File], stop: &dyn Fn() -> bool) -> Result<(), SimError> {
    let names = files
        .iter()
        .map(|f| relative_name(&f.name))
        .collect::<Result<Vec<_>, _>>()?;
    let t = target(dir)?;
    if let Some(folder) = &t.folder {
        check_replaceable(folder, dir, files)?;
    }
    let mut created = create_parents(&t.parent)
        .map_err(io(format!("cannot create output folder {}", dir.display())))?;
    let stopped = || {
        io_err(format!(
            "interrupted: nothing was written to {}",
            dir.display()
        ))
    };
    let stage_path = fresh_folder(&t.parent, &t.name, "new").map_err(io(format!(
        "cannot write to output folder {}",
        dir.display()
    )))?;
    let mut stage = Scratch::new(stage_path);
    if let Some(folder) = &t.folder
        && let Ok(meta) = std::fs::metadata(folder)
    {
        let _ = std::fs::set_permissions(&stage.path, meta.permissions());
    }
    for (f, name) in files.iter().zip(&names) {
        if stop() {
            return Err(stopped());
        }
        let path = stage.path.join(name);
        let shown = dir.join(name);
        if let Some(sub) = path.parent()
            && sub != stage.path
        {
            std::fs::create_dir_all(sub)
                .map_err(io(format!("cannot write {}", shown.display())))?;
        }
        let mut file = new_file(&path).map_err(io(format!("cannot write {}", shown.display())))?;
        file.write_all(&f.bytes)
            .and_then(|()| file.sync_all())
            .map_err(io(format!("cannot write {}", shown.display())))?;
    }
    sync_folder(&stage.path);
    if stop() {
        return Err(stopped());
    }
    let cannot_swap = |e: std::io::Error| {
        io_err(format!(
            "cannot publish the results in {}: {e}; the previous results are unchanged",
            dir.display()
        ))
    };
    match &t.folder {
        None => {
            std::fs::rename(&stage.path, t.parent.join(&t.name)).map_err(cannot_swap)?;
            stage.disarm();
            created.armed = false;
        }
        Some(folder) => {
            // An empty folder that the old set is renamed onto (a rename may replace an
            // empty folder), so that its name is fresh.
            let old = fresh_folder(&t.parent, &t.name, "old").map_err(cannot_swap)?;
            if let Err(e) = std::fs::rename(folder, &old) {
                let _ = std::fs::remove_dir(&old);
                return Err(cannot_swap(e));
            }
            if let Err(e) = std::fs::rename(&stage.path, folder) {
                let back = std::fs::rename(&old, folder);
                return Err(match back {
                    Ok(()) => cannot_swap(e),
                    Err(b) => io_err(format!(
                        "cannot publish the results in {}: {e}; the previous results are in {} ({b})",
                        dir.display(),
                        old.display()
                    )),
                });
            }
            stage.disarm();
            // The old set is gone from view; removing it is best effort.
            drop(Scratch::new(old));
        }
    }
    sync_folder(&t.parent);
    Ok(())
}

/// [`publish`] without a stop request.
///
/// # Errors
/// As [`publish`].
pub fn write_all(dir: &Path, files: &[File]) -> Result<(), SimError> {
    publish(dir, files, &|| false)
}

/// Checks, without leaving anything behind, that a result set can be published in `dir`:
/// it is a folder holding nothing but a result set, a file can be created in it and a
/// staging folder beside it; or it does not exist yet and its nearest existing ancestor is
/// a folder a file can be created in. Used before a long run so that a bad `--out` fails at
/// once.
///
/// # Errors
/// [`SimErrorKind::Io`] naming the folder.
pub fn check_writable(dir: &Path) -> Result<(), SimError> {
    let probe = |folder: &Path| {
        tempfile::Builder::new()
            .prefix(".cogsis-sim-probe.")
            .tempfile_in(folder)
            .map(drop)
            .map_err(|e| {
                io_err(format!(
                    "cannot write to output folder {}: {e}",
                    dir.display()
                ))
            })
    };
    let t = target(dir)?;
    if let Some(folder) = &t.folder {
        check_replaceable(folder, dir, &[])?;
        probe(folder)?;
        return tempfile::Builder::new()
            .prefix(".cogsis-sim-probe.")
            .tempdir_in(&t.parent)
            .map(drop)
            .map_err(|e| {
                io_err(format!(
                    "cannot write to output folder {}: cannot stage results in {}: {e}",
                    dir.display(),
                    t.parent.display()
                ))
            });
    }
    let mut ancestor = dir;
    while std::fs::symlink_metadata(ancestor).is_err() {
        match ancestor.parent() {
            Some(p) if !p.as_os_str().is_empty() => ancestor = p,
            _ => {
                ancestor = Path::new(".");
                break;
            }
        }
    }
    if !ancestor.is_dir() {
        return Err(io_err(format!(
            "cannot create output folder {}: {} is not a folder",
            dir.display(),
            ancestor.display()
        )));
    }
    probe(ancestor)
}

/// Writes one file atomically (a temporary file beside it, synced, then renamed over it):
/// see the module docs for what `path` may be.
///
/// # Errors
/// [`SimErrorKind::Io`] naming the path and, for a path that is not a regular file, what it
/// is.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    let refuse = |what: String| {
        io_err(format!(
            "cannot write {}: it is {what}, not a regular file; nothing was written",
            path.display()
        ))
    };
    let (target, permissions) = match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.is_file() => (path.to_path_buf(), Some(meta.permissions())),
        Ok(meta) if meta.file_type().is_symlink() => match std::fs::metadata(path) {
            Ok(to) if to.is_file() => (
                std::fs::canonicalize(path)
                    .map_err(io(format!("cannot write {}", path.display())))?,
                Some(to.permissions()),
            ),
            Ok(to) => {
                return Err(refuse(format!(
                    "a symbolic link to {}",
                    kind_of(to.file_type())
                )));
            }
            Err(_) => return Err(refuse("a symbolic link to nothing".into())),
        },
        Ok(meta) => return Err(refuse(kind_of(meta.file_type()).into())),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => (path.to_path_buf(), None),
        Err(e) => return Err(io_err(format!("cannot write {}: {e}", path.display()))),
    };
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| io_err(format!("{} is not a file name", path.display())))?;
    if !dir.is_dir() {
        return Err(io_err(format!(
            "cannot write {}: folder {} does not exist",
            path.display(),
            dir.display()
        )));
    }
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let cannot = |e: std::io::Error| io_err(format!("cannot write {}: {e}", path.display()));
    let mut tmp = builder.tempfile_in(&dir).map_err(cannot)?;
    tmp.write_all(bytes)
        .and_then(|()| tmp.as_file().sync_all())
        .map_err(cannot)?;
    if let Some(p) = permissions {
        tmp.as_file().set_permissions(p).map_err(cannot)?;
    }
    tmp.persist(&target).map_err(|e| cannot(e.error))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("cogsis-sim-files-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn file(name: &str, text: &str) -> File {
        File {
            name: name.into(),
            bytes: text.as_bytes().to_vec(),
        }
    }

    /// Every name in `dir`, recursively, with the contents of files.
    fn tree(dir: &Path) -> Vec<(String, String)> {
        let mut out = Vec::new();
        fn walk(d: &Path, prefix: &str, out: &mut Vec<(String, String)>) {
            for e in std::fs::read_dir(d).unwrap() {
                let e = e.unwrap();
                let name = format!("{prefix}{}", e.file_name().to_string_lossy());
                if e.file_type().unwrap().is_dir() {
                    out.push((format!("{name}/"), String::new()));
                    walk(&e.path(), &format!("{name}/"), out);
                } else {
                    out.push((name, std::fs::read_to_string(e.path()).unwrap_or_default()));
                }
            }
        }
        walk(dir, "", &mut out);
        out.sort();
        out
    }

    fn old_set(out: &Path) {
        write_all(
            out,
            &[file("summary.json", "old"), file("survival.csv", "old")],
        )
        .unwrap();
    }

    #[test]
    fn a_set_replaces_the_old_one_with_sub_folders() {
        let d = scratch("replace");
        let out = d.join("a").join("results");
        old_set(&out);
        write_all(
            &out,
            &[
                file("published/summary.json", "p"),
                file("intended/summary.json", "i"),
                file("trace.svg", "t"),
            ],
        )
        .unwrap();
        assert_eq!(
            tree(&d.join("a")),
            [
                ("results/".into(), String::new()),
                ("results/intended/".into(), String::new()),
                ("results/intended/summary.json".into(), "i".into()),
                ("results/published/".into(), String::new()),
                ("results/published/summary.json".into(), "p".into()),
                ("results/trace.svg".into(), "t".into()),
            ]
        );
        // ... and back to a flat set over the nested one.
        old_set(&out);
        assert_eq!(tree(&out).len(), 2);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_failure_while_staging_leaves_the_old_set_and_no_litter() {
        let d = scratch("fail");
        let out = d.join("results");
        old_set(&out);
        let before = tree(&d);
        // The third file cannot be created: its folder is a file of the same set.
        let err = write_all(
            &out,
            &[
                file("summary.json", "new"),
                file("boxplot.svg", "new"),
                file("summary.json/x", "new"),
            ],
        )
        .unwrap_err();
        assert!(err.to_string().contains("cannot write"), "{err}");
        assert_eq!(tree(&d), before);
        // A stop request after two files, and one just before the swap.
        for after in [2, 3] {
            let asked = std::cell::Cell::new(0);
            let err = publish(
                &out,
                &[
                    file("summary.json", "new"),
                    file("boxplot.svg", "new"),
                    file("trace.svg", "new"),
                ],
                &|| {
                    asked.set(asked.get() + 1);
                    asked.get() > after
                },
            )
            .unwrap_err();
            assert!(err.to_string().contains("interrupted"), "{err}");
            assert_eq!(tree(&d), before);
        }
        // A bad name is refused before anything is written.
        for bad in ["../x.json", "/etc/x", "", "a/../../b"] {
            assert!(write_all(&out, &[file(bad, "x")]).is_err(), "{bad}");
        }
        assert_eq!(tree(&d), before);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_folder_with_other_contents_is_refused() {
        let d = scratch("foreign");
        let out = d.join("results");
        old_set(&out);
        std::fs::create_dir(out.join("trace.svg")).unwrap();
        let before = tree(&d);
        let err = write_all(&out, &[file("trace.svg", "new")]).unwrap_err();
        assert!(
            err.to_string().contains("holds trace.svg, a folder"),
            "{err}"
        );
        assert!(check_writable(&out).is_err());
        assert_eq!(tree(&d), before);
        std::fs::remove_dir(out.join("trace.svg")).unwrap();
        std::fs::write(out.join("notes.txt"), "mine").unwrap();
        let err = check_writable(&out).unwrap_err();
        assert!(
            err.to_string().contains("notes.txt, a regular file"),
            "{err}"
        );
        assert!(write_all(&out, &[file("trace.svg", "new")]).is_err());
        assert_eq!(
            std::fs::read_to_string(out.join("notes.txt")).unwrap(),
            "mine"
        );
        // The old writer's leftovers and the set's own new names are fine.
        std::fs::remove_file(out.join("notes.txt")).unwrap();
        std::fs::write(out.join(".summary.json.Ab12Cd.tmp"), "x").unwrap();
        std::fs::create_dir(out.join("extra")).unwrap();
        std::fs::write(out.join("extra").join("new.json"), "x").unwrap();
        check_writable(&out).unwrap_err();
        write_all(&out, &[file("extra/new.json", "y")]).unwrap();
        assert_eq!(tree(&out).len(), 2);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn a_linked_folder_is_replaced_at_its_target_with_its_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let d = scratch("link");
        let real = d.join("real");
        old_set(&real);
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o750)).unwrap();
        std::os::unix::fs::symlink(&real, d.join("link")).unwrap();
        write_all(&d.join("link"), &[file("summary.json", "new")]).unwrap();
        assert!(
            std::fs::symlink_metadata(d.join("link"))
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(
            std::fs::read_to_string(real.join("summary.json")).unwrap(),
            "new"
        );
        assert_eq!(
            std::fs::metadata(&real).unwrap().permissions().mode() & 0o777,
            0o750
        );
        assert_eq!(tree(&d).len(), 3, "{:?}", tree(&d));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn one_file_replaces_only_a_regular_file() {
        use std::os::unix::fs::PermissionsExt;
        let d = scratch("one");
        let f = d.join("setup.json");
        write_file(&f, b"one").unwrap();
        std::fs::set_permissions(&f, std::fs::Permissions::from_mode(0o600)).unwrap();
        write_file(&f, b"two").unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"two");
        assert_eq!(
            std::fs::metadata(&f).unwrap().permissions().mode() & 0o777,
            0o600
        );
        // Through a link: the target is written, the link stays.
        let link = d.join("link.json");
        std::os::unix::fs::symlink(&f, &link).unwrap();
        write_file(&link, b"three").unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&f).unwrap(), b"three");
        // Refused: a folder, a link to a folder, a dangling link, a socket.
        let sub = d.join("sub");
        std::fs::create_dir(&sub).unwrap();
        let to_dir = d.join("to-dir");
        std::os::unix::fs::symlink(&sub, &to_dir).unwrap();
        let dangling = d.join("dangling");
        std::os::unix::fs::symlink(d.join("nothing"), &dangling).unwrap();
        let socket = d.join("socket");
        let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
        for (p, what) in [
            (&sub, "a folder"),
            (&to_dir, "a symbolic link to a folder"),
            (&dangling, "a symbolic link to nothing"),
            (&socket, "a socket"),
        ] {
            let e = write_file(p, b"x").unwrap_err().to_string();
            assert!(e.contains(what), "{e}");
        }
        assert!(
            std::fs::symlink_metadata(&dangling)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        {
            use std::os::unix::fs::FileTypeExt;
            assert!(
                std::fs::symlink_metadata(&socket)
                    .unwrap()
                    .file_type()
                    .is_socket()
            );
        }
        let _ = std::fs::remove_dir_all(&d);
    }
}
