//! The web app's compute worker: runs in a dedicated Web Worker (started by the page through
//! `compute-worker.js`) and serves the page's requests for full recomputes, one byte buffer in,
//! one out (see `fracride::analysis::io::wire`). Natively the app runs the same `serve` on a thread
//! of its own; this binary is only for the web build.

#![forbid(unsafe_code)]

#[cfg(target_arch = "wasm32")]
fn main() {
    use fracride::analysis::io::wire::{serve, Reply, Request};
    use fracride::analysis::recompute::{Analyzer, Clock};
    use std::cell::RefCell;
    use wasm_bindgen::closure::Closure;
    use wasm_bindgen::{JsCast as _, JsValue};
    use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

    /// `performance.now()` of the worker's scope, ms.
    struct WorkerClock(Option<web_sys::Performance>);

    impl Clock for WorkerClock {
        fn now_ms(&self) -> f64 {
            self.0.as_ref().map_or(0.0, web_sys::Performance::now)
        }
    }

    let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
    // The page learns of a panic as a string message before the wasm traps and the worker dies.
    let panic_scope = scope.clone();
    std::panic::set_hook(Box::new(move |info| {
        let message = format!("the compute worker panicked: {info}");
        web_sys::console::error_1(&message.as_str().into());
        if panic_scope.post_message(&message.into()).is_err() {
            web_sys::console::error_1(&"the panic could not be reported to the page".into());
        }
    }));

    let clock = WorkerClock(scope.performance());
    let analyzer = RefCell::new(Analyzer::new());
    let reply_scope = scope.clone();
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |message: MessageEvent| {
        // A Uint8Array over the transferred buffer, taken as it is (`Uint8Array::new` would
        // copy it first).
        let bytes = message.data().dyn_into::<js_sys::Uint8Array>().map_or_else(
            |other| js_sys::Uint8Array::new(&other).to_vec(),
            |array| array.to_vec(),
        );
        let reply = match Request::decode(&bytes) {
            Ok(request) => serve(&mut analyzer.borrow_mut(), &request, &clock),
            Err(error) => Reply::unreadable(0, error.to_string()),
        };
        let sent = reply
            .encode()
            .map_err(|error| error.to_string())
            .and_then(|bytes| {
                let array = js_sys::Uint8Array::from(bytes.as_slice());
                let transfer = js_sys::Array::of1(&array.buffer());
                reply_scope
                    .post_message_with_transfer(&array, &transfer)
                    .map_err(|error| format!("{error:?}"))
            });
        if let Err(reason) = sent {
            // Without its reply the page would wait forever: end the worker, so that the page
            // starts a new one.
            panic!("a reply could not be sent: {reason}");
        }
    });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    on_message.forget();
    // Ready: messages posted before this point would have found no handler.
    if scope.post_message(&JsValue::NULL).is_err() {
        web_sys::console::error_1(&"the compute worker could not say it is ready".into());
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "fracride-worker is the web app's compute worker (built by Trunk); natively the app \
         computes on a thread of its own: run `fracride`"
    );
    std::process::exit(2);
}
