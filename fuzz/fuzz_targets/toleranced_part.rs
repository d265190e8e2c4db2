//! The toleranced-part parser (`inner`, `outer`, `origin`) on arbitrary text:
//! a typed error or a validated part, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pushproof::io::toleranced_part::parse_toleranced_part(text, "fuzz");
    }
});
