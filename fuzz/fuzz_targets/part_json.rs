//! Part files: any text must give a part or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = pushproof::io::parse_part_json(text, "fuzz.json");
    }
});
