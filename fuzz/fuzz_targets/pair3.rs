//! The 3D part-pair parser on arbitrary text: never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pushproof::io::pair3_file::parse_pair3_json(text, "fuzz");
    }
});
