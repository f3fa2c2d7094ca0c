//! Hostile archives: a zip bomb, an oversized model description and a model identifier that
//! is a path are refused quickly, by the `.fmu`'s name, and leave nothing behind.

mod common;

use std::io::Write;
use std::path::Path;
use std::process::Command;

const MEBIBYTE: usize = 1 << 20;

/// One entry of a hand-made archive: its name, method (0 stored, 8 deflated), raw bytes,
/// and the CRC-32 and size its headers declare.
struct RawEntry {
    name: String,
    method: u16,
    data: Vec<u8>,
    crc: u32,
    size: u32,
}

impl RawEntry {
    fn stored(name: &str, content: &[u8]) -> RawEntry {
        let mut crc = flate2::Crc::new();
        crc.update(content);
        RawEntry {
            name: name.to_string(),
            method: 0,
            data: content.to_vec(),
            crc: crc.sum(),
            size: content.len() as u32,
        }
    }

    /// A deflated entry of `mebibytes` MiB of `byte`, made by repeating the deflate blocks
    /// of one MiB (a fresh compressor's blocks refer to nothing before them) and closing the
    /// stream with an empty final block: a few KiB per GiB, written in milliseconds. Its CRC
    /// is not computed (a reader stops long before checking it) and its size is a lie.
    fn bomb(name: &str, byte: u8, mebibytes: usize) -> RawEntry {
        let mut encoder =
            flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::best());
        encoder.write_all(&vec![byte; MEBIBYTE]).unwrap();
        encoder.flush().unwrap();
        let block = encoder.get_ref().clone();
        let mut data = Vec::with_capacity(block.len() * mebibytes + 2);
        for _ in 0..mebibytes {
            data.extend_from_slice(&block);
        }
        data.extend_from_slice(&[0x03, 0x00]);
        RawEntry {
            name: name.to_string(),
            method: 8,
            data,
            crc: 0,
            size: u32::MAX - 1,
        }
    }
}

/// Writes a zip archive of `entries` with local headers, central directory and end record.
fn write_raw_zip(path: &Path, entries: &[RawEntry]) {
    let mut bytes = Vec::new();
    let mut central = Vec::new();
    for entry in entries {
        let offset = bytes.len() as u32;
        let name = entry.name.as_bytes();
        let common = |out: &mut Vec<u8>| {
            out.extend_from_slice(&20u16.to_le_bytes()); // version needed
            out.extend_from_slice(&0u16.to_le_bytes()); // flags
            out.extend_from_slice(&entry.method.to_le_bytes());
            out.extend_from_slice(&0u32.to_le_bytes()); // time and date
            out.extend_from_slice(&entry.crc.to_le_bytes());
            out.extend_from_slice(&(entry.data.len() as u32).to_le_bytes());
            out.extend_from_slice(&entry.size.to_le_bytes());
            out.extend_from_slice(&(name.len() as u16).to_le_bytes());
            out.extend_from_slice(&0u16.to_le_bytes()); // extra field length
        };
        bytes.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        common(&mut bytes);
        bytes.extend_from_slice(name);
        bytes.extend_from_slice(&entry.data);

        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes()); // version made by
        common(&mut central);
        central.extend_from_slice(&[0; 6]); // comment length, disk, internal attributes
        central.extend_from_slice(&0u32.to_le_bytes()); // external attributes
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name);
    }
    let central_offset = bytes.len() as u32;
    bytes.extend_from_slice(&central);
    bytes.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    bytes.extend_from_slice(&[0; 4]); // disk numbers
    bytes.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    bytes.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    bytes.extend_from_slice(&(central.len() as u32).to_le_bytes());
    bytes.extend_from_slice(&central_offset.to_le_bytes());
    bytes.extend_from_slice(&0u16.to_le_bytes()); // comment length
    std::fs::write(path, bytes).unwrap();
}

fn model_description() -> Vec<u8> {
    std::fs::read(common::workspace_root().join("modelDescription.xml")).unwrap()
}

/// Runs the harness with its temporary folder in `temporary`; returns (success, stderr).
fn harness_in(temporary: &Path, arguments: &[&str]) -> (bool, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .current_dir(common::workspace_root())
        .env("TMPDIR", temporary)
        .args(arguments)
        .output()
        .expect("running the harness binary");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_zip_bomb_is_stopped_early_and_leaves_nothing_behind() {
    let folder = tempfile::tempdir().unwrap();
    let temporary = tempfile::tempdir().unwrap();
    let bomb = folder.path().join("bomb.fmu");
    // 10 GiB of zeros beside a genuine description and binary name.
    write_raw_zip(
        &bomb,
        &[
            RawEntry::stored("modelDescription.xml", &model_description()),
            RawEntry::bomb("binaries/linux64/SeatHarvester.so", 0, 10 * 1024),
        ],
    );
    let archive_size = std::fs::metadata(&bomb).unwrap().len();
    assert!(archive_size < 20 * MEBIBYTE as u64, "{archive_size} bytes");

    // `info` reads only the description: it succeeds without unpacking anything.
    let bomb_text = bomb.to_str().unwrap();
    let (success, stderr) = harness_in(temporary.path(), &["info", bomb_text]);
    assert!(success, "{stderr}");
    assert!(common::entries_left(temporary.path()).is_empty());

    let started = std::time::Instant::now();
    let (success, stderr) = harness_in(
        temporary.path(),
        &["simulate", bomb_text, "--out", "/dev/null"],
    );
    assert!(!success);
    assert!(
        stderr.contains("bomb.fmu") && stderr.contains("zip bomb"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        common::entries_left(temporary.path()).is_empty(),
        "the unpacking folder is left"
    );
    // Not a timing assertion on the code's speed: a bomb unpacked to its end would take
    // minutes and fill the disk; stopping it takes a fraction of a second.
    assert!(started.elapsed().as_secs() < 60);
}

#[test]
fn the_total_unpacked_size_is_bounded_and_can_be_raised() {
    let folder = tempfile::tempdir().unwrap();
    let temporary = tempfile::tempdir().unwrap();
    let path = folder.path().join("large.fmu");
    // 3 MiB of incompressible-looking data in stored entries, under a 2 MiB limit.
    let noise: Vec<u8> = (0..3 * MEBIBYTE as u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8)
        .collect();
    write_raw_zip(
        &path,
        &[
            RawEntry::stored("modelDescription.xml", &model_description()),
            RawEntry::stored("resources/table.bin", &noise),
        ],
    );
    let text = path.to_str().unwrap();
    let (success, stderr) = harness_in(
        temporary.path(),
        &["simulate", text, "--max-unpacked-mib", "2"],
    );
    assert!(!success);
    assert!(
        stderr.contains("large.fmu") && stderr.contains("limit of 2 MiB"),
        "{stderr}"
    );
    assert!(common::entries_left(temporary.path()).is_empty());

    // Within a raised limit the archive unpacks, and fails only for its missing binary.
    let (success, stderr) = harness_in(
        temporary.path(),
        &["simulate", text, "--max-unpacked-mib", "8"],
    );
    assert!(!success);
    assert!(stderr.contains("no binary for this platform"), "{stderr}");
    assert!(common::entries_left(temporary.path()).is_empty());
}

#[test]
fn an_oversized_model_description_is_refused_before_it_is_read_whole() {
    let folder = tempfile::tempdir().unwrap();
    let temporary = tempfile::tempdir().unwrap();
    let path = folder.path().join("huge-description.fmu");
    // 3 GiB of spaces as the description, a few MiB on disk.
    write_raw_zip(
        &path,
        &[RawEntry::bomb("modelDescription.xml", b' ', 3 * 1024)],
    );
    let (success, stderr) = harness_in(
        temporary.path(),
        &[
            "info",
            path.to_str().unwrap(),
            "--max-description-mib",
            "16",
        ],
    );
    assert!(!success);
    assert!(
        stderr.contains("huge-description.fmu")
            && stderr.contains("limit of 16 MiB for a model description"),
        "{stderr}"
    );
    assert!(common::entries_left(temporary.path()).is_empty());
}

#[test]
fn too_many_entries_are_refused() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("many.fmu");
    let mut entries = vec![RawEntry::stored(
        "modelDescription.xml",
        &model_description(),
    )];
    entries.extend((0..50).map(|i| RawEntry::stored(&format!("resources/{i}.txt"), b"x")));
    write_raw_zip(&path, &entries);
    let (success, _, stderr) = common::harness(&[
        "info",
        path.to_str().unwrap(),
        "--max-archive-entries",
        "20",
    ]);
    assert!(!success);
    assert!(
        stderr.contains("many.fmu") && stderr.contains("51 entries"),
        "{stderr}"
    );
}

#[test]
fn a_model_identifier_that_is_a_path_is_refused() {
    let folder = tempfile::tempdir().unwrap();
    let description = String::from_utf8(model_description()).unwrap();
    for identifier in ["../../../../tmp/outside", "/usr/lib/libm", "a.b", "1model"] {
        let changed = description.replace(
            "modelIdentifier=\"SeatHarvester\"",
            &format!("modelIdentifier=\"{identifier}\""),
        );
        assert_ne!(changed, description);
        let path = folder.path().join("identifier.fmu");
        write_raw_zip(
            &path,
            &[RawEntry::stored("modelDescription.xml", changed.as_bytes())],
        );
        let (success, _, stderr) = common::harness(&["simulate", path.to_str().unwrap()]);
        assert!(!success, "{identifier}");
        assert!(
            stderr.contains("identifier.fmu") && stderr.contains("is not a C identifier"),
            "{identifier}: {stderr}"
        );
    }
}

#[test]
fn a_corrupt_entry_is_reported() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("corrupt.fmu");
    let mut entry = RawEntry::stored("resources/data.txt", b"some resource");
    entry.crc ^= 1;
    write_raw_zip(
        &path,
        &[
            RawEntry::stored("modelDescription.xml", &model_description()),
            entry,
        ],
    );
    let (success, _, stderr) = common::harness(&["simulate", path.to_str().unwrap()]);
    assert!(!success);
    assert!(
        stderr.contains("corrupt.fmu") && stderr.contains("\"resources/data.txt\" is corrupt"),
        "{stderr}"
    );
}
