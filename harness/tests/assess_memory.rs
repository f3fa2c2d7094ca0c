//! `harness assess` rates a record in constant memory: ten times the samples cost no more
//! memory (a record held in memory would cost 32 bytes per row of four columns more).

#![cfg(target_os = "linux")]

use std::io::Write;
use std::process::Command;

/// Writes a four-column CSV of `rows` rows at 500 Hz.
fn write_record(path: &std::path::Path, rows: usize) {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    writeln!(file, "time,ax,ay,az").unwrap();
    for n in 0..rows {
        let t = n as f64 * 0.002;
        let value = (t * 11.0).sin();
        writeln!(file, "{t},{value},{},{}", -value, 0.5 * value).unwrap();
    }
}

/// Peak resident memory of `harness assess` on `path`, in KiB. The child is reaped by
/// `wait4`, which also reports its resource use.
#[allow(clippy::zombie_processes)]
fn peak_memory_kib(path: &std::path::Path) -> i64 {
    let child = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args([
            "assess",
            path.to_str().unwrap(),
            "--columns",
            "ax,ay,az",
            "--json",
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut status = 0;
    // SAFETY: an all-zero rusage is valid, and wait4 reaps exactly this child.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as i32, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as i32);
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0);
    usage.ru_maxrss
}

#[test]
fn ten_times_the_record_costs_no_more_memory() {
    let folder = tempfile::tempdir().unwrap();
    let small = folder.path().join("small.csv");
    let large = folder.path().join("large.csv");
    write_record(&small, 150_000);
    write_record(&large, 1_500_000);
    let small_kib = peak_memory_kib(&small);
    let large_kib = peak_memory_kib(&large);
    // Held in memory, the large record would need 1 350 000 × 32 B ≈ 42 000 KiB more.
    assert!(
        large_kib - small_kib < 8_000,
        "{small_kib} KiB for 150 000 rows, {large_kib} KiB for 1 500 000"
    );
}
