//! The checker on a valid certificate with one JSON leaf (number or string)
//! replaced: whatever the replacement, `check_certificate` returns a report
//! or an error, never panics.
//!
//! Input layout: two bytes pick the leaf (modulo the number of leaves), one
//! byte picks how the rest is used, the rest is the replacement.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use serde_json::Value;

use pushproof::certify::certify;
use pushproof::check::check_certificate;
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::certificate_file::Certificate;
use pushproof::io::part_to_json;
use pushproof::mech::Action;
use pushproof::plan::{PlanOptions, Planner, plan};

/// The base certificates (one per action) and the paths of their leaves.
struct Base {
    certs: Vec<Value>,
    leaves: Vec<(usize, Vec<Step>)>,
}

#[derive(Clone)]
enum Step {
    Key(String),
    Index(usize),
}

fn leaves(v: &Value, path: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                path.push(Step::Key(k.clone()));
                leaves(c, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                path.push(Step::Index(i));
                leaves(c, path, out);
                path.pop();
            }
        }
        Value::Number(_) | Value::String(_) => out.push(path.clone()),
        _ => {}
    }
}

fn at<'a>(v: &'a mut Value, path: &[Step]) -> &'a mut Value {
    path.iter().fold(v, |v, s| match s {
        Step::Key(k) => &mut v[k.as_str()],
        Step::Index(i) => &mut v[*i],
    })
}

fn base() -> &'static Base {
    static BASE: OnceLock<Base> = OnceLock::new();
    BASE.get_or_init(|| {
        let pts = [(0, 0), (10, 0), (3, 4)];
        let part = Part::new(
            QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()),
            None,
            None,
            None,
        )
        .expect("valid triangle");
        let mut certs = Vec::new();
        let mut all = Vec::new();
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            let pl =
                plan(&part, action, Planner::Goldberg, &PlanOptions::default()).expect("plans");
            let c = certify(
                &part,
                part_to_json(&part),
                action,
                &pl.angles,
                Some(&pl.final_orientations),
            )
            .expect("certifies");
            let v = serde_json::to_value(&c.certificate).expect("serialises");
            let mut out = Vec::new();
            leaves(&v, &mut Vec::new(), &mut out);
            all.extend(out.into_iter().map(|p| (certs.len(), p)));
            certs.push(v);
        }
        Base { certs, leaves: all }
    })
}

fuzz_target!(|data: &[u8]| {
    let b = base();
    if data.len() < 3 {
        return;
    }
    let pick = u16::from_le_bytes([data[0], data[1]]) as usize % b.leaves.len();
    let mode = data[2];
    let rest = &data[3..];
    let (ci, path) = &b.leaves[pick];
    let mut v = b.certs[*ci].clone();
    let slot = at(&mut v, path);
    let text = String::from_utf8_lossy(rest).into_owned();
    *slot = match mode % 4 {
        // The text as a string (exact numbers, directions, names).
        0 => Value::String(text),
        // The text as a JSON value, if it is one.
        1 => match serde_json::from_str::<Value>(&text) {
            Ok(x) => x,
            Err(_) => return,
        },
        // Bytes as an integer.
        2 => {
            let mut buf = [0u8; 8];
            let n = rest.len().min(8);
            buf[..n].copy_from_slice(&rest[..n]);
            Value::from(i64::from_le_bytes(buf))
        }
        // Bytes as an f64 (non-finite values are not JSON numbers).
        _ => {
            let mut buf = [0u8; 8];
            let n = rest.len().min(8);
            buf[..n].copy_from_slice(&rest[..n]);
            match serde_json::Number::from_f64(f64::from_le_bytes(buf)) {
                Some(x) => Value::Number(x),
                None => return,
            }
        }
    };
    if let Ok(cert) = serde_json::from_value::<Certificate>(v) {
        let _ = check_certificate(&cert);
    }
});
