//! Early write-back of a log file: a thread that `fdatasync`s the file whenever the writer
//! thread has handed [`SYNC_EVERY_BYTES`] more to the OS, so that the `fsync` at
//! [`McapLog::finish`](super::mcap_log::McapLog::finish) only has the tail to flush (on
//! this machine's ext4: ≈ 0.4 ms instead of 1.5–5 ms for a 1.4 MB log). It waits on the
//! disk, not the CPU, and it never holds up the writer: a hint that finds it busy is
//! dropped, the next one catches up. Its errors are ignored here; the final `fsync`
//! reports any.
use std::fs::File;
use std::sync::mpsc::{SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;

/// Bytes handed to the OS between two early syncs (one zstd chunk of telemetry is about
/// 90 KB; a sync every few chunks).
pub const SYNC_EVERY_BYTES: u64 = 256 * 1024;

/// The syncing thread and the writer side's bookkeeping.
pub(crate) struct EarlySync {
    file: File,
    synced_to: u64,
    tx: Option<SyncSender<()>>,
    handle: Option<JoinHandle<()>>,
}

impl EarlySync {
    /// Starts the thread on `file` (a handle of the log file, e.g. `try_clone`).
    pub(crate) fn spawn(file: File) -> std::io::Result<Self> {
        let syncer = file.try_clone()?;
        let (tx, rx) = sync_channel::<()>(1);
        let handle = std::thread::Builder::new()
            .name("mcap-sync".into())
            .spawn(move || {
                for () in rx {
                    let _ = syncer.sync_data();
                }
            })?;
        Ok(Self {
            file,
            synced_to: 0,
            tx: Some(tx),
            handle: Some(handle),
        })
    }

    /// Called by the writer after each batch: asks for a sync once the file has grown by
    /// [`SYNC_EVERY_BYTES`] since the last request.
    pub(crate) fn written(&mut self) {
        let Ok(len) = self.file.metadata().map(|m| m.len()) else {
            return;
        };
        if len < self.synced_to + SYNC_EVERY_BYTES {
            return;
        }
        if let Some(tx) = &self.tx {
            match tx.try_send(()) {
                Ok(()) => self.synced_to = len,
                Err(TrySendError::Full(())) | Err(TrySendError::Disconnected(())) => {}
            }
        }
    }
}

impl Drop for EarlySync {
    fn drop(&mut self) {
        self.tx = None;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn asks_for_a_sync_every_threshold_of_growth() {
        let dir = std::env::temp_dir().join(format!("sim-early-sync-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("f.bin");
        let mut f = File::create(&path).unwrap();
        let mut e = EarlySync::spawn(f.try_clone().unwrap()).unwrap();
        let chunk = vec![7u8; 100 * 1024];
        f.write_all(&chunk).unwrap();
        e.written();
        assert_eq!(e.synced_to, 0, "100 KiB: below the threshold");
        f.write_all(&chunk).unwrap();
        f.write_all(&chunk).unwrap();
        e.written();
        assert_eq!(e.synced_to, 300 * 1024, "300 KiB: one sync asked for");
        f.write_all(&chunk).unwrap();
        e.written();
        assert_eq!(e.synced_to, 300 * 1024, "100 KiB more: none");
        drop(e); // joins the thread
        assert_eq!(std::fs::metadata(&path).unwrap().len(), 400 * 1024);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
