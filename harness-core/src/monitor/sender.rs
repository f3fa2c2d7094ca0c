//! A live stream of samples as `monitor` reads one: a header of the names with their units
//! (`az [m/s2]`), then one line per sample, `time` first, each number in
//! its shortest round-trip form (so that the receiver takes the very values sent), paced at
//! real time or a multiple of it. To standard output, or as UDP datagrams of whole lines,
//! each starting with the header (a datagram lost loses its lines, not the layout), and an
//! empty datagram at the end.

use std::io::Write;
use std::time::{Duration, Instant};

use crate::fmu::csv_output::format_number;

/// The largest datagram sent, bytes: below the Ethernet MTU, so that no datagram is split.
pub const DATAGRAM_BYTES: usize = 1400;

/// The pacing's tick: samples due within it are sent at once.
const PACING_TICK: Duration = Duration::from_millis(5);

enum Target {
    Stdout(std::io::BufWriter<std::io::Stdout>),
    Udp {
        socket: std::net::UdpSocket,
        datagram: Vec<u8>,
    },
}

/// A stream being sent.
pub struct StreamSender {
    target: Target,
    header: String,
    /// Times real time (0: as fast as it is read).
    speed: f64,
    started: Instant,
    first_time: Option<f64>,
    line: String,
}

impl StreamSender {
    /// A stream to `destination` (`-` or `udp://HOST:PORT`) of the columns `names` (each
    /// with its unit when known), paced at `speed` times real time (0: unpaced).
    ///
    /// # Errors
    /// A sentence when the destination is not one or cannot be reached.
    pub fn open(
        destination: &str,
        names: &[(String, Option<String>)],
        speed: f64,
    ) -> Result<StreamSender, String> {
        if !(speed.is_finite() && speed >= 0.0) {
            return Err(format!("--speed {speed} must be 0 (as fast as it is read) or a positive multiple of real time"));
        }
        let mut header = String::from("time");
        for (name, unit) in names {
            header.push(',');
            header.push_str(&name.replace([',', '\n', '\r'], "_"));
            if let Some(unit) = unit {
                header.push_str(&format!(" [{unit}]"));
            }
        }
        let target = if destination == "-" {
            Target::Stdout(std::io::BufWriter::with_capacity(
                1 << 16,
                std::io::stdout(),
            ))
        } else if let Some(address) = destination.strip_prefix("udp://") {
            let socket = std::net::UdpSocket::bind("0.0.0.0:0")
                .and_then(|socket| socket.connect(address).map(|()| socket))
                .map_err(|error| format!("--stream udp://{address}: {error}"))?;
            Target::Udp {
                socket,
                datagram: Vec::with_capacity(DATAGRAM_BYTES),
            }
        } else {
            return Err(format!(
                "--stream {destination}: a stream goes to - (standard output) or udp://HOST:PORT"
            ));
        };
        let mut sender = StreamSender {
            target,
            header,
            speed,
            started: Instant::now(),
            first_time: None,
            line: String::new(),
        };
        if let Target::Stdout(out) = &mut sender.target {
            writeln!(out, "{}", sender.header).map_err(gone)?;
        }
        Ok(sender)
    }

    /// Sends one sample, after waiting for its time when paced.
    ///
    /// # Errors
    /// A sentence when the stream's reader has gone.
    pub fn row(&mut self, time: f64, values: &[f64]) -> Result<(), String> {
        if self.speed > 0.0 {
            let first = *self.first_time.get_or_insert(time);
            let due = Duration::from_secs_f64(((time - first) / self.speed).max(0.0));
            let elapsed = self.started.elapsed();
            // Paced in ticks, as a sensor's gateway sends: what is due within a tick goes
            // out together, a sample early by at most a tick.
            if due > elapsed + PACING_TICK {
                self.flush()?;
                std::thread::sleep(due - elapsed);
            }
        }
        self.line.clear();
        self.line.push_str(&format_number(time));
        for value in values {
            self.line.push(',');
            self.line.push_str(&format_number(*value));
        }
        self.line.push('\n');
        match &mut self.target {
            Target::Stdout(out) => out.write_all(self.line.as_bytes()).map_err(gone),
            Target::Udp { socket, datagram } => {
                if datagram.len() + self.line.len() > DATAGRAM_BYTES && !datagram.is_empty() {
                    socket.send(datagram).map_err(gone)?;
                    datagram.clear();
                }
                if datagram.is_empty() {
                    datagram.extend_from_slice(self.header.as_bytes());
                    datagram.push(b'\n');
                }
                datagram.extend_from_slice(self.line.as_bytes());
                Ok(())
            }
        }
    }

    fn flush(&mut self) -> Result<(), String> {
        match &mut self.target {
            Target::Stdout(out) => out.flush().map_err(gone),
            Target::Udp { socket, datagram } => {
                if !datagram.is_empty() {
                    socket.send(datagram).map_err(gone)?;
                    datagram.clear();
                }
                Ok(())
            }
        }
    }

    /// Sends what is held and ends the stream (an empty datagram over UDP).
    ///
    /// # Errors
    /// As [`StreamSender::row`].
    pub fn finish(mut self) -> Result<(), String> {
        self.flush()?;
        if let Target::Udp { socket, .. } = &self.target {
            socket.send(&[]).map_err(gone)?;
        }
        Ok(())
    }
}

fn gone(error: std::io::Error) -> String {
    format!("the stream's reader has gone ({error})")
}
