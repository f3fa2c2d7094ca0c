//! The streams a monitor reads, each on a thread of its own that hands its bytes over a
//! channel: the monitor waits on the channel with a timeout, so a sensor that stops sending
//! is noticed and said, and never blocks it.
//!
//! - `-`: standard input, to its end;
//! - a file: read to its end, or with `follow`, read as it grows (as `tail -f`), from the
//!   byte a resumed shift stopped at;
//! - `udp://HOST:PORT`: datagrams received on that address, each ending a line; an empty
//!   datagram ends the stream (what `harness simulate --stream udp://…` sends last);
//! - `serial:///dev/ttyUSB0?baud=115200`: a serial port (8 data bits, no parity, one stop
//!   bit), opened again when it goes away (a cable pulled).

use std::io::{Read, Seek};
use std::path::PathBuf;
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::time::Duration;

/// Where a stream comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SourceSpec {
    Stdin,
    File { path: PathBuf, follow: bool },
    Udp { address: String },
    Serial { path: String, baud: u32 },
}

/// The serial ports' usual rate of loggers, when the address gives none.
pub const DEFAULT_BAUD: u32 = 115_200;

impl SourceSpec {
    /// `-`, a file, `udp://HOST:PORT` or `serial://PATH?baud=N`.
    ///
    /// # Errors
    /// A sentence saying what is wrong with the address.
    pub fn parse(text: &str, follow: bool) -> Result<SourceSpec, String> {
        if text == "-" {
            return Ok(SourceSpec::Stdin);
        }
        if let Some(address) = text.strip_prefix("udp://") {
            if address
                .rsplit_once(':')
                .is_none_or(|(_, port)| port.parse::<u16>().is_err())
            {
                return Err(format!("\"{text}\" is not a UDP address: write udp://HOST:PORT, e.g. udp://0.0.0.0:5005"));
            }
            return Ok(SourceSpec::Udp {
                address: address.to_string(),
            });
        }
        if let Some(rest) = text.strip_prefix("serial://") {
            let (path, query) = rest.split_once('?').unwrap_or((rest, ""));
            let mut baud = DEFAULT_BAUD;
            for pair in query.split('&').filter(|pair| !pair.is_empty()) {
                match pair.split_once('=') {
                    Some(("baud", value)) => {
                        baud = value.parse().ok().filter(|&baud| baud > 0).ok_or_else(|| {
                            format!("\"{value}\" is not a baud rate (a whole number, e.g. 115200)")
                        })?;
                    }
                    _ => {
                        return Err(format!(
                        "\"{pair}\" in \"{text}\" is not a serial port's setting: only baud=N is"
                    ))
                    }
                }
            }
            if path.is_empty() {
                return Err(format!(
                    "\"{text}\" names no serial port: write serial:///dev/ttyUSB0?baud=115200"
                ));
            }
            return Ok(SourceSpec::Serial {
                path: path.to_string(),
                baud,
            });
        }
        if let Some((scheme, _)) = text.split_once("://") {
            return Err(format!(
                "\"{scheme}://\" is not a stream this monitor reads: give -, a file, udp://HOST:PORT or serial://PATH"
            ));
        }
        Ok(SourceSpec::File {
            path: PathBuf::from(text),
            follow,
        })
    }

    /// Whether the stream can be read again from a byte (a file): a resumed shift starts
    /// where its state says.
    pub fn is_file(&self) -> bool {
        matches!(self, SourceSpec::File { .. })
    }

    /// Whether the stream is live (its silence means a sensor that stopped), not a file read
    /// to its end.
    pub fn is_live(&self) -> bool {
        !matches!(self, SourceSpec::File { follow: false, .. })
    }

    /// How messages name it.
    pub fn describe(&self) -> String {
        match self {
            SourceSpec::Stdin => "standard input".to_string(),
            SourceSpec::File { path, .. } => path.display().to_string(),
            SourceSpec::Udp { address } => format!("udp://{address}"),
            SourceSpec::Serial { path, baud } => format!("serial://{path}?baud={baud}"),
        }
    }
}

/// What a source's thread hands over.
#[derive(Debug)]
pub enum Chunk {
    /// Bytes; `ends_line` when a line ends with them (a datagram's end).
    Data { bytes: Vec<u8>, ends_line: bool },
    /// Something worth saying that does not end the stream (a port reopened, a file
    /// truncated).
    Notice(String),
    /// A file truncated below the byte it was read to: it is read again from its start.
    Restarted,
    /// The stream ended.
    End,
    /// The stream cannot go on.
    Failed(String),
}

/// Why a stream could not be opened.
#[derive(Debug, thiserror::Error)]
pub enum SourceError {
    #[error("opening {what}")]
    Open {
        what: String,
        source: std::io::Error,
    },
}

/// How much a read takes at most.
const READ_BYTES: usize = 1 << 16;

/// How long a file being followed is left before it is looked at again.
const FOLLOW_POLL: Duration = Duration::from_millis(50);

/// A read of fewer bytes than this took all there was of a stream that trickles (a sensor
/// at 1000 Hz writes about 33 kB a second); a stream read as fast as it comes (a replay, a
/// file) brings more in one read and is read on at once.
const TRICKLE_BYTES: usize = 16 << 10;

/// The pause after a read of a trickling stream: a sensor that writes each sample as it
/// comes would otherwise wake the monitor a thousand times a second. Its bytes wait in the pipe's or socket's buffer meanwhile (a serial
/// port's is smaller: see [`serial_pause`]), and the updates, once a second, are late by at
/// most this.
const TRICKLE_PAUSE: Duration = Duration::from_millis(50);

/// The pause after a datagram: shorter than a pipe's, as a socket's buffer holds some 200
/// small datagrams (a sender of one a sample at 1000 Hz fills a fifth of it meanwhile).
const DATAGRAM_PAUSE: Duration = Duration::from_millis(20);

/// The pause for a serial port at `baud`: at most the time it takes to bring 1 KiB (a
/// quarter of the kernel's 4 KiB buffer of a terminal line), at 10 bits a byte.
fn serial_pause(baud: u32) -> Duration {
    TRICKLE_PAUSE.min(Duration::from_secs_f64(1024.0 * 10.0 / f64::from(baud)))
}

/// Starts reading `spec` (a file from byte `start`) on a thread of its own.
///
/// # Errors
/// [`SourceError::Open`] when a file cannot be opened or a UDP address bound; a serial port
/// that is not there yet is waited for, and said.
pub fn start(spec: &SourceSpec, start: u64) -> Result<Receiver<Chunk>, SourceError> {
    let (sender, receiver) = sync_channel(64);
    let open = |what: String| move |source| SourceError::Open { what, source };
    match spec.clone() {
        SourceSpec::Stdin => {
            std::thread::spawn(move || read_to_end(std::io::stdin().lock(), &sender));
        }
        SourceSpec::File { path, follow } => {
            let mut file = std::fs::File::open(&path).map_err(open(path.display().to_string()))?;
            file.seek(std::io::SeekFrom::Start(start))
                .map_err(open(path.display().to_string()))?;
            std::thread::spawn(move || {
                if follow {
                    follow_file(file, &path, start, &sender);
                } else {
                    read_to_end(file, &sender);
                }
            });
        }
        SourceSpec::Udp { address } => {
            let socket =
                std::net::UdpSocket::bind(&address).map_err(open(format!("udp://{address}")))?;
            socket
                .set_read_timeout(Some(Duration::from_millis(200)))
                .map_err(open(format!("udp://{address}")))?;
            std::thread::spawn(move || receive_datagrams(&socket, &sender));
        }
        SourceSpec::Serial { path, baud } => {
            std::thread::spawn(move || read_serial(&path, baud, &sender));
        }
    }
    Ok(receiver)
}

/// Sends a chunk; `false` when the monitor has stopped listening.
fn send(sender: &SyncSender<Chunk>, chunk: Chunk) -> bool {
    sender.send(chunk).is_ok()
}

/// An empty chunk: the source is there but nothing came, so that the monitor's clock can
/// tell a silence; `false` when the monitor has gone.
fn heartbeat(sender: &SyncSender<Chunk>) -> bool {
    send(
        sender,
        Chunk::Data {
            bytes: Vec::new(),
            ends_line: false,
        },
    )
}

/// Sends bytes read, then pauses when the read took all there was; `false` when the monitor
/// has stopped listening.
fn pass_on(sender: &SyncSender<Chunk>, bytes: &[u8], pause: Duration) -> bool {
    let chunk = Chunk::Data {
        bytes: bytes.to_vec(),
        ends_line: false,
    };
    if !send(sender, chunk) {
        return false;
    }
    if bytes.len() < TRICKLE_BYTES {
        std::thread::sleep(pause);
    }
    true
}

fn read_to_end(mut reader: impl Read, sender: &SyncSender<Chunk>) {
    let mut buffer = vec![0u8; READ_BYTES];
    loop {
        match reader.read(&mut buffer) {
            Ok(0) => {
                send(sender, Chunk::End);
                return;
            }
            Ok(count) => {
                if !pass_on(sender, &buffer[..count], TRICKLE_PAUSE) {
                    return;
                }
            }
            Err(error) if error.kind() == std::io::ErrorKind::Interrupted => {}
            Err(error) => {
                send(sender, Chunk::Failed(format!("reading: {error}")));
                return;
            }
        }
    }
}

fn follow_file(
    mut file: std::fs::File,
    path: &std::path::Path,
    start: u64,
    sender: &SyncSender<Chunk>,
) {
    let mut buffer = vec![0u8; READ_BYTES];
    let mut position = start;
    loop {
        match file.read(&mut buffer) {
            Ok(0) => {
                // A file cut shorter than what was read (rewritten from the start) is read
                // again from its start.
                if std::fs::metadata(path).is_ok_and(|metadata| metadata.len() < position) {
                    if file.seek(std::io::SeekFrom::Start(0)).is_err()
                        || !send(sender, Chunk::Restarted)
                    {
                        return;
                    }
                    position = 0;
                    continue;
                }
                std::thread::sleep(FOLLOW_POLL);
            }
            Ok(count) => {
                position += count as u64;
                if !pass_on(sender, &buffer[..count], TRICKLE_PAUSE) {
                    return;
                }
            }
            Err(error) if error.kind() == std::io::ErrorKind::Interrupted => {}
            Err(error) => {
                send(
                    sender,
                    Chunk::Failed(format!("reading {}: {error}", path.display())),
                );
                return;
            }
        }
    }
}

fn receive_datagrams(socket: &std::net::UdpSocket, sender: &SyncSender<Chunk>) {
    let mut buffer = vec![0u8; 65_536];
    loop {
        match socket.recv(&mut buffer) {
            Ok(0) => {
                send(sender, Chunk::End);
                return;
            }
            Ok(count) => {
                // After a pause, every datagram waiting is taken too: the thread wakes a few
                // times a second, not once a datagram. Each stays a chunk of its own, which
                // ends a line (a binary frame is never split by what ends a line).
                let mut datagrams = vec![buffer[..count].to_vec()];
                std::thread::sleep(DATAGRAM_PAUSE);
                let ended = take_waiting_datagrams(socket, &mut buffer, &mut datagrams);
                for bytes in datagrams {
                    let chunk = Chunk::Data {
                        bytes,
                        ends_line: true,
                    };
                    if !send(sender, chunk) {
                        return;
                    }
                }
                match ended {
                    Ok(false) => {}
                    Ok(true) => {
                        send(sender, Chunk::End);
                        return;
                    }
                    Err(error) => {
                        send(sender, Chunk::Failed(format!("receiving: {error}")));
                        return;
                    }
                }
            }
            Err(error)
                if matches!(
                    error.kind(),
                    std::io::ErrorKind::WouldBlock
                        | std::io::ErrorKind::TimedOut
                        | std::io::ErrorKind::Interrupted
                ) =>
            {
                // Nothing came: the monitor's own clock says when that is a silence. A
                // closed channel ends this thread.
                if !heartbeat(sender) {
                    return;
                }
            }
            Err(error) => {
                send(sender, Chunk::Failed(format!("receiving: {error}")));
                return;
            }
        }
    }
}

/// Takes every datagram already waiting on `socket` into `datagrams`; `true` when an empty
/// one (the stream's end) came.
fn take_waiting_datagrams(
    socket: &std::net::UdpSocket,
    buffer: &mut [u8],
    datagrams: &mut Vec<Vec<u8>>,
) -> std::io::Result<bool> {
    socket.set_nonblocking(true)?;
    let taken = loop {
        match socket.recv(buffer) {
            Ok(0) => break Ok(true),
            Ok(count) => datagrams.push(buffer[..count].to_vec()),
            Err(error) if error.kind() == std::io::ErrorKind::WouldBlock => break Ok(false),
            Err(error) if error.kind() == std::io::ErrorKind::Interrupted => {}
            Err(error) => break Err(error),
        }
    };
    socket.set_nonblocking(false)?;
    taken
}

fn read_serial(path: &str, baud: u32, sender: &SyncSender<Chunk>) {
    let mut buffer = vec![0u8; READ_BYTES];
    let mut said_missing = false;
    loop {
        let port = serialport::new(path, baud)
            .data_bits(serialport::DataBits::Eight)
            .parity(serialport::Parity::None)
            .stop_bits(serialport::StopBits::One)
            .timeout(Duration::from_millis(200))
            .open();
        let mut port = match port {
            Ok(port) => {
                said_missing = false;
                port
            }
            Err(error) => {
                if !said_missing {
                    said_missing = true;
                    let notice = format!("the serial port {path} cannot be opened ({error}): trying again every second");
                    if !send(sender, Chunk::Notice(notice)) {
                        return;
                    }
                }
                std::thread::sleep(Duration::from_secs(1));
                if !heartbeat(sender) {
                    return;
                }
                continue;
            }
        };
        loop {
            match port.read(&mut buffer) {
                Ok(0) => {}
                Ok(count) => {
                    if !pass_on(sender, &buffer[..count], serial_pause(baud)) {
                        return;
                    }
                }
                Err(error)
                    if matches!(
                        error.kind(),
                        std::io::ErrorKind::TimedOut | std::io::ErrorKind::Interrupted
                    ) =>
                {
                    if !heartbeat(sender) {
                        return;
                    }
                }
                Err(error) => {
                    let notice =
                        format!("the serial port {path} failed ({error}): opening it again");
                    if !send(sender, Chunk::Notice(notice)) {
                        return;
                    }
                    break;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn addresses_are_read_or_refused_with_the_form_to_write() {
        assert_eq!(SourceSpec::parse("-", false).unwrap(), SourceSpec::Stdin);
        assert_eq!(
            SourceSpec::parse("udp://0.0.0.0:5005", false).unwrap(),
            SourceSpec::Udp {
                address: "0.0.0.0:5005".into()
            }
        );
        assert_eq!(
            SourceSpec::parse("serial:///dev/ttyUSB0?baud=9600", false).unwrap(),
            SourceSpec::Serial {
                path: "/dev/ttyUSB0".into(),
                baud: 9600
            }
        );
        assert_eq!(
            SourceSpec::parse("serial:///dev/ttyS1", false).unwrap(),
            SourceSpec::Serial {
                path: "/dev/ttyS1".into(),
                baud: DEFAULT_BAUD
            }
        );
        assert!(SourceSpec::parse("udp://host", false)
            .unwrap_err()
            .contains("udp://HOST:PORT"));
        assert!(SourceSpec::parse("serial:///dev/ttyS1?parity=odd", false).is_err());
        assert!(SourceSpec::parse("tcp://host:1", false)
            .unwrap_err()
            .contains("not a stream"));
        assert!(SourceSpec::parse("day.csv", true).unwrap().is_live());
        // A fast serial line is read often enough not to fill its kernel buffer.
        assert_eq!(serial_pause(115_200), TRICKLE_PAUSE);
        assert!(serial_pause(921_600) < Duration::from_millis(12));
        assert!(!SourceSpec::parse("day.csv", false).unwrap().is_live());
    }
}
