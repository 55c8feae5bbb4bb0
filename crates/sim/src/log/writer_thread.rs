//! The thread that owns the `mcap::Writer` of an [`McapLog`](super::mcap_log::McapLog):
//! it takes batches of already-encoded messages and does the chunking, zstd compression,
//! indexing and file I/O, so that the simulation loop only encodes into a buffer.
//!
//! A [`Batch`] holds messages two ways: already serialized (`bytes`, little endian, one
//! entry per message back to back: `channel u16 | sequence u32 | log_time u64 | len u32 |
//! len bytes of message data`), or as the message values themselves, one queue per message
//! type, encoded here in the log's [`MessageEncoding`] (so the simulation loop only copies a
//! small struct). `order` interleaves the two in the order the messages were written. The
//! writer receives exactly the calls a single-threaded log would make, in the same order,
//! with the same bytes, so the file does not depend on the thread.
use std::any::{Any, TypeId};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use mcap::McapError;
use mcap::records::MessageHeader;

use super::early_sync::EarlySync;
use super::encoding::MessageEncoding;

/// The file writer the thread owns.
pub(crate) type FileWriter = mcap::Writer<BufWriter<File>>;

/// Bytes per batch entry header (`channel`, `sequence`, `log_time`, `len`).
pub(crate) const ENTRY_HEADER: usize = 2 + 4 + 8 + 4;

/// A batch is handed over once it holds this many bytes of serialized messages…
pub(crate) const BATCH_BYTES: usize = 32 * 1024;
/// … or this many messages.
pub(crate) const BATCH_MESSAGES: usize = 256;

/// Messages of one type whose serialization is left to the writer thread.
pub(crate) trait DeferredQueue: Send {
    /// `TypeId` of the message type.
    fn message_type(&self) -> TypeId;
    fn as_any_mut(&mut self) -> &mut dyn Any;
    /// Encodes message `i` into `scratch` and writes it.
    fn write_at(
        &self,
        i: usize,
        writer: &mut FileWriter,
        scratch: &mut Vec<u8>,
        encoding: MessageEncoding,
    ) -> Result<(), McapError>;
    fn clear(&mut self);
}

/// The queue of one message type `T`.
pub(crate) struct Queue<T> {
    pub(crate) items: Vec<(MessageHeader, T)>,
}

impl<T: serde::Serialize + Send + 'static> DeferredQueue for Queue<T> {
    fn message_type(&self) -> TypeId {
        TypeId::of::<T>()
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn write_at(
        &self,
        i: usize,
        writer: &mut FileWriter,
        scratch: &mut Vec<u8>,
        encoding: MessageEncoding,
    ) -> Result<(), McapError> {
        let Some((header, msg)) = self.items.get(i) else {
            return Err(McapError::Io(std::io::Error::other(
                "batch order out of range",
            )));
        };
        scratch.clear();
        encoding
            .encode(scratch, msg)
            .map_err(|e| McapError::Io(std::io::Error::other(e)))?;
        writer.write_to_known_channel(header, scratch)
    }
    fn clear(&mut self) {
        self.items.clear();
    }
}

/// Messages handed to the writer thread together.
#[derive(Default)]
pub(crate) struct Batch {
    /// Serialized messages (see the module doc).
    pub(crate) bytes: Vec<u8>,
    /// Deferred messages, one queue per type (found by `TypeId`).
    pub(crate) queues: Vec<Box<dyn DeferredQueue>>,
    /// Write order: `0` = the next entry of `bytes`, `k ≥ 1` = the next of `queues[k − 1]`.
    pub(crate) order: Vec<u8>,
}

impl Batch {
    pub(crate) fn new() -> Self {
        Self {
            bytes: Vec::with_capacity(BATCH_BYTES + 4096),
            queues: Vec::new(),
            order: Vec::with_capacity(BATCH_MESSAGES + 1),
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// Time to hand it over.
    pub(crate) fn is_full(&self) -> bool {
        self.bytes.len() >= BATCH_BYTES || self.order.len() >= BATCH_MESSAGES
    }

    fn clear(&mut self) {
        self.bytes.clear();
        self.order.clear();
        for q in &mut self.queues {
            q.clear();
        }
    }

    /// Appends a deferred message (`None` if the batch has 255 message types already).
    pub(crate) fn push<T: serde::Serialize + Send + 'static>(
        &mut self,
        header: MessageHeader,
        msg: T,
    ) -> Option<()> {
        let want = TypeId::of::<T>();
        let k = match self.queues.iter().position(|q| q.message_type() == want) {
            Some(k) => k,
            None => {
                self.queues.push(Box::new(Queue::<T> {
                    items: Vec::with_capacity(BATCH_MESSAGES),
                }));
                self.queues.len() - 1
            }
        };
        let tag = u8::try_from(k + 1).ok()?;
        let q = self.queues[k].as_any_mut().downcast_mut::<Queue<T>>()?;
        q.items.push((header, msg));
        self.order.push(tag);
        Some(())
    }
}

/// Batches queued for the thread at most (the sender waits beyond that), besides the one
/// it is writing.
const QUEUE: usize = 2;

/// A request to the writer thread.
pub(crate) enum Request {
    /// Add a schema and a channel; replies with the channel id.
    AddChannel {
        schema_name: String,
        schema_encoding: &'static str,
        schema: Vec<u8>,
        topic: String,
        message_encoding: &'static str,
        reply: SyncSender<Result<u16, McapError>>,
    },
    /// Write the messages of a batch.
    Batch(Batch),
    /// Close the open chunk and hand the bytes to the OS; replies when done.
    Flush(SyncSender<Result<(), McapError>>),
}

/// The thread's half: requests in, emptied batch buffers (or the first error) out.
pub(crate) struct WriterThread {
    tx: Option<SyncSender<Request>>,
    /// Emptied batches for reuse; an `Err` once a write failed.
    back: Receiver<Result<Batch, McapError>>,
    handle: Option<JoinHandle<Result<FileWriter, McapError>>>,
}

/// What went wrong talking to the thread.
pub(crate) enum ThreadError {
    /// The writer reported an error.
    Mcap(McapError),
    /// The thread is gone (it panicked).
    Gone,
}

impl From<McapError> for ThreadError {
    fn from(e: McapError) -> Self {
        ThreadError::Mcap(e)
    }
}

impl WriterThread {
    /// Starts the thread with `writer` (its header already written); deferred messages are
    /// encoded in `encoding`. With `sync_file` (a handle of the same file) the file is
    /// synced early as it grows ([`EarlySync`]).
    pub(crate) fn spawn(
        writer: FileWriter,
        encoding: MessageEncoding,
        sync_file: Option<File>,
    ) -> std::io::Result<Self> {
        let (tx, rx) = sync_channel::<Request>(QUEUE);
        let (back_tx, back) = sync_channel(QUEUE + 2);
        let early = sync_file.map(EarlySync::spawn).transpose()?;
        let handle = std::thread::Builder::new()
            .name("mcap-writer".into())
            .spawn(move || serve(writer, encoding, early, &rx, &back_tx))?;
        Ok(Self {
            tx: Some(tx),
            back,
            handle: Some(handle),
        })
    }

    fn send(&self, r: Request) -> Result<(), ThreadError> {
        self.tx
            .as_ref()
            .ok_or(ThreadError::Gone)?
            .send(r)
            .map_err(|_| ThreadError::Gone)
    }

    /// Adds a schema and a channel (waits for the id).
    pub(crate) fn add_channel(
        &self,
        schema_name: &str,
        schema_encoding: &'static str,
        schema: Vec<u8>,
        topic: &str,
        message_encoding: &'static str,
    ) -> Result<u16, ThreadError> {
        let (reply, answer) = sync_channel(1);
        self.send(Request::AddChannel {
            schema_name: schema_name.to_owned(),
            schema_encoding,
            schema,
            topic: topic.to_owned(),
            message_encoding,
            reply,
        })?;
        Ok(answer.recv().map_err(|_| ThreadError::Gone)??)
    }

    /// Hands `batch` over and returns an empty buffer to fill next (a recycled one when the
    /// thread has sent one back), or the first write error the thread met.
    pub(crate) fn submit(&self, batch: Batch) -> Result<Batch, ThreadError> {
        self.send(Request::Batch(batch))?;
        match self.back.try_recv() {
            Ok(Ok(b)) => Ok(b),
            Ok(Err(e)) => Err(ThreadError::Mcap(e)),
            Err(_) => Ok(Batch::new()),
        }
    }

    /// Waits until everything sent so far is written and the open chunk is closed.
    pub(crate) fn flush(&self) -> Result<(), ThreadError> {
        let (reply, answer) = sync_channel(1);
        self.send(Request::Flush(reply))?;
        Ok(answer.recv().map_err(|_| ThreadError::Gone)??)
    }

    /// Stops the thread once it has written everything sent, and returns the writer.
    pub(crate) fn join(mut self) -> Result<FileWriter, ThreadError> {
        self.tx = None;
        let handle = self.handle.take().ok_or(ThreadError::Gone)?;
        Ok(handle.join().map_err(|_| ThreadError::Gone)??)
    }
}

impl Drop for WriterThread {
    fn drop(&mut self) {
        // Only reached without `join` (unwinding): stop the thread and wait for it, so
        // that the file is not left to a detached thread.
        self.tx = None;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// The thread's loop: serves requests until the sender is dropped. After a write error it
/// keeps answering (with that error) but writes nothing more. `early` (dropped, and its
/// thread joined, before the writer is handed back) syncs the file as it grows.
fn serve(
    mut writer: FileWriter,
    encoding: MessageEncoding,
    mut early: Option<EarlySync>,
    rx: &Receiver<Request>,
    back: &SyncSender<Result<Batch, McapError>>,
) -> Result<FileWriter, McapError> {
    let mut failed: Option<String> = None;
    let mut scratch = Vec::with_capacity(4096);
    let mut cursors: Vec<usize> = Vec::new();
    let failure = |msg: &Option<String>| {
        McapError::Io(std::io::Error::other(format!(
            "an earlier write failed: {}",
            msg.as_deref().unwrap_or("")
        )))
    };
    while let Ok(req) = rx.recv() {
        match req {
            Request::AddChannel {
                schema_name,
                schema_encoding,
                schema,
                topic,
                message_encoding,
                reply,
            } => {
                let r = if failed.is_some() {
                    Err(failure(&failed))
                } else {
                    writer
                        .add_schema(&schema_name, schema_encoding, &schema)
                        .and_then(|sid| {
                            writer.add_channel(sid, &topic, message_encoding, &BTreeMap::new())
                        })
                };
                let _ = reply.send(r);
            }
            Request::Batch(mut batch) => {
                if failed.is_none()
                    && let Err(e) =
                        write_batch(&mut writer, &batch, &mut scratch, &mut cursors, encoding)
                {
                    failed = Some(e.to_string());
                    let _ = back.try_send(Err(e));
                    continue;
                }
                if let Some(e) = early.as_mut() {
                    e.written();
                }
                batch.clear();
                // Recycled if the main side wants it; dropped if the queue is full.
                let _ = back.try_send(Ok(batch));
            }
            Request::Flush(reply) => {
                let r = match &failed {
                    Some(_) => Err(failure(&failed)),
                    None => writer.flush(),
                };
                let _ = reply.send(r);
            }
        }
    }
    drop(early);
    match failed {
        Some(_) => Err(failure(&failed)),
        None => Ok(writer),
    }
}

fn write_batch(
    writer: &mut FileWriter,
    batch: &Batch,
    scratch: &mut Vec<u8>,
    cursors: &mut Vec<usize>,
    encoding: MessageEncoding,
) -> Result<(), McapError> {
    cursors.clear();
    cursors.resize(batch.queues.len(), 0);
    let mut rest: &[u8] = &batch.bytes;
    for &tag in &batch.order {
        if tag == 0 {
            rest = write_entry(writer, rest)?;
        } else {
            let k = usize::from(tag - 1);
            let (Some(q), Some(i)) = (batch.queues.get(k), cursors.get_mut(k)) else {
                return Err(McapError::Io(std::io::Error::other("bad batch order")));
            };
            q.write_at(*i, writer, scratch, encoding)?;
            *i += 1;
        }
    }
    Ok(())
}

/// Writes the serialized entry at the start of `rest`; returns what follows it.
fn write_entry<'b>(writer: &mut FileWriter, rest: &'b [u8]) -> Result<&'b [u8], McapError> {
    if rest.len() < ENTRY_HEADER {
        return Err(McapError::Io(std::io::Error::other(
            "truncated batch entry",
        )));
    }
    let (h, tail) = rest.split_at(ENTRY_HEADER);
    let le = |r: std::ops::Range<usize>| -> u64 {
        let mut b = [0u8; 8];
        b[..r.len()].copy_from_slice(&h[r]);
        u64::from_le_bytes(b)
    };
    let header = MessageHeader {
        channel_id: le(0..2) as u16,
        sequence: le(2..6) as u32,
        log_time: le(6..14),
        publish_time: le(6..14),
    };
    let len = le(14..18) as usize;
    let (data, next) = tail.split_at(len.min(tail.len()));
    writer.write_to_known_channel(&header, data)?;
    Ok(next)
}

/// Appends the header of one entry (with a zero length, patched by [`patch_len`]) and
/// returns the entry's start.
pub(crate) fn begin_entry(buf: &mut Vec<u8>, channel: u16, sequence: u32, log_time: u64) -> usize {
    let start = buf.len();
    buf.extend_from_slice(&channel.to_le_bytes());
    buf.extend_from_slice(&sequence.to_le_bytes());
    buf.extend_from_slice(&log_time.to_le_bytes());
    buf.extend_from_slice(&0u32.to_le_bytes());
    start
}

/// Sets the length of the entry that starts at `start` to what follows its header.
pub(crate) fn patch_len(buf: &mut [u8], start: usize) {
    let len = (buf.len() - start - ENTRY_HEADER) as u32;
    buf[start + 14..start + 18].copy_from_slice(&len.to_le_bytes());
}
