//! Reading a configuration file: only a regular file, of bounded size, as UTF-8 text.

use std::path::Path;

use super::{ConfigError, ConfigErrorKind, limits};

/// What kind of file system object `t` is, in words (`a folder`, `a FIFO`, …).
pub(crate) fn kind_of(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
    }
    if t.is_dir() {
        "a folder"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// The text of a configuration file: only a regular file (checked before it is opened, so
/// a FIFO without a writer cannot hang the read, and again on the open file), at most
/// [`limits::FILE_MAX_BYTES`] (also while reading, should it grow).
pub(super) fn read_config_text(path: &Path) -> Result<String, ConfigError> {
    use std::io::Read;
    let io = |msg: String| ConfigError::new(ConfigErrorKind::Io, msg);
    let cannot = |e: std::io::Error| io(format!("cannot read config {}: {e}", path.display()));
    let max = limits::FILE_MAX_BYTES;
    let check = |meta: &std::fs::Metadata| {
        if !meta.is_file() {
            return Err(io(format!(
                "cannot read config {}: it is {}, not a regular file",
                path.display(),
                kind_of(meta.file_type())
            )));
        }
        if meta.len() > max {
            return Err(io(format!(
                "cannot read config {}: it holds {} bytes, more than the {} bytes (1 MiB) a configuration may have",
                path.display(),
                meta.len(),
                max
            )));
        }
        Ok(())
    };
    check(&std::fs::metadata(path).map_err(cannot)?)?;
    let file = std::fs::File::open(path).map_err(cannot)?;
    check(&file.metadata().map_err(cannot)?)?;
    let mut bytes = Vec::new();
    file.take(max + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > max {
        return Err(io(format!(
            "cannot read config {}: it holds more than the {max} bytes (1 MiB) a configuration may have",
            path.display()
        )));
    }
    String::from_utf8(bytes).map_err(|_| {
        ConfigError::new(
            ConfigErrorKind::Parse,
            format!("invalid config {}: not UTF-8 text", path.display()),
        )
    })
}
