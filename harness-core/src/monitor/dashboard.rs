//! The dashboard: one self-contained page (no external assets: its styles, script and
//! gauges are in it) and the events that update it, as server-sent events, served on the
//! address given (a cab tablet on the machine's network, or the loopback).
//!
//! - `GET /`: the page;
//! - `GET /events`: the stream of events: `history` first (the last minutes' trend and
//!   warnings), then `update` every second, `warning` as they come and `totals` at the end;
//!   each `data:` the JSON line `--json` prints for it;
//! - `GET /latest`: the last update as JSON.
//!
//! The monitor never waits for a browser: it publishes into a store every client reads from
//! at its own pace, and a client that falls behind by more than the store holds starts
//! again from the newest.

use std::collections::VecDeque;
use std::io::Write;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use serde::Serialize;

use super::shift::Event;

/// The page.
const PAGE: &str = include_str!("dashboard.html");

/// How many updates the trend holds (ten minutes at one a second).
pub const TREND_UPDATES: usize = 600;

/// How many events the store keeps for clients that are behind.
const KEPT_EVENTS: usize = 256;

/// How many browsers may follow the events at once.
pub const MAX_CLIENTS: usize = 16;

/// How often an idle event stream sends a comment, so that a closed client is noticed.
const KEEP_ALIVE: Duration = Duration::from_secs(10);

/// One point of the trend: the time and per axis the running r.m.s., then the projections.
#[derive(Debug, Clone, Serialize)]
struct TrendPoint {
    t: f64,
    running_rms: Vec<Option<f64>>,
    a8_projected: f64,
    vdv_projected: f64,
}

#[derive(Default)]
struct Store {
    /// Events as (number, SSE event name, JSON).
    events: VecDeque<(u64, &'static str, Arc<str>)>,
    next: u64,
    latest: Option<Arc<str>>,
    trend: VecDeque<TrendPoint>,
    axes: Vec<String>,
    warnings: VecDeque<Arc<str>>,
    ended: bool,
}

struct Shared {
    store: Mutex<Store>,
    changed: Condvar,
    stopping: AtomicBool,
    clients: AtomicUsize,
    title: String,
}

/// A dashboard being served.
pub struct Dashboard {
    shared: Arc<Shared>,
    server: Arc<tiny_http::Server>,
    address: SocketAddr,
}

impl Dashboard {
    /// Serves the dashboard on `address` (`127.0.0.1:8080`; port 0 takes a free one).
    ///
    /// # Errors
    /// A sentence when the address cannot be bound.
    pub fn serve(address: &str, title: &str) -> Result<Dashboard, String> {
        let server = tiny_http::Server::http(address)
            .map_err(|error| format!("serving the dashboard on {address}: {error}"))?;
        let bound = server
            .server_addr()
            .to_ip()
            .ok_or_else(|| format!("serving the dashboard on {address}: not an IP address"))?;
        let server = Arc::new(server);
        let shared = Arc::new(Shared {
            store: Mutex::new(Store::default()),
            changed: Condvar::new(),
            stopping: AtomicBool::new(false),
            clients: AtomicUsize::new(0),
            title: title.to_string(),
        });
        let (accepting, serving) = (Arc::clone(&server), Arc::clone(&shared));
        std::thread::spawn(move || {
            for request in accepting.incoming_requests() {
                if serving.stopping.load(Ordering::SeqCst) {
                    break;
                }
                answer(request, &serving);
            }
        });
        Ok(Dashboard {
            shared,
            server,
            address: bound,
        })
    }

    /// The address served, with the port the system chose for port 0.
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Publishes an event.
    pub fn publish(&self, event: &Event) {
        let Ok(json) = serde_json::to_string(event) else {
            return;
        };
        let mut store = lock(&self.shared.store);
        match event {
            Event::Update(update) => {
                if store.axes.is_empty() {
                    store.axes = update.axes.keys().cloned().collect();
                }
                let point = TrendPoint {
                    t: update.stream_time_s,
                    running_rms: store
                        .axes
                        .iter()
                        .map(|axis| {
                            update
                                .axes
                                .get(axis)
                                .and_then(|figures| figures.running_rms)
                        })
                        .collect(),
                    a8_projected: update.a8_projected,
                    vdv_projected: update.vdv_projected,
                };
                store.trend.push_back(point);
                if store.trend.len() > TREND_UPDATES {
                    store.trend.pop_front();
                }
                let json: Arc<str> = json.into();
                store.latest = Some(Arc::clone(&json));
                push(&mut store, "update", json);
            }
            Event::Warning(_) => {
                let json: Arc<str> = json.into();
                store.warnings.push_back(Arc::clone(&json));
                if store.warnings.len() > 20 {
                    store.warnings.pop_front();
                }
                push(&mut store, "warning", json);
            }
        }
        drop(store);
        self.shared.changed.notify_all();
    }

    /// Publishes the shift's totals (the JSON `--json` prints at the end).
    pub fn publish_totals(&self, json: String) {
        let mut store = lock(&self.shared.store);
        store.ended = true;
        push(&mut store, "totals", json.into());
        drop(store);
        self.shared.changed.notify_all();
    }
}

impl Drop for Dashboard {
    fn drop(&mut self) {
        self.shared.stopping.store(true, Ordering::SeqCst);
        self.shared.changed.notify_all();
        self.server.unblock();
    }
}

fn lock(store: &Mutex<Store>) -> std::sync::MutexGuard<'_, Store> {
    // A client thread that panicked leaves the store as it was between whole updates.
    store
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn push(store: &mut Store, name: &'static str, json: Arc<str>) {
    let number = store.next;
    store.next += 1;
    store.events.push_back((number, name, json));
    if store.events.len() > KEPT_EVENTS {
        store.events.pop_front();
    }
}

fn header(name: &str, value: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes())
        .unwrap_or_else(|()| unreachable!("the headers written here are valid"))
}

fn answer(request: tiny_http::Request, shared: &Arc<Shared>) {
    use tiny_http::{Method, Response};
    if *request.method() != Method::Get && *request.method() != Method::Head {
        let _ = request.respond(Response::from_string("only GET is served").with_status_code(405));
        return;
    }
    let path = request.url().split('?').next().unwrap_or("/").to_string();
    match path.as_str() {
        "/" | "/index.html" => {
            let page = PAGE.replace("{{TITLE}}", &html_escape(&shared.title));
            let response = Response::from_string(page)
                .with_header(header("Content-Type", "text/html; charset=utf-8"))
                .with_header(header("Cache-Control", "no-store"))
                .with_header(header(
                    "Content-Security-Policy",
                    "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; connect-src 'self'; img-src data:",
                ));
            let _ = request.respond(response);
        }
        "/latest" => {
            let latest = lock(&shared.store).latest.clone();
            let response = match latest {
                Some(json) => Response::from_string(json.to_string())
                    .with_header(header("Content-Type", "application/json")),
                None => Response::from_string("{}")
                    .with_header(header("Content-Type", "application/json")),
            };
            let _ = request.respond(response.with_header(header("Cache-Control", "no-store")));
        }
        "/events" => {
            if shared.clients.fetch_add(1, Ordering::SeqCst) >= MAX_CLIENTS {
                shared.clients.fetch_sub(1, Ordering::SeqCst);
                let _ = request.respond(
                    Response::from_string("too many dashboards are open").with_status_code(503),
                );
                return;
            }
            let shared = Arc::clone(shared);
            std::thread::spawn(move || {
                // Written straight to the connection, each event flushed as it comes (a
                // chunked response would hold them until a chunk filled); the body ends
                // when the connection closes.
                let mut reader = EventReader::new(Arc::clone(&shared));
                let mut writer = request.into_writer();
                let head = "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\n\
                            Cache-Control: no-store\r\nConnection: close\r\n\r\n";
                let mut sent = writer
                    .write_all(head.as_bytes())
                    .and_then(|()| writer.flush());
                while sent.is_ok() {
                    if reader.position >= reader.buffer.len() && !reader.fill() {
                        break;
                    }
                    sent = writer
                        .write_all(&reader.buffer[reader.position..])
                        .and_then(|()| writer.flush());
                    reader.position = reader.buffer.len();
                }
                drop(writer);
                shared.clients.fetch_sub(1, Ordering::SeqCst);
            });
        }
        _ => {
            let _ = request.respond(Response::from_string("not found").with_status_code(404));
        }
    }
}

/// "&lt;" for "<": the title is the source's name.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The body of one client's event stream: the history, then each event as it comes.
struct EventReader {
    shared: Arc<Shared>,
    /// The next event's number this client is to get.
    next: u64,
    buffer: Vec<u8>,
    position: usize,
    finished: bool,
}

impl EventReader {
    fn new(shared: Arc<Shared>) -> EventReader {
        let store = lock(&shared.store);
        #[derive(Serialize)]
        struct History<'a> {
            axes: &'a [String],
            trend: &'a VecDeque<TrendPoint>,
        }
        let history = serde_json::to_string(&History {
            axes: &store.axes,
            trend: &store.trend,
        })
        .unwrap_or_else(|_| "{}".to_string());
        let mut buffer = format!("retry: 2000\nevent: history\ndata: {history}\n\n").into_bytes();
        for warning in &store.warnings {
            buffer.extend(format!("event: warning\ndata: {warning}\n\n").into_bytes());
        }
        if let Some(latest) = &store.latest {
            buffer.extend(format!("event: update\ndata: {latest}\n\n").into_bytes());
        }
        let next = store.next;
        drop(store);
        EventReader {
            shared,
            next,
            buffer,
            position: 0,
            finished: false,
        }
    }

    /// Waits for what comes next and puts it in the buffer; `false` at the end.
    fn fill(&mut self) -> bool {
        if self.finished {
            return false;
        }
        let mut store = lock(&self.shared.store);
        loop {
            if self.shared.stopping.load(Ordering::SeqCst) {
                return false;
            }
            let oldest = store
                .events
                .front()
                .map_or(store.next, |(number, _, _)| *number);
            if self.next < oldest {
                // Fallen behind what is kept: carry on from the oldest kept.
                self.next = oldest;
            }
            if self.next < store.next {
                self.buffer.clear();
                self.position = 0;
                let from = self.next;
                for (number, name, json) in store.events.iter().filter(|(n, _, _)| *n >= from) {
                    self.buffer
                        .extend(format!("event: {name}\ndata: {json}\n\n").into_bytes());
                    self.next = number + 1;
                    if *name == "totals" {
                        self.finished = true;
                    }
                }
                return true;
            }
            let (guard, timeout) = self
                .shared
                .changed
                .wait_timeout(store, KEEP_ALIVE)
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            store = guard;
            if timeout.timed_out() && self.next >= store.next {
                self.buffer = b": still here\n\n".to_vec();
                self.position = 0;
                return true;
            }
        }
    }
}
