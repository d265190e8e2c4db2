//! Pin a registered claim's status: shared by the `tests/claims_*.rs` files.
//! Include it with
//!
//! ```ignore
//! #[path = "support/claim_status.rs"]
//! mod claim_status;
//! use claim_status::expect;
//! ```

use pushproof::claims::{Evidence, run_claim};

/// Run claim `id`, print its evidence (and instance, if any) and assert its
/// status is `status` (`confirmed-exact`, `refuted`, …); returns the evidence
/// for further assertions on its detail.
pub fn expect(id: &str, status: &str) -> Evidence {
    let (claim, ev) = match run_claim(id) {
        Ok(x) => x,
        Err(e) => panic!("{id}: {e}"),
    };
    eprintln!("{} [{}]: {}", claim.id, ev.status(), ev.detail());
    if let Some(inst) = ev.instance() {
        eprintln!("  instance: {inst}");
    }
    assert_eq!(ev.status(), status, "{id}: {}", ev.detail());
    ev
}
