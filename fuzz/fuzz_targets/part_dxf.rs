//! DXF import: any bytes must give a part or an error, never a panic.
//!
//! `import_dxf` runs the third-party reader (`dxf::Drawing::load`) inside
//! `catch_unwind` and turns its panics into an error; libFuzzer's panic hook
//! would still abort on those. By default this target lets a panic through
//! only when it happens inside that guarded call (its backtrace shows
//! `import_dxf::{closure`) and counts it on stderr; every other panic aborts
//! as usual (and an uncaught panic always aborts). Set
//! `PUSHPROOF_FUZZ_STRICT_DXF=1` to treat the guarded reader's panics as
//! crashes too.
#![no_main]

use std::sync::Once;
use std::sync::atomic::{AtomicU64, Ordering};

use libfuzzer_sys::fuzz_target;

static CAUGHT: AtomicU64 = AtomicU64::new(0);

fn install_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if std::env::var_os("PUSHPROOF_FUZZ_STRICT_DXF").is_some() {
            return;
        }
        // The hook in place is libfuzzer-sys's (print, then abort).
        let abort_hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let bt = std::backtrace::Backtrace::force_capture().to_string();
            if bt.contains("import_dxf::{closure") {
                let n = CAUGHT.fetch_add(1, Ordering::Relaxed) + 1;
                if n.is_power_of_two() {
                    eprintln!(
                        "part_dxf: {n} reader panic(s) caught by import_dxf so far; latest: {info}"
                    );
                }
                return;
            }
            abort_hook(info);
        }));
    });
}

fuzz_target!(|data: &[u8]| {
    install_hook();
    let _ = pushproof::io::parse_part_dxf(data, "fuzz", &Default::default());
});
