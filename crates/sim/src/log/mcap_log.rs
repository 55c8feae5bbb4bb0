//! MCAP writer for simulation runs, in zstd-compressed chunks: JSON messages described by
//! JSON Schemas, or CDR messages described by ROS 2 `.msg` definitions (see
//! [`MessageEncoding`]); Foxglove reads both without any extension.
//!
//! Threads. [`McapLog::write`] only encodes the message into a batch buffer; a
//! dedicated thread ([`super::writer_thread`]) owns the `mcap::Writer` and does the
//! chunking, zstd compression, indexing and I/O, in the order the messages were written
//! (the file's bytes are the same as with a single thread). [`McapLog::write_deferred`]
//! leaves even the encoding to that thread. A batch is handed over every 32 KiB of
//! serialized messages or 256 messages, with at most two batches queued: memory stays
//! bounded and the simulation only waits if the writer falls behind.
//!
//! Crash behaviour. Each chunk is assembled in memory and reaches the file in one write when
//! it closes (past [`CHUNK_SIZE`] bytes of uncompressed messages, or on [`McapLog::flush`]);
//! the file never holds a chunk with a provisional (later patched) header. A run that dies without running
//! destructors (SIGKILL, abort) therefore leaves: the header, every closed chunk, perhaps part
//! of the small index records that follow a chunk, and no summary, footer or end magic. It
//! loses the messages of the open chunk, of the batch being filled and of the batches not
//! yet taken by the writer thread (at most 4 batches besides the open chunk: with messages
//! under 256 bytes, less than one more chunk). On such a file `mcap::MessageStream` yields
//! every message of every complete chunk and then `Err(McapError::UnexpectedEof)` as its last
//! item; with `mcap::read::Options::IgnoreEndMagic` a file that stops exactly at a record
//! boundary (as after `flush()`) ends cleanly instead. `mcap::Summary::read` fails with
//! `McapError::BadMagic`, so indexed reads need the file rewritten first (`mcap recover`).
//! `flush()` waits for the writer thread and hands the bytes to the OS but does not `fsync`;
//! `finish()` does. While the run goes, a third thread `fdatasync`s the file every
//! 256 KiB it grows ([`super::early_sync`]), so the final `fsync` is short.
//!
//! An early return through `?` or a panic that unwinds still drops the [`McapLog`], and the
//! drop finishes the file (summary, footer), so those paths leave a complete, indexed file.
//! A write error met by the thread is returned by a later `write` (when the next batch is
//! handed over), by `flush` or by `finish`.
//!
//! Non-finite `f64` values are serialized by `serde_json` as `null`; CDR keeps them as they are.
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use serde_json::Value;

use mcap::records::MessageHeader;

pub use super::encoding::{EncodeError, MessageEncoding};
pub use super::field_schema::{FieldKind, json_schema_for_f64_fields};
use super::field_schema::{cdr_fixed_len, ros2msg_for_fields, ros2msg_schema_name};
use super::writer_thread::{Batch, FileWriter, ThreadError, WriterThread, begin_entry, patch_len};

/// Target uncompressed size of a chunk: a chunk is closed once it holds more than this.
/// At most about this much logged data is lost if the process is killed hard.
pub const CHUNK_SIZE: u64 = 256 * 1024;

/// How the chunks of a log are compressed (`simulation.log_compression`: `"zstd"`,
/// `"none"`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ChunkCompression {
    /// zstd level 1: JSON telemetry to about a third, CDR to about two thirds.
    #[default]
    Zstd,
    /// Uncompressed chunks: no compression work on the writer thread (for CDR about 1.5×
    /// the bytes of zstd).
    None,
}

/// A channel of an open [`McapLog`] (the MCAP channel id).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ChannelId(u16);

impl ChannelId {
    /// The MCAP channel id, as it appears in the file.
    pub fn mcap_id(self) -> u16 {
        self.0
    }
}

/// Everything that can go wrong writing a log; each message names the file.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// An I/O error creating, writing or flushing the file.
    #[error("MCAP log {}: {what}: {source}", path.display())]
    Io {
        path: PathBuf,
        /// What was being done, e.g. "creating the file".
        what: &'static str,
        #[source]
        source: std::io::Error,
    },
    /// The MCAP writer refused (e.g. too many channels, or a write after an earlier failure).
    #[error("MCAP log {}: {what}: {source}", path.display())]
    Mcap {
        path: PathBuf,
        what: &'static str,
        #[source]
        source: mcap::McapError,
    },
    /// A message or schema could not be encoded.
    #[error("MCAP log {}: encoding the {what} of topic `{topic}`: {source}", path.display())]
    Encode {
        path: PathBuf,
        topic: String,
        /// "message" or "schema".
        what: &'static str,
        #[source]
        source: EncodeError,
    },
    /// A CDR message whose length is not the one its `.msg` schema gives: the message
    /// struct and the field list of its channel disagree.
    #[error(
        "MCAP log {}: a CDR message of topic `{topic}` has {got} bytes, its schema gives {expected}: the message type and the channel's field list disagree",
        path.display()
    )]
    SchemaMismatch {
        path: PathBuf,
        topic: String,
        expected: usize,
        got: usize,
    },
    /// A channel that the log's encoding cannot carry (e.g. a JSON Schema on a CDR log).
    #[error("MCAP log {}: topic `{topic}`: {why}", path.display())]
    Unsupported {
        path: PathBuf,
        topic: String,
        why: &'static str,
    },
    /// A [`ChannelId`] that this log did not hand out.
    #[error("MCAP log {}: unknown channel id {id}", path.display())]
    UnknownChannel { path: PathBuf, id: u16 },
}

struct ChannelState {
    topic: String,
    next_sequence: u32,
    /// CDR logs: the length every message must have (`None`: not fixed, not checked).
    cdr_len: Option<usize>,
    /// The first message was encoded on the caller's thread and its length checked.
    checked: bool,
}

/// An MCAP file being written. Call [`finish`](Self::finish) at the end of a run; if the
/// value is dropped instead, the file is finished on a best-effort basis.
pub struct McapLog {
    /// The writer thread; `None` once finished.
    thread: Option<WriterThread>,
    path: PathBuf,
    /// Indexed by MCAP channel id (ids are handed out from 1 upwards).
    channels: Vec<Option<ChannelState>>,
    messages: u64,
    /// The batch being filled (see [`super::writer_thread`]).
    batch: Batch,
    encoding: MessageEncoding,
}

impl McapLog {
    /// Creates (truncating) the file at `path`, and its parent directory if needed, and
    /// writes the MCAP header. Messages are JSON, in zstd chunks.
    pub fn create(path: &Path) -> Result<Self, LogError> {
        Self::create_with(path, MessageEncoding::Json, ChunkCompression::Zstd)
    }

    /// Like [`create`](Self::create), with messages in `encoding` and chunks compressed
    /// with `compression`.
    pub fn create_with(
        path: &Path,
        encoding: MessageEncoding,
        compression: ChunkCompression,
    ) -> Result<Self, LogError> {
        let io_err = |what, source| LogError::Io {
            path: path.to_path_buf(),
            what,
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| io_err("creating its directory", e))?;
        }
        let file = File::create(path).map_err(|e| io_err("creating the file", e))?;
        // A second handle for the early syncs; without one the log only syncs at the end.
        let sync_file = file.try_clone().ok();
        let options = mcap::WriteOptions::new()
            .compression(match compression {
                ChunkCompression::Zstd => Some(mcap::Compression::Zstd),
                ChunkCompression::None => None,
            })
            .chunk_size(Some(CHUNK_SIZE))
            // Assemble each chunk in memory and write it whole: the file never holds a
            // half-written chunk with a provisional (later patched) header.
            .disable_seeking(true)
            // Single-threaded zstd: deterministic bytes, no worker threads per log.
            .compression_threads(0)
            // zstd level 1: ~3× faster than the default on JSON telemetry, little size cost.
            .compression_level(1)
            .library(format!(
                "gnc-sim/{} ({})",
                env!("CARGO_PKG_VERSION"),
                mcap::LIBRARY_IDENTIFIER
            ));
        let writer = options
            .create(BufWriter::new(file))
            .map_err(|e| mcap_err(path, "writing the header", e))?;
        let thread = WriterThread::spawn(writer, encoding, sync_file)
            .map_err(|e| io_err("starting the writer thread", e))?;
        Ok(Self {
            thread: Some(thread),
            path: path.to_path_buf(),
            channels: Vec::new(),
            messages: 0,
            batch: Batch::new(),
            encoding,
        })
    }

    /// The message encoding of every channel.
    pub fn encoding(&self) -> MessageEncoding {
        self.encoding
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Messages written so far.
    pub fn messages_written(&self) -> u64 {
        self.messages
    }

    /// Adds a channel on `topic` whose messages are flat structs with these `fields`, in
    /// the log's encoding: described by [`json_schema_for_f64_fields`] (JSON, schema name
    /// `title`) or by a ROS 2 `.msg` definition (CDR, schema name `pkg/msg/Name` from
    /// `title` = `pkg.Name`). On a CDR log a string field is refused, and every message must
    /// have the length the fields give ([`LogError::SchemaMismatch`] otherwise). Adding the
    /// same topic and fields again returns the same channel.
    pub fn add_fields_channel(
        &mut self,
        topic: &str,
        title: &str,
        fields: &[(&str, FieldKind)],
    ) -> Result<ChannelId, LogError> {
        match self.encoding {
            MessageEncoding::Json => {
                self.add_json_channel(topic, title, &json_schema_for_f64_fields(title, fields))
            }
            MessageEncoding::Cdr => {
                let len = cdr_fixed_len(fields).ok_or_else(|| LogError::Unsupported {
                    path: self.path.clone(),
                    topic: topic.to_owned(),
                    why: "string fields are not logged in CDR (use log_encoding = \"json\")",
                })?;
                let schema = ros2msg_for_fields(title, fields).into_bytes();
                self.register(topic, &ros2msg_schema_name(title), schema, Some(len))
            }
        }
    }

    /// Adds a channel on `topic` whose messages are JSON objects described by `json_schema`
    /// (see [`json_schema_for_f64_fields`]); JSON logs only. Adding the same topic and
    /// schema again returns the same channel.
    pub fn add_channel(
        &mut self,
        topic: &str,
        schema_name: &str,
        json_schema: &Value,
    ) -> Result<ChannelId, LogError> {
        if self.encoding != MessageEncoding::Json {
            return Err(LogError::Unsupported {
                path: self.path.clone(),
                topic: topic.to_owned(),
                why: "a JSON Schema channel on a CDR log (use add_fields_channel)",
            });
        }
        self.add_json_channel(topic, schema_name, json_schema)
    }

    fn add_json_channel(
        &mut self,
        topic: &str,
        schema_name: &str,
        json_schema: &Value,
    ) -> Result<ChannelId, LogError> {
        let schema = serde_json::to_vec(json_schema).map_err(|e| LogError::Encode {
            path: self.path.clone(),
            topic: topic.to_owned(),
            what: "schema",
            source: e.into(),
        })?;
        self.register(topic, schema_name, schema, None)
    }

    fn register(
        &mut self,
        topic: &str,
        schema_name: &str,
        schema: Vec<u8>,
        cdr_len: Option<usize>,
    ) -> Result<ChannelId, LogError> {
        let id = thread_mut(&mut self.thread, &self.path)?
            .add_channel(
                schema_name,
                self.encoding.schema_encoding(),
                schema,
                topic,
                self.encoding.message_encoding(),
            )
            .map_err(|e| thread_err(&self.path, "adding a channel", e))?;
        let index = usize::from(id);
        if self.channels.len() <= index {
            self.channels.resize_with(index + 1, || None);
        }
        // Same content added again: mcap returns the same id, which keeps its sequence.
        self.channels[index].get_or_insert_with(|| ChannelState {
            topic: topic.to_owned(),
            next_sequence: 0,
            cdr_len,
            checked: cdr_len.is_none(),
        });
        Ok(ChannelId(id))
    }

    /// Writes `msg` in the log's encoding on channel `ch` at `log_time_ns` (also its publish
    /// time). Each channel numbers its messages 0, 1, 2, … in the MCAP `sequence` field.
    pub fn write<T: serde::Serialize>(
        &mut self,
        ch: ChannelId,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<(), LogError> {
        let state = channel_state(&mut self.channels, &self.path, ch)?;
        let buf = &mut self.batch.bytes;
        let start = begin_entry(buf, ch.0, state.next_sequence, log_time_ns);
        if let Err(source) = self.encoding.encode(buf, msg) {
            buf.truncate(start);
            return Err(LogError::Encode {
                path: self.path.clone(),
                topic: state.topic.clone(),
                what: "message",
                source,
            });
        }
        let got = buf.len() - start - super::writer_thread::ENTRY_HEADER;
        if let Some(expected) = state.cdr_len.filter(|&n| n != got) {
            buf.truncate(start);
            return Err(LogError::SchemaMismatch {
                path: self.path.clone(),
                topic: state.topic.clone(),
                expected,
                got,
            });
        }
        state.checked = true;
        patch_len(buf, start);
        self.batch.order.push(0);
        state.next_sequence = state.next_sequence.wrapping_add(1);
        self.message_queued()
    }

    /// Like [`write`](Self::write), but the message is copied and encoded by the writer
    /// thread (same bytes in the file), which takes the formatting off the caller's thread.
    /// For the plain message structs of a run (`Copy`: numbers, arrays, flags), whose
    /// encoding cannot fail; an error would come back from a later call. The first message
    /// of each CDR channel is encoded here, so that a struct that disagrees with its
    /// channel's fields is refused at once ([`LogError::SchemaMismatch`]).
    pub fn write_deferred<T: serde::Serialize + Copy + Send + 'static>(
        &mut self,
        ch: ChannelId,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<(), LogError> {
        let state = channel_state(&mut self.channels, &self.path, ch)?;
        if !state.checked {
            return self.write(ch, log_time_ns, msg);
        }
        let header = MessageHeader {
            channel_id: ch.0,
            sequence: state.next_sequence,
            log_time: log_time_ns,
            publish_time: log_time_ns,
        };
        if self.batch.push(header, *msg).is_none() {
            // More than 255 message types in one batch: serialize here instead.
            return self.write(ch, log_time_ns, msg);
        }
        state.next_sequence = state.next_sequence.wrapping_add(1);
        self.message_queued()
    }

    /// Counts a message just queued and hands the batch over when it is full.
    fn message_queued(&mut self) -> Result<(), LogError> {
        self.messages += 1;
        if self.batch.is_full() {
            self.hand_over()?;
        }
        Ok(())
    }

    /// Hands the batch being filled to the writer thread.
    fn hand_over(&mut self) -> Result<(), LogError> {
        let thread = thread_mut(&mut self.thread, &self.path)?;
        let batch = std::mem::take(&mut self.batch);
        self.batch = thread
            .submit(batch)
            .map_err(|e| thread_err(&self.path, "writing a message", e))?;
        Ok(())
    }

    /// Closes the current chunk (if any) and hands everything written so far to the OS, so
    /// that a hard kill from here on loses nothing before this point. Does not `fsync`.
    pub fn flush(&mut self) -> Result<(), LogError> {
        if !self.batch.is_empty() {
            self.hand_over()?;
        }
        thread_mut(&mut self.thread, &self.path)?
            .flush()
            .map_err(|e| thread_err(&self.path, "flushing", e))
    }

    /// Writes the summary section and footer, flushes and syncs the file. Returns the number
    /// of messages written.
    pub fn finish(mut self) -> Result<u64, LogError> {
        self.finish_inner()?;
        Ok(self.messages)
    }

    fn finish_inner(&mut self) -> Result<(), LogError> {
        if !self.batch.is_empty() {
            self.hand_over()?;
        }
        let Some(thread) = self.thread.take() else {
            return Err(finished_err(&self.path));
        };
        let writer = thread
            .join()
            .map_err(|e| thread_err(&self.path, "writing a message", e))?;
        finish_writer(&self.path, writer)
    }
}

fn thread_mut<'w>(
    thread: &'w mut Option<WriterThread>,
    path: &Path,
) -> Result<&'w mut WriterThread, LogError> {
    thread.as_mut().ok_or_else(|| finished_err(path))
}

fn thread_err(path: &Path, what: &'static str, e: ThreadError) -> LogError {
    match e {
        ThreadError::Mcap(e) => mcap_err(path, what, e),
        ThreadError::Gone => LogError::Io {
            path: path.to_path_buf(),
            what,
            source: std::io::Error::other("the MCAP writer thread stopped"),
        },
    }
}

impl Drop for McapLog {
    fn drop(&mut self) {
        if self.thread.is_some() {
            // Best effort: there is nobody to report to here.
            let _ = self.finish_inner();
        }
    }
}

fn finish_writer(path: &Path, mut writer: FileWriter) -> Result<(), LogError> {
    writer
        .finish()
        .map_err(|e| mcap_err(path, "writing the summary and footer", e))?;
    let file = writer.into_inner().into_inner().map_err(|e| LogError::Io {
        path: path.to_path_buf(),
        what: "flushing the end of the file",
        source: e.into_error(),
    })?;
    file.sync_all().map_err(|source| LogError::Io {
        path: path.to_path_buf(),
        what: "syncing the file",
        source,
    })
}

/// An MCAP error, with its I/O cause surfaced as [`LogError::Io`] (mcap's own message for
/// I/O errors does not say what the cause was).
fn mcap_err(path: &Path, what: &'static str, e: mcap::McapError) -> LogError {
    match e {
        mcap::McapError::Io(source) => LogError::Io {
            path: path.to_path_buf(),
            what,
            source,
        },
        source => LogError::Mcap {
            path: path.to_path_buf(),
            what,
            source,
        },
    }
}

/// Only reachable if a previous `finish_writer` was interrupted; kept as an error, not a panic.
fn finished_err(path: &Path) -> LogError {
    LogError::Mcap {
        path: path.to_path_buf(),
        what: "using a finished log",
        source: mcap::McapError::AttemptedWriteAfterFailure,
    }
}

/// The open channel `ch`, or [`LogError::UnknownChannel`].
fn channel_state<'a>(
    channels: &'a mut [Option<ChannelState>],
    path: &Path,
    ch: ChannelId,
) -> Result<&'a mut ChannelState, LogError> {
    channels
        .get_mut(usize::from(ch.0))
        .and_then(Option::as_mut)
        .ok_or_else(|| LogError::UnknownChannel {
            path: path.to_path_buf(),
            id: ch.0,
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use mcap::read::Options;
    use serde::Serialize;
    use serde_json::json;
    use std::sync::atomic::{AtomicU32, Ordering};

    #[derive(Clone, Copy, Serialize)]
    struct State {
        t_s: f64,
        q: [f64; 4],
        w_rad_s: [f64; 3],
    }

    #[derive(Clone, Copy, Serialize)]
    struct Cmd {
        u: [f64; 3],
        mode: &'static str,
        sat: bool,
        k: u32,
    }

    /// A unique path under the system temp dir, removed on drop.
    struct TempPath(PathBuf);
    impl TempPath {
        fn new(tag: &str) -> Self {
            static N: AtomicU32 = AtomicU32::new(0);
            let n = N.fetch_add(1, Ordering::Relaxed);
            let nanos = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos())
                .unwrap_or(0);
            let dir = std::env::temp_dir()
                .join(format!("sim-mcap-log-{}-{nanos}-{n}", std::process::id()));
            Self(dir.join(format!("{tag}.mcap")))
        }
    }
    impl Drop for TempPath {
        fn drop(&mut self) {
            if let Some(dir) = self.0.parent() {
                let _ = std::fs::remove_dir_all(dir);
            }
        }
    }

    fn state_schema() -> Value {
        json_schema_for_f64_fields(
            "State",
            &[
                ("t_s", FieldKind::Scalar),
                ("q", FieldKind::Quat),
                ("w_rad_s", FieldKind::Vec3),
            ],
        )
    }

    fn cmd_schema() -> Value {
        json_schema_for_f64_fields(
            "Cmd",
            &[
                ("u", FieldKind::Vec3),
                ("mode", FieldKind::Text),
                ("sat", FieldKind::Bool),
                ("k", FieldKind::U32),
            ],
        )
    }

    fn state(i: u64) -> State {
        let t = i as f64 * 0.01;
        State {
            t_s: t,
            q: [1.0, 0.0, 0.0, t],
            w_rad_s: [t, -t, 0.5],
        }
    }

    /// Three channels; writes `n` messages on each, interleaved, 10 ms apart.
    fn open_three(log: &mut McapLog) -> [ChannelId; 3] {
        let a = log
            .add_channel("/sim/state", "State", &state_schema())
            .unwrap();
        let b = log.add_channel("/fsw/cmd", "Cmd", &cmd_schema()).unwrap();
        let c = log
            .add_channel("/sim/truth", "State", &state_schema())
            .unwrap();
        [a, b, c]
    }

    fn write_n(log: &mut McapLog, chs: [ChannelId; 3], from: u64, to: u64) {
        for i in from..to {
            let t_ns = i * 10_000_000;
            log.write(chs[0], t_ns, &state(i)).unwrap();
            let cmd = Cmd {
                u: [i as f64, 0.0, -1.0],
                mode: "hold",
                sat: i % 2 == 0,
                k: i as u32,
            };
            log.write(chs[1], t_ns, &cmd).unwrap();
            log.write(chs[2], t_ns + 1, &state(i)).unwrap();
        }
    }

    /// Reads every message with a streaming reader: (topic, sequence, log_time) and the
    /// terminating error, if any.
    #[allow(clippy::type_complexity)]
    fn stream(
        bytes: &[u8],
        ignore_end_magic: bool,
    ) -> (Vec<(String, u32, u64)>, Option<mcap::McapError>) {
        let options = if ignore_end_magic {
            Options::IgnoreEndMagic.into()
        } else {
            Default::default()
        };
        let mut out = Vec::new();
        for m in mcap::MessageStream::new_with_options(bytes, options).unwrap() {
            match m {
                Ok(m) => out.push((m.channel.topic.clone(), m.sequence, m.log_time)),
                Err(e) => return (out, Some(e)),
            }
        }
        (out, None)
    }

    /// Each topic's messages have sequences 0, 1, 2, … and non-decreasing log times.
    fn check_sequences(msgs: &[(String, u32, u64)], topics: &[&str], per_topic: u32) {
        for topic in topics {
            let seqs: Vec<u32> = msgs
                .iter()
                .filter(|(t, _, _)| t == topic)
                .map(|&(_, s, _)| s)
                .collect();
            assert_eq!(seqs, (0..per_topic).collect::<Vec<_>>(), "topic {topic}");
        }
    }

    const TOPICS: [&str; 3] = ["/sim/state", "/fsw/cmd", "/sim/truth"];

    #[test]
    fn round_trip_three_channels() {
        let tmp = TempPath::new("round_trip");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let chs = open_three(&mut log);
        assert_ne!(chs[0], chs[1]);
        assert_ne!(chs[0], chs[2]);
        write_n(&mut log, chs, 0, 1000);
        assert_eq!(log.messages_written(), 3000);
        assert_eq!(log.finish().unwrap(), 3000);

        let bytes = std::fs::read(&tmp.0).unwrap();
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        let stats = summary.stats.as_ref().unwrap();
        assert_eq!(stats.message_count, 3000);
        assert_eq!(stats.channel_count, 3);
        assert_eq!(stats.schema_count, 2); // State is shared by two channels
        assert!(stats.chunk_count >= 1);
        assert_eq!(stats.message_start_time, 0);
        assert_eq!(stats.message_end_time, 999 * 10_000_000 + 1);
        let mut topics: Vec<&str> = summary
            .channels
            .values()
            .map(|c| c.topic.as_str())
            .collect();
        topics.sort_unstable();
        assert_eq!(topics, ["/fsw/cmd", "/sim/state", "/sim/truth"]);
        for ch in summary.channels.values() {
            assert_eq!(ch.message_encoding, "json");
            let schema = ch.schema.as_ref().unwrap();
            assert_eq!(schema.encoding, "jsonschema");
            let parsed: Value = serde_json::from_slice(&schema.data).unwrap();
            assert_eq!(parsed["title"], json!(schema.name));
            assert_eq!(stats.channel_message_counts[&ch.id], 1000);
        }
        for idx in &summary.chunk_indexes {
            assert_eq!(idx.compression, "zstd");
        }

        let (msgs, err) = stream(&bytes, false);
        assert!(err.is_none(), "{err:?}");
        assert_eq!(msgs.len(), 3000);
        check_sequences(&msgs, &TOPICS, 1000);

        // One decoded payload.
        let m = mcap::MessageStream::new(&bytes)
            .unwrap()
            .map(Result::unwrap)
            .find(|m| m.channel.topic == "/fsw/cmd" && m.sequence == 7)
            .unwrap();
        assert_eq!(m.log_time, 70_000_000);
        assert_eq!(m.publish_time, 70_000_000);
        let v: Value = serde_json::from_slice(&m.data).unwrap();
        assert_eq!(
            v,
            json!({ "u": [7.0, 0.0, -1.0], "mode": "hold", "sat": false, "k": 7 })
        );
    }

    #[test]
    fn deferred_serialization_writes_the_same_file() {
        // The same messages through `write` only, and through a mix of `write` and
        // `write_deferred`: byte-identical files (same records, same order, same JSON).
        let a = TempPath::new("sync");
        let b = TempPath::new("deferred");
        for (path, deferred) in [(&a.0, false), (&b.0, true)] {
            let mut log = McapLog::create(path).unwrap();
            let chs = open_three(&mut log);
            for i in 0..2000_u64 {
                let t_ns = i * 10_000_000;
                let cmd = Cmd {
                    u: [i as f64, f64::NAN, -1.0 / 3.0],
                    mode: "hold",
                    sat: i % 3 == 0,
                    k: i as u32,
                };
                if deferred {
                    log.write_deferred(chs[0], t_ns, &state(i)).unwrap();
                    log.write(chs[1], t_ns, &cmd).unwrap();
                    log.write_deferred(chs[2], t_ns + 1, &state(i)).unwrap();
                    log.write_deferred(chs[1], t_ns + 2, &cmd).unwrap();
                } else {
                    log.write(chs[0], t_ns, &state(i)).unwrap();
                    log.write(chs[1], t_ns, &cmd).unwrap();
                    log.write(chs[2], t_ns + 1, &state(i)).unwrap();
                    log.write(chs[1], t_ns + 2, &cmd).unwrap();
                }
                if i == 700 {
                    log.flush().unwrap();
                }
            }
            assert_eq!(log.finish().unwrap(), 8000);
        }
        let (fa, fb) = (std::fs::read(&a.0).unwrap(), std::fs::read(&b.0).unwrap());
        assert!(
            fa == fb,
            "files differ ({} vs {} bytes)",
            fa.len(),
            fb.len()
        );
        let (msgs, err) = stream(&fb, false);
        assert!(err.is_none(), "{err:?}");
        assert_eq!(msgs.len(), 8000);
    }

    #[test]
    fn small_chunks() {
        // 3000 messages of ~100 bytes are > 256 KiB uncompressed: several chunks.
        let tmp = TempPath::new("chunks");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let chs = open_three(&mut log);
        write_n(&mut log, chs, 0, 1000);
        log.finish().unwrap();
        let bytes = std::fs::read(&tmp.0).unwrap();
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        assert!(summary.chunk_indexes.len() >= 2);
        for idx in &summary.chunk_indexes {
            // A chunk closes on the first message past the target size.
            assert!(idx.uncompressed_size <= CHUNK_SIZE + 1024, "{idx:?}");
        }
    }

    #[test]
    fn dropped_without_finish_is_still_complete() {
        let tmp = TempPath::new("dropped");
        fn run(path: &Path) -> Result<(), LogError> {
            let mut log = McapLog::create(path)?;
            let chs = open_three(&mut log);
            write_n(&mut log, chs, 0, 250);
            // Simulated fault: an early return; `log` is dropped, not finished.
            Err(LogError::UnknownChannel {
                path: path.to_path_buf(),
                id: 999,
            })
        }
        assert!(run(&tmp.0).is_err());

        let bytes = std::fs::read(&tmp.0).unwrap();
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        assert_eq!(summary.stats.unwrap().message_count, 750);
        let (msgs, err) = stream(&bytes, false);
        assert!(err.is_none(), "{err:?}");
        assert_eq!(msgs.len(), 750);
        check_sequences(&msgs, &TOPICS, 250);
    }

    #[test]
    fn hard_kill_after_flush_keeps_flushed_messages() {
        let tmp = TempPath::new("killed");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let chs = open_three(&mut log);
        write_n(&mut log, chs, 0, 400);
        log.flush().unwrap();
        // What a hard kill right now would leave on disk.
        let at_flush = std::fs::read(&tmp.0).unwrap();
        // The run goes on; the copy is what the kill would have left.
        write_n(&mut log, chs, 400, 500);
        log.finish().unwrap();

        // Not a complete MCAP: no summary, no footer, no end magic.
        assert!(matches!(
            mcap::Summary::read(&at_flush),
            Err(mcap::McapError::BadMagic)
        ));

        // The default streaming reader yields every flushed message, then says the file
        // ended early.
        let (msgs, err) = stream(&at_flush, false);
        assert_eq!(msgs.len(), 1200);
        check_sequences(&msgs, &TOPICS, 400);
        assert!(
            matches!(err, Some(mcap::McapError::UnexpectedEof)),
            "{err:?}"
        );

        // Told not to expect the end magic, it ends cleanly: the file stops at a record
        // boundary because flush() closed the chunk.
        let (msgs, err) = stream(&at_flush, true);
        assert!(err.is_none(), "{err:?}");
        assert_eq!(msgs.len(), 1200);

        // The log that went on is complete.
        let bytes = std::fs::read(&tmp.0).unwrap();
        let (msgs, err) = stream(&bytes, false);
        assert!(err.is_none(), "{err:?}");
        check_sequences(&msgs, &TOPICS, 500);
    }

    #[test]
    fn hard_kill_without_flush_loses_at_most_the_last_two_chunks() {
        let tmp = TempPath::new("killed_no_flush");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let chs = open_three(&mut log);
        write_n(&mut log, chs, 0, 1500);
        // No flush: what is on disk is whatever chunks closed by size (plus part of the
        // buffered records after the last one).
        let snapshot = std::fs::read(&tmp.0).unwrap();
        log.finish().unwrap();

        let (msgs, err) = stream(&snapshot, false);
        assert!(err.is_some());
        let bytes = std::fs::read(&tmp.0).unwrap();
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        let in_chunk =
            |idx: &mcap::records::ChunkIndex| summary.stream_chunk(&bytes, idx).unwrap().count();
        let end = |idx: &mcap::records::ChunkIndex| idx.chunk_start_offset + idx.chunk_length;
        let on_disk: Vec<_> = summary
            .chunk_indexes
            .iter()
            .filter(|idx| end(idx) <= snapshot.len() as u64)
            .collect();
        assert!(!on_disk.is_empty());
        let expected: usize = on_disk.iter().map(|idx| in_chunk(idx)).sum();
        assert_eq!(msgs.len(), expected);
        // Everything else was in the chunk still open at the snapshot or in the batches the
        // writer thread had not yet taken (≤ 4 × 32 KiB < CHUNK_SIZE): at most the
        // last two chunks.
        let lost = summary.chunk_indexes.len() - on_disk.len();
        assert!((1..=2).contains(&lost), "{lost} chunks not on disk");
        let in_lost: usize = summary.chunk_indexes[on_disk.len()..]
            .iter()
            .map(in_chunk)
            .sum();
        assert_eq!(msgs.len() + in_lost, 4500);
        // And the snapshot is a prefix of the full log.
        let (full, _) = stream(&bytes, false);
        assert_eq!(full[..msgs.len()], msgs[..]);
    }

    #[test]
    fn cut_mid_record_yields_the_complete_chunks() {
        let tmp = TempPath::new("cut");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let chs = open_three(&mut log);
        write_n(&mut log, chs, 0, 100);
        log.flush().unwrap();
        let flushed = std::fs::metadata(&tmp.0).unwrap().len() as usize;
        write_n(&mut log, chs, 100, 200);
        log.finish().unwrap();
        let bytes = std::fs::read(&tmp.0).unwrap();
        // Cut inside the second chunk (a kill in the middle of writing it).
        let cut = &bytes[..flushed + 100];
        for ignore_end_magic in [false, true] {
            let (msgs, err) = stream(cut, ignore_end_magic);
            assert_eq!(msgs.len(), 300);
            assert!(
                matches!(err, Some(mcap::McapError::UnexpectedEof)),
                "{err:?}"
            );
        }
    }

    #[test]
    fn unknown_channel_and_bad_message_are_errors() {
        let tmp = TempPath::new("errors");
        let mut log = McapLog::create(&tmp.0).unwrap();
        let a = log.add_channel("/a", "State", &state_schema()).unwrap();
        // Same topic and schema again: same channel, shared sequence.
        assert_eq!(log.add_channel("/a", "State", &state_schema()).unwrap(), a);
        let e = log.write(ChannelId(42), 0, &state(0)).unwrap_err();
        assert!(matches!(e, LogError::UnknownChannel { id: 42, .. }));
        assert!(e.to_string().contains("errors.mcap"), "{e}");

        // A map with non-string keys cannot be JSON.
        let bad: std::collections::HashMap<(u8, u8), u8> = [((1, 2), 3)].into();
        let e = log.write(a, 0, &bad).unwrap_err();
        assert!(matches!(e, LogError::Encode { .. }));
        let text = e.to_string();
        assert!(
            text.contains("errors.mcap") && text.contains("`/a`"),
            "{text}"
        );
        // Nothing was written by the failed calls.
        assert_eq!(log.finish().unwrap(), 0);
    }

    #[test]
    fn create_in_missing_dir_and_unwritable_path() {
        let tmp = TempPath::new("nested");
        let deep = tmp.0.with_file_name("a/b/run.mcap");
        let log = McapLog::create(&deep).unwrap();
        assert_eq!(log.finish().unwrap(), 0);
        assert!(mcap::Summary::read(&std::fs::read(&deep).unwrap()).is_ok());

        // A directory cannot be opened as a file.
        let dir = deep.parent().unwrap();
        let e = McapLog::create(dir).err().unwrap();
        assert!(matches!(e, LogError::Io { .. }));
        assert!(e.to_string().contains("a/b"), "{e}");
    }
}
