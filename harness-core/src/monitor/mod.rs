//! A shift watched live: samples arrive from a stream (standard input, a file being written,
//! UDP datagrams, a serial port), are evaluated by the accumulator `assess` uses, and every
//! second the running figures, the dose so far and its projection to the shift's end are
//! said, with a warning when a projection crosses a value.
//!
//! - [`frames`]: a stream's lines (or binary frames) as frames of samples in m/s²;
//! - [`dose`]: an axis's dose so far, its projection and the time to a value;
//! - [`alerts`]: when a dose crosses a value;
//! - [`shift`]: the shift's evaluation, its updates, warnings, totals and saved state;
//! - [`session`]: one session from the source's first byte to its end;
//! - [`checkpoint`]: the saved state on disk, written atomically;
//! - [`sources`]: the streams, read on threads of their own so that a silent sensor never
//!   blocks the monitor;
//! - [`sender`]: a live stream of samples as `monitor` reads one (`simulate --stream`);
//! - [`dashboard`]: the page a cab tablet shows, updated live by server-sent events.

pub mod alerts;
pub mod checkpoint;
pub mod dashboard;
pub mod dose;
pub mod frames;
pub mod sender;
pub mod session;
pub mod shift;
pub mod sources;
