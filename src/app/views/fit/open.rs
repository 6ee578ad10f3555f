//! The files a user gives the Fit panel: picked in a file dialog (the desktop's own natively,
//! the browser's file input on the web) or dropped onto the window. Both arrive
//! asynchronously, a dialog's after the user has chosen and a browser's after it has read the
//! file, so they wait here until the next frame loads them.

use std::sync::{Arc, Mutex, PoisonError};

/// A file's name and its bytes, or why they could not be read.
pub type FileContents = (String, Result<Vec<u8>, String>);

/// The files that have arrived, each with the index of the data set it is for, not yet
/// loaded.
#[derive(Clone, Debug, Default)]
pub struct Incoming(Arc<Mutex<Vec<(usize, FileContents)>>>);

impl PartialEq for Incoming {
    /// The same mailbox (a clone of the panel shares its parent's).
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Incoming {
    /// The files that have arrived since the last call.
    pub fn take(&self) -> Vec<(usize, FileContents)> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }

    fn put(&self, ctx: &egui::Context, set: usize, file: FileContents) {
        self.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push((set, file));
        ctx.request_repaint();
    }

    /// Opens the file dialog; the file picked arrives for data set `set`, and nothing does if
    /// the dialog is cancelled. The window keeps drawing meanwhile: natively the dialog is
    /// awaited on a thread of its own, in the browser by the page's event loop.
    pub fn open_dialog(&self, ctx: &egui::Context, set: usize) {
        let picked = rfd::AsyncFileDialog::new()
            .set_title("Open measured data (CSV)")
            .add_filter("CSV", &["csv", "txt"])
            .pick_file();
        let (incoming, ctx) = (self.clone(), ctx.clone());
        let arrive = async move {
            let Some(handle) = picked.await else {
                return;
            };
            let name = handle.file_name();
            // Natively read here, so that an unreadable file says why.
            #[cfg(not(target_arch = "wasm32"))]
            let bytes = std::fs::read(handle.path()).map_err(|error| error.to_string());
            #[cfg(target_arch = "wasm32")]
            let bytes = Ok(handle.read().await);
            incoming.put(&ctx, set, (name, bytes));
        };
        #[cfg(not(target_arch = "wasm32"))]
        std::thread::spawn(move || pollster::block_on(arrive));
        #[cfg(target_arch = "wasm32")]
        wasm_bindgen_futures::spawn_local(arrive);
    }

    /// Takes the files dropped onto the window this frame: the first for data set `first`, a
    /// second (with two data sets shown) for the other one.
    pub fn take_dropped(&self, ctx: &egui::Context, first: usize, sets: usize) {
        let dropped = ctx.input(|input| input.raw.dropped_files.clone());
        for (index, file) in dropped.into_iter().take(sets).enumerate() {
            let set = (first + index) % sets;
            let name = file.path().file_name().map_or_else(
                || "the dropped file".to_owned(),
                |name| name.to_string_lossy().into_owned(),
            );
            #[cfg(not(target_arch = "wasm32"))]
            self.put(ctx, set, (name, file.bytes()));
            #[cfg(target_arch = "wasm32")]
            {
                let (incoming, ctx) = (self.clone(), ctx.clone());
                wasm_bindgen_futures::spawn_local(async move {
                    let bytes = file.bytes_async().await;
                    incoming.put(&ctx, set, (name, bytes));
                });
            }
        }
    }
}
