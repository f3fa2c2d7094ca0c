//! Reading and unpacking an `.fmu` archive within limits.
//!
//! Every entry is checked before anything is written: an absolute path, a `..` component or
//! a symbolic link is refused, so nothing lands outside the unpacking folder. What is
//! decompressed is counted as it streams (the sizes in the archive's headers are not
//! trusted), and unpacking stops at the first limit of [`ArchiveLimits`] it meets: a zip bomb
//! costs at most those limits in time and disk, and the partly written folder is removed.

use std::fs::File;
use std::io::{self, Read, Write};
use std::path::{Component, Path};

use serde::Serialize;

use super::error::FmuError;

/// The name of the model description inside an FMU.
pub const MODEL_DESCRIPTION: &str = "modelDescription.xml";

/// A mebibyte, the unit of the size limits on the command line.
pub const MEBIBYTE: u64 = 1 << 20;

/// Bounds on what an archive may unpack to. The defaults are far above any real FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
pub struct ArchiveLimits {
    /// Most entries (files and folders) in the archive.
    pub max_entries: usize,
    /// Most bytes of all entries together, decompressed; for an SSP system, of its archive
    /// and all its FMUs together.
    pub max_total_bytes: u64,
    /// Most bytes of `modelDescription.xml`, which is read into memory.
    pub max_description_bytes: u64,
    /// Largest ratio of decompressed to compressed size for an entry that unpacks to more
    /// than [`RATIO_EXEMPT_BYTES`] (deflate reaches about 1000 on zeros; binaries and XML
    /// stay well below 100).
    pub max_compression_ratio: u64,
    /// Most bytes of an SSP text file (a `.ssd` or `.ssv`), which is read into memory.
    pub max_ssp_text_bytes: u64,
    /// Deepest nesting of elements in an SSP text file.
    pub max_ssp_depth: usize,
    /// Most elements in an SSP text file.
    pub max_ssp_elements: usize,
    /// Most components of an SSP system.
    pub max_ssp_components: usize,
    /// Most parameter bindings of an SSP system, over all its components.
    pub max_ssp_bindings: usize,
    /// Most parameter values of an SSP system, over all its components and bindings (a
    /// parameter file that many bindings name counts once for each).
    pub max_ssp_parameters: usize,
}

/// Entries that unpack to at most this many bytes are not held to the compression ratio.
pub const RATIO_EXEMPT_BYTES: u64 = MEBIBYTE;

impl Default for ArchiveLimits {
    fn default() -> Self {
        ArchiveLimits {
            max_entries: 10_000,
            max_total_bytes: 4096 * MEBIBYTE,
            max_description_bytes: 256 * MEBIBYTE,
            max_compression_ratio: 200,
            max_ssp_text_bytes: 16 * MEBIBYTE,
            max_ssp_depth: 64,
            max_ssp_elements: 1_000_000,
            max_ssp_components: 1000,
            max_ssp_bindings: 10_000,
            max_ssp_parameters: 100_000,
        }
    }
}

/// Opens `path` as a zip archive and checks the name of every entry.
pub(super) fn open_checked(
    path: &Path,
    limits: &ArchiveLimits,
) -> Result<zip::ZipArchive<File>, FmuError> {
    let file = File::open(path).map_err(|error| FmuError::Io {
        path: path.to_path_buf(),
        reason: error.to_string(),
    })?;
    let mut archive = zip::ZipArchive::new(file).map_err(|error| FmuError::NotAZip {
        path: path.to_path_buf(),
        reason: error.to_string(),
    })?;
    if archive.len() > limits.max_entries {
        return Err(FmuError::LimitExceeded {
            path: path.to_path_buf(),
            what: format!(
                "the archive has {} entries, more than the limit of {}",
                archive.len(),
                limits.max_entries
            ),
        });
    }
    for index in 0..archive.len() {
        let entry = raw_entry(path, &mut archive, index)?;
        check_entry_name(path, entry.name(), entry.is_symlink())?;
    }
    Ok(archive)
}

/// Entry `index` of the archive at `path`, as stored (not decompressed).
fn raw_entry<'a>(
    path: &Path,
    archive: &'a mut zip::ZipArchive<File>,
    index: usize,
) -> Result<zip::read::ZipFile<'a, File>, FmuError> {
    archive
        .by_index_raw(index)
        .map_err(|error| FmuError::NotAZip {
            path: path.to_path_buf(),
            reason: error.to_string(),
        })
}

/// Refuses an entry that would be written outside the unpacking folder.
fn check_entry_name(path: &Path, name: &str, is_symlink: bool) -> Result<(), FmuError> {
    let unsafe_entry = |reason| FmuError::UnsafeEntry {
        path: path.to_path_buf(),
        entry: name.to_string(),
        reason,
    };
    let entry_path = Path::new(name);
    if name.starts_with('/')
        || name.starts_with('\\')
        || entry_path.has_root()
        || name.contains(':')
    {
        return Err(unsafe_entry("an absolute path"));
    }
    if entry_path
        .components()
        .any(|component| component == Component::ParentDir)
        || name.split(['/', '\\']).any(|part| part == "..")
    {
        return Err(unsafe_entry("a \"..\" component"));
    }
    if is_symlink {
        return Err(unsafe_entry("a symbolic link"));
    }
    Ok(())
}

/// Reads the archive's model description, refusing one over the size limit.
pub(super) fn read_description(
    path: &Path,
    archive: &mut zip::ZipArchive<File>,
    limits: &ArchiveLimits,
) -> Result<String, FmuError> {
    let entry = archive
        .by_name(MODEL_DESCRIPTION)
        .map_err(|_| FmuError::NoModelDescription {
            path: path.to_path_buf(),
        })?;
    let mut bytes = Vec::new();
    let mut bounded = BoundedReader::new(entry, limits.max_description_bytes);
    bounded
        .read_to_end(&mut bytes)
        .map_err(|error| description_error(path, &bounded, error, limits))?;
    String::from_utf8(bytes).map_err(|error| FmuError::BadModelDescription {
        path: path.to_path_buf(),
        version: "2.0 or 3.0".into(),
        reason: format!("it is not UTF-8 text: {error}"),
    })
}

/// Reads a model description from an unpacked FMU folder, within the size limit.
pub(super) fn read_description_file(
    folder: &Path,
    limits: &ArchiveLimits,
) -> Result<String, FmuError> {
    let description_path = folder.join(MODEL_DESCRIPTION);
    let io_error = |error: io::Error| FmuError::Io {
        path: description_path.clone(),
        reason: error.to_string(),
    };
    let size = std::fs::metadata(&description_path)
        .map_err(io_error)?
        .len();
    if size > limits.max_description_bytes {
        return Err(FmuError::LimitExceeded {
            path: description_path.clone(),
            what: format!(
                "it is {} MiB, more than the limit of {} MiB for a model description",
                size / MEBIBYTE,
                limits.max_description_bytes / MEBIBYTE
            ),
        });
    }
    let bytes = std::fs::read(&description_path).map_err(io_error)?;
    String::from_utf8(bytes).map_err(|error| FmuError::BadModelDescription {
        path: folder.to_path_buf(),
        version: "2.0 or 3.0".into(),
        reason: format!("it is not UTF-8 text: {error}"),
    })
}

/// Unpacks every entry of the (checked) archive into `destination`, within the limits.
///
/// Entries are decompressed here from their raw bytes (stored or deflated, the two methods
/// FMUs use), so the ratio of bytes out to bytes in can be checked as they stream: a bomb is
/// stopped after a few MiB, not after the ratio times its whole compressed size. Each entry
/// must then match its CRC-32 and its declared size.
///
/// `already_unpacked` bytes of the same budget went to other archives before this one (a
/// system's archive and its other FMUs), so together they stay within
/// `limits.max_total_bytes`; returns the bytes this archive unpacked to.
pub(super) fn unpack(
    path: &Path,
    archive: &mut zip::ZipArchive<File>,
    destination: &Path,
    limits: &ArchiveLimits,
    already_unpacked: u64,
) -> Result<u64, FmuError> {
    let mut total = 0u64;
    for index in 0..archive.len() {
        let entry = raw_entry(path, archive, index)?;
        let name = entry.name().to_string();
        let target = destination.join(&name);
        let write_error = |error: io::Error| FmuError::Io {
            path: path.to_path_buf(),
            reason: format!("unpacking \"{name}\": {error}"),
        };
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(write_error)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(write_error)?;
        }
        let (method, expected_crc, declared_size) =
            (entry.compression(), entry.crc32(), entry.size());
        let compressed = CountingReader::new(entry);
        let remaining = limits
            .max_total_bytes
            .saturating_sub(already_unpacked)
            .saturating_sub(total);
        let mut file = File::create(&target).map_err(write_error)?;
        let outcome = match method {
            zip::CompressionMethod::Stored => {
                copy_bounded(compressed, &mut file, remaining, limits)
            }
            zip::CompressionMethod::Deflated => copy_bounded(
                flate2::bufread::DeflateDecoder::new(io::BufReader::with_capacity(
                    DECOMPRESSION_BUFFER_BYTES,
                    compressed,
                )),
                &mut file,
                remaining,
                limits,
            ),
            other => {
                return Err(FmuError::NotAZip {
                    path: path.to_path_buf(),
                    reason: format!(
                        "entry \"{name}\" uses the compression method {other}; \
                         an FMU's entries are stored or deflated"
                    ),
                })
            }
        };
        let (written, crc) =
            outcome.map_err(|fault| fault.into_error(path, &name, limits, already_unpacked))?;
        file.flush().map_err(write_error)?;
        if crc != expected_crc || written != declared_size {
            return Err(FmuError::NotAZip {
                path: path.to_path_buf(),
                reason: format!(
                    "entry \"{name}\" is corrupt: it unpacks to {written} bytes with CRC-32 \
                     {crc:08x}, its header says {declared_size} bytes and {expected_crc:08x}"
                ),
            });
        }
        total += written;
    }
    Ok(total)
}

/// The read-ahead of the deflate decoder over the raw bytes; it is counted as consumed, so
/// it makes the ratio check a little lenient at the start of an entry.
const DECOMPRESSION_BUFFER_BYTES: usize = 8 * 1024;

/// Why copying an entry stopped.
enum CopyFault {
    Io(io::Error),
    TotalLimit,
    Ratio,
}

impl CopyFault {
    fn into_error(
        self,
        path: &Path,
        name: &str,
        limits: &ArchiveLimits,
        already_unpacked: u64,
    ) -> FmuError {
        let what = match self {
            CopyFault::Io(error) => {
                return FmuError::Io {
                    path: path.to_path_buf(),
                    reason: format!("unpacking \"{name}\": {error}"),
                }
            }
            CopyFault::TotalLimit if already_unpacked == 0 => format!(
                "the archive unpacks to more than the limit of {} MiB (at \"{name}\")",
                limits.max_total_bytes / MEBIBYTE
            ),
            CopyFault::TotalLimit => format!(
                "the system's archives unpack to more than the limit of {} MiB together (at \
                 \"{name}\", after {:.1} MiB of the system's other archives)",
                limits.max_total_bytes / MEBIBYTE,
                already_unpacked as f64 / MEBIBYTE as f64
            ),
            CopyFault::Ratio => format!(
                "\"{name}\" unpacks to more than {} times its packed size (a zip bomb?)",
                limits.max_compression_ratio
            ),
        };
        FmuError::LimitExceeded {
            path: path.to_path_buf(),
            what,
        }
    }
}

/// Copies `reader` (the decompressed entry, whose raw bytes a [`CountingReader`] counts
/// through the shared counter) into `file`, checking the limits every block; returns the
/// bytes written and their CRC-32.
fn copy_bounded<R: Read + RawCount>(
    mut reader: R,
    file: &mut File,
    remaining: u64,
    limits: &ArchiveLimits,
) -> Result<(u64, u32), CopyFault> {
    let mut buffer = vec![0u8; 64 * 1024];
    let mut written = 0u64;
    let mut crc = flate2::Crc::new();
    loop {
        let count = match reader.read(&mut buffer) {
            Ok(0) => break,
            Ok(count) => count,
            Err(error) if error.kind() == io::ErrorKind::Interrupted => continue,
            Err(error) => return Err(CopyFault::Io(error)),
        };
        written += count as u64;
        if written > remaining {
            return Err(CopyFault::TotalLimit);
        }
        let raw = reader.raw_bytes_read().max(1);
        if written > RATIO_EXEMPT_BYTES && written / raw > limits.max_compression_ratio {
            return Err(CopyFault::Ratio);
        }
        crc.update(&buffer[..count]);
        file.write_all(&buffer[..count]).map_err(CopyFault::Io)?;
    }
    Ok((written, crc.sum()))
}

/// How many raw (compressed) bytes a reader has consumed so far.
trait RawCount {
    fn raw_bytes_read(&self) -> u64;
}

/// Counts the raw bytes read from an archive entry.
struct CountingReader<R> {
    inner: R,
    count: u64,
}

impl<R> CountingReader<R> {
    fn new(inner: R) -> Self {
        CountingReader { inner, count: 0 }
    }
}

impl<R: Read> Read for CountingReader<R> {
    fn read(&mut self, buffer: &mut [u8]) -> io::Result<usize> {
        let count = self.inner.read(buffer)?;
        self.count += count as u64;
        Ok(count)
    }
}

impl<R> RawCount for CountingReader<R> {
    fn raw_bytes_read(&self) -> u64 {
        self.count
    }
}

impl<R: Read> RawCount for flate2::bufread::DeflateDecoder<io::BufReader<CountingReader<R>>> {
    fn raw_bytes_read(&self) -> u64 {
        self.get_ref().get_ref().count
    }
}

/// The error of reading the model description: the size limit when the reader stopped at
/// it, else the I/O error.
fn description_error<R>(
    path: &Path,
    reader: &BoundedReader<R>,
    error: io::Error,
    limits: &ArchiveLimits,
) -> FmuError {
    if !reader.stopped_at_limit {
        return FmuError::Io {
            path: path.to_path_buf(),
            reason: format!("reading {MODEL_DESCRIPTION}: {error}"),
        };
    }
    FmuError::LimitExceeded {
        path: path.to_path_buf(),
        what: format!(
            "{MODEL_DESCRIPTION} unpacks to more than the limit of {} MiB for a model description",
            limits.max_description_bytes / MEBIBYTE
        ),
    }
}

/// A reader that fails once more than `limit` bytes have come through.
struct BoundedReader<R> {
    inner: R,
    limit: u64,
    read: u64,
    stopped_at_limit: bool,
}

impl<R> BoundedReader<R> {
    fn new(inner: R, limit: u64) -> Self {
        BoundedReader {
            inner,
            limit,
            read: 0,
            stopped_at_limit: false,
        }
    }
}

impl<R: Read> Read for BoundedReader<R> {
    fn read(&mut self, buffer: &mut [u8]) -> io::Result<usize> {
        let count = self.inner.read(buffer)?;
        self.read += count as u64;
        if self.read > self.limit {
            self.stopped_at_limit = true;
            return Err(io::Error::other("size limit reached"));
        }
        Ok(count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bounded_reader_passes_up_to_its_limit_and_stops_after() {
        let data = [7u8; 100];
        let mut exact = BoundedReader::new(&data[..], 100);
        let mut out = Vec::new();
        assert_eq!(exact.read_to_end(&mut out).unwrap(), 100);
        let mut short = BoundedReader::new(&data[..], 99);
        assert!(short.read_to_end(&mut Vec::new()).is_err());
        assert!(short.stopped_at_limit);
    }

    #[test]
    fn entry_names_outside_the_folder_are_refused() {
        let path = Path::new("x.fmu");
        for name in ["/etc/passwd", "\\x", "C:/x", "a/../../x", "..\\x"] {
            assert!(check_entry_name(path, name, false).is_err(), "{name}");
        }
        assert!(check_entry_name(path, "binaries/linux64/a.so", true).is_err());
        assert!(check_entry_name(path, "binaries/linux64/a.so", false).is_ok());
    }
}
