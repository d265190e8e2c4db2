//! The checker of every certificate kind (`check_document`) on arbitrary
//! JSON: a report or a typed error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(v) = serde_json::from_str::<serde_json::Value>(text)
    {
        let _ = pushproof::check::check_document(&v);
    }
});
