//! Builder of `locus-facts-2d` certificates (checked by
//! [`crate::check::locus_facts`]): named parameters, named exact polygons
//! and the facts asserted about them. The producer states the instance and
//! the facts; [`crate::check::locus_facts::fill_locus_facts`] evaluates the
//! stated values, the producer compares them with its own values (from
//! `crate::locus`, a different code path) and the document is returned only
//! if `check_document` accepts it.

use serde_json::{Map, Value, json};

use crate::check::{check_document, locus_facts};
use crate::exact::Rational;
use crate::geom::{QPoint, QRegion};

use super::artifacts::FamilyCertificate;

/// One certificate under construction.
pub(crate) struct FactsDoc {
    claim: &'static str,
    instance: String,
    params: Vec<Value>,
    polys: Map<String, Value>,
    facts: Vec<Value>,
    /// `(fact index, expected exact left value)`, from the producer.
    expect: Vec<(usize, Rational)>,
}

fn ring(r: &[QPoint]) -> Value {
    json!(r.iter().map(|p| p.to_strings()).collect::<Vec<_>>())
}

/// A rational as an expression.
pub(crate) fn num(r: &Rational) -> Value {
    json!(r.to_exact_string())
}

/// `P*[x]` of `(P_I, P_E)` in direction `u`.
pub(crate) fn pstar(u: [&Rational; 2], x: Value) -> Value {
    json!({"pstar": ["P_I", "P_E"], "u": [num(u[0]), num(u[1])], "x": x})
}

/// `Q⁺[x]` of `(P_I, P_E)` in direction `u`.
pub(crate) fn qplus(u: [&Rational; 2], x: Value) -> Value {
    json!({"qplus": ["P_I", "P_E"], "u": [num(u[0]), num(u[1])], "x": x})
}

impl FactsDoc {
    pub(crate) fn new(claim: &'static str, instance: impl Into<String>) -> Self {
        FactsDoc {
            claim,
            instance: instance.into(),
            params: Vec::new(),
            polys: Map::new(),
            facts: Vec::new(),
            expect: Vec::new(),
        }
    }

    /// A named parameter (an expression over the earlier ones).
    pub(crate) fn param(&mut self, name: &str, e: Value) -> &mut Self {
        self.params.push(json!([name, e]));
        self
    }

    /// A named exact polygon.
    pub(crate) fn poly(&mut self, name: &str, r: &QRegion) -> &mut Self {
        let mut o = json!({"outline": ring(&r.outline)});
        if !r.holes.is_empty() {
            o["holes"] = json!(r.holes.iter().map(|h| ring(h)).collect::<Vec<_>>());
        }
        self.polys.insert(name.into(), o);
        self
    }

    /// A raw fact object.
    pub(crate) fn fact(&mut self, f: Value) -> &mut Self {
        self.facts.push(f);
        self
    }

    /// `left op right`, with what it says.
    pub(crate) fn compare(&mut self, says: &str, left: Value, op: &str, right: Value) -> &mut Self {
        self.fact(json!({"fact": "compare", "says": says, "left": left, "op": op, "right": right}))
    }

    /// The producer's own exact value of the last fact's left side.
    pub(crate) fn expect(&mut self, v: &Rational) -> &mut Self {
        if let Some(k) = self.facts.len().checked_sub(1) {
            self.expect.push((k, v.clone()));
        }
        self
    }

    /// `inner ⊆ outer`.
    pub(crate) fn contains(&mut self, inner: &str, outer: &str) -> &mut Self {
        self.fact(json!({"fact": "contains", "says": format!("{inner} ⊆ {outer}"), "inner": inner, "outer": outer}))
    }

    /// The document, filled, cross-checked and accepted by the checker, or
    /// the reason it is not.
    pub(crate) fn build(&self, bits: u32) -> Result<Value, String> {
        let mut v = json!({
            "format": "pushproof-certificate",
            "version": 1,
            "kind": locus_facts::KIND,
            "claim": self.claim,
            "instance": self.instance,
            "bits": bits,
            "parameters": self.params,
            "polygons": self.polys,
            "facts": self.facts,
        });
        locus_facts::fill_locus_facts(&mut v).map_err(|e| e.to_string())?;
        for (k, want) in &self.expect {
            let got = &v["facts"][*k]["values"][0];
            if got != &num(want) {
                return Err(format!(
                    "internal: fact {k}: the checker recomputes {got}, the locus module {}",
                    want.to_exact_string()
                ));
            }
        }
        let r = check_document(&v).map_err(|e| e.to_string())?;
        if !r.is_valid() {
            return Err(format!("internal: rejected: {:?}", r.violations.first()));
        }
        Ok(v)
    }

    /// As a claim certificate (none, with the reason on stderr, if the
    /// checker rejects it — a defect that the bundle tests catch).
    pub(crate) fn certificate(&self, bits: u32) -> Option<FamilyCertificate> {
        match self.build(bits) {
            Ok(c) => Some(FamilyCertificate {
                witness: self.instance.clone(),
                producer: "claims::locus_section4_certs (instances from locus::*, values cross-checked), re-checked by check::locus_facts".into(),
                certificate: c,
            }),
            Err(e) => {
                eprintln!("{}: {}: {e}", self.claim, self.instance);
                None
            }
        }
    }
}
