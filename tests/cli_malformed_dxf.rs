//! A DXF whose header date overflows the third-party reader (found by the
//! `part_dxf` fuzz target) gets a clean exit-2 error, with no panic text.

use std::process::Command;

#[test]
fn overflowing_dxf_header_date_is_a_clean_error() {
    let dir = std::env::temp_dir().join(format!("pushproof-dxf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("tdcreate.dxf");
    std::fs::write(
        &f,
        " 0\r\nSECTION\r\n 2\r\nHEADER\n9\r\n$TDCREATE\r\n40\n246138905",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .args(["plan", f.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("malformed DXF") && err.contains("tdcreate.dxf"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}
