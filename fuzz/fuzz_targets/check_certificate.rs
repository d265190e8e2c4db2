//! The checker on arbitrary text: parse, then check; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(cert) = pushproof::check::parse_certificate(text)
    {
        let _ = pushproof::check::check_certificate(&cert);
    }
});
