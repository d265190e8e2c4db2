//! [`check_certificate_with_part`]: the perfect-part checker for a producer
//! that has already parsed the certificate's part object (`certify`'s
//! closing self-check), without parsing and validating it a second time.
//!
//! **Why this loses no independence.** The checker's first act is
//! `parse_part_value(&cert.part, …)` — the `io` part parser with its full
//! `geom` validation, hull and centroid. That function is deterministic: the
//! same JSON object gives the same [`Part`]. A [`SourcedPart`] can only be
//! built by running exactly that function on the object it carries, so when
//! the certificate's `part` *equals* (exact JSON equality, compared here)
//! the sourced object, the sourced part is what the checker would compute.
//! Everything after the parse — the checker's own re-derivation of the
//! transfer function (`rederive`, independent of `mech`), every step's
//! local exact test, the margins and the outcome — runs unchanged. When the
//! objects differ, the part is parsed from the certificate as usual.
//! `pushproof check` (the CLI) always parses from scratch
//! ([`check_certificate`](super::check_certificate)).

use crate::geom::Part;
use crate::io::SourcedPart;
use crate::io::certificate_file::Certificate;

use super::verify::{CheckReport, UnusableCertificate, check_certificate, check_with_parsed_part};

/// Check `cert` like [`check_certificate`], taking its part from `sourced`
/// when `cert.part` is the very JSON object `sourced` was parsed from.
pub fn check_certificate_with_part(
    cert: &Certificate,
    sourced: &SourcedPart,
) -> Result<CheckReport, UnusableCertificate> {
    if cert.part != *sourced.json() {
        return check_certificate(cert);
    }
    let part: &Part = sourced.part();
    check_with_parsed_part(cert, part)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::certificate_file::{CertOutcome, RestRef};

    fn cert_with_part(part: serde_json::Value) -> Certificate {
        Certificate {
            format: crate::io::certificate_file::CERTIFICATE_FORMAT.into(),
            version: crate::io::certificate_file::CERTIFICATE_VERSION,
            kind: "perfect-part-plan".into(),
            part,
            action: "push".into(),
            angles: vec![],
            symmetry: 1,
            steps: vec![],
            outcome: CertOutcome {
                rest: RestRef {
                    index: 0,
                    dir: "1,0".into(),
                },
                final_orientations: vec![],
            },
        }
    }

    /// A certificate whose part differs from the sourced object is checked
    /// against its own part (parsed from scratch), never the sourced one.
    #[test]
    fn a_different_part_object_is_parsed_from_the_certificate() {
        let sq = serde_json::json!({"outline": [[0, 0], [2, 0], [2, 2], [0, 2]]});
        let bad = serde_json::json!({"outline": [[0, 0], [2, 2], [2, 0], [0, 2]]});
        let sourced = SourcedPart::parse(sq.clone(), "t").unwrap();
        // Same object: the sourced part is used (the empty plan is invalid
        // either way, with the same report).
        let a = check_certificate_with_part(&cert_with_part(sq.clone()), &sourced).unwrap();
        let b = check_certificate(&cert_with_part(sq)).unwrap();
        assert_eq!(a.violations, b.violations);
        assert!(!a.is_valid());
        // Different (self-intersecting) object: unusable, as check says.
        let e = check_certificate_with_part(&cert_with_part(bad), &sourced).unwrap_err();
        assert!(matches!(e, UnusableCertificate::Part(_)), "{e}");
    }
}
